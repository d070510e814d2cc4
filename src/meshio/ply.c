/* SPDX-License-Identifier: MIT */
/*
 * ply.c - the PLY reader (Turk's format: ascii, binary little- and big-endian).
 *
 * The header is read first and checked against the file's size: every
 * element needs at least a known number of bytes (binary: its fixed-size
 * properties plus the count of each list; ascii: two characters a value),
 * so a header that claims more elements than the file can hold is an error
 * before anything is allocated.  Then the body is read element by element
 * in file order; the vertex element's x y z (and nx ny nz if all three are
 * there) and the face element's index list are kept, everything else is
 * skipped.  Faces are fanned (0,k,k+1); faces of fewer than 3 vertices are
 * skipped with a warning.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "meshio/meshio_internal.h"

typedef enum ptype { T_I8, T_U8, T_I16, T_U16, T_I32, T_U32, T_F32, T_F64, T_BAD } ptype;
static const int tsize[] = { 1, 1, 2, 2, 4, 4, 4, 8 };

enum { R_NONE, R_X, R_Y, R_Z, R_NX, R_NY, R_NZ, R_INDICES };
enum { E_OTHER, E_VERTEX, E_FACE };

#define MAX_ELEMS 32
#define MAX_PROPS 64

typedef struct prop {
    int is_list;
    ptype type, count_type;
    int role;
} prop;

typedef struct elem {
    char name[64];
    uint64_t count;
    prop props[MAX_PROPS];
    int nprops;
    int kind;
    int line;
} elem;

typedef struct ply {
    const char *name;
    const unsigned char *buf;
    size_t len, pos;
    int format; /* 0 ascii, 1 binary LE, 2 binary BE */
    elem elems[MAX_ELEMS];
    int nelems;
    lz_diag_list *diag;
    /* ascii position */
    int line;
    size_t line_start;
    /* results */
    lz_meshio_buf verts, tris, normals;
    int has_normals;
    uint64_t nverts_known; /* vertex count, once the vertex element has been read */
    int verts_read;
    uint64_t short_faces;
} ply;

static ptype parse_type(const char *s)
{
    static const struct { const char *n; ptype t; } names[] = {
        { "char", T_I8 },    { "int8", T_I8 },     { "uchar", T_U8 },  { "uint8", T_U8 },
        { "short", T_I16 },  { "int16", T_I16 },   { "ushort", T_U16 }, { "uint16", T_U16 },
        { "int", T_I32 },    { "int32", T_I32 },   { "uint", T_U32 },  { "uint32", T_U32 },
        { "float", T_F32 },  { "float32", T_F32 }, { "double", T_F64 }, { "float64", T_F64 },
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcmp(s, names[i].n) == 0)
            return names[i].t;
    return T_BAD;
}

/* Splits a header line into at most 8 words (copied, each at most 63 chars). */
static int split_words(const char *p, const char *end, char w[8][64])
{
    int n = 0;
    while (p < end && n < 8) {
        while (p < end && (*p == ' ' || *p == '\t' || *p == '\r'))
            p++;
        if (p >= end)
            break;
        size_t k = 0;
        while (p < end && *p != ' ' && *p != '\t' && *p != '\r') {
            if (k < 63)
                w[n][k++] = *p;
            p++;
        }
        w[n][k] = 0;
        n++;
    }
    return n;
}

static int header_error(ply *P, int line, const char *msg, const char *arg)
{
    lz_diag_add(P->diag, LUZ_SEVERITY_ERROR, P->name, line, 1, "%s%s%s", msg, arg ? ": " : "",
                arg ? arg : "");
    return 0;
}

