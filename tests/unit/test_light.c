/* SPDX-License-Identifier: MIT */
/*
 * test_light.c - light directions, spot and fade factors, area-light weights
 * and shadow rays, against values computed by hand from povray-semantics.md
 * sections 5 and 6.
 */
#include <stdlib.h>
#include <string.h>

#include "geom/geom.h"
#include "harness/test.h"
#include "light/light.h"
#include "scene/scene.h"

#define PI_ 3.14159265358979323846

static lz_light light_at(lz_vec3 pos)
{
    lz_light l;
    lz_light_default(&l);
    l.pos = pos;
    return l;
}

TEST(light_point_direction_and_distance)
{
    lz_light l = light_at(v3(3, 4, 0));
    lz_vec3 L;
    double d;
    lz_light_ray(&l, v3(0, 0, 0), v3(0, 0, 0), &L, &d);
    CHECK_NEAR(d, 5, 1e-15);
    CHECK_NEAR(L.x, 0.6, 1e-15);
    CHECK_NEAR(L.y, 0.8, 1e-15);
}

TEST(light_parallel_shadow_length_rule)
{
    lz_light l = light_at(v3(0, 10, 0));
    l.parallel = 1;
    l.point_at = v3(0, 0, 0);
    lz_vec3 L;
    double d;
    /* L = -dir everywhere; the length is the distance to the plane y = 10 through pos. */
    lz_light_ray(&l, v3(3, 2, 1), v3(0, 0, 0), &L, &d);
    CHECK_NEAR(L.x, 0, 1e-15);
    CHECK_NEAR(L.y, 1, 1e-15);
    CHECK_NEAR(d, 8, 1e-12);
    /* Above that plane the length is negative: nothing can shadow. */
    lz_light_ray(&l, v3(3, 12, 1), v3(0, 0, 0), &L, &d);
    CHECK_NEAR(d, -2, 1e-12);
}

TEST(light_spot_factor_smoothstep)
{
    lz_light l = light_at(v3(0, 0, 0));
    l.kind = LZ_LIGHT_SPOT;
    l.point_at = v3(0, 0, 1); /* radius 30, falloff 45, tightness 0 */
    /* On the axis (L points back to the light): fully lit. */
    CHECK_NEAR(lz_light_spot_factor(&l, v3(0, 0, -1)), 1, 1e-15);
    /* 40 degrees off axis: smoothstep between cos 45 and cos 30. */
    double a = 40 * PI_ / 180, ct = cos(a);
    double p = (ct - cos(PI_ / 4)) / (cos(PI_ / 6) - cos(PI_ / 4));
    CHECK_NEAR(lz_light_spot_factor(&l, v3(-sin(a), 0, -ct)), (3 - 2 * p) * p * p, 1e-12);
    /* 50 degrees: outside the falloff; behind the light: 0. */
    a = 50 * PI_ / 180;
    CHECK_NEAR(lz_light_spot_factor(&l, v3(-sin(a), 0, -cos(a))), 0, 0);
    CHECK_NEAR(lz_light_spot_factor(&l, v3(0, 0, 1)), 0, 0);
    /* tightness 10 inside the radius: ct^10. */
    l.tightness = 10;
    a = 20 * PI_ / 180;
    CHECK_NEAR(lz_light_spot_factor(&l, v3(-sin(a), 0, -cos(a))), pow(cos(a), 10), 1e-12);
    /* parallel + spotlight: ct = 1 everywhere. */
    l.parallel = 1;
    lz_vec3 L;
    double d;
    lz_light_ray(&l, v3(5, 0, 3), v3(0, 0, 0), &L, &d);
    CHECK_NEAR(lz_light_spot_factor(&l, L), 1, 1e-15);
}

TEST(light_smoothstep_ends)
{
    CHECK_NEAR(lz_light_smoothstep(0.5, 0.8, 0.4), 0, 0);
    CHECK_NEAR(lz_light_smoothstep(0.5, 0.8, 0.8), 1, 0);
    CHECK_NEAR(lz_light_smoothstep(0.5, 0.8, 0.65), 0.5, 1e-15);
}

