/* SPDX-License-Identifier: MIT */
/*
 * expr.c - numeric expressions as POV-Ray evaluates them: floats and
 * vectors of 2 to 5 components (5 = a colour r g b f t) with promotion of a
 * float to every component and zero-padding of shorter vectors; operators
 * (lowest first) ?:  |  &  comparisons  + -  * /  unary + - !; vector
 * literals <a, b, ...> whose components stop at '>' (use parentheses for a
 * comparison inside); member access .x .y .z .t .u .v .red .green .blue
 * .filter .transmit .gray; the built-in constants and functions.
 */
#include "parser/pstate.h"

#include <math.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static lz_pov_value parse_cond(lz_pov *P);
static lz_pov_value parse_add(lz_pov *P);

static lz_pov_value num1(double f)
{
    lz_pov_value v;
    memset(&v, 0, sizeof v);
    v.type = PV_NUM;
    v.n = 1;
    v.v[0] = f;
    return v;
}

static lz_pov_value numv(int n, double a, double b, double c, double d, double e)
{
    lz_pov_value v = num1(a);
    v.n = n;
    v.v[1] = b;
    v.v[2] = c;
    v.v[3] = d;
    v.v[4] = e;
    return v;
}

/* POV-Ray's promotion: a float fills every component, a vector is padded with 0. */
static void promote(lz_pov_value *a, int n)
{
    if (a->n >= n)
        return;
    if (a->n == 1)
        for (int i = 1; i < n; i++)
            a->v[i] = a->v[0];
    else
        for (int i = a->n; i < n; i++)
            a->v[i] = 0;
    a->n = n;
}

static void need_num(lz_pov *P, const lz_pov_value *v, const lz_pov_tok *at)
{
    if (v->type != PV_NUM)
        lz_pov_fatal_at(P, at, "expected a float or vector expression");
}

static int ftoi(double f) { return f > 2e9 ? 2000000000 : f < -2e9 ? -2000000000 : (int)f; }

/* ---- function arguments ---- */

static int args(lz_pov *P, lz_pov_value *out, int max, const char *fname)
{
    lz_pov_expect(P, '(', fname);
    int n = 0;
    if (lz_pov_accept(P, ')'))
        return 0;
    for (;;) {
        lz_pov_tok at = *lz_pov_peek(P);
        lz_pov_value v = parse_cond(P);
        need_num(P, &v, &at);
        if (n >= max)
            lz_pov_fatal_at(P, &at, "too many arguments %s", fname);
        out[n++] = v;
        const lz_pov_tok *t = lz_pov_next(P);
        if (t->type == ')')
            return n;
        if (t->type != ',') {
            char b[64];
            lz_pov_fatal_at(P, t, "expected ',' or ')' in the arguments %s, found %s", fname,
                        lz_pov_tok_desc(P, t, b, sizeof b));
        }
    }
}

static void want_args(lz_pov *P, const lz_pov_tok *f, int got, int lo, int hi)
{
    if (got < lo || got > hi) {
        if (lo == hi)
            lz_pov_fatal_at(P, f, "'%.*s' takes %d argument%s, %d given", f->len, f->s, lo,
                        lo == 1 ? "" : "s", got);
        lz_pov_fatal_at(P, f, "'%.*s' takes %d to %d arguments, %d given", f->len, f->s, lo, hi, got);
    }
}

static lz_vec3 as_vec(lz_pov_value v)
{
    promote(&v, 3);
    return v3(v.v[0], v.v[1], v.v[2]);
}

static lz_pov_value from_vec(lz_vec3 a) { return numv(3, a.x, a.y, a.z, 0, 0); }

static double f_float(lz_pov *P, const lz_pov_tok *f, int lo, int hi, double *a)
{
    lz_pov_value v[8];
    char ctx[48];
    snprintf(ctx, sizeof ctx, "of '%.*s'", f->len > 20 ? 20 : f->len, f->s);
    int n = args(P, v, 8, ctx);
    want_args(P, f, n, lo, hi);
    for (int i = 0; i < n; i++) {
        if (v[i].n != 1)
            lz_pov_fatal_at(P, f, "'%.*s' expects float arguments", f->len, f->s);
        a[i] = v[i].v[0];
    }
    return n;
}

