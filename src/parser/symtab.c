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

static void *chunk_alloc(pz *P, pz_chunk **head, size_t size)
{
    size = (size + 15) & ~(size_t)15;
    pz_chunk *c = *head;
    if (!c || c->size - c->used < size) {
        size_t cs = size > CHUNK_SIZE / 4 ? size + sizeof(pz_chunk) + 16 : CHUNK_SIZE;
        pz_chunk *n = malloc(cs);
        if (!n)
            pz_fatal_at(P, NULL, "out of memory");
        n->size = cs;
        n->used = (sizeof(pz_chunk) + 15) & ~(size_t)15;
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

void *pz_alloc(pz *P, size_t size) { return chunk_alloc(P, &P->arena, size); }

void *pz_alloc_obj(pz *P, size_t size)
{
    return chunk_alloc(P, P->temp ? &P->tmp_arena : &P->arena, size);
}

static void free_chunks(pz_chunk *c)
{
    while (c) {
        pz_chunk *n = c->next;
        free(c);
        c = n;
    }
}

void pz_temp_reset(pz *P)
{
    pz_chunk *c = P->tmp_arena;
    if (!c)
        return;
    /* keep the newest chunk if it is a normal one, free the rest */
    if (c->size == CHUNK_SIZE) {
        free_chunks(c->next);
        c->next = NULL;
        c->used = (sizeof(pz_chunk) + 15) & ~(size_t)15;
    } else {
        free_chunks(c);
        P->tmp_arena = NULL;
    }
}

char *pz_strndup(pz *P, const char *s, size_t n)
{
    char *r = pz_alloc(P, n + 1);
    memcpy(r, s, n);
    r[n] = '\0';
    return r;
}

void pz_arena_free(pz *P)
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

static pz_sym *find(pz_sym **b, unsigned nb, const char *name, int len, unsigned h)
{
    for (pz_sym *s = b[h % nb]; s; s = s->next)
        if (s->len == len && memcmp(s->name, name, (size_t)len) == 0)
            return s;
    return NULL;
}

pz_sym *pz_lookup(pz *P, const char *name, int len)
{
    unsigned h = hash(name, len);
    for (int i = P->nscopes - 1; i >= 0; i--) {
        pz_sym *s = find(P->scopes[i]->b, PZ_SCOPE_BUCKETS, name, len, h);
        if (s)
            return s;
    }
    return find(P->global, PZ_GLOBAL_BUCKETS, name, len, h);
}

pz_sym *pz_define(pz *P, const char *name, int len, int local)
{
    int loc = local && P->nscopes;
    pz_sym **b = loc ? P->scopes[P->nscopes - 1]->b : P->global;
    unsigned nb = loc ? PZ_SCOPE_BUCKETS : PZ_GLOBAL_BUCKETS;
    unsigned h = hash(name, len);
    pz_sym *s = find(b, nb, name, len, h);
    if (s)
        return s;
    if (P->free_syms) {
        s = P->free_syms;
        P->free_syms = s->next;
        memset(s, 0, sizeof *s);
    } else {
        s = pz_alloc(P, sizeof *s);
    }
    s->name = pz_strndup(P, name, (size_t)len);
    s->len = len;
    s->next = b[h % nb];
    b[h % nb] = s;
    return s;
}

void pz_undef(pz *P, const char *name, int len)
{
    unsigned h = hash(name, len);
    for (int i = P->nscopes; i >= 0; i--) {
        pz_sym **b = i == 0 ? P->global : P->scopes[i - 1]->b;
        unsigned nb = i == 0 ? PZ_GLOBAL_BUCKETS : PZ_SCOPE_BUCKETS;
        pz_sym **pp = &b[h % nb];
        for (pz_sym *s = *pp; s; pp = &s->next, s = s->next) {
            if (s->len == len && memcmp(s->name, name, (size_t)len) == 0) {
                *pp = s->next;
                return;
            }
        }
        if (i == 0)
            break;
    }
}

void pz_push_scope(pz *P)
{
    if (P->nscopes >= PZ_MAX_SCOPES)
        pz_fatal_at(P, NULL, "macro calls or includes nested too deeply");
    pz_scope *sc = P->free_scopes;
    if (sc) {
        P->free_scopes = sc->next_free;
        memset(sc, 0, sizeof *sc);
    } else {
        sc = pz_alloc(P, sizeof *sc);
    }
    P->scopes[P->nscopes++] = sc;
}

void pz_pop_scope(pz *P)
{
    if (P->nscopes == 0)
        return;
    pz_scope *sc = P->scopes[--P->nscopes];
    for (int i = 0; i < PZ_SCOPE_BUCKETS; i++) {
        pz_sym *s = sc->b[i];
        while (s) {
            pz_sym *n = s->next;
            s->next = P->free_syms;
            P->free_syms = s;
            s = n;
        }
    }
    sc->next_free = P->free_scopes;
    P->free_scopes = sc;
}

void pz_symtab_init(pz *P)
{
    P->global = pz_alloc(P, PZ_GLOBAL_BUCKETS * sizeof(pz_sym *));
}
