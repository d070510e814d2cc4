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

/* ---- the builder ---- */

typedef struct task {
    uint32_t b, e, depth;
    uint32_t buf; /* which of the builder's two arrays holds refs [b, e) */
    fbox bounds;  /* of the primitives' boxes */
    fbox cbounds; /* of their centroids (stored doubled: lo + hi) */
} task;

typedef struct builder {
    /*
     * The caller's array and a scratch one of the same size.  A split moves
     * a node's primitives from its array into the other one (a stable,
     * branch-free partition), so its children live in the other array.
     */
    lz_sah_prim *buf[2];
    uint32_t *idx;
    lz_sah_params p;
    /* Top phase: subtrees at most this large are deferred to the pool. */
    uint32_t defer_below;
    task *pending;
    uint32_t npending, cap_pending;
    int oom;
    int threads; /* for binning and partitioning the top nodes in parallel */
    int in_top;  /* 1 while the calling thread builds the top of the tree */
} builder;

static inline float cent(const lz_sah_prim *pr, int axis) { return pr->lo[axis] + pr->hi[axis]; }

/* Leaf tests for n primitives; block is 1 or 4 in practice, so avoid the division then. */
static inline float blocks(uint32_t n, uint32_t block)
{
    if (block == 4)
        return (float)((n + 3) >> 2);
    if (block == 1)
        return (float)n;
    return (float)((n + block - 1) / block);
}

/*
 * Half the surface area of [lo, hi] with its extents scaled by inv (the
 * inverse of the node's largest extent, so no product overflows); 0 unless
 * every extent is >= 0.  The SSE path below does the same float operations
 * in the same order, so both give the same tree.
 */
static inline float area_scaled(const float lo[3], const float hi[3], float inv)
{
    float dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
    if (!(dx >= 0.0f && dy >= 0.0f && dz >= 0.0f))
        return 0.0f;
    dx *= inv;
    dy *= inv;
    dz *= inv;
    return dx * dy + dy * dz + dz * dx;
}

/* The area scale of a node: 1 / its largest extent (1 when that is 0 or not finite). */
static float area_inv(const fbox *b)
{
    float m = 0.0f;
    for (int k = 0; k < 3; k++) {
        float d = b->hi[k] - b->lo[k];
        if (d > m)
            m = d;
    }
    float inv = 1.0f / m;
    return (m > 0.0f && isfinite(inv) && inv > 0.0f) ? inv : 1.0f;
}

#if !LZB_SSE
/* The bin of a centroid coordinate: the portable twin of bins4() below. */
static inline int bin_of(float c, float cmin, float scale, int nb)
{
    float f = (c - cmin) * scale;
    if (!(f > 0.0f))
        return 0;
    if (f >= (float)(nb - 1))
        return nb - 1;
    return (int)f;
}
#else
typedef struct binq {
    __m128 cmin, scale, zero, top;
    __m128 xyz; /* all ones in lanes 0-2, zero in lane 3 */
} binq;

/*
 * A primitive's lo and hi with lane 3 (its id, and the pad) cleared.  The id
 * read as a float is a denormal, and arithmetic on denormals takes a
 * microcode assist: measured, it made some San Miguel builds 1.7x slower.
 */
static inline void load_box(const binq *q, const lz_sah_prim *pr, __m128 *lo, __m128 *hi)
{
    *lo = _mm_and_ps(_mm_loadu_ps(pr->lo), q->xyz);
    *hi = _mm_and_ps(_mm_loadu_ps(pr->hi), q->xyz);
}

/*
 * A primitive's doubled centroid (*c) and its bins on the three axes (lane 3
 * is meaningless): the same bins as bin_of, NaN included (maxps returns its
 * second operand for a NaN, so a NaN lands in bin 0).  Binning and
 * partitioning both call this, so they always agree on every primitive.
 */
static inline __m128i bins4(const binq *q, __m128 lo, __m128 hi, __m128 *c)
{
    *c = _mm_add_ps(lo, hi);
    __m128 f = _mm_mul_ps(_mm_sub_ps(*c, q->cmin), q->scale);
    f = _mm_min_ps(_mm_max_ps(f, q->zero), q->top);
    return _mm_cvttps_epi32(f);
}

