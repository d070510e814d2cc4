/* SPDX-License-Identifier: MIT */
/*
 * mesh_accel.c - the triangle tree of an lz_mesh: a 4-wide BVH with 4-triangle
 * structure-of-arrays leaves, and its closest-hit and any-hit queries.
 *
 * Build: the binned-SAH binary tree of build.c (leaves of at most 4
 * triangles, SAH cost counting 4-triangle blocks), collapsed into 4-wide
 * nodes by repeatedly opening the child of largest surface area.  Each leaf
 * becomes one block holding copies of its triangles' float vertices; a block
 * with fewer than 4 triangles repeats its first one, which changes nothing.
 * Node bounds are the triangles' own float coordinates (exact, no rounding).
 *
 * Query: the ray is taken to float once; boxes use the slab test of bvh.c
 * (NaN slabs skipped, far distance widened by 1 + 2 gamma(3) after Ize 2013)
 * and triangles use the watertight test of Woop, Benthin and Wald (JCGT
 * 2013): the ray is sheared onto the +z axis, the vertices are transformed
 * the same way for every triangle that shares them, and the three 2D edge
 * functions decide inside/outside with exact sign symmetry, so a ray through
 * a shared edge or vertex of a closed mesh always hits one of its triangles.
 * Each candidate the float test accepts is then recomputed in double from
 * the same float vertices and the caller's double ray: that t is compared
 * with the caller's tmin/tmax and reported with its u, v, so a surface's
 * own float rounding never passes for a hit.  There is no epsilon: the
 * caller's tmin keeps secondary rays off their surface (geom.h).
 *
 * Kernels: the portable C99 kernels are always compiled; with SSE2 (every
 * x86-64 build, unless LZ_NO_SIMD) the same arithmetic runs 4 lanes at a
 * time.  Both do the same float operations in the same order, so they give
 * bit-identical results (tested); contraction to FMA is turned off for that.
 * Optional 8-wide AVX2 nodes (lz_mesh_accel_prefer_width8) visit the same
 * leaves with the same tests.
 */
#include "bvh/bvh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bvh/build.h"
#include "bvh/bvh_internal.h"

#if defined(__SSE2__) && !defined(LZ_NO_SIMD)
#define LZ_BVH_SSE 1
#include <emmintrin.h>
#else
#define LZ_BVH_SSE 0
#endif

/*
 * AVX2 8-wide nodes: compiled into every x86-64 build with GCC or clang
 * (function target attributes, so no -mavx2 is needed) and used for trees
 * built after lz_mesh_accel_prefer_width8(1) on CPUs with AVX2.  Leaves
 * stay 4-wide.
 */
#if LZ_BVH_SSE && defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__)) && !defined(LZ_NO_AVX2)
#define LZ_BVH_AVX2 1
#include <immintrin.h>
#define LZ_AVX2_FN __attribute__((target("avx2")))
#else
#define LZ_BVH_AVX2 0
#endif

#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

typedef struct node4 {
    float b[6][4];     /* [2*axis] lower, [2*axis+1] upper bound, one lane per child */
    int32_t child[4];  /* >= 0: node; < 0: leaf block ~child */
    int32_t pad[4];    /* 128 bytes: two whole cache lines in the 64-aligned array */
} node4;

typedef struct tri4 {
    float v[3][3][4];  /* [vertex][axis][lane] */
    uint32_t prim[4];
} tri4;

/* 8-wide: the same rows with 8 lanes; 256 bytes, four whole cache lines. */
typedef struct node8 {
    float b[6][8];
    int32_t child[8];
} node8;

struct lz_mesh_accel {
    int width;       /* 4: nodes; 8: nodes8 */
    node4 *nodes;
    node8 *nodes8;
    tri4 *blocks;
    uint32_t nnodes, nblocks, ntris;
    int depth;
};

/* Deep enough for any tree build.c makes (depth <= 64 SAH levels + 32 halvings, 7 pushes each). */
#define STACK_MAX 1024

static int force_portable, force_width4, prefer_width8;

int lz_mesh_accel_has_simd(void) { return LZ_BVH_SSE; }
void lz_mesh_accel_force_portable(int on) { force_portable = on; }
void lz_mesh_accel_force_width4(int on) { force_width4 = on; }
void lz_mesh_accel_prefer_width8(int on) { prefer_width8 = on; }

static int cpu_has_avx2(void)
{
#if LZ_BVH_AVX2
    static int has = -1;
    if (has < 0) {
        __builtin_cpu_init();
        has = __builtin_cpu_supports("avx2") != 0;
    }
    return has;
#else
    return 0;
#endif
}

int lz_mesh_accel_width(const lz_mesh_accel *a) { return a ? a->width : 0; }

/* ---- build ---- */

typedef struct collapse_ctx {
    const lz_sah_tree *t;
    const lz_mesh *m;
    lz_mesh_accel *a;
    uint32_t *leaf_slot; /* block -> binary leaf slot */
} collapse_ctx;

static double node_area(const lz_sah_node *n)
{
    double dx = (double)n->hi[0] - n->lo[0], dy = (double)n->hi[1] - n->lo[1],
           dz = (double)n->hi[2] - n->lo[2];
    if (!(dx >= 0 && dy >= 0 && dz >= 0))
        return 0;
    return dx * dy + dy * dz + dz * dx;
}

