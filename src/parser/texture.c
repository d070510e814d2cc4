/* SPDX-License-Identifier: MIT */
/*
 * texture.c - transforms, pigment, finish, texture and interior blocks.
 *
 * As in POV-Ray, pigment { } and finish { } modify the pigment / finish they
 * are given (a declared one is copied first), so `texture { T finish { phong
 * 1 } }` keeps the rest of T's finish.  Transforms of a pigment and of its
 * texture accumulate in lz_pigment.pattern in the order written.  Finish
 * values follow povray-semantics.md section 2 (roughness and exponent
 * stored as their inverse, `metallic` alone = 1, the reflection min/max
 * rules, the albedo scalings); colours and finish values are stored rounded
 * to float as POV-Ray 3.7 stores them (its FINISH fields are float).
 */
#include "parser/pstate.h"
#include "parser/chapter.h" /* luz-only chapter hooks (issue 5) */

#include <math.h>
#include <string.h>

lz_colour lz_pov_round_colour(lz_colour c)
{
    c.r = lz_f32(c.r);
    c.g = lz_f32(c.g);
    c.b = lz_f32(c.b);
    c.f = lz_f32(c.f);
    c.t = lz_f32(c.t);
    return c;
}

lz_rgb lz_pov_round_rgb(lz_colour c) { return rgb(lz_f32(c.r), lz_f32(c.g), lz_f32(c.b)); }

/* ---- transforms (section 9) ---- */

static lz_xform parse_matrix(lz_pov *P, const lz_pov_tok *kw)
{
    double m[12];
    lz_pov_tok open = *lz_pov_expect(P, '<', "after 'matrix'");
    for (int i = 0; i < 12; i++) {
        if (i > 0)
            lz_pov_expect(P, ',', "between the 12 matrix values");
        m[i] = lz_pov_float_component(P);
        if (!isfinite(m[i]))
            lz_pov_fatal_at(P, kw, "the matrix has a NaN or infinite value");
    }
    const lz_pov_tok *t = lz_pov_next(P);
    if (t->type != '>') {
        char b[64];
        if (t->type == TK_EOF)
            lz_pov_fatal_at(P, &open, "unterminated matrix: this '<' is never closed");
        lz_pov_fatal_at(P, t, "expected '>' after the 12 matrix values, found %s",
                    lz_pov_tok_desc(P, t, b, sizeof b));
    }
    lz_xform x;
    if (!lz_xform_matrix(m, &x))
        lz_pov_fatal_at(P, kw, "the matrix is singular (it has no inverse)");
    return x;
}

int lz_pov_parse_transform_item(lz_pov *P, const lz_pov_tok *kw, lz_xform *out)
{
    if (kw->type != TK_KW)
        return 0;
    switch (kw->kw) {
    case KW_translate: *out = lz_xform_translate(lz_pov_vector(P)); return 1;
    case KW_rotate: *out = lz_xform_rotate(lz_pov_vector(P)); return 1;
    case KW_scale: {
        /* POV-Ray (Parse_Scale_Vector) only warns and scales that axis by 1 instead */
        lz_pov_tok at = *lz_pov_peek(P);
        lz_vec3 s = lz_pov_vector(P);
        double *c[3] = { &s.x, &s.y, &s.z };
        for (int i = 0; i < 3; i++) {
            if (*c[i] == 0) {
                lz_pov_warn_at(P, &at, LUZ_SEVERITY_WARNING,
                           "scale by zero in %c: changed to 1 (as POV-Ray does)", "xyz"[i]);
                *c[i] = 1;
            }
        }
        if (!lz_xform_scale(s, out))
            lz_pov_fatal_at(P, &at, "scale by zero");
        return 1;
    }
    case KW_matrix: *out = parse_matrix(P, kw); return 1;
    case KW_transform: {
        const lz_pov_tok *t = lz_pov_peek(P);
        if (t->type == '{') {
            *out = lz_pov_transform_block(P);
            return 1;
        }
        lz_pov_tok id = *lz_pov_next(P);
        lz_pov_sym *s = id.type == TK_IDENT ? lz_pov_lookup(P, id.s, id.len) : NULL;
        if (!s || s->val.type != PV_TRANSFORM)
            lz_pov_fatal_at(P, &id, "expected '{' or a declared transform after 'transform'");
        *out = *(lz_xform *)s->val.ptr;
        return 1;
    }
    default: return 0;
    }
}