static inline float area4(__m128 lo, __m128 hi, __m128 inv)
{
    __m128 d = _mm_sub_ps(hi, lo);
    if ((_mm_movemask_ps(_mm_cmpge_ps(d, _mm_setzero_ps())) & 7) != 7)
        return 0.0f;
    d = _mm_mul_ps(d, inv);
    /* (dx*dy, dy*dz, dz*dx, -), summed as (p0 + p1) + p2 like area_scaled */
    __m128 p = _mm_mul_ps(d, _mm_shuffle_ps(d, d, _MM_SHUFFLE(3, 0, 2, 1)));
    __m128 s = _mm_add_ss(p, _mm_shuffle_ps(p, p, _MM_SHUFFLE(1, 1, 1, 1)));
    s = _mm_add_ss(s, _mm_movehl_ps(p, p));
    return _mm_cvtss_f32(s);
}
#endif

/*
 * Where a subtree's nodes go: slots base, base+1, ... of the final array,
 * held at p[0], p[1], ...  The top of the tree has a growable one (base 0);
 * each task gets a fixed region of the final array big enough for any
 * subtree of its primitives.
 */
typedef struct narr {
    lz_sah_node *p;
    uint32_t base, n, cap;
    int fixed;
    int oom;
} narr;

static inline lz_sah_node *narr_at(narr *a, uint32_t slot) { return &a->p[slot - a->base]; }

/* Child values >= this (and below LZB_LEAF) in the top array name pending task value - PENDING_MIN. */
#define PENDING_MIN 0x40000000u

static uint32_t narr_alloc(narr *a)
{
    if (a->n == a->cap) {
        if (a->fixed) { /* cannot happen: 2n - 1 nodes hold any tree of n primitives */
            a->oom = 1;
            return UINT32_MAX;
        }
        uint32_t nc = a->cap ? 2 * a->cap : 256;
        lz_sah_node *np = realloc(a->p, (size_t)nc * sizeof *np);
        if (!np) {
            a->oom = 1;
            return UINT32_MAX;
        }
        a->p = np;
        a->cap = nc;
    }
    return a->base + a->n++;
}

static uint32_t make_leaf(builder *B, const task *t, narr *out)
{
    uint32_t me = narr_alloc(out);
    if (me == UINT32_MAX)
        return 0;
    lz_sah_node *n = narr_at(out, me);
    memcpy(n->lo, t->bounds.lo, sizeof n->lo);
    memcpy(n->hi, t->bounds.hi, sizeof n->hi);
    n->a = t->b;
    n->b = LZB_LEAF | (t->e - t->b);
    const lz_sah_prim *refs = B->buf[t->buf];
    for (uint32_t i = t->b; i < t->e; i++)
        B->idx[i] = refs[i].id;
    return me;
}

/* Splits [b, e) at its middle index, in place; child bounds by two passes. */
static uint32_t split_middle(builder *B, const task *t, task *l, task *r)
{
    uint32_t m = t->b + (t->e - t->b) / 2;
    fbox *bx[2] = { &l->bounds, &r->bounds }, *cb[2] = { &l->cbounds, &r->cbounds };
    for (int s = 0; s < 2; s++) {
        fbox_empty(bx[s]);
        fbox_empty(cb[s]);
    }
    const lz_sah_prim *refs = B->buf[t->buf];
    for (uint32_t i = t->b; i < t->e; i++) {
        const lz_sah_prim *pr = &refs[i];
        int s = i >= m;
        float c[3] = { cent(pr, 0), cent(pr, 1), cent(pr, 2) };
        fbox_grow(bx[s], pr->lo, pr->hi);
        fbox_grow(cb[s], c, c);
    }
    l->buf = r->buf = t->buf;
    return m;
}

/* Bins of one node on the three axes. */
typedef struct binset {
    float box[3][NBINS][8]; /* a bin's lower corner in [0..3], upper in [4..7]: one 32-byte run */
    uint32_t n[3][NBINS];
} binset;
#define lo_of(s, a, k) (&(s)->box[a][k][0])
#define hi_of(s, a, k) (&(s)->box[a][k][4])

