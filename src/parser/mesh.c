/* SPDX-License-Identifier: MIT */
/*
 * mesh.c - mesh { triangle ... smooth_triangle ... } and mesh2 { ... }.
 *
 * The data go straight into a scene-owned lz_mesh stored as float, as
 * POV-Ray stores meshes (section 9); every instance (object { M ... }) of a
 * declared mesh shares that one lz_mesh.  mesh2's long lists take a fast
 * path that reads "<n, n, n>" of plain number literals directly from the
 * buffer and only falls back to the expression parser for anything else.
 * mesh2 rules: without normal_indices, normal_vectors of the same count as
 * vertex_vectors use the face indices; a face with three equal normals is
 * flat.  Degenerate faces are dropped with a warning, as POV-Ray does.
 */
#include "parser/pstate.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define MAX_MESH_ITEMS 200000000u

static void *grow(lz_pov *P, void *p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return p;
    size_t ncap = *cap ? *cap : 64;
    while (ncap < need)
        ncap *= 2;
    void *n = realloc(p, ncap * elem);
    if (!n)
        lz_pov_fatal_at(P, NULL, "out of memory for the mesh");
    *cap = ncap;
    return n;
}

static lz_mesh *new_mesh(lz_pov *P, lz_pov_obj *ob)
{
    lz_mesh *m = lz_scene_new_mesh(P->scene);
    if (!m)
        lz_pov_fatal_at(P, NULL, "out of memory");
    ob->o.shape = LZ_SHAPE_MESH;
    ob->o.u.mesh.mesh = m;
    return m;
}

static int degenerate(const float *a, const float *b, const float *c)
{
    double u[3], w[3];
    for (int i = 0; i < 3; i++) {
        u[i] = (double)a[i] - b[i];
        w[i] = (double)c[i] - b[i];
    }
    double x = u[1] * w[2] - u[2] * w[1], y = u[2] * w[0] - u[0] * w[2],
           z = u[0] * w[1] - u[1] * w[0];
    return sqrt(x * x + y * y + z * z) < 1e-10;
}

static void degenerate_warning(lz_pov *P, const lz_pov_tok *at, unsigned *count)
{
    if (++*count <= 10)
        lz_pov_warn_at(P, at, LUZ_SEVERITY_WARNING, "degenerate triangle in mesh, dropped (as POV-Ray does)");
}

/* ---- mesh { } ---- */

typedef struct mesh_build {
    lz_mesh *m;
    size_t capv, capn, capt, capf, capnorm;
    int any_smooth;
} mesh_build;

