/* SPDX-License-Identifier: MIT */
/*
 * shapes.h - what each primitive file of geom/ gives the dispatch in geom.c.
 *
 * Internal to geom/.  The analytic shapes (sphere, plane, box, cone,
 * cylinder, disc) report every root POV-Ray would push on its intersection
 * stack, already filtered by the shape's own epsilon and maximum distance in
 * the shape's own space (povray-semantics.md section 9), with t converted to
 * the world ray's parameter.  geom.c then keeps the nearest in the caller's
 * (tmin, tmax), or sorts them all for lz_geom_crossings.  Triangles and meshes
 * have one file each with their own intersect, because they also fill the
 * barycentric u, v of the hit.
 *
 * The small static inline helpers here map rays and points to object space
 * without a function call: they sit on the hot path of every transformed
 * shape.
 */
#ifndef LZ_GEOM_SHAPES_H
#define LZ_GEOM_SHAPES_H

#include "geom/geom.h"

/* POV-Ray's constants (frame.h / the shape files; section 9). */
#define LZ_EPSILON 1e-10         /* EPSILON: parallel tests, Inside offsets */
#define LZ_DEPTH_TOL 1e-6        /* DEPTH_TOLERANCE of sphere, plane, box, disc, triangle, mesh */
#define LZ_CONE_TOL 1e-9         /* Cone_Tolerance, in the cone's unit space */
#define LZ_BOUND_HUGE 2e10       /* BOUND_HUGE: the box slab test's initial far limit */

/* Root part ids stored in lz_hit.prim. */
enum {
    LZ_BOX_X0 = 0, LZ_BOX_X1, LZ_BOX_Y0, LZ_BOX_Y1, LZ_BOX_Z0, LZ_BOX_Z1
};
enum {
    LZ_CONE_BASE = 1, /* the end at unit z = dist (cylinder: z = 0), normal -axis */
    LZ_CONE_CAP = 2,  /* the end at unit z = 1, normal +axis */
    LZ_CONE_SIDE = 3
};

/* At most four roots: a cone's two side hits and two caps. */
typedef struct lz_roots {
    int n;
    double t[4];
    int part[4];
} lz_roots;

static inline void lz_roots_push(lz_roots *r, double t, int part)
{
    r->t[r->n] = t;
    r->part[r->n] = part;
    r->n++;
}

/* World -> object for transformed shapes (xform.h conventions), inlined. */
static inline lz_vec3 lz_obj_point(const lz_object *o, lz_vec3 p)
{
    const double (*m)[4] = o->xform.inv;
    return v3(m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
              m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
              m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]);
}
static inline lz_vec3 lz_obj_dir(const lz_object *o, lz_vec3 d)
{
    const double (*m)[4] = o->xform.inv;
    return v3(m[0][0] * d.x + m[0][1] * d.y + m[0][2] * d.z,
              m[1][0] * d.x + m[1][1] * d.y + m[1][2] * d.z,
              m[2][0] * d.x + m[2][1] * d.y + m[2][2] * d.z);
}
/* The ray in object space; the direction is not renormalised, so t is shared. */
static inline lz_ray lz_obj_ray(const lz_object *o, const lz_ray *r)
{
    lz_ray l;
    if (!o->has_xform)
        return *r;
    l.o = lz_obj_point(o, r->o);
    l.d = lz_obj_dir(o, r->d);
    return l;
}
/* Object-space normal to a unit world normal (inverse transpose, section 9). */
static inline lz_vec3 lz_obj_normal_to_world(const lz_object *o, lz_vec3 n)
{
    if (o->has_xform)
        n = lz_xform_normal(&o->xform, n);
    return v3_norm(n);
}

/* ---- analytic shapes: roots, normal at a world point, inside, bounds ---- */

void lz_sphere_roots(const lz_object *o, const lz_ray *r, lz_roots *out);
lz_vec3 lz_sphere_normal(const lz_object *o, lz_vec3 p_world);
int lz_sphere_inside(const lz_object *o, lz_vec3 p_world);
lz_bbox lz_sphere_bounds(const lz_object *o);

void lz_plane_roots(const lz_object *o, const lz_ray *r, lz_roots *out);
lz_vec3 lz_plane_normal(const lz_object *o);
int lz_plane_inside(const lz_object *o, lz_vec3 p_world);

void lz_box_roots(const lz_object *o, const lz_ray *r, lz_roots *out);
lz_vec3 lz_box_normal(const lz_object *o, int face);
int lz_box_inside(const lz_object *o, lz_vec3 p_world);
lz_bbox lz_box_bounds(const lz_object *o);

void lz_cone_roots(const lz_object *o, const lz_ray *r, lz_roots *out);
lz_vec3 lz_cone_normal(const lz_object *o, int part, lz_vec3 p_world);
int lz_cone_inside(const lz_object *o, lz_vec3 p_world);
lz_bbox lz_cone_bounds(const lz_object *o);

void lz_disc_roots(const lz_object *o, const lz_ray *r, lz_roots *out);
lz_vec3 lz_disc_normal(const lz_object *o);
int lz_disc_inside(const lz_object *o, lz_vec3 p_world);
lz_bbox lz_disc_bounds(const lz_object *o);

/* World box of a disc (centre c, unit normal w, radius r) under o's transform; exact. */
lz_bbox lz_geom_disc_box(const lz_object *o, lz_vec3 c, lz_vec3 w, double r);

/* ---- triangles and meshes ---- */

int lz_triangle_intersect(const lz_object *o, const lz_ray *r, double tmin, double tmax,
                          lz_hit *hit);
void lz_triangle_normal(const lz_hit *hit, lz_vec3 *geometric, lz_vec3 *shading);
lz_bbox lz_triangle_bounds(const lz_object *o);

int lz_mesh_object_intersect(const lz_object *o, const lz_ray *r, double tmin, double tmax,
                             lz_hit *hit);
int lz_mesh_object_occluded(const lz_object *o, const lz_ray *r, double tmin, double tmax);
int lz_mesh_object_crossings(const lz_object *o, const lz_ray *r, double tmin, double tmax,
                             lz_crossing *out, int cap);
void lz_mesh_object_normal(const lz_hit *hit, lz_vec3 p_world, lz_vec3 *geometric,
                           lz_vec3 *shading);
int lz_mesh_object_inside(const lz_object *o, lz_vec3 p_world);
lz_bbox lz_mesh_object_bounds(const lz_object *o);

#endif