/* The children a 4-wide node made from binary node slot gets (the rule of collapse()). */
static int open_children(const lz_sah_node *nodes, uint32_t slot, uint32_t ch[8], int width)
{
    int nc = 0;
    if (nodes[slot].b & LZB_LEAF) {
        ch[nc++] = slot; /* a tiny mesh: the root is a leaf */
        return nc;
    }
    ch[nc++] = nodes[slot].a;
    ch[nc++] = nodes[slot].b;
    while (nc < width) {
        int best = -1;
        double ba = -1.0;
        for (int i = 0; i < nc; i++) {
            if (nodes[ch[i]].b & LZB_LEAF)
                continue;
            double ar = node_area(&nodes[ch[i]]);
            if (ar > ba) {
                ba = ar;
                best = i;
            }
        }
        if (best < 0)
            break;
        uint32_t s = ch[best];
        for (int i = nc; i > best + 1; i--)
            ch[i] = ch[i - 1];
        ch[best] = nodes[s].a;
        ch[best + 1] = nodes[s].b;
        nc++;
    }
    return nc;
}

static uint32_t count_nodes(const lz_sah_node *nodes, uint32_t slot, int width)
{
    uint32_t ch[8], c = 1;
    int nc = open_children(nodes, slot, ch, width);
    for (int i = 0; i < nc; i++)
        if (!(nodes[ch[i]].b & LZB_LEAF))
            c += count_nodes(nodes, ch[i], width);
    return c;
}

/* Row r (bounds) and the child slots of wide node me, 4- or 8-wide. */
static float *node_row(lz_mesh_accel *a, int32_t me, int r)
{
    return a->width == 8 ? a->nodes8[me].b[r] : a->nodes[me].b[r];
}

static int32_t *node_kids(lz_mesh_accel *a, int32_t me)
{
    return a->width == 8 ? a->nodes8[me].child : a->nodes[me].child;
}

/* Writes the wide node of binary slot (depth first); returns its index. */
static int32_t collapse(collapse_ctx *c, uint32_t slot, int depth)
{
    const lz_sah_node *nodes = c->t->nodes;
    lz_mesh_accel *a = c->a;
    const int w = a->width;
    uint32_t ch[8];
    int nc = open_children(nodes, slot, ch, w);
    int32_t me = (int32_t)a->nnodes++;
    if (w == 4)
        memset(a->nodes[me].pad, 0, sizeof a->nodes[me].pad);
    if (depth + 1 > a->depth)
        a->depth = depth + 1;
    for (int i = 0; i < w; i++) {
        /* The arrays never move during the collapse. */
        if (i >= nc) {
            for (int k = 0; k < 3; k++) {
                node_row(a, me, 2 * k)[i] = HUGE_VALF;
                node_row(a, me, 2 * k + 1)[i] = -HUGE_VALF;
            }
            node_kids(a, me)[i] = -1;
            continue;
        }
        const lz_sah_node *bn = &nodes[ch[i]];
        for (int k = 0; k < 3; k++) {
            node_row(a, me, 2 * k)[i] = bn->lo[k];
            node_row(a, me, 2 * k + 1)[i] = bn->hi[k];
        }
        if (bn->b & LZB_LEAF) {
            uint32_t blk = a->nblocks++;
            c->leaf_slot[blk] = ch[i];
            node_kids(a, me)[i] = ~(int32_t)blk;
        } else {
            int32_t sub = collapse(c, ch[i], depth + 1);
            node_kids(a, me)[i] = sub;
        }
    }
    return me;
}

typedef struct fill_ctx {
    const lz_sah_tree *t;
    const lz_mesh *m;
    lz_mesh_accel *a;
    const uint32_t *leaf_slot;
    lz_sah_prim *prims;
    uint32_t chunk;
} fill_ctx;

#define CHUNK 16384u

static void fill_blocks(void *vctx, uint32_t ci)
{
    fill_ctx *f = vctx;
    uint32_t b0 = ci * CHUNK, b1 = b0 + CHUNK;
    if (b1 > f->a->nblocks)
        b1 = f->a->nblocks;
    for (uint32_t b = b0; b < b1; b++) {
        const lz_sah_node *ln = &f->t->nodes[f->leaf_slot[b]];
        uint32_t cnt = ln->b & ~LZB_LEAF, first = ln->a;
        tri4 *blk = &f->a->blocks[b];
        for (uint32_t j = 0; j < 4; j++) {
            uint32_t tri = f->t->idx[first + (j < cnt ? j : 0)];
            const uint32_t *ix = &f->m->tris[3 * (size_t)tri];
            for (int v = 0; v < 3; v++)
                for (int k = 0; k < 3; k++)
                    blk->v[v][k][j] = f->m->verts[3 * (size_t)ix[v] + k];
            blk->prim[j] = tri;
        }
    }
}

static void tri_boxes(void *vctx, uint32_t ci)
{
    fill_ctx *f = vctx;
    const lz_mesh *m = f->m;
    uint32_t t0 = ci * CHUNK, t1 = t0 + CHUNK;
    if (t1 > m->ntris)
        t1 = m->ntris;
    for (uint32_t t = t0; t < t1; t++) {
        const uint32_t *ix = &m->tris[3 * (size_t)t];
        const float *p0 = &m->verts[3 * (size_t)ix[0]], *p1 = &m->verts[3 * (size_t)ix[1]],
                    *p2 = &m->verts[3 * (size_t)ix[2]];
        lz_sah_prim *pr = &f->prims[t];
        for (int k = 0; k < 3; k++) {
            float lo = p0[k], hi = p0[k];
            if (p1[k] < lo) lo = p1[k];
            if (p1[k] > hi) hi = p1[k];
            if (p2[k] < lo) lo = p2[k];
            if (p2[k] > hi) hi = p2[k];
            pr->lo[k] = lo;
            pr->hi[k] = hi;
        }
    }
}

