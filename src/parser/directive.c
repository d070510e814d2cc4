/* SPDX-License-Identifier: MIT */
/*
 * directive.c - the token stream the grammar reads, with POV-Ray's
 * directives executed on the way (as POV-Ray does it: when the stream
 * reaches them): #include, #declare/#local/#undef, #if/#ifdef/#ifndef/
 * #else/#elseif, #switch/#case/#range/#break, #while, #for, #macro (a call
 * re-reads the body text with the arguments as local identifiers),
 * #version, #debug/#warning/#error.  The condition stack (P->conds) tracks
 * open blocks; loops remember where their condition starts and jump back at
 * their #end.
 */
#include "parser/pstate.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PZ_MAX_INCLUDE_DEPTH 32

static void directive(pz *P, pz_tok d);

/* ---- frames ---- */

/* The current frame ended; returns 1 if reading goes on in an outer frame. */
static int end_frame(pz *P, const pz_tok *t)
{
    pz_frame *f = &P->frames[P->nframes - 1];
    if (P->nconds > f->cond_base) {
        pz_cond *c = &P->conds[P->nconds - 1];
        pz_tok at = *t;
        at.file = c->file;
        at.line = c->line;
        at.col = c->col;
        pz_fatal_at(P, &at, "this directive has no matching #end");
    }
    if (f->kind == FR_MACRO)
        pz_fatal_at(P, t, "macro body runs past the end of the file");
    if (P->nframes == 1)
        return 0;
    while (P->nscopes > f->scope_base)
        pz_pop_scope(P);
    P->nframes--;
    return 1;
}

/*
 * One macro argument.  A bare identifier is passed by reference, as in
 * POV-Ray: #declare of the parameter inside the macro also changes the
 * caller's identifier (which need not exist yet: output parameters).
 */
static pz_value macro_arg(pz *P, pz_sym **ref)
{
    const pz_tok *t = pz_peek(P);
    if (t->type == TK_IDENT) {
        pz_tok id = *pz_next(P);
        int next = pz_peek(P)->type;
        if (next == ',' || next == ')') {
            pz_sym *s = pz_lookup(P, id.s, id.len);
            if (!s)
                s = pz_define(P, id.s, id.len, 1); /* undefined until the macro declares it */
            *ref = s;
            return s->val;
        }
        pz_push_token(P, &id);
    }
    return pz_rvalue(P);
}

void pz_call_macro(pz *P, const pz_tok *name, pz_macro *m);

/*
 * Next token for the grammar: pushed-back tokens first, then the scanner;
 * directives are executed here, identifiers naming a macro start a call.
 * While a directive's own condition is parsed (P->hold_frame), directives of
 * that frame are handed back as tokens instead, as POV-Ray does, so peeking
 * past "#if (A)" does not run the first directive of the branch.
 */
static void fetch(pz *P, pz_tok *t)
{
    for (;;) {
        if (P->nback) {
            *t = P->back[--P->nback];
        } else {
            pz_scan(P, t);
            if (t->type == TK_EOF) {
                if (end_frame(P, t))
                    continue;
                return;
            }
        }
        /*
         * A macro name starts a call, except while a directive's own condition
         * is read (hold_frame): peeking past "#if (A)" must not call a macro
         * that begins the branch.  The name then comes back from the
         * pushback and is called when the grammar really reads it.
         */
        if (t->type == TK_IDENT && !P->no_expand && P->hold_frame != P->nframes) {
            pz_sym *s = pz_lookup(P, t->s, t->len);
            if (s && s->val.type == PV_MACRO) {
                pz_tok name = *t;
                pz_call_macro(P, &name, s->val.ptr);
                continue;
            }
        }
        if (t->type == TK_DIRECTIVE && P->hold_frame != P->nframes) {
            pz_tok d = *t;
            directive(P, d);
            continue;
        }
        P->no_expand = 0;
        return;
    }
}

