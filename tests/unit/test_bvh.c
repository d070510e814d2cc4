/* SPDX-License-Identifier: MIT */
/*
 * test_bvh.c - the BVHs against brute force, watertightness on a closed
 * mesh, determinism over builds and thread counts, scale invariance (no
 * world-size epsilon) and the hand-computed single-triangle cases.
 *
 * Brute force here is an independent double-precision Moller-Trumbore test;
 * rays whose brute-force hit lies within 1e-7 (barycentric) of an edge are
 * ambiguous and only required to hit something.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "bvh/bvh.h"
#include "bvh/build.h"
#include "bvh/bvh_internal.h"
#include "harness/test.h"

/* ---- helpers ---- */

static uint64_t rng_state;
static double rnd(void)
{
    rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(rng_state >> 11) * 0x1p-53;
}
static double rnd_in(double a, double b) { return a + (b - a) * rnd(); }

static lz_vec3 rnd_dir(void)
{
    for (;;) {
        lz_vec3 d = v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1));
        double l = v3_len(d);
        if (l > 0.1 && l <= 1.0)
            return v3_scale(d, 1.0 / l);
    }
}

static void mesh_alloc(lz_mesh *m, uint32_t nv, uint32_t nt)
{
    memset(m, 0, sizeof *m);
    m->nverts = nv;
    m->ntris = nt;
    m->verts = calloc(3 * (size_t)nv + 1, sizeof *m->verts);
    m->tris = calloc(3 * (size_t)nt + 1, sizeof *m->tris);
}

static void mesh_release(lz_mesh *m)
{
    lz_mesh_accel_free(m->accel);
    free(m->verts);
    free(m->tris);
}

/* n independent triangles (3n vertices) of size about `size` in [-1,1]^3. */
static void random_soup(lz_mesh *m, uint32_t n, double size)
{
    mesh_alloc(m, 3 * n, n);
    for (uint32_t t = 0; t < n; t++) {
        lz_vec3 c = v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1));
        for (int k = 0; k < 3; k++) {
            lz_vec3 p = v3_madd(c, v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1)), size);
            m->verts[9 * t + 3 * k + 0] = (float)p.x;
            m->verts[9 * t + 3 * k + 1] = (float)p.y;
            m->verts[9 * t + 3 * k + 2] = (float)p.z;
            m->tris[3 * t + k] = 3 * t + (uint32_t)k;
        }
    }
}

static lz_vec3 vert(const lz_mesh *m, uint32_t i)
{
    return v3(m->verts[3 * i], m->verts[3 * i + 1], m->verts[3 * i + 2]);
}

/* Moller-Trumbore in double; returns t or -1, with the smallest barycentric in *edge. */
static double mt(lz_vec3 a, lz_vec3 b, lz_vec3 c, const lz_ray *r, double *edge)
{
    lz_vec3 e1 = v3_sub(b, a), e2 = v3_sub(c, a);
    lz_vec3 p = v3_cross(r->d, e2);
    double det = v3_dot(e1, p);
    if (det == 0)
        return -1;
    double inv = 1.0 / det;
    lz_vec3 s = v3_sub(r->o, a);
    double u = v3_dot(s, p) * inv;
    lz_vec3 q = v3_cross(s, e1);
    double v = v3_dot(r->d, q) * inv;
    double w = 1 - u - v;
    double mn = u < v ? u : v;
    mn = mn < w ? mn : w;
    *edge = mn;
    if (mn < 0)
        return -1;
    return v3_dot(e2, q) * inv;
}

typedef struct brute {
    int hit;
    double t;
    uint32_t prim;
    int ambiguous;
} brute;

static brute brute_force(const lz_mesh *m, const lz_ray *r, double tmin, double tmax)
{
    brute b = { 0, tmax, 0, 0 };
    for (uint32_t t = 0; t < m->ntris; t++) {
        double edge;
        const uint32_t *ix = &m->tris[3 * t];
        double th = mt(vert(m, ix[0]), vert(m, ix[1]), vert(m, ix[2]), r, &edge);
        if (edge > -1e-7 && edge < 1e-7 && th > tmin * 0.999 && th < b.t * 1.001)
            b.ambiguous = 1;
        if (th > tmin && th < b.t) {
            b.hit = 1;
            b.t = th;
            b.prim = t;
        }
    }
    return b;
}