static lz_pov_value vector_func(lz_pov *P, const lz_pov_tok *f)
{
    lz_pov_value v[3];
    char ctx[48];
    snprintf(ctx, sizeof ctx, "of '%.*s'", f->len, f->s);
    int n = args(P, v, 3, ctx);
    switch (f->kw) {
    case KW_vlength:
        want_args(P, f, n, 1, 1);
        return num1(v3_len(as_vec(v[0])));
    case KW_vnormalize: {
        want_args(P, f, n, 1, 1);
        lz_vec3 a = as_vec(v[0]);
        double l = v3_len(a);
        if (l == 0)
            lz_pov_fatal_at(P, f, "vnormalize of a zero-length vector");
        return from_vec(v3_scale(a, 1.0 / l));
    }
    case KW_vdot:
        want_args(P, f, n, 2, 2);
        return num1(v3_dot(as_vec(v[0]), as_vec(v[1])));
    case KW_vcross:
        want_args(P, f, n, 2, 2);
        return from_vec(v3_cross(as_vec(v[0]), as_vec(v[1])));
    case KW_vrotate: {
        want_args(P, f, n, 2, 2);
        lz_xform r = lz_xform_rotate(as_vec(v[1]));
        return from_vec(lz_xform_point(&r, as_vec(v[0])));
    }
    default: { /* vaxis_rotate(v, axis, degrees): Rodrigues, the same sense as rotate */
        want_args(P, f, n, 3, 3);
        lz_vec3 p = as_vec(v[0]), k = as_vec(v[1]);
        if (v3_len(k) == 0)
            lz_pov_fatal_at(P, f, "vaxis_rotate about a zero-length axis");
        k = v3_norm(k);
        double a = v[2].v[0] * M_PI / 180.0, c = cos(a), s = sin(a);
        lz_vec3 r = v3_add(v3_add(v3_scale(p, c), v3_scale(v3_cross(k, p), s)),
                           v3_scale(k, v3_dot(k, p) * (1 - c)));
        return from_vec(r);
    }
    }
}