/* Before the scanner position is moved: puts a pushed-back token back into the text. */
static void drop_pushback(pz *P)
{
    if (!P->nback)
        return;
    pz_frame *f = &P->frames[P->nframes - 1];
    pz_tok *t = &P->back[0];
    if (P->nback > 1 || t->type == TK_EOF || !t->raw || t->raw < f->src->text ||
        t->raw > f->p)
        pz_fatal_at(P, t, "internal error: cannot move the scanner back");
    f->p = t->raw;
    f->line = t->line;
    f->line_start = t->raw - (t->col - 1);
    P->nback = 0;
}

static int skip_to(pz *P, const pz_tok *opened, const char *what, int stop_at_else)
{
    drop_pushback(P);
    return pz_skip_to(P, opened, what, stop_at_else);
}

const pz_tok *pz_next(pz *P)
{
    if (P->nback)
        P->cur = P->back[--P->nback];
    else
        fetch(P, &P->cur);
    return &P->cur;
}

void pz_unget(pz *P)
{
    if (P->nback >= 4)
        pz_fatal_at(P, NULL, "internal error: token pushback overflow");
    P->back[P->nback++] = P->cur;
}

void pz_push_token(pz *P, const pz_tok *t)
{
    if (P->nback >= 4)
        pz_fatal_at(P, t, "internal error: token pushback overflow");
    P->back[P->nback++] = *t;
}

const pz_tok *pz_peek(pz *P)
{
    pz_next(P);
    pz_unget(P);
    return &P->back[P->nback - 1];
}

int pz_accept(pz *P, int type)
{
    if (pz_peek(P)->type == type) {
        pz_next(P);
        return 1;
    }
    return 0;
}

int pz_accept_kw(pz *P, int kw)
{
    const pz_tok *t = pz_peek(P);
    if (t->type == TK_KW && t->kw == kw) {
        pz_next(P);
        return 1;
    }
    return 0;
}

static const char *type_name(int type, char *buf)
{
    switch (type) {
    case TK_NUM: return "a number";
    case TK_STR: return "a string";
    case TK_IDENT: return "an identifier";
    case TK_LE: return "'<='";
    case TK_GE: return "'>='";
    case TK_NE: return "'!='";
    default: snprintf(buf, 8, "'%c'", (char)type); return buf;
    }
}

const pz_tok *pz_expect(pz *P, int type, const char *context)
{
    const pz_tok *t = pz_next(P);
    if (t->type != type) {
        char b1[8], b2[64];
        pz_fatal_at(P, t, "expected %s%s%s, found %s", type_name(type, b1),
                    context ? " " : "", context ? context : "", pz_tok_desc(P, t, b2, sizeof b2));
    }
    return t;
}

void pz_expect_kw(pz *P, int kw, const char *context)
{
    const pz_tok *t = pz_next(P);
    if (t->type != TK_KW || t->kw != kw) {
        char b[64];
        pz_fatal_at(P, t, "expected '%s'%s%s, found %s", pz_kw_name(kw), context ? " " : "",
                    context ? context : "", pz_tok_desc(P, t, b, sizeof b));
    }
}

void pz_close(pz *P, const pz_tok *open, const char *what)
{
    const pz_tok *t = pz_next(P);
    if (t->type == '}')
        return;
    if (t->type == TK_EOF)
        pz_fatal_at(P, open, "unterminated %s: this '{' is never closed", what);
    char b[64];
    pz_fatal_at(P, t, "expected '}' to close %s, found %s", what, pz_tok_desc(P, t, b, sizeof b));
}

void pz_skip_block(pz *P)
{
    const pz_tok *t = pz_peek(P);
    if (t->type != '{')
        return;
    pz_tok open = *pz_next(P);
    int depth = 1;
    while (depth > 0) {
        t = pz_next(P);
        if (t->type == '{')
            depth++;
        else if (t->type == '}')
            depth--;
        else if (t->type == TK_EOF)
            pz_fatal_at(P, &open, "unterminated block: this '{' is never closed");
    }
}

