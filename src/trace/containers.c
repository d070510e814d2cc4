/* SPDX-License-Identifier: MIT */
/*
 * containers.c - the interiors a primary ray starts in (povray-semantics.md
 * section 4.4; POV-Ray's InitRayContainerState).
 *
 * The order of that list matters: the relative ior for Fresnel looks at its
 * last entry.  With fewer than Bounding_Threshold (3) objects POV-Ray walks
 * the objects in scene order.  Otherwise it walks its bounding-slab tree:
 * infinite objects (planes) first, then the finite ones in the leaf order of
 * the tree Build_BBox_Tree makes (source/backend/bounding/bbox.cpp).  That
 * order is reproduced here from the objects' world bounds: the same median
 * axis choice (including POV-Ray's use of the boxes' lower corners only), a
 * stable sort by box centre (glibc's qsort is a merge sort), the same
 * surface-area split and a leaf size of 4.  This runs once per render.
 */
#include <stdlib.h>

#include "geom/geom.h"
#include "trace/raytree.h"

/* POV-Ray's Bounding_Threshold and BUNCHING_FACTOR. */
#define BOUNDING_THRESHOLD 3
#define BUNCHING_FACTOR 4

typedef struct snode {
    lz_bbox b;
    int obj;        /* object index for a leaf, -1 for an inner node */
    int first, n;   /* inner node: children kids[first .. first + n) */
} snode;

typedef struct stree {
    snode *nodes;
    int nn, capn;
    int *fin;       /* POV-Ray's Finite array: node indices */
    int nfin, capf;
    int *kids;      /* children lists of the inner nodes */
    int nkids, capk;
    int root;
    int axis;       /* sort key axis */
    int oom;
} stree;

/* Room for one more node, Finite entry and `kids` children (the tree has no fixed bound:
 * a split may peel off single objects round after round). */
static int reserve(stree *t, int kids)
{
    if (t->nn + 1 > t->capn) {
        int c = t->capn * 2 + 1;
        snode *n = realloc(t->nodes, (size_t)c * sizeof *n);
        if (!n)
            return 0;
        t->nodes = n;
        t->capn = c;
    }
    if (t->nfin + 1 > t->capf) {
        int c = t->capf * 2 + 1;
        int *n = realloc(t->fin, (size_t)c * sizeof *n);
        if (!n)
            return 0;
        t->fin = n;
        t->capf = c;
    }
    if (t->nkids + kids > t->capk) {
        int c = t->capk * 2 + kids;
        int *n = realloc(t->kids, (size_t)c * sizeof *n);
        if (!n)
            return 0;
        t->kids = n;
        t->capk = c;
    }
    return 1;
}

static double comp(lz_vec3 v, int a) { return a == 0 ? v.x : a == 1 ? v.y : v.z; }