static lz_pov_value float_func(lz_pov *P, const lz_pov_tok *f)
{
    double a[8];
    int kw = f->kw;
    switch (kw) {
    case KW_abs: f_float(P, f, 1, 1, a); return num1(fabs(a[0]));
    case KW_acos: f_float(P, f, 1, 1, a); return num1(acos(a[0]));
    case KW_asin: f_float(P, f, 1, 1, a); return num1(asin(a[0]));
    case KW_atan: f_float(P, f, 1, 1, a); return num1(atan(a[0]));
    case KW_acosh: f_float(P, f, 1, 1, a); return num1(acosh(a[0]));
    case KW_asinh: f_float(P, f, 1, 1, a); return num1(asinh(a[0]));
    case KW_atanh: f_float(P, f, 1, 1, a); return num1(atanh(a[0]));
    case KW_atan2: f_float(P, f, 2, 2, a); return num1(atan2(a[0], a[1]));
    case KW_ceil: f_float(P, f, 1, 1, a); return num1(ceil(a[0]));
    case KW_floor: f_float(P, f, 1, 1, a); return num1(floor(a[0]));
    case KW_cos: f_float(P, f, 1, 1, a); return num1(cos(a[0]));
    case KW_sin: f_float(P, f, 1, 1, a); return num1(sin(a[0]));
    case KW_tan: f_float(P, f, 1, 1, a); return num1(tan(a[0]));
    case KW_cosh: f_float(P, f, 1, 1, a); return num1(cosh(a[0]));
    case KW_sinh: f_float(P, f, 1, 1, a); return num1(sinh(a[0]));
    case KW_tanh: f_float(P, f, 1, 1, a); return num1(tanh(a[0]));
    case KW_degrees: f_float(P, f, 1, 1, a); return num1(a[0] * 180.0 / M_PI);
    case KW_radians: f_float(P, f, 1, 1, a); return num1(a[0] * M_PI / 180.0);
    case KW_exp: f_float(P, f, 1, 1, a); return num1(exp(a[0]));
    case KW_ln: f_float(P, f, 1, 1, a); return num1(log(a[0]));
    case KW_log: f_float(P, f, 1, 1, a); return num1(log10(a[0]));
    case KW_sqrt: f_float(P, f, 1, 1, a); return num1(sqrt(a[0]));
    case KW_pow: f_float(P, f, 2, 2, a); return num1(pow(a[0], a[1]));
    case KW_int: f_float(P, f, 1, 1, a); return num1(trunc(a[0]));
    case KW_mod: f_float(P, f, 2, 2, a); return num1(fmod(a[0], a[1]));
    case KW_div:
        f_float(P, f, 2, 2, a);
        if (a[1] == 0)
            lz_pov_fatal_at(P, f, "division by zero in div()");
        return num1(trunc(a[0] / a[1]));
    case KW_bitwise_and: f_float(P, f, 2, 2, a); return num1(ftoi(a[0]) & ftoi(a[1]));
    case KW_bitwise_or: f_float(P, f, 2, 2, a); return num1(ftoi(a[0]) | ftoi(a[1]));
    case KW_bitwise_xor: f_float(P, f, 2, 2, a); return num1(ftoi(a[0]) ^ ftoi(a[1]));
    case KW_seed: { /* a new random stream; its number is the value (POV-Ray 3.7) */
        f_float(P, f, 1, 1, a);
        if (P->nstreams == P->capstreams) {
            int ncap = P->capstreams ? P->capstreams * 2 : 8;
            uint32_t *n = lz_pov_alloc(P, (size_t)ncap * sizeof *n);
            if (P->nstreams)
                memcpy(n, P->streams, (size_t)P->nstreams * sizeof *n);
            P->streams = n;
            P->capstreams = ncap;
        }
        P->streams[P->nstreams] = (uint32_t)(int32_t)ftoi(a[0]);
        return num1(P->nstreams++);
    }
    case KW_rand: {
        /* POV-Ray's stream generator: x = x * 1812433253 + 12345 (mod 2^32), x / (2^32 - 1) */
        f_float(P, f, 1, 1, a);
        int i = ftoi(a[0]);
        if (i < 0 || i >= P->nstreams)
            lz_pov_fatal_at(P, f, "rand(): %d is not a random stream from seed()", i);
        P->streams[i] = P->streams[i] * 1812433253u + 12345u;
        return num1((double)P->streams[i] / 4294967295.0);
    }
    case KW_min:
    case KW_max: {
        int n = (int)f_float(P, f, 1, 8, a);
        double r = a[0];
        for (int i = 1; i < n; i++)
            r = kw == KW_min ? (a[i] < r ? a[i] : r) : (a[i] > r ? a[i] : r);
        return num1(r);
    }
    default: return num1(0);
    }
}

/* select(a, b, c): a < 0 ? b : c;  select(a, b, c, d): a < 0 ? b : a = 0 ? c : d */
static lz_pov_value select_func(lz_pov *P, const lz_pov_tok *f)
{
    lz_pov_value v[4];
    int n = args(P, v, 4, "of 'select'");
    want_args(P, f, n, 3, 4);
    if (v[0].n != 1)
        lz_pov_fatal_at(P, f, "the first argument of select must be a float");
    double s = v[0].v[0];
    if (n == 3)
        return s < 0 ? v[1] : v[2];
    return s < 0 ? v[1] : s == 0 ? v[2] : v[3];
}

