/* SPDX-License-Identifier: MIT */
/*
 * shadow.c - shadow rays through filter/transmit objects
 * (povray-semantics.md section 6; POV-Ray's TracePointLightShadowRay,
 * ComputeShadowColour and ComputeShadowTexture).
 *
 * The ray runs from the shaded point toward the light.  Each surface it
 * crosses between 1e-3 and dist - 1e-3 either blocks it (opaque object) or
 * multiplies the light by C*f + t at the hit, and the ray continues from that
 * hit, straight.  A closed transparent object is therefore crossed twice.
 * Interior fade applies to segments inside an object when fade_power > 0.
 * POV-Ray's shadow cache (section 6.3) is deliberately not imitated: its
 * result depends on the order pixels are rendered in.
 */
#include "light/light.h"

#include <math.h>
#include <stdlib.h>

#include "scene/accel.h"
#include "shade/shade.h"

/* Upper bound on the surfaces one shadow ray crosses, so a degenerate scene (a ray
 * re-hitting the same coplanar faces) cannot loop forever. */
#define SHADOW_MAX_CROSSINGS 4096

int lz_shadow_ctx_init(lz_shadow_ctx *ctx, const lz_scene *s)
{
    ctx->scene = s;
    ctx->any_transparent = 0;
    for (size_t i = 0; i < s->nobjects; i++) {
        const lz_object *o = s->objects[i];
        if (!(o->flags & LZ_OBJ_OPAQUE) && !(o->flags & LZ_OBJ_NO_SHADOW))
            ctx->any_transparent = 1;
    }
    int cap = 0;
    for (size_t i = 0; i < s->nlights; i++) {
        const lz_light *l = &s->lights[i];
        if (l->area && l->n1 > 0 && l->n2 > 0 && l->n1 * l->n2 > cap)
            cap = l->n1 * l->n2;
    }
    ctx->grid = NULL;
    ctx->grid_done = NULL;
    ctx->grid_cap = 0;
    if (cap > 1) {
        ctx->grid = malloc((size_t)cap * sizeof *ctx->grid);
        ctx->grid_done = malloc((size_t)cap);
        if (!ctx->grid || !ctx->grid_done) {
            lz_shadow_ctx_free(ctx);
            return 0;
        }
        ctx->grid_cap = cap;
    }
    return 1;
}

void lz_shadow_ctx_free(lz_shadow_ctx *ctx)
{
    free(ctx->grid);
    free(ctx->grid_done);
    ctx->grid = NULL;
    ctx->grid_done = NULL;
    ctx->grid_cap = 0;
}

/* Interior fade on a segment of length d inside an object (section 4.2, shadow form). */
static lz_rgb shadow_fade(const lz_interior *in, double d)
{
    if (!(in->fade_power > 0.0) || !(fabs(in->fade_distance) > 1e-10))
        return rgb(1, 1, 1);
    lz_rgb fc = in->fade_colour;
    if (in->fade_power >= 1000.0) {
        double k = d / in->fade_distance;
        return rgb(exp(-(1.0 - fc.r) * k), exp(-(1.0 - fc.g) * k), exp(-(1.0 - fc.b) * k));
    }
    double k = 1.0 + pow(d / in->fade_distance, in->fade_power);
    return rgb(fc.r + (1.0 - fc.r) / k, fc.g + (1.0 - fc.g) / k, fc.b + (1.0 - fc.b) / k);
}

lz_rgb lz_shadow_ray(lz_shadow_ctx *ctx, lz_vec3 P, lz_vec3 L, double dist, const lz_ilist *eye,
                     lz_rgb lc)
{
    const lz_scene *s = ctx->scene;
    lz_ray r;
    r.o = P;
    r.d = L;
    if (!ctx->any_transparent) {
        /* Only opaque casters: the first hit in range blocks, which is the same as asking
         * whether any hit lies in (1e-3, dist - 1e-3). */
        if (dist - LZ_SHADOW_TOLERANCE > LZ_SHADOW_TOLERANCE &&
            lz_scene_occluded(s, &r, LZ_SHADOW_TOLERANCE, dist - LZ_SHADOW_TOLERANCE,
                              LZ_OBJ_NO_SHADOW, 0))
            return rgb(0, 0, 0);
        return lc;
    }
    lz_ilist il;
    lz_ilist_copy(&il, eye);
    double remaining = dist;
    for (int n = 0; n < SHADOW_MAX_CROSSINGS; n++) {
        lz_hit h;
        if (!lz_scene_closest(s, &r, LZ_SHADOW_TOLERANCE, remaining, LZ_OBJ_NO_SHADOW, &h))
            break;
        if (!(h.t < remaining - LZ_SHADOW_TOLERANCE))
            break;
        const lz_object *o = h.obj;
        if (o->flags & LZ_OBJ_OPAQUE)
            return rgb(0, 0, 0);
        lz_vec3 hp = v3_madd(r.o, r.d, h.t);
        lz_colour c = lz_pigment_eval(&o->texture->pigment, hp);
        lc = rgb_mul(lc, lz_colour_transm(&c));
        if (lz_ilist_find(&il, o->interior) >= 0)
            lc = rgb_mul(lc, shadow_fade(o->interior, h.t));
        /* Entering adds the interior, leaving removes it (ComputeShadowMedia). */
        if (il.n == 0 || !lz_ilist_remove(&il, o->interior))
            lz_ilist_append(&il, o->interior);
        if (lc.r == 0.0 && lc.g == 0.0 && lc.b == 0.0)
            break;
        remaining -= h.t;
        r.o = hp;
    }
    return lc;
}
