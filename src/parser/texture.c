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

lz_colour pz_round_colour(lz_colour c)
{
    c.r = lz_f32(c.r);
    c.g = lz_f32(c.g);
    c.b = lz_f32(c.b);
    c.f = lz_f32(c.f);
    c.t = lz_f32(c.t);
    return c;
}

lz_rgb pz_round_rgb(lz_colour c) { return rgb(lz_f32(c.r), lz_f32(c.g), lz_f32(c.b)); }

/* ---- transforms (section 9) ---- */

static lz_xform parse_matrix(pz *P, const pz_tok *kw)
{
    double m[12];
    pz_tok open = *pz_expect(P, '<', "after 'matrix'");
    for (int i = 0; i < 12; i++) {
        if (i > 0)
            pz_expect(P, ',', "between the 12 matrix values");
        m[i] = pz_float_component(P);
        if (!isfinite(m[i]))
            pz_fatal_at(P, kw, "the matrix has a NaN or infinite value");
    }
    const pz_tok *t = pz_next(P);
    if (t->type != '>') {
        char b[64];
        if (t->type == TK_EOF)
            pz_fatal_at(P, &open, "unterminated matrix: this '<' is never closed");
        pz_fatal_at(P, t, "expected '>' after the 12 matrix values, found %s",
                    pz_tok_desc(P, t, b, sizeof b));
    }
    lz_xform x;
    if (!lz_xform_matrix(m, &x))
        pz_fatal_at(P, kw, "the matrix is singular (it has no inverse)");
    return x;
}

int pz_parse_transform_item(pz *P, const pz_tok *kw, lz_xform *out)
{
    if (kw->type != TK_KW)
        return 0;
    switch (kw->kw) {
    case KW_translate: *out = lz_xform_translate(pz_vector(P)); return 1;
    case KW_rotate: *out = lz_xform_rotate(pz_vector(P)); return 1;
    case KW_scale: {
        /* POV-Ray (Parse_Scale_Vector) only warns and scales that axis by 1 instead */
        pz_tok at = *pz_peek(P);
        lz_vec3 s = pz_vector(P);
        double *c[3] = { &s.x, &s.y, &s.z };
        for (int i = 0; i < 3; i++) {
            if (*c[i] == 0) {
                pz_warn_at(P, &at, LUZ_SEVERITY_WARNING,
                           "scale by zero in %c: changed to 1 (as POV-Ray does)", "xyz"[i]);
                *c[i] = 1;
            }
        }
        if (!lz_xform_scale(s, out))
            pz_fatal_at(P, &at, "scale by zero");
        return 1;
    }
    case KW_matrix: *out = parse_matrix(P, kw); return 1;
    case KW_transform: {
        const pz_tok *t = pz_peek(P);
        if (t->type == '{') {
            *out = pz_transform_block(P);
            return 1;
        }
        pz_tok id = *pz_next(P);
        pz_sym *s = id.type == TK_IDENT ? pz_lookup(P, id.s, id.len) : NULL;
        if (!s || s->val.type != PV_TRANSFORM)
            pz_fatal_at(P, &id, "expected '{' or a declared transform after 'transform'");
        *out = *(lz_xform *)s->val.ptr;
        return 1;
    }
    default: return 0;
    }
}

/* transform { [Ident] items... [inverse] } */
lz_xform pz_transform_block(pz *P)
{
    pz_tok open = *pz_expect(P, '{', "after 'transform'");
    lz_xform acc = lz_xform_identity();
    int inverse = 0;
    for (;;) {
        pz_tok t = *pz_next(P);
        lz_xform x;
        if (t.type == '}')
            break;
        if (t.type == TK_IDENT) {
            pz_sym *s = pz_lookup(P, t.s, t.len);
            if (!s || s->val.type != PV_TRANSFORM)
                pz_fatal_at(P, &t, "expected a transform, found '%.*s'", t.len, t.s);
            acc = lz_xform_then(&acc, (lz_xform *)s->val.ptr);
        } else if (t.type == TK_KW && t.kw == KW_inverse) {
            inverse = !inverse;
        } else if (pz_parse_transform_item(P, &t, &x)) {
            acc = lz_xform_then(&acc, &x);
        } else {
            pz_unget(P);
            pz_close(P, &open, "transform block");
            break;
        }
    }
    return inverse ? lz_xform_inverse(&acc) : acc;
}

void pz_texture_transform(lz_texture *t, const lz_xform *x)
{
    t->pigment.pattern = lz_xform_then(&t->pigment.pattern, x);
}

/* ---- pigment (section 3) ---- */

