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
/* madvise and MADV_HUGEPAGE are outside POSIX: ask glibc for them in this file only. */
#if defined(__linux__) && !defined(_DEFAULT_SOURCE)
#define _DEFAULT_SOURCE 1
#endif

#include "bvh/build.h"

#if defined(__SSE2__) && !defined(LZ_NO_SIMD)
#define LZB_SSE 1
#include <emmintrin.h>
#else
#define LZB_SSE 0
#endif

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif

#define NBINS 32
/* Past this depth the builder halves ranges by index so depth stays bounded. */
#define MAX_SAH_DEPTH 64

float lz_sah_round_down(double v)
{
    float f = (float)v;
    if ((double)f > v)
        f = nextafterf(f, -HUGE_VALF);
    return f;
}

float lz_sah_round_up(double v)
{
    float f = (float)v;
    if ((double)f < v)
        f = nextafterf(f, HUGE_VALF);
    return f;
}

void *lz_sah_alloc(size_t n)
{
    void *p = NULL;
    if (n == 0)
        n = 64;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    /* Big arrays on 2 MB pages where the kernel allows it (transparent huge pages
     * in madvise mode): one page fault instead of 512, and fewer TLB misses. */
    if (n >= ((size_t)4 << 20)) {
        if (posix_memalign(&p, (size_t)2 << 20, n) != 0)
            return NULL;
        madvise(p, n, MADV_HUGEPAGE);
        return p;
    }
#endif
    if (posix_memalign(&p, 64, n) != 0)
        return NULL;
    return p;
}

int lz_sah_threads(int threads)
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

int lz_sah_parallel_for(int threads, uint32_t n, void (*fn)(void *ctx, uint32_t i), void *ctx)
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

/* Branch-free min/max (minss/maxss); a NaN in lo/hi leaves the box as it was. */
static inline float fmin_keep(float x, float acc) { return x < acc ? x : acc; }
static inline float fmax_keep(float x, float acc) { return x > acc ? x : acc; }

static inline void fbox_grow(fbox *b, const float *lo, const float *hi)
{
    b->lo[0] = fmin_keep(lo[0], b->lo[0]);
    b->lo[1] = fmin_keep(lo[1], b->lo[1]);
    b->lo[2] = fmin_keep(lo[2], b->lo[2]);
    b->hi[0] = fmax_keep(hi[0], b->hi[0]);
    b->hi[1] = fmax_keep(hi[1], b->hi[1]);
    b->hi[2] = fmax_keep(hi[2], b->hi[2]);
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
    uint32_t b, e, depth;
    fbox bounds;  /* of the primitives' boxes */
    fbox cbounds; /* of their centroids (stored doubled: lo + hi) */
} task;

typedef struct builder {
    lz_sah_prim *refs;
    uint32_t *idx;
    lz_sah_params p;
    /* Top phase: subtrees at most this large are deferred to the pool. */
    uint32_t defer_below;
    task *pending;
    uint32_t npending, cap_pending;
    int oom;
    int threads; /* for binning the top nodes in parallel */
    int in_top;  /* 1 while the calling thread builds the top of the tree */
} builder;

static inline float cent(const lz_sah_prim *pr, int axis) { return pr->lo[axis] + pr->hi[axis]; }

/* Leaf tests for n primitives; block is 1 or 4 in practice, so avoid the division then. */
static inline double blocks(uint32_t n, uint32_t block)
{
    if (block == 4)
        return (double)((n + 3) >> 2);
    if (block == 1)
        return (double)n;
    return (double)((n + block - 1) / block);
}

/* The bin of a centroid coordinate; the same expression for binning and partitioning. */
static inline int bin_of(float c, float cmin, float scale, int nb)
{
    float f = (c - cmin) * scale;
    if (!(f > 0.0f))
        return 0;
    if (f >= (float)(nb - 1))
        return nb - 1;
    return (int)f;
}

/* A growable node array: the top of the tree has one, each task another. */
typedef struct narr {
    lz_sah_node *p;
    uint32_t n, cap;
    int oom;
} narr;

/* Child values >= this (and below LZB_LEAF) in the top array name pending task value - PENDING_MIN. */
#define PENDING_MIN 0x40000000u