/* String functions that give a float. */
static lz_pov_value string_float_func(lz_pov *P, const lz_pov_tok *f)
{
    lz_pov_expect(P, '(', "after the function name");
    lz_pov_value r = num1(0);
    if (f->kw == KW_strcmp) {
        char *a = lz_pov_string(P);
        lz_pov_expect(P, ',', "in strcmp");
        char *b = lz_pov_string(P);
        int c = strcmp(a, b);
        r = num1(c < 0 ? -1 : c > 0 ? 1 : 0);
    } else if (f->kw == KW_defined) {
        P->no_expand = 1;
        const lz_pov_tok *t = lz_pov_next(P);
        P->no_expand = 0;
        lz_pov_sym *s = t->type == TK_IDENT ? lz_pov_lookup(P, t->s, t->len) : NULL;
        r = num1(s && s->val.type != PV_NONE);
    } else if (f->kw == KW_dimensions || f->kw == KW_dimension_size) {
        lz_pov_tok at = *lz_pov_peek(P);
        lz_pov_value a = lz_pov_rvalue(P);
        if (a.type != PV_ARRAY)
            lz_pov_fatal_at(P, &at, "'%.*s' needs an array", f->len, f->s);
        lz_pov_array *arr = a.ptr;
        if (f->kw == KW_dimensions) {
            r = num1(arr->ndims);
        } else {
            lz_pov_expect(P, ',', "in dimension_size");
            int d = ftoi(lz_pov_float(P));
            r = num1(d >= 1 && d <= arr->ndims ? arr->dims[d - 1] : 0);
        }
    } else {
        char *s = lz_pov_string(P);
        if (f->kw == KW_strlen)
            r = num1((double)strlen(s));
        else if (f->kw == KW_val)
            r = num1(strtod(s, NULL));
        else if (f->kw == KW_asc)
            r = num1((unsigned char)s[0]);
        else /* file_exists */
            r = num1(0);
    }
    lz_pov_expect(P, ')', "to end the function call");
    return r;
}

/* ---- primaries ---- */

static lz_pov_value ident_value(lz_pov *P, const lz_pov_tok *t)
{
    const lz_pov_value *v = lz_pov_ident_lookup(P, t);
    if (!v || v->type == PV_NONE) {
        lz_pov_error_at(P, t, "unknown identifier '%.*s'", t->len, t->s);
        return num1(0);
    }
    if (v->type != PV_NUM)
        lz_pov_fatal_at(P, t, "wrong type: '%.*s' is not a float, vector or colour", t->len, t->s);
    return *v;
}

static lz_pov_value member(lz_pov *P, lz_pov_value v, const lz_pov_tok *dot)
{
    const lz_pov_tok *m = lz_pov_next(P);
    int idx = -1;
    if (m->type == TK_KW) {
        switch (m->kw) {
        case KW_x: case KW_u: case KW_red: idx = 0; break;
        case KW_y: case KW_v: case KW_green: idx = 1; break;
        case KW_z: case KW_blue: idx = 2; break;
        case KW_t: case KW_filter: idx = 3; break;
        case KW_transmit: idx = 4; break;
        case KW_gray: case KW_grey: {
            promote(&v, 3);
            return num1(0.297 * v.v[0] + 0.589 * v.v[1] + 0.114 * v.v[2]);
        }
        default: break;
        }
    }
    if (idx < 0) {
        char b[64];
        lz_pov_fatal_at(P, m, "expected a component name after '.', found %s",
                    lz_pov_tok_desc(P, m, b, sizeof b));
    }
    if (v.n == 1) /* a float promotes */
        return v;
    if (idx >= v.n)
        lz_pov_fatal_at(P, dot, "the value has no component '.%.*s'", m->len, m->s);
    return num1(v.v[idx]);
}

static lz_pov_value vector_literal(lz_pov *P, const lz_pov_tok *open)
{
    lz_pov_value r = num1(0);
    int n = 0;
    for (;;) {
        lz_pov_tok at = *lz_pov_peek(P);
        lz_pov_value c = parse_add(P);
        need_num(P, &c, &at);
        if (c.n != 1)
            lz_pov_fatal_at(P, &at, "a vector component must be a float");
        if (n >= 5)
            lz_pov_fatal_at(P, &at, "a vector has at most 5 components");
        r.v[n++] = c.v[0];
        const lz_pov_tok *t = lz_pov_next(P);
        if (t->type == '>')
            break;
        if (t->type != ',') {
            char b[64];
            if (t->type == TK_EOF)
                lz_pov_fatal_at(P, open, "unterminated vector: this '<' is never closed");
            lz_pov_fatal_at(P, t, "expected ',' or '>' in the vector, found %s",
                        lz_pov_tok_desc(P, t, b, sizeof b));
        }
    }
    if (n < 2)
        lz_pov_fatal_at(P, open, "a vector needs at least 2 components");
    r.n = n;
    return r;
}

