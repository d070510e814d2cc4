/* SPDX-License-Identifier: MIT */
/*
 * build.c - binned surface-area-heuristic build of a binary BVH.
 *
 * Each node bins its primitives' centroids into 32 bins on each axis, sweeps
 * the bins from both sides and splits where the SAH cost is lowest.  The top
 * of the tree is built on the calling thread until the pending subtrees are
 * small; those are then built by a pool of threads pulling them from a shared
 * counter.  Slots are fixed by the primitive ranges (build.h), so the tree is
 * identical for every thread count.  All min/max helpers ignore NaN (a
 * comparison with NaN is false), so bad input gives a valid tree.
 */
#include "bvh/build.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define NBINS 32
/* Past this depth the builder halves ranges by index so depth stays bounded. */
#define MAX_SAH_DEPTH 64

float lzb_round_down(double v)
{
    float f = (float)v;
    if ((double)f > v)
        f = nextafterf(f, -HUGE_VALF);
    return f;
}

float lzb_round_up(double v)
{
    float f = (float)v;
    if ((double)f < v)
        f = nextafterf(f, HUGE_VALF);
    return f;
}

int lzb_threads(int threads)
{
    if (threads > 0)
        return threads;
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    if (n < 1)
        n = 1;
    if (n > 64)
        n = 64;
    return (int)n;
}

/* ---- a tiny thread pool: parallel for over an atomic counter ---- */

typedef struct pfor {
    void (*fn)(void *ctx, uint32_t i);
    void *ctx;
    uint32_t n;
    uint32_t next;
} pfor;

static void *pfor_worker(void *arg)
{
    pfor *p = arg;
    for (;;) {
        uint32_t i = __atomic_fetch_add(&p->next, 1u, __ATOMIC_RELAXED);
        if (i >= p->n)
            break;
        p->fn(p->ctx, i);
    }
    return NULL;
}

int lzb_parallel_for(int threads, uint32_t n, void (*fn)(void *ctx, uint32_t i), void *ctx)
{
    pfor p;
    p.fn = fn;
    p.ctx = ctx;
    p.n = n;
    p.next = 0;
    if (threads > (int)n)
        threads = (int)n;
    pthread_t tid[64];
    int started = 0;
    for (int k = 1; k < threads && k < 64; k++) {
        if (pthread_create(&tid[started], NULL, pfor_worker, &p) != 0)
            break; /* fewer threads: the work still gets done below */
        started++;
    }
    pfor_worker(&p);
    for (int k = 0; k < started; k++)
        pthread_join(tid[k], NULL);
    return 1;
}

/* ---- boxes ---- */

typedef struct fbox {
    float lo[3], hi[3];
} fbox;

static void fbox_empty(fbox *b)
{
    for (int k = 0; k < 3; k++) {
        b->lo[k] = HUGE_VALF;
        b->hi[k] = -HUGE_VALF;
    }
}

static inline void fbox_grow(fbox *b, const float *lo, const float *hi)
{
    for (int k = 0; k < 3; k++) {
        if (lo[k] < b->lo[k])
            b->lo[k] = lo[k];
        if (hi[k] > b->hi[k])
            b->hi[k] = hi[k];
    }
}

static inline void fbox_grow_box(fbox *b, const fbox *o) { fbox_grow(b, o->lo, o->hi); }

/* Half the surface area; 0 for an empty box. */
static double fbox_area(const fbox *b)
{
    double dx = (double)b->hi[0] - b->lo[0];
    double dy = (double)b->hi[1] - b->lo[1];
    double dz = (double)b->hi[2] - b->lo[2];
    if (!(dx >= 0 && dy >= 0 && dz >= 0))
        return 0.0;
    return dx * dy + dy * dz + dz * dx;
}

/* ---- the builder ---- */

typedef struct task {
    uint32_t b, e, slot, depth;
    fbox bounds;  /* of the primitives' boxes */
    fbox cbounds; /* of their centroids (stored doubled: lo + hi) */
} task;

typedef struct builder {
    const lzb_prim *prims;
    uint32_t *idx;
    lzb_node *nodes;
    lzb_params p;
    /* Top phase: subtrees at most this large are deferred to the pool. */
    uint32_t defer_below;
    task *pending;
    uint32_t npending, cap_pending;
    int oom;
} builder;

static inline float cent(const lzb_prim *pr, int axis) { return pr->lo[axis] + pr->hi[axis]; }

static inline double blocks(uint32_t n, uint32_t block) { return (double)((n + block - 1) / block); }

