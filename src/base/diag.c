/* SPDX-License-Identifier: MIT */
/* diag.c - the diagnostics list; see diag.h. */
#include "base/diag.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

char *lz_strdup(const char *s)
{
    if (!s)
        return NULL;
    size_t n = strlen(s) + 1;
    char *r = malloc(n);
    if (r)
        memcpy(r, s, n);
    return r;
}

void lz_diag_init(lz_diag_list *d) { memset(d, 0, sizeof *d); }

void lz_diag_free(lz_diag_list *d)
{
    for (size_t i = 0; i < d->count; i++) {
        free(d->items[i].file);
        free(d->items[i].message);
    }
    free(d->items);
    lz_diag_init(d);
}

void lz_diag_addv(lz_diag_list *d, luz_severity sev, const char *file, int line, int col,
                  const char *fmt, va_list ap)
{
    if (sev == LUZ_SEVERITY_ERROR)
        d->errors++;
    char buf[1024];
    vsnprintf(buf, sizeof buf, fmt, ap);
    if (d->count == d->cap) {
        size_t ncap = d->cap ? d->cap * 2 : 8;
        lz_diag *n = realloc(d->items, ncap * sizeof *n);
        if (!n)
            return;
        d->items = n;
        d->cap = ncap;
    }
    lz_diag *g = &d->items[d->count];
    g->severity = sev;
    g->file = file ? lz_strdup(file) : NULL;
    g->line = line;
    g->col = col;
    g->message = lz_strdup(buf);
    if (!g->message) {
        free(g->file);
        return;
    }
    d->count++;
}

void lz_diag_add(lz_diag_list *d, luz_severity sev, const char *file, int line, int col,
                 const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    lz_diag_addv(d, sev, file, line, col, fmt, ap);
    va_end(ap);
}

size_t lz_diag_format(const lz_diag *g, char *buf, size_t size)
{
    const char *kind = g->severity == LUZ_SEVERITY_ERROR ? "error"
                       : g->severity == LUZ_SEVERITY_WARNING ? "warning"
                                                             : "note";
    int n;
    if (g->file && g->line > 0)
        n = snprintf(buf, size, "%s:%d:%d: %s: %s", g->file, g->line, g->col, kind, g->message);
    else if (g->file)
        n = snprintf(buf, size, "%s: %s: %s", g->file, kind, g->message);
    else
        n = snprintf(buf, size, "%s: %s", kind, g->message);
    return n < 0 ? 0 : (size_t)n;
}
