/* SPDX-License-Identifier: MIT */
/*
 * meshio.c - what the OBJ and PLY readers share: reading the file, decimal
 * numbers, growable arrays and moving the result into an lz_mesh.
 *
 * Numbers: the common short forms (at most 15 significant digits, a decimal
 * exponent within +-22) are converted exactly by one multiplication or
 * division of two exactly representable doubles (Clinger's fast path), so
 * the result is the correctly rounded double; longer forms go to strtod.
 */
/* madvise and MADV_HUGEPAGE are outside POSIX: ask glibc for them in this file only. */
#if defined(__linux__) && !defined(_DEFAULT_SOURCE)
#define _DEFAULT_SOURCE 1
#endif

#include "meshio/meshio.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "meshio/meshio_internal.h"

/* Big buffers on 2 MB pages where the kernel allows it (fewer page faults); free() them. */
static void *big_alloc(size_t n)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n >= ((size_t)4 << 20)) {
        void *p = NULL;
        if (posix_memalign(&p, (size_t)2 << 20, n) != 0)
            return NULL;
        madvise(p, n, MADV_HUGEPAGE);
        return p;
    }
#endif
    return malloc(n ? n : 1);
}

static const double pow10_exact[23] = { 1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22 };

static int lower(int c) { return c >= 'A' && c <= 'Z' ? c + 32 : c; }

static const char *match_word(const char *p, const char *end, const char *w)
{
    while (*w) {
        if (p >= end || lower((unsigned char)*p) != *w)
            return NULL;
        p++;
        w++;
    }
    return p;
}

const char *lz_meshio_parse_double(const char *p, const char *end, double *out)
{
    const char *start = p;
    int neg = 0;
    if (p < end && (*p == '+' || *p == '-')) {
        neg = *p == '-';
        p++;
    }
    if (p < end && (lower((unsigned char)*p) == 'n' || lower((unsigned char)*p) == 'i')) {
        const char *q;
        if ((q = match_word(p, end, "nan")) != NULL) {
            *out = NAN;
            return q;
        }
        if ((q = match_word(p, end, "infinity")) != NULL || (q = match_word(p, end, "inf")) != NULL) {
            *out = neg ? -HUGE_VAL : HUGE_VAL;
            return q;
        }
        return NULL;
    }
    uint64_t m = 0;
    int nd = 0, e10 = 0, any = 0;
    while (p < end && *p >= '0' && *p <= '9') {
        any = 1;
        if (nd < 19) {
            m = m * 10 + (uint64_t)(*p - '0');
            if (m)
                nd++;
        } else {
            e10++;
        }
        p++;
    }
    if (p < end && *p == '.') {
        p++;
        while (p < end && *p >= '0' && *p <= '9') {
            any = 1;
            if (nd < 19) {
                m = m * 10 + (uint64_t)(*p - '0');
                if (m)
                    nd++;
                e10--;
            }
            p++;
        }
    }
    if (!any)
        return NULL;
    if (p < end && (*p == 'e' || *p == 'E')) {
        const char *q = p + 1;
        int eneg = 0;
        if (q < end && (*q == '+' || *q == '-')) {
            eneg = *q == '-';
            q++;
        }
        if (q < end && *q >= '0' && *q <= '9') {
            int ex = 0;
            while (q < end && *q >= '0' && *q <= '9') {
                if (ex < 100000)
                    ex = ex * 10 + (*q - '0');
                q++;
            }
            e10 += eneg ? -ex : ex;
            p = q;
        }
    }
    if (m == 0) {
        *out = neg ? -0.0 : 0.0;
        return p;
    }
    if (nd <= 15 && e10 >= -22 && e10 <= 22) {
        double v = (double)m;
        v = e10 < 0 ? v / pow10_exact[-e10] : v * pow10_exact[e10];
        *out = neg ? -v : v;
        return p;
    }
    /* Rare long forms: strtod on a copy (the buffer need not be terminated). */
    size_t len = (size_t)(p - start);
    char small[128];
    char *tmp = len < sizeof small ? small : malloc(len + 1);
    if (!tmp)
        return NULL;
    memcpy(tmp, start, len);
    tmp[len] = 0;
    *out = strtod(tmp, NULL);
    if (tmp != small)
        free(tmp);
    return p;
}

