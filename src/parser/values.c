/* SPDX-License-Identifier: MIT */
/*
 * values.c - right-hand sides of #declare/#local and macro arguments (any
 * type: numbers, colours, strings, pigments, finishes, textures, interiors,
 * objects, cameras, transforms, arrays), string expressions, and arrays.
 * The first token decides the type, as in POV-Ray's Parse_RValue.
 */
#include "parser/pstate.h"
#include "parser/chapter.h" /* luz-only chapter hooks (issue 5) */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- strings ---- */

static char *unescape(lz_pov *P, const char *s, int len)
{
    char *r = lz_pov_alloc(P, (size_t)len + 1);
    int n = 0;
    for (int i = 0; i < len; i++) {
        char c = s[i];
        if (c == '\\' && i + 1 < len) {
            char e = s[++i];
            switch (e) {
            case 'n': c = '\n'; break;
            case 't': c = '\t'; break;
            case 'r': c = '\r'; break;
            case 'a': c = '\a'; break;
            case 'b': c = '\b'; break;
            case 'f': c = '\f'; break;
            case 'v': c = '\v'; break;
            case '0': c = '\0'; break;
            default: c = e; break; /* \\ \" \' */
            }
        }
        r[n++] = c;
    }
    r[n] = '\0';
    return r;
}

static int starts_string(lz_pov *P)
{
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == TK_STR)
        return 1;
    if (t->type == TK_KW)
        return t->kw == KW_concat || t->kw == KW_str || t->kw == KW_chr || t->kw == KW_substr ||
               t->kw == KW_strupr || t->kw == KW_strlwr || t->kw == KW_vstr;
    if (t->type == TK_IDENT) {
        lz_pov_sym *s = lz_pov_lookup(P, t->s, t->len);
        return s && s->val.type == PV_STRING;
    }
    return 0;
}

/* POV-Ray's str(value, length, precision): length < 0 pads with zeros. */
static char *fmt_str(lz_pov *P, double v, int len, int prec)
{
    char buf[512];
    if (prec < 0)
        prec = 6;
    if (prec > 30)
        prec = 30;
    if (len > 100)
        len = 100;
    if (len < -100)
        len = -100;
    if (len < 0)
        snprintf(buf, sizeof buf, "%0*.*f", -len, prec, v);
    else
        snprintf(buf, sizeof buf, "%*.*f", len, prec, v);
    return lz_pov_strndup(P, buf, strlen(buf));
}

static char *cat(lz_pov *P, const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    char *r = lz_pov_alloc(P, la + lb + 1);
    memcpy(r, a, la);
    memcpy(r + la, b, lb + 1);
    return r;
}

static char *string_func(lz_pov *P, const lz_pov_tok *f)
{
    lz_pov_expect(P, '(', "after the string function");
    char *r = NULL;
    switch (f->kw) {
    case KW_concat:
        r = lz_pov_string(P);
        while (lz_pov_accept(P, ','))
            r = cat(P, r, lz_pov_string(P));
        break;
    case KW_str: {
        double v = lz_pov_float(P);
        lz_pov_expect(P, ',', "in str()");
        int len = (int)lz_pov_float(P);
        lz_pov_expect(P, ',', "in str()");
        int prec = (int)lz_pov_float(P);
        r = fmt_str(P, v, len, prec);
        break;
    }
    case KW_vstr: {
        int n = (int)lz_pov_float(P);
        lz_pov_expect(P, ',', "in vstr()");
        double v[5];
        if (n < 2 || n > 5)
            lz_pov_fatal_at(P, f, "vstr needs 2 to 5 components");
        lz_pov_vector_n(P, v, n);
        lz_pov_expect(P, ',', "in vstr()");
        char *sep = lz_pov_string(P);
        lz_pov_expect(P, ',', "in vstr()");
        int len = (int)lz_pov_float(P);
        lz_pov_expect(P, ',', "in vstr()");
        int prec = (int)lz_pov_float(P);
        r = fmt_str(P, v[0], len, prec);
        for (int i = 1; i < n; i++)
            r = cat(P, cat(P, r, sep), fmt_str(P, v[i], len, prec));
        break;
    }
    case KW_chr: {
        int c = (int)lz_pov_float(P);
        char b[2] = { (char)(c > 0 && c < 256 ? c : '?'), 0 };
        r = lz_pov_strndup(P, b, 1);
        break;
    }
    case KW_substr: {
        char *s = lz_pov_string(P);
        lz_pov_expect(P, ',', "in substr()");
        int start = (int)lz_pov_float(P);
        lz_pov_expect(P, ',', "in substr()");
        int len = (int)lz_pov_float(P);
        int sl = (int)strlen(s);
        if (start < 1 || len < 0 || start - 1 + len > sl)
            lz_pov_fatal_at(P, f, "substr() range outside the string");
        r = lz_pov_strndup(P, s + start - 1, (size_t)len);
        break;
    }
    default: { /* strupr, strlwr */
        char *s = lz_pov_string(P);
        r = lz_pov_strndup(P, s, strlen(s));
        for (char *p = r; *p; p++) {
            if (f->kw == KW_strupr && *p >= 'a' && *p <= 'z')
                *p = (char)(*p - 32);
            if (f->kw == KW_strlwr && *p >= 'A' && *p <= 'Z')
                *p = (char)(*p + 32);
        }
        break;
    }
    }
    lz_pov_expect(P, ')', "to end the string function");
    return r;
}