/* transform { [Ident] items... [inverse] } */
lz_xform lz_pov_transform_block(lz_pov *P)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'transform'");
    lz_xform acc = lz_xform_identity();
    int inverse = 0;
    for (;;) {
        lz_pov_tok t = *lz_pov_next(P);
        lz_xform x;
        if (t.type == '}')
            break;
        if (t.type == TK_IDENT) {
            lz_pov_sym *s = lz_pov_lookup(P, t.s, t.len);
            if (!s || s->val.type != PV_TRANSFORM)
                lz_pov_fatal_at(P, &t, "expected a transform, found '%.*s'", t.len, t.s);
            acc = lz_xform_then(&acc, (lz_xform *)s->val.ptr);
        } else if (t.type == TK_KW && t.kw == KW_inverse) {
            inverse = !inverse;
        } else if (lz_pov_parse_transform_item(P, &t, &x)) {
            acc = lz_xform_then(&acc, &x);
        } else {
            lz_pov_unget(P);
            lz_pov_close(P, &open, "transform block");
            break;
        }
    }
    return inverse ? lz_xform_inverse(&acc) : acc;
}

void lz_pov_texture_transform(lz_texture *t, const lz_xform *x)
{
    t->pigment.pattern = lz_xform_then(&t->pigment.pattern, x);
}

/* ---- pigment (section 3) ---- */

/* checker [colour [,] [colour]]; POV-Ray's default checker colours are blue and green. */
static void parse_checker(lz_pov *P, lz_pigment *pg)
{
    pg->kind = LZ_PIGMENT_CHECKER;
    pg->colour[0] = (lz_colour){ 0, 0, 1, 0, 0 };
    pg->colour[1] = (lz_colour){ 0, 1, 0, 0, 0 };
    for (int i = 0; i < 2; i++) {
        if (i == 1)
            lz_pov_accept(P, ',');
        const lz_pov_tok *t = lz_pov_peek(P);
        if (t->type == TK_KW && t->kw == KW_pigment) {
            lz_pov_tok kw = *lz_pov_next(P);
            lz_pov_error_at(P, &kw, "'pigment' entries in a checker list are not supported by luz");
            lz_pov_skip_block(P);
            continue;
        }
        if (!lz_pov_starts_colour(P))
            break;
        pg->colour[i] = lz_pov_round_colour(lz_pov_colour(P));
    }
}

void lz_pov_parse_pigment_body(lz_pov *P, lz_pigment *pg)
{
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == TK_IDENT) {
        lz_pov_sym *s = lz_pov_lookup(P, t->s, t->len);
        if (s && s->val.type == PV_PIGMENT) {
            lz_pov_next(P);
            *pg = *(lz_pigment *)s->val.ptr;
        }
    }
    for (;;) {
        t = lz_pov_peek(P);
        if (t->type == '}' || t->type == TK_EOF)
            return;
        lz_pov_tok kw = *t;
        lz_xform x;
        if (kw.type == TK_KW && kw.kw == KW_checker) {
            lz_pov_next(P);
            parse_checker(P, pg);
        } else if (kw.type == TK_KW && (kw.kw == KW_quick_color || kw.kw == KW_quick_colour)) {
            lz_pov_next(P);
            lz_pov_colour(P); /* only used by POV-Ray's low quality settings (+Q5 and below) */
        } else if (lz_pov_starts_colour(P) && !(kw.type == TK_KW && (kw.kw == KW_translate ||
                                                                 kw.kw == KW_rotate ||
                                                                 kw.kw == KW_scale))) {
            pg->kind = LZ_PIGMENT_SOLID;
            pg->colour[0] = lz_pov_round_colour(lz_pov_colour(P));
        } else if (kw.type == TK_KW && kw.kw == KW_UNSUPPORTED) {
            lz_pov_next(P);
            lz_pov_fatal_at(P, &kw, "'%.*s' is not supported by luz", kw.len, kw.s);
        } else if (kw.type == TK_IDENT) {
            lz_pov_next(P);
            if (!lz_pov_lookup(P, kw.s, kw.len))
                lz_pov_fatal_at(P, &kw, "unknown identifier '%.*s'", kw.len, kw.s);
            lz_pov_fatal_at(P, &kw, "wrong type: '%.*s' is not a pigment or colour", kw.len, kw.s);
        } else {
            lz_pov_next(P);
            if (!lz_pov_parse_transform_item(P, &kw, &x)) {
                lz_pov_unget(P);
                return;
            }
            pg->pattern = lz_xform_then(&pg->pattern, &x);
        }
    }
}

