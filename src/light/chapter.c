/* SPDX-License-Identifier: MIT */
/*
 * chapter.c - the illumination chapter's spot light, distant light and
 * stratified-jittered area-light sampling (issue 5; formulas in chapter.h).
 * luz-only: reached only by lights with chapter_spot, distant or
 * area_samples set, which POV-Ray scenes never set.
 */
#include "light/chapter.h"

#include <math.h>
#include <string.h>

#define CH_PI 3.14159265358979323846

double lz_chapter_spot_factor(const lz_light *l, lz_vec3 L)
{
    if (!l->chapter_spot)
        return 1.0;
    lz_vec3 axis = v3_sub(l->point_at, l->pos);
    double al = v3_len(axis);
    if (!(al > 0.0))
        return 0.0;
    /* cos(theta) between the axis and light -> point; L points from the point to the light. */
    double ct = -v3_dot(L, axis) / al;
    double cg = cos(l->spot_cutoff_deg * (CH_PI / 180.0));
    if (!(ct > 0.0) || ct < cg)
        return 0.0;
    return l->spot_exponent == 0.0 ? 1.0 : pow(ct, l->spot_exponent);
}

double lz_chapter_distant_dist(void) { return LZ_MAX_DISTANCE; }

static uint64_t mix(uint64_t z)
{
    /* splitmix64's finaliser */
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static double unit(uint64_t h) { return (double)(h >> 11) * (1.0 / 9007199254740992.0); }

void lz_chapter_stratified(int n, int k, uint32_t seed, uint64_t key, double *u, double *v)
{
    int nx = (int)floor(sqrt((double)n));
    if (nx < 1)
        nx = 1;
    int ny = n / nx;
    uint64_t h = mix(mix(key ^ ((uint64_t)seed << 32)) + (uint64_t)k * 0x9e3779b97f4a7c15ULL);
    double ju = unit(h), jv = unit(mix(h + 0x632be59bd9b4e019ULL));
    if (k < nx * ny) {
        int i = k % nx, j = k / nx;
        *u = (i + ju) / nx - 0.5;
        *v = (j + jv) / ny - 0.5;
    } else {
        *u = ju - 0.5;
        *v = jv - 0.5;
    }
}

static uint64_t point_key(lz_vec3 p, int light_index)
{
    uint64_t k[3];
    memcpy(&k[0], &p.x, sizeof k[0]);
    memcpy(&k[1], &p.y, sizeof k[1]);
    memcpy(&k[2], &p.z, sizeof k[2]);
    return mix(mix(mix(k[0]) ^ k[1]) ^ k[2]) ^ (uint64_t)light_index;
}

lz_rgb lz_chapter_area_shadow(lz_shadow_ctx *ctx, const lz_light *l, int light_index, lz_vec3 P,
                              lz_vec3 Lc, const lz_ilist *eye, lz_rgb lc)
{
    int n = l->area_samples;
    lz_vec3 a1 = l->axis1, a2 = l->axis2;
    if (l->orient) {
        /* an orthonormal pair across the direction to the light, |axis1| long (as light.c) */
        double len = v3_len(l->axis1);
        lz_vec3 helper = fabs(fabs(Lc.z) - 1.0) < 0.01 ? v3(0, 1, 0) : v3(0, 0, 1);
        a1 = v3_norm(v3_cross(Lc, helper));
        a2 = v3_scale(v3_norm(v3_cross(Lc, a1)), len);
        a1 = v3_scale(a1, len);
    }
    uint64_t key = point_key(P, light_index);
    lz_rgb sum = rgb(0, 0, 0);
    for (int k = 0; k < n; k++) {
        double u, v;
        lz_chapter_stratified(n, k, l->area_seed, key, &u, &v);
        if (l->circular) {
            /* Shirley's concentric map of the square onto the disc the axes span. */
            double a = 2.0 * u, b = 2.0 * v, r, phi;
            if (a == 0.0 && b == 0.0) {
                r = 0.0;
                phi = 0.0;
            } else if (fabs(a) > fabs(b)) {
                r = a;
                phi = (CH_PI / 4.0) * (b / a);
            } else {
                r = b;
                phi = CH_PI / 2.0 - (CH_PI / 4.0) * (a / b);
            }
            u = 0.5 * r * cos(phi);
            v = 0.5 * r * sin(phi);
        }
        lz_vec3 off = v3_add(v3_scale(a1, u), v3_scale(a2, v));
        lz_vec3 L;
        double dist;
        lz_light_ray(l, P, off, &L, &dist);
        sum = rgb_add(sum, lz_shadow_ray(ctx, P, L, dist, eye, lc));
    }
    return rgb_scale(sum, 1.0 / n);
}
