/* SPDX-License-Identifier: MIT */
/*
 * light.c - light direction, attenuation and area-light averaging
 * (povray-semantics.md section 5; POV-Ray's ComputeOneWhiteLightRay,
 * Attenuate_Light and TraceAreaLightSubsetShadowRay).
 */
#include "light/light.h"
#include "light/chapter.h" /* luz-only chapter hooks (issue 5) */

#include <math.h>
#include <string.h>

/* POV-Ray's EPSILON. */
#define EPS 1e-10
/* Adjacent area-light corners differing by more than this (sum of |dRGB|)
 * force a subdivision whatever `adaptive` says (trace.cpp). */
#define AREA_CORNER_DIFF 0.1
/* `orient` switches the helper axis from z to y when |L.z| is this close to 1. */
#define ORIENT_VERTICAL 0.01
/* `circular` shifts every grid coordinate by this before mapping the square to a disc, so
 * the centre sample of an odd grid does not divide 0 by 0 (POV-Ray's value). */
#define CIRCULAR_SHIFT 0.001

static lz_vec3 light_axis(const lz_light *l)
{
    return v3_norm(v3_sub(l->point_at, l->pos));
}

void lz_light_ray(const lz_light *l, lz_vec3 P, lz_vec3 offset, lz_vec3 *L, double *dist)
{
    lz_vec3 centre = v3_add(l->pos, offset);
    lz_vec3 d = v3_sub(centre, P);
    double len = v3_len(d);
    lz_vec3 dir = len > 0.0 ? v3_scale(d, 1.0 / len) : d;
    if (lz_light_is_parallel(l)) {
        if (l->area) {
            lz_vec3 v1 = v3_norm(v3_sub(centre, l->point_at));
            len *= v3_dot(v1, dir);
            dir = v1;
        } else {
            lz_vec3 a = light_axis(l);
            len *= -v3_dot(a, dir);
            dir = v3_neg(a);
        }
    }
    *L = dir;
    *dist = len;
    if (l->distant) /* luz-only chapter hook (issue 5): light/chapter.c */
        *dist = lz_chapter_distant_dist();
}

double lz_light_smoothstep(double lo, double hi, double x)
{
    if (x < lo)
        return 0.0;
    if (x >= hi)
        return 1.0;
    double p = (x - lo) / (hi - lo);
    return (3.0 - 2.0 * p) * p * p;
}

double lz_light_spot_factor(const lz_light *l, lz_vec3 L)
{
    if (l->kind != LZ_LIGHT_SPOT)
        return 1.0;
    /* ct = cos of the angle between the axis and pos->P (L points back to the light). */
    double ct = -v3_dot(L, light_axis(l));
    if (!(ct > 0.0))
        return 0.0;
    double f = pow(ct, l->tightness);
    double cr = cos(l->radius_deg * (3.14159265358979323846 / 180.0));
    double cf = cos(l->falloff_deg * (3.14159265358979323846 / 180.0));
    if (cr > 0.0 && ct < cr)
        f *= lz_light_smoothstep(cf, cr, ct);
    return f;
}

double lz_light_fade_factor(const lz_light *l, double dist)
{
    if (l->fade_power > 0.0 && fabs(l->fade_distance) >= EPS)
        return 2.0 / (1.0 + pow(dist / l->fade_distance, l->fade_power));
    return 1.0;
}

double lz_light_attenuation(const lz_light *l, lz_vec3 L, double dist)
{
    double a = lz_light_spot_factor(l, L);
    if (a > 0.0)
        a *= lz_light_fade_factor(l, dist);
    /* luz-only chapter attenuation (issue 5); atten_kind 0 is POV-Ray's none. */
    if (l->atten_kind == 1 && dist > 0.0) {
        a /= dist * dist;
    } else if (l->atten_kind == 2) {
        double q = l->c1 + l->c2 * dist + l->c3 * dist * dist;
        a *= q > 1.0 ? 1.0 / q : 1.0;
    }
    if (l->chapter_spot) /* luz-only chapter hook (issue 5): light/chapter.c */
        a *= lz_chapter_spot_factor(l, L);
    return a;
}

/* ---- area lights ---- */

static double colour_distance(lz_rgb a, lz_rgb b)
{
    return fabs(a.r - b.r) + fabs(a.g - b.g) + fabs(a.b - b.b);
}

typedef struct area_state {
    int n1, n2, adaptive;
    lz_area_sample_fn sample;
    void *user;
    lz_rgb *grid;
    unsigned char *done;
} area_state;

/* One region [u1,u2]x[v1,v2] at a level: mean of its corners or of its quadrants. */
static lz_rgb area_region(const area_state *st, int u1, int v1, int u2, int v2, int level)
{
    lz_rgb c[4];
    for (int i = 0; i < 4; i++) {
        int u = (i & 1) ? u2 : u1, v = (i & 2) ? v2 : v1;
        int k = u * st->n2 + v;
        if (!st->done[k]) {
            st->grid[k] = st->sample(st->user, u, v);
            st->done[k] = 1;
        }
        c[i] = st->grid[k];
    }
    if ((u2 - u1 > 1) || (v2 - v1 > 1)) {
        if (level < st->adaptive || colour_distance(c[0], c[1]) > AREA_CORNER_DIFF ||
            colour_distance(c[1], c[3]) > AREA_CORNER_DIFF ||
            colour_distance(c[3], c[2]) > AREA_CORNER_DIFF ||
            colour_distance(c[2], c[0]) > AREA_CORNER_DIFF) {
            /* Split at floor and ceil of the midpoint (they coincide for even spans). */
            int ul = (int)floor((u1 + u2) / 2.0), uh = (int)ceil((u1 + u2) / 2.0);
            int vl = (int)floor((v1 + v2) / 2.0), vh = (int)ceil((v1 + v2) / 2.0);
            c[0] = area_region(st, u1, v1, ul, vl, level + 1);
            c[1] = area_region(st, uh, v1, u2, vl, level + 1);
            c[2] = area_region(st, u1, vh, ul, v2, level + 1);
            c[3] = area_region(st, uh, vh, u2, v2, level + 1);
        }
    }
    return rgb_scale(rgb_add(rgb_add(c[0], c[1]), rgb_add(c[2], c[3])), 0.25);
}