void lz_pov_pigment_block(lz_pov *P, lz_pigment *pg)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'pigment'");
    lz_pov_parse_pigment_body(P, pg);
    lz_pov_close(P, &open, "pigment");
}

/* ---- finish (section 2) ---- */

static double opt_float(lz_pov *P, double dflt)
{
    return lz_pov_starts_float(P) ? lz_pov_float(P) : dflt;
}

static void parse_reflection(lz_pov *P, lz_finish *f)
{
    if (lz_pov_peek(P)->type != '{') {
        /* old form: min = max = c, falloff 1, no Fresnel */
        lz_rgb c = lz_pov_round_rgb(lz_pov_colour(P));
        f->refl_min = f->refl_max = c;
        f->refl_falloff = 1;
        f->refl_fresnel = 0;
        return;
    }
    lz_pov_tok open = *lz_pov_next(P);
    lz_rgb c1 = lz_pov_round_rgb(lz_pov_colour(P)), c2 = c1;
    int two = 0;
    if (lz_pov_accept(P, ',')) {
        c2 = lz_pov_round_rgb(lz_pov_colour(P));
        two = 1;
    }
    int fresnel = 0;
    for (;;) {
        lz_pov_tok t = *lz_pov_next(P);
        if (t.type == '}')
            break;
        if (t.type != TK_KW) {
            lz_pov_unget(P);
            lz_pov_close(P, &open, "reflection block");
        }
        switch (t.kw) {
        case KW_fresnel: fresnel = opt_float(P, 1) != 0; break;
        case KW_falloff: f->refl_falloff = lz_f32(lz_pov_float(P)); break;
        case KW_exponent: {
            lz_pov_tok at = *lz_pov_peek(P);
            double e = lz_pov_float(P);
            if (e == 0)
                lz_pov_fatal_at(P, &at, "reflection exponent must not be zero");
            f->refl_inv_exponent = lz_f32(1.0 / e);
            break;
        }
        case KW_metallic: f->refl_metallic = lz_f32(opt_float(P, 1)); break;
        case KW_UNSUPPORTED:
            lz_pov_fatal_at(P, &t, "'%.*s' is not supported by luz", t.len, t.s);
        default:
            lz_pov_unget(P);
            lz_pov_close(P, &open, "reflection block");
        }
    }
    f->refl_fresnel = fresnel;
    if (two) {
        f->refl_min = c1;
        f->refl_max = c2;
    } else if (fresnel) {
        f->refl_min = rgb(0, 0, 0);
        f->refl_max = c1;
    } else {
        f->refl_min = f->refl_max = c1;
    }
}

