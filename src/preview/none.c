/* SPDX-License-Identifier: MIT */
/*
 * none.c - what the preview offers in any build: the help text, and the
 * answers of a build without OSMesa or GLFW (LUZ_ERR_UNSUPPORTED with the
 * Debian package that brings the library).
 */
#include <stdio.h>
#include <string.h>

#include "preview/preview.h"

const char lz_preview_help[] =
    "--preview-gl draws the scene with OpenGL's fixed-function pipeline (OSMesa,\n"
    "offscreen) instead of ray tracing it: POV-Ray's camera, lights (point,\n"
    "parallel, spotlight, fade) and finishes (ambient, diffuse, one Blinn-Phong\n"
    "highlight) lit per vertex with Gouraud shading (flat mesh faces flat).\n"
    "Shadows, reflection and refraction are absent by nature of a rasteriser\n"
    "(filter and transmit are drawn, but seen straight through, as with ior 1);\n"
    "brilliance is ignored, phong is approximated by a Blinn highlight, GL's 8\n"
    "lights and its clamping to 1 per vertex apply.\n"
    "--window shows the ray-traced image filling in coarse to fine; drag to orbit\n"
    "the camera around look_at (GL preview while dragging), R re-renders, S saves,\n"
    "Q or Esc quits; --watch re-renders when the scene file changes.\n";

void lz_window_opts_init(lz_window_opts *o)
{
    if (!o)
        return;
    memset(o, 0, sizeof *o);
    o->width = 640;
    o->height = 480;
    o->aa_threshold = 0.3;
    o->aa_depth = 3;
}

#if !LUZ_HAVE_OSMESA || !LUZ_HAVE_GLFW
static luz_status unsupported(char *err, size_t errsize, const char *msg)
{
    if (err && errsize)
        snprintf(err, errsize, "%s", msg);
    return LUZ_ERR_UNSUPPORTED;
}
#endif

#if !LUZ_HAVE_OSMESA
int lz_preview_have_osmesa(void) { return 0; }

luz_status lz_preview_osmesa_camera(const lz_scene *s, const lz_camera *cam, int w, int h,
                                    float *rgb_out, char *err, size_t errsize)
{
    (void)s, (void)cam, (void)w, (void)h, (void)rgb_out;
    return unsupported(err, errsize,
                       "the GL preview needs luz built with OSMesa (Debian package libosmesa6-dev)");
}

luz_status lz_preview_osmesa(const lz_scene *s, int w, int h, float *rgb_out, char *err,
                             size_t errsize)
{
    return lz_preview_osmesa_camera(s, NULL, w, h, rgb_out, err, errsize);
}
#endif

#if !LUZ_HAVE_GLFW
int lz_preview_have_window(void) { return 0; }

luz_status lz_preview_window(const lz_scene *s, const lz_window_opts *o, char *err,
                             size_t errsize)
{
    (void)s, (void)o;
    return unsupported(err, errsize,
                       "the window needs luz built with GLFW (Debian package libglfw3-dev)");
}
#endif
