/* SPDX-License-Identifier: MIT */
/*
 * chapter.c - parsing of the illumination chapter's luz-only words in
 * finish, light_source and mesh blocks (issue 5; the syntax is listed in
 * chapter.h).  Values are checked here so that the tracer can use them
 * without tests: a zero or negative Blinn half angle, a cut-off outside
 * [0, 90] or a sample count below 1 are errors at their position.
 */
#include "parser/chapter.h"

#include <math.h>
#include <string.h>

#include "geom/chapter.h"
#include "geom/iso.h"
#include <stdlib.h>
#include "shade/chapter.h"

/* The text of a token, keyword or identifier (phong, on, off are POV-Ray keywords). */
static int tok_is(const lz_pov_tok *t, const char *word)
{
    if (t->type != TK_IDENT && t->type != TK_KW)
        return 0;
    return t->len == (int)strlen(word) && memcmp(t->s, word, (size_t)t->len) == 0;
}

static double opt_float(lz_pov *P, double dflt) { return lz_pov_starts_float(P) ? lz_pov_float(P) : dflt; }

static void specular_model(lz_pov *P, lz_finish *f)
{
    static const char *const names[] = { "pov", "phong", "blinn", "romney" };
    lz_pov_tok t = *lz_pov_next(P);
    for (int i = 0; i < (int)(sizeof names / sizeof names[0]); i++)
        if (tok_is(&t, names[i])) {
            f->specular_model = (lz_specular_model)i;
            return;
        }
    lz_pov_fatal_at(P, &t, "expected pov, phong, blinn or romney after 'specular_model'");
}

static const char *const finish_words[] = { "specular_model", "ks", "kn", "blinn_half_angle",
                                           "ks_rule", "ks_fresnel", "fresnel_split",
                                           "conductor" };

int lz_pov_chapter_finish_word(const lz_pov_tok *t)
{
    if (t->type != TK_IDENT)
        return 0;
    for (size_t i = 0; i < sizeof finish_words / sizeof finish_words[0]; i++)
        if (tok_is(t, finish_words[i]))
            return 1;
    return 0;
}

int lz_pov_chapter_finish_item(lz_pov *P, lz_finish *f, const lz_pov_tok *t)
{
    if (t->type != TK_IDENT)
        return 0;
    lz_pov_tok kw = *t;
    if (tok_is(&kw, "specular_model")) {
        lz_pov_next(P);
        specular_model(P, f);
    } else if (tok_is(&kw, "ks")) {
        lz_pov_next(P);
        f->ks = lz_pov_float(P);
    } else if (tok_is(&kw, "kn")) {
        lz_pov_next(P);
        f->kn = lz_pov_float(P);
    } else if (tok_is(&kw, "blinn_half_angle")) {
        lz_pov_next(P);
        lz_pov_tok at = *lz_pov_peek(P);
        double b = lz_pov_float(P);
        if (!(b > 0.0 && b < 90.0))
            lz_pov_fatal_at(P, &at, "blinn_half_angle must lie between 0 and 90 degrees");
        f->kn = lz_chapter_blinn_exponent(b);
        if (f->specular_model == LZ_SPECULAR_POV)
            f->specular_model = LZ_SPECULAR_BLINN;
    } else if (tok_is(&kw, "ks_rule")) {
        lz_pov_next(P);
        f->ks_rule = opt_float(P, 1) != 0.0;
    } else if (tok_is(&kw, "ks_fresnel")) {
        lz_pov_next(P);
        f->ks_fresnel = 1;
        f->ks_fresnel_ior = opt_float(P, 0);
        if (f->specular_model == LZ_SPECULAR_POV)
            f->specular_model = LZ_SPECULAR_BLINN;
    } else if (tok_is(&kw, "fresnel_split")) {
        lz_pov_next(P);
        f->fresnel_split = opt_float(P, 1) != 0.0;
    } else if (tok_is(&kw, "conductor")) {
        lz_pov_next(P);
        lz_pov_tok at = *lz_pov_peek(P);
        lz_vec3 n = lz_pov_vector(P);
        lz_pov_accept(P, ',');
        lz_vec3 k = lz_pov_vector(P);
        if (!(n.x > 0.0 && n.y > 0.0 && n.z > 0.0) || k.x < 0.0 || k.y < 0.0 || k.z < 0.0)
            lz_pov_fatal_at(P, &at, "conductor needs n > 0 and k >= 0 in every channel");
        f->conductor = 1;
        f->cond_n = rgb(n.x, n.y, n.z);
        f->cond_k = rgb(k.x, k.y, k.z);
    } else {
        return 0;
    }
    return 1;
}