static uint32_t narr_alloc(narr *a)
{
    if (a->n == a->cap) {
        uint32_t nc = a->cap ? 2 * a->cap : 256;
        lz_sah_node *np = realloc(a->p, (size_t)nc * sizeof *np);
        if (!np) {
            a->oom = 1;
            return UINT32_MAX;
        }
        a->p = np;
        a->cap = nc;
    }
    return a->n++;
}

static uint32_t make_leaf(builder *B, const task *t, narr *out)
{
    uint32_t me = narr_alloc(out);
    if (me == UINT32_MAX)
        return 0;
    lz_sah_node *n = &out->p[me];
    memcpy(n->lo, t->bounds.lo, sizeof n->lo);
    memcpy(n->hi, t->bounds.hi, sizeof n->hi);
    n->a = t->b;
    n->b = LZB_LEAF | (t->e - t->b);
    for (uint32_t i = t->b; i < t->e; i++)
        B->idx[i] = B->refs[i].id;
    return me;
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
        const lz_sah_prim *pr = &B->refs[i];
        int s = i >= m;
        float c[3] = { cent(pr, 0), cent(pr, 1), cent(pr, 2) };
        fbox_grow(bx[s], pr->lo, pr->hi);
        fbox_grow(cb[s], c, c);
    }
    return m;
}

/* Bins of one node on the three axes. */
typedef struct binset {
    float box[3][NBINS][8]; /* a bin's lower corner in [0..3], upper in [4..7]: one 32-byte run */
    uint32_t n[3][NBINS];
} binset;
#define lo_of(s, a, k) (&(s)->box[a][k][0])
#define hi_of(s, a, k) (&(s)->box[a][k][4])

typedef struct binjob {
    const lz_sah_prim *refs;
    uint32_t b, e;
    int nb;
    float cmin[4], scale[4];
} binjob;

static void bins_clear(binset *s, int nb)
{
    for (int a = 0; a < 3; a++)
        for (int k = 0; k < nb; k++) {
            for (int c = 0; c < 4; c++) {
                lo_of(s, a, k)[c] = HUGE_VALF;
                hi_of(s, a, k)[c] = -HUGE_VALF;
            }
            s->n[a][k] = 0;
        }
}

static void bins_merge(binset *d, const binset *s, int nb)
{
    for (int a = 0; a < 3; a++)
        for (int k = 0; k < nb; k++) {
            for (int c = 0; c < 3; c++) {
                lo_of(d, a, k)[c] = fmin_keep(lo_of(s, a, k)[c], lo_of(d, a, k)[c]);
                hi_of(d, a, k)[c] = fmax_keep(hi_of(s, a, k)[c], hi_of(d, a, k)[c]);
            }
            d->n[a][k] += s->n[a][k];
        }
}

