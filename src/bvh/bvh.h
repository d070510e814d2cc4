/* SPDX-License-Identifier: MIT */
/*
 * bvh.h - bounding volume hierarchies: a generic binned-SAH tree over boxes
 * (used for the scene's objects) and a specialised triangle tree for meshes.
 *
 * Depends only on math/ and on the plain lz_mesh arrays of scene/scene.h.
 * Builds are deterministic: the same input gives the same tree for any
 * thread count.
 */
#ifndef LZ_BVH_BVH_H
#define LZ_BVH_BVH_H

#include <stddef.h>
#include <stdint.h>

#include "math/bbox.h"
#include "math/ray.h"
#include "scene/scene.h"

/* ---- generic tree over primitives given by their boxes ---- */

typedef struct lz_bvh lz_bvh;

/*
 * Builds a tree over n bounded boxes (the caller keeps unbounded objects
 * aside).  threads: 0 = all cores.  Returns NULL on out of memory.
 */
lz_bvh *lz_bvh_build(const lz_bbox *boxes, uint32_t n, int threads);
void lz_bvh_free(lz_bvh *b);
size_t lz_bvh_bytes(const lz_bvh *b);

/*
 * Called for each primitive whose box the ray enters, nearest boxes first.
 * *tmax is the current nearest hit; the callback lowers it when it finds a
 * nearer one and returns 1, returns 0 for no hit, or 2 to stop the traversal
 * at once (any-hit queries).
 */
typedef int (*lz_bvh_leaf_fn)(void *ctx, uint32_t prim, const lz_ray *r, double tmin,
                              double *tmax);

/* Returns 1 if any callback reported a hit (2 stops early and also returns 1). */
int lz_bvh_traverse(const lz_bvh *b, const lz_ray *r, double tmin, double tmax,
                    lz_bvh_leaf_fn fn, void *ctx);

/* ---- triangle meshes (two levels: one tree per lz_mesh, shared by instances) ---- */

typedef struct lz_mesh_accel lz_mesh_accel;

lz_mesh_accel *lz_mesh_accel_build(const lz_mesh *m, int threads);
void lz_mesh_accel_free(lz_mesh_accel *a);
/* All memory the tree holds (nodes, leaves, any triangle copies). */
size_t lz_mesh_accel_bytes(const lz_mesh_accel *a);

/*
 * Nearest triangle hit with tmin < t < tmax for a ray in the mesh's own
 * space (direction need not be unit).  Watertight: a ray through a shared
 * edge or vertex of a closed mesh hits at least one of its triangles.
 * Fills hit->t, prim, u, v (hit->obj is left to the caller); returns 1 on a hit.
 */
int lz_mesh_accel_intersect(const lz_mesh_accel *a, const lz_mesh *m, const lz_ray *r,
                            double tmin, double tmax, lz_hit *hit);
/* Any hit with tmin < t < tmax. */
int lz_mesh_accel_occluded(const lz_mesh_accel *a, const lz_mesh *m, const lz_ray *r,
                           double tmin, double tmax);
/*
 * Every triangle hit with tmin < t < tmax, in no particular order: the first
 * cap ids go to prims; returns how many hits there were (may exceed cap).
 */
int lz_mesh_accel_all_hits(const lz_mesh_accel *a, const lz_mesh *m, const lz_ray *r, double tmin,
                           double tmax, uint32_t *prims, int cap);

#endif