static int parse_header(ply *P)
{
    const char *b = (const char *)P->buf, *end = b + P->len;
    const char *p = b;
    int line = 0, have_format = 0;
    for (;;) {
        line++;
        if (p >= end)
            return header_error(P, line, "unexpected end of file in the PLY header", NULL);
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        const char *le = nl ? nl : end;
        char w[8][64];
        int nw = split_words(p, le, w);
        p = nl ? nl + 1 : end;
        if (line == 1) {
            if (nw != 1 || strcmp(w[0], "ply") != 0)
                return header_error(P, line, "not a PLY file", NULL);
            continue;
        }
        if (nw == 0 || strcmp(w[0], "comment") == 0 || strcmp(w[0], "obj_info") == 0)
            continue;
        if (strcmp(w[0], "format") == 0) {
            if (nw < 2)
                return header_error(P, line, "format line without a format", NULL);
            if (strcmp(w[1], "ascii") == 0)
                P->format = 0;
            else if (strcmp(w[1], "binary_little_endian") == 0)
                P->format = 1;
            else if (strcmp(w[1], "binary_big_endian") == 0)
                P->format = 2;
            else
                return header_error(P, line, "unknown PLY format", w[1]);
            have_format = 1;
        } else if (strcmp(w[0], "element") == 0) {
            if (nw < 3)
                return header_error(P, line, "element line needs a name and a count", NULL);
            if (P->nelems == MAX_ELEMS)
                return header_error(P, line, "too many elements", NULL);
            elem *e = &P->elems[P->nelems++];
            memset(e, 0, sizeof *e);
            snprintf(e->name, sizeof e->name, "%s", w[1]);
            int64_t c;
            const char *q = lz_meshio_parse_int(w[2], w[2] + strlen(w[2]), &c);
            if (!q || *q || c < 0)
                return header_error(P, line, "bad element count", w[2]);
            e->count = (uint64_t)c;
            e->line = line;
            e->kind = strcmp(w[1], "vertex") == 0 ? E_VERTEX : strcmp(w[1], "face") == 0 ? E_FACE : E_OTHER;
            if (e->kind != E_OTHER && e->count > 0xFFFFFFF0u)
                return header_error(P, line, "too many elements for 32-bit indices", w[2]);
        } else if (strcmp(w[0], "property") == 0) {
            if (P->nelems == 0)
                return header_error(P, line, "property before any element", NULL);
            elem *e = &P->elems[P->nelems - 1];
            if (e->nprops == MAX_PROPS)
                return header_error(P, line, "too many properties", NULL);
            prop *pr = &e->props[e->nprops++];
            memset(pr, 0, sizeof *pr);
            const char *pname;
            if (nw >= 2 && strcmp(w[1], "list") == 0) {
                if (nw < 5)
                    return header_error(P, line, "list property needs two types and a name", NULL);
                pr->is_list = 1;
                pr->count_type = parse_type(w[2]);
                pr->type = parse_type(w[3]);
                if (pr->count_type == T_BAD || pr->type == T_BAD)
                    return header_error(P, line, "unknown property type", pr->count_type == T_BAD ? w[2] : w[3]);
                if (pr->count_type == T_F32 || pr->count_type == T_F64)
                    return header_error(P, line, "a list count must have an integer type", w[2]);
                pname = w[4];
            } else {
                if (nw < 3)
                    return header_error(P, line, "property needs a type and a name", NULL);
                pr->type = parse_type(w[1]);
                if (pr->type == T_BAD)
                    return header_error(P, line, "unknown property type", w[1]);
                pname = w[2];
            }
            if (e->kind == E_VERTEX && !pr->is_list) {
                static const char *roles[] = { "x", "y", "z", "nx", "ny", "nz" };
                for (int r = 0; r < 6; r++)
                    if (strcmp(pname, roles[r]) == 0)
                        pr->role = R_X + r;
            } else if (e->kind == E_FACE && pr->is_list &&
                       (strcmp(pname, "vertex_indices") == 0 || strcmp(pname, "vertex_index") == 0)) {
                pr->role = R_INDICES;
            }
        } else if (strcmp(w[0], "end_header") == 0) {
            break;
        } else {
            return header_error(P, line, "unknown PLY header line", w[0]);
        }
    }
    if (!have_format)
        return header_error(P, line, "PLY header without a format line", NULL);
    P->pos = (size_t)(p - b);
    P->line = line + 1;
    P->line_start = P->pos;
    /* Each element may appear once as vertex/face; check roles. */
    int nv = 0, nf = 0;
    for (int i = 0; i < P->nelems; i++) {
        elem *e = &P->elems[i];
        if (e->kind == E_VERTEX) {
            int have[7] = { 0 };
            for (int k = 0; k < e->nprops; k++) {
                if (have[e->props[k].role] && e->props[k].role != R_NONE)
                    e->props[k].role = R_NONE; /* a repeated x: the first one counts */
                have[e->props[k].role] = 1;
            }
            if (!have[R_X] || !have[R_Y] || !have[R_Z])
                return header_error(P, e->line, "the vertex element has no x, y and z", NULL);
            if (have[R_NX] && have[R_NY] && have[R_NZ]) {
                P->has_normals = 1;
            } else {
                for (int k = 0; k < e->nprops; k++)
                    if (e->props[k].role >= R_NX)
                        e->props[k].role = R_NONE;
            }
            if (++nv > 1)
                return header_error(P, e->line, "more than one vertex element", NULL);
        } else if (e->kind == E_FACE) {
            int have = 0;
            for (int k = 0; k < e->nprops; k++) {
                if (e->props[k].role == R_INDICES && have)
                    e->props[k].role = R_NONE;
                have |= e->props[k].role == R_INDICES;
            }
            if (!have && e->count)
                return header_error(P, e->line, "the face element has no vertex_indices list", NULL);
            if (++nf > 1)
                return header_error(P, e->line, "more than one face element", NULL);
        }
    }
    if (nv == 0)
        return header_error(P, line, "no vertex element", NULL);
    /* The smallest body the header allows, against what the file holds. */
    size_t avail = P->len - P->pos;
    uint64_t need = 0;
    for (int i = 0; i < P->nelems; i++) {
        elem *e = &P->elems[i];
        uint64_t per = 0;
        for (int k = 0; k < e->nprops; k++)
            per += P->format ? (uint64_t)tsize[e->props[k].is_list ? e->props[k].count_type : e->props[k].type] : 2;
        if (per && e->count > ((uint64_t)1 << 62) / per)
            need = UINT64_MAX;
        else if (need != UINT64_MAX)
            need += e->count * per;
        if (need > (uint64_t)avail + (P->format ? 0 : 1)) {
            lz_diag_add(P->diag, LUZ_SEVERITY_ERROR, P->name, e->line, 1,
                        "the header claims %llu '%s' elements, more than the %zu bytes after the header can hold",
                        (unsigned long long)e->count, e->name, avail);
            return 0;
        }
    }
    return 1;
}

