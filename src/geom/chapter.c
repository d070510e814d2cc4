/* SPDX-License-Identifier: MIT */
/*
 * chapter.c - computed, angle-weighted vertex normals with a crease angle
 * for the chapter's tonalization of meshes (issue 5; see chapter.h).
 */
#include "geom/chapter.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct corner {
    float key[3]; /* the vertex position, for welding */
    uint32_t id;  /* 3 * triangle + corner */
} corner;

static int corner_cmp(const void *a, const void *b)
{
    const corner *x = a, *y = b;
    for (int i = 0; i < 3; i++)
        if (x->key[i] != y->key[i])
            return x->key[i] < y->key[i] ? -1 : 1;
    return x->id < y->id ? -1 : x->id > y->id;
}

static lz_vec3 vtx(const lz_mesh *m, uint32_t t, int c)
{
    const float *v = m->verts + 3 * (size_t)m->tris[3 * (size_t)t + (size_t)c];
    return v3(v[0], v[1], v[2]);
}

int lz_chapter_mesh_normals(lz_mesh *m, double crease_deg)
{
    size_t nc = (size_t)m->ntris * 3;
    if (nc == 0)
        return 1;
    corner *cs = malloc(nc * sizeof *cs);
    lz_vec3 *fn = malloc((size_t)m->ntris * sizeof *fn);
    double *ang = malloc(nc * sizeof *ang);
    float *normals = malloc(nc * 3 * sizeof *normals);
    uint32_t *idx = malloc(nc * sizeof *idx);
    uint8_t *flat = malloc((size_t)m->ntris + 1);
    if (!cs || !fn || !ang || !normals || !idx || !flat) {
        free(cs);
        free(fn);
        free(ang);
        free(normals);
        free(idx);
        free(flat);
        return 0;
    }
    for (uint32_t t = 0; t < m->ntris; t++) {
        lz_vec3 p[3] = { vtx(m, t, 0), vtx(m, t, 1), vtx(m, t, 2) };
        lz_vec3 n = v3_cross(v3_sub(p[1], p[0]), v3_sub(p[2], p[0]));
        double l = v3_len(n);
        fn[t] = l > 0.0 ? v3_scale(n, 1.0 / l) : v3(0, 0, 0);
        for (int c = 0; c < 3; c++) {
            /* the triangle's angle at this corner */
            lz_vec3 a = v3_sub(p[(c + 1) % 3], p[c]), b = v3_sub(p[(c + 2) % 3], p[c]);
            double la = v3_len(a), lb = v3_len(b);
            double cosang = la > 0.0 && lb > 0.0 ? v3_dot(a, b) / (la * lb) : 1.0;
            cosang = cosang > 1.0 ? 1.0 : cosang < -1.0 ? -1.0 : cosang;
            size_t k = 3 * (size_t)t + (size_t)c;
            ang[k] = acos(cosang);
            const float *v = m->verts + 3 * (size_t)m->tris[k];
            memcpy(cs[k].key, v, sizeof cs[k].key);
            cs[k].id = (uint32_t)k;
        }
    }
    qsort(cs, nc, sizeof *cs, corner_cmp);
    double cos_crease = cos(crease_deg * (3.14159265358979323846 / 180.0));
    for (size_t lo = 0; lo < nc;) {
        size_t hi = lo + 1;
        while (hi < nc && memcmp(cs[hi].key, cs[lo].key, sizeof cs[lo].key) == 0)
            hi++;
        /* corners lo..hi-1 share one position */
        for (size_t i = lo; i < hi; i++) {
            uint32_t ti = cs[i].id / 3;
            lz_vec3 n = v3(0, 0, 0);
            for (size_t j = lo; j < hi; j++) {
                uint32_t tj = cs[j].id / 3;
                if (v3_dot(fn[ti], fn[tj]) >= cos_crease - 1e-12)
                    n = v3_madd(n, fn[tj], ang[cs[j].id]);
            }
            double l = v3_len(n);
            n = l > 0.0 ? v3_scale(n, 1.0 / l) : fn[ti];
            float *out = normals + 3 * (size_t)cs[i].id;
            out[0] = (float)n.x;
            out[1] = (float)n.y;
            out[2] = (float)n.z;
        }
        lo = hi;
    }
    for (uint32_t t = 0; t < m->ntris; t++) {
        const float *a = normals + 9 * (size_t)t;
        flat[t] = (uint8_t)(memcmp(a, a + 3, 3 * sizeof(float)) == 0 &&
                            memcmp(a + 3, a + 6, 3 * sizeof(float)) == 0);
        for (int c = 0; c < 3; c++)
            idx[3 * (size_t)t + (size_t)c] = 3 * t + (uint32_t)c;
    }
    free(cs);
    free(fn);
    free(ang);
    if (m->ntris_idx != m->tris)
        free(m->ntris_idx);
    free(m->normals);
    free(m->flat);
    m->normals = normals;
    m->nnormals = (uint32_t)nc;
    m->ntris_idx = idx;
    m->flat = flat;
    return 1;
}
