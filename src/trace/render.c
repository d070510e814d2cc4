/* SPDX-License-Identifier: MIT */
/*
 * render.c - camera rays, anti-aliasing, the thread scheduler and the
 * entry points of trace.h.
 *
 * The image is cut into 32x32 blocks (POV-Ray's default render block), which
 * worker threads claim in row order under a mutex; each block writes only
 * its own pixels.  Every pixel's value depends only on the scene and its
 * position (anti-aliasing looks at neighbours inside the block and at a
 * re-traced frame around it, exactly like POV-Ray's method 1, section 8), so
 * the image is bit-identical for any thread count.  The calling thread only
 * waits on a condition variable and runs the progress callback as rows
 * complete; a non-zero return cancels the render.
 */
#include "trace/trace.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "light/light.h"
#include "trace/explain.h"
#include "trace/raytree.h"

/* POV-Ray's default Render_Block_Size: the anti-aliasing frame depends on it. */
#define BLOCK 32
/* Antialias_Gamma default: AA compares colours after this power encoding (section 8). */
#define AA_GAMMA 2.5
/* Upper bound on worker threads (more only add contention on 2-core machines). */
#define MAX_THREADS 256

lz_ray lz_camera_ray(const lz_camera *c, int width, int height, double x, double y)
{
    /*
     * Section 1: x0 = (i + 0.5)/W - 0.5, y0 = 0.5 - (j + 0.5)/H, through the pixel
     * centre.  The arithmetic follows POV-Ray's CreateCameraRay step by step (shift by
     * half a pixel, y0 from (H - 1) - y, direction + x0 right + y0 up summed left to
     * right, normalised by division), so far-away hits land on the same side of a
     * checker edge as in POV-Ray.
     */
    lz_ray r;
    double xs = x + 0.5, ys = y - 0.5;
    double x0 = xs / width - 0.5, y0 = ((height - 1) - ys) / height - 0.5;
    lz_vec3 d = v3(c->direction.x + x0 * c->right.x, c->direction.y + x0 * c->right.y,
                   c->direction.z + x0 * c->right.z);
    d = v3(d.x + y0 * c->up.x, d.y + y0 * c->up.y, d.z + y0 * c->up.z);
    double len = v3_len(d);
    if (len > 0.0)
        d = v3(d.x / len, d.y / len, d.z / len);
    r.o = c->location;
    r.d = d;
    return r;
}

/* ---- one pixel sample ---- */

typedef struct fcol {
    float r, g, b; /* POV-Ray keeps pixel colours as float (RGBTColour) */
} fcol;

static fcol to_f(lz_rgb c)
{
    fcol f;
    f.r = (float)c.r;
    f.g = (float)c.g;
    f.b = (float)c.b;
    return f;
}

typedef struct render_job {
    const lz_scene *s;
    const lz_render_params *p;
    float *out;
    lz_ilist cam;       /* interiors containing the camera */
    int bx, by;         /* blocks across and down */
    int nblocks;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    int next;           /* next block to claim */
    int *row_left;      /* per image row: blocks that have not finished it yet */
    int rows_done;
    int active;         /* workers still running */
    int cancel;
    int failed;
    int inline_mode;    /* one thread: the worker runs on the calling thread */
    int reported;       /* rows_done last passed to the progress callback */
} render_job;

static fcol sample(lz_tracer *t, const render_job *j, double x, double y)
{
    lz_ray r = lz_camera_ray(&j->s->camera, j->p->width, j->p->height, x, y);
    return to_f(lz_trace_ray(t, &r, &j->cam, 0, 1.0, LZ_RAY_PRIMARY, LZ_RAYF_IMAGE));
}

/* ---- anti-aliasing, method 1 (section 8; POV-Ray's NonAdaptiveSupersamplingM1) ---- */

static double aa_encode(float v) { return v > 0.0f ? pow((double)v, 1.0 / AA_GAMMA) : 0.0; }

