/* SPDX-License-Identifier: MIT */
/*
 * geom.c - the one dispatch over shapes (see geom.h).
 *
 * The analytic shapes hand back their roots (each already filtered by the
 * shape's own epsilon and maximum distance, povray-semantics.md section 9);
 * here the nearest one in the caller's (tmin, tmax) is kept, which is
 * POV-Ray's FindIntersection with MIN_ISECT_DEPTH (or the 1e-3 of shadow
 * rays) passed in as tmin.  Triangles and meshes intersect themselves since
 * they also fill u, v.  A switch, not function pointers: the set of shapes
 * is closed and the compiler inlines the small cases.
 */
#include "geom/shapes.h"
#include "geom/torus.h" /* chapter branch (issue 5) */
#include "geom/iso.h"   /* chapter branch (issue 5) */

/* The analytic shapes' roots; returns 0 for the shapes that are not analytic. */
static int roots_of(const lz_object *o, const lz_ray *r, lz_roots *rt)
{
    switch (o->shape) {
    case LZ_SHAPE_SPHERE: lz_sphere_roots(o, r, rt); return 1;
    case LZ_SHAPE_PLANE: lz_plane_roots(o, r, rt); return 1;
    case LZ_SHAPE_BOX: lz_box_roots(o, r, rt); return 1;
    case LZ_SHAPE_CYLINDER:
    case LZ_SHAPE_CONE: lz_cone_roots(o, r, rt); return 1;
    case LZ_SHAPE_DISC: lz_disc_roots(o, r, rt); return 1;
    case LZ_SHAPE_TORUS: lz_torus_roots(o, r, rt); return 1;
    case LZ_SHAPE_ISOSURFACE: lz_iso_roots(o, r, rt); return 1;
    default: rt->n = 0; return 0;
    }
}

lz_bbox lz_geom_bounds(const lz_object *o)
{
    switch (o->shape) {
    case LZ_SHAPE_SPHERE: return lz_sphere_bounds(o);
    case LZ_SHAPE_BOX: return lz_box_bounds(o);
    case LZ_SHAPE_CYLINDER:
    case LZ_SHAPE_CONE: return lz_cone_bounds(o);
    case LZ_SHAPE_DISC: return lz_disc_bounds(o);
    case LZ_SHAPE_TRIANGLE: return lz_triangle_bounds(o);
    case LZ_SHAPE_MESH: return lz_mesh_object_bounds(o);
    case LZ_SHAPE_TORUS: return lz_torus_bounds(o);
    case LZ_SHAPE_ISOSURFACE: return lz_iso_bounds(o);
    case LZ_SHAPE_PLANE:
    default: return lz_bbox_unbounded();
    }
}

int lz_geom_intersect(const lz_object *o, const lz_ray *r, double tmin, double tmax, lz_hit *hit)
{
    lz_roots rt;
    if (o->shape == LZ_SHAPE_TRIANGLE)
        return lz_triangle_intersect(o, r, tmin, tmax, hit);
    if (o->shape == LZ_SHAPE_MESH)
        return lz_mesh_object_intersect(o, r, tmin, tmax, hit);
    if (!roots_of(o, r, &rt))
        return 0;
    int best = -1;
    double bt = tmax;
    for (int k = 0; k < rt.n; k++) {
        if (rt.t[k] > tmin && rt.t[k] < bt) {
            bt = rt.t[k];
            best = k;
        }
    }
    if (best < 0)
        return 0;
    hit->t = bt;
    hit->obj = o;
    hit->prim = rt.part[best];
    hit->u = hit->v = 0.0;
    return 1;
}

int lz_geom_occluded(const lz_object *o, const lz_ray *r, double tmin, double tmax)
{
    if (o->shape == LZ_SHAPE_MESH)
        return lz_mesh_object_occluded(o, r, tmin, tmax);
    lz_hit h;
    return lz_geom_intersect(o, r, tmin, tmax, &h);
}

int lz_geom_crossings(const lz_object *o, const lz_ray *r, double tmin, double tmax,
                      lz_crossing *out, int cap)
{
    lz_roots rt;
    lz_hit h;
    if (cap <= 0)
        return 0;
    if (o->shape == LZ_SHAPE_TRIANGLE) {
        if (!lz_triangle_intersect(o, r, tmin, tmax, &h))
            return 0;
        out[0].hit = h;
        return 1;
    }
    if (o->shape == LZ_SHAPE_MESH)
        return lz_mesh_object_crossings(o, r, tmin, tmax, out, cap);
    if (!roots_of(o, r, &rt))
        return 0;
    int n = 0;
    for (int k = 0; k < rt.n; k++) {
        double t = rt.t[k];
        if (!(t > tmin && t < tmax))
            continue;
        /* Insertion sort into out[0..n); at most four roots. */
        int at = n < cap ? n : cap;
        while (at > 0 && out[at - 1].hit.t > t) {
            if (at < cap)
                out[at] = out[at - 1];
            at--;
        }
        if (at < cap) {
            out[at].hit.t = t;
            out[at].hit.obj = o;
            out[at].hit.prim = rt.part[k];
            out[at].hit.u = out[at].hit.v = 0.0;
        }
        if (n < cap)
            n++;
    }
    return n;
}

void lz_geom_normal(const lz_hit *hit, const lz_ray *r, lz_vec3 *geometric, lz_vec3 *shading)
{
    const lz_object *o = hit->obj;
    lz_vec3 p = v3_madd(r->o, r->d, hit->t);
    lz_vec3 n;
    switch (o->shape) {
    case LZ_SHAPE_SPHERE: n = lz_sphere_normal(o, p); break;
    case LZ_SHAPE_PLANE: n = lz_plane_normal(o); break;
    case LZ_SHAPE_BOX: n = lz_box_normal(o, hit->prim); break;
    case LZ_SHAPE_CYLINDER:
    case LZ_SHAPE_CONE: n = lz_cone_normal(o, hit->prim, p); break;
    case LZ_SHAPE_DISC: n = lz_disc_normal(o); break;
    case LZ_SHAPE_TORUS: n = lz_torus_normal(o, p); break;
    case LZ_SHAPE_ISOSURFACE: n = lz_iso_normal(o, hit->prim, p); break;
    case LZ_SHAPE_TRIANGLE: lz_triangle_normal(hit, geometric, shading); return;
    case LZ_SHAPE_MESH: lz_mesh_object_normal(hit, p, geometric, shading); return;
    default: n = v3(0, 1, 0); break;
    }
    *geometric = *shading = n;
}

int lz_geom_inside(const lz_object *o, lz_vec3 p)
{
    switch (o->shape) {
    case LZ_SHAPE_SPHERE: return lz_sphere_inside(o, p);
    case LZ_SHAPE_PLANE: return lz_plane_inside(o, p);
    case LZ_SHAPE_BOX: return lz_box_inside(o, p);
    case LZ_SHAPE_CYLINDER:
    case LZ_SHAPE_CONE: return lz_cone_inside(o, p);
    case LZ_SHAPE_DISC: return lz_disc_inside(o, p);
    case LZ_SHAPE_MESH: return lz_mesh_object_inside(o, p);
    case LZ_SHAPE_TORUS: return lz_torus_inside(o, p);
    case LZ_SHAPE_ISOSURFACE: return lz_iso_inside(o, p);
    case LZ_SHAPE_TRIANGLE: /* no inside, inverse or not (Triangle::Inside) */
    default: return 0;
    }
}
