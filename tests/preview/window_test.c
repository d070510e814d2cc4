/* SPDX-License-Identifier: MIT */
/*
 * window_test.c - `luz --window` in a real window (run under Xvfb by
 * tests/preview/run.sh).  Opens the window on a small scene, waits for the
 * progressive render to finish, reads the framebuffer back (glReadPixels)
 * and compares it with the offscreen renders of the same scene:
 *   - the shown image against luz_render's, encoded as the PNG writer
 *     encodes (sRGB, 8 bits): must be identical;
 *   - the GL preview drawn in the window (GLX) against lz_preview_osmesa's,
 *     quantised to 8 bits: both are Mesa's fixed-function pipeline, so
 *     they must agree within 2/255 on all but 0.5% of the pixels.
 * Prints "skipped: ..." and "0 passed, 0 failed" when this build has no
 * GLFW or no display can be opened.  Ends with "N passed, N failed".
 * With an argument DIR, also writes DIR/window.png (the window after the
 * render) and DIR/window-drag.png (the GL preview while dragging), e.g. for
 * the README.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image/image.h"
#include "luz.h"
#include "preview/preview.h"
#include "trace/trace.h"

static int passed, failed;

static void result(const char *name, int ok, const char *detail)
{
    printf("%s %s%s%s\n", ok ? "PASS" : "FAIL", name, detail[0] ? ": " : "", detail);
    if (ok)
        passed++;
    else
        failed++;
}

static luz_vec3 vec(double x, double y, double z)
{
    luz_vec3 v = {x, y, z};
    return v;
}

static luz_scene *make_scene(void)
{
    luz_scene *s = luz_scene_create();
    luz_globals_desc g;
    luz_globals_desc_init(&g);
    g.background = (luz_color){0.1, 0.2, 0.4};
    luz_scene_set_globals(s, &g);
    luz_camera_desc c;
    luz_camera_desc_init(&c);
    c.location = vec(0, 1, -4);
    c.look_at = vec(0, 0, 0);
    c.has_look_at = 1;
    c.right = vec(4.0 / 3, 0, 0);
    luz_scene_set_camera(s, &c);
    luz_material_desc m;
    luz_material_desc_init(&m);
    m.color = (luz_color){0.9, 0.3, 0.2};
    int red, grey;
    luz_scene_add_material(s, &m, &red);
    m.color = (luz_color){0.7, 0.7, 0.7};
    luz_scene_add_material(s, &m, &grey);
    luz_scene_add_sphere(s, vec(-0.6, 0, 0.5), 0.8, red, NULL);
    luz_scene_add_box(s, vec(0.3, -1, -0.5), vec(1.3, 0.2, 0.5), grey, NULL);
    luz_scene_add_plane(s, vec(0, 1, 0), -1, grey, NULL);
    luz_light_desc l;
    luz_light_desc_init(&l);
    l.kind = LUZ_LIGHT_PARALLEL;
    l.position = vec(-3, 5, -4);
    l.point_at = vec(0, 0, 0);
    luz_scene_add_light(s, &l, NULL);
    luz_scene_commit(s);
    return s;
}

/* --watch: the first poll reports a changed scene (another background), later ones nothing. */
static luz_scene *scene2;
static int watch_calls;
static int watch(void *user, const lz_scene **scene, char *msg, size_t msgsize)
{
    (void)user, (void)msg, (void)msgsize;
    if (watch_calls++ == 0) {
        *scene = lz_api_scene(scene2);
        return 1;
    }
    return 0;
}

/* S: keeps a copy of what the window saves. */
static float *saved;
static int nsaves;
static int on_save(void *user, const float *rgb, int w, int h, char *msg, size_t msgsize)
{
    (void)user, (void)msg, (void)msgsize;
    free(saved);
    saved = malloc(sizeof(float) * (size_t)w * h * 3);
    if (saved)
        memcpy(saved, rgb, sizeof(float) * (size_t)w * h * 3);
    nsaves++;
    return 0;
}

