/* SPDX-License-Identifier: MIT */
/*
 * cone.c - cone { a, ra, b, rb [open] } and cylinder { a, b, r [open] }
 * (a cylinder is a cone with ra == rb).
 *
 * POV-Ray solves both in a unit space (cones.cpp; povray-semantics.md
 * section 9):
 *   - cylinder: x^2 + y^2 = 1 for 0 <= z <= 1, the axis from the first end
 *     (z = 0) to the second (z = 1), scaled by radius and length;
 *   - cone: x^2 + y^2 = z^2 for dist <= z <= 1, the apex (radius 0) at the
 *     origin, the wider end at z = 1, scaled by the wider radius and by the
 *     apex-to-wide-end length.
 * Radii equal within 1e-10, or a cone whose narrowing over its length is
 * below 1e-10, is a cylinder.  The ray is mapped into that space and its
 * direction normalised there; roots need 1e-9 < depth < 1e7 in that space
 * and are reported as depth / len, the world parameter.  Caps (unless open)
 * are the planes z = 1 and z = dist, hit when x^2 + y^2 <= 1 resp. dist^2.
 *
 * We do not build the unit-space matrix: with the axis w, the end point O,
 * the radius R and the length H, a point's unit coordinates are
 * z = (P - O).w / H and (x, y) = the part of P - O across w, divided by R,
 * which we keep as a 3-vector (its squared length is x^2 + y^2).  The frame
 * costs one square root per ray; nothing is cached in the object.
 */
#include "geom/shapes.h"

typedef struct cone_frame {
    lz_vec3 o;   /* unit-space origin: the cylinder's first end, the cone's apex */
    lz_vec3 w;   /* unit axis, towards unit z = 1 */
    double R, H; /* unit x,y scale (radius) and z scale (length) */
    double dist; /* cone: unit z of the narrow end; cylinder 0 */
    int cyl;
} cone_frame;

/* POV-Ray's Compute_Cone_Data / Compute_Cylinder_Data; returns 0 if degenerate. */
static int frame_of(const lz_object *o, cone_frame *f)
{
    lz_vec3 base = o->u.cone.a, apex = o->u.cone.b;
    double rb = o->u.cone.ra, ra = o->u.cone.rb; /* ra: radius at apex */
    lz_vec3 axis = v3_sub(apex, base);
    double len = v3_len(axis);
    if (!(len >= LZ_EPSILON))
        return 0;
    axis = v3_scale(axis, 1.0 / len);
    if (fabs(ra - rb) < LZ_EPSILON) {
        f->o = base, f->w = axis, f->R = ra, f->H = len, f->dist = 0.0, f->cyl = 1;
        return ra > 0.0;
    }
    if (ra < rb) { /* the wider end on top */
        lz_vec3 tv = base;
        double tr = rb;
        base = apex, apex = tv;
        rb = ra, ra = tr;
        axis = v3_neg(axis);
    }
    double tmpf = rb * len / (ra - rb);
    double tlen = tmpf + len;
    if ((ra - rb) * len / tlen < LZ_EPSILON) {
        f->o = base, f->w = axis, f->R = ra, f->H = len, f->dist = 0.0, f->cyl = 1;
        return ra > 0.0;
    }
    f->o = v3_sub(base, v3_scale(axis, tmpf));
    f->w = axis;
    f->R = ra;
    f->H = tlen;
    f->dist = tmpf / tlen;
    f->cyl = 0;
    return 1;
}

/* Unit-space z and across-axis part (a 3-vector) of an object-space offset. */
static void to_unit(const cone_frame *f, lz_vec3 rel, double *z, lz_vec3 *xy)
{
    double a = v3_dot(rel, f->w);
    *z = a / f->H;
    *xy = v3_scale(v3_madd(rel, f->w, -a), 1.0 / f->R);
}

void lz_cone_roots(const lz_object *o, const lz_ray *r, lz_roots *out)
{
    cone_frame f;
    out->n = 0;
    if (!frame_of(o, &f))
        return;
    lz_ray l = lz_obj_ray(o, r);
    double pz, dz;
    lz_vec3 p, d;
    to_unit(&f, v3_sub(l.o, f.o), &pz, &p);
    to_unit(&f, l.d, &dz, &d);
    double len = sqrt(v3_dot(d, d) + dz * dz);
    if (!(len > 0.0))
        return;
    d = v3_scale(d, 1.0 / len);
    dz /= len;

    double a, b, c, disc, t1, t2, z;
    if (f.cyl) {
        a = v3_dot(d, d);
        if (a > LZ_EPSILON) {
            b = v3_dot(p, d);
            c = v3_dot(p, p) - 1.0;
            disc = b * b - a * c;
            if (disc >= 0.0) {
                disc = sqrt(disc);
                t1 = (-b + disc) / a;
                t2 = (-b - disc) / a;
                z = pz + t1 * dz;
                if (t1 > LZ_CONE_TOL && t1 < LZ_MAX_DISTANCE && z >= 0.0 && z <= 1.0)
                    lz_roots_push(out, t1 / len, LZ_CONE_SIDE);
                z = pz + t2 * dz;
                if (t2 > LZ_CONE_TOL && t2 < LZ_MAX_DISTANCE && z >= 0.0 && z <= 1.0)
                    lz_roots_push(out, t2 / len, LZ_CONE_SIDE);
            }
        }
    } else {
        a = v3_dot(d, d) - dz * dz;
        b = v3_dot(d, p) - dz * pz;
        c = v3_dot(p, p) - pz * pz;
        if (fabs(a) < LZ_EPSILON) {
            if (fabs(b) > LZ_EPSILON) { /* the ray is parallel to a generator: one root */
                t1 = -0.5 * c / b;
                z = pz + t1 * dz;
                if (t1 > LZ_CONE_TOL && t1 < LZ_MAX_DISTANCE && z >= f.dist && z <= 1.0)
                    lz_roots_push(out, t1 / len, LZ_CONE_SIDE);
            }
        } else {
            disc = b * b - a * c;
            if (disc >= 0.0) {
                disc = sqrt(disc);
                t1 = (-b - disc) / a;
                t2 = (-b + disc) / a;
                z = pz + t1 * dz;
                if (t1 > LZ_CONE_TOL && t1 < LZ_MAX_DISTANCE && z >= f.dist && z <= 1.0)
                    lz_roots_push(out, t1 / len, LZ_CONE_SIDE);
                z = pz + t2 * dz;
                if (t2 > LZ_CONE_TOL && t2 < LZ_MAX_DISTANCE && z >= f.dist && z <= 1.0)
                    lz_roots_push(out, t2 / len, LZ_CONE_SIDE);
            }
        }
    }

    if (!o->u.cone.open && fabs(dz) > LZ_EPSILON) {
        double t = (1.0 - pz) / dz;
        lz_vec3 q = v3_madd(p, d, t);
        if (v3_dot(q, q) <= 1.0 && t > LZ_CONE_TOL && t < LZ_MAX_DISTANCE)
            lz_roots_push(out, t / len, LZ_CONE_CAP);
        t = (f.dist - pz) / dz;
        q = v3_madd(p, d, t);
        if (v3_dot(q, q) <= (f.cyl ? 1.0 : f.dist * f.dist) && t > LZ_CONE_TOL &&
            t < LZ_MAX_DISTANCE)
            lz_roots_push(out, t / len, LZ_CONE_BASE);
    }
}