static double aa_distance(fcol a, fcol b)
{
    return fabs(aa_encode(a.r) - aa_encode(b.r)) + fabs(aa_encode(a.g) - aa_encode(b.g)) +
           fabs(aa_encode(a.b) - aa_encode(b.b));
}

/*
 * R x R sub-samples at offsets -1/2 + (k + 1/2)/R, added to the centre value
 * and divided by R^2 + 1.  The loop steps like POV-Ray's (accumulating the
 * step in double), so the sample positions match to the last bit.  With
 * jitter, each offset moves by up to half a sub-pixel, from a hash of the
 * pixel and the sub-sample index.
 */
static void supersample(lz_tracer *t, const render_job *j, int x, int y, fcol *col)
{
    int R = j->p->aa_depth;
    double step = 1.0 / R, range = 0.5 - step * 0.5;
    double js = j->p->jitter ? 1.0 / R : 0.0;
    float sr = col->r, sg = col->g, sb = col->b;
    int k = 0;
    for (double yy = -range; yy <= range + 1e-10; yy += step) {
        for (double xx = -range; xx <= range + 1e-10; xx += step, k++) {
            double px = x + xx, py = y + yy;
            if (js > 0.0) {
                uint64_t key = ((uint64_t)(uint32_t)x << 32) | (uint32_t)y;
                px += js * lz_hash_jitter(key, (uint64_t)k, 0x4a41u);
                py += js * lz_hash_jitter(key, (uint64_t)k, 0x4a42u);
            }
            fcol c = sample(t, j, px, py);
            sr += c.r;
            sg += c.g;
            sb += c.b;
        }
    }
    float n = (float)(R * R + 1);
    col->r = sr / n;
    col->g = sg / n;
    col->b = sb / n;
}

static void report_locked(render_job *j);

/*
 * A block has finished image row y: when every block across has, the row
 * counts as done and the progress callback hears of it (on the calling
 * thread).  Returns non-zero when the render is being cancelled, so workers
 * stop within one row of one block.
 */
static int row_finished(render_job *j, int y)
{
    pthread_mutex_lock(&j->mu);
    if (--j->row_left[y] == 0) {
        j->rows_done++;
        if (j->inline_mode)
            report_locked(j);
        else
            pthread_cond_signal(&j->cv);
    }
    int c = j->cancel;
    pthread_mutex_unlock(&j->mu);
    return c;
}

static void put(const render_job *j, int x, int y, fcol c)
{
    float *o = j->out + 3 * ((size_t)y * (size_t)j->p->width + (size_t)x);
    o[0] = c.r;
    o[1] = c.g;
    o[2] = c.b;
}

static void render_block(lz_tracer *t, render_job *j, int b)
{
    int x0 = (b % j->bx) * BLOCK, y0 = (b / j->bx) * BLOCK;
    int x1 = x0 + BLOCK < j->p->width ? x0 + BLOCK : j->p->width;
    int y1 = y0 + BLOCK < j->p->height ? y0 + BLOCK : j->p->height;
    if (!j->p->antialias) {
        for (int y = y0; y < y1; y++) {
            for (int x = x0; x < x1; x++)
                put(j, x, y, sample(t, j, x, y));
            if (row_finished(j, y))
                return;
        }
        return;
    }
    /*
     * The block's pixels, the row above it and the column left of it.  The
     * frame pixels are traced again here (not taken from the neighbouring
     * block) and count as already supersampled, as in POV-Ray, which is what
     * makes blocks independent.
     */
    fcol pix[BLOCK * BLOCK], top[BLOCK], left[BLOCK];
    unsigned char done[BLOCK * BLOCK];
    int w = x1 - x0;
    double thr = j->p->aa_threshold;
    memset(done, 0, sizeof done);
    for (int x = x0; x < x1; x++)
        top[x - x0] = sample(t, j, x, y0 - 1.0);
    for (int y = y0; y < y1; y++) {
        if (y > y0 && row_finished(j, y - 1))
            return;
        left[y - y0] = sample(t, j, x0 - 1.0, y);
        for (int x = x0; x < x1; x++) {
            int i = (y - y0) * w + (x - x0);
            pix[i] = sample(t, j, x, y);
            fcol *lc = x == x0 ? &left[y - y0] : &pix[i - 1];
            fcol *tc = y == y0 ? &top[x - x0] : &pix[i - w];
            int ldone = x == x0 ? 1 : done[i - 1];
            int tdone = y == y0 ? 1 : done[i - w];
            int ldiff = aa_distance(*lc, pix[i]) >= thr;
            int tdiff = aa_distance(*tc, pix[i]) >= thr;
            int sl = !ldone && ldiff, st = !tdone && tdiff, sc = ldiff || tdiff;
            if (sl) {
                supersample(t, j, x - 1, y, lc);
                done[i - 1] = 1;
            }
            if (st) {
                supersample(t, j, x, y - 1, tc);
                done[i - w] = 1;
            }
            if (sc) {
                supersample(t, j, x, y, &pix[i]);
                done[i] = 1;
            }
        }
    }
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            put(j, x, y, pix[(y - y0) * w + (x - x0)]);
    row_finished(j, y1 - 1); /* the last row counts once its pixels are written */
}