static void *alloc16(size_t n) { return lz_sah_alloc(n); }

lz_mesh_accel *lz_mesh_accel_build(const lz_mesh *m, int threads)
{
    lz_mesh_accel *a = calloc(1, sizeof *a);
    if (!a)
        return NULL;
    threads = lz_sah_threads(threads);
    /* Indices out of range would read outside verts: such a mesh gets no tree at all. */
    for (size_t i = 0; i < 3 * (size_t)m->ntris; i++)
        if (m->tris[i] >= m->nverts)
            return a;
    a->ntris = m->ntris;
    if (m->ntris == 0)
        return a;
    fill_ctx f;
    memset(&f, 0, sizeof f);
    f.m = m;
    f.a = a;
    f.prims = lz_sah_alloc((size_t)m->ntris * sizeof *f.prims);
    if (!f.prims) {
        free(a);
        return NULL;
    }
    lz_sah_parallel_for(threads, (m->ntris + CHUNK - 1) / CHUNK, tri_boxes, &f);
    lz_sah_params p = { 4, 4, 0, 1.0 };
    lz_sah_tree t;
    int ok = lz_sah_build(&t, f.prims, m->ntris, threads, &p);
    free(f.prims);
    f.prims = NULL;
    if (!ok) {
        free(a);
        return NULL;
    }
    /* Binary tree of L leaves: L blocks; the wide nodes are counted first. */
    /*
     * 4-wide by default: measured side by side (bench --width8), the 8-wide
     * AVX2 nodes were no faster on the bunny and dragon and slower on San
     * Miguel (four cache lines a node), so they are opt-in.
     */
    a->width = (prefer_width8 && cpu_has_avx2() && !force_portable && !force_width4) ? 8 : 4;
    uint32_t cap = (t.nnodes + 1) / 2, capw = count_nodes(t.nodes, 0, a->width);
    collapse_ctx c;
    c.t = &t;
    c.m = m;
    c.a = a;
    c.leaf_slot = malloc((size_t)cap * sizeof *c.leaf_slot);
    if (a->width == 8)
        a->nodes8 = alloc16((size_t)capw * sizeof *a->nodes8);
    else
        a->nodes = alloc16((size_t)capw * sizeof *a->nodes);
    if (!c.leaf_slot || (!a->nodes && !a->nodes8)) {
        free(c.leaf_slot);
        free(a->nodes);
        free(a->nodes8);
        lz_sah_free(&t);
        free(a);
        return NULL;
    }
    collapse(&c, 0, 0);
    a->blocks = alloc16((size_t)a->nblocks * sizeof *a->blocks);
    if (!a->blocks) {
        free(c.leaf_slot);
        free(a->nodes);
        free(a->nodes8);
        lz_sah_free(&t);
        free(a);
        return NULL;
    }
    f.t = &t;
    f.leaf_slot = c.leaf_slot;
    lz_sah_parallel_for(threads, (a->nblocks + CHUNK - 1) / CHUNK, fill_blocks, &f);
    free(c.leaf_slot);
    lz_sah_free(&t);
    return a;
}

void lz_mesh_accel_free(lz_mesh_accel *a)
{
    if (!a)
        return;
    free(a->nodes);
    free(a->nodes8);
    free(a->blocks);
    free(a);
}

size_t lz_mesh_accel_bytes(const lz_mesh_accel *a)
{
    if (!a)
        return 0;
    return sizeof *a + (size_t)a->nnodes * (a->width == 8 ? sizeof(node8) : sizeof(node4)) +
           (size_t)a->nblocks * sizeof(tri4);
}

uint64_t lz_mesh_accel_hash(const lz_mesh_accel *a)
{
    uint64_t h = 1469598103934665603ull;
    if (!a)
        return h;
    if (a->width == 8)
        h = lz_sah_fnv(h, a->nodes8, (size_t)a->nnodes * sizeof *a->nodes8);
    else
        h = lz_sah_fnv(h, a->nodes, (size_t)a->nnodes * sizeof *a->nodes);
    h = lz_sah_fnv(h, a->blocks, (size_t)a->nblocks * sizeof *a->blocks);
    return h;
}

void lz_mesh_accel_get_stats(const lz_mesh_accel *a, lz_mesh_accel_stats *st)
{
    memset(st, 0, sizeof *st);
    if (!a)
        return;
    st->nodes = a->nnodes;
    st->leaves = a->nblocks;
    st->tris = a->ntris;
    st->avg_fill = a->nblocks ? (double)a->ntris / a->nblocks : 0;
    st->depth = a->depth;
}

/* ---- queries ---- */

typedef struct mray {
    float o[3], d[3], inv[3], invf[3];
    int nb[3], fb[3];  /* b[] rows of the near and far planes per axis */
    int kx, ky, kz;
    float sx, sy, sz;
} mray;

/* 1 + 2 gamma(3) in float: widens far distances to cover slab rounding (Ize 2013). */
#define FAR_WIDEN (1.0f + 2.0f * (3.0f * 0x1p-24f / (1.0f - 3.0f * 0x1p-24f)))

