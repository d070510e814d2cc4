/* SPDX-License-Identifier: MIT */
/*
 * raytree.c - the binary ray tree of POV-Ray 3.7 (povray-semantics.md
 * sections 2-4 and 7; POV-Ray's TraceRay, ComputeLightedTexture,
 * ComputeReflection, ComputeRefraction).
 *
 * trace_ray() tests the bailouts, finds the hit and calls shade_hit(), which
 * computes the local colour and spawns at most two children: the transmitted
 * one (refracted, straight-through for ior 1, or the total-internal-
 * reflection ray in its place) and the reflected one.  Colours and geometry
 * are in double; nothing here allocates (the interior list is a fixed array
 * on the stack), and the --explain hooks cost one NULL test when off.
 */
#include "trace/raytree.h"

#include <math.h>

#include "geom/geom.h"
#include "scene/accel.h"
#include "shade/shade.h"
#include "shade/chapter.h" /* luz-only chapter hooks (issue 5) */
#include "geom/chapter.h"
#include "trace/chapter.h"
#include "trace/explain.h"

int lz_tracer_init(lz_tracer *t, const lz_scene *s)
{
    t->scene = s;
    t->max_level = s->globals.max_trace_level;
    t->adc_bailout = s->globals.adc_bailout;
    t->ex = NULL;
    t->depth = 0;
    /* The chapter's k_a * sum of I_a,i rides on POV-Ray's ambient term; every light's
     * ambient is 0 in POV-Ray scenes. */
    t->ambient = s->globals.ambient_light;
    for (size_t i = 0; i < s->nlights; i++)
        t->ambient = rgb_add(t->ambient, s->lights[i].ambient);
    return lz_shadow_ctx_init(&t->shadow, s);
}

void lz_tracer_free(lz_tracer *t) { lz_shadow_ctx_free(&t->shadow); }

/* The rgb seen where a ray hits nothing: transmit premultiplied, filter ignored (section 7). */
static lz_rgb background(const lz_scene *s)
{
    const lz_colour *b = &s->globals.background;
    return rgb_scale(rgb(b->r, b->g, b->b), 1.0 - b->t);
}

/* Relative ior for Fresnel, with POV-Ray 3.7's ComputeRelativeIOR bug (section 4.4). */
static double relative_ior(const lz_ilist *il, const lz_interior *in)
{
    if (il->n == 0)
        return in->ior;
    if (lz_ilist_find(il, in) >= 0) {
        if (il->n == 1)
            return 1.0 / in->ior;
        return il->v[il->n - 1]->ior / in->ior;
    }
    return in->ior / il->v[il->n - 1]->ior;
}

/* Interior fade on the transmitted colour for a ray leaving after d (section 4.2). */
static lz_rgb interior_fade(const lz_interior *in, double d)
{
    if (!(fabs(in->fade_distance) > LZ_EPSILON))
        return rgb(1, 1, 1);
    lz_rgb fc = in->fade_colour;
    if (in->fade_power >= 1000.0) {
        double k = d / in->fade_distance;
        return rgb(exp(-(1.0 - fc.r) * k), exp(-(1.0 - fc.g) * k), exp(-(1.0 - fc.b) * k));
    }
    double a = 1.0 + pow(d / in->fade_distance, in->fade_power);
    return rgb(fc.r + (1.0 - fc.r) / a, fc.g + (1.0 - fc.g) / a, fc.b + (1.0 - fc.b) / a);
}

static int rgb_is_zero(lz_rgb c) { return c.r == 0.0 && c.g == 0.0 && c.b == 0.0; }
static int rgb_below(lz_rgb c, double e) { return fabs(c.r) < e && fabs(c.g) < e && fabs(c.b) < e; }

static lz_rgb rgb_ratio(lz_rgb a, lz_rgb b)
{
    return rgb(b.r != 0.0 ? a.r / b.r : 0.0, b.g != 0.0 ? a.g / b.g : 0.0,
               b.b != 0.0 ? a.b / b.b : 0.0);
}

