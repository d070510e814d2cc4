/* SPDX-License-Identifier: MIT */
/*
 * mesh.c - instances of a shared lz_mesh (mesh and mesh2).
 *
 * As POV-Ray's Mesh (mesh.cpp; povray-semantics.md section 9): the ray goes
 * to the mesh's space with its direction normalised there (length len);
 * triangle depths must lie in [1e-6, 1e7] in that space and are reported as
 * depth / len.  The nearest hit comes from the mesh's tree
 * (lz_mesh_accel_intersect, bvh/); without a tree we loop over the
 * triangles.  That loop, lz_mesh_intersect_brute, is also the reference the
 * tests compare the tree against and what Inside() and crossings use.
 *
 * The per-triangle test is POV-Ray's mesh triangle test: face normal
 * normalize((P3 - P1) x (P2 - P1)) and plane distance stored as float, the
 * dominant-axis projection with counter-clockwise ordering, edges inclusive.
 *
 * Shading: a flat face (flat[i], or a mesh without normals) uses its face
 * normal; other faces interpolate their unit vertex normals barycentrically
 * (POV's Smooth_Mesh_Normal is that interpolation, written another way) and
 * normalise, after the inverse transpose of the instance's transform.
 * Inside: only with inside_vector; a ray from the point along it counts the
 * triangles it crosses (odd is inside).  POV ignores `inverse` on a mesh
 * without inside_vector, and so do we.
 */
#include "geom/shapes.h"

#include "bvh/bvh.h"

static lz_vec3 vert(const lz_mesh *m, uint32_t i)
{
    const float *v = m->verts + 3 * (size_t)i;
    return v3(v[0], v[1], v[2]);
}

/* POV's per-triangle data, computed on the fly. */
typedef struct mesh_tri {
    lz_vec3 n;      /* face normal, float-rounded */
    double dist;    /* -n.P1, float-rounded */
    lz_vec3 p[3];   /* vertices in the original order */
    int i, j;       /* projection axes */
    int swapped;    /* POV swaps P1 and P2 to order the projection */
} mesh_tri;

static int setup_tri(const lz_mesh *m, uint32_t k, mesh_tri *t)
{
    const uint32_t *ix = m->tris + 3 * (size_t)k;
    for (int c = 0; c < 3; c++)
        t->p[c] = vert(m, ix[c]);
    lz_vec3 n = v3_cross(v3_sub(t->p[2], t->p[0]), v3_sub(t->p[1], t->p[0]));
    double len = v3_len(n);
    if (len == 0.0)
        return 0;
    n = v3_scale(n, 1.0 / len);
    t->dist = lz_f32(-v3_dot(n, t->p[0]));
    double ax = fabs(n.x), ay = fabs(n.y), az = fabs(n.z);
    int dom = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    t->i = dom == 0 ? 1 : 0;
    t->j = dom == 2 ? 1 : 2;
    t->n = v3(lz_f32(n.x), lz_f32(n.y), lz_f32(n.z));
    double x1 = v3_comp(t->p[0], t->i), y1 = v3_comp(t->p[0], t->j);
    double x2 = v3_comp(t->p[1], t->i), y2 = v3_comp(t->p[1], t->j);
    double x3 = v3_comp(t->p[2], t->i), y3 = v3_comp(t->p[2], t->j);
    t->swapped = (x2 - x3) * (y2 - y1) < (y2 - y3) * (x2 - x1);
    return 1;
}

/*
 * One triangle against a ray in mesh space: depth in [1e-6, 1e7] (POV) and
 * in (tmin, tmax) (caller).  Fills *depth and the weights of p[1], p[2].
 */