TEST(light_fade_formula)
{
    lz_light l = light_at(v3(0, 0, 0));
    CHECK_NEAR(lz_light_fade_factor(&l, 7), 1, 0); /* no fade by default */
    l.fade_distance = 2;
    l.fade_power = 2;
    CHECK_NEAR(lz_light_fade_factor(&l, 2), 1, 1e-15);
    CHECK_NEAR(lz_light_fade_factor(&l, 0), 2, 1e-15);
    CHECK_NEAR(lz_light_fade_factor(&l, 4), 2.0 / 5.0, 1e-15);
    l.fade_power = 0; /* fade_power 0: off */
    CHECK_NEAR(lz_light_fade_factor(&l, 4), 1, 0);
}

/* ---- area-light weights: the sample callback returns a small value at one cell ---- */

typedef struct probe {
    int u, v;
    double value;
} probe;

static lz_rgb probe_sample(void *user, int u, int v)
{
    const probe *p = user;
    return (u == p->u && v == p->v) ? rgb(p->value, 0, 0) : rgb(0, 0, 0);
}

static double area_weight(int n1, int n2, int adaptive, int u, int v)
{
    lz_rgb grid[81];
    unsigned char done[81];
    /* 0.05 stays under the 0.1 corner difference, so only `adaptive` decides. */
    probe p = {u, v, 0.05};
    lz_rgb r = lz_area_average(n1, n2, adaptive, probe_sample, &p, grid, done);
    return r.r / 0.05;
}

TEST(light_area_weights_table)
{
    /* Section 5's per-axis weights, as w(u) for an n x 1 light. */
    static const double w[8][9] = {
        {1 / 2.0, 1 / 2.0},
        {1 / 4.0, 1 / 2.0, 1 / 4.0},
        {1 / 4.0, 1 / 4.0, 1 / 4.0, 1 / 4.0},
        {1 / 8.0, 2 / 8.0, 2 / 8.0, 2 / 8.0, 1 / 8.0},
        {1 / 8.0, 2 / 8.0, 1 / 8.0, 1 / 8.0, 2 / 8.0, 1 / 8.0},
        {1 / 8.0, 1 / 8.0, 1 / 8.0, 2 / 8.0, 1 / 8.0, 1 / 8.0, 1 / 8.0},
        {1 / 8.0, 1 / 8.0, 1 / 8.0, 1 / 8.0, 1 / 8.0, 1 / 8.0, 1 / 8.0, 1 / 8.0},
        {1 / 16.0, 2 / 16.0, 2 / 16.0, 2 / 16.0, 2 / 16.0, 2 / 16.0, 2 / 16.0, 2 / 16.0,
         1 / 16.0},
    };
    for (int n = 2; n <= 9; n++)
        for (int u = 0; u < n; u++) {
            CHECK_NEAR(area_weight(n, 1, 100, u, 0), w[n - 2][u], 1e-15);
            CHECK_NEAR(area_weight(1, n, 100, 0, u), w[n - 2][u], 1e-15);
        }
    /* 2D weights factor: 3x5 at (1, 0) = 1/2 * 1/8. */
    CHECK_NEAR(area_weight(3, 5, 100, 1, 0), 0.5 / 8, 1e-15);
}

TEST(light_area_adaptive1_5x4)
{
    /* Level 0 splits u [0,4] into [0,2],[2,4] and v [0,3] into [0,1],[2,3]; at level 1 the
     * u spans are 2 wide but adaptive 1 and equal corners stop there: u weights 1/4 1/2 1/4
     * on u = 0, 2, 4 (0 on 1 and 3), v weights 1/4 each. */
    CHECK_NEAR(area_weight(5, 4, 1, 0, 0), 0.25 * 0.25, 1e-15);
    CHECK_NEAR(area_weight(5, 4, 1, 2, 3), 0.5 * 0.25, 1e-15);
    CHECK_NEAR(area_weight(5, 4, 1, 1, 1), 0, 0);
    CHECK_NEAR(area_weight(5, 4, 1, 3, 2), 0, 0);
    CHECK_NEAR(area_weight(5, 4, 1, 4, 1), 0.25 * 0.25, 1e-15);
}