/*
 * Per-ray set-up.  It costs a fair share of a coherent ray's time, so the
 * divisions go 4 lanes at a time under SSE (IEEE division either way: the
 * same values as the portable path) and the axis choice avoids branches
 * (an incoherent ray's dominant axis is a coin toss for the predictor).
 */
static int setup_ray(mray *q, const lz_ray *r)
{
    const double dd[3] = { r->d.x, r->d.y, r->d.z };
    const double od[3] = { r->o.x, r->o.y, r->o.z };
    for (int k = 0; k < 3; k++) {
        q->o[k] = (float)od[k];
        q->d[k] = (float)dd[k];
    }
#if LZ_BVH_SSE
    float inv4[4];
    _mm_storeu_ps(inv4, _mm_div_ps(_mm_set1_ps(1.0f), _mm_setr_ps(q->d[0], q->d[1], q->d[2], 1.0f)));
#endif
    for (int k = 0; k < 3; k++) {
#if LZ_BVH_SSE
        q->inv[k] = inv4[k];
#else
        q->inv[k] = 1.0f / q->d[k]; /* +-0 -> +-inf: the NaN slab is skipped */
#endif
        q->invf[k] = q->inv[k] * FAR_WIDEN;
        int neg = q->inv[k] < 0.0f;
        q->nb[k] = 2 * k + neg;
        q->fb[k] = 2 * k + 1 - neg;
    }
    const float ax = fabsf(q->d[0]), ay = fabsf(q->d[1]), az = fabsf(q->d[2]);
    const int xy = ax > ay;
    const float mxy = xy ? ax : ay;
    const int kz = mxy > az ? 1 - xy : 2;
    int kx = kz == 2 ? 0 : kz + 1;
    int ky = kx == 2 ? 0 : kx + 1;
    const int flip = q->d[kz] < 0.0f;
    const int kx0 = kx;
    kx = flip ? ky : kx;
    ky = flip ? kx0 : ky;
    q->kx = kx;
    q->ky = ky;
    q->kz = kz;
    if (!(q->d[kz] != 0.0f))
        return 0; /* zero or NaN direction: nothing to hit */
#if LZ_BVH_SSE
    float s4[4];
    _mm_storeu_ps(s4, _mm_div_ps(_mm_setr_ps(q->d[kx], q->d[ky], 1.0f, 1.0f),
                                 _mm_setr_ps(q->d[kz], q->d[kz], 1.0f, 1.0f)));
    q->sx = s4[0];
    q->sy = s4[1];
#else
    q->sx = q->d[kx] / q->d[kz];
    q->sy = q->d[ky] / q->d[kz];
#endif
    q->sz = q->inv[kz]; /* 1 / d[kz], the same division */
    return 1;
}

/* Portable kernels: one lane at a time, the same operations as the SIMD ones. */

static int node_test_c(const node4 *n, const mray *q, float tmin, float tmax, float tn[4])
{
    int mask = 0;
    for (int i = 0; i < 4; i++) {
        float lo = tmin, hi = tmax;
        for (int k = 0; k < 3; k++) {
            float t0 = (n->b[q->nb[k]][i] - q->o[k]) * q->inv[k];
            float t1 = (n->b[q->fb[k]][i] - q->o[k]) * q->invf[k];
            lo = t0 > lo ? t0 : lo;
            hi = t1 < hi ? t1 : hi;
        }
        tn[i] = lo;
        if (lo <= hi)
            mask |= 1 << i;
    }
    return mask;
}

/* Returns a mask of lanes hit with tmin < t < tmax; t[] gets their distances. */
static int tri_test_c(const tri4 *b, const mray *q, float tmin, float tmax, float t[4])
{
    int mask = 0;
    const int kx = q->kx, ky = q->ky, kz = q->kz;
    for (int i = 0; i < 4; i++) {
        float az = b->v[0][kz][i] - q->o[kz], bz = b->v[1][kz][i] - q->o[kz],
              cz = b->v[2][kz][i] - q->o[kz];
        float ax = (b->v[0][kx][i] - q->o[kx]) - q->sx * az;
        float ay = (b->v[0][ky][i] - q->o[ky]) - q->sy * az;
        float bx = (b->v[1][kx][i] - q->o[kx]) - q->sx * bz;
        float by = (b->v[1][ky][i] - q->o[ky]) - q->sy * bz;
        float cx = (b->v[2][kx][i] - q->o[kx]) - q->sx * cz;
        float cy = (b->v[2][ky][i] - q->o[ky]) - q->sy * cz;
        float u = cx * by - cy * bx;
        float v = ax * cy - ay * cx;
        float w = bx * ay - by * ax;
        int neg = u < 0.0f || v < 0.0f || w < 0.0f;
        int pos = u > 0.0f || v > 0.0f || w > 0.0f;
        float det = u + v + w;
        float tt = u * (q->sz * az) + v * (q->sz * bz) + w * (q->sz * cz);
        /* t = tt/det within (tmin, tmax), compared without dividing (as the SIMD kernel). */
        float adet = det, st = tt;
        if (det < 0.0f) {
            adet = -det;
            st = -tt;
        }
        if (!(neg && pos) && adet != 0.0f && st > tmin * adet && st < tmax * adet) {
            mask |= 1 << i;
            t[i] = tt / det;
        }
    }
    return mask;
}