void pz_unsupported(pz *P, const pz_tok *t)
{
    pz_error_at(P, t, "'%.*s' is not supported by luz", t->len, t->s);
}

/* ---- conditions ---- */

static pz_cond *push_cond(pz *P, pz_ckind kind, const pz_tok *at)
{
    if (P->nconds >= PZ_MAX_CONDS)
        pz_fatal_at(P, at, "directives nested too deeply");
    pz_cond *c = &P->conds[P->nconds++];
    memset(c, 0, sizeof *c);
    c->kind = kind;
    c->frame = P->nframes - 1;
    c->file = at->file;
    c->line = at->line;
    c->col = at->col;
    return c;
}

/* The innermost open block of the current frame, or NULL. */
static pz_cond *top_cond(pz *P)
{
    if (P->nconds <= P->frames[P->nframes - 1].cond_base)
        return NULL;
    return &P->conds[P->nconds - 1];
}

static void save_resume(pz *P, pz_cond *c)
{
    pz_frame *f = &P->frames[P->nframes - 1];
    c->rp = f->p;
    c->rline = f->line;
    c->rline_start = f->line_start;
}

static void resume(pz *P, const pz_cond *c)
{
    drop_pushback(P);
    pz_frame *f = &P->frames[P->nframes - 1];
    f->p = c->rp;
    f->line = c->rline;
    f->line_start = c->rline_start;
}

/* A float parsed with this frame's directives held back (see fetch). */
static double held_float(pz *P)
{
    int save = P->hold_frame;
    P->hold_frame = P->nframes;
    double v = pz_float(P);
    P->hold_frame = save;
    return v;
}

static int cond_true(pz *P)
{
    double v = held_float(P);
    return fabs(v) > 1e-10; /* POV-Ray: a float is true when it is not (nearly) zero */
}

/* After a false #if / #elseif: finds the branch to take (or the #end). */
static void skip_false_if(pz *P, const pz_tok *d)
{
    for (;;) {
        int kw = skip_to(P, d, "#if", 1);
        if (kw == KW_end)
            return;
        if (kw == KW_else) {
            push_cond(P, CK_ELSE, d);
            return;
        }
        if (kw == KW_elseif) {
            if (cond_true(P)) {
                push_cond(P, CK_IF, d);
                return;
            }
        }
        /* #case/#range/#break at depth 0 of an #if: not ours, keep skipping */
    }
}

static void dir_if(pz *P, const pz_tok *d, int kind)
{
    int take;
    if (kind == KW_if) {
        take = cond_true(P);
    } else {
        pz_expect(P, '(', "after #ifdef");
        P->no_expand = 1;
        const pz_tok *t = pz_next(P);
        P->no_expand = 0;
        int defined = 0;
        if (t->type == TK_IDENT) {
            pz_sym *s = pz_lookup(P, t->s, t->len);
            defined = s && s->val.type != PV_NONE;
        } else if (t->type != TK_KW) {
            char b[64];
            pz_fatal_at(P, t, "expected an identifier, found %s", pz_tok_desc(P, t, b, sizeof b));
        }
        pz_expect(P, ')', "after the identifier");
        take = kind == KW_ifdef ? defined : !defined;
    }
    if (take)
        push_cond(P, CK_IF, d);
    else
        skip_false_if(P, d);
}

/* Looks for the #case / #range / #else of a #switch to take. */
static void switch_find(pz *P, const pz_tok *d, pz_cond *c)
{
    for (;;) {
        int kw = skip_to(P, d, "#switch", 1);
        if (kw == KW_end) {
            P->nconds--;
            return;
        }
        if (kw == KW_case || kw == KW_range) {
            pz_expect(P, '(', "after #case");
            double a = pz_float(P), b = a;
            if (kw == KW_range) {
                pz_expect(P, ',', "in #range");
                b = pz_float(P);
            }
            pz_expect(P, ')', "to end the condition");
            int hit = kw == KW_case ? fabs(c->value - a) < 1e-10 : c->value >= a && c->value <= b;
            if (hit) {
                c->matched = 1;
                return;
            }
        } else if (kw == KW_else) {
            return;
        }
    }
}

