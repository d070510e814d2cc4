/* SPDX-License-Identifier: MIT */
/*
 * items.c - the scene-level statements: camera (section 1), light_source
 * (section 5), background and global_settings (section 7).
 */
#include "parser/pstate.h"
#include "parser/chapter.h" /* luz-only chapter hooks (issue 5) */

#include <math.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- camera (section 1) ---- */

typedef struct cam_items {
    int has_right, has_dir, has_angle, has_up, has_sky, has_loc, has_look;
    lz_vec3 right, dir, up, sky, loc, look;
    double angle;
    lz_pov_tok angle_at, look_at_tok;
    lz_xform xf;
    int has_xf;
} cam_items;

/* look_at: rebuild the frame keeping the lengths and the handedness (section 1). */
static void camera_look_at(lz_pov *P, lz_pov_camera *c, lz_vec3 target, const lz_pov_tok *at)
{
    double dl = v3_len(c->direction), ul = v3_len(c->up), rl = v3_len(c->right);
    double h = v3_dot(v3_cross(c->up, c->direction), c->right);
    lz_vec3 d = v3_sub(target, c->location);
    if (v3_len(d) == 0)
        lz_pov_fatal_at(P, at, "look_at is the camera location");
    d = v3_norm(d);
    lz_vec3 r = v3_cross(c->sky, d);
    if (v3_len(r) < 1e-10) /* sky along the view: keep the old right */
        r = v3_norm(c->right);
    else
        r = v3_norm(r);
    lz_vec3 u = v3_cross(d, r);
    c->direction = v3_scale(d, dl);
    c->right = v3_scale(r, h < 0 ? -rl : rl);
    c->up = v3_scale(u, ul);
}

static void camera_apply(lz_pov *P, lz_pov_camera *c, const cam_items *it)
{
    if (it->has_right)
        c->right = it->right;
    if (it->has_dir)
        c->direction = it->dir;
    if (it->has_angle) {
        if (!(it->angle > 0 && it->angle < 180))
            lz_pov_fatal_at(P, &it->angle_at, "camera angle must be between 0 and 180 degrees");
        double dl = v3_len(c->direction);
        if (dl == 0)
            lz_pov_fatal_at(P, &it->angle_at, "camera direction is a zero vector");
        double len = v3_len(c->right) / (2.0 * tan(it->angle * M_PI / 360.0));
        c->direction = v3_scale(c->direction, len / dl);
    }
    if (it->has_up)
        c->up = it->up;
    if (it->has_sky)
        c->sky = it->sky;
    if (it->has_loc)
        c->location = it->loc;
    if (it->has_look)
        camera_look_at(P, c, it->look, &it->look_at_tok);
    if (it->has_xf) {
        c->location = lz_xform_point(&it->xf, c->location);
        c->direction = lz_xform_dir(&it->xf, c->direction);
        c->right = lz_xform_dir(&it->xf, c->right);
        c->up = lz_xform_dir(&it->xf, c->up);
    }
}

static int camera_item(lz_pov *P, cam_items *it, const lz_pov_tok *kw)
{
    lz_xform x;
    if (lz_pov_parse_transform_item(P, kw, &x)) {
        it->xf = lz_xform_then(&it->xf, &x);
        it->has_xf = 1;
        return 1;
    }
    if (kw->type != TK_KW)
        return 0;
    switch (kw->kw) {
    case KW_perspective: return 1;
    case KW_location: it->loc = lz_pov_vector(P); it->has_loc = 1; return 1;
    case KW_look_at: it->look_at_tok = *kw; it->look = lz_pov_vector(P); it->has_look = 1; return 1;
    case KW_right: it->right = lz_pov_vector(P); it->has_right = 1; return 1;
    case KW_up: it->up = lz_pov_vector(P); it->has_up = 1; return 1;
    case KW_direction: it->dir = lz_pov_vector(P); it->has_dir = 1; return 1;
    case KW_sky: it->sky = lz_pov_vector(P); it->has_sky = 1; return 1;
    case KW_angle:
        it->angle_at = *kw;
        it->angle = lz_pov_float(P);
        it->has_angle = 1;
        return 1;
    case KW_cylinder:
    case KW_UNSUPPORTED:
        lz_pov_fatal_at(P, kw, "'%.*s' is not supported by luz (only the perspective camera is)",
                    kw->len, kw->s);
    default: return 0;
    }
}

lz_pov_camera *lz_pov_parse_camera(lz_pov *P, const lz_pov_camera *base)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'camera'");
    lz_pov_camera *c = lz_pov_alloc_obj(P, sizeof *c);
    if (base) {
        *c = *base;
    } else {
        lz_camera d;
        lz_camera_default(&d);
        c->location = d.location;
        c->direction = d.direction;
        c->right = d.right;
        c->up = d.up;
        c->sky = v3(0, 1, 0);
    }
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == TK_IDENT) {
        lz_pov_tok id = *lz_pov_next(P);
        lz_pov_sym *s = lz_pov_lookup(P, id.s, id.len);
        if (!s)
            lz_pov_fatal_at(P, &id, "unknown identifier '%.*s'", id.len, id.s);
        if (s->val.type != PV_CAMERA)
            lz_pov_fatal_at(P, &id, "wrong type: '%.*s' is not a camera", id.len, id.s);
        *c = *(lz_pov_camera *)s->val.ptr;
    }
    cam_items it;
    memset(&it, 0, sizeof it);
    it.xf = lz_xform_identity();
    for (;;) {
        lz_pov_tok kw = *lz_pov_next(P);
        if (!camera_item(P, &it, &kw)) {
            lz_pov_unget(P);
            break;
        }
    }
    lz_pov_close(P, &open, "camera");
    camera_apply(P, c, &it);
    return c;
}

