/* SPDX-License-Identifier: MIT */
/*
 * aov.c - the extra layers of an image ("arbitrary output variables"),
 * computed from the primary ray of each pixel centre:
 *   depth        distance along the primary ray to the first hit (+inf on a miss),
 *   normal       world-space unit shading normal facing the viewer (0 on a miss),
 *   albedo       the pigment colour (rgb) at the first hit (0 on a miss),
 *   illuminance  the chapter's i = sum over lights of I_i * f_at,i * cos(theta_i)
 *                at the first hit, shadows included (per channel, 0 on a miss),
 *   object       the object id + 1 (0 on a miss).
 * The pass uses the same camera mapping, normals, attenuation and shadow
 * rays as the tracer (lz_camera_ray, lz_geom_normal, lz_light_*), so the
 * layers describe exactly what the beauty image shows at the pixel centres.
 */
#include "trace/aov.h"

#include <math.h>

#include "geom/geom.h"
#include "light/light.h"
#include "scene/accel.h"
#include "shade/shade.h"
#include "trace/raytree.h"
#include "trace/trace.h"

int lz_aov_channels(lz_aov kind) { return kind == LZ_AOV_DEPTH || kind == LZ_AOV_OBJECT ? 1 : 3; }

const char *lz_aov_name(lz_aov kind)
{
    switch (kind) {
    case LZ_AOV_DEPTH: return "depth";
    case LZ_AOV_NORMAL: return "normal";
    case LZ_AOV_ALBEDO: return "albedo";
    case LZ_AOV_ILLUMINANCE: return "illuminance";
    case LZ_AOV_OBJECT: return "object";
    case LZ_AOV_COUNT: break;
    }
    return "?";
}

/* The chapter's illuminance at P with normal N (facing the viewer) for a ray in il. */
static lz_rgb illuminance(lz_shadow_ctx *sh, const lz_scene *s, lz_vec3 P, lz_vec3 N,
                          const lz_ilist *il)
{
    lz_rgb sum = rgb(0, 0, 0);
    for (size_t i = 0; i < s->nlights; i++) {
        const lz_light *l = &s->lights[i];
        lz_vec3 L;
        double dist;
        lz_light_ray(l, P, v3(0, 0, 0), &L, &dist);
        double cosang = v3_dot(N, L);
        if (cosang < LZ_EPSILON)
            continue;
        lz_rgb lc = rgb_scale(l->colour, lz_light_attenuation(l, L, dist));
        if (!l->shadowless)
            lc = lz_light_shadow(sh, l, (int)i, P, L, dist, il, lc);
        sum = rgb_add(sum, rgb_scale(lc, cosang));
    }
    return sum;
}

luz_status lz_render_aovs(const lz_scene *s, int w, int h, unsigned mask, float *const out[])
{
    lz_shadow_ctx sh;
    if ((mask & (1u << LZ_AOV_ILLUMINANCE)) && !lz_shadow_ctx_init(&sh, s))
        return LUZ_ERR_NOMEM;
    lz_ilist cam;
    lz_camera_interiors(s, s->camera.location, &cam);
    for (int y = 0; y < h; y++) {
        for (int x = 0; x < w; x++) {
            size_t px = (size_t)y * (size_t)w + (size_t)x;
            lz_ray r = lz_camera_ray(&s->camera, w, h, x, y);
            lz_hit hit;
            int found = lz_scene_closest(s, &r, LZ_MIN_ISECT_DEPTH, HUGE_VAL, LZ_OBJ_NO_IMAGE,
                                         &hit);
            lz_vec3 N = v3(0, 0, 0), P = v3(0, 0, 0);
            lz_rgb albedo = rgb(0, 0, 0), illum = rgb(0, 0, 0);
            if (found) {
                lz_vec3 ng;
                lz_geom_normal(&hit, &r, &ng, &N);
                if (hit.obj->flags & LZ_OBJ_INVERSE)
                    N = v3_neg(N);
                if (v3_dot(N, r.d) > 0.0)
                    N = v3_neg(N); /* facing the viewer, as the tracer shades (section 2.0) */
                P = v3_madd(r.o, r.d, hit.t);
                if (mask & (1u << LZ_AOV_ALBEDO)) {
                    lz_colour c = lz_pigment_eval(&hit.obj->texture->pigment, P);
                    albedo = rgb(c.r, c.g, c.b);
                }
                if (mask & (1u << LZ_AOV_ILLUMINANCE))
                    illum = illuminance(&sh, s, P, N, &cam);
            }
            if (out[LZ_AOV_DEPTH])
                out[LZ_AOV_DEPTH][px] = found ? (float)hit.t : INFINITY;
            if (out[LZ_AOV_OBJECT])
                out[LZ_AOV_OBJECT][px] = found ? (float)(hit.obj->id + 1) : 0.0f;
            if (out[LZ_AOV_NORMAL]) {
                out[LZ_AOV_NORMAL][3 * px] = (float)N.x;
                out[LZ_AOV_NORMAL][3 * px + 1] = (float)N.y;
                out[LZ_AOV_NORMAL][3 * px + 2] = (float)N.z;
            }
            if (out[LZ_AOV_ALBEDO]) {
                out[LZ_AOV_ALBEDO][3 * px] = (float)albedo.r;
                out[LZ_AOV_ALBEDO][3 * px + 1] = (float)albedo.g;
                out[LZ_AOV_ALBEDO][3 * px + 2] = (float)albedo.b;
            }
            if (out[LZ_AOV_ILLUMINANCE]) {
                out[LZ_AOV_ILLUMINANCE][3 * px] = (float)illum.r;
                out[LZ_AOV_ILLUMINANCE][3 * px + 1] = (float)illum.g;
                out[LZ_AOV_ILLUMINANCE][3 * px + 2] = (float)illum.b;
            }
        }
    }
    if (mask & (1u << LZ_AOV_ILLUMINANCE))
        lz_shadow_ctx_free(&sh);
    return LUZ_OK;
}
