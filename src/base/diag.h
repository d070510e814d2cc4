/* SPDX-License-Identifier: MIT */
/*
 * diag.h - diagnostics (errors and warnings with a source position) and the
 * library's status codes.  The library never prints: messages are kept here
 * and handed to the caller (luz.h: luz_scene_diagnostics, luz_last_error).
 */
#ifndef LZ_BASE_DIAG_H
#define LZ_BASE_DIAG_H

#include <stdarg.h>
#include <stddef.h>

#include "luz.h"

typedef struct lz_diag {
    luz_severity severity;
    char *file;    /* may be NULL (no position) */
    int line, col; /* 1-based; 0 when unknown */
    char *message; /* without the "file:line:col: error: " prefix */
} lz_diag;

typedef struct lz_diag_list {
    lz_diag *items;
    size_t count, cap;
    size_t errors;
} lz_diag_list;

void lz_diag_init(lz_diag_list *d);
void lz_diag_free(lz_diag_list *d);
/* Adds one message; file may be NULL.  Out of memory drops the message but counts errors. */
void lz_diag_add(lz_diag_list *d, luz_severity sev, const char *file, int line, int col,
                 const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 7)))
#endif
    ;
void lz_diag_addv(lz_diag_list *d, luz_severity sev, const char *file, int line, int col,
                  const char *fmt, va_list ap);
/*
 * Formats one message as "file:line:col: error: text" (or without the
 * position parts that are unknown) into buf; returns the length it needed.
 */
size_t lz_diag_format(const lz_diag *g, char *buf, size_t size);

/* strdup for C99. */
char *lz_strdup(const char *s);

#endif