/*
 * The mirror ray at a hit (section 2.2): D - 2(D.N)N, normalised, from the
 * hit point exactly, inside the same interiors as the incoming ray.
 */
static lz_rgb trace_reflection(lz_tracer *t, const lz_ray *r, const lz_ilist *il, lz_vec3 P,
                               lz_vec3 N, int level, double weight, lz_ray_kind kind)
{
    lz_ray nr;
    nr.o = P;
    nr.d = v3_norm(v3_madd(r->d, N, -2.0 * v3_dot(r->d, N)));
    return lz_trace_ray(t, &nr, il, level, weight, kind, LZ_RAYF_REFLECTION);
}

/*
 * The transmitted child (sections 4.1, 4.3): updates the interior list,
 * continues straight for a relative ior of 1, refracts by Snell's law, or
 * reflects totally.  Returns 1 for total internal reflection.
 */
static int trace_transmission(lz_tracer *t, const lz_ray *r, const lz_ilist *il,
                              const lz_interior *in, lz_vec3 P, lz_vec3 N, int level,
                              double weight, unsigned flags, lz_rgb *out, double *eta_out)
{
    lz_ilist nl;
    lz_ilist_copy(&nl, il);
    double eta;
    if (nl.n == 0) {
        lz_ilist_append(&nl, in); /* entering from the atmosphere */
        eta = 1.0 / in->ior;
    } else if (nl.v[nl.n - 1] == in) {
        lz_ilist_remove(&nl, in); /* leaving the innermost object */
        eta = nl.n == 0 ? in->ior : in->ior / nl.v[nl.n - 1]->ior;
    } else if (lz_ilist_remove(&nl, in)) {
        eta = 1.0; /* leaving an overlap */
    } else {
        eta = nl.v[nl.n - 1]->ior / in->ior; /* entering a nested object */
        lz_ilist_append(&nl, in);
    }
    *eta_out = eta;
    unsigned cflags = flags & LZ_RAYF_IMAGE;
    lz_ray nr;
    nr.o = P;
    if (fabs(eta - 1.0) < LZ_EPSILON) {
        nr.d = r->d;
        *out = lz_trace_ray(t, &nr, &nl, level, weight, LZ_RAY_STRAIGHT, cflags);
        return 0;
    }
    double n = v3_dot(r->d, N);
    lz_vec3 ln = N;
    if (n <= 0.0)
        n = -n;
    else
        ln = v3_neg(N);
    double k = 1.0 + eta * eta * (n * n - 1.0);
    if (k < 0.0) {
        /* Total internal reflection: the mirror ray with the refraction weight, inside the
         * incoming ray's interiors. */
        *out = trace_reflection(t, r, il, P, N, level, weight, LZ_RAY_TIR);
        return 1;
    }
    double c = eta * n - sqrt(k);
    nr.d = v3_add(v3_scale(r->d, eta), v3_scale(ln, c));
    *out = lz_trace_ray(t, &nr, &nl, level, weight, LZ_RAY_REFRACTED, cflags);
    return 0;
}

