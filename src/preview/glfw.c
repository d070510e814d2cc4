/* SPDX-License-Identifier: MIT */
/*
 * glfw.c - `luz --window`: a GLFW window showing luz's ray-traced image as
 * it fills in, coarse to fine and tile by tile, with the progress in the
 * title bar.
 *
 * Worker threads trace primary rays (lz_camera_ray + lz_trace_primary, the
 * same per-pixel colour as lz_render without anti-aliasing) in passes of
 * decreasing step 16, 8, 4, 2, 1: each sample paints a step x step block
 * until a finer sample overwrites it, so the whole image is visible at once
 * and sharpens.  With anti-aliasing on, a final lz_render replaces the
 * image when it completes.  The UI thread (the caller's, as GLFW requires)
 * uploads the image as a texture and draws it on a quad, pixel for pixel.
 *
 * Keys: R re-render, S save (the caller's callback), Q or Esc quit.
 * Dragging with the left button orbits the camera around the look-at point:
 * the fixed-function preview (gldraw.c) is drawn while dragging, and the ray
 * tracing restarts on release.  --watch: the caller's callback is polled
 * four times a second and a changed scene is re-rendered.
 *
 * GL calls go through the gldraw.h table loaded with glfwGetProcAddress
 * (luz does not link libGL; see gldraw.h).  Compiled to nothing without
 * GLFW (none.c then answers).
 */
#if LUZ_HAVE_GLFW

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "image/image.h"
#include "preview/gldraw.h"
#include "preview/preview.h"
#include "scene/accel.h"
#include "trace/trace.h"

enum { TILE = 64, MAX_THREADS = 64, FIRST_STEP = 16 };

int lz_preview_have_window(void) { return 1; }

/* ---- progressive ray tracing on worker threads ---- */

typedef struct tracer {
    pthread_mutex_t mu;
    const lz_scene *scene;
    lz_camera cam;
    int w, h;
    float *img;            /* linear RGB shown in the window */
    unsigned char *level;  /* step of the sample that painted each pixel; 0 exact */
    int gen;               /* bumped to cancel the running render */
    int next_item, nitems; /* work queue: (pass, tile) in order */
    int tiles_x, tiles_y;
    long samples_done, samples_total;
    int dirty;             /* img changed since the last upload */
    int complete;          /* the final image is in img */
    int antialias;
    double aa_threshold;
    int aa_depth, aa_running;
    int nthreads, running;
    pthread_t th[MAX_THREADS];
    float *tmp;            /* the anti-aliased render */
} tracer;

static int pass_step(int pass) { return FIRST_STEP >> pass; }
static int npasses(void)
{
    int n = 0;
    while ((FIRST_STEP >> n) >= 1)
        n++;
    return n;
}

/* Samples of a pass in a tile: multiples of step not already taken by a coarser pass. */
static int is_sample(int x, int y, int pass)
{
    int s = pass_step(pass);
    if (x % s || y % s)
        return 0;
    return pass == 0 || (x % (2 * s)) || (y % (2 * s));
}

static int aa_progress(void *user, int done, int total)
{
    tracer *t = user;
    (void)done, (void)total;
    pthread_mutex_lock(&t->mu);
    int stop = !t->aa_running;
    pthread_mutex_unlock(&t->mu);
    return stop;
}