static int hit_tri(const mesh_tri *tr, const lz_ray *r, double tmin, double tmax,
                   double *depth, double *u, double *v)
{
    double nd = v3_dot(tr->n, r->d);
    if (fabs(nd) < LZ_EPSILON)
        return 0;
    double t = -(tr->dist + v3_dot(tr->n, r->o)) / nd;
    if (t < LZ_DEPTH_TOL || t > LZ_MAX_DISTANCE || !(t > tmin && t < tmax))
        return 0;
    int i = tr->i, j = tr->j;
    int a = tr->swapped ? 1 : 0, b = tr->swapped ? 0 : 1;
    double x1 = v3_comp(tr->p[a], i), y1 = v3_comp(tr->p[a], j);
    double x2 = v3_comp(tr->p[b], i), y2 = v3_comp(tr->p[b], j);
    double x3 = v3_comp(tr->p[2], i), y3 = v3_comp(tr->p[2], j);
    double s = v3_comp(r->o, i) + t * v3_comp(r->d, i);
    double q = v3_comp(r->o, j) + t * v3_comp(r->d, j);
    double e12 = (x2 - s) * (y2 - y1) - (y2 - q) * (x2 - x1);
    if (e12 < 0.0)
        return 0;
    double e23 = (x3 - s) * (y3 - y2) - (y3 - q) * (x3 - x2);
    if (e23 < 0.0)
        return 0;
    double e31 = (x1 - s) * (y1 - y3) - (y1 - q) * (x1 - x3);
    if (e31 < 0.0)
        return 0;
    double sum = e12 + e23 + e31;
    *depth = t;
    if (sum > 0.0) {
        *u = (tr->swapped ? e23 : e31) / sum;
        *v = e12 / sum;
    } else {
        *u = *v = 1.0 / 3.0;
    }
    return 1;
}

int lz_mesh_intersect_brute(const lz_mesh *m, const lz_ray *r, double tmin, double tmax,
                            lz_hit *hit)
{
    int found = 0;
    for (uint32_t k = 0; k < m->ntris; k++) {
        mesh_tri tr;
        double t, u, v;
        if (!setup_tri(m, k, &tr) || !hit_tri(&tr, r, tmin, tmax, &t, &u, &v))
            continue;
        tmax = t;
        hit->t = t;
        hit->prim = (int)k;
        hit->u = u;
        hit->v = v;
        found = 1;
    }
    return found;
}

/*
 * POV-Ray's mesh does not report every hit.  Its tree (one triangle a leaf)
 * is walked with a priority queue keyed by where the ray enters each box;
 * every triangle hit is reported and becomes the best depth, and the walk
 * stops as soon as the next key exceeds that best depth (mesh.cpp
 * intersect_bbox_tree; no stop for a mesh with inside_vector).  A parent's
 * box holds its children's, so leaves come off the queue in order of their
 * own boxes' keys whatever the tree's shape, and the hits reported are a
 * fixed function of the hits and their boxes: walk them by key, stop at the
 * first key beyond the last depth.  The caller's tmin is applied only after
 * that.  It matters only when a hit lies below tmin (a shadow ray re-hitting
 * a crease at 1e-6 < t < 1e-3): whether a farther triangle is still reported
 * then decides between light and shadow.
 */

/* A triangle's box as POV-Ray stores it (float corner and float lengths) and
 * the ray's entry distance into it: its queue key. */
static double pov_box_key(const lz_mesh *m, uint32_t k, const lz_ray *r)
{
    const uint32_t *ix = m->tris + 3 * (size_t)k;
    const double o[3] = { r->o.x, r->o.y, r->o.z }, d[3] = { r->d.x, r->d.y, r->d.z };
    double key = -HUGE_VAL;
    for (int a = 0; a < 3; a++) {
        if (d[a] == 0.0)
            continue; /* parallel: the slab holds the whole ray (a hit is known) */
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (int c = 0; c < 3; c++) {
            double x = m->verts[3 * (size_t)ix[c] + a];
            lo = x < lo ? x : lo;
            hi = x > hi ? x : hi;
        }
        double ll = lz_f32(lo), len = lz_f32(hi - lo), inv = 1.0 / d[a];
        double near = (ll - o[a]) * inv;
        if (d[a] < 0.0)
            near += len * inv;
        key = near > key ? near : key;
    }
    return key;
}

#define POV_HITS_MAX 64

typedef struct pov_hit {
    double key, t, u, v;
    uint32_t k;
} pov_hit;

