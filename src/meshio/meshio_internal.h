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
const char *lzm_parse_double(const char *p, const char *end, double *out);
/* An optionally signed decimal integer; NULL if none or it does not fit in int64. */
const char *lzm_parse_int(const char *p, const char *end, int64_t *out);

/* A growable array of uint32 or float; fails (returns 0) past max elements or on out of memory. */
typedef struct lzm_buf {
    void *p;
    size_t n, cap, elem;
} lzm_buf;

int lzm_reserve(lzm_buf *b, size_t n);
static inline int lzm_push_u32(lzm_buf *b, uint32_t v)
{
    if (b->n == b->cap && !lzm_reserve(b, b->n + 1))
        return 0;
    ((uint32_t *)b->p)[b->n++] = v;
    return 1;
}
static inline int lzm_push_f32(lzm_buf *b, float v)
{
    if (b->n == b->cap && !lzm_reserve(b, b->n + 1))
        return 0;
    ((float *)b->p)[b->n++] = v;
    return 1;
}

/*
 * Moves verts (3 floats a vertex), tris (3 indices) and, if normals is not
 * NULL, normals plus per-corner normal indices (nidx, or tris when NULL)
 * into m, computing flat[].  Takes the buffers' memory in all cases.
 */
int lzm_finish(lz_mesh *m, lzm_buf *verts, lzm_buf *tris, lzm_buf *normals, lzm_buf *nidx);
void lzm_buf_free(lzm_buf *b);

#endif