static void *worker(void *arg)
{
    tracer *t = arg;
    float *buf = malloc((size_t)TILE * TILE * 3 * sizeof *buf);
    if (!buf)
        return NULL;
    pthread_mutex_lock(&t->mu);
    const int gen = t->gen;
    for (;;) {
        if (t->gen != gen || t->next_item >= t->nitems)
            break;
        int item = t->next_item++;
        const lz_scene *s = t->scene;
        lz_camera cam = t->cam;
        pthread_mutex_unlock(&t->mu);
        int ntiles = t->tiles_x * t->tiles_y;
        int pass = item / ntiles, tile = item % ntiles;
        int x0 = (tile % t->tiles_x) * TILE, y0 = (tile / t->tiles_x) * TILE;
        int x1 = x0 + TILE < t->w ? x0 + TILE : t->w, y1 = y0 + TILE < t->h ? y0 + TILE : t->h;
        int step = pass_step(pass);
        long n = 0;
        for (int y = y0; y < y1; y++)
            for (int x = x0; x < x1; x++) {
                if (!is_sample(x, y, pass))
                    continue;
                lz_ray r = lz_camera_ray(&cam, t->w, t->h, x, y);
                lz_rgb c = lz_trace_primary(s, &r);
                float *p = &buf[3 * ((y - y0) * TILE + (x - x0))];
                p[0] = (float)c.r;
                p[1] = (float)c.g;
                p[2] = (float)c.b;
                n++;
            }
        pthread_mutex_lock(&t->mu);
        if (t->gen != gen)
            break;
        /* Paint each sample over its block where nothing finer is yet. */
        for (int y = y0; y < y1; y++)
            for (int x = x0; x < x1; x++) {
                if (!is_sample(x, y, pass))
                    continue;
                const float *p = &buf[3 * ((y - y0) * TILE + (x - x0))];
                for (int by = y; by < y + step && by < y1; by++)
                    for (int bx = x; bx < x + step && bx < x1; bx++) {
                        size_t k = (size_t)by * t->w + bx;
                        int lv = (bx == x && by == y) ? 0 : step;
                        if (t->level[k] <= lv)
                            continue;
                        t->level[k] = (unsigned char)lv;
                        memcpy(&t->img[3 * k], p, 3 * sizeof *p);
                    }
            }
        t->samples_done += n;
        t->dirty = 1;
        if (t->samples_done == t->samples_total && !t->antialias)
            t->complete = 1;
    }
    /* The last worker of an anti-aliased render runs lz_render for the final image. */
    int do_aa = t->gen == gen && t->antialias && t->samples_done == t->samples_total &&
                !t->aa_running && !t->complete;
    if (do_aa)
        t->aa_running = 1;
    pthread_mutex_unlock(&t->mu);
    if (do_aa) {
        lz_scene copy = *t->scene; /* shallow: the tracer only reads the scene */
        copy.camera = t->cam;
        lz_render_params p;
        memset(&p, 0, sizeof p);
        p.width = t->w;
        p.height = t->h;
        p.threads = t->nthreads;
        p.antialias = 1;
        p.aa_threshold = t->aa_threshold;
        p.aa_depth = t->aa_depth;
        p.jitter = 1;
        p.progress = aa_progress;
        p.user = t;
        luz_status st = lz_render(&copy, &p, t->tmp);
        pthread_mutex_lock(&t->mu);
        if (st == LUZ_OK && t->gen == gen && t->aa_running) {
            memcpy(t->img, t->tmp, (size_t)t->w * t->h * 3 * sizeof *t->img);
            t->dirty = 1;
            t->complete = 1;
        }
        t->aa_running = 0;
        pthread_mutex_unlock(&t->mu);
    }
    free(buf);
    return NULL;
}

static void tracer_stop(tracer *t)
{
    pthread_mutex_lock(&t->mu);
    t->gen++;
    t->aa_running = 0;
    pthread_mutex_unlock(&t->mu);
    for (int i = 0; i < t->running; i++)
        pthread_join(t->th[i], NULL);
    t->running = 0;
}

static void tracer_start(tracer *t, const lz_scene *s, const lz_camera *cam)
{
    tracer_stop(t);
    pthread_mutex_lock(&t->mu);
    t->scene = s;
    t->cam = *cam;
    t->next_item = 0;
    t->samples_done = 0;
    t->complete = 0;
    memset(t->level, 255, (size_t)t->w * t->h);
    pthread_mutex_unlock(&t->mu);
    for (int i = 0; i < t->nthreads; i++) {
        if (pthread_create(&t->th[t->running], NULL, worker, t) == 0)
            t->running++;
    }
    if (t->running == 0) /* no thread: trace on this one, blocking */
        worker(t);
}

/* ---- the window ---- */

typedef struct ui {
    GLFWwindow *win;
    lz_gl gl;
    tracer tr;
    const lz_window_opts *o;
    const lz_scene *scene;
    lz_camera cam, drag_cam;
    lz_vec3 centre;
    int dragging;
    double drag_x, drag_y;
    int want_render, want_save, quit;
    GLuint tex;
    unsigned char *bytes;
    unsigned char *raw;     /* the GL preview as read back, bottom row first */
    unsigned char lut[256]; /* linear 8-bit code -> displayed code */
    char msg[256];
} ui;