static void mesh_triangle(lz_pov *P, mesh_build *b, const lz_pov_tok *kw, unsigned *ndegen)
{
    int smooth = kw->kw == KW_smooth_triangle;
    lz_pov_tok open = *lz_pov_expect(P, '{', "after the triangle keyword");
    float p[3][3], n[3][3];
    for (int i = 0; i < 3; i++) {
        if (i)
            lz_pov_accept(P, ',');
        lz_vec3 v = lz_pov_vector(P);
        p[i][0] = (float)v.x, p[i][1] = (float)v.y, p[i][2] = (float)v.z;
        if (smooth) {
            lz_pov_accept(P, ',');
            lz_pov_tok at = *lz_pov_peek(P);
            lz_vec3 nn = lz_pov_vector(P);
            double l = v3_len(nn);
            if (l == 0) {
                lz_pov_warn_at(P, &at, LUZ_SEVERITY_WARNING, "normal vector in mesh cannot be zero: "
                           "changed to <1,0,0> (as POV-Ray does)");
                nn = v3(1, 0, 0);
            } else {
                nn = v3_scale(nn, 1.0 / l);
            }
            n[i][0] = (float)nn.x, n[i][1] = (float)nn.y, n[i][2] = (float)nn.z;
        }
    }
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == TK_KW && t->kw == KW_texture)
        lz_pov_fatal_at(P, t, "textures on single mesh triangles are not supported by luz");
    lz_pov_close(P, &open, "triangle");
    if (degenerate(p[0], p[1], p[2])) {
        degenerate_warning(P, kw, ndegen);
        return;
    }
    lz_mesh *m = b->m;
    if (m->ntris >= MAX_MESH_ITEMS)
        lz_pov_fatal_at(P, kw, "mesh too large");
    m->verts = grow(P, m->verts, &b->capv, (size_t)m->nverts * 3 + 9, sizeof(float));
    m->tris = grow(P, m->tris, &b->capt, (size_t)m->ntris * 3 + 3, sizeof(uint32_t));
    m->ntris_idx = grow(P, m->ntris_idx, &b->capf, (size_t)m->ntris * 3 + 3, sizeof(uint32_t));
    m->flat = grow(P, m->flat, &b->capn, (size_t)m->ntris + 1, 1);
    for (int i = 0; i < 3; i++) {
        memcpy(m->verts + (size_t)m->nverts * 3, p[i], sizeof p[i]);
        m->tris[(size_t)m->ntris * 3 + i] = m->nverts++;
    }
    size_t base = (size_t)m->ntris * 3;
    if (smooth) {
        b->any_smooth = 1;
        m->flat[m->ntris] = (uint8_t)(memcmp(n[0], n[1], sizeof n[0]) == 0 &&
                                      memcmp(n[1], n[2], sizeof n[0]) == 0);
        m->normals = grow(P, m->normals, &b->capnorm, ((size_t)m->nnormals + 3) * 3, sizeof(float));
        memcpy(m->normals + (size_t)m->nnormals * 3, n, sizeof n);
        for (int i = 0; i < 3; i++)
            m->ntris_idx[base + (size_t)i] = m->nnormals++;
    } else {
        m->flat[m->ntris] = 1;
        for (int i = 0; i < 3; i++)
            m->ntris_idx[base + (size_t)i] = 0;
    }
    m->ntris++;
}

void lz_pov_parse_mesh(lz_pov *P, lz_pov_obj *ob)
{
    mesh_build b;
    memset(&b, 0, sizeof b);
    b.m = new_mesh(P, ob);
    unsigned ndegen = 0;
    for (;;) {
        lz_pov_tok t = *lz_pov_peek(P);
        if (t.type != TK_KW || (t.kw != KW_triangle && t.kw != KW_smooth_triangle))
            break;
        lz_pov_next(P);
        mesh_triangle(P, &b, &t, &ndegen);
    }
    lz_mesh *m = b.m;
    if (!b.any_smooth) {
        free(m->ntris_idx);
        m->ntris_idx = NULL;
    }
    if (ndegen > 10)
        lz_pov_warn_at(P, NULL, LUZ_SEVERITY_WARNING, "%u degenerate triangles dropped in this mesh",
                   ndegen);
}

/* ---- mesh2 { } ---- */

static uint32_t list_count(lz_pov *P, const char *what)
{
    lz_pov_tok at = *lz_pov_peek(P);
    double n = lz_pov_float(P);
    if (!(n >= 0 && n <= MAX_MESH_ITEMS))
        lz_pov_fatal_at(P, &at, "bad number of %s: %g", what, n);
    return (uint32_t)n;
}

/*
 * Entry i of a long list (after its count): the fast path first, and only
 * when it does not apply the token-level parser (which also reports a list
 * that ends early).  Peeking would push a token back and defeat the fast
 * path, so the slow checks come after it.
 */
static void list_entry(lz_pov *P, double *v, const char *what, uint32_t i, uint32_t n, int indices,
                       lz_pov_tok *at)
{
    if (i == 0) {
        lz_pov_accept(P, ',');
    } else if (!lz_pov_fast_comma(P)) {
        if (lz_pov_peek(P)->type == '}')
            lz_pov_fatal_at(P, lz_pov_peek(P), "%s: expected %u entries, found %u", what, n, i);
        lz_pov_expect(P, ',', "between the list entries");
    }
    if (lz_pov_fast_vector(P, v, 3) == 3) {
        *at = P->fast_at;
        for (int k = 0; k < 3; k++)
            if (!isfinite(v[k]))
                lz_pov_fatal_at(P, &P->fast_at, "the vector has a NaN or infinite component");
        return;
    }
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == '}')
        lz_pov_fatal_at(P, t, "%s: expected %u entries, found %u", what, n, i);
    if (indices && t->type == TK_NUM)
        lz_pov_fatal_at(P, t, "%s: per-face texture indices (or a float where a vector belongs) "
                          "are not supported by luz", what);
    *at = *t;
    lz_pov_vector_n(P, v, 3);
}

