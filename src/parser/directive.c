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

#define LZ_POV_MAX_INCLUDE_DEPTH 32
/* A guard against endless loops; a scene placing more objects in one loop would not fit in memory. */
#define LZ_POV_MAX_LOOP 20000000

static void directive(lz_pov *P, lz_pov_tok d);
static void run_directive(lz_pov *P, lz_pov_tok d);

/* ---- frames ---- */

/* The current frame ended; returns 1 if reading goes on in an outer frame. */
static int end_frame(lz_pov *P, const lz_pov_tok *t)
{
    lz_pov_frame *f = &P->frames[P->nframes - 1];
    if (P->nconds > f->cond_base) {
        lz_pov_cond *c = &P->conds[P->nconds - 1];
        lz_pov_tok at = *t;
        at.file = c->file;
        at.line = c->line;
        at.col = c->col;
        lz_pov_fatal_at(P, &at, "this directive has no matching #end");
    }
    if (f->kind == FR_MACRO)
        lz_pov_fatal_at(P, t, "macro body runs past the end of the file");
    if (P->nframes == 1)
        return 0;
    while (P->nscopes > f->scope_base)
        lz_pov_pop_scope(P);
    P->nframes--;
    return 1;
}

/*
 * One macro argument.  A bare identifier is passed by reference, as in
 * POV-Ray: #declare of the parameter inside the macro also changes the
 * caller's identifier (which need not exist yet: output parameters).
 */
static lz_pov_value macro_arg(lz_pov *P, lz_pov_sym **ref)
{
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == TK_IDENT) {
        lz_pov_tok id = *lz_pov_next(P);
        int next = lz_pov_peek(P)->type;
        if (next == ',' || next == ')') {
            lz_pov_sym *s = lz_pov_lookup(P, id.s, id.len);
            if (!s)
                s = lz_pov_define(P, id.s, id.len, 1); /* undefined until the macro declares it */
            *ref = s;
            return s->val;
        }
        lz_pov_push_token(P, &id);
    }
    return lz_pov_rvalue(P);
}

void lz_pov_call_macro(lz_pov *P, const lz_pov_tok *name, lz_pov_macro *m);

/*
 * Next token for the grammar: pushed-back tokens first, then the scanner;
 * directives are executed here, identifiers naming a macro start a call.
 * While a directive's own syntax is read (P->hold_frame: the whole directive,
 * except a braced #declare value), directives of that frame are handed back
 * as tokens instead, so peeking past "#declare A = 1" does not run the next
 * directive before A is stored, and "#macro M #end" is an error.  Macro
 * frames are never held: a macro called inside a directive runs normally.
 */
static void fetch(lz_pov *P, lz_pov_tok *t)
{
    for (;;) {
        if (P->nback) {
            *t = P->back[--P->nback];
        } else {
            lz_pov_scan(P, t);
            if (t->type == TK_EOF) {
                if (end_frame(P, t))
                    continue;
                return;
            }
        }
        /*
         * A macro name starts a call, except while a directive peeks past its
         * own end (hold_macro_frame): "#version 3.7 M()" must not call M
         * before the version is set.  The name then comes back from the
         * pushback and is called when the grammar really reads it.
         */
        if (t->type == TK_IDENT && !P->no_expand && P->hold_macro_frame != P->nframes) {
            lz_pov_sym *s = lz_pov_lookup(P, t->s, t->len);
            if (s && s->val.type == PV_MACRO) {
                lz_pov_tok name = *t;
                lz_pov_call_macro(P, &name, s->val.ptr);
                continue;
            }
        }
        if (t->type == TK_DIRECTIVE && P->hold_frame != P->nframes) {
            lz_pov_tok d = *t;
            directive(P, d);
            continue;
        }
        P->no_expand = 0;
        return;
    }
}