/* Bins refs[b, e) into s (cleared by the caller); the same bins as bin_of. */
static void bin_range(const binjob *j, uint32_t b, uint32_t e, binset *s)
{
    const int nb = j->nb;
#if LZB_SSE
    const __m128 cmin = _mm_loadu_ps(j->cmin), scale = _mm_loadu_ps(j->scale);
    const __m128 zero = _mm_setzero_ps(), top = _mm_set1_ps((float)(nb - 1));
    /*
     * Neighbouring primitives often fall in the same bins; a second set of
     * bins for every other primitive halves the chains of dependent
     * load-min-store updates.
     */
    binset *s2 = NULL, local;
    uint32_t i = b;
    if (e - b >= 512) {
        s2 = &local;
        bins_clear(s2, nb);
        /* Two primitives an iteration, one into each set: independent chains. */
        for (; i + 1 < e; i += 2) {
            const lz_sah_prim *p0 = &j->refs[i], *p1 = &j->refs[i + 1];
#if defined(__GNUC__)
            __builtin_prefetch(p0 + 16);
#endif
            __m128 lo0 = _mm_loadu_ps(p0->lo), hi0 = _mm_loadu_ps(p0->hi);
            __m128 lo1 = _mm_loadu_ps(p1->lo), hi1 = _mm_loadu_ps(p1->hi);
            __m128 f0 = _mm_mul_ps(_mm_sub_ps(_mm_add_ps(lo0, hi0), cmin), scale);
            __m128 f1 = _mm_mul_ps(_mm_sub_ps(_mm_add_ps(lo1, hi1), cmin), scale);
            f0 = _mm_min_ps(_mm_max_ps(f0, zero), top);
            f1 = _mm_min_ps(_mm_max_ps(f1, zero), top);
            int k0[4], k1[4];
            _mm_storeu_si128((__m128i *)k0, _mm_cvttps_epi32(f0));
            _mm_storeu_si128((__m128i *)k1, _mm_cvttps_epi32(f1));
            for (int a = 0; a < 3; a++) {
                float *bl0 = lo_of(s, a, k0[a]), *bh0 = hi_of(s, a, k0[a]);
                float *bl1 = lo_of(s2, a, k1[a]), *bh1 = hi_of(s2, a, k1[a]);
                _mm_storeu_ps(bl0, _mm_min_ps(lo0, _mm_loadu_ps(bl0)));
                _mm_storeu_ps(bh0, _mm_max_ps(hi0, _mm_loadu_ps(bh0)));
                _mm_storeu_ps(bl1, _mm_min_ps(lo1, _mm_loadu_ps(bl1)));
                _mm_storeu_ps(bh1, _mm_max_ps(hi1, _mm_loadu_ps(bh1)));
                s->n[a][k0[a]]++;
                s2->n[a][k1[a]]++;
            }
        }
    }
    for (; i < e; i++) {
        const lz_sah_prim *pr = &j->refs[i];
        __m128 lo = _mm_loadu_ps(pr->lo), hi = _mm_loadu_ps(pr->hi);
        __m128 f = _mm_mul_ps(_mm_sub_ps(_mm_add_ps(lo, hi), cmin), scale);
        f = _mm_min_ps(_mm_max_ps(f, zero), top); /* a NaN becomes 0, as in bin_of */
        int k[4];
        _mm_storeu_si128((__m128i *)k, _mm_cvttps_epi32(f));
        for (int a = 0; a < 3; a++) {
            float *bl = lo_of(s, a, k[a]), *bh = hi_of(s, a, k[a]);
            _mm_storeu_ps(bl, _mm_min_ps(lo, _mm_loadu_ps(bl))); /* NaN in lo: keeps the bin */
            _mm_storeu_ps(bh, _mm_max_ps(hi, _mm_loadu_ps(bh)));
            s->n[a][k[a]]++;
        }
    }
    if (s2)
        bins_merge(s, s2, nb);
#else
    for (uint32_t i = b; i < e; i++) {
        const lz_sah_prim *pr = &j->refs[i];
        for (int a = 0; a < 3; a++) {
            int k = bin_of(cent(pr, a), j->cmin[a], j->scale[a], nb);
            float *bl = lo_of(s, a, k), *bh = hi_of(s, a, k);
            for (int c = 0; c < 3; c++) {
                bl[c] = fmin_keep(pr->lo[c], bl[c]);
                bh[c] = fmax_keep(pr->hi[c], bh[c]);
            }
            s->n[a][k]++;
        }
    }
#endif
}

/* Parallel binning of a large node: fixed chunks, merged in chunk order (exact either way). */
typedef struct pbin {
    const binjob *j;
    binset *sets;
    uint32_t chunk;
} pbin;

static void pbin_run(void *ctx, uint32_t c)
{
    pbin *p = ctx;
    uint32_t b = p->j->b + c * p->chunk, e = b + p->chunk;
    if (e > p->j->e)
        e = p->j->e;
    bins_clear(&p->sets[c], p->j->nb);
    bin_range(p->j, b, e, &p->sets[c]);
}

static void bin_box(const binset *s, int a, int k, fbox *out)
{
    for (int c = 0; c < 3; c++) {
        out->lo[c] = lo_of(s, a, k)[c];
        out->hi[c] = hi_of(s, a, k)[c];
    }
}

#define PAR_BIN_MIN 65536u

/*
 * Binned SAH split.  Returns the split index m (b < m < e), or 0 when no
 * split beats `leaf_cost` (then *made_leaf is set) or no bin split exists.
 */
