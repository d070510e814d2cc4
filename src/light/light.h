/* SPDX-License-Identifier: MIT */
/*
 * light.h - light sources as POV-Ray 3.7 evaluates them: direction and
 * shadow-ray length (point, parallel), spotlight and fade attenuation, and
 * visibility through shadow rays, averaged over area lights with POV-Ray's
 * recursive adaptive scheme (povray-semantics.md sections 5 and 6).
 *
 * Also home of the interior list (section 4.3): both the tracer and shadow
 * rays carry one, because interior fade applies to shadow segments too.
 * Everything here is read-only on the scene; per-thread scratch lives in
 * lz_shadow_ctx, so the hot path never allocates.
 */
#ifndef LZ_LIGHT_LIGHT_H
#define LZ_LIGHT_LIGHT_H

#include "math/ray.h"
#include "scene/scene.h"

/* ---- interior list (section 4.3) ---- */

/*
 * A ray is inside at most this many interiors at once.  Beyond it, further
 * entries are not recorded: the ray then treats the deepest objects as if it
 * were outside them, which only changes refraction ratios in scenes nesting
 * more than this many transparent objects.
 */
#define LZ_ILIST_MAX 32

typedef struct lz_ilist {
    int n;
    const lz_interior *v[LZ_ILIST_MAX];
} lz_ilist;

static inline int lz_ilist_find(const lz_ilist *l, const lz_interior *i)
{
    for (int k = 0; k < l->n; k++)
        if (l->v[k] == i)
            return k;
    return -1;
}
static inline void lz_ilist_append(lz_ilist *l, const lz_interior *i)
{
    if (l->n < LZ_ILIST_MAX)
        l->v[l->n++] = i;
}
/* Removes the first entry equal to i; returns 1 if there was one. */
static inline int lz_ilist_remove(lz_ilist *l, const lz_interior *i)
{
    int k = lz_ilist_find(l, i);
    if (k < 0)
        return 0;
    for (; k + 1 < l->n; k++)
        l->v[k] = l->v[k + 1];
    l->n--;
    return 1;
}
/* Copies only the used entries (the list is copied for every child ray). */
static inline void lz_ilist_copy(lz_ilist *dst, const lz_ilist *src)
{
    dst->n = src->n;
    for (int k = 0; k < src->n; k++)
        dst->v[k] = src->v[k];
}

/* ---- light geometry and attenuation (section 5) ---- */

/* Shadow tolerance: shadow hits count only for 1e-3 < t < dist - 1e-3 (section 6.1). */
#define LZ_SHADOW_TOLERANCE 1e-3

static inline int lz_light_is_parallel(const lz_light *l)
{
    return l->parallel || l->kind == LZ_LIGHT_PARALLEL;
}

/*
 * Direction L (unit, from P toward the light) and shadow-ray length for the
 * light point pos + offset (POV-Ray's ComputeOneWhiteLightRay).  Point and
 * spot: L = normalize(pos - P), dist = |pos - P|.  Parallel: L is the light's
 * reversed axis and dist the distance to the plane through pos; a parallel
 * area light aims each sample from its own position toward point_at.
 */
void lz_light_ray(const lz_light *l, lz_vec3 P, lz_vec3 offset, lz_vec3 *L, double *dist);

/* Spotlight factor for the direction L toward the light (section 5; 1 for other lights). */
double lz_light_spot_factor(const lz_light *l, lz_vec3 L);
/* POV-Ray's cubic_spline: 0 below lo, 1 at or above hi, (3-2p)p^2 between. */
double lz_light_smoothstep(double lo, double hi, double x);
/* fade_distance/fade_power factor 2/(1 + (d/fade_distance)^fade_power), or 1. */
double lz_light_fade_factor(const lz_light *l, double dist);
/* Spot times fade times luz's own chapter attenuation (atten_kind; 1 for POV-Ray scenes). */
double lz_light_attenuation(const lz_light *l, lz_vec3 L, double dist);

/* ---- shadows (section 6) ---- */

typedef struct lz_shadow_ctx {
    const lz_scene *scene;
    int any_transparent;     /* some shadow-casting object is not opaque */
    lz_rgb *grid;            /* area-light sample cache, grid_cap entries */
    unsigned char *grid_done;
    int grid_cap;
} lz_shadow_ctx;

/* Fills ctx for a committed scene and allocates the area-light scratch; 0 on out of memory. */
int lz_shadow_ctx_init(lz_shadow_ctx *ctx, const lz_scene *s);
void lz_shadow_ctx_free(lz_shadow_ctx *ctx);

/*
 * One shadow ray from P along L over dist (POV-Ray's TracePointLightShadowRay
 * without its thread-order-dependent cache, section 6.3): returns lc
 * multiplied by every crossed surface's C*f + t and by interior fade on
 * segments inside objects.  eye: the interiors the shaded ray was in.
 */
lz_rgb lz_shadow_ray(lz_shadow_ctx *ctx, lz_vec3 P, lz_vec3 L, double dist, const lz_ilist *eye,
                     lz_rgb lc);

/*
 * Visibility-weighted light colour at P: lc through one shadow ray for a
 * point light, or averaged over the grid for an area light (section 5).
 * L and dist are those of the light's centre.
 */
lz_rgb lz_light_shadow(lz_shadow_ctx *ctx, const lz_light *l, int light_index, lz_vec3 P,
                       lz_vec3 L, double dist, const lz_ilist *eye, lz_rgb lc);

/*
 * POV-Ray's recursive area-light average over an n1 x n2 grid (section 5),
 * with the samples supplied by a callback; each grid point is sampled at most
 * once, cached in grid/done (n1*n2 entries).  Exposed for the unit tests of
 * the per-axis weights.
 */
typedef lz_rgb (*lz_area_sample_fn)(void *user, int u, int v);
lz_rgb lz_area_average(int n1, int n2, int adaptive, lz_area_sample_fn sample, void *user,
                       lz_rgb *grid, unsigned char *done);

/* Reproducible jitter in [-0.5, 0.5) from integer keys (no global RNG, thread-independent). */
double lz_hash_jitter(uint64_t a, uint64_t b, uint64_t c);

#endif
