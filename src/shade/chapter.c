/* SPDX-License-Identifier: MIT */
/*
 * chapter.c - the illumination chapter's local model (Phong, Blinn, Romney
 * highlights, per-light ambient, the k_d + k_s = 1 rule, k_s from Fresnel)
 * and exact Fresnel reflectance for dielectrics and conductors (issue 5).
 * luz-only; the formulas are in chapter.h.  POV-Ray's own finish terms are
 * in finish.c (povray-semantics.md section 2) and are not touched here.
 */
#include "shade/chapter.h"

#include <complex.h>
#include <math.h>

#include "light/light.h"
#include "shade/shade.h"

/* cos(theta_t) by Snell's law, or -1 under total internal reflection. */
static double cos_transmitted(double cos_i, double n_i, double n_t)
{
    double s = n_i / n_t;
    double sin2_t = s * s * (1.0 - cos_i * cos_i);
    if (sin2_t > 1.0)
        return -1.0;
    return sqrt(1.0 - sin2_t);
}

double lz_fresnel_dielectric(double cos_i, double n_i, double n_t, double *rs, double *rp)
{
    if (cos_i < 0.0)
        cos_i = -cos_i;
    if (cos_i > 1.0)
        cos_i = 1.0;
    double c_t = cos_transmitted(cos_i, n_i, n_t);
    double s, p;
    if (c_t < 0.0) {
        s = p = 1.0; /* total internal reflection: n_i sin(theta_i) / n_t > 1 */
    } else {
        double a = (n_i * cos_i - n_t * c_t) / (n_i * cos_i + n_t * c_t);
        double b = (n_t * cos_i - n_i * c_t) / (n_t * cos_i + n_i * c_t);
        s = a * a;
        p = b * b;
    }
    if (rs)
        *rs = s;
    if (rp)
        *rp = p;
    return 0.5 * (s + p);
}

double lz_fresnel_transmittance(double cos_i, double n_i, double n_t)
{
    if (cos_i < 0.0)
        cos_i = -cos_i;
    double c_t = cos_transmitted(cos_i, n_i, n_t);
    if (c_t < 0.0 || !(cos_i > 0.0))
        return 0.0;
    double ts = 2.0 * n_i * cos_i / (n_i * cos_i + n_t * c_t);
    double tp = 2.0 * n_i * cos_i / (n_t * cos_i + n_i * c_t);
    return (n_t * c_t) / (n_i * cos_i) * 0.5 * (ts * ts + tp * tp);
}

double lz_fresnel_conductor(double cos_i, double n, double k)
{
    if (cos_i < 0.0)
        cos_i = -cos_i;
    if (cos_i > 1.0)
        cos_i = 1.0;
    /* eta = n + ik relative to air; cos(theta_t) = sqrt(1 - sin^2(theta_i) / eta^2), the
     * principal root (its imaginary part makes the wave decay into the metal). */
    double complex eta = n + k * I;
    double complex ct = csqrt(1.0 - (1.0 - cos_i * cos_i) / (eta * eta));
    double complex rs = (cos_i - eta * ct) / (cos_i + eta * ct);
    double complex rp = (eta * cos_i - ct) / (eta * cos_i + ct);
    double s = creal(rs * conj(rs)), p = creal(rp * conj(rp));
    double F = 0.5 * (s + p);
    return F < 0.0 ? 0.0 : F > 1.0 ? 1.0 : F;
}

lz_rgb lz_fresnel_conductor_rgb(double cos_i, lz_rgb n, lz_rgb k)
{
    return rgb(lz_fresnel_conductor(cos_i, n.r, k.r), lz_fresnel_conductor(cos_i, n.g, k.g),
               lz_fresnel_conductor(cos_i, n.b, k.b));
}

double lz_chapter_blinn_exponent(double beta_deg)
{
    double c = cos(beta_deg * (LZ_PI / 180.0));
    if (!(c > 0.0 && c < 1.0))
        return 0.0; /* beta 0 or >= 90: no usable exponent; the parser rejects these */
    return -log(2.0) / log(c);
}

