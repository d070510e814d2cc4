/* SPDX-License-Identifier: MIT */
/* meshio_internal.h - what ply.c and obj.c share: numbers, growable arrays, the result. */
#ifndef LZ_MESHIO_INTERNAL_H
#define LZ_MESHIO_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "meshio/meshio.h"

/*
 * Parses a decimal number at p (no leading blanks) up to end.  Returns the
 * first character after it, or NULL if there is no number.  "nan" and
 * "inf"/"infinity" are parsed (the caller rejects them).  The value is the
 * correctly rounded double, as strtod gives; callers that store float round
 * that double, as POV-Ray does.
 */
const char *lz_meshio_parse_double(const char *p, const char *end, double *out);
/* An optionally signed decimal integer; NULL if none or it does not fit in int64. */
const char *lz_meshio_parse_int(const char *p, const char *end, int64_t *out);

/* A growable array of uint32 or float; fails (returns 0) past max elements or on out of memory. */
typedef struct lz_meshio_buf {
    void *p;
    size_t n, cap, elem;
} lz_meshio_buf;

int lz_meshio_reserve(lz_meshio_buf *b, size_t n);
static inline int lz_meshio_push_u32(lz_meshio_buf *b, uint32_t v)
{
    if (b->n == b->cap && !lz_meshio_reserve(b, b->n + 1))
        return 0;
    ((uint32_t *)b->p)[b->n++] = v;
    return 1;
}
static inline int lz_meshio_push_f32(lz_meshio_buf *b, float v)
{
    if (b->n == b->cap && !lz_meshio_reserve(b, b->n + 1))
        return 0;
    ((float *)b->p)[b->n++] = v;
    return 1;
}

/*
 * Moves verts (3 floats a vertex), tris (3 indices) and, if normals is not
 * NULL, normals plus per-corner normal indices (nidx, or tris when NULL)
 * into m, computing flat[].  Takes the buffers' memory in all cases.
 */
int lz_meshio_finish(lz_mesh *m, lz_meshio_buf *verts, lz_meshio_buf *tris, lz_meshio_buf *normals, lz_meshio_buf *nidx);
void lz_meshio_buf_free(lz_meshio_buf *b);

#endif
