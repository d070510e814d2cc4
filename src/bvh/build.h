/* SPDX-License-Identifier: MIT */
/*
 * build.h - bvh/ internal: the binned-SAH binary tree builder shared by the
 * generic object tree (bvh.c) and the triangle tree (mesh_accel.c).
 *
 * Determinism (issue 4): the splits depend only on the primitives, the
 * partitions are stable (a node's order does not depend on who moved it), the
 * top of the tree is built by the calling thread (its large nodes binned and
 * partitioned in fixed chunks on all threads), and each subtree below it (a
 * task) writes its nodes to a region of the final array fixed by its
 * primitive range.  So the tree is the same for every thread count and
 * schedule (its slot numbers are not; walk it from the root).
 */
#ifndef LZ_BVH_BUILD_H
#define LZ_BVH_BUILD_H

#include <stddef.h>
#include <stdint.h>

/*
 * A primitive's box, in float, already rounded outward by the caller.  The
 * builder sets id to the primitive's index and uses the array as scratch (it
 * moves boxes with their ids so that partitions stream through memory).
 */
typedef struct lz_sah_prim {
    float lo[3];
    uint32_t id;
    float hi[3];
    uint32_t pad; /* lo and hi are loaded as 4 floats: 16-byte rows */
} lz_sah_prim;

#define LZB_LEAF 0x80000000u

typedef struct lz_sah_node {
    float lo[3], hi[3];
    uint32_t a; /* inner: left child slot; leaf: first index in idx[] */
    uint32_t b; /* inner: right child slot; leaf: LZB_LEAF | count */
} lz_sah_node;

typedef struct lz_sah_params {
    uint32_t max_leaf;   /* leaves hold at most this many primitives */
    uint32_t block;      /* leaf cost counts ceil(n/block) tests (4 for SoA triangle leaves) */
    int sah_leaf;        /* 1: make a leaf when it is cheaper than the best split */
    double cost_trav;    /* SAH cost of a node visit relative to one leaf block test */
} lz_sah_params;

typedef struct lz_sah_tree {
    lz_sah_node *nodes; /* by slot, root at 0; unused slots may lie between subtrees */
    uint32_t nnodes; /* nodes in the tree: 2 * leaves - 1 (not the array's length) */
    uint32_t *idx;   /* n primitive indices in leaf order */
    uint32_t n;
} lz_sah_tree;

/*
 * threads: >= 1.  Returns 0 on out of memory or n >= 2^29.  n == 0 gives an
 * empty tree.  prims is left in an unspecified order (see lz_sah_prim).
 * The build also holds a scratch copy of prims (32 bytes a primitive).
 */
int lz_sah_build(lz_sah_tree *t, lz_sah_prim *prims, uint32_t n, int threads, const lz_sah_params *p);

/* Tests: nodes of the top phase at least n large are binned and partitioned
 * on all threads (0 restores the default). */
void lz_sah_set_parallel_min(uint32_t n);
void lz_sah_free(lz_sah_tree *t);

/* 0 -> the number of online processors (at least 1). */
int lz_sah_threads(int threads);

/* Runs fn(ctx, i) for i in [0, n) on up to `threads` threads (the caller's included). */
int lz_sah_parallel_for(int threads, uint32_t n, void (*fn)(void *ctx, uint32_t i), void *ctx);

/* 64-byte aligned memory (2 MB pages for big blocks where available); free() it. */
void *lz_sah_alloc(size_t n);

/* Rounds a double to a float not above (below) it. */
float lz_sah_round_down(double v);
float lz_sah_round_up(double v);

#endif