/* Calls the progress callback if rows completed since the last call; caller holds mu. */
static void report_locked(render_job *j)
{
    if (j->rows_done == j->reported)
        return;
    j->reported = j->rows_done;
    if (!j->p->progress || j->cancel)
        return;
    int rows = j->rows_done;
    pthread_mutex_unlock(&j->mu);
    int stop = j->p->progress(j->p->user, rows, j->p->height);
    pthread_mutex_lock(&j->mu);
    if (stop)
        j->cancel = 1;
}

static void *worker(void *arg)
{
    render_job *j = arg;
    lz_tracer t;
    int ok = lz_tracer_init(&t, j->s);
    pthread_mutex_lock(&j->mu);
    if (!ok) {
        j->failed = 1;
        j->cancel = 1;
    }
    while (ok && !j->cancel && j->next < j->nblocks) {
        int b = j->next++;
        pthread_mutex_unlock(&j->mu);
        render_block(&t, j, b);
        pthread_mutex_lock(&j->mu);
    }
    j->active--;
    pthread_cond_signal(&j->cv);
    pthread_mutex_unlock(&j->mu);
    if (ok)
        lz_tracer_free(&t);
    return NULL;
}

static int thread_count(const lz_render_params *p, int nblocks)
{
    long n = p->threads;
    if (n <= 0) {
        n = sysconf(_SC_NPROCESSORS_ONLN);
        if (n < 1)
            n = 1;
    }
    if (n > MAX_THREADS)
        n = MAX_THREADS;
    if (n > nblocks)
        n = nblocks;
    return (int)n;
}