/* ---- body: binary ---- */

static inline uint64_t rd_uint(const unsigned char *p, int n, int be)
{
    uint64_t v = 0;
    if (be)
        for (int i = 0; i < n; i++)
            v = (v << 8) | p[i];
    else
        for (int i = n - 1; i >= 0; i--)
            v = (v << 8) | p[i];
    return v;
}

static inline double rd_bin(const unsigned char *p, ptype t, int be)
{
    uint64_t u = rd_uint(p, tsize[t], be);
    switch (t) {
    case T_I8: return (double)(int8_t)(uint8_t)u;
    case T_U8: return (double)(uint8_t)u;
    case T_I16: return (double)(int16_t)(uint16_t)u;
    case T_U16: return (double)(uint16_t)u;
    case T_I32: return (double)(int32_t)(uint32_t)u;
    case T_U32: return (double)(uint32_t)u;
    case T_F32: {
        uint32_t w = (uint32_t)u;
        float f;
        memcpy(&f, &w, sizeof f);
        return (double)f;
    }
    case T_F64: {
        double d;
        memcpy(&d, &u, sizeof d);
        return d;
    }
    default: return 0;
    }
}

static int body_error(ply *P, const elem *e, uint64_t idx, const char *fmt, const char *what)
{
    if (P->format) {
        lz_diag_add(P->diag, LUZ_SEVERITY_ERROR, P->name, 0, 0, "%s %s (byte offset %zu, %s %llu)",
                    fmt, what ? what : "", P->pos, e->name, (unsigned long long)idx);
    } else {
        lz_diag_add(P->diag, LUZ_SEVERITY_ERROR, P->name, P->line, (int)(P->pos - P->line_start) + 1,
                    "%s %s (%s %llu)", fmt, what ? what : "", e->name, (unsigned long long)idx);
    }
    return 0;
}