static int finish_item(lz_pov *P, lz_finish *f, const lz_pov_tok *t, int *albedo)
{
    switch (t->kw) {
    case KW_ambient: f->ambient = lz_pov_round_rgb(lz_pov_colour(P)); return 1;
    case KW_emission: f->emission = lz_pov_round_rgb(lz_pov_colour(P)); return 1;
    case KW_diffuse:
        if (lz_pov_accept_kw(P, KW_albedo))
            albedo[0] = 1;
        f->diffuse = lz_f32(lz_pov_float(P));
        if (lz_pov_accept(P, ','))
            f->diffuse_back = lz_f32(lz_pov_float(P));
        return 1;
    case KW_brilliance: f->brilliance = lz_f32(lz_pov_float(P)); return 1;
    case KW_phong:
        if (lz_pov_accept_kw(P, KW_albedo))
            albedo[1] = 1;
        f->phong = lz_f32(lz_pov_float(P));
        return 1;
    case KW_phong_size: f->phong_size = lz_f32(lz_pov_float(P)); return 1;
    case KW_specular:
        if (lz_pov_accept_kw(P, KW_albedo))
            albedo[2] = 1;
        f->specular = lz_f32(lz_pov_float(P));
        return 1;
    case KW_roughness: {
        lz_pov_tok at = *lz_pov_peek(P);
        double r = lz_pov_float(P);
        if (r == 0) {
            lz_pov_warn_at(P, &at, LUZ_SEVERITY_WARNING, "zero roughness used (as POV-Ray: exponent 0)");
            f->roughness_exp = 0;
        } else {
            f->roughness_exp = lz_f32(1.0 / r);
        }
        return 1;
    }
    case KW_metallic: f->metallic = lz_f32(opt_float(P, 1)); return 1;
    case KW_reflection: parse_reflection(P, f); return 1;
    case KW_reflection_exponent: {
        lz_pov_tok at = *lz_pov_peek(P);
        double e = lz_pov_float(P);
        if (e == 0)
            lz_pov_fatal_at(P, &at, "reflection exponent must not be zero");
        f->refl_inv_exponent = lz_f32(1.0 / e);
        return 1;
    }
    case KW_conserve_energy: f->conserve_energy = opt_float(P, 1) != 0; return 1;
    default: return 0;
    }
}

/*
 * The declared value an identifier names, which must be of the given type
 * ("unknown identifier" or "wrong type: 'X' is not WHAT" otherwise).  The
 * identifier token is consumed.
 */
static const void *declared(lz_pov *P, int type, const char *what)
{
    lz_pov_tok id = *lz_pov_next(P);
    const lz_pov_value *v = lz_pov_ident_lookup(P, &id);
    if (!v)
        lz_pov_fatal_at(P, &id, "unknown identifier '%.*s'", id.len, id.s);
    if ((int)v->type != type)
        lz_pov_fatal_at(P, &id, "wrong type: '%.*s' is not %s", id.len, id.s, what);
    return v->ptr;
}

void lz_pov_parse_finish_body(lz_pov *P, lz_finish *f)
{
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == TK_IDENT && !lz_pov_chapter_finish_word(t)) { /* chapter hook: not a chapter word */
        *f = *(const lz_finish *)declared(P, PV_FINISH, "a finish");
    }
    int albedo[3] = { 0, 0, 0 };
    lz_pov_tok chapter_at = *lz_pov_peek(P);
    for (;;) {
        lz_pov_tok kw = *lz_pov_peek(P);
        if (lz_pov_chapter_finish_item(P, f, &kw)) /* luz-only chapter hook (parser/chapter.c) */
            continue;
        if (kw.type != TK_KW)
            break;
        lz_pov_next(P);
        if (finish_item(P, f, &kw, albedo))
            continue;
        if (kw.kw == KW_UNSUPPORTED) {
            lz_pov_error_at(P, &kw, "'%.*s' is not supported by luz", kw.len, kw.s);
            if (lz_pov_peek(P)->type == '{')
                lz_pov_skip_block(P);
            else if (lz_pov_starts_float(P))
                lz_pov_float(P);
            continue;
        }
        lz_pov_unget(P);
        break;
    }
    /* albedo: POV-Ray 3.7 scales by the final brilliance / phong_size / roughness */
    if (albedo[0])
        f->diffuse = lz_f32(f->diffuse * (f->brilliance + 1.0) / 2.0);
    if (albedo[1])
        f->phong = lz_f32(f->phong * (f->phong_size + 1.0) / 2.0);
    if (albedo[2]) {
        double k = f->roughness_exp;
        f->specular = lz_f32(f->specular * (k + 2.0) / (4.0 * (2.0 - pow(2.0, -k / 2.0))));
    }
    lz_pov_chapter_finish_done(P, f, &chapter_at); /* luz-only chapter hook */
}

void lz_pov_finish_block(lz_pov *P, lz_finish *f)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'finish'");
    lz_pov_parse_finish_body(P, f);
    lz_pov_close(P, &open, "finish");
}

/* ---- texture ---- */