/* Before the scanner position is moved: puts a pushed-back token back into the text. */
static void drop_pushback(lz_pov *P)
{
    if (!P->nback)
        return;
    lz_pov_frame *f = &P->frames[P->nframes - 1];
    lz_pov_tok *t = &P->back[0];
    if (P->nback > 1 || t->type == TK_EOF || !t->raw || t->raw < f->src->text ||
        t->raw > f->p)
        lz_pov_fatal_at(P, t, "internal error: cannot move the scanner back");
    f->p = t->raw;
    f->line = t->line;
    f->line_start = t->raw - (t->col - 1);
    P->nback = 0;
}

static int skip_to(lz_pov *P, const lz_pov_tok *opened, const char *what, int stop_at_else)
{
    drop_pushback(P);
    return lz_pov_skip_to(P, opened, what, stop_at_else);
}

const lz_pov_tok *lz_pov_next(lz_pov *P)
{
    if (P->nback)
        P->cur = P->back[--P->nback];
    else
        fetch(P, &P->cur);
    return &P->cur;
}

void lz_pov_unget(lz_pov *P)
{
    if (P->nback >= 4)
        lz_pov_fatal_at(P, NULL, "internal error: token pushback overflow");
    P->back[P->nback++] = P->cur;
}

void lz_pov_push_token(lz_pov *P, const lz_pov_tok *t)
{
    if (P->nback >= 4)
        lz_pov_fatal_at(P, t, "internal error: token pushback overflow");
    P->back[P->nback++] = *t;
}

const lz_pov_tok *lz_pov_peek(lz_pov *P)
{
    lz_pov_next(P);
    lz_pov_unget(P);
    return &P->back[P->nback - 1];
}

int lz_pov_accept(lz_pov *P, int type)
{
    if (lz_pov_peek(P)->type == type) {
        lz_pov_next(P);
        return 1;
    }
    return 0;
}

int lz_pov_accept_kw(lz_pov *P, int kw)
{
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == TK_KW && t->kw == kw) {
        lz_pov_next(P);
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

const lz_pov_tok *lz_pov_expect(lz_pov *P, int type, const char *context)
{
    const lz_pov_tok *t = lz_pov_next(P);
    if (t->type != type) {
        char b1[8], b2[64];
        lz_pov_fatal_at(P, t, "expected %s%s%s, found %s", type_name(type, b1),
                    context ? " " : "", context ? context : "", lz_pov_tok_desc(P, t, b2, sizeof b2));
    }
    return t;
}

void lz_pov_expect_kw(lz_pov *P, int kw, const char *context)
{
    const lz_pov_tok *t = lz_pov_next(P);
    if (t->type != TK_KW || t->kw != kw) {
        char b[64];
        lz_pov_fatal_at(P, t, "expected '%s'%s%s, found %s", lz_pov_kw_name(kw), context ? " " : "",
                    context ? context : "", lz_pov_tok_desc(P, t, b, sizeof b));
    }
}

void lz_pov_close(lz_pov *P, const lz_pov_tok *open, const char *what)
{
    const lz_pov_tok *t = lz_pov_next(P);
    if (t->type == '}')
        return;
    if (t->type == TK_EOF)
        lz_pov_fatal_at(P, open, "unterminated %s: this '{' is never closed", what);
    char b[64];
    lz_pov_fatal_at(P, t, "expected '}' to close %s, found %s", what, lz_pov_tok_desc(P, t, b, sizeof b));
}

void lz_pov_skip_block(lz_pov *P)
{
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type != '{')
        return;
    lz_pov_tok open = *lz_pov_next(P);
    int depth = 1;
    while (depth > 0) {
        t = lz_pov_next(P);
        if (t->type == '{')
            depth++;
        else if (t->type == '}')
            depth--;
        else if (t->type == TK_EOF)
            lz_pov_fatal_at(P, &open, "unterminated block: this '{' is never closed");
    }
}

void lz_pov_unsupported(lz_pov *P, const lz_pov_tok *t)
{
    lz_pov_error_at(P, t, "'%.*s' is not supported by luz", t->len, t->s);
}

