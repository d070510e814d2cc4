/* SPDX-License-Identifier: MIT */
/*
 * build.h - bvh/ internal: the binned-SAH binary tree builder shared by the
 * generic object tree (bvh.c) and the triangle tree (mesh_accel.c).
 *
 * Node slots are assigned from the primitive range alone: a node over the
 * range [b, e) of the index array owns the 2(e-b)-1 slots that start at its
 * own slot, its left child over [b, m) starts one after it and its right
 * child 2(m-b) after it.  So every subtree writes to a region known before
 * it is built, the subtrees can be built by any thread in any order, and the
 * result is the same tree for every thread count (issue 4: determinism).
 */
#ifndef LZ_BVH_BUILD_H
#define LZ_BVH_BUILD_H

#include <stddef.h>
#include <stdint.h>

/* A primitive's box, in float, already rounded outward by the caller. */
typedef struct lzb_prim {
    float lo[3], hi[3];
} lzb_prim;

#define LZB_LEAF 0x80000000u

typedef struct lzb_node {
    float lo[3], hi[3];
    uint32_t a; /* inner: left child slot; leaf: first index in idx[] */
    uint32_t b; /* inner: right child slot; leaf: LZB_LEAF | count */
} lzb_node;

typedef struct lzb_params {
    uint32_t max_leaf;   /* leaves hold at most this many primitives */
    uint32_t block;      /* leaf cost counts ceil(n/block) tests (4 for SoA triangle leaves) */
    int sah_leaf;        /* 1: make a leaf when it is cheaper than the best split */
    double cost_trav;    /* SAH cost of a node visit relative to one leaf block test */
} lzb_params;

typedef struct lzb_tree {
    lzb_node *nodes; /* 2n-1 slots (sparse), root in slot 0 */
    uint32_t *idx;   /* n primitive indices in leaf order */
    uint32_t n;
} lzb_tree;

/* threads: >= 1.  Returns 0 on out of memory.  n == 0 gives an empty tree. */
int lzb_build(lzb_tree *t, const lzb_prim *prims, uint32_t n, int threads, const lzb_params *p);
void lzb_free(lzb_tree *t);

/* 0 -> the number of online processors (at least 1). */
int lzb_threads(int threads);

/* Runs fn(ctx, i) for i in [0, n) on up to `threads` threads (the caller's included). */
int lzb_parallel_for(int threads, uint32_t n, void (*fn)(void *ctx, uint32_t i), void *ctx);

/* Rounds a double to a float not above (below) it. */
float lzb_round_down(double v);
float lzb_round_up(double v);

#endif
