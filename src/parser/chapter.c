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
#include "shade/chapter.h"

/* The text of a token, keyword or identifier (phong, on, off are POV-Ray keywords). */
static int tok_is(const pz_tok *t, const char *word)
{
    const char *s;
    int len;
    if (t->type == TK_IDENT) {
        s = t->s;
        len = t->len;
    } else if (t->type == TK_KW) {
        s = pz_kw_name(t->kw);
        len = (int)strlen(s);
    } else {
        return 0;
    }
    return len == (int)strlen(word) && memcmp(s, word, (size_t)len) == 0;
}

static double opt_float(pz *P, double dflt) { return pz_starts_float(P) ? pz_float(P) : dflt; }

static void specular_model(pz *P, lz_finish *f)
{
    static const char *const names[] = { "pov", "phong", "blinn", "romney" };
    pz_tok t = *pz_next(P);
    for (int i = 0; i < (int)(sizeof names / sizeof names[0]); i++)
        if (tok_is(&t, names[i])) {
            f->specular_model = (lz_specular_model)i;
            return;
        }
    pz_fatal_at(P, &t, "expected pov, phong, blinn or romney after 'specular_model'");
}

static const char *const finish_words[] = { "specular_model", "ks", "kn", "blinn_half_angle",
                                           "ks_rule", "ks_fresnel", "fresnel_split",
                                           "conductor" };

int pz_chapter_finish_word(const pz_tok *t)
{
    if (t->type != TK_IDENT)
        return 0;
    for (size_t i = 0; i < sizeof finish_words / sizeof finish_words[0]; i++)
        if (tok_is(t, finish_words[i]))
            return 1;
    return 0;
}

int pz_chapter_finish_item(pz *P, lz_finish *f, const pz_tok *t)
{
    if (t->type != TK_IDENT)
        return 0;
    pz_tok kw = *t;
    if (tok_is(&kw, "specular_model")) {
        pz_next(P);
        specular_model(P, f);
    } else if (tok_is(&kw, "ks")) {
        pz_next(P);
        f->ks = pz_float(P);
    } else if (tok_is(&kw, "kn")) {
        pz_next(P);
        f->kn = pz_float(P);
    } else if (tok_is(&kw, "blinn_half_angle")) {
        pz_next(P);
        pz_tok at = *pz_peek(P);
        double b = pz_float(P);
        if (!(b > 0.0 && b < 90.0))
            pz_fatal_at(P, &at, "blinn_half_angle must lie between 0 and 90 degrees");
        f->kn = lz_chapter_blinn_exponent(b);
        if (f->specular_model == LZ_SPECULAR_POV)
            f->specular_model = LZ_SPECULAR_BLINN;
    } else if (tok_is(&kw, "ks_rule")) {
        pz_next(P);
        f->ks_rule = opt_float(P, 1) != 0.0;
    } else if (tok_is(&kw, "ks_fresnel")) {
        pz_next(P);
        f->ks_fresnel = 1;
        f->ks_fresnel_ior = opt_float(P, 0);
        if (f->specular_model == LZ_SPECULAR_POV)
            f->specular_model = LZ_SPECULAR_BLINN;
    } else if (tok_is(&kw, "fresnel_split")) {
        pz_next(P);
        f->fresnel_split = opt_float(P, 1) != 0.0;
    } else if (tok_is(&kw, "conductor")) {
        pz_next(P);
        pz_tok at = *pz_peek(P);
        lz_vec3 n = pz_vector(P);
        pz_accept(P, ',');
        lz_vec3 k = pz_vector(P);
        if (!(n.x > 0.0 && n.y > 0.0 && n.z > 0.0) || k.x < 0.0 || k.y < 0.0 || k.z < 0.0)
            pz_fatal_at(P, &at, "conductor needs n > 0 and k >= 0 in every channel");
        f->conductor = 1;
        f->cond_n = rgb(n.x, n.y, n.z);
        f->cond_k = rgb(k.x, k.y, k.z);
    } else {
        return 0;
    }
    return 1;
}

static int out01(double v) { return v < 0.0 || v > 1.0; }

void pz_chapter_finish_done(pz *P, lz_finish *f, const pz_tok *at)
{
    lz_chapter_finish_resolve(f);
    if (!(lz_chapter_local(f) || f->ks_rule || f->fresnel_split))
        return; /* a POV-Ray finish: its larger values are its own business */
    lz_rgb a = f->ambient;
    if (out01(a.r) || out01(a.g) || out01(a.b))
        pz_warn_at(P, at, LUZ_SEVERITY_WARNING,
                   "k_a (ambient) outside [0, 1]: the chapter's model expects 0 <= k_a <= 1");
    if (out01(f->diffuse))
        pz_warn_at(P, at, LUZ_SEVERITY_WARNING,
                   "k_d (diffuse %g) outside [0, 1]: the chapter's model expects 0 <= k_d <= 1",
                   f->diffuse);
    if (lz_chapter_local(f) && !f->ks_fresnel && out01(f->ks))
        pz_warn_at(P, at, LUZ_SEVERITY_WARNING,
                   "k_s (ks %g) outside [0, 1]: the chapter's model expects 0 <= k_s <= 1", f->ks);
}