const char *lz_meshio_parse_int(const char *p, const char *end, int64_t *out)
{
    int neg = 0;
    if (p < end && (*p == '+' || *p == '-')) {
        neg = *p == '-';
        p++;
    }
    if (!(p < end && *p >= '0' && *p <= '9'))
        return NULL;
    int64_t v = 0;
    while (p < end && *p >= '0' && *p <= '9') {
        if (v > (INT64_MAX - 9) / 10)
            return NULL;
        v = v * 10 + (*p - '0');
        p++;
    }
    *out = neg ? -v : v;
    return p;
}

int lz_meshio_reserve(lz_meshio_buf *b, size_t n)
{
    if (n <= b->cap)
        return 1;
    /* A first reservation is exact (readers reserve the counts they checked); growth doubles. */
    size_t nc = b->cap ? b->cap : (n > 1024 ? n : 1024);
    while (nc < n) {
        if (nc > ((size_t)-1) / 2 / b->elem)
            return 0;
        nc *= 2;
    }
    void *np = b->p ? realloc(b->p, nc * b->elem) : big_alloc(nc * b->elem);
    if (!np)
        return 0;
    b->p = np;
    b->cap = nc;
    return 1;
}

void lz_meshio_buf_free(lz_meshio_buf *b)
{
    free(b->p);
    b->p = NULL;
    b->n = b->cap = 0;
}

/* Gives back what a grown buffer holds beyond its size. */
static void shrink(lz_meshio_buf *b)
{
    if (b->p && b->cap > b->n + 1024) {
        void *np = realloc(b->p, (b->n ? b->n : 1) * b->elem);
        if (np) {
            b->p = np;
            b->cap = b->n;
        }
    }
}

int lz_meshio_finish(lz_mesh *m, lz_meshio_buf *verts, lz_meshio_buf *tris, lz_meshio_buf *normals, lz_meshio_buf *nidx)
{
    shrink(verts);
    shrink(tris);
    if (normals)
        shrink(normals);
    if (nidx)
        shrink(nidx);
    size_t nt = tris->n / 3;
    uint8_t *flat = malloc(nt ? nt : 1);
    if (!flat) {
        lz_meshio_buf_free(verts);
        lz_meshio_buf_free(tris);
        if (normals)
            lz_meshio_buf_free(normals);
        if (nidx)
            lz_meshio_buf_free(nidx);
        return 0;
    }
    m->nverts = (uint32_t)(verts->n / 3);
    m->ntris = (uint32_t)nt;
    m->verts = verts->p;
    m->tris = tris->p;
    verts->p = tris->p = NULL;
    m->normals = NULL;
    m->ntris_idx = NULL;
    m->nnormals = 0;
    if (normals && normals->n) {
        m->nnormals = (uint32_t)(normals->n / 3);
        m->normals = normals->p;
        normals->p = NULL;
        /* scene.h wants unit normals; files often do not have them.  Zero stays zero. */
        for (size_t i = 0; i < m->nnormals; i++) {
            float *n = &m->normals[3 * i];
            double l = sqrt((double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2]);
            if (l > 0 && l != 1.0)
                for (int k = 0; k < 3; k++)
                    n[k] = (float)(n[k] / l);
        }
        if (nidx) {
            m->ntris_idx = nidx->p;
            nidx->p = NULL;
        } else {
            m->ntris_idx = malloc(nt * 3 * sizeof *m->ntris_idx + 1);
            if (m->ntris_idx)
                memcpy(m->ntris_idx, m->tris, nt * 3 * sizeof *m->ntris_idx);
        }
        if (!m->ntris_idx) {
            free(flat);
            lz_mesh_arrays_free(m);
            return 0;
        }
    }
    if (normals)
        lz_meshio_buf_free(normals);
    if (nidx)
        lz_meshio_buf_free(nidx);
    for (size_t t = 0; t < nt; t++) {
        int f = 1;
        if (m->ntris_idx) {
            const float *a = &m->normals[3 * (size_t)m->ntris_idx[3 * t]];
            const float *b = &m->normals[3 * (size_t)m->ntris_idx[3 * t + 1]];
            const float *c = &m->normals[3 * (size_t)m->ntris_idx[3 * t + 2]];
            f = memcmp(a, b, 3 * sizeof *a) == 0 && memcmp(a, c, 3 * sizeof *a) == 0;
        }
        flat[t] = (uint8_t)f;
    }
    m->flat = flat;
    return 1;
}

