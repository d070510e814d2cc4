/* SPDX-License-Identifier: MIT */
/*
 * bvh_internal.h - bvh/ internals that the unit tests and the benchmark use:
 * tree hashes (determinism checks), the kernel switch (portable C vs SIMD)
 * and tree statistics.  Not part of the contract in bvh.h.
 */
#ifndef LZ_BVH_INTERNAL_H
#define LZ_BVH_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "bvh/bvh.h"

/* FNV-1a over bytes, continuing from h. */
static inline uint64_t lz_sah_fnv(uint64_t h, const void *p, size_t n)
{
    const unsigned char *c = p;
    for (size_t i = 0; i < n; i++) {
        h ^= c[i];
        h *= 1099511628211ull;
    }
    return h;
}

uint64_t lz_bvh_hash(const lz_bvh *b);
uint64_t lz_mesh_accel_hash(const lz_mesh_accel *a);

/*
 * 1 when this build has the SIMD kernels (SSE2 on x86-64 unless LZ_NO_SIMD
 * is defined); lz_mesh_accel_force_portable(1) then switches to the portable
 * C kernels, which give bit-identical results (tests compare them).
 */
int lz_mesh_accel_has_simd(void);
void lz_mesh_accel_force_portable(int on);
/*
 * Node width of the trees built from now on: 4 (the default) or, after
 * prefer_width8(1) on a CPU with AVX2, 8.  force_width4 and force_portable
 * override it.  lz_mesh_accel_width: the width of a tree, 4 or 8.
 */
void lz_mesh_accel_force_width4(int on);
void lz_mesh_accel_prefer_width8(int on);
int lz_mesh_accel_width(const lz_mesh_accel *a);

typedef struct lz_mesh_accel_stats {
    uint32_t nodes, leaves, tris;
    double avg_fill; /* triangles per leaf */
    int depth;
} lz_mesh_accel_stats;
void lz_mesh_accel_get_stats(const lz_mesh_accel *a, lz_mesh_accel_stats *st);

#endif