char *lz_pov_string(lz_pov *P)
{
    lz_pov_tok t = *lz_pov_next(P);
    if (t.type == TK_STR)
        return unescape(P, t.s, t.len);
    if (t.type == TK_IDENT) {
        lz_pov_sym *s = lz_pov_lookup(P, t.s, t.len);
        if (!s)
            lz_pov_fatal_at(P, &t, "unknown identifier '%.*s'", t.len, t.s);
        if (s->val.type != PV_STRING)
            lz_pov_fatal_at(P, &t, "wrong type: '%.*s' is not a string", t.len, t.s);
        return s->val.ptr;
    }
    if (t.type == TK_KW && (t.kw == KW_concat || t.kw == KW_str || t.kw == KW_chr ||
                            t.kw == KW_substr || t.kw == KW_strupr || t.kw == KW_strlwr ||
                            t.kw == KW_vstr))
        return string_func(P, &t);
    char b[64];
    lz_pov_fatal_at(P, &t, "expected a string, found %s", lz_pov_tok_desc(P, &t, b, sizeof b));
}

/* ---- arrays ---- */

static void array_init_list(lz_pov *P, lz_pov_array *a, int dim, size_t *pos)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "to start the array initialiser");
    for (int i = 0; i < a->dims[dim]; i++) {
        if (i > 0)
            lz_pov_expect(P, ',', "between array elements");
        if (dim + 1 < a->ndims)
            array_init_list(P, a, dim + 1, pos);
        else
            a->elems[(*pos)++] = lz_pov_rvalue(P);
    }
    lz_pov_accept(P, ',');
    lz_pov_close(P, &open, "array initialiser");
}

static lz_pov_value parse_array(lz_pov *P, const lz_pov_tok *kw)
{
    lz_pov_array *a = lz_pov_alloc(P, sizeof *a);
    size_t count = 1;
    while (lz_pov_peek(P)->type == '[') {
        lz_pov_next(P);
        lz_pov_tok at = *lz_pov_peek(P);
        double f = lz_pov_float(P);
        lz_pov_expect(P, ']', "after the array size");
        if (a->ndims >= 5)
            lz_pov_fatal_at(P, &at, "arrays have at most 5 dimensions");
        if (!(f >= 1 && f <= 1e8))
            lz_pov_fatal_at(P, &at, "array size must be at least 1");
        a->dims[a->ndims++] = (int)f;
        count *= (size_t)(int)f;
        if (count > 100000000)
            lz_pov_fatal_at(P, &at, "array too large");
    }
    if (a->ndims == 0)
        lz_pov_fatal_at(P, kw, "expected '[' and the array size after 'array'");
    a->count = count;
    a->elems = lz_pov_alloc(P, count * sizeof *a->elems);
    if (lz_pov_peek(P)->type == '{') {
        size_t pos = 0;
        array_init_list(P, a, 0, &pos);
    }
    lz_pov_value v;
    memset(&v, 0, sizeof v);
    v.type = PV_ARRAY;
    v.ptr = a;
    return v;
}

/* ---- identifiers ---- */

const lz_pov_value *lz_pov_ident_lookup(lz_pov *P, const lz_pov_tok *name)
{
    lz_pov_sym *s = lz_pov_lookup(P, name->s, name->len);
    if (!s)
        return NULL;
    const lz_pov_value *v = &s->val;
    while (v->type == PV_ARRAY && lz_pov_peek(P)->type == '[') {
        const lz_pov_array *a = v->ptr;
        size_t idx = 0;
        for (int d = 0; d < a->ndims; d++) {
            lz_pov_expect(P, '[', "for the array index");
            lz_pov_tok it = *lz_pov_peek(P);
            double f = lz_pov_float(P);
            lz_pov_expect(P, ']', "after the array index");
            if (!(f >= 0 && f < a->dims[d]))
                lz_pov_fatal_at(P, &it, "array index %g out of range 0..%d", f, a->dims[d] - 1);
            idx = idx * (size_t)a->dims[d] + (size_t)f;
        }
        v = &a->elems[idx];
        if (v->type == PV_NONE)
            lz_pov_fatal_at(P, name, "array element of '%.*s' used before it was set", name->len,
                        name->s);
    }
    return v;
}

lz_pov_vtype lz_pov_ident_type(lz_pov *P, const lz_pov_tok *name)
{
    lz_pov_sym *s = lz_pov_lookup(P, name->s, name->len);
    if (!s)
        return PV_NONE;
    if (s->val.type == PV_ARRAY) {
        const lz_pov_array *a = s->val.ptr;
        return a->count && a->elems[0].type != PV_NONE ? a->elems[0].type : PV_NUM;
    }
    return s->val.type;
}

/* ---- rvalues ---- */

