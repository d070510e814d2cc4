/* SPDX-License-Identifier: MIT */
/* ray.h - rays and the small hit record shared by geom/, bvh/ and trace/. */
#ifndef LZ_MATH_RAY_H
#define LZ_MATH_RAY_H

#include "math/vec3.h"

typedef struct lz_ray {
    lz_vec3 o; /* origin */
    lz_vec3 d; /* direction; unit length for world rays */
} lz_ray;

/* Hits with t above this are dropped (POV-Ray's MAX_DISTANCE, section 9). */
#define LZ_MAX_DISTANCE 1e7

struct lz_object;

/*
 * What is known of a hit before it is accepted: small, so the BVH can keep
 * the best one.  Normals are computed once, for the accepted hit.
 */
typedef struct lz_hit {
    double t;
    const struct lz_object *obj;
    int prim;    /* mesh: triangle index; box/cylinder/cone/disc: face or part id */
    double u, v; /* triangle / mesh: barycentric weights of vertices 1 and 2 */
} lz_hit;

#endif