static int compare_shown(const unsigned char *shown, luz_scene *sc, int w, int h, char *msg,
                         size_t msgsize)
{
    luz_render_options ro;
    luz_render_options_init(&ro);
    ro.width = w;
    ro.height = h;
    /* One thread keeps this cheap beside the window's workers (same image for any count). */
    ro.threads = 1;
    luz_image *img = luz_image_create(w, h);
    luz_render(sc, &ro, img);
    const float *rt = luz_image_pixels(img);
    int diff = 0, distinct = 0;
    for (int i = 0; i < w * h * 3; i++) {
        diff += shown[i] != lz_encode_channel(rt[i], 8, 0);
        distinct += i >= 3 && shown[i] != shown[i - 3];
    }
    snprintf(msg, msgsize, "%d of %d channel values differ from luz_render", diff, w * h * 3);
    luz_image_destroy(img);
    return diff == 0 && distinct > 100; /* and the image is not blank */
}

/* RGB bytes (as shown) -> a PNG, through the float writer: code/255 written linear is the same code. */
static void save_shot(const char *dir, const char *name, const unsigned char *b, int w, int h)
{
    if (!dir)
        return;
    char path[1024], err[256];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    float *f = malloc(sizeof(float) * (size_t)w * h * 3);
    if (!f)
        return;
    for (int i = 0; i < w * h * 3; i++)
        f[i] = b[i] / 255.0f;
    if (lz_image_write(f, w, h, path, 8, 1, err, sizeof err) != LUZ_OK)
        fprintf(stderr, "%s\n", err);
    free(f);
}