/*
 * The nearest hit within (lo, hi) among those POV-Ray's mesh reports (depths
 * in mesh space).  Returns 1 and fills *hit, 0 if none, -1 if the ray has
 * more hits than this emulation holds (the caller keeps its own answer).
 */
static int pov_reported_nearest(const lz_mesh *m, const lz_ray *l, double lo, double hi,
                                lz_hit *hit)
{
    uint32_t ids[POV_HITS_MAX];
    int n = 0;
    if (m->accel) {
        /* Candidates from the tree, a little wider than POV's [1e-6, 1e7]; POV's own
         * test below decides. */
        n = lz_mesh_accel_all_hits(m->accel, m, l, 0.5 * LZ_DEPTH_TOL, 2.0 * LZ_MAX_DISTANCE,
                                   ids, POV_HITS_MAX);
    } else {
        for (uint32_t k = 0; k < m->ntris; k++) {
            mesh_tri tr;
            double t, u, v;
            if (!setup_tri(m, k, &tr) || !hit_tri(&tr, l, -HUGE_VAL, HUGE_VAL, &t, &u, &v))
                continue;
            if (n < POV_HITS_MAX)
                ids[n] = k;
            n++;
        }
    }
    if (n > POV_HITS_MAX)
        return -1;
    pov_hit h[POV_HITS_MAX];
    int nh = 0;
    for (int i = 0; i < n; i++) {
        mesh_tri tr;
        pov_hit x;
        if (!setup_tri(m, ids[i], &tr) || !hit_tri(&tr, l, -HUGE_VAL, HUGE_VAL, &x.t, &x.u, &x.v))
            continue;
        x.k = ids[i];
        x.key = pov_box_key(m, ids[i], l);
        /* Insertion by key (ties: nearer first, then by triangle, so the result is fixed). */
        int at = nh++;
        while (at > 0 && (h[at - 1].key > x.key ||
                          (h[at - 1].key == x.key &&
                           (h[at - 1].t > x.t || (h[at - 1].t == x.t && h[at - 1].k > x.k))))) {
            h[at] = h[at - 1];
            at--;
        }
        h[at] = x;
    }
    double best = HUGE_VAL;
    int found = 0;
    for (int i = 0; i < nh; i++) {
        if (h[i].key > best)
            break; /* POV's walk ends here */
        best = h[i].t;
        if (h[i].t > lo && h[i].t < hi && (!found || h[i].t < hit->t)) {
            hit->t = h[i].t;
            hit->prim = (int)h[i].k;
            hit->u = h[i].u;
            hit->v = h[i].v;
            found = 1;
        }
    }
    return found;
}

/* The instance's ray in mesh space, direction normalised; returns len (0: unusable). */
static double mesh_ray(const lz_object *o, const lz_ray *r, lz_ray *l)
{
    if (!o->has_xform) {
        *l = *r;
        return 1.0;
    }
    *l = lz_obj_ray(o, r);
    double len = v3_len(l->d);
    if (len > 0.0)
        l->d = v3_scale(l->d, 1.0 / len);
    return len;
}

/* The ray in mesh space and the caller's world limits as mesh depths, joined with
 * POV's own [1e-6, 1e7]; returns len (0: unusable). */
static double mesh_range(const lz_object *o, const lz_ray *r, double tmin, double tmax, lz_ray *l,
                         double *lo, double *hi)
{
    double len = mesh_ray(o, r, l);
    *lo = tmin * len;
    *hi = tmax * len;
    if (*lo < LZ_DEPTH_TOL)
        *lo = LZ_DEPTH_TOL;
    if (*hi > LZ_MAX_DISTANCE)
        *hi = LZ_MAX_DISTANCE;
    return len;
}