#if LZ_BVH_SSE
/* The ray's values broadcast once per query. */
typedef struct sray {
    __m128 o[3], inv[3], invf[3];
    __m128 ox, oy, oz, sx, sy, sz; /* permuted for the triangle test */
    int nb[3], fb[3], kx, ky, kz;
} sray;

static void setup_sray(sray *v, const mray *q)
{
    for (int k = 0; k < 3; k++) {
        v->o[k] = _mm_set1_ps(q->o[k]);
        v->inv[k] = _mm_set1_ps(q->inv[k]);
        v->invf[k] = _mm_set1_ps(q->invf[k]);
        v->nb[k] = q->nb[k];
        v->fb[k] = q->fb[k];
    }
    v->kx = q->kx;
    v->ky = q->ky;
    v->kz = q->kz;
    v->ox = _mm_set1_ps(q->o[q->kx]);
    v->oy = _mm_set1_ps(q->o[q->ky]);
    v->oz = _mm_set1_ps(q->o[q->kz]);
    v->sx = _mm_set1_ps(q->sx);
    v->sy = _mm_set1_ps(q->sy);
    v->sz = _mm_set1_ps(q->sz);
}

static inline int node_test_sse(const node4 *n, const sray *q, __m128 tmin, __m128 tmax,
                                float tn[4])
{
    __m128 lo = tmin, hi = tmax;
    for (int k = 0; k < 3; k++) {
        __m128 t0 = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(n->b[q->nb[k]]), q->o[k]), q->inv[k]);
        __m128 t1 = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(n->b[q->fb[k]]), q->o[k]), q->invf[k]);
        lo = _mm_max_ps(t0, lo); /* returns lo when t0 is NaN */
        hi = _mm_min_ps(t1, hi);
    }
    _mm_storeu_ps(tn, lo);
    return _mm_movemask_ps(_mm_cmple_ps(lo, hi));
}

static inline int tri_test_sse(const tri4 *b, const sray *q, __m128 tmin, __m128 tmax, float t[4])
{
    const int kx = q->kx, ky = q->ky, kz = q->kz;
    const __m128 ox = q->ox, oy = q->oy, oz = q->oz;
    const __m128 sx = q->sx, sy = q->sy, sz = q->sz;
    __m128 az = _mm_sub_ps(_mm_loadu_ps(b->v[0][kz]), oz);
    __m128 bz = _mm_sub_ps(_mm_loadu_ps(b->v[1][kz]), oz);
    __m128 cz = _mm_sub_ps(_mm_loadu_ps(b->v[2][kz]), oz);
    __m128 ax = _mm_sub_ps(_mm_sub_ps(_mm_loadu_ps(b->v[0][kx]), ox), _mm_mul_ps(sx, az));
    __m128 ay = _mm_sub_ps(_mm_sub_ps(_mm_loadu_ps(b->v[0][ky]), oy), _mm_mul_ps(sy, az));
    __m128 bx = _mm_sub_ps(_mm_sub_ps(_mm_loadu_ps(b->v[1][kx]), ox), _mm_mul_ps(sx, bz));
    __m128 by = _mm_sub_ps(_mm_sub_ps(_mm_loadu_ps(b->v[1][ky]), oy), _mm_mul_ps(sy, bz));
    __m128 cx = _mm_sub_ps(_mm_sub_ps(_mm_loadu_ps(b->v[2][kx]), ox), _mm_mul_ps(sx, cz));
    __m128 cy = _mm_sub_ps(_mm_sub_ps(_mm_loadu_ps(b->v[2][ky]), oy), _mm_mul_ps(sy, cz));
    __m128 u = _mm_sub_ps(_mm_mul_ps(cx, by), _mm_mul_ps(cy, bx));
    __m128 v = _mm_sub_ps(_mm_mul_ps(ax, cy), _mm_mul_ps(ay, cx));
    __m128 w = _mm_sub_ps(_mm_mul_ps(bx, ay), _mm_mul_ps(by, ax));
    const __m128 zero = _mm_setzero_ps();
    __m128 neg = _mm_or_ps(_mm_or_ps(_mm_cmplt_ps(u, zero), _mm_cmplt_ps(v, zero)), _mm_cmplt_ps(w, zero));
    __m128 pos = _mm_or_ps(_mm_or_ps(_mm_cmpgt_ps(u, zero), _mm_cmpgt_ps(v, zero)), _mm_cmpgt_ps(w, zero));
    int m = ~_mm_movemask_ps(_mm_and_ps(neg, pos)) & 15;
    if (!m)
        return 0;
    __m128 det = _mm_add_ps(_mm_add_ps(u, v), w);
    __m128 tt = _mm_add_ps(_mm_add_ps(_mm_mul_ps(u, _mm_mul_ps(sz, az)), _mm_mul_ps(v, _mm_mul_ps(sz, bz))),
                           _mm_mul_ps(w, _mm_mul_ps(sz, cz)));
    /* t = tt/det within (tmin, tmax), compared without dividing: signs flipped to det > 0. */
    const __m128 signbit = _mm_set1_ps(-0.0f);
    __m128 sg = _mm_and_ps(det, signbit);
    __m128 adet = _mm_xor_ps(det, sg), st = _mm_xor_ps(tt, sg);
    __m128 ok = _mm_and_ps(_mm_cmpneq_ps(adet, zero),
                           _mm_and_ps(_mm_cmpgt_ps(st, _mm_mul_ps(tmin, adet)),
                                      _mm_cmplt_ps(st, _mm_mul_ps(tmax, adet))));
    m &= _mm_movemask_ps(ok);
    if (m)
        _mm_storeu_ps(t, _mm_div_ps(tt, det));
    return m;
}
#endif

