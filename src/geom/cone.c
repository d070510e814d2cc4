/* SPDX-License-Identifier: MIT */
/*
 * cone.c - cone { a, ra, b, rb [open] } and cylinder { a, b, r [open] }
 * (a cylinder is a cone with ra == rb).
 *
 * POV-Ray solves both in a unit space (cones.cpp; povray-semantics.md
 * section 9):
 *   - cylinder: x^2 + y^2 = 1 for 0 <= z <= 1, the axis from the second
 *     end written (z = 0) to the first (z = 1), scaled by radius and length;
 *   - cone: x^2 + y^2 = z^2 for dist <= z <= 1, the apex (radius 0) at the
 *     origin, the wider end at z = 1, scaled by the wider radius and by the
 *     apex-to-wide-end length.
 * Radii equal within 1e-10, or a cone whose narrowing over its length is
 * below 1e-10, is a cylinder.  The ray is mapped into that space and its
 * direction normalised there; roots need 1e-9 < depth < 1e7 in that space
 * and are reported as depth / len, the world parameter.  Caps (unless open)
 * are the planes z = 1 and z = dist, hit when x^2 + y^2 <= 1 resp. dist^2.
 *
 * We do not build the unit-space matrix: with O the point at unit z = 0
 * and w the vector from there to unit z = 1, a point's unit coordinates are
 * z = (P - O).w / |w|^2 and (x, y) = the part of P - O across w, divided by
 * the radius, kept as a 3-vector (its squared length is x^2 + y^2).  The
 * frame needs no square root; nothing is cached in the object.
 */
#include "geom/shapes.h"

typedef struct cone_frame {
    lz_vec3 o;     /* unit z = 0: the cylinder's base end, the cone's (virtual) tip */
    lz_vec3 w;     /* from unit z = 0 to unit z = 1 (the axis times the unit length) */
    double inv_w2; /* 1 / |w|^2 */
    double inv_r;  /* 1 / radius (the unit x, y scale) */
    double dist;   /* cone: unit z of the narrow end; cylinder 0 */
    int cyl;
} cone_frame;

/*
 * POV-Ray's Compute_Cone_Data / Compute_Cylinder_Data without square roots;
 * returns 0 if degenerate.  POV's cone numbers, for an axis of length len
 * from the narrow end (radius rb) to the wide end (ra): the apex lies
 * tmpf = rb len / (ra - rb) before the narrow end, the unit length is
 * tlen = tmpf + len = len ra / (ra - rb), dist = tmpf / tlen = rb / ra, and
 * its "really a cylinder" test (ra - rb) len / tlen < 1e-10 reads
 * (ra - rb)^2 / ra < 1e-10.
 */
static int frame_of(const lz_object *o, cone_frame *f)
{
    /* POV parses cone { apex, apex_radius, base, base_radius } and
       cylinder { apex, base, radius }: unit z runs from base to apex. */
    lz_vec3 apex = o->u.cone.a, base = o->u.cone.b;
    double ra = o->u.cone.ra, rb = o->u.cone.rb;
    lz_vec3 axis = v3_sub(apex, base);
    double len2 = v3_dot(axis, axis);
    if (!(len2 >= LZ_EPSILON * LZ_EPSILON))
        return 0;
    f->cyl = fabs(ra - rb) < LZ_EPSILON;
    if (!f->cyl && ra < rb) { /* the wider end on top */
        lz_vec3 tv = base;
        double tr = rb;
        base = apex, apex = tv;
        rb = ra, ra = tr;
        axis = v3_neg(axis);
    }
    if (!f->cyl && (ra - rb) * (ra - rb) / ra < LZ_EPSILON)
        f->cyl = 1;
    if (!(ra > 0.0))
        return 0;
    f->inv_r = 1.0 / ra;
    if (f->cyl) {
        f->o = base;
        f->w = axis;
        f->inv_w2 = 1.0 / len2;
        f->dist = 0.0;
        return 1;
    }
    double k = ra / (ra - rb); /* tlen / len */
    f->w = v3_scale(axis, k);
    f->o = v3_sub(apex, f->w);
    f->inv_w2 = 1.0 / (len2 * k * k);
    f->dist = rb / ra;
    return 1;
}