static uint32_t split_sah(builder *B, const task *t, task *l, task *r, int *made_leaf)
{
    const uint32_t nprim = t->e - t->b;
    binset bs;
    binset *bins = &bs;
    binjob j;
    float scale[3];
    int live[3];
    /* Small nodes get fewer bins: the bins' setup and sweep would cost more than the binning. */
    const int nb = nprim >= NBINS ? NBINS : (nprim < 4 ? 4 : (int)nprim);
    for (int a = 0; a < 3; a++) {
        float ext = t->cbounds.hi[a] - t->cbounds.lo[a];
        live[a] = ext > 0.0f && isfinite(ext);
        scale[a] = live[a] ? (float)nb / ext : 0.0f;
        j.cmin[a] = t->cbounds.lo[a];
        j.scale[a] = scale[a];
    }
    j.cmin[3] = j.scale[3] = 0.0f;
    j.refs = B->refs;
    j.b = t->b;
    j.e = t->e;
    j.nb = nb;
    *made_leaf = 0;
    if (!live[0] && !live[1] && !live[2])
        return 0;
    bins_clear(&bs, nb);
    if (B->threads > 1 && nprim >= PAR_BIN_MIN && B->in_top) {
        uint32_t nch = (uint32_t)B->threads * 4;
        binset *sets = malloc(nch * sizeof *sets);
        if (sets) {
            pbin p = { &j, sets, (nprim + nch - 1) / nch };
            lz_sah_parallel_for(B->threads, nch, pbin_run, &p);
            for (uint32_t c = 0; c < nch; c++)
                bins_merge(&bs, &sets[c], nb);
            free(sets);
        } else {
            bin_range(&j, t->b, t->e, &bs);
        }
    } else {
        bin_range(&j, t->b, t->e, &bs);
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
        for (int k = nb - 1; k > 0; k--) {
            fbox bb;
            bin_box(bins, a, k, &bb);
            fbox_grow_box(&acc, &bb);
            cnt += bins->n[a][k];
            rcost[k] = cnt ? fbox_area(&acc) * blocks(cnt, B->p.block) : -1.0;
        }
        fbox_empty(&acc);
        cnt = 0;
        for (int k = 1; k < nb; k++) {
            fbox bb;
            bin_box(bins, a, k - 1, &bb);
            fbox_grow_box(&acc, &bb);
            cnt += bins->n[a][k - 1];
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
    uint32_t i = t->b, jj = t->e;
    fbox_empty(&l->cbounds);
    fbox_empty(&r->cbounds);
    lz_sah_prim *refs = B->refs;
#if LZB_SSE
    /* The same bins as the binning: lane a of (lo + hi), then bin_of. */
    __m128 lmin = _mm_set1_ps(HUGE_VALF), lmax = _mm_set1_ps(-HUGE_VALF);
    __m128 rmin = lmin, rmax = lmax;
    for (;;) {
        while (i < jj) {
            __m128 c = _mm_add_ps(_mm_loadu_ps(refs[i].lo), _mm_loadu_ps(refs[i].hi));
            float cf[4];
            _mm_storeu_ps(cf, c);
            if (bin_of(cf[a], cmin, sc, nb) >= best_k)
                break;
            lmin = _mm_min_ps(c, lmin);
            lmax = _mm_max_ps(c, lmax);
            i++;
        }
        while (i < jj) {
            __m128 c = _mm_add_ps(_mm_loadu_ps(refs[jj - 1].lo), _mm_loadu_ps(refs[jj - 1].hi));
            float cf[4];
            _mm_storeu_ps(cf, c);
            if (bin_of(cf[a], cmin, sc, nb) < best_k)
                break;
            rmin = _mm_min_ps(c, rmin);
            rmax = _mm_max_ps(c, rmax);
            jj--;
        }
        if (i >= jj)
            break;
        lz_sah_prim tmp = refs[i];
        refs[i] = refs[jj - 1];
        refs[jj - 1] = tmp;
    }
    {
        float t4[4];
        _mm_storeu_ps(t4, lmin);
        memcpy(l->cbounds.lo, t4, sizeof l->cbounds.lo);
        _mm_storeu_ps(t4, lmax);
        memcpy(l->cbounds.hi, t4, sizeof l->cbounds.hi);
        _mm_storeu_ps(t4, rmin);
        memcpy(r->cbounds.lo, t4, sizeof r->cbounds.lo);
        _mm_storeu_ps(t4, rmax);
        memcpy(r->cbounds.hi, t4, sizeof r->cbounds.hi);
    }
#else
    for (;;) {
        while (i < jj) {
            float c[3] = { cent(&refs[i], 0), cent(&refs[i], 1), cent(&refs[i], 2) };
            if (bin_of(c[a], cmin, sc, nb) >= best_k)
                break;
            fbox_grow(&l->cbounds, c, c);
            i++;
        }
        while (i < jj) {
            float c[3] = { cent(&refs[jj - 1], 0), cent(&refs[jj - 1], 1), cent(&refs[jj - 1], 2) };
            if (bin_of(c[a], cmin, sc, nb) < best_k)
                break;
            fbox_grow(&r->cbounds, c, c);
            jj--;
        }
        if (i >= jj)
            break;
        /* refs[i] goes right, refs[jj-1] goes left: swap them (their centroids are counted next pass). */
        lz_sah_prim tmp = refs[i];
        refs[i] = refs[jj - 1];
        refs[jj - 1] = tmp;
    }
#endif
    fbox_empty(&l->bounds);
    fbox_empty(&r->bounds);
    for (int k = 0; k < nb; k++) {
        fbox bb;
        bin_box(bins, a, k, &bb);
        fbox_grow_box(k < best_k ? &l->bounds : &r->bounds, &bb);
    }
    return i;
}

static uint32_t push_pending(builder *B, const task *t)
{
    if (B->npending == B->cap_pending) {
        uint32_t nc = B->cap_pending ? 2 * B->cap_pending : 64;
        task *np = realloc(B->pending, nc * sizeof *np);
        if (!np) {
            B->oom = 1;
            return 0;
        }
        B->pending = np;
        B->cap_pending = nc;
    }
    B->pending[B->npending] = *t;
    return PENDING_MIN + B->npending++;
}

/* Builds the subtree of t into out; returns its root's index (or a pending task's name). */
static uint32_t build_rec(builder *B, const task *t, int top, narr *out)
{
    uint32_t n = t->e - t->b;
    if (top && n <= B->defer_below)
        return push_pending(B, t);
    if (n <= 1 || (!B->p.sah_leaf && n <= B->p.max_leaf))
        return make_leaf(B, t, out);
    task l, r;
    uint32_t m = 0;
    int made_leaf = 0;
    if (t->depth < MAX_SAH_DEPTH)
        m = split_sah(B, t, &l, &r, &made_leaf);
    if (made_leaf || (m == 0 && n <= B->p.max_leaf))
        return make_leaf(B, t, out);
    if (m == 0)
        m = split_middle(B, t, &l, &r);
    l.b = t->b;
    l.e = m;
    r.b = m;
    r.e = t->e;
    l.depth = r.depth = t->depth + 1;
    uint32_t me = narr_alloc(out);
    if (me == UINT32_MAX)
        return 0;
    memcpy(out->p[me].lo, t->bounds.lo, sizeof out->p[me].lo);
    memcpy(out->p[me].hi, t->bounds.hi, sizeof out->p[me].hi);
    uint32_t lc = build_rec(B, &l, top, out);
    uint32_t rc = build_rec(B, &r, top, out);
    out->p[me].a = lc;
    out->p[me].b = rc;
    return me;
}

typedef struct pending_ctx {
    builder *B;
    narr *arrs;
} pending_ctx;

static void build_pending(void *ctx, uint32_t i)
{
    pending_ctx *pc = ctx;
    const task *t = &pc->B->pending[i];
    /* A subtree of n primitives has at most 2n-1 nodes: reserve that once.
     * Large reservations are mapped lazily, so only the pages used cost. */
    narr *a = &pc->arrs[i];
    a->cap = 2 * (t->e - t->b) - 1;
    a->p = lz_sah_alloc((size_t)a->cap * sizeof *a->p);
    if (!a->p) {
        a->cap = 0;
        a->oom = 1;
        return;
    }
    build_rec(pc->B, t, 0, a);
}

int lz_sah_build(lz_sah_tree *t, lz_sah_prim *prims, uint32_t n, int threads, const lz_sah_params *p)
{
    memset(t, 0, sizeof *t);
    t->n = n;
    if (n == 0)
        return 1;
    if (n >= (1u << 29))
        return 0;
    t->idx = lz_sah_alloc((size_t)n * sizeof *t->idx);
    if (!t->idx)
        return 0;
    builder B;
    memset(&B, 0, sizeof B);
    B.refs = prims;
    B.idx = t->idx;
    B.p = *p;
    if (B.p.max_leaf < 1)
        B.p.max_leaf = 1;
    if (B.p.block < 1)
        B.p.block = 1;
    task root;
    root.b = 0;
    root.e = n;
    root.depth = 0;
    fbox_empty(&root.bounds);
    fbox_empty(&root.cbounds);
    for (uint32_t i = 0; i < n; i++) {
        lz_sah_prim *r = &prims[i];
        r->id = i;
        r->pad = 0;
        float c[3] = { cent(r, 0), cent(r, 1), cent(r, 2) };
        fbox_grow(&root.bounds, r->lo, r->hi);
        fbox_grow(&root.cbounds, c, c);
    }
    threads = lz_sah_threads(threads);
    int top = threads > 1 && n > 4096;
    B.defer_below = top ? n / (16u * (uint32_t)threads) : 0;
    if (B.defer_below < 1024)
        B.defer_below = 1024;
    narr topa;
    memset(&topa, 0, sizeof topa);
    if (!top) {
        topa.cap = 2 * n - 1;
        topa.p = lz_sah_alloc((size_t)topa.cap * sizeof *topa.p);
        if (!topa.p)
            topa.cap = 0;
    }
    B.threads = threads;
    B.in_top = top;
    build_rec(&B, &root, top, &topa);
    B.in_top = 0;
    narr *arrs = NULL;
    int oom = B.oom || topa.oom;
    if (!oom && B.npending) {
        arrs = calloc(B.npending, sizeof *arrs);
        if (!arrs) {
            oom = 1;
        } else {
            pending_ctx pc = { &B, arrs };
            lz_sah_parallel_for(threads, B.npending, build_pending, &pc);
        }
    }
    /* Concatenate: the top array, then each task's in task order. */
    uint64_t total = topa.n;
    for (uint32_t k = 0; arrs && k < B.npending; k++) {
        oom |= arrs[k].oom;
        total += arrs[k].n;
    }
    if (!oom && total < PENDING_MIN) {
        t->nodes = lz_sah_alloc((size_t)total * sizeof *t->nodes);
        t->nnodes = (uint32_t)total;
    }
    if (t->nodes) {
        uint32_t *off = malloc((B.npending + 1) * sizeof *off);
        if (off) {
            uint32_t o = topa.n;
            for (uint32_t k = 0; k < B.npending; k++) {
                off[k] = o;
                o += arrs[k].n;
            }
            for (uint32_t i = 0; i < topa.n; i++) {
                lz_sah_node nd = topa.p[i];
                if (!(nd.b & LZB_LEAF)) {
                    if (nd.a >= PENDING_MIN)
                        nd.a = off[nd.a - PENDING_MIN];
                    if (nd.b >= PENDING_MIN)
                        nd.b = off[nd.b - PENDING_MIN];
                }
                t->nodes[i] = nd;
            }
            for (uint32_t k = 0; k < B.npending; k++) {
                lz_sah_node *dst = t->nodes + off[k];
                for (uint32_t i = 0; i < arrs[k].n; i++) {
                    lz_sah_node nd = arrs[k].p[i];
                    if (!(nd.b & LZB_LEAF)) {
                        nd.a += off[k];
                        nd.b += off[k];
                    }
                    dst[i] = nd;
                }
            }
            free(off);
        } else {
            free(t->nodes);
            t->nodes = NULL;
        }
    }
    for (uint32_t k = 0; arrs && k < B.npending; k++)
        free(arrs[k].p);
    free(arrs);
    free(topa.p);
    free(B.pending);
    if (!t->nodes) {
        lz_sah_free(t);
        return 0;
    }
    return 1;
}

void lz_sah_free(lz_sah_tree *t)
{
    free(t->nodes);
    free(t->idx);
    t->nodes = NULL;
    t->idx = NULL;
}