static double image_size(lz_pov *P, int w)
{
    int v = w ? P->opt.image_width : P->opt.image_height;
    return v > 0 ? v : (w ? 640 : 480);
}

static lz_pov_value keyword_value(lz_pov *P, const lz_pov_tok *t, int *ok)
{
    *ok = 1;
    switch (t->kw) {
    case KW_pi: return num1(M_PI);
    case KW_x: return numv(3, 1, 0, 0, 0, 0);
    case KW_y: return numv(3, 0, 1, 0, 0, 0);
    case KW_z: return numv(3, 0, 0, 1, 0, 0);
    case KW_t: return numv(4, 0, 0, 0, 1, 0);
    case KW_u: return numv(2, 1, 0, 0, 0, 0);
    case KW_v: return numv(2, 0, 1, 0, 0, 0);
    case KW_true: case KW_yes: case KW_on: return num1(1);
    case KW_false: case KW_no: case KW_off: return num1(0);
    /* A still image: POV-Ray's clock is 0 and there is no animation. */
    case KW_clock: case KW_clock_on: case KW_frame_number: case KW_initial_clock: return num1(0);
    case KW_clock_delta: case KW_final_clock: case KW_initial_frame: case KW_final_frame:
        return num1(1);
    case KW_image_width: return num1(image_size(P, 1));
    case KW_image_height: return num1(image_size(P, 0));
    case KW_version: return num1(P->version);
    default: *ok = 0; return num1(0);
    }
}

static lz_pov_value primary(lz_pov *P)
{
    const lz_pov_tok *tp = lz_pov_next(P);
    lz_pov_tok t = *tp;
    lz_pov_value v;
    switch (t.type) {
    case TK_NUM: v = num1(t.num); break;
    case '(': {
        v = parse_cond(P);
        const lz_pov_tok *c = lz_pov_next(P);
        if (c->type != ')') {
            char b[64];
            if (c->type == TK_EOF)
                lz_pov_fatal_at(P, &t, "unterminated expression: this '(' is never closed");
            lz_pov_fatal_at(P, c, "expected ')', found %s", lz_pov_tok_desc(P, c, b, sizeof b));
        }
        break;
    }
    case '<': v = vector_literal(P, &t); break;
    case TK_IDENT: v = ident_value(P, &t); break;
    case TK_KW: {
        int ok;
        v = keyword_value(P, &t, &ok);
        if (ok)
            break;
        switch (t.kw) {
        case KW_vlength: case KW_vnormalize: case KW_vdot: case KW_vcross: case KW_vrotate:
        case KW_vaxis_rotate:
            v = vector_func(P, &t);
            break;
        case KW_select: v = select_func(P, &t); break;
        case KW_strlen: case KW_strcmp: case KW_val: case KW_asc: case KW_defined:
        case KW_dimensions: case KW_dimension_size: case KW_file_exists:
            v = string_float_func(P, &t);
            break;
        case KW_abs: case KW_acos: case KW_asin: case KW_atan: case KW_acosh: case KW_asinh:
        case KW_atanh: case KW_atan2: case KW_ceil: case KW_floor: case KW_cos: case KW_sin:
        case KW_tan: case KW_cosh: case KW_sinh: case KW_tanh: case KW_degrees: case KW_radians:
        case KW_exp: case KW_ln: case KW_log: case KW_sqrt: case KW_pow: case KW_int: case KW_mod:
        case KW_div: case KW_bitwise_and: case KW_bitwise_or: case KW_bitwise_xor: case KW_min:
        case KW_max: case KW_seed: case KW_rand:
            v = float_func(P, &t);
            break;
        case KW_UNSUPPORTED:
            lz_pov_fatal_at(P, &t, "'%.*s' is not supported by luz", t.len, t.s);
        default:
            lz_pov_fatal_at(P, &t, "expected a float or vector expression, found '%.*s'", t.len, t.s);
        }
        break;
    }
    default: {
        char b[64];
        lz_pov_fatal_at(P, &t, "expected a float or vector expression, found %s",
                    lz_pov_tok_desc(P, &t, b, sizeof b));
    }
    }
    while (lz_pov_peek(P)->type == '.') {
        lz_pov_tok dot = *lz_pov_next(P);
        v = member(P, v, &dot);
    }
    return v;
}