int main(int argc, char **argv)
{
    const char *shots = argc > 1 ? argv[1] : NULL;
    enum { W = 160, H = 120 };
    char msg[512];
    if (!lz_preview_have_window()) {
        printf("skipped: luz built without GLFW (Debian package libglfw3-dev)\n0 passed, 0 failed\n");
        return 0;
    }
    luz_scene *sc = make_scene();
    const lz_scene *s = lz_api_scene(sc);
    unsigned char *shown = calloc(W * H * 3, 1), *glwin = calloc(W * H * 3, 1);
    lz_window_opts o;
    lz_window_opts_init(&o);
    o.width = W;
    o.height = H;
    o.threads = 2;
    o.title = "luz window test";
    o.exit_when_done = 1;
    o.capture = shown;
    o.capture_gl = glwin;
    luz_status st = lz_preview_window(s, &o, msg, sizeof msg);
    if (st == LUZ_ERR_UNSUPPORTED) {
        printf("skipped: %s\n0 passed, 0 failed\n", msg);
        return 0;
    }
    result("window_opens_and_finishes", st == LUZ_OK, st == LUZ_OK ? "" : msg);

    /* The shown image against luz_render's, as the PNG writer encodes it. */
    save_shot(shots, "window.png", shown, W, H);
    int ok = compare_shown(shown, sc, W, H, msg, sizeof msg);
    result("window_shows_the_ray_traced_image", ok, ok ? "" : msg);

    /* The GL preview in the window (GLX) against OSMesa's. */
    if (lz_preview_have_osmesa()) {
        float *off = malloc(sizeof(float) * W * H * 3);
        char err[256];
        lz_preview_osmesa(s, W, H, off, err, sizeof err);
        int bad = 0, maxd = 0;
        for (int i = 0; i < W * H; i++) {
            int d = 0;
            for (int k = 0; k < 3; k++) {
                int q = (int)lz_encode_channel(off[3 * i + k], 8, 1);
                int e = abs(q - (int)glwin[3 * i + k]);
                d = e > d ? e : d;
            }
            bad += d > 2;
            maxd = d > maxd ? d : maxd;
        }
        snprintf(msg, sizeof msg, "%d of %d pixels differ by more than 2/255 (max %d)", bad,
                 W * H, maxd);
        result("window_gl_preview_matches_osmesa", bad <= W * H / 200, msg);
        free(off);
    }
    /* --watch: the window re-renders the changed scene and ends showing it. */
    scene2 = luz_scene_create();
    {
        luz_globals_desc g;
        luz_globals_desc_init(&g);
        g.background = (luz_color){0.5, 0.4, 0.1};
        luz_scene_set_globals(scene2, &g);
        luz_material_desc m;
        luz_material_desc_init(&m);
        m.color = (luz_color){0.2, 0.8, 0.3};
        int mat;
        luz_scene_add_material(scene2, &m, &mat);
        luz_scene_add_sphere(scene2, vec(0.5, 0.2, 4), 1, mat, NULL);
        luz_light_desc l;
        luz_light_desc_init(&l);
        l.position = vec(3, 4, -2);
        luz_scene_add_light(scene2, &l, NULL);
        luz_scene_commit(scene2);
    }
    memset(shown, 0, W * H * 3);
    o.capture_gl = NULL;
    o.watch = watch;
    st = lz_preview_window(s, &o, msg, sizeof msg);
    ok = st == LUZ_OK && watch_calls >= 1 && compare_shown(shown, scene2, W, H, msg, sizeof msg);
    result("window_watch_rerenders_the_new_scene", ok, ok ? "" : msg);
    luz_scene_destroy(scene2);

    /*
     * A drag of (40, -25) pixels: the frame drawn while dragging is the GL
     * preview of the orbited camera (lz_preview_orbit: 0.01 radian a pixel
     * around look_at), and the image ray traced on release is that camera's.
     */
    memset(shown, 0, W * H * 3);
    memset(glwin, 0, W * H * 3);
    lz_window_opts_init(&o);
    o.width = W;
    o.height = H;
    o.threads = 2;
    o.exit_when_done = 1;
    o.capture = shown;
    o.capture_gl = glwin;
    o.has_look_at = 1;
    o.look_at = v3(0, 0, 0);
    o.test_drag = 1;
    o.test_drag_dx = 40;
    o.test_drag_dy = -25;
    st = lz_preview_window(s, &o, msg, sizeof msg);
    lz_camera cam = lz_preview_orbit(&s->camera, o.look_at, 0.4, -0.25);
    save_shot(shots, "window-drag.png", glwin, W, H);
    if (lz_preview_have_osmesa()) {
        float *off = malloc(sizeof(float) * W * H * 3);
        char err[256];
        lz_preview_osmesa_camera(s, &cam, W, H, off, err, sizeof err);
        int bad = 0;
        for (int i = 0; i < W * H * 3; i++)
            bad += abs((int)lz_encode_channel(off[i], 8, 1) - (int)glwin[i]) > 2;
        snprintf(msg, sizeof msg, "%d channel values differ by more than 2/255", bad);
        result("window_drag_draws_the_gl_preview_of_the_orbit", st == LUZ_OK && bad <= W * H / 100,
               msg);
        free(off);
    }
    {
        lz_scene copy = *s; /* shallow, read-only: the orbited camera */
        copy.camera = cam;
        float *rt = malloc(sizeof(float) * W * H * 3);
        lz_render_params p;
        memset(&p, 0, sizeof p);
        p.width = W;
        p.height = H;
        p.threads = 1;
        lz_render(&copy, &p, rt);
        int diff = 0;
        for (int i = 0; i < W * H * 3; i++)
            diff += shown[i] != lz_encode_channel(rt[i], 8, 0);
        snprintf(msg, sizeof msg, "%d of %d channel values differ from lz_render", diff, W * H * 3);
        result("window_release_ray_traces_the_orbit", st == LUZ_OK && diff == 0, diff ? msg : "");
        free(rt);
    }
    /*
     * Keys R then S (scripted, one per finished render) and anti-aliasing:
     * the save callback gets the anti-aliased image of the second render,
     * equal to luz_render's with the same settings.
     */
    lz_window_opts_init(&o);
    o.width = W;
    o.height = H;
    o.threads = 2;
    o.antialias = 1;
    o.exit_when_done = 1;
    o.test_keys = "RS";
    o.save = on_save;
    st = lz_preview_window(s, &o, msg, sizeof msg);
    {
        luz_render_options ro;
        luz_render_options_init(&ro);
        ro.width = W;
        ro.height = H;
        ro.threads = 1;
        ro.antialias = 1;
        luz_image *img = luz_image_create(W, H);
        luz_render(sc, &ro, img);
        const float *rt = luz_image_pixels(img);
        int diff = 0;
        for (int i = 0; saved && i < W * H * 3; i++)
            diff += saved[i] != rt[i];
        snprintf(msg, sizeof msg, "saves: %d, %d values differ from luz_render with AA", nsaves, diff);
        result("window_keys_rerender_and_save_antialiased", st == LUZ_OK && nsaves == 1 && saved && diff == 0,
               msg);
        luz_image_destroy(img);
    }
    free(saved);
    free(shown);
    free(glwin);
    luz_scene_destroy(sc);
    printf("%d passed, %d failed\n", passed, failed);
    return failed != 0;
}