static int out01(double v) { return v < 0.0 || v > 1.0; }

void lz_pov_chapter_finish_done(lz_pov *P, lz_finish *f, const lz_pov_tok *at)
{
    lz_chapter_finish_resolve(f);
    if (!(lz_chapter_local(f) || f->ks_rule || f->fresnel_split))
        return; /* a POV-Ray finish: its larger values are its own business */
    lz_rgb a = f->ambient;
    if (out01(a.r) || out01(a.g) || out01(a.b))
        lz_pov_warn_at(P, at, LUZ_SEVERITY_WARNING,
                   "k_a (ambient) outside [0, 1]: the chapter's model expects 0 <= k_a <= 1");
    if (out01(f->diffuse))
        lz_pov_warn_at(P, at, LUZ_SEVERITY_WARNING,
                   "k_d (diffuse %g) outside [0, 1]: the chapter's model expects 0 <= k_d <= 1",
                   f->diffuse);
    if (lz_chapter_local(f) && !f->ks_fresnel && out01(f->ks))
        lz_pov_warn_at(P, at, LUZ_SEVERITY_WARNING,
                   "k_s (ks %g) outside [0, 1]: the chapter's model expects 0 <= k_s <= 1", f->ks);
}

int lz_pov_chapter_light_item(lz_pov *P, lz_light *l, const lz_pov_tok *t)
{
    if (t->type == TK_KW && t->kw == KW_ambient) {
        l->ambient = lz_pov_round_rgb(lz_pov_colour(P));
        return 1;
    }
    if (t->type != TK_IDENT)
        return 0;
    if (tok_is(t, "attenuation")) {
        lz_pov_tok k = *lz_pov_next(P);
        if (tok_is(&k, "none")) {
            l->atten_kind = 0;
        } else if (tok_is(&k, "inverse_square")) {
            l->atten_kind = 1;
        } else if (tok_is(&k, "quadratic")) {
            l->atten_kind = 2;
            l->c1 = lz_pov_float(P);
            lz_pov_accept(P, ',');
            l->c2 = lz_pov_float(P);
            lz_pov_accept(P, ',');
            l->c3 = lz_pov_float(P);
        } else {
            lz_pov_fatal_at(P, &k, "expected none, inverse_square or quadratic after 'attenuation'");
        }
    } else if (tok_is(t, "spot_exponent")) {
        l->chapter_spot = 1;
        l->spot_exponent = lz_pov_float(P);
        if (l->spot_cutoff_deg == 0.0)
            l->spot_cutoff_deg = 90.0;
    } else if (tok_is(t, "spot_cutoff")) {
        lz_pov_tok at = *lz_pov_peek(P);
        double g = lz_pov_float(P);
        if (!(g >= 0.0 && g <= 90.0))
            lz_pov_fatal_at(P, &at, "spot_cutoff must lie between 0 and 90 degrees");
        l->chapter_spot = 1;
        l->spot_cutoff_deg = g;
    } else if (tok_is(t, "distant")) {
        l->distant = 1;
        l->parallel = 1;
        if (l->kind == LZ_LIGHT_POINT)
            l->kind = LZ_LIGHT_PARALLEL;
    } else if (tok_is(t, "area_samples")) {
        lz_pov_tok at = *lz_pov_peek(P);
        double n = lz_pov_float(P);
        if (!(n >= 1.0 && n <= 65536.0))
            lz_pov_fatal_at(P, &at, "area_samples must lie between 1 and 65536");
        l->area_samples = (int)n;
    } else if (tok_is(t, "area_seed")) {
        l->area_seed = (uint32_t)(int64_t)lz_pov_float(P);
    } else {
        return 0;
    }
    return 1;
}