TEST(light_area_corner_difference_subdivides)
{
    /* adaptive 0 on 5x1: a corner difference over 0.1 still subdivides down to single steps. */
    lz_rgb grid[5];
    unsigned char done[5];
    probe p = {0, 0, 1.0};
    lz_rgb r = lz_area_average(5, 1, 0, probe_sample, &p, grid, done);
    CHECK_NEAR(r.r, 1.0 / 8, 1e-15);
    /* Without a difference, adaptive 0 averages only the two ends. */
    p.u = 2;
    r = lz_area_average(5, 1, 0, probe_sample, &p, grid, done);
    CHECK_NEAR(r.r, 0, 0);
}

TEST(light_hash_jitter_reproducible)
{
    double a = lz_hash_jitter(1, 2, 3), b = lz_hash_jitter(1, 2, 3), c = lz_hash_jitter(1, 2, 4);
    CHECK(a == b);
    CHECK(a != c);
    for (int i = 0; i < 1000; i++) {
        double j = lz_hash_jitter((uint64_t)i, 7, 9);
        CHECK(j >= -0.5 && j < 0.5);
    }
}

/* ---- shadow rays: hand-built scenes (needs the real geometry) ---- */

static lz_scene *scene_with_sphere(lz_vec3 c, double r, lz_colour col, lz_interior **in)
{
    lz_scene *s = lz_scene_new();
    lz_object o;
    memset(&o, 0, sizeof o);
    o.shape = LZ_SHAPE_SPHERE;
    o.u.sphere.centre = c;
    o.u.sphere.radius = r;
    o.has_xform = 0;
    o.xform = lz_xform_identity();
    o.texture = lz_scene_new_texture(s);
    o.texture->pigment.colour[0] = col;
    o.interior = lz_scene_new_interior(s);
    if (in)
        *in = o.interior;
    lz_scene_add_object(s, &o);
    return s;
}

static lz_rgb shadow_up(lz_scene *s, double dist)
{
    lz_shadow_ctx ctx;
    CHECK(lz_shadow_ctx_init(&ctx, s));
    lz_ilist eye;
    eye.n = 0;
    lz_rgb c = lz_shadow_ray(&ctx, v3(0, 0, 0), v3(0, 1, 0), dist, &eye, rgb(1, 1, 1));
    lz_shadow_ctx_free(&ctx);
    return c;
}

TEST(light_shadow_filter_sphere_squared)
{
    lz_colour col = {1, 0.5, 0, 1, 0}; /* rgbf <1, 0.5, 0, 1> */
    lz_scene *s = scene_with_sphere(v3(0, 5, 0), 1, col, NULL);
    CHECK(lz_scene_commit(s, 1));
    lz_rgb c = shadow_up(s, 10);
    /* Crossed twice: (C*f + t)^2 per channel. */
    CHECK_NEAR(c.r, 1, 1e-12);
    CHECK_NEAR(c.g, 0.25, 1e-12);
    CHECK_NEAR(c.b, 0, 1e-12);
    /* The light inside the sphere: only the entry counts. */
    c = shadow_up(s, 5);
    CHECK_NEAR(c.g, 0.5, 1e-12);
    lz_scene_free(s);
}

TEST(light_shadow_transmit_and_opaque)
{
    lz_colour col = {1, 0, 0, 0, 0.5}; /* rgbt <1, 0, 0, 0.5>: untinted */
    lz_scene *s = scene_with_sphere(v3(0, 5, 0), 1, col, NULL);
    CHECK(lz_scene_commit(s, 1));
    lz_rgb c = shadow_up(s, 10);
    CHECK_NEAR(c.r, 0.25, 1e-12);
    CHECK_NEAR(c.g, 0.25, 1e-12);
    lz_scene_free(s);
    lz_colour op = {1, 1, 1, 0, 0};
    s = scene_with_sphere(v3(0, 5, 0), 1, op, NULL);
    CHECK(lz_scene_commit(s, 1));
    c = shadow_up(s, 10);
    CHECK_NEAR(c.r + c.g + c.b, 0, 0);
    /* Light between the point and the blocker: lit. */
    c = shadow_up(s, 3.5);
    CHECK_NEAR(c.r, 1, 0);
    s->objects[0]->flags |= LZ_OBJ_NO_SHADOW;
    c = shadow_up(s, 10);
    CHECK_NEAR(c.r, 1, 0);
    lz_scene_free(s);
}