static void dir_switch(pz *P, const pz_tok *d)
{
    double v = held_float(P);
    pz_cond *c = push_cond(P, CK_SWITCH, d);
    c->value = v;
    switch_find(P, d, c);
}

/* #case / #range reached while running a case: no #break, so fall through. */
static void dir_case(pz *P, const pz_tok *d)
{
    pz_cond *c = top_cond(P);
    if (!c || c->kind != CK_SWITCH)
        pz_fatal_at(P, d, "#%.*s outside #switch", d->len, d->s);
    pz_expect(P, '(', "after #case");
    pz_float(P);
    if (d->kw == KW_range) {
        pz_expect(P, ',', "in #range");
        pz_float(P);
    }
    pz_expect(P, ')', "to end the condition");
}

/* #break: leaves the innermost #switch, #while or #for (3.7 allows loops too). */
static void dir_break(pz *P, const pz_tok *d)
{
    int base = P->frames[P->nframes - 1].cond_base;
    int i = P->nconds - 1;
    while (i >= base && P->conds[i].kind != CK_SWITCH && P->conds[i].kind != CK_WHILE &&
           P->conds[i].kind != CK_FOR)
        i--;
    if (i < base)
        pz_fatal_at(P, d, "#break outside #switch, #while or #for");
    int ends = P->nconds - i;
    pz_tok open;
    memset(&open, 0, sizeof open);
    open.file = P->conds[i].file;
    open.line = P->conds[i].line;
    open.col = P->conds[i].col;
    for (int k = 0; k < ends; k++)
        skip_to(P, &open, "#switch", 0);
    P->nconds = i;
}

static void dir_else(pz *P, const pz_tok *d)
{
    pz_cond *c = top_cond(P);
    if (c && c->kind == CK_SWITCH)
        return; /* falling through a case into #else: keep going */
    if (!c || c->kind != CK_IF)
        pz_fatal_at(P, d, "#%.*s without #if", d->len, d->s);
    pz_tok open = *d;
    open.file = c->file;
    open.line = c->line;
    open.col = c->col;
    skip_to(P, &open, "#if", 0);
    P->nconds--;
}

static void dir_while(pz *P, const pz_tok *d)
{
    pz_cond tmp;
    save_resume(P, &tmp);
    if (!cond_true(P)) {
        skip_to(P, d, "#while", 0);
        return;
    }
    pz_cond *c = push_cond(P, CK_WHILE, d);
    c->rp = tmp.rp;
    c->rline = tmp.rline;
    c->rline_start = tmp.rline_start;
}

static void set_float(pz *P, const char *name, int len, double v)
{
    pz_sym *s = pz_lookup(P, name, len);
    if (!s)
        s = pz_define(P, name, len, 1);
    s->val.type = PV_NUM;
    s->val.n = 1;
    s->val.v[0] = v;
    s->val.ptr = NULL;
}

static void dir_for(pz *P, const pz_tok *d)
{
    pz_expect(P, '(', "after #for");
    P->no_expand = 1;
    const pz_tok *t = pz_next(P);
    P->no_expand = 0;
    if (t->type != TK_IDENT) {
        char b[64];
        pz_fatal_at(P, t, "expected the loop identifier, found %s", pz_tok_desc(P, t, b, sizeof b));
    }
    const char *name = t->s;
    int len = t->len;
    pz_expect(P, ',', "after the #for identifier");
    double start = pz_float(P);
    pz_expect(P, ',', "after the #for start value");
    double end = pz_float(P);
    double step = 1;
    if (pz_accept(P, ','))
        step = pz_float(P);
    pz_expect(P, ')', "to end #for");
    if (step == 0)
        pz_fatal_at(P, d, "#for step must not be zero");
    set_float(P, name, len, start);
    if ((step > 0 && start > end + 1e-10) || (step < 0 && start < end - 1e-10)) {
        skip_to(P, d, "#for", 0);
        return;
    }
    pz_cond *c = push_cond(P, CK_FOR, d);
    c->var = name;
    c->varlen = len;
    c->end = end;
    c->step = step;
    save_resume(P, c);
}