void lz_pov_chapter_light_done(lz_pov *P, lz_light *l, const lz_pov_tok *at)
{
    if (l->chapter_spot && l->kind == LZ_LIGHT_SPOT) {
        lz_pov_warn_at(P, at, LUZ_SEVERITY_WARNING,
                   "spot_exponent/spot_cutoff replace 'spotlight' (its radius, falloff and "
                   "tightness are ignored)");
        l->kind = l->parallel ? LZ_LIGHT_PARALLEL : LZ_LIGHT_POINT;
    }
    if (l->distant) {
        if (l->atten_kind != 0 || l->fade_power > 0.0 || l->area)
            lz_pov_warn_at(P, at, LUZ_SEVERITY_WARNING,
                       "a distant light has constant luminance: attenuation, fade and "
                       "area_light are ignored");
        l->atten_kind = 0;
        l->fade_power = 0.0;
        l->area = 0;
        l->kind = LZ_LIGHT_PARALLEL;
    }
    if (l->area_samples > 0 && !l->area)
        lz_pov_warn_at(P, at, LUZ_SEVERITY_WARNING, "area_samples without area_light has no effect");
}

int lz_pov_chapter_mesh_item(lz_pov *P, lz_pov_obj *ob)
{
    static const char *const modes[] = { "pov", "flat", "gouraud", "phong" };
    lz_pov_tok t = *lz_pov_peek(P);
    if (t.type != TK_IDENT || ob->kind != PO_SHAPE || ob->o.shape != LZ_SHAPE_MESH ||
        !ob->o.u.mesh.mesh)
        return 0;
    lz_mesh *m = ob->o.u.mesh.mesh;
    if (tok_is(&t, "tonalization")) {
        lz_pov_next(P);
        lz_pov_tok k = *lz_pov_next(P);
        for (int i = 0; i < 4; i++)
            if (tok_is(&k, modes[i])) {
                m->tonal = i;
                return 1;
            }
        lz_pov_fatal_at(P, &k, "expected pov, flat, gouraud or phong after 'tonalization'");
    }
    if (tok_is(&t, "crease_angle")) {
        lz_pov_next(P);
        lz_pov_tok at = *lz_pov_peek(P);
        double a = lz_pov_float(P);
        if (!(a >= 0.0 && a <= 180.0))
            lz_pov_fatal_at(P, &at, "crease_angle must lie between 0 and 180 degrees");
        m->crease_deg = a > 0.0 ? a : 1e-9; /* 0 stays distinct from "not given" */
        return 1;
    }
    return 0;
}

void lz_pov_chapter_mesh_done(lz_pov *P, lz_pov_obj *ob, const lz_pov_tok *kw)
{
    if (ob->kind != PO_SHAPE || ob->o.shape != LZ_SHAPE_MESH || !ob->o.u.mesh.mesh)
        return;
    lz_mesh *m = ob->o.u.mesh.mesh;
    if (m->tonal == LZ_TONAL_POV)
        return;
    if (m->crease_deg == 0.0)
        m->crease_deg = LZ_CHAPTER_CREASE_DEFAULT;
    int has_normals = m->normals && m->ntris_idx;
    if ((m->tonal == LZ_TONAL_GOURAUD || m->tonal == LZ_TONAL_PHONG) && !has_normals &&
        !lz_chapter_mesh_normals(m, m->crease_deg))
        lz_pov_fatal_at(P, kw, "out of memory for the mesh's vertex normals");
}

int lz_pov_chapter_torus_params(lz_pov *P, lz_pov_obj *ob)
{
    lz_object *o = &ob->o;
    o->shape = LZ_SHAPE_TORUS;
    lz_pov_tok at = *lz_pov_peek(P);
    o->u.torus.major = lz_pov_float(P);
    lz_pov_accept(P, ',');
    o->u.torus.minor = lz_pov_float(P);
    if (!(o->u.torus.minor > 0.0) || !(o->u.torus.major >= 0.0))
        lz_pov_fatal_at(P, &at, "torus radii must be positive (major >= 0, minor > 0)");
    if (lz_pov_accept_kw(P, KW_sturm))
        o->u.torus.sturm = 1;
    /* POV-Ray keeps the torus in its own space: an identity transform is still one. */
    return 1;
}

