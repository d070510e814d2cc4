/* SPDX-License-Identifier: MIT */
/*
 * chapter.h - the illumination chapter's light sources (issue 5), luz-only:
 *
 *  - spot: I cos^c(theta) for theta in [0, gamma], 0 outside, theta the angle
 *    between the spot axis (point_at - location) and the direction from the
 *    light to the point, gamma the cone's half-angle (OpenGL's cut-off).
 *    Replaces POV-Ray's radius/falloff/tightness, which it does not combine with.
 *  - distant: the chapter's constant-luminance source: the direction
 *    location - point_at everywhere, the same intensity everywhere, shadows
 *    from anything along that direction out to infinity.  POV-Ray's
 *    `parallel` differs: its shadow rays stop at the plane through
 *    `location`, so objects behind that plane cast no shadow, and fade and
 *    spot factors still apply with the distance to that plane.
 *  - stratified-jittered area sampling: area_samples N rays per shading
 *    point, N split into nx*ny strata of the light's rectangle (nx =
 *    floor(sqrt N), ny = floor(N/nx)) each jittered once, plus N - nx*ny rays
 *    jittered over the whole light; the jitter is a hash of area_seed, the
 *    shading point and the sample index, so renders are reproducible and
 *    thread-independent, and penumbrae converge without grid banding;
 *    `circular` maps the square samples onto the disc, `orient` turns the light to
 *    face the shading point; `adaptive` and `jitter` do not apply.
 * Attenuation kinds (atten_kind: none, 1/d^2, min(1/(c1 + c2 d + c3 d^2), 1))
 * are in light.c's lz_light_attenuation.
 */
#ifndef LZ_LIGHT_CHAPTER_H
#define LZ_LIGHT_CHAPTER_H

#include "light/light.h"

/* The chapter spot factor cos^c(theta) inside gamma (1 for non-chapter lights). */
double lz_chapter_spot_factor(const lz_light *l, lz_vec3 L);

/* Shadow-ray length of a distant light: as far as the tracer looks. */
double lz_chapter_distant_dist(void);

/*
 * The k-th of n stratified-jittered sample positions in [-0.5, 0.5)^2 for a
 * seed and a 64-bit point key (see above).
 */
void lz_chapter_stratified(int n, int k, uint32_t seed, uint64_t key, double *u, double *v);

/*
 * Visibility-weighted colour for an area light with area_samples > 0; L: the
 * unit direction to the light's centre (for `orient`, which turns the axes
 * to face P as POV-Ray's orient does, both |axis1| long).
 */
lz_rgb lz_chapter_area_shadow(lz_shadow_ctx *ctx, const lz_light *l, int light_index, lz_vec3 P,
                              lz_vec3 L, const lz_ilist *eye, lz_rgb lc);

#endif
