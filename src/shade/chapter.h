/* SPDX-License-Identifier: MIT */
/*
 * chapter.h - the illumination chapter's own local model and Fresnel physics
 * (issue 5), luz-only: none of it is reached by a POV-Ray scene, whose
 * finishes keep specular_model LZ_SPECULAR_POV and every chapter flag off.
 *
 * Local model, per light i (the chapter's equation):
 *     I = k_a * sum_i I_a,i + sum_i f_at,i * I_i * [k_d (N.L_i) + k_s f_s(V, L_i, N)]
 * with f_s one of
 *     Phong   (R.V)^n, R = 2N(N.L) - L
 *     Blinn   (N.H)^n, H = normalize(L + V); n may be given as the angle beta at
 *             which the highlight falls to half: n = -ln 2 / ln(cos beta)
 *     Romney  (N.L)^2 / d^4, d the distance from the surface point to the light
 *             in scene units (so a light 2 units away gives 1/16 of one 1 unit away)
 * The diffuse term is POV-Ray's (k_d |N.L|^brilliance, brilliance 1 in the
 * chapter), the highlight is untinted (light colour times k_s f_s).
 *
 * Fresnel: exact unpolarised reflectance (mean of the s and p terms) for
 * dielectrics, with total internal reflection when n_i sin(theta_i) / n_t > 1,
 * and for conductors from a complex index n + i k per colour channel.
 */
#ifndef LZ_SHADE_CHAPTER_H
#define LZ_SHADE_CHAPTER_H

#include "math/vec3.h"
#include "scene/scene.h"

struct lz_ilist;

/* ---- Fresnel ---- */

/*
 * Dielectric reflectance for light arriving with cos_i = cos(theta_i) >= 0
 * from a medium of index n_i onto one of index n_t: the mean of
 * Rs = ((n_i c_i - n_t c_t)/(n_i c_i + n_t c_t))^2 and
 * Rp = ((n_t c_i - n_i c_t)/(n_t c_i + n_i c_t))^2.  1 under total internal
 * reflection.  rs/rp (may be NULL) get the two polarised terms.
 */
double lz_fresnel_dielectric(double cos_i, double n_i, double n_t, double *rs, double *rp);

/*
 * Transmittance computed independently from the transmission amplitudes
 * t_s = 2 n_i c_i/(n_i c_i + n_t c_t), t_p = 2 n_i c_i/(n_t c_i + n_i c_t):
 * T = (n_t c_t)/(n_i c_i) * (|t_s|^2 + |t_p|^2)/2; 0 under total internal
 * reflection.  Only for the energy-conservation test (R + T = 1).
 */
double lz_fresnel_transmittance(double cos_i, double n_i, double n_t);

/* Conductor reflectance from air onto a metal of complex index n + i k (exact, unpolarised). */
double lz_fresnel_conductor(double cos_i, double n, double k);

/* Per channel: lz_fresnel_conductor with (cond_n, cond_k) of the finish. */
lz_rgb lz_fresnel_conductor_rgb(double cos_i, lz_rgb n, lz_rgb k);

/* Blinn's exponent from the half-intensity angle beta (degrees): -ln 2 / ln(cos beta). */
double lz_chapter_blinn_exponent(double beta_deg);

/* ---- local model ---- */

/* The chapter's highlight term f_s (without k_s) for unit V (to the eye), N, L; d: distance to the light. */
double lz_chapter_fs(lz_specular_model m, double n, lz_vec3 V, lz_vec3 N, lz_vec3 L, double d);

/* 1 if the finish uses the chapter's local model instead of POV-Ray's highlights. */
static inline int lz_chapter_local(const lz_finish *f)
{
    return f->specular_model != LZ_SPECULAR_POV || f->ks_fresnel;
}

/*
 * One light's contribution with the chapter model (replaces lz_shade_light
 * for lz_chapter_local finishes): diffuse as POV-Ray's, highlight
 * Lc * k_s * f_s, with k_s the Fresnel reflectance at the light's incidence
 * angle when ks_fresnel (ior: ks_fresnel_ior, or the object's ior when 0).
 */
void lz_chapter_shade_light(const lz_finish *f, lz_rgb C, double att, lz_vec3 D, lz_vec3 N,
                            lz_vec3 L, double dist, double object_ior, lz_rgb Lc, int fill,
                            int backside, lz_rgb *diffuse, lz_rgb *highlight);

/* k_a * sum_i I_a,i over the scene's lights (per-light ambient), times C and att. */
lz_rgb lz_chapter_light_ambient(const lz_scene *s, const lz_finish *f, lz_rgb C, double att);

/* Derived values: ks_rule sets k_s = 1 - k_d.  Called when a finish is complete. */
void lz_chapter_finish_resolve(lz_finish *f);

/*
 * Indices on both sides of a hit, from the ray's interior list, as the
 * transmitted child would see them (section 4.3; not POV-Ray's relative-ior
 * bug of 4.4): *n_i the medium the ray travels in, *n_t the one beyond.
 */
void lz_chapter_indices(const struct lz_ilist *il, const lz_interior *in, double *n_i,
                        double *n_t);

/*
 * fresnel_split: replaces the POV-Ray reflectivity of a hit by the exact
 * Fresnel reflectance (conductor: per channel) and returns in *ft the
 * factor F_t = 1 - F_r for the transmitted child.  weight: the incoming
 * ray's weight; *rw gets the reflected child's.
 */
void lz_chapter_fresnel_split(const lz_finish *f, double cosi, const struct lz_ilist *il,
                              const lz_interior *in, double weight, lz_rgb *refl, double *rw,
                              double *ft);

#endif