/* ---- macros ---- */

static void dir_macro(pz *P, const pz_tok *d)
{
    P->no_expand = 1;
    pz_tok name = *pz_next(P);
    P->no_expand = 0;
    if (name.type != TK_IDENT) {
        char b[64];
        pz_fatal_at(P, &name, "expected the macro name, found %s", pz_tok_desc(P, &name, b, sizeof b));
    }
    pz_macro *m = pz_alloc(P, sizeof *m);
    m->name = name.s;
    m->namelen = name.len;
    pz_expect(P, '(', "after the macro name");
    if (!pz_accept(P, ')')) {
        for (;;) {
            P->no_expand = 1;
            const pz_tok *t = pz_next(P);
            P->no_expand = 0;
            if (t->type != TK_IDENT) {
                char b[64];
                pz_fatal_at(P, t, "expected a parameter name, found %s", pz_tok_desc(P, t, b, sizeof b));
            }
            if (m->nparams >= 32)
                pz_fatal_at(P, t, "too many macro parameters");
            m->params[m->nparams] = t->s;
            m->paramlens[m->nparams++] = t->len;
            t = pz_next(P);
            if (t->type == ')')
                break;
            if (t->type != ',') {
                char b[64];
                pz_fatal_at(P, t, "expected ',' or ')' in the parameter list, found %s",
                            pz_tok_desc(P, t, b, sizeof b));
            }
        }
    }
    drop_pushback(P);
    pz_frame *f = &P->frames[P->nframes - 1];
    m->src = f->src;
    m->body = f->p;
    m->line = f->line;
    m->line_start = f->line_start;
    skip_to(P, d, "#macro", 0);
    pz_sym *s = pz_define(P, name.s, name.len, 0);
    s->val.type = PV_MACRO;
    s->val.ptr = m;
}

void pz_call_macro(pz *P, const pz_tok *name, pz_macro *m)
{
    pz_value args[32];
    pz_sym *refs[32];
    int n = 0;
    pz_expect(P, '(', "to call the macro");
    if (!pz_accept(P, ')')) {
        for (;;) {
            pz_sym *ref = NULL;
            pz_value v = macro_arg(P, &ref);
            if (n < 32) {
                args[n] = v;
                refs[n] = ref;
            }
            n++;
            const pz_tok *t = pz_next(P);
            if (t->type == ')')
                break;
            if (t->type != ',') {
                char b[64];
                pz_fatal_at(P, t, "expected ',' or ')' in the macro arguments, found %s",
                            pz_tok_desc(P, t, b, sizeof b));
            }
        }
    }
    if (n != m->nparams)
        pz_fatal_at(P, name, "macro '%.*s' takes %d parameter%s, %d given", m->namelen, m->name,
                    m->nparams, m->nparams == 1 ? "" : "s", n);
    drop_pushback(P);
    pz_push_scope(P);
    for (int i = 0; i < n; i++) {
        pz_sym *s = pz_define(P, m->params[i], m->paramlens[i], 1);
        s->val = args[i];
        s->ref = refs[i];
    }
    pz_push_frame(P, m->src, m->body, m->line, m->line_start, FR_MACRO);
    pz_frame *f = &P->frames[P->nframes - 1];
    f->scope_base = P->nscopes - 1;
    f->call_file = name->file;
    f->call_line = name->line;
    f->call_col = name->col;
    f->macro_name = m->name;
    f->macro_len = m->namelen;
    push_cond(P, CK_MACRO, name);
}