static char glfw_error[256];

static void on_glfw_error(int code, const char *desc)
{
    snprintf(glfw_error, sizeof glfw_error, "GLFW error %d: %s", code, desc ? desc : "");
}

static void press(ui *u, int key)
{
    if (key == GLFW_KEY_Q || key == GLFW_KEY_ESCAPE)
        u->quit = 1;
    else if (key == GLFW_KEY_R)
        u->want_render = 1;
    else if (key == GLFW_KEY_S)
        u->want_save = 1;
}

static void on_key(GLFWwindow *w, int key, int scancode, int action, int mods)
{
    (void)scancode, (void)mods;
    if (action == GLFW_PRESS)
        press(glfwGetWindowUserPointer(w), key);
}

/*
 * The drag camera: the start camera pitched and yawed around the centre
 * (orbit.c), 0.01 radian a pixel, turntable style: dragging right carries
 * the camera left, so the scene turns with the mouse; dragging down lifts it.
 */
static void orbit(ui *u, double dx, double dy)
{
    u->cam = lz_preview_orbit(&u->drag_cam, u->centre, dx * 0.01, dy * 0.01);
}

/*
 * The orbit centre when the caller gives none (lz_camera keeps no look_at):
 * the first surface on the view axis, which is the look_at point when it
 * lies on an object; else one direction length ahead.
 */
static lz_vec3 default_centre(const lz_scene *s)
{
    const lz_camera *c = &s->camera;
    lz_ray r;
    r.o = c->location;
    r.d = v3_norm(c->direction);
    lz_hit h;
    if (lz_scene_closest(s, &r, 1e-4, HUGE_VAL, LZ_OBJ_NO_IMAGE, &h))
        return v3_madd(r.o, r.d, h.t);
    return v3_add(c->location, c->direction);
}

static void drag_begin(ui *u, double x, double y)
{
    tracer_stop(&u->tr); /* free the cores for the preview */
    u->dragging = 1;
    u->drag_cam = u->cam;
    u->drag_x = x;
    u->drag_y = y;
}

static void drag_end(ui *u)
{
    u->dragging = 0;
    u->want_render = 1;
}

static void on_button(GLFWwindow *w, int button, int action, int mods)
{
    ui *u = glfwGetWindowUserPointer(w);
    (void)mods;
    if (button != GLFW_MOUSE_BUTTON_LEFT)
        return;
    if (action == GLFW_PRESS) {
        double x, y;
        glfwGetCursorPos(w, &x, &y);
        drag_begin(u, x, y);
    } else if (action == GLFW_RELEASE && u->dragging) {
        drag_end(u);
    }
}

static void on_cursor(GLFWwindow *w, double x, double y)
{
    ui *u = glfwGetWindowUserPointer(w);
    if (u->dragging)
        orbit(u, x - u->drag_x, y - u->drag_y);
}

static void set_title(ui *u)
{
    char t[512];
    const char *name = u->o->title ? u->o->title : "luz";
    pthread_mutex_lock(&u->tr.mu);
    long done = u->tr.samples_done, total = u->tr.samples_total;
    int complete = u->tr.complete, aa = u->tr.aa_running;
    pthread_mutex_unlock(&u->tr.mu);
    if (u->dragging)
        snprintf(t, sizeof t, "%s - GL preview (release to ray trace)", name);
    else if (complete)
        snprintf(t, sizeof t, "%s - done%s%s", name, u->msg[0] ? " - " : "", u->msg);
    else if (aa)
        snprintf(t, sizeof t, "%s - anti-aliasing...", name);
    else
        snprintf(t, sizeof t, "%s - %d%%%s%s", name,
                 total ? (int)(100 * done / total) : 0, u->msg[0] ? " - " : "", u->msg);
    glfwSetWindowTitle(u->win, t);
}

