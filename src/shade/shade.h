/* SPDX-License-Identifier: MIT */
/*
 * shade.h - pigments and POV-Ray 3.7's finish terms, as pure functions.
 *
 * Nothing here traces rays: the tracer (trace/) hands in the ray direction
 * D, the normal N already flipped toward the viewer (povray-semantics.md
 * section 2.0), the unit direction L to a light and the light colour Lc
 * after attenuation and shadows, and gets back the colours POV-Ray adds
 * (sections 2.1-2.2, 3).  Keeping the terms separate lets --explain show
 * each one and lets the unit tests check each against hand-computed values.
 */
#ifndef LZ_SHADE_SHADE_H
#define LZ_SHADE_SHADE_H

#include "math/vec3.h"
#include "scene/scene.h"

/* POV-Ray's EPSILON (backend/frame.h): the cut-offs of sections 2.1, 2.2, 4.1. */
#define LZ_EPSILON 1e-10
#define LZ_PI 3.14159265358979323846

/* Pigment colour (rgb, filter, transmit) at a world point (section 3; checker). */
lz_colour lz_pigment_eval(const lz_pigment *p, lz_vec3 p_world);

/* The checker pattern's value, 0 or 1, at a point in pattern space. */
int lz_checker_value(lz_vec3 p_pattern);

/* att = 1 - f - t, the opacity that scales ambient, emission and diffuse (section 2.1). */
static inline double lz_colour_opacity(const lz_colour *c) { return 1.0 - c->f - c->t; }
/* fil = C*f + t per channel, what passes through the surface (section 3). */
static inline lz_rgb lz_colour_transm(const lz_colour *c)
{
    return rgb(c->r * c->f + c->t, c->g * c->f + c->t, c->b * c->f + c->t);
}
static inline lz_rgb lz_colour_rgb(const lz_colour *c) { return rgb(c->r, c->g, c->b); }

/*
 * POV-Ray's empirical Fresnel term used by `metallic` (sections 2.1, 2.2):
 * x = acos(cosang)/(pi/2), F = clamp(0.014567225/(x-1.12)^2 - 0.011612903, 0, 1).
 */
double lz_metallic_fresnel(double cosang);

/* Ambient + emission of one layer: C*ambient*ambient_light*att + C*emission*att. */
lz_rgb lz_shade_ambient(const lz_finish *f, lz_rgb C, double att, lz_rgb ambient_light);

/*
 * Diffuse intensity for one light: diffuse*|N.L|^brilliance*att (the power
 * only when brilliance != 1); backside uses the backside diffuse.  The
 * caller multiplies by C*Lc.
 */
double lz_shade_diffuse(const lz_finish *f, double ndotl, double att, int backside);

/* Phong intensity: phong*(R.L)^phong_size with R the mirrored view ray, 0 when R.L <= 0
 * and, for phong_size >= 60, when R.L <= 0.0008 (section 2.1 step 5). */
double lz_shade_phong(const lz_finish *f, lz_vec3 D, lz_vec3 N, lz_vec3 L);

/* Specular intensity: specular*c^(1/roughness), c = (H.N)/|H|, H = (L - D)/2 (step 6). */
double lz_shade_specular(const lz_finish *f, lz_vec3 D, lz_vec3 N, lz_vec3 L);

/* Highlight colour for an intensity: Lc, or Lc*(1 + m(1-F)(C-1)) when metallic (step 7). */
lz_rgb lz_shade_highlight_colour(const lz_finish *f, double intensity, lz_rgb Lc, lz_rgb C,
                                 double ndotl);

/*
 * Everything one light adds at a hit (section 2.1 steps 4-7), given the
 * light colour after attenuation and shadows.  fill: a shadowless light
 * (no highlights).  backside: lit from behind through `diffuse a, b`.
 * The luz-only chapter highlight models are used when f->specular_model
 * is not LZ_SPECULAR_POV; dist (the distance to the light) is used only by
 * Romney's model.
 */
void lz_shade_light(const lz_finish *f, lz_rgb C, double att, lz_vec3 D, lz_vec3 N, lz_vec3 L,
                    double dist, lz_rgb Lc, int fill, int backside, lz_rgb *diffuse,
                    lz_rgb *highlight);

/*
 * luz-only chapter highlight term k_s * f_s (issue 5): Phong (R.V)^n with
 * R = 2N(N.L) - L, Blinn (N.H)^n with H the unit bisector of L and V, Romney
 * (N.L)^2/d^4 with d the distance to the light in scene units.  V = -D.
 */
double lz_shade_chapter_highlight(const lz_finish *f, lz_vec3 D, lz_vec3 N, lz_vec3 L,
                                  double dist);

/*
 * Reflectivity of a hit (section 2.2): *refl gets the colour that multiplies
 * the reflected ray's colour and *weight is multiplied by the reflection
 * weight factor.  cosi = -D.N; rel_ior is the relative ior of section 4.4
 * (used with fresnel only); C is the pigment rgb (reflection metallic).
 */
void lz_shade_reflectivity(const lz_finish *f, double cosi, double rel_ior, lz_rgb C,
                           lz_rgb *refl, double *weight);

/* conserve_energy: the factor min(1, 1 - refl) per channel on the transmission (section 2.2). */
lz_rgb lz_shade_conserve(lz_rgb refl);

#endif
