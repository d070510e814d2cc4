/* SPDX-License-Identifier: MIT */
/*
 * bvh.c - the generic tree over boxes (the scene's bounded objects).
 *
 * The binned-SAH binary tree of build.c, flattened in depth-first order
 * (a node's left child follows it, the right child's index is stored), with
 * float bounds rounded outward from the callers' double boxes so a box never
 * shrinks.  Traversal is in double: at an inner node both children's boxes
 * are tested and the nearer is visited first, the other pushed with its
 * entry distance so it is skipped once a nearer hit is known.
 *
 * Slab test: a zero direction component gives an infinite reciprocal, and
 * a 0 * inf = NaN slab is skipped (comparisons with NaN are false), so a ray
 * lying in a box face counts as inside.  The far distance is widened by
 * 1 + 2 gamma(3) (Ize, "Robust BVH Ray Traversal", 2013) to cover the
 * rounding of the slab arithmetic; no world-size epsilon anywhere.
 */
#include "bvh/bvh.h"

#include <stdlib.h>
#include <string.h>

#include "bvh/build.h"
#include "bvh/bvh_internal.h"

typedef struct gnode {
    float lo[3], hi[3];
    uint32_t a;     /* inner: right child index; leaf: first entry in prim[] */
    uint32_t count; /* 0 for inner nodes */
} gnode;

struct lz_bvh {
    gnode *nodes;
    uint32_t nnodes;
    uint32_t *prim; /* leaf entries -> primitive index */
    uint32_t n;
};

#define STACK_MAX 256

/* Depth-first copy: returns the index of the copy of slot s. */
static uint32_t flatten(lz_bvh *b, const lz_sah_node *nodes, uint32_t s)
{
    uint32_t me = b->nnodes++;
    gnode *g = &b->nodes[me];
    memcpy(g->lo, nodes[s].lo, sizeof g->lo);
    memcpy(g->hi, nodes[s].hi, sizeof g->hi);
    if (nodes[s].b & LZB_LEAF) {
        g->a = nodes[s].a;
        g->count = nodes[s].b & ~LZB_LEAF;
        return me;
    }
    g->count = 0;
    flatten(b, nodes, nodes[s].a);
    uint32_t r = flatten(b, nodes, nodes[s].b);
    b->nodes[me].a = r;
    return me;
}

lz_bvh *lz_bvh_build(const lz_bbox *boxes, uint32_t n, int threads)
{
    lz_bvh *b = calloc(1, sizeof *b);
    if (!b)
        return NULL;
    b->n = n;
    if (n == 0)
        return b;
    lz_sah_prim *prims = malloc((size_t)n * sizeof *prims);
    if (!prims) {
        free(b);
        return NULL;
    }
    for (uint32_t i = 0; i < n; i++) {
        const double lo[3] = { boxes[i].lo.x, boxes[i].lo.y, boxes[i].lo.z };
        const double hi[3] = { boxes[i].hi.x, boxes[i].hi.y, boxes[i].hi.z };
        for (int k = 0; k < 3; k++) {
            /* A NaN or inverted box becomes a point box at 0: its callback still decides. */
            if (!(lo[k] <= hi[k])) {
                prims[i].lo[k] = prims[i].hi[k] = 0.0f;
                continue;
            }
            prims[i].lo[k] = lz_sah_round_down(lo[k]);
            prims[i].hi[k] = lz_sah_round_up(hi[k]);
        }
    }
    lz_sah_params p = { 4, 1, 1, 0.5 };
    lz_sah_tree t;
    int ok = lz_sah_build(&t, prims, n, threads, &p);
    free(prims);
    if (!ok) {
        free(b);
        return NULL;
    }
    uint32_t nn = t.nnodes;
    b->nodes = malloc((size_t)nn * sizeof *b->nodes);
    if (!b->nodes) {
        lz_sah_free(&t);
        free(b);
        return NULL;
    }
    flatten(b, t.nodes, 0);
    b->prim = t.idx; /* keep the index array, free the sparse nodes */
    t.idx = NULL;
    lz_sah_free(&t);
    return b;
}