/* ---- functions and isosurfaces ---- */

typedef struct fn_build {
    lz_pov *P;
    lz_fn *f;
    int sp, maxsp;
    const char *param[3];
    int paramlen[3];
} fn_build;

static void *grow_arr(lz_pov *P, void *p, int *cap, int need, size_t elem)
{
    if (need <= *cap)
        return p;
    int nc = *cap ? *cap * 2 : 32;
    while (nc < need)
        nc *= 2;
    void *q = lz_scene_alloc(P->scene, (size_t)nc * elem);
    if (!q)
        lz_pov_fatal_at(P, NULL, "out of memory for a function");
    if (p)
        memcpy(q, p, (size_t)*cap * elem); /* the old block stays in the scene pool */
    *cap = nc;
    return q;
}

static void emit(fn_build *b, int op, int arg, int pops, int pushes)
{
    lz_fn *f = b->f;
    if (f->n == f->cap) {
        int cap = f->cap;
        f->op = grow_arr(b->P, f->op, &cap, f->n + 1, sizeof(int));
        cap = f->cap;
        f->arg = grow_arr(b->P, f->arg, &cap, f->n + 1, sizeof(int));
        f->cap = cap;
    }
    f->op[f->n] = op;
    f->arg[f->n] = arg;
    f->n++;
    b->sp += pushes - pops;
    if (b->sp > b->maxsp)
        b->maxsp = b->sp;
}

static void emit_const(fn_build *b, double v)
{
    lz_fn *f = b->f;
    f->k = grow_arr(b->P, f->k, &f->capk, f->nk + 1, sizeof(double));
    f->k[f->nk] = v;
    emit(b, LZ_FN_CONST, f->nk++, 0, 1);
}

static void fn_expr(fn_build *b);

typedef struct fn_name { const char *name; int op, nargs; } fn_name;
static const fn_name fn_names[] = {
    { "sin", LZ_FN_SIN, 1 }, { "cos", LZ_FN_COS, 1 }, { "tan", LZ_FN_TAN, 1 },
    { "asin", LZ_FN_ASIN, 1 }, { "acos", LZ_FN_ACOS, 1 }, { "atan", LZ_FN_ATAN, 1 },
    { "sinh", LZ_FN_SINH, 1 }, { "cosh", LZ_FN_COSH, 1 }, { "tanh", LZ_FN_TANH, 1 },
    { "asinh", LZ_FN_ASINH, 1 }, { "acosh", LZ_FN_ACOSH, 1 }, { "atanh", LZ_FN_ATANH, 1 },
    { "sqrt", LZ_FN_SQRT, 1 }, { "exp", LZ_FN_EXP, 1 }, { "ln", LZ_FN_LN, 1 },
    { "log", LZ_FN_LOG, 1 }, { "abs", LZ_FN_ABS, 1 }, { "floor", LZ_FN_FLOOR, 1 },
    { "ceil", LZ_FN_CEIL, 1 }, { "int", LZ_FN_INT, 1 }, { "degrees", LZ_FN_DEGREES, 1 },
    { "radians", LZ_FN_RADIANS, 1 }, { "atan2", LZ_FN_ATAN2, 2 }, { "pow", LZ_FN_POW, 2 },
    { "mod", LZ_FN_MOD, 2 }, { "div", LZ_FN_DIV_INT, 2 }, { "min", LZ_FN_MIN, -1 },
    { "max", LZ_FN_MAX, -1 }, { "select", LZ_FN_SELECT3, -2 },
};

/* ( arg, arg ... ): returns the count. */
static int fn_args(fn_build *b, const lz_pov_tok *name)
{
    lz_pov_expect(b->P, '(', "after the function name");
    int n = 0;
    if (!lz_pov_accept(b->P, ')')) {
        do {
            fn_expr(b);
            n++;
        } while (lz_pov_accept(b->P, ','));
        lz_pov_tok t = *lz_pov_next(b->P);
        if (t.type != ')')
            lz_pov_fatal_at(b->P, &t, "expected ')' closing the arguments of '%.*s'", name->len,
                        name->s);
    }
    return n;
}