/* ---- body: ascii tokens ---- */

static inline void skip_blanks(ply *P)
{
    const unsigned char *b = P->buf;
    size_t p = P->pos, n = P->len;
    while (p < n && (b[p] == ' ' || b[p] == '\t' || b[p] == '\r' || b[p] == '\n')) {
        if (b[p] == '\n') {
            P->line++;
            P->line_start = p + 1;
        }
        p++;
    }
    P->pos = p;
}

/* Reads one value of type t: ascii or binary.  Returns 0 at end of file or on a bad token. */
static inline int read_value(ply *P, ptype t, double *v, int *bad_token)
{
    *bad_token = 0;
    if (P->format) {
        int sz = tsize[t];
        if (P->len - P->pos < (size_t)sz)
            return 0;
        *v = rd_bin(P->buf + P->pos, t, P->format == 2);
        P->pos += (size_t)sz;
        return 1;
    }
    skip_blanks(P);
    if (P->pos >= P->len)
        return 0;
    const char *s = (const char *)P->buf + P->pos, *end = (const char *)P->buf + P->len;
    const char *q;
    if (t == T_F32 || t == T_F64) {
        q = lz_meshio_parse_double(s, end, v);
    } else {
        int64_t iv;
        q = lz_meshio_parse_int(s, end, &iv);
        *v = (double)iv;
    }
    if (!q || (q < end && *q != ' ' && *q != '\t' && *q != '\r' && *q != '\n')) {
        *bad_token = 1;
        return 0;
    }
    P->pos = (size_t)(q - (const char *)P->buf);
    return 1;
}