/* The bin of a centroid coordinate; the same expression for binning and partitioning. */
static inline int bin_of(float c, float cmin, float scale)
{
    float f = (c - cmin) * scale;
    if (!(f > 0.0f))
        return 0;
    if (f >= (float)(NBINS - 1))
        return NBINS - 1;
    return (int)f;
}

static void make_leaf(builder *B, const task *t)
{
    lzb_node *n = &B->nodes[t->slot];
    memcpy(n->lo, t->bounds.lo, sizeof n->lo);
    memcpy(n->hi, t->bounds.hi, sizeof n->hi);
    n->a = t->b;
    n->b = LZB_LEAF | (t->e - t->b);
}

/* Splits [b, e) at its middle index; child bounds by two passes. */
static uint32_t split_middle(builder *B, const task *t, task *l, task *r)
{
    uint32_t m = t->b + (t->e - t->b) / 2;
    fbox *bx[2] = { &l->bounds, &r->bounds }, *cb[2] = { &l->cbounds, &r->cbounds };
    for (int s = 0; s < 2; s++) {
        fbox_empty(bx[s]);
        fbox_empty(cb[s]);
    }
    for (uint32_t i = t->b; i < t->e; i++) {
        const lzb_prim *pr = &B->prims[B->idx[i]];
        int s = i >= m;
        float c[3] = { cent(pr, 0), cent(pr, 1), cent(pr, 2) };
        fbox_grow(bx[s], pr->lo, pr->hi);
        fbox_grow(cb[s], c, c);
    }
    return m;
}

/*
 * Binned SAH split.  Returns the split index m (b < m < e), or 0 when no
 * split beats `leaf_cost` (then *made_leaf is set) or no bin split exists.
 */
static uint32_t split_sah(builder *B, const task *t, task *l, task *r, int *made_leaf)
{
    const uint32_t nprim = t->e - t->b;
    typedef struct bin {
        fbox box;
        uint32_t n;
    } bin;
    bin bins[3][NBINS];
    float scale[3];
    int live[3];
    for (int a = 0; a < 3; a++) {
        float ext = t->cbounds.hi[a] - t->cbounds.lo[a];
        live[a] = ext > 0.0f && isfinite(ext);
        scale[a] = live[a] ? (float)NBINS / ext : 0.0f;
        for (int k = 0; k < NBINS; k++) {
            fbox_empty(&bins[a][k].box);
            bins[a][k].n = 0;
        }
    }
    *made_leaf = 0;
    if (!live[0] && !live[1] && !live[2])
        return 0;
    for (uint32_t i = t->b; i < t->e; i++) {
        const lzb_prim *pr = &B->prims[B->idx[i]];
        for (int a = 0; a < 3; a++) {
            int k = bin_of(cent(pr, a), t->cbounds.lo[a], scale[a]);
            bin *bn = &bins[a][k];
            fbox_grow(&bn->box, pr->lo, pr->hi);
            bn->n++;
        }
    }
    double best = HUGE_VAL;
    int best_axis = -1, best_k = 0;
    for (int a = 0; a < 3; a++) {
        if (!live[a])
            continue;
        double rcost[NBINS];
        fbox acc;
        fbox_empty(&acc);
        uint32_t cnt = 0;
        for (int k = NBINS - 1; k > 0; k--) {
            fbox_grow_box(&acc, &bins[a][k].box);
            cnt += bins[a][k].n;
            rcost[k] = cnt ? fbox_area(&acc) * blocks(cnt, B->p.block) : -1.0;
        }
        fbox_empty(&acc);
        cnt = 0;
        for (int k = 1; k < NBINS; k++) {
            fbox_grow_box(&acc, &bins[a][k - 1].box);
            cnt += bins[a][k - 1].n;
            if (cnt == 0 || cnt == nprim)
                continue;
            double c = fbox_area(&acc) * blocks(cnt, B->p.block) + rcost[k];
            if (c < best) {
                best = c;
                best_axis = a;
                best_k = k;
            }
        }
    }
    if (best_axis < 0)
        return 0;
    double area = fbox_area(&t->bounds);
    if (B->p.sah_leaf && nprim <= B->p.max_leaf) {
        double leaf_cost = area * blocks(nprim, B->p.block);
        if (leaf_cost <= B->p.cost_trav * area + best) {
            *made_leaf = 1;
            return 0;
        }
    }
    /* Partition: bins below best_k go left.  In place, two pointers. */
    const int a = best_axis;
    const float cmin = t->cbounds.lo[a], sc = scale[a];
    uint32_t i = t->b, j = t->e;
    fbox_empty(&l->cbounds);
    fbox_empty(&r->cbounds);
    while (i < j) {
        const lzb_prim *pr = &B->prims[B->idx[i]];
        float c[3] = { cent(pr, 0), cent(pr, 1), cent(pr, 2) };
        if (bin_of(c[a], cmin, sc) < best_k) {
            fbox_grow(&l->cbounds, c, c);
            i++;
        } else {
            fbox_grow(&r->cbounds, c, c);
            j--;
            uint32_t tmp = B->idx[i];
            B->idx[i] = B->idx[j];
            B->idx[j] = tmp;
        }
    }
    fbox_empty(&l->bounds);
    fbox_empty(&r->bounds);
    for (int k = 0; k < NBINS; k++)
        fbox_grow_box(k < best_k ? &l->bounds : &r->bounds, &bins[a][k].box);
    return i;
}