/* Image -> bytes (sRGB or linear as the PNG writer encodes, section 10) -> texture. */
static void upload(ui *u)
{
    tracer *t = &u->tr;
    int lin = u->o->display_linear;
    pthread_mutex_lock(&t->mu);
    if (t->dirty) {
        size_t n = (size_t)t->w * t->h * 3;
        for (size_t i = 0; i < n; i++)
            u->bytes[i] = (unsigned char)lz_encode_channel(t->img[i], 8, lin);
        t->dirty = 0;
        pthread_mutex_unlock(&t->mu);
        u->gl.BindTexture(GL_TEXTURE_2D, u->tex);
        u->gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        u->gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, t->w, t->h, GL_RGB, GL_UNSIGNED_BYTE,
                            u->bytes);
        return;
    }
    pthread_mutex_unlock(&t->mu);
}

static void draw_image(ui *u, int fw, int fh)
{
    const lz_gl *gl = &u->gl;
    static const GLdouble id[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    gl->Viewport(0, 0, fw, fh);
    gl->Disable(GL_LIGHTING);
    gl->Disable(GL_DEPTH_TEST);
    gl->MatrixMode(GL_PROJECTION);
    gl->LoadMatrixd(id);
    gl->MatrixMode(GL_MODELVIEW);
    gl->LoadMatrixd(id);
    gl->Enable(GL_TEXTURE_2D);
    gl->BindTexture(GL_TEXTURE_2D, u->tex);
    gl->TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    gl->Color3f(1, 1, 1);
    /* Texture row 0 is the image's top row: t = 0 at the top of the quad. */
    gl->Begin(GL_TRIANGLES);
    gl->TexCoord2f(0, 1), gl->Vertex2f(-1, -1);
    gl->TexCoord2f(1, 1), gl->Vertex2f(1, -1);
    gl->TexCoord2f(1, 0), gl->Vertex2f(1, 1);
    gl->TexCoord2f(0, 1), gl->Vertex2f(-1, -1);
    gl->TexCoord2f(1, 0), gl->Vertex2f(1, 1);
    gl->TexCoord2f(0, 0), gl->Vertex2f(-1, 1);
    gl->End();
    gl->Disable(GL_TEXTURE_2D);
}

/* Reads the back buffer (w x h from the bottom-left) into top-first RGB bytes. */
static void read_frame(ui *u, unsigned char *out, int w, int h)
{
    unsigned char *row = malloc((size_t)w * h * 3);
    if (!row)
        return;
    u->gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    u->gl.ReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, row);
    for (int y = 0; y < h; y++)
        memcpy(out + (size_t)y * w * 3, row + (size_t)(h - 1 - y) * w * 3, (size_t)w * 3);
    free(row);
}

/*
 * The GL preview while dragging: drawn, read back and shown through the same
 * texture and encoding as the ray-traced image, so the brightness does not
 * jump between the two (GL draws linear values; the image is shown sRGB).
 * capture (tests) receives the raw GL drawing, top row first.
 */
static void show_preview(ui *u, int fw, int fh, unsigned char *capture)
{
    tracer *t = &u->tr;
    lz_gl_draw_scene(&u->gl, u->scene, &u->cam, fw, fh, NULL, 0);
    if (fw != t->w || fh != t->h)
        return; /* shown as drawn */
    u->gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    u->gl.ReadPixels(0, 0, t->w, t->h, GL_RGB, GL_UNSIGNED_BYTE, u->raw);
    size_t row = (size_t)t->w * 3;
    for (int y = 0; y < t->h; y++) {
        const unsigned char *src = u->raw + (size_t)(t->h - 1 - y) * row;
        unsigned char *dst = u->bytes + (size_t)y * row;
        if (capture)
            memcpy(capture + (size_t)y * row, src, row);
        for (size_t i = 0; i < row; i++)
            dst[i] = u->lut[src[i]];
    }
    u->gl.BindTexture(GL_TEXTURE_2D, u->tex);
    u->gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    u->gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, t->w, t->h, GL_RGB, GL_UNSIGNED_BYTE, u->bytes);
    draw_image(u, fw, fh);
    pthread_mutex_lock(&t->mu);
    t->dirty = 1; /* the texture holds the preview now */
    pthread_mutex_unlock(&t->mu);
}

static luz_status fail(char *err, size_t errsize, luz_status st, const char *msg)
{
    if (err && errsize)
        snprintf(err, errsize, "%s", msg);
    return st;
}

static int cpu_count(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : n > MAX_THREADS ? MAX_THREADS : (int)n;
}