/* find_axis, with POV-Ray's quirk: the upper end also takes the lower corner. */
static int find_axis(const stree *t, int first, int last)
{
    double mn[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, mx[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (int i = first; i < last; i++) {
        const lz_bbox *b = &t->nodes[t->fin[i]].b;
        for (int a = 0; a < 3; a++) {
            double lo = comp(b->lo, a), hi = comp(b->hi, a);
            if (lo < mn[a])
                mn[a] = lo;
            if (hi > mx[a])
                mx[a] = lo;
        }
    }
    int which = 0;
    double d = mx[0] - mn[0];
    if (mx[1] - mn[1] > d) {
        d = mx[1] - mn[1];
        which = 1;
    }
    if (mx[2] - mn[2] > d)
        which = 2;
    return which;
}

static double centre_key(const stree *t, int node, int a)
{
    const lz_bbox *b = &t->nodes[node].b;
    return comp(b->lo, a) + comp(b->hi, a);
}

/* Stable insertion sort of fin[first, last) by box centre on t->axis. */
static void sort_range(stree *t, int first, int last)
{
    for (int i = first + 1; i < last; i++) {
        int v = t->fin[i], j = i;
        double k = centre_key(t, v, t->axis);
        while (j > first && centre_key(t, t->fin[j - 1], t->axis) > k) {
            t->fin[j] = t->fin[j - 1];
            j--;
        }
        t->fin[j] = v;
    }
}

static double half_area(lz_bbox b)
{
    lz_vec3 l = v3_sub(b.hi, b.lo);
    return l.x * (l.y + l.z) + l.y * l.z;
}

static lz_bbox box_union(lz_bbox a, lz_bbox b)
{
    a.lo = v3_min(a.lo, b.lo);
    a.hi = v3_max(a.hi, b.hi);
    return a;
}

/* sort_and_split: returns 1 when fin[first, last) became one node. */
static int sort_and_split(stree *t, int first, int last, double *al, double *ar)
{
    int size = last - first;
    if (size <= 0 || t->oom)
        return 1;
    t->axis = find_axis(t, first, last);
    sort_range(t, first, last);
    lz_bbox acc = lz_bbox_empty();
    for (int i = first; i < last; i++) {
        acc = box_union(acc, t->nodes[t->fin[i]].b);
        al[i - first] = half_area(acc);
    }
    acc = lz_bbox_empty();
    for (int i = last - 1; i >= first; i--) {
        acc = box_union(acc, t->nodes[t->fin[i]].b);
        ar[i - first] = half_area(acc);
    }
    double best = ar[0] * (size - 3.0);
    int best_loc = -1;
    for (int i = 0; i < size - 1; i++) {
        double v = (i + 1) * al[i] + (size - 1 - i) * ar[i + 1];
        if (v < best) {
            best = v;
            best_loc = i + first;
        }
    }
    if (size <= BUNCHING_FACTOR || best_loc < 0) {
        if (!reserve(t, size)) {
            t->oom = 1;
            return 1;
        }
        snode *nd = &t->nodes[t->nn];
        nd->obj = -1;
        nd->first = t->nkids;
        nd->n = size;
        nd->b = lz_bbox_empty();
        for (int i = first; i < last; i++) {
            t->kids[t->nkids++] = t->fin[i];
            nd->b = box_union(nd->b, t->nodes[t->fin[i]].b);
        }
        t->root = t->nn;
        t->fin[t->nfin++] = t->nn++;
        return 1;
    }
    sort_and_split(t, first, best_loc + 1, al, ar);
    sort_and_split(t, best_loc + 1, last, al, ar);
    return 0;
}

static void visit(const lz_scene *s, const stree *t, int node, lz_vec3 p, lz_ilist *out)
{
    const snode *nd = &t->nodes[node];
    if (nd->obj >= 0) {
        const lz_object *o = s->objects[nd->obj];
        if (lz_geom_inside(o, p))
            lz_ilist_append(out, o->interior);
        return;
    }
    for (int i = 0; i < nd->n; i++)
        visit(s, t, t->kids[nd->first + i], p, out);
}

/* The finite objects in slab-tree leaf order; 0 on out of memory. */
static int finite_in_tree_order(const lz_scene *s, lz_vec3 p, lz_ilist *out)
{
    int n = 0;
    for (size_t i = 0; i < s->nobjects; i++)
        n += lz_bbox_is_bounded(s->objects[i]->bounds);
    if (n == 0)
        return 1;
    size_t cap = 2 * (size_t)n + 2;
    stree t;
    t.nodes = malloc(cap * sizeof *t.nodes);
    t.fin = malloc(cap * sizeof *t.fin);
    t.kids = malloc(cap * sizeof *t.kids);
    t.capn = t.capf = t.capk = (int)cap;
    t.oom = 0;
    /* A round never holds more entries than there are objects. */
    double *al = malloc((size_t)n * sizeof *al), *ar = malloc((size_t)n * sizeof *ar);
    int ok = t.nodes && t.fin && t.kids && al && ar;
    if (ok) {
        t.nn = t.nfin = t.nkids = 0;
        t.root = -1;
        for (size_t i = 0; i < s->nobjects; i++) {
            if (!lz_bbox_is_bounded(s->objects[i]->bounds))
                continue;
            snode *nd = &t.nodes[t.nn];
            nd->b = s->objects[i]->bounds;
            nd->obj = (int)i;
            nd->first = nd->n = 0;
            t.fin[t.nfin++] = t.nn++;
        }
        int low = 0, high = t.nfin;
        while (sort_and_split(&t, low, high, al, ar) == 0) {
            low = high;
            high = t.nfin;
        }
        ok = !t.oom && t.root >= 0;
        if (ok)
            visit(s, &t, t.root, p, out);
    }
    free(t.nodes);
    free(t.fin);
    free(t.kids);
    free(al);
    free(ar);
    return ok;
}

void lz_camera_interiors(const lz_scene *s, lz_vec3 p, lz_ilist *out)
{
    out->n = 0;
    if (s->nobjects < BOUNDING_THRESHOLD) {
        for (size_t i = 0; i < s->nobjects; i++)
            if (lz_geom_inside(s->objects[i], p))
                lz_ilist_append(out, s->objects[i]->interior);
        return;
    }
    for (size_t i = 0; i < s->nobjects; i++) {
        const lz_object *o = s->objects[i];
        if (!lz_bbox_is_bounded(o->bounds) && lz_geom_inside(o, p))
            lz_ilist_append(out, o->interior);
    }
    int planes = out->n;
    if (!finite_in_tree_order(s, p, out)) {
        /* Out of memory: the finite objects in scene order instead. */
        out->n = planes;
        for (size_t i = 0; i < s->nobjects; i++) {
            const lz_object *o = s->objects[i];
            if (lz_bbox_is_bounded(o->bounds) && lz_geom_inside(o, p))
                lz_ilist_append(out, o->interior);
        }
    }
}
