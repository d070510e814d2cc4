/* SPDX-License-Identifier: MIT */
/*
 * finish.c - POV-Ray 3.7's finish terms (povray-semantics.md sections 2.1
 * and 2.2; trace.cpp ComputeDiffuseColour, ComputePhongColour,
 * ComputeSpecularColour, ComputeReflectivity).  All in double precision.
 */
#include "shade/shade.h"

#include <math.h>

/* Cut used by POV-Ray for sharp Phong highlights ("rgs" in trace.cpp): with
 * phong_size >= 60 a cosine at or below this gives no highlight at all. */
#define PHONG_SIZE_CUT 60.0
#define PHONG_COS_CUT 0.0008

double lz_metallic_fresnel(double cosang)
{
    if (cosang > 1.0)
        cosang = 1.0;
    else if (cosang < -1.0)
        cosang = -1.0;
    double x = fabs(acos(cosang)) / (LZ_PI / 2.0);
    double F = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
    return F < 0.0 ? 0.0 : F > 1.0 ? 1.0 : F;
}

lz_rgb lz_shade_ambient(const lz_finish *f, lz_rgb C, double att, lz_rgb ambient_light)
{
    lz_rgb a = rgb_scale(rgb_mul(rgb_mul(C, f->ambient), ambient_light), att);
    return rgb_add(a, rgb_scale(rgb_mul(C, f->emission), att));
}

double lz_shade_diffuse(const lz_finish *f, double ndotl, double att, int backside)
{
    double k = backside ? f->diffuse_back : f->diffuse;
    if (k <= 0.0)
        return 0.0;
    double c = fabs(ndotl);
    double intensity = f->brilliance != 1.0 ? pow(c, f->brilliance) : c;
    return intensity * k * att;
}

double lz_shade_phong(const lz_finish *f, lz_vec3 D, lz_vec3 N, lz_vec3 L)
{
    if (!(f->phong > 0.0))
        return 0.0;
    /* R = D - 2(D.N)N mirrors the view ray; c = R.L (section 2.1 step 5). */
    lz_vec3 R = v3_madd(D, N, -2.0 * v3_dot(D, N));
    double c = v3_dot(R, L);
    if (!(c > 0.0))
        return 0.0;
    if (f->phong_size < PHONG_SIZE_CUT || c > PHONG_COS_CUT)
        return f->phong * pow(c, f->phong_size);
    return 0.0;
}

double lz_shade_specular(const lz_finish *f, lz_vec3 D, lz_vec3 N, lz_vec3 L)
{
    if (!(f->specular > 0.0))
        return 0.0;
    /* H = (-D + L)/2, POV-Ray's VHalf of the reversed eye ray and L. */
    lz_vec3 H = v3_scale(v3_sub(L, D), 0.5);
    double hl = v3_len(H);
    if (!(hl > 0.0))
        return 0.0;
    double c = v3_dot(H, N) / hl;
    if (!(c > 0.0))
        return 0.0;
    return f->specular * pow(c, f->roughness_exp);
}

lz_rgb lz_shade_highlight_colour(const lz_finish *f, double intensity, lz_rgb Lc, lz_rgb C,
                                 double ndotl)
{
    if (f->metallic > 0.0) {
        double k = f->metallic * (1.0 - lz_metallic_fresnel(ndotl));
        lz_rgb tint = rgb(1.0 + k * (C.r - 1.0), 1.0 + k * (C.g - 1.0), 1.0 + k * (C.b - 1.0));
        return rgb_scale(rgb_mul(Lc, tint), intensity);
    }
    return rgb_scale(Lc, intensity);
}

double lz_shade_chapter_highlight(const lz_finish *f, lz_vec3 D, lz_vec3 N, lz_vec3 L,
                                  double dist)
{
    lz_vec3 V = v3_neg(D);
    double ndotl = v3_dot(N, L), c;
    if (!(f->ks > 0.0))
        return 0.0;
    switch (f->specular_model) {
    case LZ_SPECULAR_PHONG: {
        lz_vec3 R = v3_sub(v3_scale(N, 2.0 * ndotl), L);
        c = v3_dot(R, V);
        break;
    }
    case LZ_SPECULAR_BLINN:
        c = v3_dot(N, v3_norm(v3_add(L, V)));
        break;
    case LZ_SPECULAR_ROMNEY:
        /* Not a power law: (N.L)^2 / d^4, so it falls off with the light's distance. */
        if (!(dist > 0.0) || !(ndotl > 0.0))
            return 0.0;
        return f->ks * (ndotl * ndotl) / (dist * dist * dist * dist);
    default:
        return 0.0;
    }
    if (!(c > 0.0))
        return 0.0;
    return f->ks * pow(c, f->kn);
}

