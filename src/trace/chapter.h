/* SPDX-License-Identifier: MIT */
/*
 * chapter.h - the local colour of a flat- or Gouraud-tonalized mesh hit
 * (issue 5; the modes and their shadows are described in geom/chapter.h).
 */
#ifndef LZ_TRACE_CHAPTER_H
#define LZ_TRACE_CHAPTER_H

#include "trace/raytree.h"

/*
 * Ambient, emission and every light's diffuse and highlight for the hit,
 * evaluated at the triangle's centroid (flat) or at its vertices and
 * interpolated (gouraud).  Replaces the per-pixel local colour; the caller
 * still adds transmission and reflection.
 */
lz_rgb lz_chapter_tonal_local(lz_tracer *t, const lz_ray *r, const lz_ilist *il,
                              const lz_hit *h, lz_vec3 P);

/* The local colour at one point with one normal (N facing the viewer at eye). */
lz_rgb lz_chapter_local_at(lz_tracer *t, const lz_object *o, lz_vec3 Q, lz_vec3 N, lz_vec3 eye,
                           const lz_ilist *il);

#endif