static void fn_primary(fn_build *b)
{
    lz_pov *P = b->P;
    lz_pov_tok t = *lz_pov_next(P);
    if (t.type == TK_NUM) {
        emit_const(b, t.num);
        return;
    }
    if (t.type == '(') {
        fn_expr(b);
        lz_pov_tok c = *lz_pov_next(P);
        if (c.type != ')')
            lz_pov_fatal_at(P, &c, "expected ')' in the function");
        return;
    }
    if (t.type == TK_IDENT || t.type == TK_KW) {
        for (int i = 0; i < 3; i++)
            if (b->param[i] && t.len == b->paramlen[i] && memcmp(t.s, b->param[i], (size_t)t.len) == 0) {
                emit(b, LZ_FN_VAR, i, 0, 1);
                return;
            }
        if (tok_is(&t, "pi")) {
            emit_const(b, 3.14159265358979323846);
            return;
        }
        for (size_t i = 0; i < sizeof fn_names / sizeof fn_names[0]; i++) {
            if (!tok_is(&t, fn_names[i].name))
                continue;
            int n = fn_args(b, &t), want = fn_names[i].nargs;
            if (want == -1) { /* min, max: two or more */
                if (n < 2)
                    lz_pov_fatal_at(P, &t, "'%s' needs at least two arguments", fn_names[i].name);
                for (int k = 1; k < n; k++)
                    emit(b, fn_names[i].op, 0, 2, 1);
            } else if (want == -2) { /* select: 3 or 4 */
                if (n != 3 && n != 4)
                    lz_pov_fatal_at(P, &t, "'select' needs 3 or 4 arguments");
                emit(b, n == 3 ? LZ_FN_SELECT3 : LZ_FN_SELECT4, 0, n, 1);
            } else {
                if (n != want)
                    lz_pov_fatal_at(P, &t, "'%s' needs %d argument%s", fn_names[i].name, want,
                                want > 1 ? "s" : "");
                emit(b, fn_names[i].op, 0, want, 1);
            }
            return;
        }
        if (t.type == TK_IDENT) {
            lz_pov_sym *s = lz_pov_lookup(P, t.s, t.len);
            if (s && s->val.type == PV_NUM && s->val.n == 1) {
                emit_const(b, s->val.v[0]);
                return;
            }
            if (s && s->val.type == PV_FUNCTION) {
                int n = fn_args(b, &t);
                for (; n < 3; n++)
                    emit_const(b, 0.0); /* missing arguments are 0 */
                if (n > 3)
                    lz_pov_fatal_at(P, &t, "luz's functions take at most 3 arguments");
                lz_fn *f = b->f;
                f->calls = grow_arr(P, (void *)f->calls, &f->capcalls, f->ncalls + 1,
                                    sizeof(const lz_fn *));
                f->calls[f->ncalls] = s->val.ptr;
                emit(b, LZ_FN_CALL, f->ncalls++, 3, 1);
                return;
            }
        }
    }
    char buf[64];
    lz_pov_fatal_at(P, &t, "unexpected %s in a function", lz_pov_tok_desc(P, &t, buf, sizeof buf));
}

static void fn_unary(fn_build *b)
{
    if (lz_pov_accept(b->P, '-')) {
        fn_unary(b);
        emit(b, LZ_FN_NEG, 0, 1, 1);
    } else if (lz_pov_accept(b->P, '+')) {
        fn_unary(b);
    } else if (lz_pov_accept(b->P, '!')) {
        fn_unary(b);
        emit(b, LZ_FN_NOT, 0, 1, 1);
    } else {
        fn_primary(b);
    }
}

static void fn_power(fn_build *b)
{
    fn_unary(b);
    while (lz_pov_accept(b->P, '^')) {
        fn_unary(b);
        emit(b, LZ_FN_POW, 0, 2, 1);
    }
}

static void fn_term(fn_build *b)
{
    fn_power(b);
    for (;;) {
        if (lz_pov_accept(b->P, '*')) {
            fn_power(b);
            emit(b, LZ_FN_MUL, 0, 2, 1);
        } else if (lz_pov_accept(b->P, '/')) {
            fn_power(b);
            emit(b, LZ_FN_DIV, 0, 2, 1);
        } else {
            return;
        }
    }
}