/* Compares the mesh tree with brute force on nrays random rays; returns mismatches. */
static int compare_soup(const lz_mesh *m, int nrays, double scale)
{
    int bad = 0;
    for (int i = 0; i < nrays; i++) {
        lz_ray r;
        r.o = v3(rnd_in(-2, 2) * scale, rnd_in(-2, 2) * scale, rnd_in(-2, 2) * scale);
        r.d = rnd_dir();
        double tmin = (i % 3 == 0) ? rnd_in(0, 2) * scale : 0.0;
        double tmax = (i % 5 == 0) ? rnd_in(1, 4) * scale : HUGE_VAL;
        brute b = brute_force(m, &r, tmin, tmax);
        lz_hit h;
        int hit = lz_mesh_accel_intersect(m->accel, m, &r, tmin, tmax, &h);
        int occ = lz_mesh_accel_occluded(m->accel, m, &r, tmin, tmax);
        if (occ != hit)
            bad++;
        if (b.ambiguous)
            continue;
        if (hit != b.hit)
            bad++;
        else if (hit && (fabs(h.t - b.t) > 1e-9 * (b.t + scale) || (uint32_t)h.prim != b.prim))
            bad++;
    }
    return bad;
}

/* Subdivided icosahedron on the unit sphere, vertices shared (a closed mesh). */
static void icosphere(lz_mesh *m, int levels)
{
    const double g = (1 + sqrt(5.0)) / 2;
    double *vx = malloc(sizeof(double) * 3 * 50000);
    uint32_t *tr = malloc(sizeof(uint32_t) * 3 * 100000), *tr2 = malloc(sizeof(uint32_t) * 3 * 100000);
    const double base[12][3] = { { -1, g, 0 }, { 1, g, 0 }, { -1, -g, 0 }, { 1, -g, 0 },
                                 { 0, -1, g }, { 0, 1, g }, { 0, -1, -g }, { 0, 1, -g },
                                 { g, 0, -1 }, { g, 0, 1 }, { -g, 0, -1 }, { -g, 0, 1 } };
    const uint32_t faces[20][3] = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 },
                                    { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 },
                                    { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 },
                                    { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
    uint32_t nv = 12, nt = 20;
    for (int i = 0; i < 12; i++) {
        double l = sqrt(base[i][0] * base[i][0] + base[i][1] * base[i][1] + base[i][2] * base[i][2]);
        for (int k = 0; k < 3; k++)
            vx[3 * i + k] = base[i][k] / l;
    }
    memcpy(tr, faces, sizeof faces);
    /* Midpoints: found again by a linear search over a list of (a, b, mid). */
    uint32_t (*mids)[3] = malloc(sizeof(uint32_t[3]) * 60000);
    for (int lev = 0; lev < levels; lev++) {
        uint32_t nm = 0, nt2 = 0;
        for (uint32_t t = 0; t < nt; t++) {
            uint32_t c[3];
            for (int e = 0; e < 3; e++) {
                uint32_t a = tr[3 * t + e], b = tr[3 * t + (e + 1) % 3];
                uint32_t lo = a < b ? a : b, hi = a < b ? b : a, mid = UINT32_MAX;
                for (uint32_t k = 0; k < nm; k++)
                    if (mids[k][0] == lo && mids[k][1] == hi) {
                        mid = mids[k][2];
                        break;
                    }
                if (mid == UINT32_MAX) {
                    double p[3], l = 0;
                    for (int k = 0; k < 3; k++) {
                        p[k] = (vx[3 * a + k] + vx[3 * b + k]) / 2;
                        l += p[k] * p[k];
                    }
                    l = sqrt(l);
                    for (int k = 0; k < 3; k++)
                        vx[3 * nv + k] = p[k] / l;
                    mid = nv++;
                    mids[nm][0] = lo;
                    mids[nm][1] = hi;
                    mids[nm][2] = mid;
                    nm++;
                }
                c[e] = mid;
            }
            const uint32_t a = tr[3 * t], b = tr[3 * t + 1], cc = tr[3 * t + 2];
            const uint32_t nf[4][3] = { { a, c[0], c[2] }, { b, c[1], c[0] }, { cc, c[2], c[1] },
                                        { c[0], c[1], c[2] } };
            memcpy(&tr2[3 * nt2], nf, sizeof nf);
            nt2 += 4;
        }
        memcpy(tr, tr2, sizeof(uint32_t) * 3 * nt2);
        nt = nt2;
    }
    mesh_alloc(m, nv, nt);
    for (uint32_t i = 0; i < 3 * nv; i++)
        m->verts[i] = (float)vx[i];
    memcpy(m->tris, tr, sizeof(uint32_t) * 3 * nt);
    free(mids);
    free(vx);
    free(tr);
    free(tr2);
}