void lz_bvh_free(lz_bvh *b)
{
    if (!b)
        return;
    free(b->nodes);
    free(b->prim);
    free(b);
}

size_t lz_bvh_bytes(const lz_bvh *b)
{
    if (!b)
        return 0;
    return sizeof *b + (size_t)b->nnodes * sizeof *b->nodes + (size_t)b->n * sizeof *b->prim;
}

typedef struct gray {
    double o[3], inv[3];
    int neg[3];
} gray;

static const double far_widen = 1.0 + 2.0 * (3.0 * 0x1p-53 / (1.0 - 3.0 * 0x1p-53));

/* Entry distance of the box, or HUGE_VAL when the ray misses it within [tmin, tmax]. */
static inline double box_enter(const gnode *g, const gray *q, double tmin, double tmax)
{
    double tn = tmin, tf = tmax;
    for (int k = 0; k < 3; k++) {
        double n = q->neg[k] ? g->hi[k] : g->lo[k];
        double f = q->neg[k] ? g->lo[k] : g->hi[k];
        double t0 = (n - q->o[k]) * q->inv[k];
        double t1 = (f - q->o[k]) * q->inv[k] * far_widen;
        tn = t0 > tn ? t0 : tn; /* NaN slabs leave the interval as is */
        tf = t1 < tf ? t1 : tf;
    }
    return tn <= tf ? tn : HUGE_VAL;
}

int lz_bvh_traverse(const lz_bvh *b, const lz_ray *r, double tmin, double tmax,
                    lz_bvh_leaf_fn fn, void *ctx)
{
    if (!b || b->n == 0)
        return 0;
    gray q;
    const double d[3] = { r->d.x, r->d.y, r->d.z };
    q.o[0] = r->o.x;
    q.o[1] = r->o.y;
    q.o[2] = r->o.z;
    for (int k = 0; k < 3; k++) {
        q.inv[k] = 1.0 / d[k]; /* +-0 gives +-inf */
        q.neg[k] = q.inv[k] < 0;
    }
    uint32_t stack[STACK_MAX];
    double sdist[STACK_MAX];
    int sp = 0, any = 0;
    const gnode *nodes = b->nodes;
    if (box_enter(&nodes[0], &q, tmin, tmax) == HUGE_VAL)
        return 0;
    uint32_t cur = 0;
    for (;;) {
        const gnode *g = &nodes[cur];
        if (g->count == 0) {
            uint32_t l = cur + 1, rr = g->a;
            double tl = box_enter(&nodes[l], &q, tmin, tmax);
            double tr = box_enter(&nodes[rr], &q, tmin, tmax);
            if (tl != HUGE_VAL || tr != HUGE_VAL) {
                if (tr < tl) {
                    uint32_t tmp = l;
                    l = rr;
                    rr = tmp;
                    double td = tl;
                    tl = tr;
                    tr = td;
                }
                if (tr != HUGE_VAL && sp < STACK_MAX) {
                    stack[sp] = rr;
                    sdist[sp] = tr;
                    sp++;
                }
                cur = l;
                continue;
            }
        } else {
            for (uint32_t i = 0; i < g->count; i++) {
                int k = fn(ctx, b->prim[g->a + i], r, tmin, &tmax);
                if (k == 2)
                    return 1;
                any |= k != 0;
            }
        }
        /* Pop the next subtree that may still hold a nearer hit. */
        for (;;) {
            if (sp == 0)
                return any;
            sp--;
            if (sdist[sp] <= tmax) {
                cur = stack[sp];
                break;
            }
        }
    }
}

uint64_t lz_bvh_hash(const lz_bvh *b)
{
    uint64_t h = 1469598103934665603ull;
    if (!b)
        return h;
    h = lz_sah_fnv(h, b->nodes, (size_t)b->nnodes * sizeof *b->nodes);
    h = lz_sah_fnv(h, b->prim, (size_t)b->n * sizeof *b->prim);
    return h;
}