static void dir_end(pz *P, const pz_tok *d)
{
    pz_cond *c = top_cond(P);
    if (!c) {
        pz_error_at(P, d, "#end without #if, #while, #for, #switch or #macro");
        return;
    }
    switch (c->kind) {
    case CK_IF:
    case CK_ELSE:
    case CK_SWITCH:
        P->nconds--;
        return;
    case CK_WHILE: {
        pz_cond save = *c;
        resume(P, c);
        if (!cond_true(P)) {
            pz_tok open = *d;
            open.file = save.file;
            open.line = save.line;
            open.col = save.col;
            skip_to(P, &open, "#while", 0);
            P->nconds--;
        }
        return;
    }
    case CK_FOR: {
        pz_sym *s = pz_lookup(P, c->var, c->varlen);
        if (!s || s->val.type != PV_NUM)
            pz_fatal_at(P, d, "the #for identifier '%.*s' is no longer a float", c->varlen, c->var);
        double v = s->val.v[0] + c->step;
        s->val.n = 1;
        s->val.v[0] = v;
        if ((c->step > 0 && v > c->end + 1e-10) || (c->step < 0 && v < c->end - 1e-10))
            P->nconds--;
        else
            resume(P, c);
        return;
    }
    case CK_MACRO: {
        P->nconds--;
        pz_frame *f = &P->frames[P->nframes - 1];
        while (P->nscopes > f->scope_base)
            pz_pop_scope(P);
        P->nframes--;
        return;
    }
    }
}

/* ---- #declare, #include, messages ---- */

static pz_value *array_slot(pz *P, pz_value *arr, const pz_tok *at)
{
    pz_value *cur = arr;
    while (pz_peek(P)->type == '[') {
        if (cur->type != PV_ARRAY)
            pz_fatal_at(P, at, "'%.*s' is not an array", at->len, at->s);
        pz_array *a = cur->ptr;
        size_t idx = 0;
        for (int dim = 0; dim < a->ndims; dim++) {
            pz_expect(P, '[', "for the array index");
            pz_tok it = *pz_peek(P);
            double f = pz_float(P);
            pz_expect(P, ']', "after the array index");
            if (!(f >= 0 && (int)f < a->dims[dim]))
                pz_fatal_at(P, &it, "array index %g out of range 0..%d", f, a->dims[dim] - 1);
            idx = idx * (size_t)a->dims[dim] + (size_t)(int)f;
        }
        cur = &a->elems[idx];
    }
    return cur;
}

static void dir_declare(pz *P, const pz_tok *d, int local)
{
    P->no_expand = 1;
    pz_tok name = *pz_next(P);
    P->no_expand = 0;
    if (name.type == TK_KW && name.kw == KW_deprecated) {
        /* #declare deprecated [once] "message" Name = ...: luz does not warn on use */
        pz_accept_kw(P, KW_once);
        pz_string(P);
        P->no_expand = 1;
        name = *pz_next(P);
        P->no_expand = 0;
    }
    if (name.type == TK_KW) {
        pz_fatal_at(P, &name, "'%.*s' is a keyword and cannot be declared", name.len, name.s);
    } else if (name.type != TK_IDENT) {
        char b[64];
        pz_fatal_at(P, &name, "expected an identifier after #%.*s, found %s", d->len, d->s,
                    pz_tok_desc(P, &name, b, sizeof b));
    }
    pz_value *slot = NULL;
    if (pz_peek(P)->type == '[') {
        pz_sym *s = pz_lookup(P, name.s, name.len);
        if (!s)
            pz_fatal_at(P, &name, "unknown identifier '%.*s'", name.len, name.s);
        slot = array_slot(P, &s->val, &name);
    }
    pz_expect(P, '=', "in the declaration");
    /*
     * The peeks at the end of the value (for an operator, for the optional
     * ';') must not run the next directive before this one is stored, so
     * this frame's directives are held back then.  A value in braces may
     * contain directives, so it is read normally and only the ';' is held.
     */
    int frame = P->nframes;
    const pz_tok *first = pz_peek(P);
    int braced = first->type == TK_KW &&
                 (pz_is_object_kw(first->kw) || first->kw == KW_texture || first->kw == KW_pigment ||
                  first->kw == KW_finish || first->kw == KW_interior || first->kw == KW_camera ||
                  first->kw == KW_transform || first->kw == KW_array || first->kw == KW_material);
    int save = P->hold_frame;
    if (!braced)
        P->hold_frame = frame;
    pz_value v = pz_rvalue(P);
    P->hold_frame = frame;
    pz_accept(P, ';');
    P->hold_frame = save;
    if (!slot && !local) {
        pz_sym *s = pz_lookup(P, name.s, name.len);
        if (s && s->ref) { /* a by-reference macro parameter (see macro_arg) */
            s->val = v;
            slot = &s->ref->val;
        }
    }
    if (!slot) {
        pz_sym *s = pz_define(P, name.s, name.len, local);
        slot = &s->val;
    }
    *slot = v;
}

