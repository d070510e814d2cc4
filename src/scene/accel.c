/* SPDX-License-Identifier: MIT */
/*
 * accel.c - scene-level ray queries: the top level of the two-level BVH.
 *
 * Bounded objects (their world bounds computed at commit) go into an lz_bvh;
 * unbounded ones (planes, and anything whose bounds are not finite) are kept
 * in a list beside it and tested for every ray.  Meshes are the second level:
 * each lz_mesh has its own triangle tree, shared by all its instances, and
 * the mesh shape's lz_geom_intersect uses it.
 *
 * Ties: two objects hit at exactly the same t resolve to the lower object id,
 * whatever order the tree visits them in, so the image does not depend on
 * the tree's shape (the same rule as a plain loop over the objects in order).
 */
#include "scene/accel.h"

#include <math.h>
#include <stdlib.h>

#include "bvh/bvh.h"
#include "geom/geom.h"

struct lz_accel {
    lz_bvh *bvh;
    uint32_t *bounded;   /* tree primitive -> object index */
    uint32_t nbounded;
    uint32_t *unbounded; /* object indices, in scene order */
    uint32_t nunbounded;
};

int lz_accel_build(lz_scene *s, int threads)
{
    struct lz_accel *a = calloc(1, sizeof *a);
    if (!a)
        return 0;
    size_t n = s->nobjects;
    lz_bbox *boxes = NULL;
    if (n) {
        a->bounded = malloc(n * sizeof *a->bounded);
        a->unbounded = malloc(n * sizeof *a->unbounded);
        boxes = malloc(n * sizeof *boxes);
        if (!a->bounded || !a->unbounded || !boxes) {
            free(boxes);
            lz_accel_free(a);
            return 0;
        }
    }
    for (size_t i = 0; i < n; i++) {
        const lz_object *o = s->objects[i];
        if (lz_bbox_is_bounded(o->bounds)) {
            boxes[a->nbounded] = o->bounds;
            a->bounded[a->nbounded++] = (uint32_t)i;
        } else {
            a->unbounded[a->nunbounded++] = (uint32_t)i;
        }
    }
    a->bvh = lz_bvh_build(boxes, a->nbounded, threads);
    free(boxes);
    if (!a->bvh) {
        lz_accel_free(a);
        return 0;
    }
    if (s->accel)
        lz_accel_free(s->accel);
    s->accel = a;
    return 1;
}

void lz_accel_free(struct lz_accel *a)
{
    if (!a)
        return;
    lz_bvh_free(a->bvh);
    free(a->bounded);
    free(a->unbounded);
    free(a);
}

typedef struct closest_ctx {
    const lz_scene *s;
    const struct lz_accel *a;
    unsigned skip;
    lz_hit best;
    int found;
} closest_ctx;

/* Tests object i; keeps its hit if nearer, or as near with a lower id. */
static int try_closest(closest_ctx *c, uint32_t i, const lz_ray *r, double tmin, double *tmax)
{
    const lz_object *o = c->s->objects[i];
    if (o->flags & c->skip)
        return 0;
    lz_hit h;
    h.obj = NULL;
    /* One step past tmax so an exact tie reaches the id rule below. */
    double lim = c->found ? nextafter(*tmax, HUGE_VAL) : *tmax;
    if (!lz_geom_intersect(o, r, tmin, lim, &h))
        return 0;
    if (c->found && !(h.t < c->best.t || (h.t == c->best.t && o->id < c->best.obj->id)))
        return 0;
    if (!h.obj)
        h.obj = o;
    c->best = h;
    c->found = 1;
    *tmax = h.t;
    return 1;
}

static int closest_leaf(void *ctx, uint32_t prim, const lz_ray *r, double tmin, double *tmax)
{
    closest_ctx *c = ctx;
    return try_closest(c, c->a->bounded[prim], r, tmin, tmax);
}

int lz_scene_closest(const lz_scene *s, const lz_ray *r, double tmin, double tmax,
                     unsigned skip_flags, lz_hit *hit)
{
    const struct lz_accel *a = s->accel;
    closest_ctx c;
    c.s = s;
    c.a = a;
    c.skip = skip_flags;
    c.found = 0;
    if (!a) {
        for (size_t i = 0; i < s->nobjects; i++)
            try_closest(&c, (uint32_t)i, r, tmin, &tmax);
    } else {
        /* Unbounded objects first: a floor often bounds the tree search. */
        for (uint32_t k = 0; k < a->nunbounded; k++)
            try_closest(&c, a->unbounded[k], r, tmin, &tmax);
        if (a->nbounded) {
            /* The tree's callback lowers its own copy of tmax; the context holds the hit. */
            double tm = tmax;
            lz_bvh_traverse(a->bvh, r, tmin, c.found ? nextafter(tm, HUGE_VAL) : tm, closest_leaf, &c);
        }
    }
    if (c.found)
        *hit = c.best;
    return c.found;
}

typedef struct occl_ctx {
    const lz_scene *s;
    const struct lz_accel *a;
    unsigned skip, need;
} occl_ctx;

static int occl_test(const occl_ctx *c, uint32_t i, const lz_ray *r, double tmin, double tmax)
{
    const lz_object *o = c->s->objects[i];
    if ((o->flags & c->skip) || (o->flags & c->need) != c->need)
        return 0;
    return lz_geom_occluded(o, r, tmin, tmax);
}

static int occl_leaf(void *ctx, uint32_t prim, const lz_ray *r, double tmin, double *tmax)
{
    occl_ctx *c = ctx;
    return occl_test(c, c->a->bounded[prim], r, tmin, *tmax) ? 2 : 0;
}

int lz_scene_occluded(const lz_scene *s, const lz_ray *r, double tmin, double tmax,
                      unsigned skip_flags, unsigned need_flags)
{
    const struct lz_accel *a = s->accel;
    occl_ctx c;
    c.s = s;
    c.a = a;
    c.skip = skip_flags;
    c.need = need_flags;
    if (!a) {
        for (size_t i = 0; i < s->nobjects; i++)
            if (occl_test(&c, (uint32_t)i, r, tmin, tmax))
                return 1;
        return 0;
    }
    for (uint32_t k = 0; k < a->nunbounded; k++)
        if (occl_test(&c, a->unbounded[k], r, tmin, tmax))
            return 1;
    return a->nbounded && lz_bvh_traverse(a->bvh, r, tmin, tmax, occl_leaf, &c);
}