/* The array is stored in *dst at once, so the scene frees it even if the parse fails. */
static void vector_list(lz_pov *P, const char *what, float **dst, uint32_t *count, int normals)
{
    unsigned nzero = 0;
    lz_pov_tok open = *lz_pov_expect(P, '{', what);
    uint32_t n = list_count(P, what);
    free(*dst);
    float *a = *dst = malloc((size_t)n * 3 * sizeof(float) + 1);
    if (!a)
        lz_pov_fatal_at(P, &open, "out of memory for the mesh");
    *count = 0;
    for (uint32_t i = 0; i < n; i++) {
        double v[3];
        lz_pov_tok at;
        list_entry(P, v, what, i, n, 0, &at);
        if (normals && v[0] == 0 && v[1] == 0 && v[2] == 0) {
            if (++nzero <= 10)
                lz_pov_warn_at(P, &at, LUZ_SEVERITY_WARNING, "normal vector in mesh2 cannot be zero: "
                           "changed to <1,0,0> (as POV-Ray does)");
            v[0] = 1;
        }
        a[(size_t)i * 3] = (float)v[0];
        a[(size_t)i * 3 + 1] = (float)v[1];
        a[(size_t)i * 3 + 2] = (float)v[2];
    }
    *count = n;
    lz_pov_accept(P, ',');
    lz_pov_close(P, &open, what);
}

static void index_list(lz_pov *P, const char *what, uint32_t **dst, uint32_t *count, uint32_t limit,
                       const char *limit_what)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', what);
    uint32_t n = list_count(P, what);
    free(*dst);
    uint32_t *a = *dst = malloc((size_t)n * 3 * sizeof(uint32_t) + 1);
    if (!a)
        lz_pov_fatal_at(P, &open, "out of memory for the mesh");
    *count = 0;
    for (uint32_t i = 0; i < n; i++) {
        double v[3];
        lz_pov_tok at;
        list_entry(P, v, what, i, n, 1, &at);
        for (int k = 0; k < 3; k++) {
            if (!(v[k] >= 0 && v[k] < limit))
                lz_pov_fatal_at(P, &at, "%s: index %g out of range (%u %s)", what, v[k], limit,
                            limit_what);
            a[(size_t)i * 3 + k] = (uint32_t)v[k];
        }
    }
    *count = n;
    lz_pov_accept(P, ',');
    lz_pov_close(P, &open, what);
}

/* uv_vectors / uv_indices only matter with uv_mapping, which luz does not have. */
static void skip_list(lz_pov *P)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after the list keyword");
    int depth = 1;
    (void)open;
    while (depth > 0) {
        const lz_pov_tok *t = lz_pov_next(P);
        if (t->type == '{')
            depth++;
        else if (t->type == '}')
            depth--;
        else if (t->type == TK_EOF)
            lz_pov_fatal_at(P, &open, "unterminated list: this '{' is never closed");
    }
}

static void set_flat(lz_mesh *m)
{
    m->flat = malloc((size_t)m->ntris + 1);
    if (!m->flat)
        return;
    for (uint32_t i = 0; i < m->ntris; i++) {
        if (!m->ntris_idx) {
            m->flat[i] = 1;
            continue;
        }
        const uint32_t *ni = m->ntris_idx + (size_t)i * 3;
        const float *a = m->normals + (size_t)ni[0] * 3, *b = m->normals + (size_t)ni[1] * 3,
                    *c = m->normals + (size_t)ni[2] * 3;
        m->flat[i] = (uint8_t)(memcmp(a, b, 3 * sizeof(float)) == 0 &&
                               memcmp(b, c, 3 * sizeof(float)) == 0);
    }
}