/*
 * The float kernels decide which triangles are hit (watertight); each
 * candidate's distance and barycentrics are then recomputed in double from
 * the same float vertices and the caller's double ray, and the caller's
 * tmin/tmax are applied to that double t.  So a surface's own rounding
 * (a float t of 1e-5 for a true 1e-13 on a ray leaving it) never passes for
 * a hit, and reported hits carry double precision.
 */
typedef struct dray {
    double o[3], sx, sy, sz;
    int kx, ky, kz;
    double tmin, tmax; /* tmax: the nearest accepted hit so far */
    const lz_ray *r;
    int ready; /* sx, sy, sz are set at the first candidate: most rays never get one */
    /* Every hit (lz_mesh_accel_all_hits): triangle ids, up to cap, and how many there were. */
    uint32_t *col;
    int ncol, capcol;
} dray;

static void setup_dray(dray *p, const mray *q, const lz_ray *r, double tmin, double tmax)
{
    p->o[0] = r->o.x;
    p->o[1] = r->o.y;
    p->o[2] = r->o.z;
    p->kx = q->kx;
    p->ky = q->ky;
    p->kz = q->kz;
    p->tmin = tmin;
    p->tmax = tmax;
    p->r = r;
    p->ready = 0;
    p->col = NULL;
    p->ncol = p->capcol = 0;
}

static void dray_ready(dray *p)
{
    const double d[3] = { p->r->d.x, p->r->d.y, p->r->d.z };
    p->sx = d[p->kx] / d[p->kz];
    p->sy = d[p->ky] / d[p->kz];
    p->sz = 1.0 / d[p->kz];
    p->ready = 1;
}

/*
 * Double t of lane i of a block, and the V, W and determinant its u, v come
 * from (divided only for the hit finally reported); returns 0 if the
 * determinant vanishes in double.
 */
static int refine(const tri4 *b, int i, dray *p, double *t, double uvd[3])
{
    if (!p->ready)
        dray_ready(p);
    double px[3], py[3], pz[3];
    for (int k = 0; k < 3; k++) {
        double z = (double)b->v[k][p->kz][i] - p->o[p->kz];
        px[k] = ((double)b->v[k][p->kx][i] - p->o[p->kx]) - p->sx * z;
        py[k] = ((double)b->v[k][p->ky][i] - p->o[p->ky]) - p->sy * z;
        pz[k] = p->sz * z;
    }
    double U = px[2] * py[1] - py[2] * px[1];
    double V = px[0] * py[2] - py[0] * px[2];
    double W = px[1] * py[0] - py[1] * px[0];
    double det = U + V + W;
    if (!(det != 0.0))
        return 0;
    *t = (U * pz[0] + V * pz[1] + W * pz[2]) / det;
    uvd[0] = V;
    uvd[1] = W;
    uvd[2] = det;
    return 1;
}

typedef struct mhit {
    int64_t prim;
    double t;
    double uvd[3]; /* u = uvd[0] / uvd[2], v = uvd[1] / uvd[2] */
} mhit;

static inline int lowest_bit(int m)
{
#if defined(__GNUC__)
    return __builtin_ctz((unsigned)m);
#else
    int i = 0;
    while (!(m & 1)) {
        m >>= 1;
        i++;
    }
    return i;
#endif
}

/*
 * A block's candidates (mask, float t): each refined in double and kept if
 * inside p's range.  any = 0 keeps the nearest (lowering p->tmax and *tmax),
 * 1 answers at the first (returns 1), 2 collects them all into p->col.
 */
static inline int take_hits(const tri4 *b, int mask, const float t[4], dray *p, int any, mhit *h,
                            int *found, float *tmax)
{
    for (int i = 0; mask && i < 4; i++) {
        if (!(mask & (1 << i)))
            continue;
        mask &= ~(1 << i);
        double td, uvd[3];
        if (!refine(b, i, p, &td, uvd)) {
            td = t[i]; /* float says hit, double says degenerate: keep float */
            uvd[0] = uvd[1] = 1.0; /* u = v = 1/3 */
            uvd[2] = 3.0;
        }
        if (!(td > p->tmin && td < p->tmax))
            continue;
        *found = 1;
        if (any == 2) { /* every hit: collect, keep the range */
            if (p->ncol < p->capcol)
                p->col[p->ncol] = b->prim[i];
            p->ncol++;
            continue;
        }
        h->prim = b->prim[i];
        h->t = td;
        memcpy(h->uvd, uvd, sizeof uvd);
        if (any)
            return 1;
        p->tmax = td;
        *tmax = lz_sah_round_up(td);
    }
    return 0;
}

/* Inserts a child into c/d, kept sorted by distance, farthest first. */
static inline void insert_far_first(int32_t *c, float *d, int *nc, int32_t child, float dist)
{
    int j = (*nc)++;
    while (j > 0 && d[j - 1] < dist) {
        d[j] = d[j - 1];
        c[j] = c[j - 1];
        j--;
    }
    d[j] = dist;
    c[j] = child;
}