int pz_chapter_light_item(pz *P, lz_light *l, const pz_tok *t)
{
    if (t->type == TK_KW && t->kw == KW_ambient) {
        l->ambient = pz_round_rgb(pz_colour(P));
        return 1;
    }
    if (t->type != TK_IDENT)
        return 0;
    if (tok_is(t, "attenuation")) {
        pz_tok k = *pz_next(P);
        if (tok_is(&k, "none")) {
            l->atten_kind = 0;
        } else if (tok_is(&k, "inverse_square")) {
            l->atten_kind = 1;
        } else if (tok_is(&k, "quadratic")) {
            l->atten_kind = 2;
            l->c1 = pz_float(P);
            pz_accept(P, ',');
            l->c2 = pz_float(P);
            pz_accept(P, ',');
            l->c3 = pz_float(P);
        } else {
            pz_fatal_at(P, &k, "expected none, inverse_square or quadratic after 'attenuation'");
        }
    } else if (tok_is(t, "spot_exponent")) {
        l->chapter_spot = 1;
        l->spot_exponent = pz_float(P);
        if (l->spot_cutoff_deg == 0.0)
            l->spot_cutoff_deg = 90.0;
    } else if (tok_is(t, "spot_cutoff")) {
        pz_tok at = *pz_peek(P);
        double g = pz_float(P);
        if (!(g >= 0.0 && g <= 90.0))
            pz_fatal_at(P, &at, "spot_cutoff must lie between 0 and 90 degrees");
        l->chapter_spot = 1;
        l->spot_cutoff_deg = g;
    } else if (tok_is(t, "distant")) {
        l->distant = 1;
        l->parallel = 1;
        if (l->kind == LZ_LIGHT_POINT)
            l->kind = LZ_LIGHT_PARALLEL;
    } else if (tok_is(t, "area_samples")) {
        pz_tok at = *pz_peek(P);
        double n = pz_float(P);
        if (!(n >= 1.0 && n <= 65536.0))
            pz_fatal_at(P, &at, "area_samples must lie between 1 and 65536");
        l->area_samples = (int)n;
    } else if (tok_is(t, "area_seed")) {
        l->area_seed = (uint32_t)(int64_t)pz_float(P);
    } else {
        return 0;
    }
    return 1;
}

void pz_chapter_light_done(pz *P, lz_light *l, const pz_tok *at)
{
    if (l->chapter_spot && l->kind == LZ_LIGHT_SPOT) {
        pz_warn_at(P, at, LUZ_SEVERITY_WARNING,
                   "spot_exponent/spot_cutoff replace 'spotlight' (its radius, falloff and "
                   "tightness are ignored)");
        l->kind = l->parallel ? LZ_LIGHT_PARALLEL : LZ_LIGHT_POINT;
    }
    if (l->distant) {
        if (l->atten_kind != 0 || l->fade_power > 0.0 || l->area)
            pz_warn_at(P, at, LUZ_SEVERITY_WARNING,
                       "a distant light has constant luminance: attenuation, fade and "
                       "area_light are ignored");
        l->atten_kind = 0;
        l->fade_power = 0.0;
        l->area = 0;
        l->kind = LZ_LIGHT_PARALLEL;
    }
    if (l->area_samples > 0 && !l->area)
        pz_warn_at(P, at, LUZ_SEVERITY_WARNING, "area_samples without area_light has no effect");
}

int pz_chapter_mesh_item(pz *P, pz_obj *ob)
{
    static const char *const modes[] = { "pov", "flat", "gouraud", "phong" };
    pz_tok t = *pz_peek(P);
    if (t.type != TK_IDENT || ob->kind != PO_SHAPE || ob->o.shape != LZ_SHAPE_MESH ||
        !ob->o.u.mesh.mesh)
        return 0;
    lz_mesh *m = ob->o.u.mesh.mesh;
    if (tok_is(&t, "tonalization")) {
        pz_next(P);
        pz_tok k = *pz_next(P);
        for (int i = 0; i < 4; i++)
            if (tok_is(&k, modes[i])) {
                m->tonal = i;
                return 1;
            }
        pz_fatal_at(P, &k, "expected pov, flat, gouraud or phong after 'tonalization'");
    }
    if (tok_is(&t, "crease_angle")) {
        pz_next(P);
        pz_tok at = *pz_peek(P);
        double a = pz_float(P);
        if (!(a >= 0.0 && a <= 180.0))
            pz_fatal_at(P, &at, "crease_angle must lie between 0 and 180 degrees");
        m->crease_deg = a > 0.0 ? a : 1e-9; /* 0 stays distinct from "not given" */
        return 1;
    }
    return 0;
}

void pz_chapter_mesh_done(pz *P, pz_obj *ob, const pz_tok *kw)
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
        pz_fatal_at(P, kw, "out of memory for the mesh's vertex normals");
}

int pz_chapter_torus_params(pz *P, pz_obj *ob)
{
    lz_object *o = &ob->o;
    o->shape = LZ_SHAPE_TORUS;
    pz_tok at = *pz_peek(P);
    o->u.torus.major = pz_float(P);
    pz_accept(P, ',');
    o->u.torus.minor = pz_float(P);
    if (!(o->u.torus.minor > 0.0) || !(o->u.torus.major >= 0.0))
        pz_fatal_at(P, &at, "torus radii must be positive (major >= 0, minor > 0)");
    if (pz_accept_kw(P, KW_sturm))
        o->u.torus.sturm = 1;
    /* POV-Ray keeps the torus in its own space: an identity transform is still one. */
    return 1;
}