/* Drops degenerate faces (compacting the index arrays). */
static void drop_degenerate(lz_pov *P, lz_mesh *m, const lz_pov_tok *kw)
{
    uint32_t out = 0;
    unsigned ndegen = 0;
    for (uint32_t i = 0; i < m->ntris; i++) {
        const uint32_t *t = m->tris + (size_t)i * 3;
        if (degenerate(m->verts + (size_t)t[0] * 3, m->verts + (size_t)t[1] * 3,
                       m->verts + (size_t)t[2] * 3)) {
            degenerate_warning(P, kw, &ndegen);
            continue;
        }
        if (out != i) {
            memmove(m->tris + (size_t)out * 3, t, 3 * sizeof(uint32_t));
            if (m->ntris_idx && m->ntris_idx != m->tris)
                memmove(m->ntris_idx + (size_t)out * 3, m->ntris_idx + (size_t)i * 3,
                        3 * sizeof(uint32_t));
        }
        out++;
    }
    if (ndegen > 10)
        lz_pov_warn_at(P, kw, LUZ_SEVERITY_WARNING, "%u degenerate triangles dropped in this mesh2",
                   ndegen);
    m->ntris = out;
}

void lz_pov_parse_mesh2(lz_pov *P, lz_pov_obj *ob)
{
    lz_mesh *m = new_mesh(P, ob);
    lz_pov_tok mkw = P->cur;
    uint32_t nfaces = 0, nnidx = 0;
    int have_nidx = 0;
    for (;;) {
        lz_pov_tok t = *lz_pov_peek(P);
        if (t.type != TK_KW)
            break;
        if (t.kw == KW_vertex_vectors) {
            lz_pov_next(P);
            vector_list(P, "vertex_vectors", &m->verts, &m->nverts, 0);
        } else if (t.kw == KW_normal_vectors) {
            lz_pov_next(P);
            vector_list(P, "normal_vectors", &m->normals, &m->nnormals, 1);
            for (uint32_t i = 0; i < m->nnormals; i++) {
                float *n = m->normals + (size_t)i * 3;
                double l = sqrt((double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2]);
                if (l > 0)
                    for (int k = 0; k < 3; k++)
                        n[k] = (float)(n[k] / l);
            }
        } else if (t.kw == KW_uv_vectors || t.kw == KW_uv_indices) {
            lz_pov_next(P);
            skip_list(P);
        } else if (t.kw == KW_face_indices) {
            lz_pov_next(P);
            index_list(P, "face_indices", &m->tris, &nfaces, m->nverts, "vertices");
            m->ntris = nfaces;
        } else if (t.kw == KW_normal_indices) {
            lz_pov_next(P);
            index_list(P, "normal_indices", &m->ntris_idx, &nnidx, m->nnormals, "normals");
            have_nidx = 1;
        } else if (t.kw == KW_UNSUPPORTED) {
            lz_pov_next(P);
            lz_pov_fatal_at(P, &t, "'%.*s' is not supported by luz", t.len, t.s);
        } else {
            break;
        }
    }
    if (!m->verts || !m->tris)
        lz_pov_fatal_at(P, &mkw, "mesh2 needs vertex_vectors and face_indices");
    if (have_nidx && nnidx != nfaces)
        lz_pov_fatal_at(P, &mkw, "mesh2: normal_indices has %u entries, face_indices %u", nnidx, nfaces);
    if (!have_nidx && m->nnormals) {
        if (m->nnormals != m->nverts)
            lz_pov_fatal_at(P, &mkw, "mesh2: normal_vectors without normal_indices must have one "
                                 "normal per vertex");
        /* the normal indices are the face indices (section 9) */
        m->ntris_idx = malloc((size_t)nfaces * 3 * sizeof(uint32_t) + 1);
        if (!m->ntris_idx)
            lz_pov_fatal_at(P, &mkw, "out of memory for the mesh");
        memcpy(m->ntris_idx, m->tris, (size_t)nfaces * 3 * sizeof(uint32_t));
    }
    drop_degenerate(P, m, &mkw);
    set_flat(m);
}
