/* SPDX-License-Identifier: MIT */
/*
 * symtab.c - the parse arena and the identifier tables.
 *
 * POV-Ray keeps a stack of symbol tables: the global one (#declare), one per
 * include file and one per macro call (#local, macro parameters).  Lookups
 * go from the innermost table outwards.  Popped tables and their symbols go
 * on free lists, so a macro called a million times does not grow memory.
 */
#include "parser/pstate.h"

#include <stdlib.h>
#include <string.h>

#define CHUNK_SIZE ((size_t)1 << 20)

static void *chunk_alloc(lz_pov *P, lz_pov_chunk **head, size_t size)
{
    size = (size + 15) & ~(size_t)15;
    lz_pov_chunk *c = *head;
    if (!c || c->size - c->used < size) {
        size_t cs = size > CHUNK_SIZE / 4 ? size + sizeof(lz_pov_chunk) + 16 : CHUNK_SIZE;
        lz_pov_chunk *n = malloc(cs);
        if (!n)
            lz_pov_fatal_at(P, NULL, "out of memory");
        n->size = cs;
        n->used = (sizeof(lz_pov_chunk) + 15) & ~(size_t)15;
        if (c && size > CHUNK_SIZE / 4) {
            /* a big block: keep filling the current chunk afterwards */
            n->next = c->next;
            c->next = n;
        } else {
            n->next = c;
            *head = n;
        }
        c = n;
    }
    void *r = (char *)c + c->used;
    c->used += size;
    memset(r, 0, size);
    return r;
}

void *lz_pov_alloc(lz_pov *P, size_t size) { return chunk_alloc(P, &P->arena, size); }

void *lz_pov_alloc_obj(lz_pov *P, size_t size)
{
    return chunk_alloc(P, P->temp ? &P->tmp_arena : &P->arena, size);
}

static void free_chunks(lz_pov_chunk *c)
{
    while (c) {
        lz_pov_chunk *n = c->next;
        free(c);
        c = n;
    }
}

void lz_pov_temp_reset(lz_pov *P)
{
    lz_pov_chunk *c = P->tmp_arena;
    if (!c)
        return;
    /* keep the newest chunk if it is a normal one, free the rest */
    if (c->size == CHUNK_SIZE) {
        free_chunks(c->next);
        c->next = NULL;
        c->used = (sizeof(lz_pov_chunk) + 15) & ~(size_t)15;
    } else {
        free_chunks(c);
        P->tmp_arena = NULL;
    }
}

char *lz_pov_strndup(lz_pov *P, const char *s, size_t n)
{
    char *r = lz_pov_alloc(P, n + 1);
    memcpy(r, s, n);
    r[n] = '\0';
    return r;
}

void lz_pov_arena_free(lz_pov *P)
{
    free_chunks(P->arena);
    free_chunks(P->tmp_arena);
    P->arena = P->tmp_arena = NULL;
}

static unsigned hash(const char *s, int len)
{
    unsigned h = 5381;
    for (int i = 0; i < len; i++)
        h = h * 33 + (unsigned char)s[i];
    return h;
}

static lz_pov_sym *find(lz_pov_sym **b, unsigned nb, const char *name, int len, unsigned h)
{
    for (lz_pov_sym *s = b[h % nb]; s; s = s->next)
        if (s->len == len && memcmp(s->name, name, (size_t)len) == 0)
            return s;
    return NULL;
}

lz_pov_sym *lz_pov_lookup(lz_pov *P, const char *name, int len)
{
    unsigned h = hash(name, len);
    for (int i = P->nscopes - 1; i >= 0; i--) {
        lz_pov_sym *s = find(P->scopes[i]->b, LZ_POV_SCOPE_BUCKETS, name, len, h);
        if (s)
            return s;
    }
    return find(P->global, LZ_POV_GLOBAL_BUCKETS, name, len, h);
}

lz_pov_sym *lz_pov_define(lz_pov *P, const char *name, int len, int local)
{
    int loc = local && P->nscopes;
    lz_pov_sym **b = loc ? P->scopes[P->nscopes - 1]->b : P->global;
    unsigned nb = loc ? LZ_POV_SCOPE_BUCKETS : LZ_POV_GLOBAL_BUCKETS;
    unsigned h = hash(name, len);
    lz_pov_sym *s = find(b, nb, name, len, h);
    if (s)
        return s;
    if (P->free_syms) {
        s = P->free_syms;
        P->free_syms = s->next;
        memset(s, 0, sizeof *s);
    } else {
        s = lz_pov_alloc(P, sizeof *s);
    }
    s->name = lz_pov_strndup(P, name, (size_t)len);
    s->len = len;
    s->next = b[h % nb];
    b[h % nb] = s;
    return s;
}

void lz_pov_undef(lz_pov *P, const char *name, int len)
{
    unsigned h = hash(name, len);
    for (int i = P->nscopes; i >= 0; i--) {
        lz_pov_sym **b = i == 0 ? P->global : P->scopes[i - 1]->b;
        unsigned nb = i == 0 ? LZ_POV_GLOBAL_BUCKETS : LZ_POV_SCOPE_BUCKETS;
        lz_pov_sym **pp = &b[h % nb];
        for (lz_pov_sym *s = *pp; s; pp = &s->next, s = s->next) {
            if (s->len == len && memcmp(s->name, name, (size_t)len) == 0) {
                *pp = s->next;
                return;
            }
        }
        if (i == 0)
            break;
    }
}

void lz_pov_push_scope(lz_pov *P)
{
    if (P->nscopes >= LZ_POV_MAX_SCOPES)
        lz_pov_fatal_at(P, NULL, "macro calls or includes nested too deeply");
    lz_pov_scope *sc = P->free_scopes;
    if (sc) {
        P->free_scopes = sc->next_free;
        memset(sc, 0, sizeof *sc);
    } else {
        sc = lz_pov_alloc(P, sizeof *sc);
    }
    P->scopes[P->nscopes++] = sc;
}

void lz_pov_pop_scope(lz_pov *P)
{
    if (P->nscopes == 0)
        return;
    lz_pov_scope *sc = P->scopes[--P->nscopes];
    for (int i = 0; i < LZ_POV_SCOPE_BUCKETS; i++) {
        lz_pov_sym *s = sc->b[i];
        while (s) {
            lz_pov_sym *n = s->next;
            s->next = P->free_syms;
            P->free_syms = s;
            s = n;
        }
    }
    sc->next_free = P->free_scopes;
    P->free_scopes = sc;
}

void lz_pov_symtab_init(lz_pov *P)
{
    P->global = lz_pov_alloc(P, LZ_POV_GLOBAL_BUCKETS * sizeof(lz_pov_sym *));
}