static lz_pov_value unary(lz_pov *P)
{
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == '-' || t->type == '+' || t->type == '!') {
        if (P->depth > 400)
            lz_pov_fatal_at(P, t, "expression nested too deeply");
        int op = lz_pov_next(P)->type;
        P->depth++;
        lz_pov_value v = unary(P);
        P->depth--;
        for (int i = 0; i < v.n; i++)
            v.v[i] = op == '-' ? -v.v[i] : op == '!' ? (v.v[i] == 0) : v.v[i];
        return v;
    }
    if (++P->depth > 400)
        lz_pov_fatal_at(P, t, "expression nested too deeply");
    lz_pov_value v = primary(P);
    P->depth--;
    return v;
}

static lz_pov_value binary(lz_pov_value a, lz_pov_value b, int op)
{
    int n = a.n > b.n ? a.n : b.n;
    promote(&a, n);
    promote(&b, n);
    for (int i = 0; i < n; i++) {
        double x = a.v[i], y = b.v[i], r = 0;
        switch (op) {
        case '+': r = x + y; break;
        case '-': r = x - y; break;
        case '*': r = x * y; break;
        case '/': r = x / y; break;
        case '<': r = x < y; break;
        case '>': r = x > y; break;
        case TK_LE: r = x <= y; break;
        case TK_GE: r = x >= y; break;
        /* POV-Ray compares floats with a tolerance of EPSILON (1e-10). */
        case '=': r = fabs(x - y) < 1e-10; break;
        case TK_NE: r = fabs(x - y) >= 1e-10; break;
        case '&': r = x != 0 && y != 0; break;
        case '|': r = x != 0 || y != 0; break;
        }
        a.v[i] = r;
    }
    return a;
}

static lz_pov_value parse_mul(lz_pov *P)
{
    lz_pov_value a = unary(P);
    for (;;) {
        int op = lz_pov_peek(P)->type;
        if (op != '*' && op != '/')
            return a;
        lz_pov_tok ot = *lz_pov_next(P);
        lz_pov_value b = unary(P);
        if (op == '/') {
            for (int i = 0; i < b.n; i++)
                if (b.v[i] == 0)
                    lz_pov_fatal_at(P, &ot, "division by zero");
        }
        a = binary(a, b, op);
    }
}

static lz_pov_value parse_add(lz_pov *P)
{
    lz_pov_value a = parse_mul(P);
    for (;;) {
        int op = lz_pov_peek(P)->type;
        if (op != '+' && op != '-')
            return a;
        lz_pov_next(P);
        a = binary(a, parse_mul(P), op);
    }
}

static lz_pov_value parse_rel(lz_pov *P)
{
    lz_pov_value a = parse_add(P);
    for (;;) {
        int op = lz_pov_peek(P)->type;
        if (op != '<' && op != '>' && op != TK_LE && op != TK_GE && op != '=' && op != TK_NE)
            return a;
        lz_pov_next(P);
        a = binary(a, parse_add(P), op);
    }
}

static lz_pov_value parse_and(lz_pov *P)
{
    lz_pov_value a = parse_rel(P);
    while (lz_pov_peek(P)->type == '&') {
        lz_pov_next(P);
        a = binary(a, parse_rel(P), '&');
    }
    return a;
}

