/* SPDX-License-Identifier: MIT */
/* bvh.c - PLACEHOLDER until the BVH lands: no tree, a loop over everything. */
#include "bvh/bvh.h"

#include <stdlib.h>

struct lz_bvh { uint32_t n; };
struct lz_mesh_accel { int unused; };

lz_bvh *lz_bvh_build(const lz_bbox *boxes, uint32_t n, int threads)
{
    (void)boxes; (void)threads;
    lz_bvh *b = malloc(sizeof *b);
    if (b)
        b->n = n;
    return b;
}
void lz_bvh_free(lz_bvh *b) { free(b); }
size_t lz_bvh_bytes(const lz_bvh *b) { return sizeof *b; }
int lz_bvh_traverse(const lz_bvh *b, const lz_ray *r, double tmin, double tmax,
                    lz_bvh_leaf_fn fn, void *ctx)
{
    int any = 0;
    for (uint32_t i = 0; i < b->n; i++) {
        int k = fn(ctx, i, r, tmin, &tmax);
        if (k == 2)
            return 1;
        any |= k;
    }
    return any;
}

lz_mesh_accel *lz_mesh_accel_build(const lz_mesh *m, int threads)
{
    (void)m; (void)threads;
    return calloc(1, sizeof(lz_mesh_accel));
}
void lz_mesh_accel_free(lz_mesh_accel *a) { free(a); }
size_t lz_mesh_accel_bytes(const lz_mesh_accel *a) { (void)a; return 0; }
int lz_mesh_accel_intersect(const lz_mesh_accel *a, const lz_mesh *m, const lz_ray *r,
                            double tmin, double tmax, lz_hit *hit)
{
    (void)a; (void)m; (void)r; (void)tmin; (void)tmax; (void)hit;
    return 0;
}
int lz_mesh_accel_occluded(const lz_mesh_accel *a, const lz_mesh *m, const lz_ray *r,
                           double tmin, double tmax)
{
    (void)a; (void)m; (void)r; (void)tmin; (void)tmax;
    return 0;
}