/* Rays from `from` toward each vertex, each edge (midpoint and random points); misses counted. */
static int watertight_misses(const lz_mesh *m, lz_vec3 from, int outside)
{
    int misses = 0;
    for (uint32_t t = 0; t < m->ntris; t++) {
        for (int e = 0; e < 3; e++) {
            lz_vec3 a = vert(m, m->tris[3 * t + e]), b = vert(m, m->tris[3 * t + (e + 1) % 3]);
            const double fr[4] = { 0.0, 0.5, rnd(), rnd() };
            for (int k = 0; k < 4; k++) {
                lz_vec3 target = v3_madd(a, v3_sub(b, a), fr[k]);
                lz_ray r;
                r.o = outside ? v3_madd(v3_scale(target, 3.0), rnd_dir(), 0.3) : from;
                r.d = v3_norm(v3_sub(target, r.o));
                lz_hit h;
                if (!lz_mesh_accel_intersect(m->accel, m, &r, 0, HUGE_VAL, &h))
                    misses++;
                if (!lz_mesh_accel_occluded(m->accel, m, &r, 0, HUGE_VAL))
                    misses++;
            }
        }
    }
    return misses;
}

/* Runs fn with every kernel this build has: 8-wide AVX2 (on such CPUs), 4-wide SIMD, portable C. */
static void both_kernels(void (*fn)(void))
{
    lz_mesh_accel_force_portable(0);
    lz_mesh_accel_prefer_width8(1);
    fn();
    lz_mesh_accel_prefer_width8(0);
    fn();
    if (lz_mesh_accel_has_simd()) {
        lz_mesh_accel_force_portable(1);
        fn();
        lz_mesh_accel_force_portable(0);
    }
}

/* ---- tests ---- */

static void soup_case(void)
{
    rng_state = 7;
    lz_mesh m;
    random_soup(&m, 500, 0.25);
    m.accel = lz_mesh_accel_build(&m, 1);
    CHECK(m.accel != NULL);
    CHECK_EQ(compare_soup(&m, 3000, 1.0), 0);
    mesh_release(&m);
}
TEST(bvh_mesh_soup_vs_brute_force) { both_kernels(soup_case); }

static void tiny_soup_case(void)
{
    /* 1..9 triangles: a root leaf, a root with few children. */
    for (uint32_t n = 1; n < 10; n++) {
        rng_state = 100 + n;
        lz_mesh m;
        random_soup(&m, n, 0.6);
        m.accel = lz_mesh_accel_build(&m, 1);
        CHECK_EQ(compare_soup(&m, 400, 1.0), 0);
        mesh_release(&m);
    }
}
TEST(bvh_mesh_tiny_meshes) { both_kernels(tiny_soup_case); }

static void watertight_case(void)
{
    rng_state = 11;
    lz_mesh m;
    icosphere(&m, 3);
    CHECK_EQ(m.ntris, 1280);
    CHECK_EQ(m.nverts, 642);
    m.accel = lz_mesh_accel_build(&m, 1);
    CHECK_EQ(watertight_misses(&m, v3(0, 0, 0), 0), 0);
    CHECK_EQ(watertight_misses(&m, v3(0.31, -0.22, 0.13), 0), 0);
    CHECK_EQ(watertight_misses(&m, v3(0, 0, 0), 1), 0);
    /* Exactly through vertices from the centre: a vertex is shared by 5 or 6 triangles. */
    int miss = 0;
    for (uint32_t i = 0; i < m.nverts; i++) {
        lz_ray r;
        r.o = v3(0, 0, 0);
        r.d = vert(&m, i); /* not normalised: the ray passes exactly through it */
        lz_hit h;
        if (!lz_mesh_accel_intersect(m.accel, &m, &r, 0, HUGE_VAL, &h))
            miss++;
        else if (fabs(h.t - 1.0) > 1e-12)
            miss++;
    }
    CHECK_EQ(miss, 0);
    mesh_release(&m);
}
TEST(bvh_mesh_watertight_icosphere) { both_kernels(watertight_case); }