luz_status lz_render(const lz_scene *s, const lz_render_params *p, float *rgb_out)
{
    if (!s || !p || !rgb_out || p->width <= 0 || p->height <= 0)
        return LUZ_ERR_INVALID_ARG;
    if (p->antialias && (p->aa_depth < 1 || !(p->aa_threshold >= 0.0)))
        return LUZ_ERR_INVALID_ARG;
    if (!s->committed)
        return LUZ_ERR_BAD_STATE;
    render_job j;
    memset(&j, 0, sizeof j);
    j.s = s;
    j.p = p;
    j.out = rgb_out;
    lz_camera_interiors(s, s->camera.location, &j.cam);
    j.bx = (p->width + BLOCK - 1) / BLOCK;
    j.by = (p->height + BLOCK - 1) / BLOCK;
    j.nblocks = j.bx * j.by;
    j.row_left = malloc((size_t)p->height * sizeof *j.row_left);
    if (!j.row_left)
        return LUZ_ERR_NOMEM;
    for (int i = 0; i < p->height; i++)
        j.row_left[i] = j.bx;
    if (pthread_mutex_init(&j.mu, NULL) != 0) {
        free(j.row_left);
        return LUZ_ERR_NOMEM;
    }
    if (pthread_cond_init(&j.cv, NULL) != 0) {
        pthread_mutex_destroy(&j.mu);
        free(j.row_left);
        return LUZ_ERR_NOMEM;
    }
    int n = thread_count(p, j.nblocks);
    pthread_t tids[MAX_THREADS];
    int started = 0;
    if (n > 1) {
        pthread_mutex_lock(&j.mu);
        for (; started < n; started++) {
            j.active++;
            if (pthread_create(&tids[started], NULL, worker, &j) != 0) {
                j.active--;
                break;
            }
        }
        /* The calling thread only waits and reports progress. */
        while (j.active > 0) {
            report_locked(&j);
            if (j.active > 0 && j.rows_done == j.reported)
                pthread_cond_wait(&j.cv, &j.mu);
        }
        report_locked(&j);
        pthread_mutex_unlock(&j.mu);
        for (int i = 0; i < started; i++)
            pthread_join(tids[i], NULL);
    }
    if (started == 0) {
        /* One thread (or none could be created): work on the calling thread. */
        j.inline_mode = 1;
        j.active = 1;
        worker(&j);
    }
    luz_status st = j.failed ? LUZ_ERR_NOMEM : j.cancel ? LUZ_ERR_CANCELLED : LUZ_OK;
    pthread_cond_destroy(&j.cv);
    pthread_mutex_destroy(&j.mu);
    free(j.row_left);
    return st;
}

lz_rgb lz_trace_primary(const lz_scene *s, const lz_ray *r)
{
    lz_tracer t;
    if (!s->committed || !lz_tracer_init(&t, s))
        return rgb(0, 0, 0);
    lz_ilist il;
    lz_camera_interiors(s, r->o, &il);
    lz_rgb c = lz_trace_ray(&t, r, &il, 0, 1.0, LZ_RAY_PRIMARY, LZ_RAYF_IMAGE);
    lz_tracer_free(&t);
    return c;
}

luz_status lz_explain_pixel(const lz_scene *s, const lz_render_params *p, int x, int y,
                            void (*write)(void *user, const char *text), void *user)
{
    if (!s || !p || !write || x < 0 || y < 0 || x >= p->width || y >= p->height)
        return LUZ_ERR_INVALID_ARG;
    if (!s->committed)
        return LUZ_ERR_BAD_STATE;
    lz_tracer t;
    if (!lz_tracer_init(&t, s))
        return LUZ_ERR_NOMEM;
    lz_explain ex;
    memset(&ex, 0, sizeof ex);
    ex.cur = -1;
    t.ex = &ex;
    lz_ilist il;
    lz_camera_interiors(s, s->camera.location, &il);
    lz_ray r = lz_camera_ray(&s->camera, p->width, p->height, x, y);
    lz_rgb c = lz_trace_ray(&t, &r, &il, 0, 1.0, LZ_RAY_PRIMARY, LZ_RAYF_IMAGE);
    char head[256];
    snprintf(head, sizeof head,
             "ray tree of pixel %d,%d (%dx%d image), max_trace_level %d, adc_bailout %.6g, "
             "camera inside %d interior(s)%s\n",
             x, y, p->width, p->height, s->globals.max_trace_level, s->globals.adc_bailout, il.n,
             p->antialias ? "; anti-aliasing is on: this is the centre ray only" : "");
    write(user, head);
    lz_ex_print(&ex, s, write, user);
    snprintf(head, sizeof head, "pixel colour (linear) <%.6g, %.6g, %.6g>\n", c.r, c.g, c.b);
    write(user, head);
    int oom = ex.oom;
    lz_ex_free(&ex);
    lz_tracer_free(&t);
    return oom ? LUZ_ERR_NOMEM : LUZ_OK;
}