static lz_pov_value boxed(lz_pov_vtype type, void *ptr)
{
    lz_pov_value v;
    memset(&v, 0, sizeof v);
    v.type = type;
    v.ptr = ptr;
    return v;
}

static lz_pov_value identifier_rvalue(lz_pov *P, lz_pov_sym *s, int *done)
{
    lz_pov_tok name = *lz_pov_next(P);
    *done = 1;
    lz_pov_value *v = &s->val;
    if (v->type == PV_ARRAY && lz_pov_peek(P)->type == '[') {
        lz_pov_array *a = v->ptr;
        int numeric = a->count == 0 || a->elems[0].type == PV_NUM || a->elems[0].type == PV_NONE;
        if (!numeric) {
            size_t idx = 0;
            for (int d = 0; d < a->ndims; d++) {
                lz_pov_expect(P, '[', "for the array index");
                lz_pov_tok it = *lz_pov_peek(P);
                double f = lz_pov_float(P);
                lz_pov_expect(P, ']', "after the array index");
                if (!(f >= 0 && f < a->dims[d]))
                    lz_pov_fatal_at(P, &it, "array index %g out of range 0..%d", f, a->dims[d] - 1);
                idx = idx * (size_t)a->dims[d] + (size_t)f;
            }
            if (a->elems[idx].type == PV_NONE)
                lz_pov_fatal_at(P, &name, "array element used before it was set");
            return a->elems[idx];
        }
        /* a numeric expression starting with this array element */
        lz_pov_push_token(P, &name);
        *done = 0;
        return *v;
    }
    return *v;
}

static lz_pov_value rvalue(lz_pov *P);

/* A value that may be stored (in a symbol): never in the statement arena. */
lz_pov_value lz_pov_rvalue(lz_pov *P)
{
    int save = P->temp;
    P->temp = 0;
    lz_pov_value v = rvalue(P);
    P->temp = save;
    return v;
}

static lz_pov_value rvalue(lz_pov *P)
{
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == TK_IDENT) {
        lz_pov_sym *s = lz_pov_lookup(P, t->s, t->len);
        if (s && s->val.type != PV_NUM) {
            int done;
            lz_pov_value v = identifier_rvalue(P, s, &done);
            if (done)
                return v;
        }
    }
    if (starts_string(P))
        return boxed(PV_STRING, lz_pov_string(P));
    if (lz_pov_chapter_function_start(t)) { /* chapter hook (issue 5): #declare F = function {...} */
        lz_pov_next(P);
        const void *fn = lz_pov_chapter_function(P);
        return boxed(PV_FUNCTION, (void *)fn);
    }
    if (t->type == TK_KW) {
        lz_pov_tok kw = *t;
        if (lz_pov_is_object_kw(kw.kw)) {
            lz_pov_next(P);
            return boxed(PV_OBJECT, lz_pov_parse_object(P, &kw));
        }
        switch (kw.kw) {
        case KW_texture:
            lz_pov_next(P);
            return boxed(PV_TEXTURE, lz_pov_texture_block(P));
        case KW_pigment: {
            lz_pov_next(P);
            lz_pigment *pg = lz_pov_alloc(P, sizeof *pg);
            *pg = P->deftex.pigment;
            lz_pov_pigment_block(P, pg);
            return boxed(PV_PIGMENT, pg);
        }
        case KW_finish: {
            lz_pov_next(P);
            lz_finish *f = lz_pov_alloc(P, sizeof *f);
            *f = P->deftex.finish;
            lz_pov_finish_block(P, f);
            return boxed(PV_FINISH, f);
        }
        case KW_interior:
            lz_pov_next(P);
            return boxed(PV_INTERIOR, lz_pov_interior_block(P));
        case KW_material:
            lz_pov_next(P);
            return boxed(PV_MATERIAL, lz_pov_material_block(P));
        case KW_camera: {
            lz_pov_next(P);
            return boxed(PV_CAMERA, lz_pov_parse_camera(P, NULL));
        }
        case KW_transform: {
            lz_pov_next(P);
            lz_xform *x = lz_pov_alloc(P, sizeof *x);
            *x = lz_pov_transform_block(P);
            return boxed(PV_TRANSFORM, x);
        }
        case KW_array:
            lz_pov_next(P);
            return parse_array(P, &kw);
        case KW_color: case KW_colour: case KW_rgb: case KW_rgbf: case KW_rgbt: case KW_rgbft:
        case KW_red: case KW_green: case KW_blue: case KW_filter: case KW_transmit: {
            lz_colour c = lz_pov_colour(P);
            lz_pov_value v;
            memset(&v, 0, sizeof v);
            v.type = PV_NUM;
            v.n = 5;
            v.v[0] = c.r;
            v.v[1] = c.g;
            v.v[2] = c.b;
            v.v[3] = c.f;
            v.v[4] = c.t;
            return v;
        }
        case KW_UNSUPPORTED:
            lz_pov_fatal_at(P, &kw, "'%.*s' is not supported by luz", kw.len, kw.s);
        default:
            break;
        }
    }
    lz_pov_value v = lz_pov_expression(P);
    return v;
}