double lz_chapter_fs(lz_specular_model m, double n, lz_vec3 V, lz_vec3 N, lz_vec3 L, double d)
{
    double ndotl = v3_dot(N, L), c;
    switch (m) {
    case LZ_SPECULAR_PHONG: {
        lz_vec3 R = v3_sub(v3_scale(N, 2.0 * ndotl), L);
        c = v3_dot(R, V);
        break;
    }
    case LZ_SPECULAR_BLINN: {
        lz_vec3 H = v3_add(L, V);
        double hl = v3_len(H);
        if (!(hl > 0.0))
            return 0.0;
        c = v3_dot(N, H) / hl;
        break;
    }
    case LZ_SPECULAR_ROMNEY:
        /* d in scene units, as the chapter writes it: no reference distance. */
        if (!(ndotl > 0.0) || !(d > 0.0))
            return 0.0;
        return ndotl * ndotl / (d * d * d * d);
    default:
        return 0.0;
    }
    if (!(c > 0.0))
        return 0.0;
    return pow(c, n);
}

void lz_chapter_shade_light(const lz_finish *f, lz_rgb C, double att, lz_vec3 D, lz_vec3 N,
                            lz_vec3 L, double dist, double object_ior, lz_rgb Lc, int fill,
                            int backside, lz_rgb *diffuse, lz_rgb *highlight)
{
    double ndotl = v3_dot(N, L);
    *diffuse = rgb_scale(rgb_mul(C, Lc), lz_shade_diffuse(f, ndotl, att, backside));
    *highlight = rgb(0, 0, 0);
    if (fill || backside)
        return;
    /* Polished surface: k_s is the reflectance at the light's incidence angle (per
     * channel for a conductor, which tints its highlight like a metal's). */
    lz_rgb ks = rgb(f->ks, f->ks, f->ks);
    if (f->ks_fresnel) {
        if (f->conductor) {
            ks = lz_fresnel_conductor_rgb(ndotl, f->cond_n, f->cond_k);
        } else {
            double ior = f->ks_fresnel_ior > 0.0 ? f->ks_fresnel_ior : object_ior;
            double F = lz_fresnel_dielectric(ndotl, 1.0, ior, NULL, NULL);
            ks = rgb(F, F, F);
        }
    }
    if (!(rgb_max3(ks) > 0.0))
        return;
    lz_specular_model m = f->specular_model == LZ_SPECULAR_POV ? LZ_SPECULAR_BLINN
                                                               : f->specular_model;
    double fs = lz_chapter_fs(m, f->kn, v3_neg(D), N, L, dist);
    if (fs > 0.0)
        *highlight = rgb_scale(rgb_mul(Lc, ks), fs);
}

lz_rgb lz_chapter_light_ambient(const lz_scene *s, const lz_finish *f, lz_rgb C, double att)
{
    lz_rgb sum = rgb(0, 0, 0);
    for (size_t i = 0; i < s->nlights; i++)
        sum = rgb_add(sum, s->lights[i].ambient);
    return rgb_scale(rgb_mul(rgb_mul(C, f->ambient), sum), att);
}

void lz_chapter_finish_resolve(lz_finish *f)
{
    if (f->ks_rule)
        f->ks = 1.0 - f->diffuse;
    if (f->ks_fresnel && f->ks == 0.0)
        f->ks = 1.0; /* so the tracer's "has highlights" test sees the finish as lit */
}

void lz_chapter_indices(const lz_ilist *il, const lz_interior *in, double *n_i, double *n_t)
{
    /* The same cases as the transmitted child (trace/raytree.c, section 4.3). */
    if (il->n == 0) {
        *n_i = 1.0;
        *n_t = in->ior;
    } else if (il->v[il->n - 1] == in) {
        *n_i = in->ior;
        *n_t = il->n >= 2 ? il->v[il->n - 2]->ior : 1.0;
    } else if (lz_ilist_find(il, in) >= 0) {
        *n_i = *n_t = 1.0; /* leaving an overlap: the tracer goes straight on */
    } else {
        *n_i = il->v[il->n - 1]->ior;
        *n_t = in->ior;
    }
}

void lz_chapter_fresnel_split(const lz_finish *f, double cosi, const lz_ilist *il,
                              const lz_interior *in, double weight, lz_rgb *refl, double *rw,
                              double *ft)
{
    if (f->conductor) {
        *refl = lz_fresnel_conductor_rgb(cosi, f->cond_n, f->cond_k);
        *ft = 0.0;
    } else {
        double n_i, n_t;
        lz_chapter_indices(il, in, &n_i, &n_t);
        double F = lz_fresnel_dielectric(cosi, n_i, n_t, NULL, NULL);
        *refl = rgb(F, F, F);
        *ft = 1.0 - F;
    }
    *rw = weight * rgb_max3(*refl);
}