static int file_readable(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return 0;
    fclose(f);
    return 1;
}

/* Include search (issue 2): the including file's folder, the scene's folder,
 * the -I folders, then POV-Ray's installed include folder. */
static char *find_include(pz *P, const char *name)
{
    char buf[4096];
    if (name[0] == '/')
        return file_readable(name) ? pz_strndup(P, name, strlen(name)) : NULL;
    const char *dirs[3 + 64];
    size_t nd = 0;
    dirs[nd++] = P->frames[P->nframes - 1].src->dir;
    dirs[nd++] = P->main_dir;
    for (size_t i = 0; i < P->opt.ninclude_dirs && nd < 66; i++)
        dirs[nd++] = P->opt.include_dirs[i];
    if (!P->opt.no_system_includes && nd < 67)
        dirs[nd++] = "/usr/share/povray-3.7/include";
    for (size_t i = 0; i < nd; i++) {
        const char *dir = dirs[i] ? dirs[i] : "";
        size_t dl = strlen(dir);
        const char *sep = dl && dir[dl - 1] != '/' ? "/" : "";
        if ((size_t)snprintf(buf, sizeof buf, "%s%s%s", dir, sep, name) >= sizeof buf)
            continue;
        if (file_readable(buf))
            return pz_strndup(P, buf, strlen(buf));
    }
    return NULL;
}

static void dir_include(pz *P, const pz_tok *d)
{
    pz_tok at = *pz_peek(P);
    char *name = pz_string(P);
    char *path = find_include(P, name);
    if (!path)
        pz_fatal_at(P, &at, "cannot find include file '%s'", name);
    int depth = 0, loop = 0;
    for (int i = 0; i < P->nframes; i++) {
        if (P->frames[i].kind == FR_FILE) {
            depth++;
            if (strcmp(P->frames[i].src->name, path) == 0)
                loop = 1;
        }
    }
    if (depth > PZ_MAX_INCLUDE_DEPTH) {
        if (loop)
            pz_fatal_at(P, d, "include loop: '%s' includes itself (more than %d levels)", name,
                        PZ_MAX_INCLUDE_DEPTH);
        pz_fatal_at(P, d, "includes nested more than %d levels deep", PZ_MAX_INCLUDE_DEPTH);
    }
    drop_pushback(P);
    pz_src *src = pz_load_file(P, path, &at);
    if (!src)
        pz_fatal_at(P, &at, "cannot open include file '%s': %s", path, strerror(errno));
    pz_push_scope(P);
    pz_push_frame(P, src, src->text, 1, src->text, FR_FILE);
    P->frames[P->nframes - 1].scope_base = P->nscopes - 1;
}