/* Local colour and children of a hit; level is the level the children are tested at. */
static lz_rgb shade_hit(lz_tracer *t, const lz_ray *r, const lz_ilist *il, const lz_hit *h,
                        int level, double weight, unsigned flags, int node)
{
    const lz_scene *s = t->scene;
    const lz_object *o = h->obj;
    const lz_texture *tex = o->texture;
    const lz_finish *f = &tex->finish;
    lz_explain *ex = t->ex;

    lz_vec3 P = v3_madd(r->o, r->d, h->t);
    lz_vec3 ng, N;
    lz_geom_normal(h, r, &ng, &N);
    /* Section 2.0: negate for inverse, then face the viewer. */
    if (o->flags & LZ_OBJ_INVERSE)
        N = v3_neg(N);
    if (v3_dot(N, r->d) > 0.0)
        N = v3_neg(N);

    lz_colour pc = lz_pigment_eval(&tex->pigment, P);
    lz_rgb C = lz_colour_rgb(&pc);
    double att = lz_colour_opacity(&pc);
    double lv = s->globals.language_version;
    if (lv > 0.0 && lv < 3.7 - 1e-9)
        att = 1.0 - (pc.f * rgb_max3(C) + pc.t); /* legacy scenes (section 2.1) */

    /* t->ambient includes the chapter's per-light ambient I_a,i (issue 5). */
    lz_rgb res = lz_shade_ambient(f, C, att, t->ambient);
    if (ex) {
        lz_ex_node *e = &ex->nodes[node];
        e->hit = 1;
        e->obj = o;
        e->t = h->t;
        e->point = P;
        e->normal = N;
        e->pigment = pc;
        e->ambient = res;
        e->first_light = ex->nl;
    }

    /* Reflectivity first: conserve_energy needs it for the transmission (section 2.2). */
    double cosi = -v3_dot(r->d, N);
    double rw = weight;
    lz_rgb refl;
    lz_shade_reflectivity(f, cosi, f->refl_fresnel ? relative_ior(il, o->interior) : 1.0, C,
                          &refl, &rw);
    double ft = 1.0; /* luz-only chapter hook (issue 5): exact Fresnel split of the children */
    if (f->fresnel_split)
        lz_chapter_fresnel_split(f, cosi, il, o->interior, weight, &refl, &rw, &ft);

    /* Lights (section 2.1). */
    int lit = f->diffuse != 0.0 || f->diffuse_back != 0.0 || f->specular != 0.0 ||
              f->phong != 0.0 || (f->specular_model != LZ_SPECULAR_POV && f->ks != 0.0);
    if (lz_chapter_tonal(o)) { /* luz-only chapter hook (issue 5): flat / gouraud meshes */
        res = lz_chapter_tonal_local(t, r, il, h, P);
        lit = 0;
    }
    for (size_t i = 0; lit && i < s->nlights; i++) {
        const lz_light *l = &s->lights[i];
        lz_ex_light *el = ex ? lz_ex_light_new(ex, node) : NULL;
        if (el)
            el->light = (int)i;
        lz_vec3 L;
        double dist;
        lz_light_ray(l, P, v3(0, 0, 0), &L, &dist);
        lz_rgb lc = rgb_scale(l->colour, lz_light_attenuation(l, L, dist));
        double ndotl = v3_dot(N, L);
        if (el) {
            el->ndotl = ndotl;
            el->lc = lc;
        }
        if (rgb_below(lc, LZ_EPSILON)) {
            if (el)
                el->status = LZ_EXL_NO_LIGHT;
            continue;
        }
        int back = 0;
        if (!(o->flags & LZ_OBJ_DOUBLE_ILLUMINATE) && ndotl < LZ_EPSILON) {
            if (f->diffuse_back == 0.0) {
                if (el)
                    el->status = LZ_EXL_BEHIND;
                continue;
            }
            back = 1;
        }
        lz_rgb lc0 = lc;
        if (!l->shadowless)
            lc = lz_light_shadow(&t->shadow, l, (int)i, P, L, dist, il, lc);
        if (el) {
            el->shadow = rgb_ratio(lc, lc0);
            el->status = LZ_EXL_SHADOWED;
        }
        if (fabs(lc.r) > LZ_EPSILON || fabs(lc.g) > LZ_EPSILON || fabs(lc.b) > LZ_EPSILON) {
            lz_rgb d, hl;
            if (f->ks_fresnel) /* luz-only chapter hook (issue 5): k_s from Fresnel */
                lz_chapter_shade_light(f, C, att, r->d, N, L, dist, o->interior->ior, lc,
                                       l->shadowless, back, &d, &hl);
            else
                lz_shade_light(f, C, att, r->d, N, L, dist, lc, l->shadowless, back, &d, &hl);
            res = rgb_add(res, rgb_add(d, hl));
            if (el) {
                el = &ex->lights[ex->nl - 1];
                el->status = LZ_EXL_LIT;
                el->diffuse = d;
                el->highlight = hl;
            }
        }
    }
    if (ex)
        ex->nodes[node].nlights = ex->nl - ex->nodes[node].first_light;

    /* Transmission (sections 2.3, 3, 4). */
    lz_rgb fil = lz_colour_transm(&pc);
    if (f->conserve_energy)
        fil = rgb_mul(fil, lz_shade_conserve(refl));
    if (f->fresnel_split) /* luz-only chapter hook: F_t = 1 - F_r */
        fil = rgb_scale(fil, ft);
    double trans = fabs(rgb_grey(fil));
    if (trans > 1.0)
        trans = 1.0;
    int tir = 0;
    if (trans > t->adc_bailout) {
        double w1 = fabs(fil.r);
        if (fabs(fil.g) > w1)
            w1 = fabs(fil.g);
        if (fabs(fil.b) > w1)
            w1 = fabs(fil.b);
        lz_rgb T;
        double eta = 1.0;
        tir = trace_transmission(t, r, il, o->interior, P, N, level, weight * w1, flags, &T,
                                 &eta);
        lz_rgb fade = rgb(1, 1, 1);
        if (lz_ilist_find(il, o->interior) >= 0)
            fade = interior_fade(o->interior, h->t);
        res = rgb_add(res, tir ? rgb_mul(fade, T) : rgb_mul(rgb_mul(fade, T), fil));
        if (ex) {
            lz_ex_node *e = &ex->nodes[node];
            e->has_transmission = 1;
            e->fil = fil;
            e->trans = trans;
            e->refr_weight = weight * w1;
            e->eta = eta;
            e->fade = fade;
        }
    }

    /* Reflection, added unfiltered; skipped when total internal reflection took its place. */
    if (!tir && !rgb_is_zero(refl)) {
        lz_rgb R = trace_reflection(t, r, il, P, N, level, rw, LZ_RAY_REFLECTED);
        double x = f->refl_inv_exponent;
        if (x != 1.0)
            R = rgb(pow(R.r, x), pow(R.g, x), pow(R.b, x));
        res = rgb_add(res, rgb_mul(refl, R));
        if (ex) {
            lz_ex_node *e = &ex->nodes[node];
            e->has_reflection = 1;
            e->refl = refl;
            e->refl_weight = rw;
        }
    }
    return res;
}