void lz_shade_light(const lz_finish *f, lz_rgb C, double att, lz_vec3 D, lz_vec3 N, lz_vec3 L,
                    double dist, lz_rgb Lc, int fill, int backside, lz_rgb *diffuse,
                    lz_rgb *highlight)
{
    double ndotl = v3_dot(N, L);
    *diffuse = rgb_scale(rgb_mul(C, Lc), lz_shade_diffuse(f, ndotl, att, backside));
    *highlight = rgb(0, 0, 0);
    if (fill || backside)
        return;
    if (f->specular_model != LZ_SPECULAR_POV) {
        double i = lz_shade_chapter_highlight(f, D, N, L, dist);
        if (i > 0.0)
            *highlight = rgb_scale(Lc, i);
        return;
    }
    /* Phong first, then specular, each with its own metallic tint (section 2.1). */
    if (f->phong > 0.0) {
        double i = lz_shade_phong(f, D, N, L);
        *highlight = rgb_add(*highlight, lz_shade_highlight_colour(f, i, Lc, C, ndotl));
    }
    if (f->specular > 0.0) {
        double i = lz_shade_specular(f, D, N, L);
        *highlight = rgb_add(*highlight, lz_shade_highlight_colour(f, i, Lc, C, ndotl));
    }
}

void lz_shade_reflectivity(const lz_finish *f, double cosi, double rel_ior, lz_rgb C,
                           lz_rgb *refl, double *weight)
{
    const lz_rgb mx = f->refl_max, mn = f->refl_min;
    if (!f->refl_fresnel) {
        double wmax = rgb_max3(mx), wmin = rgb_max3(mn);
        *weight *= wmax > wmin ? wmax : wmin;
        double frac;
        if (fabs(f->refl_falloff - 1.0) > LZ_EPSILON)
            frac = pow(1.0 - cosi, f->refl_falloff);
        else
            frac = 1.0 - cosi;
        if (fabs(frac) < LZ_EPSILON)
            *refl = mn;
        else if (fabs(frac - 1.0) < LZ_EPSILON)
            *refl = mx;
        else
            *refl = rgb_add(rgb_scale(mx, frac), rgb_scale(mn, 1.0 - frac));
    } else {
        /* Unpolarised Fresnel with g^2 = n^2 + c^2 - 1 (section 2.2). */
        double c = cosi, sqx = rel_ior * rel_ior + c * c - 1.0;
        if (sqx > 0.0) {
            double g = sqrt(sqx);
            double F = 0.5 * ((g - c) * (g - c)) / ((g + c) * (g + c));
            double a = c * (g + c) - 1.0, b = c * (g - c) + 1.0;
            F *= 1.0 + (a * a) / (b * b);
            F = F < 0.0 ? 0.0 : F > 1.0 ? 1.0 : F;
            *refl = rgb_add(rgb_scale(mx, F), rgb_scale(mn, 1.0 - F));
        } else {
            *refl = mx;
        }
        *weight *= rgb_max3(*refl);
    }
    if (f->refl_metallic != 0.0) {
        double k = f->refl_metallic * (1.0 - lz_metallic_fresnel(cosi));
        refl->r *= 1.0 + k * (C.r - 1.0);
        refl->g *= 1.0 + k * (C.g - 1.0);
        refl->b *= 1.0 + k * (C.b - 1.0);
    }
}

lz_rgb lz_shade_conserve(lz_rgb refl)
{
    return rgb(refl.r > 0.0 ? 1.0 - refl.r : 1.0, refl.g > 0.0 ? 1.0 - refl.g : 1.0,
               refl.b > 0.0 ? 1.0 - refl.b : 1.0);
}
