/* SPDX-License-Identifier: MIT */
/*
 * sphere.c - sphere { centre, radius }, plain and transformed (ellipsoid).
 *
 * POV-Ray's closest-approach form (povray-semantics.md section 9): with a
 * unit direction D and OC = centre - origin, tca = OC.D and the half chord
 * squared is r^2 - OC^2 + tca^2.  The ray misses when it starts outside
 * (OC^2 >= r^2) heading away (tca < 1e-10), or when the half chord squared is
 * not above 1e-10.  Roots below 1e-6 or at/above 1e7 are dropped.
 *
 * A transformed sphere is POV-Ray's "ellipsoid": the ray goes to object space,
 * its direction is normalised there (length len), the roots are tested
 * against 1e-6 and 1e7 in that normalised object space and reported as
 * depth / len, the world parameter.  Doing it POV's way keeps the epsilon in
 * the same space as POV-Ray's.  (POV-Ray folds translate, rotate and uniform
 * scale of an untransformed sphere into centre and radius; a parser that does
 * the same reproduces POV exactly, one that keeps them as a transform only
 * moves the 1e-6 epsilon into object units.)
 */
#include "geom/shapes.h"

/* Closest-approach roots for a unit direction; returns 0 on a miss. */
static int closest_approach(lz_vec3 o, lz_vec3 d, lz_vec3 c, double r2, double *t1, double *t2)
{
    lz_vec3 oc = v3_sub(c, o);
    double oc2 = v3_dot(oc, oc);
    double tca = v3_dot(oc, d);
    if (oc2 >= r2 && tca < LZ_EPSILON)
        return 0;
    double h2 = r2 - oc2 + tca * tca;
    if (!(h2 > LZ_EPSILON))
        return 0;
    double h = sqrt(h2);
    *t1 = tca - h;
    *t2 = tca + h;
    return 1;
}

void lz_sphere_roots(const lz_object *o, const lz_ray *r, lz_roots *out)
{
    double r2 = o->u.sphere.radius * o->u.sphere.radius;
    double t1, t2, len = 1.0;
    lz_vec3 org = r->o, dir = r->d;
    out->n = 0;
    if (o->has_xform) {
        org = lz_obj_point(o, r->o);
        dir = lz_obj_dir(o, r->d);
        len = v3_len(dir);
        if (!(len > 0.0))
            return;
        dir = v3_scale(dir, 1.0 / len);
    }
    if (!closest_approach(org, dir, o->u.sphere.centre, r2, &t1, &t2))
        return;
    if (t1 > LZ_DEPTH_TOL && t1 < LZ_MAX_DISTANCE)
        lz_roots_push(out, o->has_xform ? t1 / len : t1, 0);
    if (t2 > LZ_DEPTH_TOL && t2 < LZ_MAX_DISTANCE)
        lz_roots_push(out, o->has_xform ? t2 / len : t2, 0);
}

lz_vec3 lz_sphere_normal(const lz_object *o, lz_vec3 p)
{
    if (!o->has_xform) {
        /* POV divides by the radius rather than normalising; the same to an ulp. */
        return v3_scale(v3_sub(p, o->u.sphere.centre), 1.0 / o->u.sphere.radius);
    }
    lz_vec3 n = v3_sub(lz_obj_point(o, p), o->u.sphere.centre);
    return v3_norm(lz_xform_normal(&o->xform, n));
}

/* Strict in both senses, as POV-Ray's Sphere::Inside: on the surface is in neither. */
int lz_sphere_inside(const lz_object *o, lz_vec3 p)
{
    if (o->has_xform)
        p = lz_obj_point(o, p);
    lz_vec3 oc = v3_sub(o->u.sphere.centre, p);
    double oc2 = v3_dot(oc, oc), r2 = o->u.sphere.radius * o->u.sphere.radius;
    if (o->flags & LZ_OBJ_INVERSE)
        return oc2 > r2;
    return oc2 < r2;
}

/*
 * Tight: the image of a sphere under x -> M x + t extends, along world axis
 * i, r times the length of row i of M about the transformed centre.
 */
lz_bbox lz_sphere_bounds(const lz_object *o)
{
    double r = fabs(o->u.sphere.radius);
    lz_vec3 c = o->u.sphere.centre;
    lz_bbox b;
    if (!o->has_xform) {
        b.lo = v3(c.x - r, c.y - r, c.z - r);
        b.hi = v3(c.x + r, c.y + r, c.z + r);
        return b;
    }
    const double (*m)[4] = o->xform.m;
    lz_vec3 cw = lz_xform_point(&o->xform, c);
    double e[3];
    for (int i = 0; i < 3; i++)
        e[i] = r * sqrt(m[i][0] * m[i][0] + m[i][1] * m[i][1] + m[i][2] * m[i][2]);
    b.lo = v3(cw.x - e[0], cw.y - e[1], cw.z - e[2]);
    b.hi = v3(cw.x + e[0], cw.y + e[1], cw.z + e[2]);
    return b;
}