void lz_pov_parse_texture_body(lz_pov *P, lz_texture *tx)
{
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == TK_IDENT) {
        *tx = *(const lz_texture *)declared(P, PV_TEXTURE, "a texture");
    }
    for (;;) {
        lz_pov_tok kw = *lz_pov_next(P);
        lz_xform x;
        if (kw.type == TK_KW && kw.kw == KW_pigment) {
            lz_pov_pigment_block(P, &tx->pigment);
        } else if (kw.type == TK_KW && kw.kw == KW_finish) {
            lz_pov_finish_block(P, &tx->finish);
        } else if (lz_pov_parse_transform_item(P, &kw, &x)) {
            lz_pov_texture_transform(tx, &x);
        } else if (kw.type == TK_KW && kw.kw == KW_UNSUPPORTED) {
            lz_pov_error_at(P, &kw, "'%.*s' is not supported by luz", kw.len, kw.s);
            lz_pov_skip_block(P);
        } else {
            lz_pov_unget(P);
            return;
        }
    }
}

lz_texture *lz_pov_texture_block(lz_pov *P)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'texture'");
    lz_texture *t = lz_pov_alloc_obj(P, sizeof *t);
    *t = P->deftex; /* a new texture starts as the default texture (#default) */
    lz_pov_parse_texture_body(P, t);
    lz_pov_close(P, &open, "texture");
    return t;
}

/* ---- interior (section 4) ---- */

void lz_pov_parse_interior_body(lz_pov *P, lz_interior *in)
{
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == TK_IDENT) {
        *in = *(const lz_interior *)declared(P, PV_INTERIOR, "an interior");
    }
    for (;;) {
        lz_pov_tok kw = *lz_pov_next(P);
        if (kw.type != TK_KW) {
            lz_pov_unget(P);
            return;
        }
        switch (kw.kw) {
        case KW_ior: in->ior = lz_pov_float(P); break;
        case KW_fade_distance: in->fade_distance = lz_pov_float(P); break;
        case KW_fade_power: in->fade_power = lz_pov_float(P); break;
        case KW_fade_color:
        case KW_fade_colour: in->fade_colour = lz_pov_round_rgb(lz_pov_colour(P)); break;
        case KW_UNSUPPORTED:
            lz_pov_error_at(P, &kw, "'%.*s' is not supported by luz", kw.len, kw.s);
            if (lz_pov_peek(P)->type == '{')
                lz_pov_skip_block(P);
            else if (lz_pov_starts_float(P))
                lz_pov_float(P);
            break;
        default: lz_pov_unget(P); return;
        }
    }
}

lz_interior *lz_pov_interior_block(lz_pov *P)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'interior'");
    lz_interior *in = lz_pov_alloc_obj(P, sizeof *in);
    lz_interior_default(in);
    lz_pov_parse_interior_body(P, in);
    lz_pov_close(P, &open, "interior");
    return in;
}

/* ---- material ---- */

lz_pov_material *lz_pov_material_block(lz_pov *P)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'material'");
    lz_pov_material *m = lz_pov_alloc_obj(P, sizeof *m);
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == TK_IDENT) {
        const lz_pov_material *src = declared(P, PV_MATERIAL, "a material");
        if (src->tex) {
            m->tex = lz_pov_alloc_obj(P, sizeof *m->tex);
            *m->tex = *src->tex;
        }
        if (src->interior) {
            m->interior = lz_pov_alloc_obj(P, sizeof *m->interior);
            *m->interior = *src->interior;
        }
    }
    for (;;) {
        lz_pov_tok kw = *lz_pov_next(P);
        lz_xform x;
        if (kw.type == TK_KW && kw.kw == KW_texture) {
            m->tex = lz_pov_texture_block(P);
        } else if (kw.type == TK_KW && kw.kw == KW_interior) {
            m->interior = lz_pov_interior_block(P);
        } else if (lz_pov_parse_transform_item(P, &kw, &x)) {
            if (m->tex)
                lz_pov_texture_transform(m->tex, &x);
        } else {
            lz_pov_unget(P);
            break;
        }
    }
    lz_pov_close(P, &open, "material");
    return m;
}
