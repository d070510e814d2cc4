/* SPDX-License-Identifier: MIT */
/*
 * obj.c - the Wavefront OBJ reader (geometry only).
 *
 * Statements: v x y z [w] (w and any vertex colour ignored), vn x y z,
 * f with corners v, v/vt, v//vn or v/vt/vn (indices from 1, negative ones
 * counted back from the last vertex or normal read so far), fanned as
 * (0,k,k+1).  vt, g, o, s, usemtl, mtllib are accepted and ignored; other
 * statements (l, p, curves) are ignored with one warning.  A line ending in
 * a backslash continues on the next.  Normals are kept only if every face
 * corner names one; otherwise the mesh is flat and a warning says so.
 * Positive indices are checked once the file has been read (OBJ allows a
 * face to name a vertex written after it).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "meshio/meshio_internal.h"

typedef struct obj {
    const char *name;
    const char *p, *end;
    const char *line_start;
    int line;
    lz_diag_list *diag;
    lz_meshio_buf verts, normals, tris, nidx, tri_line;
    size_t nvt;
    int corners_without_normal, corners_with_normal;
    int warned_unknown;
} obj;

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/* Skips blanks and backslash-newline continuations. */
static void skip_blanks(obj *O)
{
    for (;;) {
        while (O->p < O->end && is_blank(*O->p))
            O->p++;
        if (O->p + 1 < O->end && O->p[0] == '\\' && (O->p[1] == '\n' || O->p[1] == '\r')) {
            O->p++;
            if (O->p < O->end && *O->p == '\r')
                O->p++;
            if (O->p < O->end && *O->p == '\n') {
                O->p++;
                O->line++;
                O->line_start = O->p;
            }
            continue;
        }
        return;
    }
}

static int at_eol(const obj *O) { return O->p >= O->end || *O->p == '\n' || *O->p == '#'; }

static int err(obj *O, const char *fmt, const char *arg)
{
    lz_diag_add(O->diag, LUZ_SEVERITY_ERROR, O->name, O->line, (int)(O->p - O->line_start) + 1, fmt,
                arg ? arg : "");
    return 0;
}

static void skip_line(obj *O)
{
    while (O->p < O->end && *O->p != '\n') {
        if (*O->p == '\\' && O->p + 1 < O->end && (O->p[1] == '\n' || O->p[1] == '\r')) {
            O->p++;
            while (O->p < O->end && *O->p == '\r')
                O->p++;
            if (O->p < O->end && *O->p == '\n') {
                O->p++;
                O->line++;
                O->line_start = O->p;
            }
            continue;
        }
        O->p++;
    }
}

/* Reads n numbers (more on the line are ignored) into buf as floats. */
static int read_floats(obj *O, lz_meshio_buf *buf, int n, const char *what)
{
    if (!lz_meshio_reserve(buf, buf->n + 3))
        return err(O, "out of memory%s", NULL);
    for (int k = 0; k < n; k++) {
        skip_blanks(O);
        if (at_eol(O))
            return err(O, "%s needs 3 coordinates", what);
        double v;
        const char *q = lz_meshio_parse_double(O->p, O->end, &v);
        if (!q || (q < O->end && !is_blank(*q) && *q != '\n' && *q != '#'))
            return err(O, "bad number in %s", what);
        float f = (float)v;
        if (isnan(v))
            return err(O, "NaN in %s", what);
        if (!isfinite(f))
            return err(O, "infinite or out of float range number in %s", what);
        ((float *)buf->p)[buf->n++] = f;
        O->p = q;
    }
    skip_line(O);
    return 1;
}

/* Resolves an OBJ index (1-based or negative) against count; 0 on a bad one. */
static int resolve(obj *O, int64_t i, size_t count, uint32_t *out, const char *what)
{
    if (i > 0) {
        if (i > 0xFFFFFFFFll) {
            char b[64];
            snprintf(b, sizeof b, "%lld", (long long)i);
            return err(O, "index out of range: %s", b);
        }
        *out = (uint32_t)(i - 1); /* checked against the final count at the end */
        return 1;
    }
    if (i == 0 || (uint64_t)(-i) > count) {
        char b[96];
        snprintf(b, sizeof b, "%lld (%zu %s so far)", (long long)i, count, what);
        return err(O, "index out of range: %s", b);
    }
    *out = (uint32_t)(count - (size_t)(-i));
    return 1;
}