void lz_pov_camera_store(lz_pov *P, const lz_pov_camera *c)
{
    P->scene->camera.location = c->location;
    P->scene->camera.direction = c->direction;
    P->scene->camera.right = c->right;
    P->scene->camera.up = c->up;
}

/* ---- light_source (section 5) ---- */

static int light_item(lz_pov *P, lz_light *l, const lz_pov_tok *kw)
{
    switch (kw->kw) {
    case KW_spotlight: l->kind = LZ_LIGHT_SPOT; return 1;
    case KW_parallel:
        l->parallel = 1;
        if (l->kind == LZ_LIGHT_POINT)
            l->kind = LZ_LIGHT_PARALLEL;
        return 1;
    case KW_point_at: l->point_at = lz_pov_vector(P); return 1;
    case KW_radius: l->radius_deg = lz_pov_float(P); return 1;
    case KW_falloff: l->falloff_deg = lz_pov_float(P); return 1;
    case KW_tightness: l->tightness = lz_pov_float(P); return 1;
    case KW_fade_distance: l->fade_distance = lz_pov_float(P); return 1;
    case KW_fade_power: l->fade_power = lz_pov_float(P); return 1;
    case KW_shadowless: l->shadowless = 1; return 1;
    case KW_area_light: {
        l->area = 1;
        l->axis1 = lz_pov_vector(P);
        lz_pov_accept(P, ',');
        l->axis2 = lz_pov_vector(P);
        lz_pov_accept(P, ',');
        lz_pov_tok at = *lz_pov_peek(P);
        double n1 = lz_pov_float(P);
        lz_pov_accept(P, ',');
        double n2 = lz_pov_float(P);
        if (!(n1 >= 1 && n2 >= 1 && n1 <= 1e4 && n2 <= 1e4))
            lz_pov_fatal_at(P, &at, "area_light sizes must be at least 1");
        l->n1 = (int)n1;
        l->n2 = (int)n2;
        return 1;
    }
    case KW_adaptive: l->adaptive = (int)lz_pov_float(P); return 1;
    case KW_jitter: l->jitter = lz_pov_starts_float(P) ? lz_pov_float(P) != 0 : 1; return 1;
    case KW_circular: l->circular = lz_pov_starts_float(P) ? lz_pov_float(P) != 0 : 1; return 1;
    case KW_orient: l->orient = lz_pov_starts_float(P) ? lz_pov_float(P) != 0 : 1; return 1;
    case KW_color: case KW_colour: case KW_rgb: case KW_rgbf: case KW_rgbt: case KW_rgbft:
    case KW_red: case KW_green: case KW_blue:
        lz_pov_unget(P);
        l->colour = lz_pov_round_rgb(lz_pov_colour(P));
        return 1;
    default: return 0;
    }
}

lz_pov_obj *lz_pov_parse_light(lz_pov *P, const lz_pov_tok *kw)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'light_source'");
    lz_pov_obj *ob = lz_pov_new_obj(P, PO_LIGHT, kw);
    const lz_pov_tok *t = lz_pov_peek(P);
    lz_pov_sym *s = t->type == TK_IDENT ? lz_pov_lookup(P, t->s, t->len) : NULL;
    if (s && s->val.type == PV_OBJECT && ((lz_pov_obj *)s->val.ptr)->kind == PO_LIGHT) {
        lz_pov_next(P);
        ob = lz_pov_obj_copy(P, s->val.ptr);
    } else {
        ob->light.pos = lz_pov_vector(P);
        lz_pov_accept(P, ',');
        if (lz_pov_starts_colour(P))
            ob->light.colour = lz_pov_round_rgb(lz_pov_colour(P));
    }
    for (;;) {
        lz_pov_tok k = *lz_pov_next(P);
        lz_xform x;
        if (k.type == TK_KW && light_item(P, &ob->light, &k))
            continue;
        if (lz_pov_chapter_light_item(P, &ob->light, &k)) /* luz-only chapter hook (parser/chapter.c) */
            continue;
        if (lz_pov_parse_transform_item(P, &k, &x)) {
            lz_pov_apply_xform(ob, &x);
            continue;
        }
        if (k.type == TK_KW && (k.kw == KW_UNSUPPORTED || k.kw == KW_cylinder)) {
            /* looks_like, projected_through, media_*, photons, cylindrical lights ... */
            lz_pov_unsupported(P, &k);
            if (lz_pov_peek(P)->type == '{')
                lz_pov_skip_block(P);
            else if (lz_pov_starts_float(P))
                lz_pov_float(P);
            continue;
        }
        lz_pov_unget(P);
        break;
    }
    lz_pov_chapter_light_done(P, &ob->light, &open); /* luz-only chapter hook */
    lz_pov_close(P, &open, "light_source");
    return ob;
}