static void push_pending(builder *B, const task *t)
{
    if (B->npending == B->cap_pending) {
        uint32_t nc = B->cap_pending ? 2 * B->cap_pending : 64;
        task *np = realloc(B->pending, nc * sizeof *np);
        if (!np) {
            B->oom = 1;
            return;
        }
        B->pending = np;
        B->cap_pending = nc;
    }
    B->pending[B->npending++] = *t;
}

static void build_rec(builder *B, const task *t, int top)
{
    uint32_t n = t->e - t->b;
    if (top && n <= B->defer_below) {
        push_pending(B, t);
        return;
    }
    if (n <= 1 || (!B->p.sah_leaf && n <= B->p.max_leaf)) {
        make_leaf(B, t);
        return;
    }
    task l, r;
    uint32_t m = 0;
    int made_leaf = 0;
    if (t->depth < MAX_SAH_DEPTH)
        m = split_sah(B, t, &l, &r, &made_leaf);
    if (made_leaf || (m == 0 && n <= B->p.max_leaf)) {
        make_leaf(B, t);
        return;
    }
    if (m == 0)
        m = split_middle(B, t, &l, &r);
    l.b = t->b;
    l.e = m;
    r.b = m;
    r.e = t->e;
    l.depth = r.depth = t->depth + 1;
    l.slot = t->slot + 1;
    r.slot = t->slot + 2 * (m - t->b);
    lzb_node *nd = &B->nodes[t->slot];
    memcpy(nd->lo, t->bounds.lo, sizeof nd->lo);
    memcpy(nd->hi, t->bounds.hi, sizeof nd->hi);
    nd->a = l.slot;
    nd->b = r.slot;
    build_rec(B, &l, top);
    build_rec(B, &r, top);
}

static void build_pending(void *ctx, uint32_t i)
{
    builder *B = ctx;
    build_rec(B, &B->pending[i], 0);
}

int lzb_build(lzb_tree *t, const lzb_prim *prims, uint32_t n, int threads, const lzb_params *p)
{
    memset(t, 0, sizeof *t);
    t->n = n;
    if (n == 0)
        return 1;
    t->nodes = malloc((2 * (size_t)n - 1) * sizeof *t->nodes);
    t->idx = malloc((size_t)n * sizeof *t->idx);
    if (!t->nodes || !t->idx) {
        lzb_free(t);
        return 0;
    }
    builder B;
    memset(&B, 0, sizeof B);
    B.prims = prims;
    B.idx = t->idx;
    B.nodes = t->nodes;
    B.p = *p;
    if (B.p.max_leaf < 1)
        B.p.max_leaf = 1;
    if (B.p.block < 1)
        B.p.block = 1;
    task root;
    root.b = 0;
    root.e = n;
    root.slot = 0;
    root.depth = 0;
    fbox_empty(&root.bounds);
    fbox_empty(&root.cbounds);
    for (uint32_t i = 0; i < n; i++) {
        t->idx[i] = i;
        float c[3] = { cent(&prims[i], 0), cent(&prims[i], 1), cent(&prims[i], 2) };
        fbox_grow(&root.bounds, prims[i].lo, prims[i].hi);
        fbox_grow(&root.cbounds, c, c);
    }
    threads = lzb_threads(threads);
    int top = threads > 1 && n > 4096;
    B.defer_below = top ? n / (16u * (uint32_t)threads) : 0;
    if (B.defer_below < 1024)
        B.defer_below = 1024;
    build_rec(&B, &root, top);
    if (!B.oom && B.npending)
        lzb_parallel_for(threads, B.npending, build_pending, &B);
    free(B.pending);
    if (B.oom) {
        lzb_free(t);
        return 0;
    }
    return 1;
}

void lzb_free(lzb_tree *t)
{
    free(t->nodes);
    free(t->idx);
    t->nodes = NULL;
    t->idx = NULL;
}