static void cube(lz_mesh *m)
{
    static const float v[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 },
                                   { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
    static const uint32_t f[12][3] = { { 0, 1, 2 }, { 0, 2, 3 }, { 4, 6, 5 }, { 4, 7, 6 },
                                       { 0, 4, 5 }, { 0, 5, 1 }, { 3, 2, 6 }, { 3, 6, 7 },
                                       { 0, 3, 7 }, { 0, 7, 4 }, { 1, 5, 6 }, { 1, 6, 2 } };
    mesh_alloc(m, 8, 12);
    memcpy(m->verts, v, sizeof v);
    memcpy(m->tris, f, sizeof f);
}

static void axis_case(void)
{
    lz_mesh m;
    cube(&m);
    m.accel = lz_mesh_accel_build(&m, 1);
    /* In the plane of the top face (y = 1), along +z: enters the front face on its top edge. */
    lz_ray r = { v3(0.5, 1, -1), v3(0, 0, 1) };
    lz_hit h;
    CHECK(lz_mesh_accel_intersect(m.accel, &m, &r, 0, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 1.0, 0);
    /* Along the cube's edge x = 0, y = 0 itself. */
    lz_ray r2 = { v3(0, 0, -2), v3(0, 0, 1) };
    CHECK(lz_mesh_accel_intersect(m.accel, &m, &r2, 0, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 2.0, 0);
    /* Through the corner (1,1,1) diagonally from outside. */
    lz_ray r3 = { v3(2, 2, 2), v3(-1, -1, -1) };
    CHECK(lz_mesh_accel_intersect(m.accel, &m, &r3, 0, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 1.0, 1e-15);
    CHECK(lz_mesh_accel_occluded(m.accel, &m, &r3, 0, HUGE_VAL));
    /* Parallel to the top face, just above it: a miss. */
    lz_ray r4 = { v3(0.5, 1.0000001, -1), v3(0, 0, 1) };
    CHECK(!lz_mesh_accel_intersect(m.accel, &m, &r4, 0, HUGE_VAL, &h));
    mesh_release(&m);
}
TEST(bvh_mesh_axis_aligned_edges) { both_kernels(axis_case); }

static void single_case(void)
{
    lz_mesh m;
    mesh_alloc(&m, 3, 1);
    const float v[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
    memcpy(m.verts, v, sizeof v);
    m.tris[0] = 0;
    m.tris[1] = 1;
    m.tris[2] = 2;
    m.accel = lz_mesh_accel_build(&m, 1);
    lz_ray r = { v3(0.25, 0.125, 2), v3(0, 0, -2) };
    lz_hit h;
    CHECK(lz_mesh_accel_intersect(m.accel, &m, &r, 0, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 1.0, 1e-15); /* non-unit direction: t in its own units */
    CHECK_NEAR(h.u, 0.25, 1e-15); /* weight of vertex 1 = x */
    CHECK_NEAR(h.v, 0.125, 1e-15); /* weight of vertex 2 = y */
    CHECK_EQ(h.prim, 0);
    /* Open interval: t == tmin or t == tmax is not a hit. */
    CHECK(!lz_mesh_accel_intersect(m.accel, &m, &r, 1.0, HUGE_VAL, &h));
    CHECK(!lz_mesh_accel_intersect(m.accel, &m, &r, 0, 1.0, &h));
    CHECK(!lz_mesh_accel_occluded(m.accel, &m, &r, 0, 1.0));
    CHECK(lz_mesh_accel_occluded(m.accel, &m, &r, 0, 1.0000001));
    /* Outside the edge x + y = 1, and a zero direction. */
    lz_ray r2 = { v3(0.6, 0.5, 1), v3(0, 0, -1) };
    CHECK(!lz_mesh_accel_intersect(m.accel, &m, &r2, 0, HUGE_VAL, &h));
    lz_ray r3 = { v3(0.1, 0.1, 1), v3(0, 0, 0) };
    CHECK(!lz_mesh_accel_intersect(m.accel, &m, &r3, 0, HUGE_VAL, &h));
    mesh_release(&m);
}
TEST(bvh_mesh_single_triangle) { both_kernels(single_case); }

TEST(bvh_mesh_empty)
{
    lz_mesh m;
    mesh_alloc(&m, 0, 0);
    m.accel = lz_mesh_accel_build(&m, 0);
    CHECK(m.accel != NULL);
    lz_ray r = { v3(0, 0, 0), v3(0, 0, 1) };
    lz_hit h;
    CHECK(!lz_mesh_accel_intersect(m.accel, &m, &r, 0, HUGE_VAL, &h));
    CHECK(!lz_mesh_accel_occluded(m.accel, &m, &r, 0, HUGE_VAL));
    mesh_release(&m);
}

static void self_hit_case(void)
{
    /* Far from the origin the float kernels see the surface a ray leaves at t ~ 1e-5;
     * the double t is ~1e-13 and the caller's tmin of 1e-6 must reject it. */
    lz_mesh m;
    mesh_alloc(&m, 3, 1);
    const float v[9] = { 1000, 0, 1000, 1003, 0, 1000, 1000, 0.5f, 1003 };
    memcpy(m.verts, v, sizeof v);
    m.tris[1] = 1;
    m.tris[2] = 2;
    m.accel = lz_mesh_accel_build(&m, 1);
    rng_state = 5;
    int bad = 0;
    for (int i = 0; i < 2000; i++) {
        /* A point on the triangle, computed in double. */
        double a = rnd_in(0.05, 0.45), b = rnd_in(0.05, 0.45);
        lz_vec3 p0 = vert(&m, 0), p1 = vert(&m, 1), p2 = vert(&m, 2);
        lz_vec3 p = v3_add(p0, v3_add(v3_scale(v3_sub(p1, p0), a), v3_scale(v3_sub(p2, p0), b)));
        lz_ray r = { p, rnd_dir() };
        lz_hit h;
        if (lz_mesh_accel_intersect(m.accel, &m, &r, 1e-6, HUGE_VAL, &h))
            bad++;
        if (lz_mesh_accel_occluded(m.accel, &m, &r, 1e-6, HUGE_VAL))
            bad++;
    }
    CHECK_EQ(bad, 0);
    mesh_release(&m);
}
TEST(bvh_mesh_no_self_hit_far_from_origin) { both_kernels(self_hit_case); }

TEST(bvh_mesh_scale_invariant)
{
    /* Scaling by powers of two is exact in float: the same hits, t scaled. */
    rng_state = 21;
    lz_mesh m;
    random_soup(&m, 300, 0.2);
    m.accel = lz_mesh_accel_build(&m, 1);
    const double scales[2] = { 0x1p-40, 0x1p40 };
    for (int s = 0; s < 2; s++) {
        lz_mesh m2;
        mesh_alloc(&m2, m.nverts, m.ntris);
        for (uint32_t i = 0; i < 3 * m.nverts; i++)
            m2.verts[i] = (float)(m.verts[i] * scales[s]);
        memcpy(m2.tris, m.tris, 3 * sizeof(uint32_t) * m.ntris);
        m2.accel = lz_mesh_accel_build(&m2, 1);
        rng_state = 99;
        int bad = 0, hits = 0;
        for (int i = 0; i < 2000; i++) {
            lz_ray r = { v3(rnd_in(-2, 2), rnd_in(-2, 2), rnd_in(-2, 2)), rnd_dir() };
            lz_ray r2 = { v3_scale(r.o, scales[s]), r.d };
            lz_hit h, h2;
            int a = lz_mesh_accel_intersect(m.accel, &m, &r, 0, HUGE_VAL, &h);
            int b = lz_mesh_accel_intersect(m2.accel, &m2, &r2, 0, HUGE_VAL, &h2);
            hits += a;
            if (a != b || (a && (h.prim != h2.prim || fabs(h2.t / scales[s] - h.t) > 1e-12 * h.t)))
                bad++;
        }
        if (!(hits > 100)) printf("hits %d\n", hits);
        CHECK(hits > 100);
        CHECK_EQ(bad, 0);
        /* And brute force agrees at that scale. */
        rng_state = 1234;
        CHECK_EQ(compare_soup(&m2, 500, scales[s]), 0);
        mesh_release(&m2);
    }
    mesh_release(&m);
}

TEST(bvh_mesh_deterministic_build)
{
    rng_state = 3;
    lz_mesh m;
    random_soup(&m, 30000, 0.02);
    lz_mesh_accel *a1 = lz_mesh_accel_build(&m, 1);
    lz_mesh_accel *a1b = lz_mesh_accel_build(&m, 1);
    lz_mesh_accel *a2 = lz_mesh_accel_build(&m, 2);
    lz_mesh_accel *a3 = lz_mesh_accel_build(&m, 3);
    /* Top nodes of 2000 or more binned and partitioned in chunks on all threads:
     * the chunked path must give the very same tree as the serial one. */
    lz_sah_set_parallel_min(2000);
    lz_mesh_accel *p2 = lz_mesh_accel_build(&m, 2);
    lz_mesh_accel *p3 = lz_mesh_accel_build(&m, 3);
    lz_sah_set_parallel_min(0);
    CHECK(a1 && a1b && a2 && a3 && p2 && p3);
    uint64_t h1 = lz_mesh_accel_hash(a1);
    CHECK(h1 == lz_mesh_accel_hash(a1b));
    CHECK(h1 == lz_mesh_accel_hash(a2));
    CHECK(h1 == lz_mesh_accel_hash(a3));
    CHECK(h1 == lz_mesh_accel_hash(p2));
    CHECK(h1 == lz_mesh_accel_hash(p3));
    lz_mesh_accel_free(p2);
    lz_mesh_accel_free(p3);
    lz_mesh_accel_prefer_width8(1);
    lz_mesh_accel *b1 = lz_mesh_accel_build(&m, 1), *b2 = lz_mesh_accel_build(&m, 2);
    lz_mesh_accel_prefer_width8(0);
    CHECK(lz_mesh_accel_hash(b1) == lz_mesh_accel_hash(b2));
    lz_mesh_accel_free(b1);
    lz_mesh_accel_free(b2);
    lz_mesh_accel_stats st;
    lz_mesh_accel_get_stats(a1, &st);
    CHECK_EQ(st.tris, 30000);
    CHECK(st.avg_fill > 2.5); /* leaves are mostly full */
    CHECK(lz_mesh_accel_bytes(a1) < 80u * 30000u);
    lz_mesh_accel_free(a1);
    lz_mesh_accel_free(a1b);
    lz_mesh_accel_free(a2);
    lz_mesh_accel_free(a3);
    mesh_release(&m);
}

TEST(bvh_mesh_kernels_agree_bit_for_bit)
{
    /* The portable and SIMD kernels do the same float operations: identical hits and t. */
    rng_state = 8;
    lz_mesh m;
    random_soup(&m, 2000, 0.1);
    lz_mesh_accel_force_width4(1);
    lz_mesh_accel *a4 = lz_mesh_accel_build(&m, 1);
    lz_mesh_accel_force_width4(0);
    lz_mesh_accel_prefer_width8(1);
    lz_mesh_accel *aw = lz_mesh_accel_build(&m, 1);
    lz_mesh_accel_prefer_width8(0);
    CHECK_EQ(lz_mesh_accel_width(a4), 4);
    int bad = 0, hits = 0;
    for (int i = 0; i < 3000; i++) {
        lz_ray r = { v3(rnd_in(-2, 2), rnd_in(-2, 2), rnd_in(-2, 2)), rnd_dir() };
        lz_hit h1, h2, h3;
        lz_mesh_accel_force_portable(1);
        int a = lz_mesh_accel_intersect(a4, &m, &r, 0, HUGE_VAL, &h1);
        int oa = lz_mesh_accel_occluded(a4, &m, &r, 0, HUGE_VAL);
        lz_mesh_accel_force_portable(0);
        int b = lz_mesh_accel_intersect(a4, &m, &r, 0, HUGE_VAL, &h2);
        int c = lz_mesh_accel_intersect(aw, &m, &r, 0, HUGE_VAL, &h3);
        hits += a;
        if (a != b || a != c || oa != a)
            bad++;
        else if (a && (h1.t != h2.t || h1.prim != h2.prim || h1.t != h3.t || h1.prim != h3.prim))
            bad++;
    }
    if (!(hits > 100))
        printf("hits %d\n", hits);
    CHECK(hits > 100);
    CHECK_EQ(bad, 0);
    lz_mesh_accel_free(a4);
    lz_mesh_accel_free(aw);
    mesh_release(&m);
}

TEST(bvh_mesh_bad_index_gives_empty_tree)
{
    lz_mesh m;
    mesh_alloc(&m, 3, 1);
    m.tris[2] = 7;
    m.accel = lz_mesh_accel_build(&m, 1);
    CHECK(m.accel != NULL);
    lz_ray r = { v3(0, 0, 1), v3(0, 0, -1) };
    lz_hit h;
    CHECK(!lz_mesh_accel_intersect(m.accel, &m, &r, 0, HUGE_VAL, &h));
    mesh_release(&m);
}

/* ---- the generic tree, over spheres ---- */

typedef struct spheres {
    lz_vec3 *c;
    double *rad;
    int calls;
    int best;
    int stop_first;
} spheres;

static double sphere_hit(lz_vec3 c, double rad, const lz_ray *r, double tmin, double tmax)
{
    lz_vec3 oc = v3_sub(r->o, c);
    double b = v3_dot(oc, r->d), cc = v3_dot(oc, oc) - rad * rad;
    double disc = b * b - cc;
    if (disc < 0)
        return -1;
    double s = sqrt(disc);
    double t = -b - s;
    if (t > tmin && t < tmax)
        return t;
    t = -b + s;
    if (t > tmin && t < tmax)
        return t;
    return -1;
}

static int sphere_leaf(void *ctx, uint32_t prim, const lz_ray *r, double tmin, double *tmax)
{
    spheres *s = ctx;
    s->calls++;
    double t = sphere_hit(s->c[prim], s->rad[prim], r, tmin, *tmax);
    if (t < 0)
        return 0;
    *tmax = t;
    s->best = (int)prim;
    return s->stop_first ? 2 : 1;
}

TEST(bvh_generic_spheres_vs_brute_force)
{
    rng_state = 17;
    const uint32_t n = 6000;
    spheres s;
    s.c = malloc(n * sizeof *s.c);
    s.rad = malloc(n * sizeof *s.rad);
    lz_bbox *boxes = malloc(n * sizeof *boxes);
    for (uint32_t i = 0; i < n; i++) {
        s.c[i] = v3(rnd_in(-10, 10), rnd_in(-10, 10), rnd_in(-10, 10));
        s.rad[i] = rnd_in(0.01, 0.3);
        lz_vec3 e = v3(s.rad[i], s.rad[i], s.rad[i]);
        boxes[i].lo = v3_sub(s.c[i], e);
        boxes[i].hi = v3_add(s.c[i], e);
    }
    lz_bvh *b = lz_bvh_build(boxes, n, 1);
    lz_bvh *b2 = lz_bvh_build(boxes, n, 2);
    CHECK(b && b2);
    CHECK(lz_bvh_hash(b) == lz_bvh_hash(b2));
    CHECK(lz_bvh_bytes(b) > 0);
    int bad = 0, hits = 0;
    long calls = 0;
    for (int i = 0; i < 2000; i++) {
        lz_ray r = { v3(rnd_in(-12, 12), rnd_in(-12, 12), rnd_in(-12, 12)), rnd_dir() };
        double bt = HUGE_VAL;
        int bi = -1;
        for (uint32_t k = 0; k < n; k++) {
            double t = sphere_hit(s.c[k], s.rad[k], &r, 0, bt);
            if (t >= 0) {
                bt = t;
                bi = (int)k;
            }
        }
        s.calls = 0;
        s.best = -1;
        s.stop_first = 0;
        int hit = lz_bvh_traverse(b, &r, 0, HUGE_VAL, sphere_leaf, &s);
        calls += s.calls;
        if (hit != (bi >= 0) || s.best != bi)
            bad++;
        hits += hit;
        s.stop_first = 1;
        if (lz_bvh_traverse(b, &r, 0, HUGE_VAL, sphere_leaf, &s) != hit)
            bad++;
    }
    CHECK_EQ(bad, 0);
    CHECK(hits > 100);
    CHECK(calls < 2000L * 200); /* the tree culls: far fewer callbacks than 6000 a ray */
    lz_bvh_free(b);
    lz_bvh_free(b2);
    free(boxes);
    free(s.c);
    free(s.rad);
}

TEST(bvh_generic_empty_and_flat_boxes)
{
    lz_bvh *b = lz_bvh_build(NULL, 0, 1);
    CHECK(b != NULL);
    lz_ray r = { v3(0, 0, -5), v3(0, 0, 1) };
    spheres s;
    memset(&s, 0, sizeof s);
    CHECK(!lz_bvh_traverse(b, &r, 0, HUGE_VAL, sphere_leaf, &s));
    lz_bvh_free(b);
    /* Zero-thickness boxes (a flat object) must still be entered by a ray that crosses them. */
    lz_bbox box[2];
    box[0].lo = v3(-1, -1, 0);
    box[0].hi = v3(1, 1, 0);
    box[1].lo = v3(5, 5, 5);
    box[1].hi = v3(6, 6, 6);
    lz_vec3 c[2] = { { 0, 0, 0 }, { 5.5, 5.5, 5.5 } };
    double rad[2] = { 0.5, 0.5 };
    s.c = c;
    s.rad = rad;
    b = lz_bvh_build(box, 2, 1);
    CHECK(lz_bvh_traverse(b, &r, 0, HUGE_VAL, sphere_leaf, &s));
    CHECK_EQ(s.best, 0);
    lz_bvh_free(b);
}

/* ---- the scene's top level (scene/accel.c) against a plain loop over the objects ---- */

#include "geom/geom.h"
#include "scene/accel.h"

TEST(bvh_scene_accel_vs_loop)
{
    rng_state = 31;
    lz_scene *s = lz_scene_new();
    CHECK(s != NULL);
    lz_object o;
    for (int i = 0; i < 3000; i++) {
        memset(&o, 0, sizeof o);
        o.shape = LZ_SHAPE_SPHERE;
        o.u.sphere.centre = v3(rnd_in(-10, 10), rnd_in(-10, 10), rnd_in(-10, 10));
        o.u.sphere.radius = rnd_in(0.05, 0.4);
        o.flags = (i % 7 == 0) ? LZ_OBJ_NO_SHADOW : 0;
        CHECK(lz_scene_add_object(s, &o) >= 0);
        if (i % 500 == 0)
            CHECK(lz_scene_add_object(s, &o) >= 0); /* an exact twin: ties go to the lower id */
    }
    memset(&o, 0, sizeof o);
    o.shape = LZ_SHAPE_PLANE; /* unbounded: kept beside the tree */
    o.u.plane.normal = v3(0, 1, 0);
    o.u.plane.d = -9.0;
    CHECK(lz_scene_add_object(s, &o) >= 0);
    CHECK(lz_scene_commit(s, 2));
    int bad = 0, hits = 0;
    for (int i = 0; i < 3000; i++) {
        lz_ray r;
        if (i < 6) {
            /* Straight at a twin's centre: both are hit at the same t. */
            r.o = v3(0, 0, -40);
            /* Sphere 500k has id 501k (k twins before it); its twin follows it. */
            r.d = v3_norm(v3_sub(s->objects[(size_t)i * 501]->u.sphere.centre, r.o));
        } else {
            r.o = v3(rnd_in(-12, 12), rnd_in(-12, 12), rnd_in(-12, 12));
            r.d = rnd_dir();
        }
        double tmin = 1e-4, tmax = (i % 4 == 0) ? rnd_in(1, 20) : HUGE_VAL;
        /* Brute force: first object in order wins ties, as the placeholder loop did. */
        lz_hit best;
        memset(&best, 0, sizeof best);
        int found = 0;
        double bt = tmax;
        int occl = 0;
        for (size_t k = 0; k < s->nobjects; k++) {
            lz_hit h;
            if (lz_geom_intersect(s->objects[k], &r, tmin, bt, &h)) {
                best = h;
                best.obj = s->objects[k];
                bt = h.t;
                found = 1;
            }
            if (!(s->objects[k]->flags & LZ_OBJ_NO_SHADOW) && lz_geom_intersect(s->objects[k], &r, tmin, tmax, &h))
                occl = 1;
        }
        lz_hit h;
        int f = lz_scene_closest(s, &r, tmin, tmax, 0, &h);
        hits += f;
        if (f != found || (f && (h.t != best.t || h.obj != best.obj)))
            bad++;
        if (lz_scene_occluded(s, &r, tmin, tmax, LZ_OBJ_NO_SHADOW, 0) != occl)
            bad++;
    }
    CHECK(hits > 1000);
    CHECK_EQ(bad, 0);
    lz_scene_free(s);
}