/* #default { texture {...} | pigment {...} | finish {...} }: the texture new textures start from. */
static void dir_default(pz *P)
{
    pz_tok open = *pz_expect(P, '{', "after #default");
    for (;;) {
        pz_tok t = *pz_next(P);
        if (t.type == TK_KW && t.kw == KW_texture)
            P->deftex = *pz_texture_block(P);
        else if (t.type == TK_KW && t.kw == KW_pigment)
            pz_pigment_block(P, &P->deftex.pigment);
        else if (t.type == TK_KW && t.kw == KW_finish)
            pz_finish_block(P, &P->deftex.finish);
        else if (t.type == TK_KW && t.kw == KW_UNSUPPORTED)
            pz_fatal_at(P, &t, "'%.*s' is not supported by luz", t.len, t.s);
        else {
            pz_unget(P);
            break;
        }
        P->deftex_set = 1;
    }
    pz_close(P, &open, "#default");
}

void pz_debug_flush(pz *P)
{
    if (P->debug_len) {
        pz_warn_at(P, &P->debug_at, LUZ_SEVERITY_NOTE, "%.*s", (int)P->debug_len, P->debug_line);
        P->debug_len = 0;
    }
}

/* #debug text is a stream: one note per line, at the #debug that began the line. */
static void debug_text(pz *P, const pz_tok *d, const char *s)
{
    for (; *s; s++) {
        if (P->debug_len == 0)
            P->debug_at = *d;
        if (*s == '\n') {
            if (P->debug_len == 0)
                P->debug_line[P->debug_len++] = ' '; /* an empty line */
            pz_debug_flush(P);
        } else if (*s != '\r') {
            if (P->debug_len == sizeof P->debug_line)
                pz_debug_flush(P);
            P->debug_line[P->debug_len++] = *s;
        }
    }
}

static void dir_message(pz *P, const pz_tok *d)
{
    const char *text = pz_string(P);
    size_t n = strlen(text);
    if (d->kw == KW_debug) {
        debug_text(P, d, text);
        return;
    }
    char *msg = pz_strndup(P, text, n);
    while (n && (msg[n - 1] == '\n' || msg[n - 1] == '\r'))
        msg[--n] = '\0';
    if (d->kw == KW_warning)
        pz_warn_at(P, d, LUZ_SEVERITY_WARNING, "%s", msg);
    else
        pz_fatal_at(P, d, "#error: %s", msg);
}

static void directive(pz *P, pz_tok d)
{
    switch (d.kw) {
    case KW_include: dir_include(P, &d); break;
    case KW_declare: dir_declare(P, &d, 0); break;
    case KW_local: dir_declare(P, &d, 1); break;
    case KW_undef: {
        P->no_expand = 1;
        const pz_tok *t = pz_next(P);
        P->no_expand = 0;
        if (t->type == TK_IDENT)
            pz_undef(P, t->s, t->len);
        else
            pz_fatal_at(P, t, "expected an identifier after #undef");
        break;
    }
    case KW_if:
    case KW_ifdef:
    case KW_ifndef: dir_if(P, &d, d.kw); break;
    case KW_else:
    case KW_elseif: dir_else(P, &d); break;
    case KW_end: dir_end(P, &d); break;
    case KW_switch: dir_switch(P, &d); break;
    case KW_case:
    case KW_range: dir_case(P, &d); break;
    case KW_break: dir_break(P, &d); break;
    case KW_while: dir_while(P, &d); break;
    case KW_for: dir_for(P, &d); break;
    case KW_macro: dir_macro(P, &d); break;
    case KW_version:
        P->version = held_float(P);
        pz_accept(P, ';');
        break;
    case KW_debug:
    case KW_warning:
    case KW_error: dir_message(P, &d); break;
    case KW_default: dir_default(P); break;
    default:
        if (d.kw == KW_UNSUPPORTED)
            pz_fatal_at(P, &d, "'#%.*s' is not supported by luz", d.len, d.s);
        pz_fatal_at(P, &d, "unknown directive '#%.*s'", d.len, d.s);
    }
}
