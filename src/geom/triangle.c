/* SPDX-License-Identifier: MIT */
/*
 * triangle.c - triangle { p1, p2, p3 } and smooth_triangle { p1, n1, ... }.
 *
 * POV-Ray's test (triangle.cpp; povray-semantics.md section 9): the plane of
 * the unit normal n = normalize((p1 - p2) x (p3 - p2)); |n.D| < 1e-10 is a
 * miss; the plane root must lie in [1e-6, 1e7]; then the hit is projected
 * along the dominant axis of n and tested against the three edges with the
 * vertices ordered counter-clockwise in that projection (POV swaps p1 and p2
 * when they are not).  Each edge test rejects only a strictly negative edge
 * function, so points on edges and vertices count.
 *
 * POV-Ray bakes transforms into the vertices; a triangle that still carries
 * a transform here is intersected in object space (t is shared because the
 * direction is not renormalised).  The edge functions give the barycentric
 * weights for free, so the hit's u, v (weights of p[1], p[2]) are filled at
 * once.  Triangles have no inside, inverse or not (Triangle::Inside).
 *
 * smooth_triangle: POV-Ray sets DEGENERATE_FLAG, and the triangle is never
 * hit (Parse_Smooth_Triangle warns "Degenerate triangle"), unless the three
 * vertex normals lie strictly on the same side of the plane.  The shading
 * normal is normalize(sum of barycentric weight * vertex normal); with a
 * transform each vertex normal is first taken to world space and
 * normalised (POV's Scale / Rotate of a smooth triangle).
 */
#include "geom/shapes.h"

int lz_triangle_intersect(const lz_object *o, const lz_ray *r, double tmin, double tmax,
                          lz_hit *hit)
{
    lz_ray l = lz_obj_ray(o, r);
    const lz_vec3 *p = o->u.tri.p;
    lz_vec3 nn = v3_cross(v3_sub(p[0], p[1]), v3_sub(p[2], p[1]));
    double nlen = v3_len(nn);
    if (nlen == 0.0)
        return 0; /* degenerate: POV drops it */
    lz_vec3 n = v3_scale(nn, 1.0 / nlen);
    if (o->u.tri.smooth) {
        /* POV marks a smooth triangle degenerate (and never hits it) unless its
           vertex normals all lie strictly on one side of its plane. */
        double a = v3_dot(n, o->u.tri.n[0]), b = v3_dot(n, o->u.tri.n[1]);
        double c = v3_dot(n, o->u.tri.n[2]);
        if (!((a < 0.0 && b < 0.0 && c < 0.0) || (a > 0.0 && b > 0.0 && c > 0.0)))
            return 0;
    }
    double nd = v3_dot(n, l.d);
    if (fabs(nd) < LZ_EPSILON)
        return 0;
    double t = -(-v3_dot(n, p[0]) + v3_dot(n, l.o)) / nd;
    if (t < LZ_DEPTH_TOL || t > LZ_MAX_DISTANCE || !(t > tmin && t < tmax))
        return 0;

    /* Project along the dominant axis: (i, j) are the two other axes. */
    double ax = fabs(n.x), ay = fabs(n.y), az = fabs(n.z);
    int dom = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    int i = dom == 0 ? 1 : 0, j = dom == 2 ? 1 : 2;
    double x1 = v3_comp(p[0], i), y1 = v3_comp(p[0], j);
    double x2 = v3_comp(p[1], i), y2 = v3_comp(p[1], j);
    double x3 = v3_comp(p[2], i), y3 = v3_comp(p[2], j);
    int swapped = (x2 - x3) * (y2 - y1) < (y2 - y3) * (x2 - x1);
    if (swapped) { /* POV's swap of p1 and p2 */
        double tx = x1, ty = y1;
        x1 = x2, y1 = y2;
        x2 = tx, y2 = ty;
    }
    double s = v3_comp(l.o, i) + t * v3_comp(l.d, i);
    double q = v3_comp(l.o, j) + t * v3_comp(l.d, j);
    /*
     * Edge functions; POV rejects a < b, and for finite doubles a < b exactly
     * when a - b < 0, so the differences serve both as the tests and as
     * (twice) the areas opposite p3, p1, p2 of the ordered triangle.
     */
    double e12 = (x2 - s) * (y2 - y1) - (y2 - q) * (x2 - x1);
    if (e12 < 0.0)
        return 0;
    double e23 = (x3 - s) * (y3 - y2) - (y3 - q) * (x3 - x2);
    if (e23 < 0.0)
        return 0;
    double e31 = (x1 - s) * (y1 - y3) - (y1 - q) * (x1 - x3);
    if (e31 < 0.0)
        return 0;
    hit->t = t;
    hit->obj = o;
    hit->prim = 0;
    double sum = e12 + e23 + e31;
    if (sum > 0.0) {
        /* Weights of the original p[1] and p[2]: p[1] is the ordered p1 if swapped. */
        hit->u = (swapped ? e23 : e31) / sum;
        hit->v = e12 / sum;
    } else {
        hit->u = hit->v = 1.0 / 3.0;
    }
    return 1;
}

void lz_triangle_normal(const lz_hit *hit, lz_vec3 *geometric, lz_vec3 *shading)
{
    const lz_object *o = hit->obj;
    lz_vec3 p[3];
    for (int k = 0; k < 3; k++)
        p[k] = o->has_xform ? lz_xform_point(&o->xform, o->u.tri.p[k]) : o->u.tri.p[k];
    /* POV computes the normal from the (baked) world vertices. */
    *geometric = v3_norm(v3_cross(v3_sub(p[0], p[1]), v3_sub(p[2], p[1])));
    if (!o->u.tri.smooth) {
        *shading = *geometric;
        return;
    }
    lz_vec3 n[3];
    for (int k = 0; k < 3; k++)
        n[k] = o->has_xform ? lz_obj_normal_to_world(o, o->u.tri.n[k]) : o->u.tri.n[k];
    double u = hit->u, v = hit->v;
    lz_vec3 s = v3_scale(n[0], 1.0 - u - v);
    s = v3_madd(s, n[1], u);
    s = v3_madd(s, n[2], v);
    *shading = v3_norm(s);
}

lz_bbox lz_triangle_bounds(const lz_object *o)
{
    lz_bbox b = lz_bbox_empty();
    for (int k = 0; k < 3; k++) {
        lz_vec3 q = o->u.tri.p[k];
        b = lz_bbox_add_point(b, o->has_xform ? lz_xform_point(&o->xform, q) : q);
    }
    return b;
}
