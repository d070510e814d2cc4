/* SPDX-License-Identifier: MIT */
/*
 * trace.h - the ray tree and the image scheduler.
 *
 * lz_trace_ray returns the colour of one ray as POV-Ray 3.7 computes it
 * (povray-semantics.md sections 2-7): local shading, then the reflected and
 * refracted children of the binary ray tree, cut at max_trace_level and
 * adc_bailout.  lz_render schedules rows over threads and writes disjoint
 * pixels, so the image is bit-identical for any thread count.
 */
#ifndef LZ_TRACE_TRACE_H
#define LZ_TRACE_TRACE_H

#include "luz.h"
#include "math/ray.h"
#include "scene/scene.h"

typedef struct lz_render_params {
    int width, height;
    int threads;         /* 0 = all cores */
    int antialias;       /* 0 off; 1 POV-Ray's method 1 */
    double aa_threshold; /* 0.3 */
    int aa_depth;        /* 3 */
    int jitter;          /* 1: luz's reproducible jitter */
    int (*progress)(void *user, int rows_done, int rows_total);
    void *user;
} lz_render_params;

/* Primary ray through the centre of pixel (x + dx, y + dy), dx, dy in [-0.5, 0.5] (section 1). */
lz_ray lz_camera_ray(const lz_camera *c, int width, int height, double x, double y);

/* Renders into rgb (3 floats a pixel, row-major from the top). */
luz_status lz_render(const lz_scene *s, const lz_render_params *p, float *rgb);

/* Colour of a primary ray (starts with the interiors that contain its origin). */
lz_rgb lz_trace_primary(const lz_scene *s, const lz_ray *r);

/* Writes the ray tree of pixel (x, y) as text through write(). */
luz_status lz_explain_pixel(const lz_scene *s, const lz_render_params *p, int x, int y,
                            void (*write)(void *user, const char *text), void *user);

#endif
