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
 */
#if LUZ_HAVE_OSMESA

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "preview/gldraw.h"
#include "preview/preview.h"

static lz_gl_proc get_proc(const char *name)
{
    return (lz_gl_proc)OSMesaGetProcAddress(name);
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
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx)
        return fail(err, errsize, LUZ_ERR_IO, "OSMesa could not create a GL context");
    float *buf = malloc((size_t)w * (size_t)h * 4 * sizeof *buf);
    if (!buf) {
        OSMesaDestroyContext(ctx);
        return fail(err, errsize, LUZ_ERR_NOMEM, "out of memory for the GL preview");
    }
    luz_status st = LUZ_OK;
    lz_gl gl;
    char msg[256];
    if (!OSMesaMakeCurrent(ctx, buf, GL_FLOAT, w, h)) {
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
    OSMesaMakeCurrent(NULL, NULL, GL_FLOAT, 0, 0);
    OSMesaDestroyContext(ctx);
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
