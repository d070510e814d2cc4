/* SPDX-License-Identifier: MIT */
/*
 * bench.c - `make bench`: luz's mesh BVH on real meshes, side by side with
 * Embree 3 when it was found at build time (LZ_BENCH_EMBREE).
 *
 * For each mesh of ../shared/models (skipped with a message when missing):
 * load it with luz's PLY reader (timed), regenerate the two ray sets of
 * ../shared/bench/RAYS.md exactly (1024x768 primary rays, 2^20 incoherent
 * rays), build luz's tree and Embree's medium-quality BVH on 1 and 2
 * threads, trace every set one ray at a time (closest hit, and any hit for
 * the incoherent set) and check hits and sum of t against RAYS.md's table
 * (within 2 hits per million and 1e-5 relative).  Timing follows RAYS.md:
 * pthreads taking 4096-ray chunks from an atomic counter, FTZ/DAZ on, time
 * from thread creation to join, 1 warm-up and the median of 5 runs.
 *
 * luz and Embree runs, at 1 and 2 threads, alternate, so all see the same load on a shared
 * machine; besides RAYS.md's wall-clock Mrays/s the table gives Mrays per
 * CPU-second of the tracing threads, and builds are also timed in CPU time,
 * which other jobs on the machine disturb less.  Memory is everything luz
 * holds for the mesh (its arrays) and the tree, over the triangle count;
 * Embree's is what its memory monitor reports plus the 12 bytes a vertex and
 * a triangle of the arrays it shares.
 *
 * Embree is only ever linked into this program, never into luz.
 *
 * Usage: bench [--models DIR] [--runs N] [--mesh NAME]... [--width8]
 *   --width8  luz's 8-wide AVX2 nodes (opt-in) instead of the default 4-wide
 */
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "base/diag.h"
#include "bvh/bvh.h"
#include "bvh/bvh_internal.h"
#include "meshio/meshio.h"

#ifdef LZ_BENCH_EMBREE
#include <embree3/rtcore.h>
#endif

#define NPRIMARY (1024 * 768)
#define NINCOH (1 << 20)
#define CHUNK 4096
#define LZ_PI 3.14159265358979323846

typedef struct bray {
    float o[3], d[3];
} bray;

typedef struct refrow {
    const char *mesh;
    long hits[2];
    double sum_t[2];
} refrow;

/* RAYS.md, "Checksums": primary, incoherent (occluded hits = incoherent hits). */
static const refrow refs[] = {
    { "bun_zipper", { 164375, 644876 }, { 51646.877882, 96614.557578 } },
    { "dragon_vrip_res2", { 196725, 658473 }, { 62116.969453, 113947.950634 } },
    { "san-miguel-architecture", { 142893, 481304 }, { 23313190.047264, 41517950.591913 } },
};