static int read_element(ply *P, elem *e)
{
    const int be = P->format == 2;
    float *vout = NULL, *nout = NULL;
    if (e->kind == E_VERTEX) {
        /* Counts were checked against the file size in parse_header. */
        if (!lz_meshio_reserve(&P->verts, 3 * (size_t)e->count) ||
            (P->has_normals && !lz_meshio_reserve(&P->normals, 3 * (size_t)e->count)))
            return body_error(P, e, 0, "out of memory", NULL);
        vout = P->verts.p;
        nout = P->normals.p;
    } else if (e->kind == E_FACE) {
        if (!lz_meshio_reserve(&P->tris, 3 * (size_t)e->count))
            return body_error(P, e, 0, "out of memory", NULL);
    }
    /* Fast path: binary vertices of float x y z and nothing else. */
    if (P->format && e->kind == E_VERTEX && e->nprops == 3 && !P->has_normals) {
        int ok = 1;
        for (int k = 0; k < 3; k++)
            ok &= e->props[k].type == T_F32 && !e->props[k].is_list && e->props[k].role == R_X + k;
        if (ok) {
            size_t bytes = 12 * (size_t)e->count;
            if (P->len - P->pos < bytes)
                return body_error(P, e, (P->len - P->pos) / 12, "unexpected end of file in", "vertex data");
            const unsigned char *src = P->buf + P->pos;
            for (size_t i = 0; i < 3 * (size_t)e->count; i++) {
                uint32_t w = (uint32_t)rd_uint(src + 4 * i, 4, be);
                float f;
                memcpy(&f, &w, sizeof f);
                if (!isfinite(f)) {
                    P->pos += 4 * i;
                    return body_error(P, e, i / 3, "NaN or infinite", "coordinate");
                }
                vout[i] = f;
            }
            P->pos += bytes;
            P->verts.n = 3 * (size_t)e->count;
            P->nverts_known = e->count;
            P->verts_read = 1;
            return 1;
        }
    }
    /* Fast path: binary faces that are only a list of 32-bit indices, while they are triangles. */
    uint64_t first = 0;
    if (P->format && e->kind == E_FACE && e->nprops == 1 && e->props[0].role == R_INDICES &&
        tsize[e->props[0].count_type] == 1 && (e->props[0].type == T_I32 || e->props[0].type == T_U32) &&
        P->verts_read) {
        const unsigned char *src = P->buf;
        size_t pos = P->pos;
        uint32_t *t = (uint32_t *)P->tris.p + P->tris.n;
        const uint64_t nv = P->nverts_known;
        for (; first < e->count; first++) {
            if (P->len - pos < 13 || src[pos] != 3)
                break; /* not a triangle, or the end: the general loop says what */
            uint32_t i0 = (uint32_t)rd_uint(src + pos + 1, 4, be), i1 = (uint32_t)rd_uint(src + pos + 5, 4, be),
                     i2 = (uint32_t)rd_uint(src + pos + 9, 4, be);
            if (i0 >= nv || i1 >= nv || i2 >= nv)
                break; /* the general loop reports it */
            t[0] = i0;
            t[1] = i1;
            t[2] = i2;
            t += 3;
            pos += 13;
        }
        P->tris.n += 3 * (size_t)first;
        P->pos = pos;
    }
    uint32_t poly_small[64];
    uint32_t *poly = poly_small;
    size_t poly_cap = 64;
    int ok = 1;
    for (uint64_t i = first; i < e->count && ok; i++) {
        for (int k = 0; k < e->nprops; k++) {
            const prop *pr = &e->props[k];
            double v;
            int bad;
            if (!pr->is_list) {
                if (!read_value(P, pr->type, &v, &bad)) {
                    ok = body_error(P, e, i, bad ? "bad number in" : "unexpected end of file in", "element");
                    break;
                }
                if (pr->role != R_NONE) {
                    float f = (float)v;
                    if (!isfinite(f)) {
                        ok = body_error(P, e, i, isnan(v) ? "NaN" : "infinite or out of float range", "coordinate");
                        break;
                    }
                    if (pr->role <= R_Z)
                        vout[3 * i + (size_t)(pr->role - R_X)] = f;
                    else
                        nout[3 * i + (size_t)(pr->role - R_NX)] = f;
                }
                continue;
            }
            if (!read_value(P, pr->count_type, &v, &bad)) {
                ok = body_error(P, e, i, bad ? "bad list count in" : "unexpected end of file in", "element");
                break;
            }
            if (v < 0 || v > 4294967295.0) {
                ok = body_error(P, e, i, "negative or huge list count in", "element");
                break;
            }
            uint64_t cnt = (uint64_t)v;
            /* Binary: the list must fit in what is left before it is read or kept. */
            if (P->format && cnt * (uint64_t)tsize[pr->type] > P->len - P->pos) {
                ok = body_error(P, e, i, "unexpected end of file in", "a list");
                break;
            }
            if (pr->role != R_INDICES) {
                if (P->format) {
                    P->pos += (size_t)cnt * (size_t)tsize[pr->type];
                } else {
                    for (uint64_t j = 0; j < cnt && ok; j++)
                        if (!read_value(P, pr->type, &v, &bad))
                            ok = body_error(P, e, i, bad ? "bad number in" : "unexpected end of file in", "a list");
                }
                continue;
            }
            if (cnt > poly_cap) {
                if (!P->format && cnt > P->len - P->pos) {
                    ok = body_error(P, e, i, "unexpected end of file in", "a face");
                    break;
                }
                uint32_t *np = poly == poly_small ? malloc(cnt * sizeof *np) : realloc(poly, cnt * sizeof *np);
                if (!np) {
                    ok = body_error(P, e, i, "out of memory", NULL);
                    break;
                }
                poly = np;
                poly_cap = cnt;
            }
            for (uint64_t j = 0; j < cnt; j++) {
                if (!read_value(P, pr->type, &v, &bad)) {
                    ok = body_error(P, e, i, bad ? "bad vertex index in" : "unexpected end of file in", "a face");
                    break;
                }
                if (!(v >= 0) || v != floor(v) || (P->verts_read && v >= (double)P->nverts_known) ||
                    v > 4294967295.0) {
                    char what[96];
                    snprintf(what, sizeof what, "%.17g (the file has %llu vertices)", v,
                             (unsigned long long)P->nverts_known);
                    ok = body_error(P, e, i, "vertex index out of range:", what);
                    break;
                }
                poly[j] = (uint32_t)v;
            }
            if (!ok)
                break;
            if (cnt < 3) {
                P->short_faces++;
                continue;
            }
            if (!lz_meshio_reserve(&P->tris, P->tris.n + 3 * (size_t)(cnt - 2))) {
                ok = body_error(P, e, i, "out of memory", NULL);
                break;
            }
            uint32_t *t = (uint32_t *)P->tris.p + P->tris.n;
            for (uint64_t j = 1; j + 1 < cnt; j++) {
                *t++ = poly[0];
                *t++ = poly[j];
                *t++ = poly[j + 1];
            }
            P->tris.n += 3 * (size_t)(cnt - 2);
        }
    }
    if (poly != poly_small)
        free(poly);
    if (!ok)
        return 0;
    if (e->kind == E_VERTEX) {
        P->verts.n = 3 * (size_t)e->count;
        if (P->has_normals)
            P->normals.n = 3 * (size_t)e->count;
        P->nverts_known = e->count;
        P->verts_read = 1;
    }
    if (!P->format)
        skip_blanks(P);
    return 1;
}