static lz_pov_value parse_or(lz_pov *P)
{
    lz_pov_value a = parse_and(P);
    while (lz_pov_peek(P)->type == '|') {
        lz_pov_next(P);
        a = binary(a, parse_and(P), '|');
    }
    return a;
}

static lz_pov_value parse_cond(lz_pov *P)
{
    lz_pov_tok at = *lz_pov_peek(P);
    lz_pov_value c = parse_or(P);
    if (lz_pov_peek(P)->type != '?')
        return c;
    lz_pov_next(P);
    if (c.n != 1)
        lz_pov_fatal_at(P, &at, "the condition of '?:' must be a float");
    if (++P->depth > 400)
        lz_pov_fatal_at(P, &at, "expression nested too deeply");
    lz_pov_value a = parse_cond(P);
    lz_pov_expect(P, ':', "in '?:'");
    lz_pov_value b = parse_cond(P);
    P->depth--;
    return c.v[0] != 0 ? a : b;
}

lz_pov_value lz_pov_expression(lz_pov *P) { return parse_cond(P); }

/* A float at the additive level: for lists inside < > (matrix) where '>' ends the list. */
double lz_pov_float_component(lz_pov *P)
{
    lz_pov_tok at = *lz_pov_peek(P);
    lz_pov_value v = parse_add(P);
    if (v.n != 1)
        lz_pov_fatal_at(P, &at, "wrong type: expected a float, found a %d-component vector", v.n);
    return v.v[0];
}

double lz_pov_float(lz_pov *P)
{
    lz_pov_tok at = *lz_pov_peek(P);
    lz_pov_value v = parse_cond(P);
    if (v.n != 1)
        lz_pov_fatal_at(P, &at, "wrong type: expected a float, found a %d-component vector", v.n);
    return v.v[0];
}

void lz_pov_vector_n(lz_pov *P, double *out, int n)
{
    lz_pov_tok at = *lz_pov_peek(P);
    lz_pov_value v = parse_cond(P);
    if (v.n > n && !(n == 3 && v.n <= 5))
        lz_pov_fatal_at(P, &at, "wrong type: expected a %d-component vector", n);
    promote(&v, n);
    for (int i = 0; i < n; i++) {
        if (!isfinite(v.v[i]))
            lz_pov_fatal_at(P, &at, "the vector has a NaN or infinite component");
        out[i] = v.v[i];
    }
}

lz_vec3 lz_pov_vector(lz_pov *P)
{
    double v[3];
    lz_pov_vector_n(P, v, 3);
    return v3(v[0], v[1], v[2]);
}

int lz_pov_starts_float(lz_pov *P)
{
    const lz_pov_tok *t = lz_pov_peek(P);
    switch (t->type) {
    case TK_NUM: case '(': case '<': case '-': case '+': case '!': return 1;
    case TK_IDENT: {
        lz_pov_sym *s = lz_pov_lookup(P, t->s, t->len);
        return s && (s->val.type == PV_NUM || s->val.type == PV_ARRAY);
    }
    case TK_KW: {
        int ok;
        keyword_value(P, t, &ok);
        if (ok)
            return 1;
        switch (t->kw) {
        case KW_vlength: case KW_vdot: case KW_select: case KW_strlen: case KW_strcmp:
        case KW_val: case KW_asc: case KW_abs: case KW_acos: case KW_asin: case KW_atan:
        case KW_atan2: case KW_ceil: case KW_floor: case KW_cos: case KW_sin: case KW_tan:
        case KW_degrees: case KW_radians: case KW_exp: case KW_ln: case KW_log: case KW_sqrt:
        case KW_pow: case KW_int: case KW_mod: case KW_div: case KW_min: case KW_max:
        case KW_dimension_size: case KW_dimensions: case KW_defined: case KW_seed: case KW_rand:
        case KW_vnormalize: case KW_vcross: case KW_vrotate: case KW_vaxis_rotate: case KW_acosh:
        case KW_asinh: case KW_atanh: case KW_cosh: case KW_sinh: case KW_tanh:
        case KW_bitwise_and: case KW_bitwise_or: case KW_bitwise_xor: case KW_file_exists:
            return 1;
        default: return 0;
        }
    }
    default: return 0;
    }
}