static void fn_sum(fn_build *b)
{
    fn_term(b);
    for (;;) {
        if (lz_pov_accept(b->P, '+')) {
            fn_term(b);
            emit(b, LZ_FN_ADD, 0, 2, 1);
        } else if (lz_pov_accept(b->P, '-')) {
            fn_term(b);
            emit(b, LZ_FN_SUB, 0, 2, 1);
        } else {
            return;
        }
    }
}

static void fn_compare(fn_build *b)
{
    fn_sum(b);
    for (;;) {
        int op;
        const lz_pov_tok *t = lz_pov_peek(b->P);
        switch (t->type) {
        case '<': op = LZ_FN_LT; break;
        case '>': op = LZ_FN_GT; break;
        case '=': op = LZ_FN_EQ; break;
        case TK_LE: op = LZ_FN_LE; break;
        case TK_GE: op = LZ_FN_GE; break;
        case TK_NE: op = LZ_FN_NE; break;
        default: return;
        }
        lz_pov_next(b->P);
        fn_sum(b);
        emit(b, op, 0, 2, 1);
    }
}

static void fn_logic(fn_build *b)
{
    fn_compare(b);
    for (;;) {
        if (lz_pov_accept(b->P, '&')) {
            fn_compare(b);
            emit(b, LZ_FN_AND, 0, 2, 1);
        } else if (lz_pov_accept(b->P, '|')) {
            fn_compare(b);
            emit(b, LZ_FN_OR, 0, 2, 1);
        } else {
            return;
        }
    }
}

static void fn_expr(fn_build *b)
{
    if (++b->P->depth > 200)
        lz_pov_fatal_at(b->P, lz_pov_peek(b->P), "function nested too deeply");
    fn_logic(b);
    if (lz_pov_accept(b->P, '?')) {
        fn_expr(b);
        lz_pov_expect(b->P, ':', "in c ? a : b");
        fn_expr(b);
        emit(b, LZ_FN_COND, 0, 3, 1);
    }
    b->P->depth--;
}

int lz_pov_chapter_function_start(const lz_pov_tok *t) { return tok_is(t, "function"); }

const lz_fn *lz_pov_chapter_function(lz_pov *P)
{
    fn_build b;
    memset(&b, 0, sizeof b);
    b.P = P;
    b.f = lz_scene_alloc(P->scene, sizeof *b.f);
    if (!b.f)
        lz_pov_fatal_at(P, NULL, "out of memory for a function");
    static const char *const xyz[3] = { "x", "y", "z" };
    if (lz_pov_accept(P, '(')) {
        int n = 0;
        do {
            lz_pov_tok t = *lz_pov_next(P);
            if ((t.type != TK_IDENT && t.type != TK_KW) || n == 3)
                lz_pov_fatal_at(P, &t, "expected up to three parameter names");
            b.param[n] = lz_pov_strndup(P, t.s, (size_t)t.len);
            b.paramlen[n++] = t.len;
        } while (lz_pov_accept(P, ','));
        lz_pov_expect(P, ')', "after the function's parameters");
    } else {
        for (int i = 0; i < 3; i++) {
            b.param[i] = xyz[i];
            b.paramlen[i] = 1;
        }
    }
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'function'");
    fn_expr(&b);
    lz_pov_close(P, &open, "function");
    if (b.maxsp > LZ_FN_STACK)
        lz_pov_fatal_at(P, &open, "function too deeply nested for luz (stack of %d)", LZ_FN_STACK);
    b.f->depth = b.maxsp;
    return b.f;
}

/* contained_by { box { a, b } | sphere { c, r } } */
static void contained_by(lz_pov *P, lz_iso *iso)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'contained_by'");
    lz_pov_tok k = *lz_pov_next(P);
    lz_pov_tok o2 = *lz_pov_expect(P, '{', "after the container shape");
    if (k.type == TK_KW && k.kw == KW_box) {
        lz_vec3 a = lz_pov_vector(P);
        lz_pov_accept(P, ',');
        lz_vec3 c = lz_pov_vector(P);
        iso->container = 0;
        iso->lo = v3_min(a, c);
        iso->hi = v3_max(a, c);
    } else if (k.type == TK_KW && k.kw == KW_sphere) {
        iso->container = 1;
        iso->centre = lz_pov_vector(P);
        lz_pov_accept(P, ',');
        iso->radius = fabs(lz_pov_float(P));
    } else {
        lz_pov_fatal_at(P, &k, "contained_by takes a box or a sphere");
    }
    lz_pov_close(P, &o2, "container");
    lz_pov_close(P, &open, "contained_by");
}

