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

static char *unescape(pz *P, const char *s, int len)
{
    char *r = pz_alloc(P, (size_t)len + 1);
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

static int starts_string(pz *P)
{
    const pz_tok *t = pz_peek(P);
    if (t->type == TK_STR)
        return 1;
    if (t->type == TK_KW)
        return t->kw == KW_concat || t->kw == KW_str || t->kw == KW_chr || t->kw == KW_substr ||
               t->kw == KW_strupr || t->kw == KW_strlwr || t->kw == KW_vstr;
    if (t->type == TK_IDENT) {
        pz_sym *s = pz_lookup(P, t->s, t->len);
        return s && s->val.type == PV_STRING;
    }
    return 0;
}

/* POV-Ray's str(value, length, precision): length < 0 pads with zeros. */
static char *fmt_str(pz *P, double v, int len, int prec)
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
    return pz_strndup(P, buf, strlen(buf));
}

static char *cat(pz *P, const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    char *r = pz_alloc(P, la + lb + 1);
    memcpy(r, a, la);
    memcpy(r + la, b, lb + 1);
    return r;
}

static char *string_func(pz *P, const pz_tok *f)
{
    pz_expect(P, '(', "after the string function");
    char *r = NULL;
    switch (f->kw) {
    case KW_concat:
        r = pz_string(P);
        while (pz_accept(P, ','))
            r = cat(P, r, pz_string(P));
        break;
    case KW_str: {
        double v = pz_float(P);
        pz_expect(P, ',', "in str()");
        int len = (int)pz_float(P);
        pz_expect(P, ',', "in str()");
        int prec = (int)pz_float(P);
        r = fmt_str(P, v, len, prec);
        break;
    }
    case KW_vstr: {
        int n = (int)pz_float(P);
        pz_expect(P, ',', "in vstr()");
        double v[5];
        if (n < 2 || n > 5)
            pz_fatal_at(P, f, "vstr needs 2 to 5 components");
        pz_vector_n(P, v, n);
        pz_expect(P, ',', "in vstr()");
        char *sep = pz_string(P);
        pz_expect(P, ',', "in vstr()");
        int len = (int)pz_float(P);
        pz_expect(P, ',', "in vstr()");
        int prec = (int)pz_float(P);
        r = fmt_str(P, v[0], len, prec);
        for (int i = 1; i < n; i++)
            r = cat(P, cat(P, r, sep), fmt_str(P, v[i], len, prec));
        break;
    }
    case KW_chr: {
        int c = (int)pz_float(P);
        char b[2] = { (char)(c > 0 && c < 256 ? c : '?'), 0 };
        r = pz_strndup(P, b, 1);
        break;
    }
    case KW_substr: {
        char *s = pz_string(P);
        pz_expect(P, ',', "in substr()");
        int start = (int)pz_float(P);
        pz_expect(P, ',', "in substr()");
        int len = (int)pz_float(P);
        int sl = (int)strlen(s);
        if (start < 1 || len < 0 || start - 1 + len > sl)
            pz_fatal_at(P, f, "substr() range outside the string");
        r = pz_strndup(P, s + start - 1, (size_t)len);
        break;
    }
    default: { /* strupr, strlwr */
        char *s = pz_string(P);
        r = pz_strndup(P, s, strlen(s));
        for (char *p = r; *p; p++) {
            if (f->kw == KW_strupr && *p >= 'a' && *p <= 'z')
                *p = (char)(*p - 32);
            if (f->kw == KW_strlwr && *p >= 'A' && *p <= 'Z')
                *p = (char)(*p + 32);
        }
        break;
    }
    }
    pz_expect(P, ')', "to end the string function");
    return r;
}