static void save(ui *u)
{
    tracer *t = &u->tr;
    if (!u->o->save) {
        snprintf(u->msg, sizeof u->msg, "no output file to save to");
        return;
    }
    pthread_mutex_lock(&t->mu);
    int complete = t->complete;
    size_t n = (size_t)t->w * t->h * 3;
    float *copy = complete ? malloc(n * sizeof *copy) : NULL;
    if (copy)
        memcpy(copy, t->img, n * sizeof *copy);
    pthread_mutex_unlock(&t->mu);
    if (!complete) {
        snprintf(u->msg, sizeof u->msg, "not saved: the render is not finished");
        return;
    }
    if (!copy) {
        snprintf(u->msg, sizeof u->msg, "not saved: out of memory");
        return;
    }
    char m[200] = "";
    int r = u->o->save(u->o->save_user, copy, t->w, t->h, m, sizeof m);
    snprintf(u->msg, sizeof u->msg, "%s", m[0] ? m : r == 0 ? "saved" : "save failed");
    free(copy);
}

luz_status lz_preview_window(const lz_scene *s, const lz_window_opts *opts, char *err,
                             size_t errsize)
{
    lz_window_opts defaults;
    lz_window_opts_init(&defaults);
    const lz_window_opts *o = opts ? opts : &defaults;
    if (err && errsize)
        err[0] = 0;
    if (!s || !s->committed || o->width <= 0 || o->height <= 0 || o->width > 16384 ||
        o->height > 16384)
        return fail(err, errsize, LUZ_ERR_INVALID_ARG, "lz_preview_window: invalid argument");
    glfw_error[0] = 0;
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) {
        char m[400];
        snprintf(m, sizeof m, "cannot open a window (no display? DISPLAY unset, or run under "
                 "xvfb-run): %s", glfw_error);
        return fail(err, errsize, LUZ_ERR_UNSUPPORTED, m);
    }
    ui *u = calloc(1, sizeof *u);
    luz_status st = LUZ_OK;
    if (!u) {
        glfwTerminate();
        return fail(err, errsize, LUZ_ERR_NOMEM, "out of memory");
    }
    u->o = o;
    u->scene = s;
    u->cam = s->camera;
    u->centre = o->has_look_at ? o->look_at : default_centre(s);
    tracer *t = &u->tr;
    pthread_mutex_init(&t->mu, NULL);
    t->w = o->width;
    t->h = o->height;
    t->tiles_x = (t->w + TILE - 1) / TILE;
    t->tiles_y = (t->h + TILE - 1) / TILE;
    t->nitems = npasses() * t->tiles_x * t->tiles_y;
    t->samples_total = (long)t->w * t->h;
    t->antialias = o->antialias;
    t->aa_threshold = o->aa_threshold;
    t->aa_depth = o->aa_depth;
    t->nthreads = o->threads > 0 ? (o->threads > MAX_THREADS ? MAX_THREADS : o->threads)
                                 : cpu_count();
    size_t npx = (size_t)t->w * t->h;
    t->img = calloc(npx * 3, sizeof *t->img);
    t->tmp = o->antialias ? calloc(npx * 3, sizeof *t->tmp) : NULL;
    t->level = malloc(npx);
    u->bytes = malloc(npx * 3);
    u->raw = malloc(npx * 3);
    for (int i = 0; i < 256; i++)
        u->lut[i] = (unsigned char)lz_encode_channel(i / 255.0, 8, o->display_linear);
    if (!t->img || !t->level || !u->bytes || !u->raw || (o->antialias && !t->tmp)) {
        st = fail(err, errsize, LUZ_ERR_NOMEM, "out of memory");
        goto done;
    }
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    u->win = glfwCreateWindow(t->w, t->h, o->title ? o->title : "luz", NULL, NULL);
    if (!u->win) {
        char m[400];
        snprintf(m, sizeof m, "cannot create an OpenGL window: %s", glfw_error);
        st = fail(err, errsize, LUZ_ERR_UNSUPPORTED, m);
        goto done;
    }
    glfwMakeContextCurrent(u->win);
    glfwSwapInterval(1);
    char m[256];
    if (!lz_gl_load(&u->gl, glfwGetProcAddress, m, sizeof m)) {
        st = fail(err, errsize, LUZ_ERR_UNSUPPORTED, m);
        goto done;
    }
    glfwSetWindowUserPointer(u->win, u);
    glfwSetKeyCallback(u->win, on_key);
    glfwSetMouseButtonCallback(u->win, on_button);
    glfwSetCursorPosCallback(u->win, on_cursor);
    u->gl.GenTextures(1, &u->tex);
    u->gl.BindTexture(GL_TEXTURE_2D, u->tex);
    u->gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    u->gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    u->gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    u->gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    u->gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, t->w, t->h, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL);

    if (o->test_drag) { /* a scripted drag: press, move, then release after one preview frame */
        drag_begin(u, 0, 0);
        orbit(u, o->test_drag_dx, o->test_drag_dy);
    } else if (o->capture_gl) { /* the GL preview as drawn in this window, for tests */
        int fw, fh;
        glfwGetFramebufferSize(u->win, &fw, &fh);
        lz_gl_draw_scene(&u->gl, s, &u->cam, fw, fh, NULL, 0);
        if (fw == t->w && fh == t->h)
            read_frame(u, o->capture_gl, t->w, t->h);
    }
    t->dirty = 1;
    if (!u->dragging)
        tracer_start(t, u->scene, &u->cam);
    double last_watch = glfwGetTime() - 1; /* first poll at once */
    int shown_complete = 0;
    size_t nkeys = 0;
    while (!glfwWindowShouldClose(u->win) && !u->quit) {
        glfwWaitEventsTimeout(0.05);
        if (o->watch && glfwGetTime() - last_watch > 0.25) {
            last_watch = glfwGetTime();
            const lz_scene *ns = u->scene;
            char wm[200] = "";
            int r = o->watch(o->watch_user, &ns, wm, sizeof wm);
            if (r > 0 && ns) {
                tracer_stop(t);
                u->scene = ns;
                u->cam = ns->camera;
                if (!o->has_look_at)
                    u->centre = default_centre(ns);
                u->dragging = 0;
                u->want_render = 2; /* 2: say "reloaded" */
            } else if (r < 0) {
                snprintf(u->msg, sizeof u->msg, "%s", wm[0] ? wm : "the scene has errors");
            }
        }
        if (u->want_render && !u->dragging) {
            snprintf(u->msg, sizeof u->msg, "%s", u->want_render == 2 ? "reloaded" : "");
            u->want_render = 0;
            shown_complete = 0;
            tracer_start(t, u->scene, &u->cam);
        }
        if (u->want_save) {
            u->want_save = 0;
            save(u);
        }
        int fw, fh;
        glfwGetFramebufferSize(u->win, &fw, &fh);
        if (u->dragging) {
            show_preview(u, fw, fh, o->test_drag ? o->capture_gl : NULL);
            if (o->test_drag)
                drag_end(u);
        } else {
            pthread_mutex_lock(&t->mu);
            int complete = t->complete && !t->dirty;
            pthread_mutex_unlock(&t->mu);
            upload(u);
            draw_image(u, fw, fh);
            if (complete && !shown_complete) {
                shown_complete = 1;
                if (o->capture && fw == t->w && fh == t->h)
                    read_frame(u, o->capture, t->w, t->h);
                if (o->test_keys && o->test_keys[nkeys]) {
                    char k = o->test_keys[nkeys++]; /* scripted key, one per finished render */
                    press(u, k == 'R' ? GLFW_KEY_R : k == 'S' ? GLFW_KEY_S : GLFW_KEY_Q);
                    if (k == 'S') /* a save does not re-render: take the next key now */
                        shown_complete = 0;
                } else if (o->exit_when_done) {
                    u->quit = 1;
                }
            }
        }
        set_title(u);
        glfwSwapBuffers(u->win);
    }
done:
    tracer_stop(t);
    if (u->win) {
        if (u->tex)
            u->gl.DeleteTextures(1, &u->tex);
        glfwDestroyWindow(u->win);
    }
    glfwTerminate();
    pthread_mutex_destroy(&t->mu);
    free(t->img);
    free(t->tmp);
    free(t->level);
    free(u->bytes);
    free(u->raw);
    free(u);
    return st;
}

#else
typedef int lz_glfw_absent; /* ISO C wants a declaration in every file */
#endif