/* Unit-space z and across-axis part (a 3-vector) of an object-space offset. */
static void to_unit(const cone_frame *f, lz_vec3 rel, double *z, lz_vec3 *xy)
{
    double a = v3_dot(rel, f->w) * f->inv_w2;
    *z = a;
    *xy = v3_scale(v3_madd(rel, f->w, -a), f->inv_r);
}

/*
 * The roots are solved for the unit-space image of the ray as it comes
 * (not normalised), so they are world parameters at once; POV's tests on
 * the normalised direction become tests against len = |D_unit|: a depth
 * t len > 1e-9, a_norm = a / len^2 > 1e-10, |dz| / len > 1e-10.
 */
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
    double len2 = v3_dot(d, d) + dz * dz;
    if (!(len2 > 0.0))
        return;
    double len = sqrt(len2);
    const double tlo = LZ_CONE_TOL / len, thi = LZ_MAX_DISTANCE / len;
    double zlo = f.cyl ? 0.0 : f.dist;

    double a, b, c, disc, t1, t2, z;
    if (f.cyl) {
        a = v3_dot(d, d);
        b = v3_dot(p, d);
        c = v3_dot(p, p) - 1.0;
    } else {
        a = v3_dot(d, d) - dz * dz;
        b = v3_dot(d, p) - dz * pz;
        c = v3_dot(p, p) - pz * pz;
    }
    if (f.cyl ? a > LZ_EPSILON * len2 : !(fabs(a) < LZ_EPSILON * len2)) {
        disc = b * b - a * c;
        if (disc >= 0.0) {
            disc = sqrt(disc);
            t1 = (-b - disc) / a;
            t2 = (-b + disc) / a;
            z = pz + t1 * dz;
            if (t1 > tlo && t1 < thi && z >= zlo && z <= 1.0)
                lz_roots_push(out, t1, LZ_CONE_SIDE);
            z = pz + t2 * dz;
            if (t2 > tlo && t2 < thi && z >= zlo && z <= 1.0)
                lz_roots_push(out, t2, LZ_CONE_SIDE);
        }
    } else if (!f.cyl && fabs(b) > LZ_EPSILON * len) {
        /* A cone ray parallel to a generator: one root. */
        t1 = -0.5 * c / b;
        z = pz + t1 * dz;
        if (t1 > tlo && t1 < thi && z >= zlo && z <= 1.0)
            lz_roots_push(out, t1, LZ_CONE_SIDE);
    }

    if (!o->u.cone.open && fabs(dz) > LZ_EPSILON * len) {
        double t = (1.0 - pz) / dz;
        lz_vec3 q = v3_madd(p, d, t);
        if (v3_dot(q, q) <= 1.0 && t > tlo && t < thi)
            lz_roots_push(out, t, LZ_CONE_CAP);
        t = (f.dist - pz) / dz;
        q = v3_madd(p, d, t);
        if (v3_dot(q, q) <= (f.cyl ? 1.0 : f.dist * f.dist) && t > tlo && t < thi)
            lz_roots_push(out, t, LZ_CONE_BASE);
    }
}

/*
 * Unit-space normals: side (x, y, 0) for a cylinder, (x, y, -z) for a cone,
 * caps +-z.  The unit -> object map is [R u, R v, H w] plus O, so its inverse
 * transpose takes (x, y, nz) to (across part)/R + w nz/H, i.e.
 * across_object/R^2 + w nz/H.  (Here w is the unit-z vector, of length H.)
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
        double z;
        lz_vec3 xy;
        to_unit(&f, v3_sub(o->has_xform ? lz_obj_point(o, p) : p, f.o), &z, &xy);
        /* across/R^2 = xy/R; w nz / H = w nz / |w|^2 with nz = -z (cone), 0 (cylinder). */
        n = v3_scale(xy, f.inv_r);
        if (!f.cyl)
            n = v3_madd(n, f.w, -z * f.inv_w2);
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