/* checker [colour [,] [colour]]; POV-Ray's default checker colours are blue and green. */
static void parse_checker(pz *P, lz_pigment *pg)
{
    pg->kind = LZ_PIGMENT_CHECKER;
    pg->colour[0] = (lz_colour){ 0, 0, 1, 0, 0 };
    pg->colour[1] = (lz_colour){ 0, 1, 0, 0, 0 };
    for (int i = 0; i < 2; i++) {
        if (i == 1)
            pz_accept(P, ',');
        const pz_tok *t = pz_peek(P);
        if (t->type == TK_KW && t->kw == KW_pigment) {
            pz_tok kw = *pz_next(P);
            pz_error_at(P, &kw, "'pigment' entries in a checker list are not supported by luz");
            pz_skip_block(P);
            continue;
        }
        if (!pz_starts_colour(P))
            break;
        pg->colour[i] = pz_round_colour(pz_colour(P));
    }
}

void pz_parse_pigment_body(pz *P, lz_pigment *pg)
{
    const pz_tok *t = pz_peek(P);
    if (t->type == TK_IDENT) {
        pz_sym *s = pz_lookup(P, t->s, t->len);
        if (s && s->val.type == PV_PIGMENT) {
            pz_next(P);
            *pg = *(lz_pigment *)s->val.ptr;
        }
    }
    for (;;) {
        t = pz_peek(P);
        if (t->type == '}' || t->type == TK_EOF)
            return;
        pz_tok kw = *t;
        lz_xform x;
        if (kw.type == TK_KW && kw.kw == KW_checker) {
            pz_next(P);
            parse_checker(P, pg);
        } else if (kw.type == TK_KW && (kw.kw == KW_quick_color || kw.kw == KW_quick_colour)) {
            pz_next(P);
            pz_colour(P); /* only used by POV-Ray's low quality settings (+Q5 and below) */
        } else if (pz_starts_colour(P) && !(kw.type == TK_KW && (kw.kw == KW_translate ||
                                                                 kw.kw == KW_rotate ||
                                                                 kw.kw == KW_scale))) {
            pg->kind = LZ_PIGMENT_SOLID;
            pg->colour[0] = pz_round_colour(pz_colour(P));
        } else if (kw.type == TK_KW && kw.kw == KW_UNSUPPORTED) {
            pz_next(P);
            pz_fatal_at(P, &kw, "'%.*s' is not supported by luz", kw.len, kw.s);
        } else if (kw.type == TK_IDENT) {
            pz_next(P);
            if (!pz_lookup(P, kw.s, kw.len))
                pz_fatal_at(P, &kw, "unknown identifier '%.*s'", kw.len, kw.s);
            pz_fatal_at(P, &kw, "wrong type: '%.*s' is not a pigment or colour", kw.len, kw.s);
        } else {
            pz_next(P);
            if (!pz_parse_transform_item(P, &kw, &x)) {
                pz_unget(P);
                return;
            }
            pg->pattern = lz_xform_then(&pg->pattern, &x);
        }
    }
}

void pz_pigment_block(pz *P, lz_pigment *pg)
{
    pz_tok open = *pz_expect(P, '{', "after 'pigment'");
    pz_parse_pigment_body(P, pg);
    pz_close(P, &open, "pigment");
}

/* ---- finish (section 2) ---- */

static double opt_float(pz *P, double dflt)
{
    return pz_starts_float(P) ? pz_float(P) : dflt;
}