lz_pov_obj *lz_pov_chapter_parse_isosurface(lz_pov *P, const lz_pov_tok *kw)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'isosurface'");
    lz_pov_obj *ob = lz_pov_new_obj(P, PO_SHAPE, kw);
    lz_iso *iso = lz_scene_alloc(P->scene, sizeof *iso);
    if (!iso)
        lz_pov_fatal_at(P, kw, "out of memory");
    /* POV-Ray's defaults: box { -1, 1 }, threshold 0, accuracy 0.001, max_gradient 1.1 */
    iso->lo = v3(-1, -1, -1);
    iso->hi = v3(1, 1, 1);
    iso->accuracy = 0.001;
    iso->max_gradient = 1.1;
    iso->max_trace = 1;
    ob->o.shape = LZ_SHAPE_ISOSURFACE;
    ob->o.u.iso.iso = iso;
    for (;;) {
        lz_pov_tok t = *lz_pov_peek(P);
        if (tok_is(&t, "function")) {
            lz_pov_next(P);
            if (lz_pov_peek(P)->type == '{') {
                iso->fn = lz_pov_chapter_function(P);
            } else {
                /* function { F } written as a declared function's name inside braces is handled
                 * by the expression compiler; a bare name is an error as in POV-Ray */
                lz_pov_fatal_at(P, &t, "expected '{' after 'function'");
            }
        } else if (tok_is(&t, "contained_by")) {
            lz_pov_next(P);
            contained_by(P, iso);
        } else if (tok_is(&t, "threshold")) {
            lz_pov_next(P);
            iso->threshold = lz_pov_float(P);
        } else if (tok_is(&t, "accuracy")) {
            lz_pov_next(P);
            lz_pov_tok at = *lz_pov_peek(P);
            iso->accuracy = lz_pov_float(P);
            if (!(iso->accuracy > 0.0))
                lz_pov_fatal_at(P, &at, "accuracy must be positive");
        } else if (tok_is(&t, "max_gradient")) {
            lz_pov_next(P);
            lz_pov_tok at = *lz_pov_peek(P);
            iso->max_gradient = lz_pov_float(P);
            if (!(iso->max_gradient > 0.0))
                lz_pov_fatal_at(P, &at, "max_gradient must be positive");
        } else if (t.type == TK_KW && t.kw == KW_open) {
            lz_pov_next(P);
            iso->open = 1;
        } else if (tok_is(&t, "evaluate")) {
            lz_pov_next(P); /* POV-Ray's adaptive-gradient hint: not used */
            lz_pov_warn_at(P, &t, LUZ_SEVERITY_WARNING, "'%.*s' is ignored by luz", t.len, t.s);
            lz_pov_float(P);
            while (lz_pov_accept(P, ','))
                lz_pov_float(P);
        } else if (tok_is(&t, "max_trace")) {
            lz_pov_next(P);
            lz_pov_tok at = *lz_pov_peek(P);
            double m = lz_pov_float(P);
            iso->max_trace = m < 1.0 ? 1 : m > 10.0 ? 10 : (int)m;
            if (m > 4.0)
                lz_pov_warn_at(P, &at, LUZ_SEVERITY_WARNING,
                               "luz keeps at most 4 isosurface roots per ray");
        } else if (tok_is(&t, "all_intersections")) {
            lz_pov_next(P);
            iso->max_trace = 10; /* POV-Ray's ISOSURFACE_MAXTRACE */
        } else {
            break;
        }
    }
    if (!iso->fn)
        lz_pov_fatal_at(P, kw, "isosurface needs a function { ... }");
    lz_pov_object_mods(P, ob);
    lz_pov_close(P, &open, "isosurface");
    return ob;
}