/* ---- colours (section 3) ---- */

int lz_pov_starts_colour(lz_pov *P)
{
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == TK_KW) {
        switch (t->kw) {
        case KW_color: case KW_colour: case KW_rgb: case KW_rgbf: case KW_rgbt: case KW_rgbft:
        case KW_red: case KW_green: case KW_blue: case KW_filter: case KW_transmit:
            return 1;
        default: break;
        }
    }
    return lz_pov_starts_float(P);
}

lz_colour lz_pov_colour_of(const lz_pov_value *v)
{
    lz_pov_value c = *v;
    lz_colour r;
    if (c.n == 1) {
        /* POV-Ray promotes a float in a colour to all five components */
        r.r = r.g = r.b = r.f = r.t = c.v[0];
        return r;
    }
    promote(&c, 5);
    r.r = c.v[0];
    r.g = c.v[1];
    r.b = c.v[2];
    r.f = c.v[3];
    r.t = c.v[4];
    return r;
}

/* rgb / rgbf / rgbt / rgbft: the expression after the keyword. */
static void colour_keyword(lz_pov *P, int kw, lz_colour *c)
{
    lz_pov_tok at = *lz_pov_peek(P);
    lz_pov_value v = parse_cond(P);
    need_num(P, &v, &at);
    int want = kw == KW_rgb ? 3 : kw == KW_rgbft ? 5 : 4;
    if (v.n > want && !(v.n == 5))
        lz_pov_fatal_at(P, &at, "wrong type: '%s' needs %d components", lz_pov_kw_name(kw), want);
    promote(&v, want);
    c->r = v.v[0];
    c->g = v.v[1];
    c->b = v.v[2];
    c->f = kw == KW_rgbf || kw == KW_rgbft ? v.v[3] : 0;
    c->t = kw == KW_rgbt ? v.v[3] : kw == KW_rgbft ? v.v[4] : 0;
}

lz_colour lz_pov_colour(lz_pov *P)
{
    lz_colour c = { 0, 0, 0, 0, 0 };
    if (!lz_pov_accept_kw(P, KW_color))
        lz_pov_accept_kw(P, KW_colour);
    int first = 1;
    for (;;) {
        const lz_pov_tok *t = lz_pov_peek(P);
        int kw = t->type == TK_KW ? t->kw : KW_NONE;
        if (first && (kw == KW_rgb || kw == KW_rgbf || kw == KW_rgbt || kw == KW_rgbft)) {
            /* Only as the first item: a second `rgb` starts the next colour, as in
               `checker rgb 0.9 rgb <0.3, 0.2, 0.1>` (POV-Ray reads two colours there). */
            lz_pov_next(P);
            colour_keyword(P, kw, &c);
        } else if (kw == KW_red || kw == KW_green || kw == KW_blue || kw == KW_filter ||
                   kw == KW_transmit) {
            lz_pov_next(P);
            double f = lz_pov_float(P);
            if (kw == KW_red) c.r = f;
            else if (kw == KW_green) c.g = f;
            else if (kw == KW_blue) c.b = f;
            else if (kw == KW_filter) c.f = f;
            else c.t = f;
        } else if (first && lz_pov_starts_float(P)) {
            lz_pov_tok at = *t;
            lz_pov_value v = parse_cond(P);
            need_num(P, &v, &at);
            c = lz_pov_colour_of(&v);
        } else {
            if (first) {
                char b[64];
                lz_pov_tok bad = *lz_pov_next(P);
                if (bad.type == TK_IDENT && !lz_pov_lookup(P, bad.s, bad.len))
                    lz_pov_fatal_at(P, &bad, "unknown identifier '%.*s'", bad.len, bad.s);
                lz_pov_fatal_at(P, &bad, "expected a colour, found %s", lz_pov_tok_desc(P, &bad, b, sizeof b));
            }
            break;
        }
        first = 0;
    }
    return c;
}