int lz_mesh_object_intersect(const lz_object *o, const lz_ray *r, double tmin, double tmax,
                             lz_hit *hit)
{
    const lz_mesh *m = o->u.mesh.mesh;
    lz_ray l;
    double lo, hi, len = mesh_range(o, r, tmin, tmax, &l, &lo, &hi);
    if (!(len > 0.0) || !m)
        return 0;
    int ok = m->accel ? lz_mesh_accel_intersect(m->accel, m, &l, lo, hi, hit)
                      : lz_mesh_intersect_brute(m, &l, lo, hi, hit);
    if (!ok)
        return 0;
    if (m->accel) {
        /*
         * The tree finds the triangle with a watertight single-precision test;
         * the depth and weights of that triangle are then recomputed with
         * POV-Ray's double-precision test, so hit points (and what is shaded
         * from them) carry double precision as in POV-Ray.  If POV's test
         * misses (a ray exactly on an edge) the tree's values stand.
         */
        mesh_tri tr;
        double t, u, v;
        if (setup_tri(m, (uint32_t)hit->prim, &tr) &&
            hit_tri(&tr, &l, -HUGE_VAL, HUGE_VAL, &t, &u, &v) && t > lo && t < hi) {
            hit->t = t;
            hit->u = u;
            hit->v = v;
        }
    }
    /*
     * With a hit below the caller's range as well, POV-Ray may not report this
     * one (see pov_reported_nearest); without one, the nearest hit overall is
     * this one and POV reports it.  Meshes with inside_vector report every hit.
     */
    if (lo > LZ_DEPTH_TOL && !o->u.mesh.has_inside) {
        lz_hit near;
        int below = m->accel ? lz_mesh_accel_occluded(m->accel, m, &l, LZ_DEPTH_TOL, lo)
                             : lz_mesh_intersect_brute(m, &l, LZ_DEPTH_TOL, lo, &near);
        if (below) {
            lz_hit rep;
            int r2 = pov_reported_nearest(m, &l, lo, hi, &rep);
            if (r2 == 0)
                return 0;
            if (r2 == 1) {
                hit->t = rep.t;
                hit->prim = rep.prim;
                hit->u = rep.u;
                hit->v = rep.v;
            }
        }
    }
    hit->t /= len;
    hit->obj = o;
    return hit->t > tmin && hit->t < tmax;
}

/*
 * Any hit POV-Ray's mesh reports in (tmin, tmax): the tree's any-hit search,
 * then, only if a hit also lies below tmin, the reported set as in
 * lz_mesh_object_intersect.
 */
int lz_mesh_object_occluded(const lz_object *o, const lz_ray *r, double tmin, double tmax)
{
    const lz_mesh *m = o->u.mesh.mesh;
    if (!m || !m->accel) {
        lz_hit h;
        return lz_mesh_object_intersect(o, r, tmin, tmax, &h);
    }
    lz_ray l;
    double lo, hi, len = mesh_range(o, r, tmin, tmax, &l, &lo, &hi);
    if (!(len > 0.0))
        return 0;
    if (!lz_mesh_accel_occluded(m->accel, m, &l, lo, hi))
        return 0;
    if (lo > LZ_DEPTH_TOL && !o->u.mesh.has_inside &&
        lz_mesh_accel_occluded(m->accel, m, &l, LZ_DEPTH_TOL, lo)) {
        lz_hit rep;
        return pov_reported_nearest(m, &l, lo, hi, &rep) != 0;
    }
    return 1;
}

int lz_mesh_object_crossings(const lz_object *o, const lz_ray *r, double tmin, double tmax,
                             lz_crossing *out, int cap)
{
    const lz_mesh *m = o->u.mesh.mesh;
    lz_ray l;
    double len = mesh_ray(o, r, &l);
    int n = 0;
    if (!(len > 0.0) || !m)
        return 0;
    for (uint32_t k = 0; k < m->ntris; k++) {
        mesh_tri tr;
        double t, u, v;
        if (!setup_tri(m, k, &tr) || !hit_tri(&tr, &l, -HUGE_VAL, HUGE_VAL, &t, &u, &v))
            continue;
        t /= len;
        if (!(t > tmin && t < tmax))
            continue;
        /* Insertion into the sorted prefix; beyond cap the farthest drop off. */
        int at = n < cap ? n : cap;
        while (at > 0 && out[at - 1].hit.t > t) {
            if (at < cap)
                out[at] = out[at - 1];
            at--;
        }
        if (at < cap) {
            out[at].hit.t = t;
            out[at].hit.obj = o;
            out[at].hit.prim = (int)k;
            out[at].hit.u = u;
            out[at].hit.v = v;
        }
        if (n < cap)
            n++;
    }
    return n;
}

