/* SPDX-License-Identifier: MIT */
/*
 * geom.h - the one interface between shapes and everything else.
 *
 * Shapes are a closed set (lz_shape in scene/scene.h); each lives in its own
 * file under geom/ and this module dispatches with one switch.  Callers see:
 *   - lz_geom_bounds:     world-space bounds (unbounded for planes),
 *   - lz_geom_intersect:  the nearest hit with tmin < t < tmax,
 *   - lz_geom_crossings:  every crossing along the ray, sorted (for CSG later),
 *   - lz_geom_normal:     the geometric and shading normals of an accepted hit,
 *   - lz_geom_inside:     POV-Ray's Inside() test (the camera's interior list).
 *
 * Rays are in world space; a shape with a transform maps the ray to object
 * space itself (the direction is NOT renormalised, so t is the same parameter
 * in both spaces).  Each shape applies its own minimum depth in its own space
 * (POV-Ray: sphere, plane, box, triangle, mesh, disc 1e-6; cone 1e-9 in unit
 * space), and the caller's tmin implements POV-Ray's global tolerances
 * (1e-4 for every ray, 1e-3 for shadow rays; povray-semantics.md section 9).
 */
#ifndef LZ_GEOM_GEOM_H
#define LZ_GEOM_GEOM_H

#include "math/ray.h"
#include "scene/scene.h"

/* One crossing of the surface, for CSG and inside bookkeeping. */
typedef struct lz_crossing {
    lz_hit hit;
} lz_crossing;

lz_bbox lz_geom_bounds(const lz_object *o);

/*
 * Nearest hit with tmin < t < tmax; fills *hit, returns 1, else 0.  Hits
 * beyond LZ_MAX_DISTANCE are dropped the way POV-Ray drops them: by each
 * shape in its own space (boxes have no such limit in POV-Ray), so pass
 * tmax = HUGE_VAL when nothing else bounds the ray.  For triangles and
 * meshes hit->u, v are the barycentric weights of vertices 1 and 2; for
 * boxes, cones and cylinders hit->prim is the face or part hit.
 */
int lz_geom_intersect(const lz_object *o, const lz_ray *r, double tmin, double tmax, lz_hit *hit);

/* Whether lz_geom_intersect would find a hit: 1 or 0.  Meshes answer with an
 * any-hit search of their tree, which stops at the first hit (shadow rays). */
int lz_geom_occluded(const lz_object *o, const lz_ray *r, double tmin, double tmax);

/* All crossings with tmin < t < tmax, sorted by t; returns how many (at most cap written). */
int lz_geom_crossings(const lz_object *o, const lz_ray *r, double tmin, double tmax,
                      lz_crossing *out, int cap);

/*
 * World-space normals at an accepted hit, both unit length, NOT yet flipped
 * toward the viewer and NOT negated for `inverse` (the tracer does both,
 * section 2.0).  *shading differs from *geometric only for smooth triangles
 * and smooth mesh faces.
 */
void lz_geom_normal(const lz_hit *hit, const lz_ray *r, lz_vec3 *geometric, lz_vec3 *shading);

/* POV-Ray's Inside(p) for the object, `inverse` included. */
int lz_geom_inside(const lz_object *o, lz_vec3 p);

/*
 * Reference nearest-hit for a mesh: a plain loop over its triangles with
 * POV-Ray's mesh triangle test (depth in [1e-6, 1e7] and in (tmin, tmax)),
 * for a ray in the mesh's own space.  Fills hit->t, prim, u, v (weights of
 * the triangle's vertices 1 and 2) like lz_mesh_accel_intersect; the tests
 * of bvh/ and geom/ compare the tree against it.
 */
int lz_mesh_intersect_brute(const lz_mesh *m, const lz_ray *r, double tmin, double tmax,
                            lz_hit *hit);

#endif