/* One node's binning (and then partition) parameters. */
typedef struct binjob {
    const lz_sah_prim *src;
    lz_sah_prim *dst;
    uint32_t b, e;
    int nb;
    float cmin[4], scale[4];
    /* Set for the partition: */
    int axis, best_k;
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

#if LZB_SSE
static void binq_init(binq *q, const binjob *j)
{
    q->cmin = _mm_loadu_ps(j->cmin);
    q->scale = _mm_loadu_ps(j->scale);
    q->zero = _mm_setzero_ps();
    q->top = _mm_set1_ps((float)(j->nb - 1));
    q->xyz = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
}
#endif

/* Bins src[b, e) into s (cleared by the caller). */
static void bin_range(const binjob *j, uint32_t b, uint32_t e, binset *s)
{
#if LZB_SSE
    binq q;
    binq_init(&q, j);
    /*
     * Neighbouring primitives often fall in the same bins; a second set of
     * bins for every other primitive halves the chains of dependent
     * load-min-store updates.
     */
    binset *s2 = NULL, local;
    binset *set[2] = { s, s };
    if (e - b >= 512) {
        s2 = set[1] = &local;
        bins_clear(s2, j->nb);
    }
    /*
     * Two phases a batch, as in part_range: first the bins of each primitive
     * (loads only), then the updates, whose addresses no longer hang on the
     * long chain of the bin computation.
     */
    enum { BATCH = 32 };
    int32_t kb[BATCH][4];
    for (uint32_t i = b; i < e; i += BATCH) {
        const uint32_t nb = e - i < BATCH ? e - i : BATCH;
#if defined(__GNUC__)
        __builtin_prefetch(&j->src[i + 2 * BATCH]);
#endif
        for (uint32_t t = 0; t < nb; t++) {
            __m128 lo, hi, c;
            load_box(&q, &j->src[i + t], &lo, &hi);
            _mm_storeu_si128((__m128i *)kb[t], bins4(&q, lo, hi, &c));
        }
        for (uint32_t t = 0; t < nb; t++) {
            binset *d = set[t & 1];
            __m128 lo, hi;
            load_box(&q, &j->src[i + t], &lo, &hi);
            for (int a = 0; a < 3; a++) {
                float *bl = lo_of(d, a, kb[t][a]), *bh = hi_of(d, a, kb[t][a]);
                _mm_storeu_ps(bl, _mm_min_ps(lo, _mm_loadu_ps(bl))); /* NaN in lo: keeps the bin */
                _mm_storeu_ps(bh, _mm_max_ps(hi, _mm_loadu_ps(bh)));
                d->n[a][kb[t][a]]++;
            }
        }
    }
    if (s2)
        bins_merge(s, s2, j->nb);
#else
    for (uint32_t i = b; i < e; i++) {
        const lz_sah_prim *pr = &j->src[i];
        for (int a = 0; a < 3; a++) {
            int k = bin_of(cent(pr, a), j->cmin[a], j->scale[a], j->nb);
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

/*
 * Moves src[b, e) to dst: bins below best_k on the split axis to lpos, lpos+1, ...,
 * the others to rpos, rpos+1, ... (a stable partition), and returns each side's
 * centroid bounds.  The caller has the side counts from the binning.
 */
static void part_range(const binjob *j, uint32_t b, uint32_t e, uint32_t lpos, uint32_t rpos,
                       fbox *lc, fbox *rc)
{
    const lz_sah_prim *src = j->src;
    lz_sah_prim *dst = j->dst;
    const int a = j->axis;
#if LZB_SSE
    binq q;
    binq_init(&q, j);
    const __m128i kk = _mm_set1_epi32(j->best_k - 1);
    const __m128 inf = _mm_set1_ps(HUGE_VALF), ninf = _mm_set1_ps(-HUGE_VALF);
    /* +inf / -inf for a left (go = 0) and a right (go = 1) primitive, see below. */
    static const float sel[2][4] = { { -HUGE_VALF, -HUGE_VALF, -HUGE_VALF, -HUGE_VALF },
                                     { HUGE_VALF, HUGE_VALF, HUGE_VALF, HUGE_VALF } };
    __m128 lmin = inf, lmax = ninf, rmin = inf, rmax = ninf;
    /*
     * Two phases a batch.  The first only loads: each primitive's side, its
     * destination and the centroid bounds.  The second only copies.  In one
     * loop, each store's address would hang on the long chain of the side
     * test, and the next primitive's loads would wait behind it (measured:
     * 13 ns a primitive in one loop, 3x less in two).
     */
    enum { BATCH = 32 };
    uint32_t pos[BATCH];
    for (uint32_t i = b; i < e; i += BATCH) {
        const uint32_t nb = e - i < BATCH ? e - i : BATCH;
        for (uint32_t t = 0; t < nb; t++) {
            __m128 lo, hi, c;
            load_box(&q, &src[i + t], &lo, &hi);
            __m128i k = bins4(&q, lo, hi, &c);
            uint32_t go = ((uint32_t)_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(k, kk))) >> a) & 1u;
            pos[t] = go ? rpos : lpos;
            lpos += go ^ 1u;
            rpos += go;
            /*
             * The centroid into one side's bounds only, without a branch: with
             * s = sel[go], max(s, c) is c on the left and +inf on the right,
             * min(-s, c) is c on the left and -inf on the right (and the other
             * way round with -s).  A NaN centroid gives NaN, which the outer
             * min/max ignore (SSE min/max return their second operand then).
             */
            __m128 s = _mm_loadu_ps(sel[go]), ns = _mm_loadu_ps(sel[go ^ 1u]);
            lmin = _mm_min_ps(_mm_max_ps(s, c), lmin);
            lmax = _mm_max_ps(_mm_min_ps(ns, c), lmax);
            rmin = _mm_min_ps(_mm_max_ps(ns, c), rmin);
            rmax = _mm_max_ps(_mm_min_ps(s, c), rmax);
        }
        for (uint32_t t = 0; t < nb; t++)
            dst[pos[t]] = src[i + t];
    }
    float t4[4];
    _mm_storeu_ps(t4, lmin);
    memcpy(lc->lo, t4, sizeof lc->lo);
    _mm_storeu_ps(t4, lmax);
    memcpy(lc->hi, t4, sizeof lc->hi);
    _mm_storeu_ps(t4, rmin);
    memcpy(rc->lo, t4, sizeof rc->lo);
    _mm_storeu_ps(t4, rmax);
    memcpy(rc->hi, t4, sizeof rc->hi);
#else
    fbox_empty(lc);
    fbox_empty(rc);
    for (uint32_t i = b; i < e; i++) {
        const lz_sah_prim *pr = &src[i];
        float c[3] = { cent(pr, 0), cent(pr, 1), cent(pr, 2) };
        if (bin_of(c[a], j->cmin[a], j->scale[a], j->nb) >= j->best_k) {
            dst[rpos++] = *pr;
            fbox_grow(rc, c, c);
        } else {
            dst[lpos++] = *pr;
            fbox_grow(lc, c, c);
        }
    }
#endif
}

/*
 * Large nodes of the top phase are binned and partitioned in fixed chunks on
 * all threads; the chunks' bins are merged in chunk order (min, max and sums
 * are exact, so the result equals the serial one).
 */
typedef struct pjob {
    binjob *j;
    binset *sets;
    uint32_t chunk;
    uint32_t *lpos, *rpos; /* per chunk, for the partition */
    fbox *lc, *rc;
} pjob;

static void pbin_run(void *ctx, uint32_t c)
{
    pjob *p = ctx;
    uint32_t b = p->j->b + c * p->chunk, e = b + p->chunk;
    if (e > p->j->e)
        e = p->j->e;
    bins_clear(&p->sets[c], p->j->nb);
    if (b < e)
        bin_range(p->j, b, e, &p->sets[c]);
}

static void ppart_run(void *ctx, uint32_t c)
{
    pjob *p = ctx;
    uint32_t b = p->j->b + c * p->chunk, e = b + p->chunk;
    if (e > p->j->e)
        e = p->j->e;
    fbox_empty(&p->lc[c]);
    fbox_empty(&p->rc[c]);
    if (b < e)
        part_range(p->j, b, e, p->lpos[c], p->rpos[c], &p->lc[c], &p->rc[c]);
}

static void bin_box(const binset *s, int a, int k, fbox *out)
{
    for (int c = 0; c < 3; c++) {
        out->lo[c] = lo_of(s, a, k)[c];
        out->hi[c] = hi_of(s, a, k)[c];
    }
}

/*
 * The best split of one axis: sweeps the bins from the right (areas and
 * counts of the right sides), then from the left.  Updates *best and *best_k
 * when a split of this axis costs less.
 */
static int sweep_axis(const binset *bins, int a, int nb, uint32_t nprim, uint32_t block, float inv,
                      float *best, int *best_k)
{
    float rcost[NBINS];
    int found = 0;
#if LZB_SSE
    const __m128 vinv = _mm_set1_ps(inv);
    __m128 lo = _mm_set1_ps(HUGE_VALF), hi = _mm_set1_ps(-HUGE_VALF);
    uint32_t cnt = 0;
    for (int k = nb - 1; k > 0; k--) {
        lo = _mm_min_ps(_mm_loadu_ps(lo_of(bins, a, k)), lo);
        hi = _mm_max_ps(_mm_loadu_ps(hi_of(bins, a, k)), hi);
        cnt += bins->n[a][k];
        rcost[k] = cnt ? area4(lo, hi, vinv) * blocks(cnt, block) : -1.0f;
    }
    lo = _mm_set1_ps(HUGE_VALF);
    hi = _mm_set1_ps(-HUGE_VALF);
    cnt = 0;
    for (int k = 1; k < nb; k++) {
        lo = _mm_min_ps(_mm_loadu_ps(lo_of(bins, a, k - 1)), lo);
        hi = _mm_max_ps(_mm_loadu_ps(hi_of(bins, a, k - 1)), hi);
        cnt += bins->n[a][k - 1];
        if (cnt == 0 || cnt == nprim)
            continue;
        float c = area4(lo, hi, vinv) * blocks(cnt, block) + rcost[k];
        if (c < *best) {
            *best = c;
            *best_k = k;
            found = 1;
        }
    }
#else
    fbox acc;
    fbox_empty(&acc);
    uint32_t cnt = 0;
    for (int k = nb - 1; k > 0; k--) {
        fbox bb;
        bin_box(bins, a, k, &bb);
        fbox_grow(&acc, bb.lo, bb.hi);
        cnt += bins->n[a][k];
        rcost[k] = cnt ? area_scaled(acc.lo, acc.hi, inv) * blocks(cnt, block) : -1.0f;
    }
    fbox_empty(&acc);
    cnt = 0;
    for (int k = 1; k < nb; k++) {
        fbox bb;
        bin_box(bins, a, k - 1, &bb);
        fbox_grow(&acc, bb.lo, bb.hi);
        cnt += bins->n[a][k - 1];
        if (cnt == 0 || cnt == nprim)
            continue;
        float c = area_scaled(acc.lo, acc.hi, inv) * blocks(cnt, block) + rcost[k];
        if (c < *best) {
            *best = c;
            *best_k = k;
            found = 1;
        }
    }
#endif
    return found;
}

/* Nodes of the top phase at least this large are binned and partitioned on all threads. */
#define PAR_MIN_DEFAULT 16384u
static uint32_t par_min = PAR_MIN_DEFAULT;

void lz_sah_set_parallel_min(uint32_t n) { par_min = n ? n : PAR_MIN_DEFAULT; }

/*
 * Binned SAH split.  Returns the split index m (b < m < e), or 0 when no
 * split beats `leaf_cost` (then *made_leaf is set) or no bin split exists.
 * On a split the children are in the other array (l->buf = r->buf = !t->buf).
 */
static uint32_t split_sah(builder *B, const task *t, task *l, task *r, int *made_leaf)
{
    const uint32_t nprim = t->e - t->b;
    binset bs;
    binjob j;
    int live[3];
    /* Small nodes get fewer bins: the bins' setup and sweep would cost more than the binning. */
    const int nb = nprim >= NBINS ? NBINS : (nprim < 4 ? 4 : (int)nprim);
    for (int a = 0; a < 3; a++) {
        float ext = t->cbounds.hi[a] - t->cbounds.lo[a];
        live[a] = ext > 0.0f && isfinite(ext);
        j.scale[a] = live[a] ? (float)nb / ext : 0.0f;
        j.cmin[a] = t->cbounds.lo[a];
    }
    j.cmin[3] = j.scale[3] = 0.0f;
    j.src = B->buf[t->buf];
    j.dst = B->buf[t->buf ^ 1u];
    j.b = t->b;
    j.e = t->e;
    j.nb = nb;
    j.axis = j.best_k = 0;
    *made_leaf = 0;
    if (!live[0] && !live[1] && !live[2])
        return 0;
    bins_clear(&bs, nb);
    /* The parallel path keeps each chunk's bins for the partition's offsets. */
    pjob pj;
    memset(&pj, 0, sizeof pj);
    uint32_t nch = 0;
    if (B->threads > 1 && nprim >= par_min && B->in_top) {
        nch = (uint32_t)B->threads * 4;
        pj.j = &j;
        pj.chunk = (nprim + nch - 1) / nch;
        pj.sets = malloc(nch * sizeof *pj.sets);
        pj.lpos = malloc(2 * nch * sizeof *pj.lpos);
        pj.lc = malloc(2 * nch * sizeof *pj.lc);
        if (pj.sets && pj.lpos && pj.lc) {
            pj.rpos = pj.lpos + nch;
            pj.rc = pj.lc + nch;
            lz_sah_parallel_for(B->threads, nch, pbin_run, &pj);
            for (uint32_t c = 0; c < nch; c++)
                bins_merge(&bs, &pj.sets[c], nb);
        } else {
            free(pj.sets);
            free(pj.lpos);
            free(pj.lc);
            nch = 0;
        }
    }
    if (nch == 0)
        bin_range(&j, t->b, t->e, &bs);
    const float inv = area_inv(&t->bounds);
    float best = HUGE_VALF;
    int best_axis = -1, best_k = 0;
    for (int a = 0; a < 3; a++)
        if (live[a] && sweep_axis(&bs, a, nb, nprim, B->p.block, inv, &best, &best_k))
            best_axis = a;
    int leaf = best_axis < 0;
    if (!leaf && B->p.sah_leaf && nprim <= B->p.max_leaf) {
        float area = area_scaled(t->bounds.lo, t->bounds.hi, inv);
        float leaf_cost = area * blocks(nprim, B->p.block);
        if (leaf_cost <= (float)B->p.cost_trav * area + best)
            leaf = *made_leaf = 1;
    }
    if (leaf) {
        if (nch) {
            free(pj.sets);
            free(pj.lpos);
            free(pj.lc);
        }
        return 0;
    }
    const int a = best_axis;
    j.axis = a;
    j.best_k = best_k;
    uint32_t nl = 0;
    for (int k = 0; k < best_k; k++)
        nl += bs.n[a][k];
    if (nch) {
        /* Each chunk's left and right counts from its own bins give its output offsets. */
        uint32_t lo = t->b, ro = t->b + nl;
        for (uint32_t c = 0; c < nch; c++) {
            uint32_t cl = 0, all = 0;
            for (int k = 0; k < nb; k++) {
                all += pj.sets[c].n[a][k];
                if (k < best_k)
                    cl += pj.sets[c].n[a][k];
            }
            pj.lpos[c] = lo;
            pj.rpos[c] = ro;
            lo += cl;
            ro += all - cl;
        }
        lz_sah_parallel_for(B->threads, nch, ppart_run, &pj);
        fbox_empty(&l->cbounds);
        fbox_empty(&r->cbounds);
        for (uint32_t c = 0; c < nch; c++) {
            fbox_grow_box(&l->cbounds, &pj.lc[c]);
            fbox_grow_box(&r->cbounds, &pj.rc[c]);
        }
        free(pj.sets);
        free(pj.lpos);
        free(pj.lc);
    } else {
        part_range(&j, t->b, t->e, t->b, t->b + nl, &l->cbounds, &r->cbounds);
    }
    fbox_empty(&l->bounds);
    fbox_empty(&r->bounds);
    for (int k = 0; k < nb; k++) {
        fbox bb;
        bin_box(&bs, a, k, &bb);
        fbox_grow_box(k < best_k ? &l->bounds : &r->bounds, &bb);
    }
    l->buf = r->buf = t->buf ^ 1u;
    return t->b + nl;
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
    memcpy(narr_at(out, me)->lo, t->bounds.lo, sizeof t->bounds.lo);
    memcpy(narr_at(out, me)->hi, t->bounds.hi, sizeof t->bounds.hi);
    uint32_t lc = build_rec(B, &l, top, out);
    uint32_t rc = build_rec(B, &r, top, out);
    narr_at(out, me)->a = lc; /* out->p of the top array may have moved */
    narr_at(out, me)->b = rc;
    return me;
}

typedef struct pending_ctx {
    builder *B;
    lz_sah_node *nodes; /* the final array */
    uint32_t ntop;      /* slots before the tasks' regions */
    narr *arrs;
} pending_ctx;

/* Task i's region of the final array: slots ntop + 2b .. ntop + 2e - 2 (2n - 1 nodes). */
static uint32_t region_of(uint32_t ntop, const task *t) { return ntop + 2 * t->b; }

static void build_pending(void *ctx, uint32_t i)
{
    pending_ctx *pc = ctx;
    const task *t = &pc->B->pending[i];
    narr *a = &pc->arrs[i];
    a->base = region_of(pc->ntop, t);
    a->p = pc->nodes + a->base;
    a->cap = 2 * (t->e - t->b) - 1;
    a->fixed = 1;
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
    B.buf[0] = prims;
    B.buf[1] = lz_sah_alloc((size_t)n * sizeof *prims);
    if (!B.buf[1]) {
        lz_sah_free(t);
        return 0;
    }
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
    root.buf = 0;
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
    /*
     * The final array: the top nodes, then each task's region (its subtree
     * has at most 2n - 1 nodes; the rest of the region stays unused, and
     * untouched pages cost nothing).  With one thread there is no top phase
     * and the whole tree is built straight into it.
     */
    narr topa;
    memset(&topa, 0, sizeof topa);
    B.threads = threads;
    B.in_top = top;
    int oom = 0;
    if (top) {
        build_rec(&B, &root, 1, &topa);
        oom = B.oom || topa.oom;
    }
    B.in_top = 0;
    const uint32_t ntop = topa.n;
    t->nodes = oom ? NULL : lz_sah_alloc(((size_t)ntop + 2 * (size_t)n) * sizeof *t->nodes);
    narr *arrs = NULL;
    if (t->nodes && !top) {
        narr all;
        memset(&all, 0, sizeof all);
        all.p = t->nodes;
        all.cap = 2 * n - 1;
        all.fixed = 1;
        build_rec(&B, &root, 0, &all);
        oom = all.oom;
        t->nnodes = all.n;
    } else if (t->nodes) {
        for (uint32_t i = 0; i < ntop; i++) {
            lz_sah_node nd = topa.p[i];
            if (!(nd.b & LZB_LEAF)) {
                if (nd.a >= PENDING_MIN)
                    nd.a = region_of(ntop, &B.pending[nd.a - PENDING_MIN]);
                if (nd.b >= PENDING_MIN)
                    nd.b = region_of(ntop, &B.pending[nd.b - PENDING_MIN]);
            }
            t->nodes[i] = nd;
        }
        arrs = calloc(B.npending ? B.npending : 1, sizeof *arrs);
        if (!arrs) {
            oom = 1;
        } else {
            pending_ctx pc = { &B, t->nodes, ntop, arrs };
            lz_sah_parallel_for(threads, B.npending, build_pending, &pc);
            uint64_t total = ntop;
            for (uint32_t k = 0; k < B.npending; k++) {
                oom |= arrs[k].oom;
                total += arrs[k].n;
            }
            t->nnodes = (uint32_t)total;
        }
    }
    free(arrs);
    free(topa.p);
    free(B.pending);
    free(B.buf[1]);
    if (!t->nodes || oom) {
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