static double proc_cpu(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* ---- the ray sets of RAYS.md ---- */

typedef struct dv {
    double x, y, z;
} dv;
static dv dvs(double x, double y, double z) { dv r = { x, y, z }; return r; }
static dv dsub(dv a, dv b) { return dvs(a.x - b.x, a.y - b.y, a.z - b.z); }
static dv dadd(dv a, dv b) { return dvs(a.x + b.x, a.y + b.y, a.z + b.z); }
static dv dscale(dv a, double s) { return dvs(a.x * s, a.y * s, a.z * s); }
static double ddot(dv a, dv b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static dv dcross(dv a, dv b) { return dvs(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
static dv dnorm(dv a) { return dscale(a, 1.0 / sqrt(ddot(a, a))); }

static void store(bray *r, dv o, dv d)
{
    r->o[0] = (float)o.x;
    r->o[1] = (float)o.y;
    r->o[2] = (float)o.z;
    r->d[0] = (float)d.x;
    r->d[1] = (float)d.y;
    r->d[2] = (float)d.z;
}

static void gen_primary(bray *rays, const float bmin[3], const float bmax[3], dv *eye_out)
{
    dv lo = dvs(bmin[0], bmin[1], bmin[2]), hi = dvs(bmax[0], bmax[1], bmax[2]);
    dv c = dscale(dadd(lo, hi), 0.5);
    dv d0 = dnorm(dvs(0.4, 0.5, 1.0));
    dv fwd = dscale(d0, -1);
    dv right = dnorm(dcross(fwd, dvs(0, 1, 0)));
    dv up = dcross(right, fwd);
    double t = tan(20.0 * LZ_PI / 180.0), aspect = 4.0 / 3.0;
    double D = -HUGE_VAL;
    for (int k = 0; k < 8; k++) {
        dv corner = dvs(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
        dv q = dsub(corner, c);
        double a = fabs(ddot(q, right)) / (t * aspect) - ddot(q, fwd);
        double b = fabs(ddot(q, up)) / t - ddot(q, fwd);
        double m = a > b ? a : b;
        if (m > D)
            D = m;
    }
    dv eye = dadd(c, dscale(d0, D));
    *eye_out = eye;
    for (int j = 0; j < 768; j++)
        for (int i = 0; i < 1024; i++) {
            double sx = (2.0 * (i + 0.5) / 1024 - 1) * t * aspect;
            double sy = (1 - 2.0 * (j + 0.5) / 768) * t;
            dv d = dnorm(dadd(fwd, dadd(dscale(right, sx), dscale(up, sy))));
            store(&rays[j * 1024 + i], eye, d);
        }
}

static uint64_t sm_state;
static uint64_t sm_next(void)
{
    sm_state += 0x9E3779B97F4A7C15ull;
    uint64_t z = sm_state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
static double sm_u(void) { return (double)(sm_next() >> 11) * 0x1p-53; }

static void gen_incoherent(bray *rays, const float bmin[3], const float bmax[3])
{
    dv lo = dvs(bmin[0], bmin[1], bmin[2]), hi = dvs(bmax[0], bmax[1], bmax[2]);
    dv c = dscale(dadd(lo, hi), 0.5);
    double h = 0.5 * sqrt(ddot(dsub(hi, lo), dsub(hi, lo)));
    sm_state = 1;
    for (int i = 0; i < NINCOH; i++) {
        double u1 = sm_u(), u2 = sm_u(), u3 = sm_u(), u4 = sm_u(), u5 = sm_u();
        double R = 1.5 * h, z = 1 - 2 * u1, phi = 2 * LZ_PI * u2;
        double r = sqrt(fmax(0.0, 1 - z * z));
        dv o = dadd(c, dscale(dvs(r * cos(phi), r * sin(phi), z), R));
        dv target = dvs(lo.x + u3 * (hi.x - lo.x), lo.y + u4 * (hi.y - lo.y), lo.z + u5 * (hi.z - lo.z));
        dv d = dnorm(dsub(target, o));
        store(&rays[i], o, d);
    }
}

/* ---- tracing harness ---- */

enum { T_LUZ, T_EMBREE };
enum { Q_CLOSEST, Q_ANY };

typedef struct job {
    int tracer, query, coherent;
    const bray *rays;
    int nrays;
    const lz_mesh *mesh;
    const lz_mesh_accel *accel;
#ifdef LZ_BENCH_EMBREE
    RTCScene escene;
#endif
    long *chunk_hits;
    double *chunk_sum;
    int next;
    double cpu; /* CPU seconds of all tracing threads in the last run */
} job;

static double thread_cpu(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static void trace_chunk(job *J, int c)
{
    int i0 = c * CHUNK, i1 = i0 + CHUNK;
    if (i1 > J->nrays)
        i1 = J->nrays;
    long hits = 0;
    double sum = 0;
    if (J->tracer == T_LUZ) {
        for (int i = i0; i < i1; i++) {
            const bray *b = &J->rays[i];
            lz_ray r;
            r.o = v3(b->o[0], b->o[1], b->o[2]);
            r.d = v3(b->d[0], b->d[1], b->d[2]);
            if (J->query == Q_CLOSEST) {
                lz_hit h;
                if (lz_mesh_accel_intersect(J->accel, J->mesh, &r, 0.0, HUGE_VAL, &h)) {
                    hits++;
                    sum += h.t;
                }
            } else {
                hits += lz_mesh_accel_occluded(J->accel, J->mesh, &r, 0.0, HUGE_VAL);
            }
        }
    }
#ifdef LZ_BENCH_EMBREE
    else {
        struct RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        if (J->coherent)
            ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        for (int i = i0; i < i1; i++) {
            const bray *b = &J->rays[i];
            if (J->query == Q_CLOSEST) {
                struct RTCRayHit rh;
                rh.ray.org_x = b->o[0];
                rh.ray.org_y = b->o[1];
                rh.ray.org_z = b->o[2];
                rh.ray.dir_x = b->d[0];
                rh.ray.dir_y = b->d[1];
                rh.ray.dir_z = b->d[2];
                rh.ray.tnear = 0.0f;
                rh.ray.tfar = INFINITY;
                rh.ray.mask = 0xFFFFFFFFu;
                rh.ray.time = 0.0f;
                rh.ray.flags = 0;
                rh.ray.id = 0;
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(J->escene, &ctx, &rh);
                if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
                    hits++;
                    sum += rh.ray.tfar;
                }
            } else {
                struct RTCRay ry;
                ry.org_x = b->o[0];
                ry.org_y = b->o[1];
                ry.org_z = b->o[2];
                ry.dir_x = b->d[0];
                ry.dir_y = b->d[1];
                ry.dir_z = b->d[2];
                ry.tnear = 0.0f;
                ry.tfar = INFINITY;
                ry.mask = 0xFFFFFFFFu;
                ry.time = 0.0f;
                ry.flags = 0;
                ry.id = 0;
                rtcOccluded1(J->escene, &ctx, &ry);
                hits += ry.tfar < 0.0f; /* -inf when occluded */
            }
        }
    }
#endif
    J->chunk_hits[c] = hits;
    J->chunk_sum[c] = sum;
}

static void *worker(void *arg)
{
    job *J = arg;
#if defined(__SSE2__)
    _mm_setcsr(_mm_getcsr() | 0x8040); /* FTZ and DAZ, as RAYS.md */
#endif
    int nchunks = (J->nrays + CHUNK - 1) / CHUNK;
    double c0 = thread_cpu();
    for (;;) {
        int c = __atomic_fetch_add(&J->next, 1, __ATOMIC_RELAXED);
        if (c >= nchunks)
            break;
        trace_chunk(J, c);
    }
    double dc = thread_cpu() - c0;
    /* Doubles have no atomic add in C99: a CAS loop on the bits. */
    uint64_t old, nw;
    do {
        old = __atomic_load_n((uint64_t *)&J->cpu, __ATOMIC_RELAXED);
        double v;
        memcpy(&v, &old, sizeof v);
        v += dc;
        memcpy(&nw, &v, sizeof nw);
    } while (!__atomic_compare_exchange_n((uint64_t *)&J->cpu, &old, nw, 0, __ATOMIC_RELAXED, __ATOMIC_RELAXED));
    return NULL;
}

/* One timed run; returns seconds, fills the checksums. */
static double run_once(job *J, int threads, long *hits, double *sum)
{
    pthread_t tid[16];
    J->next = 0;
    J->cpu = 0;
    double t0 = now();
    for (int i = 0; i < threads; i++)
        pthread_create(&tid[i], NULL, worker, J);
    for (int i = 0; i < threads; i++)
        pthread_join(tid[i], NULL);
    double t1 = now();
    int nchunks = (J->nrays + CHUNK - 1) / CHUNK;
    *hits = 0;
    *sum = 0;
    for (int c = 0; c < nchunks; c++) {
        *hits += J->chunk_hits[c];
        *sum += J->chunk_sum[c];
    }
    return t1 - t0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static int g_runs = 5;

/* ---- Embree ---- */

#ifdef LZ_BENCH_EMBREE
static long long embree_bytes;
static bool mem_monitor(void *ptr, ssize_t bytes, bool post)
{
    (void)ptr;
    (void)post;
    __atomic_fetch_add(&embree_bytes, (long long)bytes, __ATOMIC_RELAXED);
    return true;
}

typedef struct ebvh {
    RTCDevice dev;
    RTCScene scene;
    float *vbuf;
    double build_s, build_cpu;
    long long bytes;
} ebvh;

static int embree_build(ebvh *E, const lz_mesh *m, int threads)
{
    char cfg[64];
    snprintf(cfg, sizeof cfg, "threads=%d", threads);
    E->dev = rtcNewDevice(cfg);
    if (!E->dev)
        return 0;
    rtcSetDeviceMemoryMonitorFunction(E->dev, mem_monitor, NULL);
    /* Embree reads vertex buffers with 16-byte loads: one float of padding. */
    E->vbuf = malloc(((size_t)m->nverts * 3 + 4) * sizeof(float));
    memcpy(E->vbuf, m->verts, (size_t)m->nverts * 3 * sizeof(float));
    long long before = __atomic_load_n(&embree_bytes, __ATOMIC_RELAXED);
    double t0 = now(), c0 = proc_cpu();
    E->scene = rtcNewScene(E->dev);
    rtcSetSceneBuildQuality(E->scene, RTC_BUILD_QUALITY_MEDIUM);
    RTCGeometry g = rtcNewGeometry(E->dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, E->vbuf, 0,
                               3 * sizeof(float), m->nverts);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m->tris, 0,
                               3 * sizeof(uint32_t), m->ntris);
    rtcCommitGeometry(g);
    rtcAttachGeometry(E->scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(E->scene);
    E->build_s = now() - t0;
    E->build_cpu = proc_cpu() - c0;
    E->bytes = __atomic_load_n(&embree_bytes, __ATOMIC_RELAXED) - before;
    return 1;
}

static void embree_free(ebvh *E)
{
    rtcReleaseScene(E->scene);
    rtcReleaseDevice(E->dev);
    free(E->vbuf);
}
#endif

/* ---- per mesh ---- */

static int check_ref(const char *mesh, int set, long hits, double sum, int nrays, char *out, size_t n)
{
    for (size_t i = 0; i < sizeof refs / sizeof refs[0]; i++) {
        if (strcmp(refs[i].mesh, mesh) != 0)
            continue;
        long dh = hits - refs[i].hits[set];
        double tol_h = 2e-6 * nrays;
        int ok = fabs((double)dh) <= tol_h;
        if (sum >= 0) {
            double rel = fabs(sum - refs[i].sum_t[set]) / refs[i].sum_t[set];
            ok = ok && rel <= 1e-5;
            snprintf(out, n, "%s (hits %+ld, sum_t %.1e rel)", ok ? "OK" : "MISMATCH", dh, rel);
        } else {
            snprintf(out, n, "%s (hits %+ld)", ok ? "OK" : "MISMATCH", dh);
        }
        return ok;
    }
    snprintf(out, n, "(no reference)");
    return 1;
}

static int bench_mesh(const char *dir, const char *name, int rotate_z_up)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.ply", dir, name);
    FILE *f = fopen(path, "rb");
    if (!f) {
        printf("== %s: %s not found, skipped\n\n", name, path);
        return 1;
    }
    fclose(f);
    lz_mesh m;
    memset(&m, 0, sizeof m);
    lz_diag_list diag;
    lz_diag_init(&diag);
    double tl0 = now();
    int ok = lz_mesh_load(path, &m, &diag);
    double load_s = now() - tl0;
    for (size_t i = 0; i < diag.count; i++) {
        char buf[1200];
        lz_diag_format(&diag.items[i], buf, sizeof buf);
        printf("%s\n", buf);
    }
    lz_diag_free(&diag);
    if (!ok)
        return 0;
    if (rotate_z_up) {
        /* RAYS.md: San Miguel is z-up, (x,y,z) -> (x,z,-y) before the box. */
        for (uint32_t i = 0; i < m.nverts; i++) {
            float y = m.verts[3 * i + 1], z = m.verts[3 * i + 2];
            m.verts[3 * i + 1] = z;
            m.verts[3 * i + 2] = -y;
        }
    }
    float bmin[3] = { HUGE_VALF, HUGE_VALF, HUGE_VALF }, bmax[3] = { -HUGE_VALF, -HUGE_VALF, -HUGE_VALF };
    for (uint32_t i = 0; i < m.nverts; i++)
        for (int k = 0; k < 3; k++) {
            float v = m.verts[3 * i + k];
            if (v < bmin[k]) bmin[k] = v;
            if (v > bmax[k]) bmax[k] = v;
        }
    printf("== %s: %u vertices, %u triangles, PLY load %.3f s (%s)\n", name, m.nverts, m.ntris, load_s,
           path);

    bray *prim = malloc(NPRIMARY * sizeof *prim), *inc = malloc(NINCOH * sizeof *inc);
    dv eye;
    gen_primary(prim, bmin, bmax, &eye);
    gen_incoherent(inc, bmin, bmax);
    if (strcmp(name, "bun_zipper") == 0)
        printf("   ray check: eye (float) (%.9g, %.9g, %.9g) pixel 0 dir (%.9g, %.9g, %.9g); incoherent 0 o (%.9g, %.9g, %.9g) d (%.9g, %.9g, %.9g)\n",
               prim[0].o[0], prim[0].o[1], prim[0].o[2], prim[0].d[0], prim[0].d[1], prim[0].d[2], inc[0].o[0], inc[0].o[1],
               inc[0].o[2], inc[0].d[0], inc[0].d[1], inc[0].d[2]);

    /*
     * Builds at 1 and 2 threads: one warm-up each, then g_runs rounds in which
     * a luz build and an Embree build alternate, so both see the same load
     * on a shared machine; medians of each.
     */
    double lbuild[3] = { 0, 0, 0 }, ebuild[3] = { 0, 0, 0 }, lbuild_cpu[3] = { 0, 0, 0 },
           ebuild_cpu[3] = { 0, 0, 0 };
    lz_mesh_accel *acc = NULL;
#ifdef LZ_BENCH_EMBREE
    ebvh E[3];
#endif
    for (int th = 1; th <= 2; th++) {
        double bt[64], bc[64], et[64], ec[64];
        const int nr = g_runs < 64 ? g_runs : 64;
        for (int r = 0; r <= nr; r++) {
            double t0 = now(), c0 = proc_cpu();
            lz_mesh_accel *a = lz_mesh_accel_build(&m, th);
            double dt = now() - t0, dc = proc_cpu() - c0;
            if (r > 0) {
                bt[r - 1] = dt;
                bc[r - 1] = dc;
            }
            if (acc && lz_mesh_accel_hash(a) != lz_mesh_accel_hash(acc))
                printf("   WARNING: the tree differs between builds\n");
            if (!acc)
                acc = a;
            else
                lz_mesh_accel_free(a);
#ifdef LZ_BENCH_EMBREE
            ebvh e;
            embree_build(&e, &m, th);
            if (r > 0) {
                et[r - 1] = e.build_s;
                ec[r - 1] = e.build_cpu;
            }
            if (r < nr)
                embree_free(&e);
            else
                E[th] = e;
#else
            (void)et;
            (void)ec;
#endif
        }
        lbuild[th] = median(bt, nr);
        lbuild_cpu[th] = median(bc, nr);
#ifdef LZ_BENCH_EMBREE
        ebuild[th] = median(et, nr);
        ebuild_cpu[th] = median(ec, nr);
#endif
    }
    size_t mesh_bytes = lz_mesh_arrays_bytes(&m), tree_bytes = lz_mesh_accel_bytes(acc);
    lz_mesh_accel_stats st;
    lz_mesh_accel_get_stats(acc, &st);
    printf("   luz tree: %u nodes, %u leaves (%.2f tris/leaf), depth %d, hash %016llx; %s kernels\n", st.nodes,
           st.leaves, st.avg_fill, st.depth, (unsigned long long)lz_mesh_accel_hash(acc),
           lz_mesh_accel_width(acc) == 8 ? "8-wide AVX2 nodes, SSE leaves" : lz_mesh_accel_has_simd() ? "4-wide SSE2" : "4-wide portable C");

#ifdef LZ_BENCH_EMBREE
    double ebpt = (double)E[1].bytes / m.ntris;
#endif
    (void)ebuild;
    (void)ebuild_cpu;

    int nch = (NINCOH + CHUNK - 1) / CHUNK;
    long *ch_hits = malloc(nch * sizeof *ch_hits);
    double *ch_sum = malloc(nch * sizeof *ch_sum);
    const char *setname[3] = { "primary", "incoherent", "occluded" };
    int all_ok = 1;
    printf("   %-11s %-8s %9s %16s  %-34s %8s %8s %6s", "set", "tracer", "hits", "sum_t", "check", "1T Mr/s",
           "2T Mr/s", "2T/1T");
#ifdef LZ_BENCH_EMBREE
    printf("  %10s %10s", "luz/E 1T", "luz/E 2T");
#endif
    printf("   %8s %8s", "1T Mr/cpu-s", "luz/E");
    printf("\n");
#ifdef LZ_BENCH_EMBREE
    const int ntr = 2;
#else
    const int ntr = 1;
#endif
    for (int s = 0; s < 3; s++) {
        double mr[2][3], mc[2][3];
        long hits[2][3];
        double sums[2][3];
        /*
         * luz and Embree, 1 and 2 threads, all alternate run by run, so every figure
         * and both ratios (luz/Embree, 2T/1T) see the same machine load.
         */
        job J[2][3];
        double times[2][3][64], cpus[2][3][64];
        for (int th = 1; th <= 2; th++)
            for (int tr = 0; tr < ntr; tr++) {
                job *jb = &J[tr][th];
                memset(jb, 0, sizeof *jb);
                jb->tracer = tr;
                jb->query = s == 2 ? Q_ANY : Q_CLOSEST;
                jb->coherent = s == 0;
                jb->rays = s == 0 ? prim : inc;
                jb->nrays = s == 0 ? NPRIMARY : NINCOH;
                jb->mesh = &m;
                jb->accel = acc;
#ifdef LZ_BENCH_EMBREE
                jb->escene = E[th].scene;
#endif
                jb->chunk_hits = ch_hits;
                jb->chunk_sum = ch_sum;
                run_once(jb, th, &hits[tr][th], &sums[tr][th]); /* warm-up */
            }
        for (int r = 0; r < g_runs; r++)
            for (int th = 1; th <= 2; th++)
                for (int tr = 0; tr < ntr; tr++) {
                    long h;
                    double sm;
                    times[tr][th][r] = run_once(&J[tr][th], th, &h, &sm);
                    cpus[tr][th][r] = J[tr][th].cpu;
                    if (h != hits[tr][th] || sm != sums[tr][th])
                        printf("   WARNING: checksums changed between runs\n");
                }
        for (int th = 1; th <= 2; th++)
            for (int tr = 0; tr < ntr; tr++) {
                mr[tr][th] = J[tr][th].nrays / median(times[tr][th], g_runs) / 1e6;
                mc[tr][th] = J[tr][th].nrays / median(cpus[tr][th], g_runs) / 1e6 * th;
            }
        for (int tr = 0; tr < ntr; tr++) {
            int nr = s == 0 ? NPRIMARY : NINCOH;
            char chk[96];
            int ok = check_ref(name, s == 0 ? 0 : 1, hits[tr][1], s == 2 ? -1.0 : sums[tr][1], nr, chk, sizeof chk);
            if (hits[tr][1] != hits[tr][2] || sums[tr][1] != sums[tr][2]) {
                ok = 0;
                snprintf(chk, sizeof chk, "MISMATCH between 1 and 2 threads");
            }
            if (tr == T_LUZ)
                all_ok &= ok;
            printf("   %-11s %-8s %9ld %16.6f  %-34s", setname[s], tr == T_LUZ ? "luz" : "embree", hits[tr][1],
                   s == 2 ? 0.0 : sums[tr][1], chk);
            printf(" %8.2f %8.2f %6.2f", mr[tr][1], mr[tr][2], mr[tr][2] / mr[tr][1]);
            if (tr == 1)
                printf("  %10.2f %10.2f", mr[0][1] / mr[1][1], mr[0][2] / mr[1][2]);
            else if (ntr == 2)
                printf("  %21s", "");
            printf("   %8.2f", mc[tr][1]);
            if (tr == 1)
                printf(" %8.2f", mc[0][1] / mc[1][1]);
            printf("\n");
        }
        fflush(stdout);
    }
    printf("   build luz: %.3f s (1T) %.3f s (2T)", lbuild[1], lbuild[2]);
#ifdef LZ_BENCH_EMBREE
    printf("   embree medium: %.3f s (1T) %.3f s (2T)   luz/E: %.2f (1T) %.2f (2T)", ebuild[1], ebuild[2],
           lbuild[1] / ebuild[1], lbuild[2] / ebuild[2]);
#endif
    printf("\n   build CPU time (all threads) luz: %.3f s (1T) %.3f s (2T)", lbuild_cpu[1], lbuild_cpu[2]);
#ifdef LZ_BENCH_EMBREE
    printf("   embree: %.3f s (1T) %.3f s (2T)   luz/E: %.2f (1T)", ebuild_cpu[1], ebuild_cpu[2],
           lbuild_cpu[1] / ebuild_cpu[1]);
#endif
    printf("\n   load + build (2T): %.3f s\n", load_s + lbuild[2]);
    printf("   memory luz: %.1f B/tri total (mesh arrays %.1f + tree %.1f)", (double)(mesh_bytes + tree_bytes) / m.ntris,
           (double)mesh_bytes / m.ntris, (double)tree_bytes / m.ntris);
#ifdef LZ_BENCH_EMBREE
    double shared = (12.0 * m.nverts + 12.0 * m.ntris) / m.ntris;
    printf("   embree: %.1f B/tri own + %.1f shared = %.1f total   luz/E: %.2f", ebpt, shared, ebpt + shared,
           (double)(mesh_bytes + tree_bytes) / m.ntris / (ebpt + shared));
    for (int th = 1; th <= 2; th++)
        embree_free(&E[th]);
#endif
    printf("\n\n");
    fflush(stdout);
    free(ch_hits);
    free(ch_sum);
    free(prim);
    free(inc);
    lz_mesh_accel_free(acc);
    lz_mesh_arrays_free(&m);
    return all_ok;
}

int main(int argc, char **argv)
{
    const char *dir = "../shared/models";
    const char *only[8];
    int nonly = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--models") == 0 && i + 1 < argc)
            dir = argv[++i];
        else if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
            g_runs = atoi(argv[++i]);
        else if (strcmp(argv[i], "--mesh") == 0 && i + 1 < argc && nonly < 8)
            only[nonly++] = argv[++i];
        else if (strcmp(argv[i], "--width8") == 0)
            lz_mesh_accel_prefer_width8(1); /* 8-wide AVX2 nodes where the CPU has AVX2 */
        else {
            fprintf(stderr, "usage: %s [--models DIR] [--runs N] [--mesh NAME]... [--width8]\n", argv[0]);
            return 2;
        }
    }
    if (g_runs < 1 || g_runs > 64) {
        fprintf(stderr, "%s: --runs takes 1 to 64\n", argv[0]);
        return 2;
    }
    if (g_runs < 1 || g_runs > 64)
        g_runs = 5;
    printf("luz BVH benchmark (bench/RAYS.md): one ray at a time, medians of %d runs after a warm-up.\n", g_runs);
#ifdef LZ_BENCH_EMBREE
    printf("Embree 3 found at build time: medium-quality BVH on the same mesh, same rays, same run.\n");
#else
    printf("Embree not found at build time: luz figures only.\n");
#endif
    printf("Note: the machine's cores are shared with other jobs: absolute figures are noisy,\n"
           "compare the ratios measured in the same run.  Mr/s is wall time as RAYS.md; Mr/cpu-s\n"
           "divides by the tracing threads' CPU time instead (less sensitive to other jobs).\n\n");
    const char *meshes[3] = { "bun_zipper", "dragon_vrip_res2", "san-miguel-architecture" };
    int ok = 1;
    for (int i = 0; i < 3; i++) {
        int take = nonly == 0;
        for (int k = 0; k < nonly; k++)
            take |= strcmp(only[k], meshes[i]) == 0;
        if (take)
            ok &= bench_mesh(dir, meshes[i], i == 2);
    }
    printf(ok ? "All checksums match RAYS.md.\n" : "SOME CHECKSUMS DO NOT MATCH RAYS.md.\n");
    return ok ? 0 : 1;
}