void lz_mesh_arrays_free(lz_mesh *m)
{
    free(m->verts);
    free(m->normals);
    free(m->tris);
    free(m->ntris_idx);
    free(m->flat);
    m->verts = m->normals = NULL;
    m->tris = m->ntris_idx = NULL;
    m->flat = NULL;
    m->nverts = m->ntris = m->nnormals = 0;
}

size_t lz_mesh_arrays_bytes(const lz_mesh *m)
{
    size_t b = (size_t)m->nverts * 3 * sizeof(float) + (size_t)m->ntris * 3 * sizeof(uint32_t);
    if (m->normals)
        b += (size_t)m->nnormals * 3 * sizeof(float);
    if (m->ntris_idx)
        b += (size_t)m->ntris * 3 * sizeof(uint32_t);
    if (m->flat)
        b += m->ntris;
    return b;
}

int lz_mesh_load(const char *path, lz_mesh *m, lz_diag_list *diag)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        lz_diag_add(diag, LUZ_SEVERITY_ERROR, path, 0, 0, "cannot open: %s", strerror(errno));
        return 0;
    }
    char *buf = NULL;
    size_t len = 0, cap = 0;
    long size = -1;
    if (fseek(f, 0, SEEK_END) == 0) {
        size = ftell(f);
        if (fseek(f, 0, SEEK_SET) != 0)
            size = -1;
    }
    if (size >= 0) {
        cap = (size_t)size + 1;
        buf = big_alloc(cap);
        if (!buf) {
            fclose(f);
            lz_diag_add(diag, LUZ_SEVERITY_ERROR, path, 0, 0, "out of memory reading %ld bytes", size);
            return 0;
        }
    }
    /* Read to the end whatever the size said (the file may change or be a pipe). */
    for (;;) {
        if (len == cap) {
            size_t nc = cap ? 2 * cap : 1 << 16;
            char *nb = realloc(buf, nc);
            if (!nb) {
                free(buf);
                fclose(f);
                lz_diag_add(diag, LUZ_SEVERITY_ERROR, path, 0, 0, "out of memory reading the file");
                return 0;
            }
            buf = nb;
            cap = nc;
        }
        size_t got = fread(buf + len, 1, cap - len, f);
        len += got;
        if (got == 0)
            break;
    }
    int err = ferror(f);
    fclose(f);
    if (err) {
        free(buf);
        lz_diag_add(diag, LUZ_SEVERITY_ERROR, path, 0, 0, "read error");
        return 0;
    }
    int ok;
    if (len >= 4 && memcmp(buf, "ply", 3) == 0 && (buf[3] == '\n' || buf[3] == '\r'))
        ok = lz_mesh_load_ply_mem(path, buf, len, m, diag);
    else
        ok = lz_mesh_load_obj_mem(path, buf, len, m, diag);
    free(buf);
    return ok;
}

int lz_mesh_frame_compute(const lz_mesh *m, double aspect, lz_mesh_frame *f)
{
    memset(f, 0, sizeof *f);
    if (m->nverts == 0)
        return 0;
    double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
    for (uint32_t i = 0; i < m->nverts; i++)
        for (int k = 0; k < 3; k++) {
            double v = m->verts[3 * (size_t)i + k];
            lo[k] = v < lo[k] ? v : lo[k];
            hi[k] = v > hi[k] ? v : hi[k];
        }
    f->lo = v3(lo[0], lo[1], lo[2]);
    f->hi = v3(hi[0], hi[1], hi[2]);
    lz_vec3 c = v3_scale(v3_add(f->lo, f->hi), 0.5);
    double r = 0.5 * v3_len(v3_sub(f->hi, f->lo));
    if (!(r > 0))
        r = 1.0;
    if (!(aspect > 0))
        aspect = 4.0 / 3.0;
    f->angle_deg = 45.0;
    const double pi = 3.14159265358979323846;
    double half_h = 0.5 * f->angle_deg * pi / 180.0;
    double half_v = atan(tan(half_h) / aspect);
    double half = half_v < half_h ? half_v : half_h;
    double dist = r / sin(half) * 1.05;
    lz_vec3 dir = v3_norm(v3(0.4, 0.5, -1.0));
    f->location = v3_madd(c, dir, dist);
    f->look_at = c;
    f->light = v3(c.x + 2 * dist, c.y + 3 * dist, c.z - 1.5 * dist);
    f->floor_y = lo[1];
    return 1;
}