static void parse_reflection(pz *P, lz_finish *f)
{
    if (pz_peek(P)->type != '{') {
        /* old form: min = max = c, falloff 1, no Fresnel */
        lz_rgb c = pz_round_rgb(pz_colour(P));
        f->refl_min = f->refl_max = c;
        f->refl_falloff = 1;
        f->refl_fresnel = 0;
        return;
    }
    pz_tok open = *pz_next(P);
    lz_rgb c1 = pz_round_rgb(pz_colour(P)), c2 = c1;
    int two = 0;
    if (pz_accept(P, ',')) {
        c2 = pz_round_rgb(pz_colour(P));
        two = 1;
    }
    int fresnel = 0;
    for (;;) {
        pz_tok t = *pz_next(P);
        if (t.type == '}')
            break;
        if (t.type != TK_KW) {
            pz_unget(P);
            pz_close(P, &open, "reflection block");
        }
        switch (t.kw) {
        case KW_fresnel: fresnel = opt_float(P, 1) != 0; break;
        case KW_falloff: f->refl_falloff = lz_f32(pz_float(P)); break;
        case KW_exponent: {
            pz_tok at = *pz_peek(P);
            double e = pz_float(P);
            if (e == 0)
                pz_fatal_at(P, &at, "reflection exponent must not be zero");
            f->refl_inv_exponent = lz_f32(1.0 / e);
            break;
        }
        case KW_metallic: f->refl_metallic = lz_f32(opt_float(P, 1)); break;
        case KW_UNSUPPORTED:
            pz_fatal_at(P, &t, "'%.*s' is not supported by luz", t.len, t.s);
        default:
            pz_unget(P);
            pz_close(P, &open, "reflection block");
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

static int finish_item(pz *P, lz_finish *f, const pz_tok *t, int *albedo)
{
    switch (t->kw) {
    case KW_ambient: f->ambient = pz_round_rgb(pz_colour(P)); return 1;
    case KW_emission: f->emission = pz_round_rgb(pz_colour(P)); return 1;
    case KW_diffuse:
        if (pz_accept_kw(P, KW_albedo))
            albedo[0] = 1;
        f->diffuse = lz_f32(pz_float(P));
        if (pz_accept(P, ','))
            f->diffuse_back = lz_f32(pz_float(P));
        return 1;
    case KW_brilliance: f->brilliance = lz_f32(pz_float(P)); return 1;
    case KW_phong:
        if (pz_accept_kw(P, KW_albedo))
            albedo[1] = 1;
        f->phong = lz_f32(pz_float(P));
        return 1;
    case KW_phong_size: f->phong_size = lz_f32(pz_float(P)); return 1;
    case KW_specular:
        if (pz_accept_kw(P, KW_albedo))
            albedo[2] = 1;
        f->specular = lz_f32(pz_float(P));
        return 1;
    case KW_roughness: {
        pz_tok at = *pz_peek(P);
        double r = pz_float(P);
        if (r == 0) {
            pz_warn_at(P, &at, LUZ_SEVERITY_WARNING, "zero roughness used (as POV-Ray: exponent 0)");
            f->roughness_exp = 0;
        } else {
            f->roughness_exp = lz_f32(1.0 / r);
        }
        return 1;
    }
    case KW_metallic: f->metallic = lz_f32(opt_float(P, 1)); return 1;
    case KW_reflection: parse_reflection(P, f); return 1;
    case KW_reflection_exponent: {
        pz_tok at = *pz_peek(P);
        double e = pz_float(P);
        if (e == 0)
            pz_fatal_at(P, &at, "reflection exponent must not be zero");
        f->refl_inv_exponent = lz_f32(1.0 / e);
        return 1;
    }
    case KW_conserve_energy: f->conserve_energy = opt_float(P, 1) != 0; return 1;
    default: return 0;
    }
}

void pz_parse_finish_body(pz *P, lz_finish *f)
{
    const pz_tok *t = pz_peek(P);
    if (t->type == TK_IDENT && !pz_chapter_finish_word(t)) { /* chapter hook: not a chapter word */
        pz_tok id = *t;
        pz_next(P);
        const pz_value *v = pz_ident_lookup(P, &id);
        if (!v)
            pz_fatal_at(P, &id, "unknown identifier '%.*s'", id.len, id.s);
        if (v->type != PV_FINISH)
            pz_fatal_at(P, &id, "wrong type: '%.*s' is not a finish", id.len, id.s);
        *f = *(lz_finish *)v->ptr;
    }
    int albedo[3] = { 0, 0, 0 };
    pz_tok chapter_at = *pz_peek(P);
    for (;;) {
        pz_tok kw = *pz_peek(P);
        if (pz_chapter_finish_item(P, f, &kw)) /* luz-only chapter hook (parser/chapter.c) */
            continue;
        if (kw.type != TK_KW)
            break;
        pz_next(P);
        if (finish_item(P, f, &kw, albedo))
            continue;
        if (kw.kw == KW_UNSUPPORTED) {
            pz_error_at(P, &kw, "'%.*s' is not supported by luz", kw.len, kw.s);
            if (pz_peek(P)->type == '{')
                pz_skip_block(P);
            else if (pz_starts_float(P))
                pz_float(P);
            continue;
        }
        pz_unget(P);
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
    pz_chapter_finish_done(P, f, &chapter_at); /* luz-only chapter hook */
}

void pz_finish_block(pz *P, lz_finish *f)
{
    pz_tok open = *pz_expect(P, '{', "after 'finish'");
    pz_parse_finish_body(P, f);
    pz_close(P, &open, "finish");
}

/* ---- texture ---- */

void pz_parse_texture_body(pz *P, lz_texture *tx)
{
    const pz_tok *t = pz_peek(P);
    if (t->type == TK_IDENT) {
        pz_tok id = *t;
        pz_next(P);
        const pz_value *v = pz_ident_lookup(P, &id);
        if (!v)
            pz_fatal_at(P, &id, "unknown identifier '%.*s'", id.len, id.s);
        if (v->type != PV_TEXTURE)
            pz_fatal_at(P, &id, "wrong type: '%.*s' is not a texture", id.len, id.s);
        *tx = *(lz_texture *)v->ptr;
    }
    for (;;) {
        pz_tok kw = *pz_next(P);
        lz_xform x;
        if (kw.type == TK_KW && kw.kw == KW_pigment) {
            pz_pigment_block(P, &tx->pigment);
        } else if (kw.type == TK_KW && kw.kw == KW_finish) {
            pz_finish_block(P, &tx->finish);
        } else if (pz_parse_transform_item(P, &kw, &x)) {
            pz_texture_transform(tx, &x);
        } else if (kw.type == TK_KW && kw.kw == KW_UNSUPPORTED) {
            pz_error_at(P, &kw, "'%.*s' is not supported by luz", kw.len, kw.s);
            pz_skip_block(P);
        } else {
            pz_unget(P);
            return;
        }
    }
}

lz_texture *pz_texture_block(pz *P)
{
    pz_tok open = *pz_expect(P, '{', "after 'texture'");
    lz_texture *t = pz_alloc_obj(P, sizeof *t);
    *t = P->deftex; /* a new texture starts as the default texture (#default) */
    pz_parse_texture_body(P, t);
    pz_close(P, &open, "texture");
    return t;
}

/* ---- interior (section 4) ---- */

void pz_parse_interior_body(pz *P, lz_interior *in)
{
    const pz_tok *t = pz_peek(P);
    if (t->type == TK_IDENT) {
        pz_tok id = *t;
        pz_next(P);
        const pz_value *v = pz_ident_lookup(P, &id);
        if (!v)
            pz_fatal_at(P, &id, "unknown identifier '%.*s'", id.len, id.s);
        if (v->type != PV_INTERIOR)
            pz_fatal_at(P, &id, "wrong type: '%.*s' is not an interior", id.len, id.s);
        *in = *(lz_interior *)v->ptr;
    }
    for (;;) {
        pz_tok kw = *pz_next(P);
        if (kw.type != TK_KW) {
            pz_unget(P);
            return;
        }
        switch (kw.kw) {
        case KW_ior: in->ior = pz_float(P); break;
        case KW_fade_distance: in->fade_distance = pz_float(P); break;
        case KW_fade_power: in->fade_power = pz_float(P); break;
        case KW_fade_color:
        case KW_fade_colour: in->fade_colour = pz_round_rgb(pz_colour(P)); break;
        case KW_UNSUPPORTED:
            pz_error_at(P, &kw, "'%.*s' is not supported by luz", kw.len, kw.s);
            if (pz_peek(P)->type == '{')
                pz_skip_block(P);
            else if (pz_starts_float(P))
                pz_float(P);
            break;
        default: pz_unget(P); return;
        }
    }
}

lz_interior *pz_interior_block(pz *P)
{
    pz_tok open = *pz_expect(P, '{', "after 'interior'");
    lz_interior *in = pz_alloc_obj(P, sizeof *in);
    lz_interior_default(in);
    pz_parse_interior_body(P, in);
    pz_close(P, &open, "interior");
    return in;
}

/* ---- material ---- */

pz_material *pz_material_block(pz *P)
{
    pz_tok open = *pz_expect(P, '{', "after 'material'");
    pz_material *m = pz_alloc_obj(P, sizeof *m);
    const pz_tok *t = pz_peek(P);
    if (t->type == TK_IDENT) {
        pz_tok id = *pz_next(P);
        const pz_value *v = pz_ident_lookup(P, &id);
        if (!v)
            pz_fatal_at(P, &id, "unknown identifier '%.*s'", id.len, id.s);
        if (v->type != PV_MATERIAL)
            pz_fatal_at(P, &id, "wrong type: '%.*s' is not a material", id.len, id.s);
        const pz_material *src = v->ptr;
        if (src->tex) {
            m->tex = pz_alloc_obj(P, sizeof *m->tex);
            *m->tex = *src->tex;
        }
        if (src->interior) {
            m->interior = pz_alloc_obj(P, sizeof *m->interior);
            *m->interior = *src->interior;
        }
    }
    for (;;) {
        pz_tok kw = *pz_next(P);
        lz_xform x;
        if (kw.type == TK_KW && kw.kw == KW_texture) {
            m->tex = pz_texture_block(P);
        } else if (kw.type == TK_KW && kw.kw == KW_interior) {
            m->interior = pz_interior_block(P);
        } else if (pz_parse_transform_item(P, &kw, &x)) {
            if (m->tex)
                pz_texture_transform(m->tex, &x);
        } else {
            pz_unget(P);
            break;
        }
    }
    pz_close(P, &open, "material");
    return m;
}