/* Pushes all but the nearest of the sorted children (farthest first); returns the nearest. */
static inline int32_t push_all_but_nearest(const int32_t *c, const float *d, int nc, int32_t *st,
                                           float *sd, int *sp)
{
    for (int i = 0; i < nc - 1 && *sp < STACK_MAX; i++) {
        st[*sp] = c[i];
        sd[*sp] = d[i];
        (*sp)++;
    }
    return c[nc - 1];
}

/* Children about to be visited: start fetching all their cache lines now. */
static inline void prefetch_child(const lz_mesh_accel *a, int32_t c)
{
#if defined(__GNUC__)
    if (c >= 0) {
        const char *p = (const char *)&a->nodes[c];
        __builtin_prefetch(p);
        __builtin_prefetch(p + 64);
    } else {
        const char *p = (const char *)&a->blocks[~c];
        __builtin_prefetch(p);
        __builtin_prefetch(p + 64);
        __builtin_prefetch(p + 128);
    }
#else
    (void)a;
    (void)c;
#endif
}

/* Shared traversal; any = 1 stops at the first hit, any = 2 collects every hit
 * into p->col.  Returns 1 on a hit. */
static int traverse(const lz_mesh_accel *a, const mray *q, dray *p, int any, mhit *h)
{
    int32_t st[STACK_MAX];
    float sd[STACK_MAX];
    int sp = 0, found = 0;
    int32_t cur = 0;

    const float tmin = p->tmin > 0 ? lz_sah_round_down(p->tmin) : (float)p->tmin;
    float tmax = lz_sah_round_up(p->tmax);
#if LZ_BVH_SSE
    const int simd = !force_portable;
    const __m128 vtmin = _mm_set1_ps(tmin);
    sray sq;
    if (simd)
        setup_sray(&sq, q);
#endif
    for (;;) {
        if (cur >= 0) {
            const node4 *n = &a->nodes[cur];
            float tn[4];
            int mask;
#if LZ_BVH_SSE
            if (simd)
                mask = node_test_sse(n, &sq, vtmin, _mm_set1_ps(tmax), tn);
            else
#endif
                mask = node_test_c(n, q, tmin, tmax, tn);
            if (mask) {
                /* Nearest child next, the others pushed farthest first.  One and two
                 * children (most nodes) take short paths. */
                int i0 = lowest_bit(mask);
                mask &= mask - 1;
                int32_t c0 = n->child[i0];
                if (!mask) {
                    cur = c0;
                    continue;
                }
                int i1 = lowest_bit(mask);
                mask &= mask - 1;
                int32_t c1 = n->child[i1];
                prefetch_child(a, c0);
                prefetch_child(a, c1);
                if (any && sp + 3 < STACK_MAX) {
                    /* Any hit: nothing is culled by distance before the first hit, so
                     * sorting buys little; storage order, the first child next. */
                    st[sp] = c1;
                    sd[sp] = tn[i1];
                    sp++;
                    while (mask) {
                        int i = lowest_bit(mask);
                        mask &= mask - 1;
                        st[sp] = n->child[i];
                        sd[sp] = tn[i];
                        sp++;
                    }
                    cur = c0;
                    continue;
                }
                if (!mask && sp < STACK_MAX) {
                    if (tn[i0] <= tn[i1]) {
                        st[sp] = c1;
                        sd[sp] = tn[i1];
                        cur = c0;
                    } else {
                        st[sp] = c0;
                        sd[sp] = tn[i0];
                        cur = c1;
                    }
                    sp++;
                    continue;
                }
                int32_t c[4];
                float d[4];
                int nc = 2;
                if (tn[i0] <= tn[i1]) {
                    c[0] = c1, d[0] = tn[i1], c[1] = c0, d[1] = tn[i0];
                } else {
                    c[0] = c0, d[0] = tn[i0], c[1] = c1, d[1] = tn[i1];
                }
                while (mask) {
                    int i = lowest_bit(mask);
                    mask &= mask - 1;
                    prefetch_child(a, n->child[i]);
                    insert_far_first(c, d, &nc, n->child[i], tn[i]);
                }
                cur = push_all_but_nearest(c, d, nc, st, sd, &sp);
                continue;
            }
        } else {
            const tri4 *b = &a->blocks[~cur];
            float t[4];
            int mask;
#if LZ_BVH_SSE
            if (simd)
                mask = tri_test_sse(b, &sq, vtmin, _mm_set1_ps(tmax), t);
            else
#endif
                mask = tri_test_c(b, q, tmin, tmax, t);
            if (take_hits(b, mask, t, p, any, h, &found, &tmax))
                return 1;
        }
        for (;;) {
            if (sp == 0)
                return found;
            sp--;
            if (sd[sp] <= tmax) {
                cur = st[sp];
                break;
            }
        }
    }
}

#if LZ_BVH_AVX2
typedef struct sray8 {
    __m256 o[3], inv[3], invf[3];
} sray8;

LZ_AVX2_FN static inline int node8_test(const node8 *n, const sray8 *q, const int *nb, const int *fb,
                                        __m256 tmin, __m256 tmax, float tn[8])
{
    __m256 lo = tmin, hi = tmax;
    for (int k = 0; k < 3; k++) {
        __m256 t0 = _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(n->b[nb[k]]), q->o[k]), q->inv[k]);
        __m256 t1 = _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(n->b[fb[k]]), q->o[k]), q->invf[k]);
        lo = _mm256_max_ps(t0, lo); /* returns lo when t0 is NaN, as the 4-wide test */
        hi = _mm256_min_ps(t1, hi);
    }
    _mm256_storeu_ps(tn, lo);
    return _mm256_movemask_ps(_mm256_cmp_ps(lo, hi, _CMP_LE_OQ));
}