/* ---- conditions ---- */

static lz_pov_cond *push_cond(lz_pov *P, lz_pov_ckind kind, const lz_pov_tok *at)
{
    if (P->nconds >= LZ_POV_MAX_CONDS)
        lz_pov_fatal_at(P, at, "directives nested too deeply");
    lz_pov_cond *c = &P->conds[P->nconds++];
    memset(c, 0, sizeof *c);
    c->kind = kind;
    c->frame = P->nframes - 1;
    c->file = at->file;
    c->line = at->line;
    c->col = at->col;
    return c;
}

/* The innermost open block of the current frame, or NULL. */
static lz_pov_cond *top_cond(lz_pov *P)
{
    if (P->nconds <= P->frames[P->nframes - 1].cond_base)
        return NULL;
    return &P->conds[P->nconds - 1];
}

static void save_resume(lz_pov *P, lz_pov_cond *c)
{
    lz_pov_frame *f = &P->frames[P->nframes - 1];
    c->rp = f->p;
    c->rline = f->line;
    c->rline_start = f->line_start;
}

static void resume(lz_pov *P, const lz_pov_cond *c)
{
    drop_pushback(P);
    lz_pov_frame *f = &P->frames[P->nframes - 1];
    f->p = c->rp;
    f->line = c->rline;
    f->line_start = c->rline_start;
}

/* A float parsed with this frame's directives held back (see fetch). */
static double held_float(lz_pov *P)
{
    int save = P->hold_frame, save_m = P->hold_macro_frame;
    P->hold_frame = P->hold_macro_frame = P->nframes;
    double v = lz_pov_float(P);
    P->hold_frame = save;
    P->hold_macro_frame = save_m;
    return v;
}

/*
 * "( float )": the conditions of #if #elseif #while #switch, in parentheses
 * as POV-Ray requires.  Nothing after the ')' is read, so no directive or
 * macro of the branch runs early, and macros inside the condition work.
 */
static double paren_float(lz_pov *P, const char *what)
{
    lz_pov_expect(P, '(', what);
    double v = lz_pov_float(P);
    lz_pov_expect(P, ')', "to end the condition");
    return v;
}

static int cond_true(lz_pov *P)
{
    double v = paren_float(P, "before the condition");
    return fabs(v) > 1e-10; /* POV-Ray: a float is true when it is not (nearly) zero */
}

/* After a false #if / #elseif: finds the branch to take (or the #end). */
static void skip_false_if(lz_pov *P, const lz_pov_tok *d)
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

static void dir_if(lz_pov *P, const lz_pov_tok *d, int kind)
{
    int take;
    if (kind == KW_if) {
        take = cond_true(P);
    } else {
        lz_pov_expect(P, '(', "after #ifdef");
        P->no_expand = 1;
        const lz_pov_tok *t = lz_pov_next(P);
        P->no_expand = 0;
        int defined = 0;
        if (t->type == TK_IDENT) {
            lz_pov_sym *s = lz_pov_lookup(P, t->s, t->len);
            defined = s && s->val.type != PV_NONE;
        } else if (t->type != TK_KW) {
            char b[64];
            lz_pov_fatal_at(P, t, "expected an identifier, found %s", lz_pov_tok_desc(P, t, b, sizeof b));
        }
        lz_pov_expect(P, ')', "after the identifier");
        take = kind == KW_ifdef ? defined : !defined;
    }
    if (take)
        push_cond(P, CK_IF, d);
    else
        skip_false_if(P, d);
}