lz_rgb lz_trace_ray(lz_tracer *t, const lz_ray *r, const lz_ilist *il, int level, double weight,
                    lz_ray_kind kind, unsigned flags)
{
    lz_explain *ex = t->ex;
    int node = -1, parent = -1;
    if (ex) {
        parent = ex->cur;
        node = lz_ex_node_new(ex, kind, level, weight, r);
        if (node < 0)
            ex = NULL; /* out of memory: trace on without recording this subtree */
    }
    lz_rgb col;
    if (level >= t->max_level || weight < t->adc_bailout || t->depth >= LZ_MAX_RAY_NESTING) {
        if (ex)
            ex->nodes[node].cut = level >= t->max_level ? LZ_EXC_MAX_LEVEL : LZ_EXC_BAILOUT;
        return rgb(0, 0, 0);
    }
    /* A straight ior-1 continuation does not use up a level (section 4.1). */
    int child_level = kind == LZ_RAY_STRAIGHT ? level : level + 1;
    unsigned skip = ((flags & LZ_RAYF_IMAGE) ? LZ_OBJ_NO_IMAGE : 0u) |
                    ((flags & LZ_RAYF_REFLECTION) ? LZ_OBJ_NO_REFLECTION : 0u);
    lz_hit h;
    if (!lz_scene_closest(t->scene, r, LZ_MIN_ISECT_DEPTH, HUGE_VAL, skip, &h)) {
        col = background(t->scene);
    } else {
        lz_explain *saved = t->ex;
        if (ex)
            ex->cur = node;
        else
            t->ex = NULL;
        t->depth++;
        col = shade_hit(t, r, il, &h, child_level, weight, flags, node);
        t->depth--;
        t->ex = saved;
        if (ex)
            ex->cur = parent;
    }
    if (ex)
        ex->nodes[node].colour = col;
    return col;
}