static inline void prefetch_child8(const lz_mesh_accel *a, int32_t c)
{
    const char *p;
    if (c >= 0) {
        p = (const char *)&a->nodes8[c];
        __builtin_prefetch(p + 128);
        __builtin_prefetch(p + 192);
    } else {
        p = (const char *)&a->blocks[~c];
        __builtin_prefetch(p + 128);
    }
    __builtin_prefetch(p);
    __builtin_prefetch(p + 64);
}

/* traverse() for 8-wide nodes: the same order of visits, the same leaves and tests. */
LZ_AVX2_FN static int traverse8(const lz_mesh_accel *a, const mray *q, dray *p, int any, mhit *h)
{
    int32_t st[STACK_MAX];
    float sd[STACK_MAX];
    int sp = 0, found = 0;
    int32_t cur = 0;
    const float tmin = p->tmin > 0 ? lz_sah_round_down(p->tmin) : (float)p->tmin;
    float tmax = lz_sah_round_up(p->tmax);
    const __m128 vtmin = _mm_set1_ps(tmin);
    const __m256 vtmin8 = _mm256_set1_ps(tmin);
    sray sq;
    setup_sray(&sq, q);
    sray8 q8;
    for (int k = 0; k < 3; k++) {
        q8.o[k] = _mm256_set1_ps(q->o[k]);
        q8.inv[k] = _mm256_set1_ps(q->inv[k]);
        q8.invf[k] = _mm256_set1_ps(q->invf[k]);
    }
    for (;;) {
        if (cur >= 0) {
            const node8 *n = &a->nodes8[cur];
            float tn[8];
            int mask = node8_test(n, &q8, q->nb, q->fb, vtmin8, _mm256_set1_ps(tmax), tn);
            if (mask) {
                int i0 = lowest_bit(mask);
                mask &= mask - 1;
                int32_t c0 = n->child[i0];
                if (!mask) {
                    cur = c0;
                    continue;
                }
                prefetch_child8(a, c0);
                if (any) {
                    while (mask && sp < STACK_MAX) {
                        int i = lowest_bit(mask);
                        mask &= mask - 1;
                        prefetch_child8(a, n->child[i]);
                        st[sp] = n->child[i];
                        sd[sp] = tn[i];
                        sp++;
                    }
                    cur = c0;
                    continue;
                }
                int32_t c[8];
                float d[8];
                int nc = 1;
                c[0] = c0;
                d[0] = tn[i0];
                while (mask) {
                    int i = lowest_bit(mask);
                    mask &= mask - 1;
                    prefetch_child8(a, n->child[i]);
                    insert_far_first(c, d, &nc, n->child[i], tn[i]);
                }
                cur = push_all_but_nearest(c, d, nc, st, sd, &sp);
                continue;
            }
        } else {
            const tri4 *b = &a->blocks[~cur];
            float t[4];
            int mask = tri_test_sse(b, &sq, vtmin, _mm_set1_ps(tmax), t);
            if (take_hits(b, mask, t, p, any, h, &found, &tmax))
                return 1;
        }
        for (;;) {
            if (sp == 0)
                return found;
            sp--;
            if (sd[sp] <= tmax) {
                cur = st[sp];
                break;
            }
        }
    }
}
#endif

/* One query: mode 0 nearest hit, 1 any hit, 2 every hit (into col, up to cap). */
static int query(const lz_mesh_accel *a, const lz_ray *r, double tmin, double tmax, int mode,
                 mhit *h, uint32_t *col, int cap, int *ncol)
{
    if (!a || a->nnodes == 0)
        return 0;
    mray q;
    if (!setup_ray(&q, r))
        return 0;
    dray p;
    setup_dray(&p, &q, r, tmin, tmax);
    p.col = col;
    p.capcol = cap;
#if LZ_BVH_AVX2
    int found = a->width == 8 ? traverse8(a, &q, &p, mode, h) : traverse(a, &q, &p, mode, h);
#else
    int found = traverse(a, &q, &p, mode, h);
#endif
    if (ncol)
        *ncol = p.ncol;
    return found;
}

int lz_mesh_accel_intersect(const lz_mesh_accel *a, const lz_mesh *m, const lz_ray *r,
                            double tmin, double tmax, lz_hit *hit)
{
    (void)m;
    mhit h;
    if (!query(a, r, tmin, tmax, 0, &h, NULL, 0, NULL))
        return 0;
    hit->t = h.t;
    hit->u = h.uvd[0] / h.uvd[2];
    hit->v = h.uvd[1] / h.uvd[2];
    hit->prim = (int)h.prim;
    return 1;
}

int lz_mesh_accel_occluded(const lz_mesh_accel *a, const lz_mesh *m, const lz_ray *r,
                           double tmin, double tmax)
{
    (void)m;
    mhit h;
    return query(a, r, tmin, tmax, 1, &h, NULL, 0, NULL);
}

int lz_mesh_accel_all_hits(const lz_mesh_accel *a, const lz_mesh *m, const lz_ray *r, double tmin,
                           double tmax, uint32_t *prims, int cap)
{
    (void)m;
    mhit h;
    int n = 0;
    query(a, r, tmin, tmax, 2, &h, prims, cap, &n);
    return n;
}