char *pz_string(pz *P)
{
    pz_tok t = *pz_next(P);
    if (t.type == TK_STR)
        return unescape(P, t.s, t.len);
    if (t.type == TK_IDENT) {
        pz_sym *s = pz_lookup(P, t.s, t.len);
        if (!s)
            pz_fatal_at(P, &t, "unknown identifier '%.*s'", t.len, t.s);
        if (s->val.type != PV_STRING)
            pz_fatal_at(P, &t, "wrong type: '%.*s' is not a string", t.len, t.s);
        return s->val.ptr;
    }
    if (t.type == TK_KW && (t.kw == KW_concat || t.kw == KW_str || t.kw == KW_chr ||
                            t.kw == KW_substr || t.kw == KW_strupr || t.kw == KW_strlwr ||
                            t.kw == KW_vstr))
        return string_func(P, &t);
    char b[64];
    pz_fatal_at(P, &t, "expected a string, found %s", pz_tok_desc(P, &t, b, sizeof b));
}

/* ---- arrays ---- */

static void array_init_list(pz *P, pz_array *a, int dim, size_t *pos)
{
    pz_tok open = *pz_expect(P, '{', "to start the array initialiser");
    for (int i = 0; i < a->dims[dim]; i++) {
        if (i > 0)
            pz_expect(P, ',', "between array elements");
        if (dim + 1 < a->ndims)
            array_init_list(P, a, dim + 1, pos);
        else
            a->elems[(*pos)++] = pz_rvalue(P);
    }
    pz_accept(P, ',');
    pz_close(P, &open, "array initialiser");
}

static pz_value parse_array(pz *P, const pz_tok *kw)
{
    pz_array *a = pz_alloc(P, sizeof *a);
    size_t count = 1;
    while (pz_peek(P)->type == '[') {
        pz_next(P);
        pz_tok at = *pz_peek(P);
        double f = pz_float(P);
        pz_expect(P, ']', "after the array size");
        if (a->ndims >= 5)
            pz_fatal_at(P, &at, "arrays have at most 5 dimensions");
        if (!(f >= 1 && f <= 1e8))
            pz_fatal_at(P, &at, "array size must be at least 1");
        a->dims[a->ndims++] = (int)f;
        count *= (size_t)(int)f;
        if (count > 100000000)
            pz_fatal_at(P, &at, "array too large");
    }
    if (a->ndims == 0)
        pz_fatal_at(P, kw, "expected '[' and the array size after 'array'");
    a->count = count;
    a->elems = pz_alloc(P, count * sizeof *a->elems);
    if (pz_peek(P)->type == '{') {
        size_t pos = 0;
        array_init_list(P, a, 0, &pos);
    }
    pz_value v;
    memset(&v, 0, sizeof v);
    v.type = PV_ARRAY;
    v.ptr = a;
    return v;
}

/* ---- identifiers ---- */

const pz_value *pz_ident_lookup(pz *P, const pz_tok *name)
{
    pz_sym *s = pz_lookup(P, name->s, name->len);
    if (!s)
        return NULL;
    const pz_value *v = &s->val;
    while (v->type == PV_ARRAY && pz_peek(P)->type == '[') {
        const pz_array *a = v->ptr;
        size_t idx = 0;
        for (int d = 0; d < a->ndims; d++) {
            pz_expect(P, '[', "for the array index");
            pz_tok it = *pz_peek(P);
            double f = pz_float(P);
            pz_expect(P, ']', "after the array index");
            if (!(f >= 0 && f < a->dims[d]))
                pz_fatal_at(P, &it, "array index %g out of range 0..%d", f, a->dims[d] - 1);
            idx = idx * (size_t)a->dims[d] + (size_t)f;
        }
        v = &a->elems[idx];
        if (v->type == PV_NONE)
            pz_fatal_at(P, name, "array element of '%.*s' used before it was set", name->len,
                        name->s);
    }
    return v;
}

pz_vtype pz_ident_type(pz *P, const pz_tok *name)
{
    pz_sym *s = pz_lookup(P, name->s, name->len);
    if (!s)
        return PV_NONE;
    if (s->val.type == PV_ARRAY) {
        const pz_array *a = s->val.ptr;
        return a->count && a->elems[0].type != PV_NONE ? a->elems[0].type : PV_NUM;
    }
    return s->val.type;
}

/* ---- rvalues ---- */

static pz_value boxed(pz_vtype type, void *ptr)
{
    pz_value v;
    memset(&v, 0, sizeof v);
    v.type = type;
    v.ptr = ptr;
    return v;
}