int lz_mesh_load_ply_mem(const char *name, const char *buf, size_t len, lz_mesh *m,
                         lz_diag_list *diag)
{
    ply *P = calloc(1, sizeof *P);
    if (!P) {
        lz_diag_add(diag, LUZ_SEVERITY_ERROR, name, 0, 0, "out of memory");
        return 0;
    }
    P->name = name;
    P->buf = (const unsigned char *)buf;
    P->len = len;
    P->diag = diag;
    P->verts.elem = P->normals.elem = sizeof(float);
    P->tris.elem = sizeof(uint32_t);
    int ok = parse_header(P);
    for (int i = 0; ok && i < P->nelems; i++)
        ok = read_element(P, &P->elems[i]);
    if (ok) {
        /* Faces read before the vertices are checked now. */
        const uint32_t *t = P->tris.p;
        for (size_t i = 0; i < P->tris.n; i++) {
            if (t[i] >= P->verts.n / 3) {
                lz_diag_add(diag, LUZ_SEVERITY_ERROR, name, 0, 0,
                            "vertex index out of range: %u (the file has %zu vertices; triangle %zu)",
                            t[i], P->verts.n / 3, i / 3);
                ok = 0;
                break;
            }
        }
    }
    if (ok && P->short_faces)
        lz_diag_add(diag, LUZ_SEVERITY_WARNING, name, 0, 0,
                    "%llu faces with fewer than 3 vertices skipped", (unsigned long long)P->short_faces);
    if (ok) {
        ok = lz_meshio_finish(m, &P->verts, &P->tris, P->has_normals ? &P->normals : NULL, NULL);
        if (!ok)
            lz_diag_add(diag, LUZ_SEVERITY_ERROR, name, 0, 0, "out of memory");
    }
    lz_meshio_buf_free(&P->verts);
    lz_meshio_buf_free(&P->tris);
    lz_meshio_buf_free(&P->normals);
    free(P);
    if (!ok) {
        m->verts = m->normals = NULL;
        m->tris = m->ntris_idx = NULL;
        m->flat = NULL;
        m->nverts = m->ntris = m->nnormals = 0;
    }
    return ok;
}
