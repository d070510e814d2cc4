/* SPDX-License-Identifier: MIT */
/*
 * box.c - box { lo, hi } with its corners sorted per axis.
 *
 * POV-Ray's slab test (Box::Intersect, povray-semantics.md section 9), in
 * object space without renormalising: the entry is searched from t = 0 and
 * the exit from BOUND_HUGE; an axis with |D| <= 1e-10 only checks that the
 * origin lies between its slabs (inclusively).  Where the y or z slab lies
 * within 1e-6 of the current entry or exit, POV keeps the face the ray meets
 * most squarely, which decides the normal at edges; we do the same.  The
 * entry root counts when above 1e-6, the exit root always (the test fails if
 * it is below 1e-6).  POV applies no maximum distance to boxes, so neither do
 * we: a huge floor box still shows at the horizon.
 *
 * Inside is inclusive (the surface is inside), as Box::Inside.
 */
#include "geom/shapes.h"

#define CLOSE_TOL 1e-6

/* Side ids for the low and high slab of each axis. */
static const int SIDE_LO[3] = {LZ_BOX_X0, LZ_BOX_Y0, LZ_BOX_Z0};
static const int SIDE_HI[3] = {LZ_BOX_X1, LZ_BOX_Y1, LZ_BOX_Z1};

/*
 * Does the ray meet face `axis` more squarely than the face already chosen?
 * y is compared with x; z with x or y according to the chosen side.
 */
static int squarer(int axis, double dabs, const double d[3], int chosen)
{
    if (axis == 1)
        return dabs > fabs(d[0]);
    if (chosen == LZ_BOX_X0 || chosen == LZ_BOX_X1)
        return dabs > fabs(d[0]);
    if (chosen == LZ_BOX_Y0 || chosen == LZ_BOX_Y1)
        return dabs > fabs(d[1]);
    return 0;
}

void lz_box_roots(const lz_object *o, const lz_ray *r, lz_roots *out)
{
    lz_ray l = lz_obj_ray(o, r);
    const double p[3] = {l.o.x, l.o.y, l.o.z};
    const double d[3] = {l.d.x, l.d.y, l.d.z};
    const double lo[3] = {o->u.box.lo.x, o->u.box.lo.y, o->u.box.lo.z};
    const double hi[3] = {o->u.box.hi.x, o->u.box.hi.y, o->u.box.hi.z};
    double tmin = 0.0, tmax = LZ_BOUND_HUGE;
    int smin = LZ_BOX_X0, smax = LZ_BOX_X0;
    out->n = 0;

    for (int a = 0; a < 3; a++) {
        /* The slab met first (near) and last (far) along this axis. */
        double near_c, far_c, dabs;
        int near_s, far_s;
        if (d[a] < -LZ_EPSILON) {
            near_c = hi[a], far_c = lo[a], near_s = SIDE_HI[a], far_s = SIDE_LO[a];
            dabs = -d[a];
        } else if (d[a] > LZ_EPSILON) {
            near_c = lo[a], far_c = hi[a], near_s = SIDE_LO[a], far_s = SIDE_HI[a];
            dabs = d[a];
        } else {
            if (p[a] < lo[a] || p[a] > hi[a])
                return;
            continue;
        }
        /* POV's x axis has no closeness tie-break; y and z do (tol 0 for x). */
        double tol = a == 0 ? 0.0 : CLOSE_TOL;
        double t = (far_c - p[a]) / d[a];
        if (t < tmin)
            return;
        if (t <= tmax - tol) {
            smax = far_s;
            tmax = t;
        } else if (a > 0 && t <= tmax + tol && squarer(a, dabs, d, smax)) {
            smax = far_s;
        }
        t = (near_c - p[a]) / d[a];
        if (t >= tmin + tol) {
            if (t > tmax)
                return;
            smin = near_s;
            tmin = t;
        } else if (a > 0 && t >= tmin - tol && squarer(a, dabs, d, smin)) {
            smin = near_s;
        }
    }
    if (tmax < LZ_DEPTH_TOL)
        return;
    if (tmin > LZ_DEPTH_TOL)
        lz_roots_push(out, tmin, smin);
    lz_roots_push(out, tmax, smax);
}

lz_vec3 lz_box_normal(const lz_object *o, int face)
{
    lz_vec3 n = v3(0, 0, 0);
    double s = (face & 1) ? 1.0 : -1.0;
    switch (face >> 1) {
    case 0: n.x = s; break;
    case 1: n.y = s; break;
    default: n.z = s; break;
    }
    if (!o->has_xform)
        return n;
    return lz_obj_normal_to_world(o, n);
}

int lz_box_inside(const lz_object *o, lz_vec3 p)
{
    if (o->has_xform)
        p = lz_obj_point(o, p);
    lz_vec3 lo = o->u.box.lo, hi = o->u.box.hi;
    int in = !(p.x < lo.x || p.x > hi.x || p.y < lo.y || p.y > hi.y || p.z < lo.z || p.z > hi.z);
    return (o->flags & LZ_OBJ_INVERSE) ? !in : in;
}

lz_bbox lz_box_bounds(const lz_object *o)
{
    lz_bbox b;
    b.lo = o->u.box.lo;
    b.hi = o->u.box.hi;
    if (!o->has_xform)
        return b;
    return lz_xform_bbox(&o->xform, b);
}
