/* SPDX-License-Identifier: MIT */
/*
 * plane.c - plane { normal, d }: the surface n.P = d with n unit
 * (povray-semantics.md section 9; d is not divided by |n| at parse time).
 *
 * As POV-Ray's Plane::Intersect: in object space (a transform maps the ray
 * without renormalising, so t is the world parameter), |n.D| < 1e-10 is a
 * miss and the one root counts when 1e-6 <= t <= 1e7.  Inside is
 * n.P - d < 1e-10, and for an inverse plane (POV negates n and d)
 * d - n.P < 1e-10: note both include the surface itself.
 */
#include "geom/shapes.h"

void lz_plane_roots(const lz_object *o, const lz_ray *r, lz_roots *out)
{
    lz_ray l = lz_obj_ray(o, r);
    lz_vec3 n = o->u.plane.normal;
    double nd = v3_dot(n, l.d);
    out->n = 0;
    if (fabs(nd) < LZ_EPSILON)
        return;
    /* POV keeps Distance = -d and computes -(n.O + Distance) / n.D. */
    double t = -(v3_dot(n, l.o) + -o->u.plane.d) / nd;
    if (t >= LZ_DEPTH_TOL && t <= LZ_MAX_DISTANCE)
        lz_roots_push(out, t, 0);
}

lz_vec3 lz_plane_normal(const lz_object *o)
{
    if (!o->has_xform)
        return o->u.plane.normal;
    return lz_obj_normal_to_world(o, o->u.plane.normal);
}

int lz_plane_inside(const lz_object *o, lz_vec3 p)
{
    if (o->has_xform)
        p = lz_obj_point(o, p);
    double s = v3_dot(p, o->u.plane.normal) - o->u.plane.d;
    if (o->flags & LZ_OBJ_INVERSE)
        s = -s;
    return s < LZ_EPSILON;
}