TEST(light_shadow_interior_fade)
{
    lz_colour col = {1, 1, 1, 1, 0};
    lz_interior *in;
    lz_scene *s = scene_with_sphere(v3(0, 5, 0), 1, col, &in);
    in->fade_distance = 1;
    in->fade_power = 2;
    CHECK(lz_scene_commit(s, 1));
    /* Inside for 2 units: fade_colour 0 + 1/(1 + (2/1)^2). */
    lz_rgb c = shadow_up(s, 10);
    CHECK_NEAR(c.r, 0.2, 1e-12);
    /* fade_power >= 1000: exp(-d/fade_distance). */
    in->fade_power = 1000;
    c = shadow_up(s, 10);
    CHECK_NEAR(c.g, exp(-2.0), 1e-12);
    lz_scene_free(s);
}

TEST(light_shadow_tolerance)
{
    /* A blocker surface 0.0005 from the shaded point is inside the 1e-3 tolerance. */
    lz_colour op = {1, 1, 1, 0, 0};
    lz_scene *s = scene_with_sphere(v3(0, -0.9995, 0), 1, op, NULL);
    CHECK(lz_scene_commit(s, 1));
    lz_rgb c = shadow_up(s, 10);
    CHECK_NEAR(c.r, 1, 0);
    lz_scene_free(s);
}

TEST(light_parallel_blocker_behind_plane)
{
    lz_colour op = {1, 1, 1, 0, 0};
    lz_scene *s = scene_with_sphere(v3(0, 8, 0), 1, op, NULL);
    CHECK(lz_scene_commit(s, 1));
    lz_light l = light_at(v3(0, 5, 0));
    l.parallel = 1;
    l.point_at = v3(0, 0, 0);
    lz_vec3 L;
    double d;
    lz_light_ray(&l, v3(0, 0, 0), v3(0, 0, 0), &L, &d);
    lz_shadow_ctx ctx;
    CHECK(lz_shadow_ctx_init(&ctx, s));
    lz_ilist eye;
    eye.n = 0;
    lz_rgb c = lz_light_shadow(&ctx, &l, 0, v3(0, 0, 0), L, d, &eye, rgb(1, 1, 1));
    CHECK_NEAR(c.r, 1, 0); /* the sphere lies beyond the plane through pos */
    l.pos = v3(0, 20, 0);
    lz_light_ray(&l, v3(0, 0, 0), v3(0, 0, 0), &L, &d);
    c = lz_light_shadow(&ctx, &l, 0, v3(0, 0, 0), L, d, &eye, rgb(1, 1, 1));
    CHECK_NEAR(c.r, 0, 0);
    lz_shadow_ctx_free(&ctx);
    lz_scene_free(s);
}

TEST(light_area_half_blocked)
{
    /* A 2x1 area light at y = 10 from x = -1 to 1; a small sphere blocks only x = -1. */
    lz_colour op = {1, 1, 1, 0, 0};
    lz_scene *s = scene_with_sphere(v3(-0.5, 5, 0), 0.2, op, NULL);
    lz_light l = light_at(v3(0, 10, 0));
    l.area = 1;
    l.axis1 = v3(2, 0, 0);
    l.axis2 = v3(0, 0, 1);
    l.n1 = 2;
    l.n2 = 1;
    lz_scene_add_light(s, &l);
    CHECK(lz_scene_commit(s, 1));
    lz_shadow_ctx ctx;
    CHECK(lz_shadow_ctx_init(&ctx, s));
    lz_ilist eye;
    eye.n = 0;
    lz_rgb c = lz_light_shadow(&ctx, &s->lights[0], 0, v3(0, 0, 0), v3(0, 1, 0), 10, &eye,
                               rgb(1, 1, 1));
    CHECK_NEAR(c.r, 0.5, 1e-15);
    lz_shadow_ctx_free(&ctx);
    lz_scene_free(s);
}