void lz_mesh_object_normal(const lz_hit *hit, lz_vec3 p_world, lz_vec3 *geometric,
                           lz_vec3 *shading)
{
    const lz_object *o = hit->obj;
    const lz_mesh *m = o->u.mesh.mesh;
    uint32_t k = (uint32_t)hit->prim;
    mesh_tri tr;
    if (!m || k >= m->ntris || !setup_tri(m, k, &tr)) {
        *geometric = *shading = v3(0, 1, 0);
        return;
    }
    *geometric = lz_obj_normal_to_world(o, tr.n);
    int smooth = m->normals && m->ntris_idx && !(m->flat && m->flat[k]);
    if (!smooth) {
        *shading = *geometric;
        return;
    }
    /* Barycentric weights of the hit point, from the projected areas. */
    lz_vec3 p = o->has_xform ? lz_obj_point(o, p_world) : p_world;
    int i = tr.i, j = tr.j;
    double x0 = v3_comp(tr.p[0], i), y0 = v3_comp(tr.p[0], j);
    double x1 = v3_comp(tr.p[1], i) - x0, y1 = v3_comp(tr.p[1], j) - y0;
    double x2 = v3_comp(tr.p[2], i) - x0, y2 = v3_comp(tr.p[2], j) - y0;
    double xs = v3_comp(p, i) - x0, ys = v3_comp(p, j) - y0;
    double det = x1 * y2 - y1 * x2;
    double u = 0.0, v = 0.0;
    if (det != 0.0) {
        u = (xs * y2 - ys * x2) / det;
        v = (x1 * ys - y1 * xs) / det;
    }
    const uint32_t *ni = m->ntris_idx + 3 * (size_t)k;
    lz_vec3 n = v3(0, 0, 0);
    const double w[3] = {1.0 - u - v, u, v};
    for (int c = 0; c < 3; c++) {
        const float *f = m->normals + 3 * (size_t)ni[c];
        n = v3_madd(n, v3(f[0], f[1], f[2]), w[c]);
    }
    *shading = lz_obj_normal_to_world(o, n);
}

int lz_mesh_object_inside(const lz_object *o, lz_vec3 p_world)
{
    const lz_mesh *m = o->u.mesh.mesh;
    if (!o->u.mesh.has_inside || !m)
        return 0;
    lz_ray r, l;
    r.o = p_world;
    r.d = o->u.mesh.inside_vector;
    if (mesh_ray(o, &r, &l) <= 0.0)
        return 0;
    if (!o->has_xform)
        l.d = v3_norm(l.d);
    unsigned count = 0;
    for (uint32_t k = 0; k < m->ntris; k++) {
        mesh_tri tr;
        double t, u, v;
        if (setup_tri(m, k, &tr) && hit_tri(&tr, &l, -HUGE_VAL, HUGE_VAL, &t, &u, &v))
            count++;
    }
    int in = (count & 1u) != 0;
    return (o->flags & LZ_OBJ_INVERSE) ? !in : in;
}

/* Tight: every vertex through the instance's transform. */
lz_bbox lz_mesh_object_bounds(const lz_object *o)
{
    const lz_mesh *m = o->u.mesh.mesh;
    lz_bbox b = lz_bbox_empty();
    if (!m)
        return b;
    for (uint32_t k = 0; k < m->ntris; k++) {
        const uint32_t *ix = m->tris + 3 * (size_t)k;
        for (int c = 0; c < 3; c++) {
            lz_vec3 q = vert(m, ix[c]);
            b = lz_bbox_add_point(b, o->has_xform ? lz_xform_point(&o->xform, q) : q);
        }
    }
    return b;
}