lz_rgb lz_area_average(int n1, int n2, int adaptive, lz_area_sample_fn sample, void *user,
                       lz_rgb *grid, unsigned char *done)
{
    area_state st;
    st.n1 = n1;
    st.n2 = n2;
    st.adaptive = adaptive;
    st.sample = sample;
    st.user = user;
    st.grid = grid;
    st.done = done;
    memset(done, 0, (size_t)n1 * (size_t)n2);
    return area_region(&st, 0, 0, n1 - 1, n2 - 1, 0);
}

static uint64_t mix64(uint64_t z)
{
    /* splitmix64's finaliser: a well-spread bijection of the key. */
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

double lz_hash_jitter(uint64_t a, uint64_t b, uint64_t c)
{
    uint64_t h = mix64(a + 0x9e3779b97f4a7c15ULL);
    h = mix64(h ^ (b + 0x632be59bd9b4e019ULL));
    h = mix64(h ^ (c + 0x2545f4914f6cdd1dULL));
    return (double)(h >> 11) * (1.0 / 9007199254740992.0) - 0.5;
}

static uint64_t point_key(lz_vec3 p, int light_index)
{
    uint64_t k[3];
    memcpy(&k[0], &p.x, sizeof k[0]);
    memcpy(&k[1], &p.y, sizeof k[1]);
    memcpy(&k[2], &p.z, sizeof k[2]);
    return mix64(mix64(mix64(k[0]) ^ k[1]) ^ k[2]) ^ (uint64_t)light_index;
}

typedef struct area_job {
    lz_shadow_ctx *ctx;
    const lz_light *light;
    lz_vec3 P, axis1, axis2;
    const lz_ilist *eye;
    lz_rgb lc;
    uint64_t key;
} area_job;

static lz_rgb area_sample(void *user, int u, int v)
{
    const area_job *j = user;
    const lz_light *l = j->light;
    double ju = u, jv = v;
    if (l->jitter) {
        /* luz's jitter: reproducible from the shading point, light and grid cell (POV-Ray
         * draws from a per-thread sequence, which no second renderer can reproduce). */
        ju += lz_hash_jitter(j->key, (uint64_t)u, (uint64_t)v * 2u);
        jv += lz_hash_jitter(j->key, (uint64_t)u, (uint64_t)v * 2u + 1u);
    }
    lz_vec3 off;
    if (l->circular) {
        ju = (l->n1 > 1 ? ju / (l->n1 - 1) - 0.5 : 0.0) + CIRCULAR_SHIFT;
        jv = (l->n2 > 1 ? jv / (l->n2 - 1) - 0.5 : 0.0) + CIRCULAR_SHIFT;
        double s = (fabs(ju) > fabs(jv) ? fabs(ju) : fabs(jv)) / sqrt(ju * ju + jv * jv);
        off = v3_add(v3_scale(j->axis1, ju * s), v3_scale(j->axis2, jv * s));
    } else {
        off = v3(0, 0, 0);
        if (l->n1 > 1)
            off = v3_madd(off, j->axis1, ju / (double)(l->n1 - 1) - 0.5);
        if (l->n2 > 1)
            off = v3_madd(off, j->axis2, jv / (double)(l->n2 - 1) - 0.5);
    }
    lz_vec3 L;
    double dist;
    lz_light_ray(l, j->P, off, &L, &dist);
    return lz_shadow_ray(j->ctx, j->P, L, dist, j->eye, j->lc);
}

lz_rgb lz_light_shadow(lz_shadow_ctx *ctx, const lz_light *l, int light_index, lz_vec3 P,
                       lz_vec3 L, double dist, const lz_ilist *eye, lz_rgb lc)
{
    if (l->area && l->area_samples > 0) /* luz-only chapter hook (issue 5): light/chapter.c */
        return lz_chapter_area_shadow(ctx, l, light_index, P, L, eye, lc);
    int n1 = l->n1 > 0 ? l->n1 : 1, n2 = l->n2 > 0 ? l->n2 : 1;
    if (!l->area || n1 * n2 <= 1 || n1 * n2 > ctx->grid_cap)
        return lz_shadow_ray(ctx, P, L, dist, eye, lc);
    area_job j;
    j.ctx = ctx;
    j.light = l;
    j.P = P;
    j.eye = eye;
    j.lc = lc;
    j.key = l->jitter ? point_key(P, light_index) : 0;
    j.axis1 = l->axis1;
    j.axis2 = l->axis2;
    if (l->orient) {
        /* Face the shading point: an orthonormal pair across L, both |axis1| long. */
        double len = v3_len(l->axis1);
        lz_vec3 helper = fabs(fabs(L.z) - 1.0) < ORIENT_VERTICAL ? v3(0, 1, 0) : v3(0, 0, 1);
        j.axis1 = v3_norm(v3_cross(L, helper));
        j.axis2 = v3_scale(v3_norm(v3_cross(L, j.axis1)), len);
        j.axis1 = v3_scale(j.axis1, len);
    }
    lz_light tmp = *l;
    tmp.n1 = n1;
    tmp.n2 = n2;
    j.light = &tmp;
    return lz_area_average(n1, n2, l->adaptive, area_sample, &j, ctx->grid, ctx->grid_done);
}
