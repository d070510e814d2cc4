/* SPDX-License-Identifier: MIT */
/*
 * disc.c - disc { centre, normal, radius [, hole] }.
 *
 * POV-Ray (discs.cpp; povray-semantics.md section 9) works in a rigid frame
 * with the disc in z = 0 about the origin: the ray's direction is normalised
 * there (length len), |D.z| <= 1e-10 is a miss, the plane root t must be
 * >= 0, the hit must satisfy hole^2 <= x^2 + y^2 <= radius^2, and depth =
 * t / len must lie in (1e-6, 1e7).  Our object space differs from that frame
 * only by a rotation and translation, so we take z along the unit normal and
 * x^2 + y^2 as the squared distance across it.
 *
 * POV-Ray gives a disc an inside: the half-space behind it (z < 0 in its
 * frame, i.e. (P - centre).n < 0).  For points exactly in the disc's plane
 * POV's answer depends on the rounding of its frame matrix (checked against
 * POV-Ray's inside(): about 4 in 10 such points come out inside); we say
 * outside, as the exact value z = 0 would.
 */
#include "geom/shapes.h"

void lz_disc_roots(const lz_object *o, const lz_ray *r, lz_roots *out)
{
    lz_ray l = lz_obj_ray(o, r);
    lz_vec3 n = v3_norm(o->u.disc.normal);
    double len = v3_len(l.d);
    out->n = 0;
    if (!(len > 0.0))
        return;
    lz_vec3 d = v3_scale(l.d, 1.0 / len);
    double dz = v3_dot(d, n);
    if (!(fabs(dz) > LZ_EPSILON))
        return;
    lz_vec3 rel = v3_sub(l.o, o->u.disc.centre);
    double t = -v3_dot(rel, n) / dz;
    if (!(t >= 0.0))
        return;
    lz_vec3 q = v3_madd(rel, d, t);
    q = v3_madd(q, n, -v3_dot(q, n)); /* the in-plane part: (x, y, 0) */
    double r2 = v3_dot(q, q);
    double hole = o->u.disc.hole, rad = o->u.disc.radius;
    if (r2 >= hole * hole && r2 <= rad * rad) {
        double depth = t / len;
        if (depth > LZ_DEPTH_TOL && depth < LZ_MAX_DISTANCE)
            lz_roots_push(out, depth, 0);
    }
}

lz_vec3 lz_disc_normal(const lz_object *o)
{
    return lz_obj_normal_to_world(o, o->u.disc.normal);
}

int lz_disc_inside(const lz_object *o, lz_vec3 p)
{
    if (o->has_xform)
        p = lz_obj_point(o, p);
    int in = v3_dot(v3_sub(p, o->u.disc.centre), o->u.disc.normal) < 0.0;
    return (o->flags & LZ_OBJ_INVERSE) ? !in : in;
}

lz_bbox lz_disc_bounds(const lz_object *o)
{
    return lz_geom_disc_box(o, o->u.disc.centre, v3_norm(o->u.disc.normal),
                            fabs(o->u.disc.radius));
}