static int read_face(obj *O)
{
    uint32_t small_v[64], small_n[64];
    uint32_t *fv = small_v, *fn = small_n;
    size_t cap = 64, n = 0;
    int with_n = 0, without_n = 0, ok = 1;
    for (;;) {
        skip_blanks(O);
        if (at_eol(O))
            break;
        int64_t iv, it, in = 0;
        int has_n = 0;
        const char *q = lz_meshio_parse_int(O->p, O->end, &iv);
        if (!q) {
            ok = err(O, "bad face corner%s", NULL);
            break;
        }
        O->p = q;
        if (O->p < O->end && *O->p == '/') {
            O->p++;
            if (O->p < O->end && *O->p != '/') {
                q = lz_meshio_parse_int(O->p, O->end, &it);
                if (!q) {
                    ok = err(O, "bad texture index in a face corner%s", NULL);
                    break;
                }
                O->p = q;
                if (it == 0 || (it < 0 && (uint64_t)(-it) > O->nvt)) {
                    ok = err(O, "texture index out of range%s", NULL);
                    break;
                }
            }
            if (O->p < O->end && *O->p == '/') {
                O->p++;
                q = lz_meshio_parse_int(O->p, O->end, &in);
                if (!q) {
                    ok = err(O, "bad normal index in a face corner%s", NULL);
                    break;
                }
                O->p = q;
                has_n = 1;
            }
        }
        if (O->p < O->end && !is_blank(*O->p) && *O->p != '\n' && *O->p != '#' && *O->p != '\\') {
            ok = err(O, "bad face corner%s", NULL);
            break;
        }
        if (n == cap) {
            size_t nc = 2 * cap;
            uint32_t *a = fv == small_v ? malloc(nc * sizeof *a) : realloc(fv, nc * sizeof *a);
            if (a && fv == small_v)
                memcpy(a, small_v, sizeof small_v);
            if (a)
                fv = a;
            uint32_t *b = a ? (fn == small_n ? malloc(nc * sizeof *b) : realloc(fn, nc * sizeof *b)) : NULL;
            if (b && fn == small_n)
                memcpy(b, small_n, sizeof small_n);
            if (!a || !b) {
                ok = err(O, "out of memory%s", NULL);
                break;
            }
            fn = b;
            cap = nc;
        }
        if (!resolve(O, iv, O->verts.n / 3, &fv[n], "vertices")) {
            ok = 0;
            break;
        }
        fn[n] = 0;
        if (has_n) {
            if (!resolve(O, in, O->normals.n / 3, &fn[n], "normals")) {
                ok = 0;
                break;
            }
            with_n++;
        } else {
            without_n++;
        }
        n++;
    }
    if (ok && n < 3)
        ok = err(O, "a face needs at least 3 vertices%s", NULL);
    if (ok) {
        size_t add = 3 * (n - 2);
        if (!lz_meshio_reserve(&O->tris, O->tris.n + add) || !lz_meshio_reserve(&O->nidx, O->nidx.n + add) ||
            !lz_meshio_reserve(&O->tri_line, O->tri_line.n + n - 2)) {
            ok = err(O, "out of memory%s", NULL);
        } else {
            uint32_t *t = (uint32_t *)O->tris.p + O->tris.n, *tn = (uint32_t *)O->nidx.p + O->nidx.n;
            for (size_t j = 1; j + 1 < n; j++) {
                t[0] = fv[0];
                t[1] = fv[j];
                t[2] = fv[j + 1];
                tn[0] = fn[0];
                tn[1] = fn[j];
                tn[2] = fn[j + 1];
                t += 3;
                tn += 3;
                ((uint32_t *)O->tri_line.p)[O->tri_line.n++] = (uint32_t)O->line;
            }
            O->tris.n += add;
            O->nidx.n += add;
            O->corners_with_normal += with_n;
            O->corners_without_normal += without_n;
        }
    }
    if (fv != small_v)
        free(fv);
    if (fn != small_n)
        free(fn);
    skip_line(O);
    return ok;
}