/*
 * Unit-space normals: side (x, y, 0) for a cylinder, (x, y, -z) for a cone,
 * caps +-z.  The unit -> object map is [R u, R v, H w] plus O, so its inverse
 * transpose takes (x, y, nz) to (across part)/R + w nz/H, i.e.
 * across_object/R^2 + w nz/H.
 */
lz_vec3 lz_cone_normal(const lz_object *o, int part, lz_vec3 p)
{
    cone_frame f;
    lz_vec3 n;
    if (!frame_of(o, &f))
        return v3(0, 0, 1);
    if (part == LZ_CONE_CAP) {
        n = f.w;
    } else if (part == LZ_CONE_BASE) {
        n = v3_neg(f.w);
    } else {
        lz_vec3 rel = v3_sub(o->has_xform ? lz_obj_point(o, p) : p, f.o);
        double a = v3_dot(rel, f.w);
        lz_vec3 across = v3_madd(rel, f.w, -a);
        n = v3_scale(across, 1.0 / (f.R * f.R));
        if (!f.cyl)
            n = v3_madd(n, f.w, -(a / f.H) / f.H);
    }
    return lz_obj_normal_to_world(o, n);
}

/*
 * POV-Ray's Cone::Inside, in unit space: closed shapes shrink by 1e-10
 * (the surface is outside), open ones grow by 1e-10.  POV gives open cones
 * and cylinders this inside too, so we do.
 */
int lz_cone_inside(const lz_object *o, lz_vec3 p)
{
    cone_frame f;
    if (!frame_of(o, &f))
        return (o->flags & LZ_OBJ_INVERSE) != 0;
    if (o->has_xform)
        p = lz_obj_point(o, p);
    double off = o->u.cone.open ? LZ_EPSILON : -LZ_EPSILON, z;
    lz_vec3 xy;
    to_unit(&f, v3_sub(p, f.o), &z, &xy);
    double w2 = v3_dot(xy, xy);
    int out;
    if (f.cyl)
        out = w2 > 1.0 + off || z < 0.0 - off || z > 1.0 + off;
    else
        out = w2 > z * z + off || z < f.dist - off || z > 1.0 + off;
    return (o->flags & LZ_OBJ_INVERSE) ? out : !out;
}

/* World box of a disc of radius r around c with unit normal w, under o's transform (exact). */
lz_bbox lz_geom_disc_box(const lz_object *o, lz_vec3 c, lz_vec3 w, double r)
{
    /* Any two unit vectors across w. */
    lz_vec3 h = fabs(w.x) < 0.6 ? v3(1, 0, 0) : v3(0, 1, 0);
    lz_vec3 u = v3_norm(v3_cross(w, h));
    lz_vec3 v = v3_cross(w, u);
    if (o->has_xform) {
        c = lz_xform_point(&o->xform, c);
        u = lz_xform_dir(&o->xform, u);
        v = lz_xform_dir(&o->xform, v);
    }
    lz_vec3 e = v3(r * sqrt(u.x * u.x + v.x * v.x), r * sqrt(u.y * u.y + v.y * v.y),
                   r * sqrt(u.z * u.z + v.z * v.z));
    lz_bbox b;
    b.lo = v3_sub(c, e);
    b.hi = v3_add(c, e);
    return b;
}

/* Tight: a cone or cylinder is the convex hull of its two end discs. */
lz_bbox lz_cone_bounds(const lz_object *o)
{
    lz_vec3 a = o->u.cone.a, b = o->u.cone.b;
    lz_vec3 w = v3_norm(v3_sub(b, a));
    double ra = fabs(o->u.cone.ra), rb = fabs(o->u.cone.rb);
    if (fabs(o->u.cone.ra - o->u.cone.rb) < LZ_EPSILON)
        rb = ra; /* POV's cylinder uses one radius for both ends */
    return lz_bbox_union(lz_geom_disc_box(o, a, w, ra), lz_geom_disc_box(o, b, w, rb));
}