static pz_value identifier_rvalue(pz *P, pz_sym *s, int *done)
{
    pz_tok name = *pz_next(P);
    *done = 1;
    pz_value *v = &s->val;
    if (v->type == PV_ARRAY && pz_peek(P)->type == '[') {
        pz_array *a = v->ptr;
        int numeric = a->count == 0 || a->elems[0].type == PV_NUM || a->elems[0].type == PV_NONE;
        if (!numeric) {
            size_t idx = 0;
            for (int d = 0; d < a->ndims; d++) {
                pz_expect(P, '[', "for the array index");
                pz_tok it = *pz_peek(P);
                double f = pz_float(P);
                pz_expect(P, ']', "after the array index");
                if (!(f >= 0 && f < a->dims[d]))
                    pz_fatal_at(P, &it, "array index %g out of range 0..%d", f, a->dims[d] - 1);
                idx = idx * (size_t)a->dims[d] + (size_t)f;
            }
            if (a->elems[idx].type == PV_NONE)
                pz_fatal_at(P, &name, "array element used before it was set");
            return a->elems[idx];
        }
        /* a numeric expression starting with this array element */
        pz_push_token(P, &name);
        *done = 0;
        return *v;
    }
    return *v;
}

static pz_value rvalue(pz *P);

/* A value that may be stored (in a symbol): never in the statement arena. */
pz_value pz_rvalue(pz *P)
{
    int save = P->temp;
    P->temp = 0;
    pz_value v = rvalue(P);
    P->temp = save;
    return v;
}

static pz_value rvalue(pz *P)
{
    const pz_tok *t = pz_peek(P);
    if (t->type == TK_IDENT) {
        pz_sym *s = pz_lookup(P, t->s, t->len);
        if (s && s->val.type != PV_NUM) {
            int done;
            pz_value v = identifier_rvalue(P, s, &done);
            if (done)
                return v;
        }
    }
    if (starts_string(P))
        return boxed(PV_STRING, pz_string(P));
    if (pz_chapter_function_start(t)) { /* chapter hook (issue 5): #declare F = function {...} */
        pz_next(P);
        const void *fn = pz_chapter_function(P);
        return boxed(PV_FUNCTION, (void *)fn);
    }
    if (t->type == TK_KW) {
        pz_tok kw = *t;
        if (pz_is_object_kw(kw.kw)) {
            pz_next(P);
            return boxed(PV_OBJECT, pz_parse_object(P, &kw));
        }
        switch (kw.kw) {
        case KW_texture:
            pz_next(P);
            return boxed(PV_TEXTURE, pz_texture_block(P));
        case KW_pigment: {
            pz_next(P);
            lz_pigment *pg = pz_alloc(P, sizeof *pg);
            *pg = P->deftex.pigment;
            pz_pigment_block(P, pg);
            return boxed(PV_PIGMENT, pg);
        }
        case KW_finish: {
            pz_next(P);
            lz_finish *f = pz_alloc(P, sizeof *f);
            *f = P->deftex.finish;
            pz_finish_block(P, f);
            return boxed(PV_FINISH, f);
        }
        case KW_interior:
            pz_next(P);
            return boxed(PV_INTERIOR, pz_interior_block(P));
        case KW_material:
            pz_next(P);
            return boxed(PV_MATERIAL, pz_material_block(P));
        case KW_camera: {
            pz_next(P);
            return boxed(PV_CAMERA, pz_parse_camera(P, NULL));
        }
        case KW_transform: {
            pz_next(P);
            lz_xform *x = pz_alloc(P, sizeof *x);
            *x = pz_transform_block(P);
            return boxed(PV_TRANSFORM, x);
        }
        case KW_array:
            pz_next(P);
            return parse_array(P, &kw);
        case KW_color: case KW_colour: case KW_rgb: case KW_rgbf: case KW_rgbt: case KW_rgbft:
        case KW_red: case KW_green: case KW_blue: case KW_filter: case KW_transmit: {
            lz_colour c = pz_colour(P);
            pz_value v;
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
            pz_fatal_at(P, &kw, "'%.*s' is not supported by luz", kw.len, kw.s);
        default:
            break;
        }
    }
    pz_value v = pz_expression(P);
    return v;
}