/* Looks for the #case / #range / #else of a #switch to take. */
static void switch_find(lz_pov *P, const lz_pov_tok *d, lz_pov_cond *c)
{
    for (;;) {
        int kw = skip_to(P, d, "#switch", 1);
        if (kw == KW_end) {
            P->nconds--;
            return;
        }
        if (kw == KW_case || kw == KW_range) {
            lz_pov_expect(P, '(', "after #case");
            double a = lz_pov_float(P), b = a;
            if (kw == KW_range) {
                lz_pov_expect(P, ',', "in #range");
                b = lz_pov_float(P);
            }
            lz_pov_expect(P, ')', "to end the condition");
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

static void dir_switch(lz_pov *P, const lz_pov_tok *d)
{
    double v = paren_float(P, "after #switch");
    lz_pov_cond *c = push_cond(P, CK_SWITCH, d);
    c->value = v;
    switch_find(P, d, c);
}

/* #case / #range reached while running a case: no #break, so fall through. */
static void dir_case(lz_pov *P, const lz_pov_tok *d)
{
    lz_pov_cond *c = top_cond(P);
    if (!c || c->kind != CK_SWITCH)
        lz_pov_fatal_at(P, d, "#%.*s outside #switch", d->len, d->s);
    lz_pov_expect(P, '(', "after #case");
    lz_pov_float(P);
    if (d->kw == KW_range) {
        lz_pov_expect(P, ',', "in #range");
        lz_pov_float(P);
    }
    lz_pov_expect(P, ')', "to end the condition");
}

/* #break: leaves the innermost #switch, #while or #for (3.7 allows loops too). */
static void dir_break(lz_pov *P, const lz_pov_tok *d)
{
    int base = P->frames[P->nframes - 1].cond_base;
    int i = P->nconds - 1;
    while (i >= base && P->conds[i].kind != CK_SWITCH && P->conds[i].kind != CK_WHILE &&
           P->conds[i].kind != CK_FOR)
        i--;
    if (i < base)
        lz_pov_fatal_at(P, d, "#break outside #switch, #while or #for");
    int ends = P->nconds - i;
    lz_pov_tok open;
    memset(&open, 0, sizeof open);
    open.file = P->conds[i].file;
    open.line = P->conds[i].line;
    open.col = P->conds[i].col;
    for (int k = 0; k < ends; k++)
        skip_to(P, &open, "#switch", 0);
    P->nconds = i;
}

static void dir_else(lz_pov *P, const lz_pov_tok *d)
{
    lz_pov_cond *c = top_cond(P);
    if (c && c->kind == CK_SWITCH)
        return; /* falling through a case into #else: keep going */
    if (!c || c->kind != CK_IF)
        lz_pov_fatal_at(P, d, "#%.*s without #if", d->len, d->s);
    lz_pov_tok open = *d;
    open.file = c->file;
    open.line = c->line;
    open.col = c->col;
    skip_to(P, &open, "#if", 0);
    P->nconds--;
}

static void dir_while(lz_pov *P, const lz_pov_tok *d)
{
    lz_pov_cond tmp;
    save_resume(P, &tmp);
    if (!cond_true(P)) {
        skip_to(P, d, "#while", 0);
        return;
    }
    lz_pov_cond *c = push_cond(P, CK_WHILE, d);
    c->rp = tmp.rp;
    c->rline = tmp.rline;
    c->rline_start = tmp.rline_start;
}

static void set_float(lz_pov *P, const char *name, int len, double v)
{
    lz_pov_sym *s = lz_pov_lookup(P, name, len);
    if (!s)
        s = lz_pov_define(P, name, len, 1);
    s->val.type = PV_NUM;
    s->val.n = 1;
    s->val.v[0] = v;
    s->val.ptr = NULL;
}

static void dir_for(lz_pov *P, const lz_pov_tok *d)
{
    lz_pov_expect(P, '(', "after #for");
    P->no_expand = 1;
    const lz_pov_tok *t = lz_pov_next(P);
    P->no_expand = 0;
    if (t->type != TK_IDENT) {
        char b[64];
        lz_pov_fatal_at(P, t, "expected the loop identifier, found %s", lz_pov_tok_desc(P, t, b, sizeof b));
    }
    const char *name = t->s;
    int len = t->len;
    lz_pov_expect(P, ',', "after the #for identifier");
    double start = lz_pov_float(P);
    lz_pov_expect(P, ',', "after the #for start value");
    double end = lz_pov_float(P);
    double step = 1;
    if (lz_pov_accept(P, ','))
        step = lz_pov_float(P);
    lz_pov_expect(P, ')', "to end #for");
    if (step == 0)
        lz_pov_fatal_at(P, d, "#for step must not be zero");
    set_float(P, name, len, start);
    if ((step > 0 && start > end + 1e-10) || (step < 0 && start < end - 1e-10)) {
        skip_to(P, d, "#for", 0);
        return;
    }
    lz_pov_cond *c = push_cond(P, CK_FOR, d);
    c->var = name;
    c->varlen = len;
    c->end = end;
    c->step = step;
    save_resume(P, c);
}

/* ---- macros ---- */

static void dir_macro(lz_pov *P, const lz_pov_tok *d)
{
    P->no_expand = 1;
    lz_pov_tok name = *lz_pov_next(P);
    P->no_expand = 0;
    if (name.type != TK_IDENT) {
        char b[64];
        lz_pov_fatal_at(P, &name, "expected the macro name, found %s", lz_pov_tok_desc(P, &name, b, sizeof b));
    }
    lz_pov_macro *m = lz_pov_alloc(P, sizeof *m);
    m->name = name.s;
    m->namelen = name.len;
    lz_pov_expect(P, '(', "after the macro name");
    if (!lz_pov_accept(P, ')')) {
        for (;;) {
            P->no_expand = 1;
            const lz_pov_tok *t = lz_pov_next(P);
            P->no_expand = 0;
            if (t->type != TK_IDENT) {
                char b[64];
                lz_pov_fatal_at(P, t, "expected a parameter name, found %s", lz_pov_tok_desc(P, t, b, sizeof b));
            }
            if (m->nparams >= 32)
                lz_pov_fatal_at(P, t, "too many macro parameters");
            m->params[m->nparams] = t->s;
            m->paramlens[m->nparams++] = t->len;
            t = lz_pov_next(P);
            if (t->type == ')')
                break;
            if (t->type != ',') {
                char b[64];
                lz_pov_fatal_at(P, t, "expected ',' or ')' in the parameter list, found %s",
                            lz_pov_tok_desc(P, t, b, sizeof b));
            }
        }
    }
    drop_pushback(P);
    lz_pov_frame *f = &P->frames[P->nframes - 1];
    m->src = f->src;
    m->body = f->p;
    m->line = f->line;
    m->line_start = f->line_start;
    skip_to(P, d, "#macro", 0);
    lz_pov_sym *s = lz_pov_define(P, name.s, name.len, 0);
    s->val.type = PV_MACRO;
    s->val.ptr = m;
}

void lz_pov_call_macro(lz_pov *P, const lz_pov_tok *name, lz_pov_macro *m)
{
    lz_pov_value args[32];
    lz_pov_sym *refs[32];
    int n = 0;
    lz_pov_expect(P, '(', "to call the macro");
    if (!lz_pov_accept(P, ')')) {
        for (;;) {
            lz_pov_sym *ref = NULL;
            lz_pov_value v = macro_arg(P, &ref);
            if (n < 32) {
                args[n] = v;
                refs[n] = ref;
            }
            n++;
            const lz_pov_tok *t = lz_pov_next(P);
            if (t->type == ')')
                break;
            if (t->type != ',') {
                char b[64];
                lz_pov_fatal_at(P, t, "expected ',' or ')' in the macro arguments, found %s",
                            lz_pov_tok_desc(P, t, b, sizeof b));
            }
        }
    }
    if (n != m->nparams)
        lz_pov_fatal_at(P, name, "macro '%.*s' takes %d parameter%s, %d given", m->namelen, m->name,
                    m->nparams, m->nparams == 1 ? "" : "s", n);
    drop_pushback(P);
    lz_pov_push_scope(P);
    for (int i = 0; i < n; i++) {
        lz_pov_sym *s = lz_pov_define(P, m->params[i], m->paramlens[i], 1);
        s->val = args[i];
        s->ref = refs[i];
    }
    lz_pov_push_frame(P, m->src, m->body, m->line, m->line_start, FR_MACRO);
    lz_pov_frame *f = &P->frames[P->nframes - 1];
    f->scope_base = P->nscopes - 1;
    f->call_file = name->file;
    f->call_line = name->line;
    f->call_col = name->col;
    f->macro_name = m->name;
    f->macro_len = m->namelen;
    push_cond(P, CK_MACRO, name);
}

static void dir_end(lz_pov *P, const lz_pov_tok *d)
{
    lz_pov_cond *c = top_cond(P);
    if (!c) {
        lz_pov_error_at(P, d, "#end without #if, #while, #for, #switch or #macro");
        return;
    }
    switch (c->kind) {
    case CK_IF:
    case CK_ELSE:
    case CK_SWITCH:
        P->nconds--;
        return;
    case CK_WHILE: {
        if (++c->iterations > LZ_POV_MAX_LOOP)
            lz_pov_fatal_at(P, d, "#while ran more than %d times (an endless loop?)", LZ_POV_MAX_LOOP);
        lz_pov_cond save = *c;
        resume(P, c);
        if (!cond_true(P)) {
            lz_pov_tok open = *d;
            open.file = save.file;
            open.line = save.line;
            open.col = save.col;
            skip_to(P, &open, "#while", 0);
            P->nconds--;
        }
        return;
    }
    case CK_FOR: {
        if (++c->iterations > LZ_POV_MAX_LOOP)
            lz_pov_fatal_at(P, d, "#for ran more than %d times (an endless loop?)", LZ_POV_MAX_LOOP);
        lz_pov_sym *s = lz_pov_lookup(P, c->var, c->varlen);
        if (!s || s->val.type != PV_NUM)
            lz_pov_fatal_at(P, d, "the #for identifier '%.*s' is no longer a float", c->varlen, c->var);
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
        lz_pov_frame *f = &P->frames[P->nframes - 1];
        while (P->nscopes > f->scope_base)
            lz_pov_pop_scope(P);
        P->nframes--;
        return;
    }
    }
}

/* ---- #declare, #include, messages ---- */

static lz_pov_value *array_slot(lz_pov *P, lz_pov_value *arr, const lz_pov_tok *at)
{
    lz_pov_value *cur = arr;
    while (lz_pov_peek(P)->type == '[') {
        if (cur->type != PV_ARRAY)
            lz_pov_fatal_at(P, at, "'%.*s' is not an array", at->len, at->s);
        lz_pov_array *a = cur->ptr;
        size_t idx = 0;
        for (int dim = 0; dim < a->ndims; dim++) {
            lz_pov_expect(P, '[', "for the array index");
            lz_pov_tok it = *lz_pov_peek(P);
            double f = lz_pov_float(P);
            lz_pov_expect(P, ']', "after the array index");
            if (!(f >= 0 && (int)f < a->dims[dim]))
                lz_pov_fatal_at(P, &it, "array index %g out of range 0..%d", f, a->dims[dim] - 1);
            idx = idx * (size_t)a->dims[dim] + (size_t)(int)f;
        }
        cur = &a->elems[idx];
    }
    return cur;
}

static void dir_declare(lz_pov *P, const lz_pov_tok *d, int local)
{
    P->no_expand = 1;
    lz_pov_tok name = *lz_pov_next(P);
    P->no_expand = 0;
    if (name.type == TK_KW && name.kw == KW_deprecated) {
        /* #declare deprecated [once] "message" Name = ...: luz does not warn on use */
        lz_pov_accept_kw(P, KW_once);
        lz_pov_string(P);
        P->no_expand = 1;
        name = *lz_pov_next(P);
        P->no_expand = 0;
    }
    if (name.type == TK_KW) {
        lz_pov_fatal_at(P, &name, "'%.*s' is a keyword and cannot be declared", name.len, name.s);
    } else if (name.type != TK_IDENT) {
        char b[64];
        lz_pov_fatal_at(P, &name, "expected an identifier after #%.*s, found %s", d->len, d->s,
                    lz_pov_tok_desc(P, &name, b, sizeof b));
    }
    lz_pov_value *slot = NULL;
    if (lz_pov_peek(P)->type == '[') {
        lz_pov_sym *s = lz_pov_lookup(P, name.s, name.len);
        if (!s)
            lz_pov_fatal_at(P, &name, "unknown identifier '%.*s'", name.len, name.s);
        slot = array_slot(P, &s->val, &name);
    }
    lz_pov_expect(P, '=', "in the declaration");
    /*
     * The peeks at the end of the value (for an operator, for the optional
     * ';') must not run the next directive before this one is stored, so
     * this frame's directives are held back then.  A value in braces may
     * contain directives, so it is read normally and only the ';' is held.
     */
    int frame = P->nframes;
    const lz_pov_tok *first = lz_pov_peek(P);
    int braced = first->type == TK_KW &&
                 (lz_pov_is_object_kw(first->kw) || first->kw == KW_texture || first->kw == KW_pigment ||
                  first->kw == KW_finish || first->kw == KW_interior || first->kw == KW_camera ||
                  first->kw == KW_transform || first->kw == KW_array || first->kw == KW_material);
    int save = P->hold_frame, save_m = P->hold_macro_frame;
    P->hold_frame = braced ? 0 : frame;
    lz_pov_value v = lz_pov_rvalue(P);
    P->hold_frame = P->hold_macro_frame = frame;
    lz_pov_accept(P, ';');
    P->hold_frame = save;
    P->hold_macro_frame = save_m;
    if (!slot && !local) {
        lz_pov_sym *s = lz_pov_lookup(P, name.s, name.len);
        if (s && s->ref) { /* a by-reference macro parameter (see macro_arg) */
            s->val = v;
            slot = &s->ref->val;
        }
    }
    if (!slot) {
        lz_pov_sym *s = lz_pov_define(P, name.s, name.len, local);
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
static char *find_include(lz_pov *P, const char *name)
{
    char buf[4096];
    if (name[0] == '/')
        return file_readable(name) ? lz_pov_strndup(P, name, strlen(name)) : NULL;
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
            return lz_pov_strndup(P, buf, strlen(buf));
    }
    return NULL;
}

static void dir_include(lz_pov *P, const lz_pov_tok *d)
{
    lz_pov_tok at = *lz_pov_peek(P);
    char *name = lz_pov_string(P);
    char *path = find_include(P, name);
    if (!path)
        lz_pov_fatal_at(P, &at, "cannot find include file '%s'", name);
    int depth = 0, loop = 0;
    for (int i = 0; i < P->nframes; i++) {
        if (P->frames[i].kind == FR_FILE) {
            depth++;
            if (strcmp(P->frames[i].src->name, path) == 0)
                loop = 1;
        }
    }
    if (depth > LZ_POV_MAX_INCLUDE_DEPTH) {
        if (loop)
            lz_pov_fatal_at(P, d, "include loop: '%s' includes itself (more than %d levels)", name,
                        LZ_POV_MAX_INCLUDE_DEPTH);
        lz_pov_fatal_at(P, d, "includes nested more than %d levels deep", LZ_POV_MAX_INCLUDE_DEPTH);
    }
    drop_pushback(P);
    lz_pov_src *src = lz_pov_load_file(P, path, &at);
    if (!src)
        lz_pov_fatal_at(P, &at, "cannot open include file '%s': %s", path, strerror(errno));
    lz_pov_push_scope(P);
    lz_pov_push_frame(P, src, src->text, 1, src->text, FR_FILE);
    P->frames[P->nframes - 1].scope_base = P->nscopes - 1;
}

/* #default { texture {...} | pigment {...} | finish {...} }: the texture new textures start from. */
static void dir_default(lz_pov *P)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after #default");
    for (;;) {
        lz_pov_tok t = *lz_pov_next(P);
        if (t.type == TK_KW && t.kw == KW_texture)
            P->deftex = *lz_pov_texture_block(P);
        else if (t.type == TK_KW && t.kw == KW_pigment)
            lz_pov_pigment_block(P, &P->deftex.pigment);
        else if (t.type == TK_KW && t.kw == KW_finish)
            lz_pov_finish_block(P, &P->deftex.finish);
        else if (t.type == TK_KW && t.kw == KW_UNSUPPORTED)
            lz_pov_fatal_at(P, &t, "'%.*s' is not supported by luz", t.len, t.s);
        else {
            lz_pov_unget(P);
            break;
        }
        P->deftex_set = 1;
    }
    lz_pov_close(P, &open, "#default");
}

void lz_pov_debug_flush(lz_pov *P)
{
    if (P->debug_len) {
        lz_pov_warn_at(P, &P->debug_at, LUZ_SEVERITY_NOTE, "%.*s", (int)P->debug_len, P->debug_line);
        P->debug_len = 0;
    }
}

/* #debug text is a stream: one note per line, at the #debug that began the line. */
static void debug_text(lz_pov *P, const lz_pov_tok *d, const char *s)
{
    for (; *s; s++) {
        if (P->debug_len == 0)
            P->debug_at = *d;
        if (*s == '\n') {
            if (P->debug_len == 0)
                P->debug_line[P->debug_len++] = ' '; /* an empty line */
            lz_pov_debug_flush(P);
        } else if (*s != '\r') {
            if (P->debug_len == sizeof P->debug_line)
                lz_pov_debug_flush(P);
            P->debug_line[P->debug_len++] = *s;
        }
    }
}

static void dir_message(lz_pov *P, const lz_pov_tok *d)
{
    const char *text = lz_pov_string(P);
    size_t n = strlen(text);
    if (d->kw == KW_debug) {
        debug_text(P, d, text);
        return;
    }
    char *msg = lz_pov_strndup(P, text, n);
    while (n && (msg[n - 1] == '\n' || msg[n - 1] == '\r'))
        msg[--n] = '\0';
    if (d->kw == KW_warning)
        lz_pov_warn_at(P, d, LUZ_SEVERITY_WARNING, "%s", msg);
    else
        lz_pov_fatal_at(P, d, "#error: %s", msg);
}

/*
 * A directive's own syntax (its name, condition, parameter list ...) is read
 * with this frame's directives held back, so "#macro M #end" is an error
 * rather than an #end executed in the middle of the #macro.
 */
static void directive(lz_pov *P, lz_pov_tok d)
{
    int save = P->hold_frame;
    P->hold_frame = P->nframes;
    run_directive(P, d);
    P->hold_frame = save;
}

static void run_directive(lz_pov *P, lz_pov_tok d)
{
    switch (d.kw) {
    case KW_include: dir_include(P, &d); break;
    case KW_declare: dir_declare(P, &d, 0); break;
    case KW_local: dir_declare(P, &d, 1); break;
    case KW_undef: {
        P->no_expand = 1;
        const lz_pov_tok *t = lz_pov_next(P);
        P->no_expand = 0;
        if (t->type == TK_IDENT)
            lz_pov_undef(P, t->s, t->len);
        else
            lz_pov_fatal_at(P, t, "expected an identifier after #undef");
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
        lz_pov_accept(P, ';');
        break;
    case KW_debug:
    case KW_warning:
    case KW_error: dir_message(P, &d); break;
    case KW_default: dir_default(P); break;
    default:
        if (d.kw == KW_UNSUPPORTED)
            lz_pov_fatal_at(P, &d, "'#%.*s' is not supported by luz", d.len, d.s);
        lz_pov_fatal_at(P, &d, "unknown directive '#%.*s'", d.len, d.s);
    }
}
