/* SPDX-License-Identifier: MIT */
/*
 * osmesa.c - `luz --preview-gl`: the scene rasterised offscreen by OSMesa
 * (Mesa's software GL, no display needed), read back as float RGB.
 *
 * The context has an RGBA float colour buffer and a 24-bit depth buffer; GL
 * calls go through the function table of gldraw.h, loaded with
 * OSMesaGetProcAddress.  OSMesa's buffer is bottom row first; the rows are
 * flipped to luz's top-first order.  Compiled to nothing without OSMesa
 * (none.c then answers).
 *
 * libOSMesa is opened with dlopen at the first preview, not linked: it
 * pulls in libLLVM, whose loading cost every luz process about 50 ms of
 * start-up (a fifth of a whole bunny render) whether it previewed or not.
 */
#if LUZ_HAVE_OSMESA

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "preview/gldraw.h"
#include "preview/preview.h"

/* The four OSMesa entry points luz uses, resolved once from the library. */
static struct {
    OSMesaContext (*create)(GLenum, GLint, GLint, GLint, OSMesaContext);
    void (*destroy)(OSMesaContext);
    GLboolean (*make_current)(OSMesaContext, void *, GLenum, GLsizei, GLsizei);
    OSMESAproc (*get_proc_address)(const char *);
    int ok;
} osm;
static pthread_once_t osm_once = PTHREAD_ONCE_INIT;

/* dlsym's object pointer into a function pointer, as POSIX specifies it. */
static void sym(void *lib, const char *name, void *fn_ptr)
{
    void *p = dlsym(lib, name);
    memcpy(fn_ptr, &p, sizeof p);
}

static void load_osmesa(void)
{
    void *lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!lib)
        lib = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    if (!lib)
        return;
    sym(lib, "OSMesaCreateContextExt", &osm.create);
    sym(lib, "OSMesaDestroyContext", &osm.destroy);
    sym(lib, "OSMesaMakeCurrent", &osm.make_current);
    sym(lib, "OSMesaGetProcAddress", &osm.get_proc_address);
    osm.ok = osm.create && osm.destroy && osm.make_current && osm.get_proc_address;
}

static lz_gl_proc get_proc(const char *name)
{
    return (lz_gl_proc)osm.get_proc_address(name);
}

static luz_status fail(char *err, size_t errsize, luz_status st, const char *msg)
{
    if (err && errsize)
        snprintf(err, errsize, "%s", msg);
    return st;
}

int lz_preview_have_osmesa(void) { return 1; }

luz_status lz_preview_osmesa_camera(const lz_scene *s, const lz_camera *cam, int w, int h,
                                    float *rgb_out, char *err, size_t errsize)
{
    if (err && errsize)
        err[0] = 0;
    if (!s || !cam || !rgb_out || w <= 0 || h <= 0)
        return fail(err, errsize, LUZ_ERR_INVALID_ARG, "lz_preview_osmesa: invalid argument");
    if (!s->committed)
        return fail(err, errsize, LUZ_ERR_BAD_STATE, "lz_preview_osmesa: scene not committed");
    if (w > 16384 || h > 16384)
        return fail(err, errsize, LUZ_ERR_UNSUPPORTED,
                    "the GL preview is limited to 16384 pixels a side");
    pthread_once(&osm_once, load_osmesa);
    if (!osm.ok)
        return fail(err, errsize, LUZ_ERR_UNSUPPORTED,
                    "the GL preview cannot load libOSMesa (Debian package libosmesa6)");
    OSMesaContext ctx = osm.create(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx)
        return fail(err, errsize, LUZ_ERR_IO, "OSMesa could not create a GL context");
    float *buf = malloc((size_t)w * (size_t)h * 4 * sizeof *buf);
    if (!buf) {
        osm.destroy(ctx);
        return fail(err, errsize, LUZ_ERR_NOMEM, "out of memory for the GL preview");
    }
    luz_status st = LUZ_OK;
    lz_gl gl;
    char msg[256];
    if (!osm.make_current(ctx, buf, GL_FLOAT, w, h)) {
        st = fail(err, errsize, LUZ_ERR_UNSUPPORTED,
                  "OSMesa cannot render into a float buffer of this size");
    } else if (!lz_gl_load(&gl, get_proc, msg, sizeof msg)) {
        st = fail(err, errsize, LUZ_ERR_IO, msg);
    } else if (!lz_gl_draw_scene(&gl, s, cam, w, h, err, errsize)) {
        st = fail(err, errsize, LUZ_ERR_NOMEM, "out of memory for the GL preview");
    } else if (gl.GetError() != GL_NO_ERROR) {
        st = fail(err, errsize, LUZ_ERR_IO, "the GL preview hit a GL error");
    } else {
        for (int y = 0; y < h; y++) {
            const float *src = buf + (size_t)(h - 1 - y) * (size_t)w * 4;
            float *dst = rgb_out + (size_t)y * (size_t)w * 3;
            for (int x = 0; x < w; x++) {
                dst[3 * x] = src[4 * x];
                dst[3 * x + 1] = src[4 * x + 1];
                dst[3 * x + 2] = src[4 * x + 2];
            }
        }
    }
    osm.make_current(NULL, NULL, GL_FLOAT, 0, 0);
    osm.destroy(ctx);
    free(buf);
    return st;
}

luz_status lz_preview_osmesa(const lz_scene *s, int w, int h, float *rgb_out, char *err,
                             size_t errsize)
{
    if (!s)
        return fail(err, errsize, LUZ_ERR_INVALID_ARG, "lz_preview_osmesa: NULL scene");
    return lz_preview_osmesa_camera(s, &s->camera, w, h, rgb_out, err, errsize);
}

#else
typedef int lz_preview_osmesa_absent; /* ISO C wants a declaration in every file */
#endif