static int keyword_is(const char *p, size_t n, const char *kw)
{
    return strlen(kw) == n && memcmp(p, kw, n) == 0;
}

int lz_mesh_load_obj_mem(const char *name, const char *buf, size_t len, lz_mesh *m,
                         lz_diag_list *diag)
{
    obj O;
    memset(&O, 0, sizeof O);
    O.name = name;
    O.p = buf;
    O.end = buf + len;
    O.line = 1;
    O.line_start = buf;
    O.diag = diag;
    O.verts.elem = O.normals.elem = sizeof(float);
    O.tris.elem = O.nidx.elem = O.tri_line.elem = sizeof(uint32_t);
    int ok = 1;
    while (ok && O.p < O.end) {
        skip_blanks(&O);
        if (O.p < O.end && *O.p != '\n' && *O.p != '#') {
            const char *k = O.p;
            while (O.p < O.end && !is_blank(*O.p) && *O.p != '\n')
                O.p++;
            size_t kl = (size_t)(O.p - k);
            if (keyword_is(k, kl, "v"))
                ok = read_floats(&O, &O.verts, 3, "a vertex");
            else if (keyword_is(k, kl, "vn"))
                ok = read_floats(&O, &O.normals, 3, "a normal");
            else if (keyword_is(k, kl, "f"))
                ok = read_face(&O);
            else if (keyword_is(k, kl, "vt")) {
                O.nvt++;
                skip_line(&O);
            } else if (keyword_is(k, kl, "g") || keyword_is(k, kl, "o") || keyword_is(k, kl, "s") ||
                       keyword_is(k, kl, "usemtl") || keyword_is(k, kl, "mtllib")) {
                skip_line(&O);
            } else {
                if (!O.warned_unknown) {
                    char kw[32];
                    snprintf(kw, sizeof kw, "%.*s", (int)(kl < 31 ? kl : 31), k);
                    lz_diag_add(diag, LUZ_SEVERITY_WARNING, name, O.line, 1,
                                "OBJ statement '%s' ignored (and any others not understood)", kw);
                    O.warned_unknown = 1;
                }
                skip_line(&O);
            }
        }
        if (!ok)
            break;
        skip_line(&O);
        if (O.p < O.end) {
            O.p++; /* the newline */
            O.line++;
            O.line_start = O.p;
        }
    }
    size_t nv = O.verts.n / 3, nn = O.normals.n / 3;
    if (ok) {
        const uint32_t *t = O.tris.p, *tn = O.nidx.p, *tl = O.tri_line.p;
        int use_n = O.corners_with_normal > 0 && O.corners_without_normal == 0;
        for (size_t i = 0; ok && i < O.tris.n; i++) {
            if (t[i] >= nv || (use_n && tn[i] >= nn)) {
                char b[96];
                snprintf(b, sizeof b, "%u (the file has %zu %s)", (t[i] >= nv ? t[i] : tn[i]) + 1,
                         t[i] >= nv ? nv : nn, t[i] >= nv ? "vertices" : "normals");
                lz_diag_add(diag, LUZ_SEVERITY_ERROR, name, (int)tl[i / 3], 1, "index out of range: %s", b);
                ok = 0;
            }
        }
        if (ok && O.corners_with_normal && O.corners_without_normal)
            lz_diag_add(diag, LUZ_SEVERITY_WARNING, name, 0, 0,
                        "some face corners have no normal: the normals are ignored");
        if (ok) {
            ok = lz_meshio_finish(m, &O.verts, &O.tris, use_n ? &O.normals : NULL, use_n ? &O.nidx : NULL);
            if (!ok)
                lz_diag_add(diag, LUZ_SEVERITY_ERROR, name, 0, 0, "out of memory");
        }
    }
    lz_meshio_buf_free(&O.verts);
    lz_meshio_buf_free(&O.normals);
    lz_meshio_buf_free(&O.tris);
    lz_meshio_buf_free(&O.nidx);
    lz_meshio_buf_free(&O.tri_line);
    if (!ok) {
        m->verts = m->normals = NULL;
        m->tris = m->ntris_idx = NULL;
        m->flat = NULL;
        m->nverts = m->ntris = m->nnormals = 0;
    }
    return ok;
}
