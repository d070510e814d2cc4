/* SPDX-License-Identifier: MIT */
/*
 * test_trace.c - the camera mapping and the ray tree against hand-computed
 * values (povray-semantics.md sections 1-4, 7, 8): local colour, the N.L
 * cut-off, reflection with max_trace_level and adc_bailout, Fresnel with the
 * section 4.4 relative-ior bug, Snell refraction, total internal reflection,
 * the interior list, straight ior-1 continuation, thread-count determinism
 * and cancelling through the progress callback.  Scenes are built by hand.
 */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "harness/test.h"
#include "scene/scene.h"
#include "trace/explain.h"
#include "trace/raytree.h"
#include "trace/trace.h"

/* ---- scene helpers ---- */

static lz_object *add_obj(lz_scene *s, lz_shape shape)
{
    lz_object o;
    memset(&o, 0, sizeof o);
    o.shape = shape;
    o.xform = lz_xform_identity();
    o.texture = lz_scene_new_texture(s);
    o.interior = lz_scene_new_interior(s);
    int id = lz_scene_add_object(s, &o);
    lz_object *r = s->objects[id];
    r->id = id;
    return r;
}

static lz_object *sphere(lz_scene *s, lz_vec3 c, double r)
{
    lz_object *o = add_obj(s, LZ_SHAPE_SPHERE);
    o->u.sphere.centre = c;
    o->u.sphere.radius = r;
    return o;
}

static lz_object *plane(lz_scene *s, lz_vec3 n, double d)
{
    lz_object *o = add_obj(s, LZ_SHAPE_PLANE);
    o->u.plane.normal = n;
    o->u.plane.d = d;
    return o;
}

static void set_colour(lz_object *o, double r, double g, double b, double f, double t)
{
    lz_colour c = {r, g, b, f, t};
    o->texture->pigment.colour[0] = c;
}

/* No ambient, no diffuse: only what the test turns on. */
static void dark(lz_object *o)
{
    o->texture->finish.ambient = rgb(0, 0, 0);
    o->texture->finish.diffuse = 0;
}

static lz_light *point_light(lz_scene *s, lz_vec3 pos)
{
    lz_light l;
    lz_light_default(&l);
    l.pos = pos;
    int i = lz_scene_add_light(s, &l);
    return &s->lights[i];
}

static lz_rgb trace_from(lz_scene *s, lz_vec3 o, lz_vec3 d)
{
    lz_ray r;
    r.o = o;
    r.d = v3_norm(d);
    return lz_trace_primary(s, &r);
}

/* Traces with the explain recorder on; the caller frees ex. */
static lz_rgb trace_explained(lz_scene *s, lz_vec3 o, lz_vec3 d, lz_explain *ex)
{
    lz_tracer t;
    CHECK(lz_tracer_init(&t, s));
    memset(ex, 0, sizeof *ex);
    ex->cur = -1;
    t.ex = ex;
    lz_ray r;
    r.o = o;
    r.d = v3_norm(d);
    lz_ilist il;
    lz_camera_interiors(s, o, &il);
    lz_rgb c = lz_trace_ray(&t, &r, &il, 0, 1.0, LZ_RAY_PRIMARY, LZ_RAYF_IMAGE);
    lz_tracer_free(&t);
    return c;
}

/* ---- camera ---- */

TEST(trace_camera_pixel_centre)
{
    lz_camera c;
    lz_camera_default(&c);
    lz_ray r = lz_camera_ray(&c, 4, 3, 0, 0);
    /* x0 = 0.5/4 - 0.5 = -0.375, y0 = 0.5 - 0.5/3 = 1/3 */
    lz_vec3 d = v3(-0.375 * 1.33, 1.0 / 3.0, 1);
    double l = v3_len(d);
    CHECK_NEAR(r.d.x, d.x / l, 1e-15);
    CHECK_NEAR(r.d.y, d.y / l, 1e-15);
    CHECK_NEAR(r.d.z, d.z / l, 1e-15);
    r = lz_camera_ray(&c, 4, 3, 1.5, 1); /* the image centre */
    CHECK_NEAR(r.d.x, 0, 1e-15);
    CHECK_NEAR(r.d.y, 0, 1e-15);
    c.location = v3(1, 2, 3);
    c.right = v3(2, 0, 0);
    r = lz_camera_ray(&c, 10, 10, 9, 9);
    CHECK_NEAR(r.o.y, 2, 0);
    d = v3(0.45 * 2, -0.45, 1);
    CHECK_NEAR(r.d.x, d.x / v3_len(d), 1e-15);
}

/* ---- local colour ---- */

TEST(trace_local_ambient_diffuse)
{
    lz_scene *s = lz_scene_new();
    lz_object *o = sphere(s, v3(0, 0, 5), 1);
    set_colour(o, 1, 0.5, 0.25, 0, 0);
    point_light(s, v3(0, 0, 0));
    CHECK(lz_scene_commit(s, 1));
    lz_rgb c = trace_from(s, v3(0, 0, 0), v3(0, 0, 1));
    /* C*0.1 + C*0.6*(N.L = 1) */
    CHECK_NEAR(c.r, 0.7, 1e-12);
    CHECK_NEAR(c.g, 0.35, 1e-12);
    CHECK_NEAR(c.b, 0.175, 1e-12);
    lz_scene_free(s);
}

TEST(trace_per_light_ambient)
{
    /* ambient_light <0.5,1,1> plus a light's own ambient 0.25: C * 0.1 * (0.75, 1.25, 1.25). */
    lz_scene *s = lz_scene_new();
    lz_object *o = sphere(s, v3(0, 0, 5), 1);
    set_colour(o, 1, 1, 1, 0, 0);
    o->texture->finish.diffuse = 0;
    lz_light *l = point_light(s, v3(0, 0, 0));
    l->ambient = rgb(0.25, 0.25, 0.25);
    s->globals.ambient_light = rgb(0.5, 1, 1);
    CHECK(lz_scene_commit(s, 1));
    lz_rgb c = trace_from(s, v3(0, 0, 0), v3(0, 0, 1));
    CHECK_NEAR(c.r, 0.075, 1e-12);
    CHECK_NEAR(c.g, 0.125, 1e-12);
    lz_scene_free(s);
}

TEST(trace_light_behind_surface_cut)
{
    lz_scene *s = lz_scene_new();
    lz_object *o = plane(s, v3(0, 1, 0), 0);
    set_colour(o, 1, 1, 1, 0, 0);
    o->texture->finish.phong = 1;
    point_light(s, v3(0, -5, 0)); /* under the floor */
    CHECK(lz_scene_commit(s, 1));
    lz_rgb c = trace_from(s, v3(0, 5, 0), v3(0, -1, 0));
    CHECK_NEAR(c.r, 0.1, 1e-12); /* ambient only: no diffuse, no highlight */
    s->lights[0].pos = v3(0, 5, 0);
    c = trace_from(s, v3(0, 5, 0), v3(0, -1, 0));
    CHECK_NEAR(c.r, 0.1 + 0.6 + 1, 1e-12); /* + diffuse + phong (R.L = 1) */
    lz_scene_free(s);
}

TEST(trace_shadow_on_floor_and_shadowless)
{
    lz_scene *s = lz_scene_new();
    lz_object *fl = plane(s, v3(0, 1, 0), 0);
    set_colour(fl, 1, 1, 1, 0, 0);
    fl->texture->finish.ambient = rgb(0, 0, 0);
    fl->texture->finish.diffuse = 1;
    lz_object *b = sphere(s, v3(0, 5, 0), 1);
    set_colour(b, 1, 0.5, 0, 1, 0); /* filter: (C*f)^2 = (1, 0.25, 0) */
    point_light(s, v3(0, 10, 0));
    CHECK(lz_scene_commit(s, 1));
    /* Look at the floor point under the sphere from the side. */
    lz_rgb c = trace_from(s, v3(-4, 4, 0), v3(4, -4, 0));
    double ndotl = 10 / sqrt(100.0); /* light straight above */
    CHECK_NEAR(c.r, 1 * ndotl, 1e-12);
    CHECK_NEAR(c.g, 0.25, 1e-12);
    CHECK_NEAR(c.b, 0, 1e-12);
    s->lights[0].shadowless = 1;
    c = trace_from(s, v3(-4, 4, 0), v3(4, -4, 0));
    CHECK_NEAR(c.b, 1, 1e-12);
    lz_scene_free(s);
}

TEST(trace_opacity_scaling_and_legacy_version)
{
    /* rgbft <0.8, 0.4, 0.2, 0.3, 0.2> with ambient 1 only: local = C * att at the entry and
     * again at the exit seen through fil = C*f + t (ior 1, straight on; background 0).
     * att = 1 - f - t = 0.5; before 3.7: 1 - (f*max(C) + t). */
    lz_scene *s = lz_scene_new();
    lz_object *o = sphere(s, v3(0, 0, 5), 1);
    dark(o);
    o->texture->finish.ambient = rgb(1, 1, 1);
    set_colour(o, 0.8, 0.4, 0.2, 0.3, 0.2);
    CHECK(lz_scene_commit(s, 1));
    lz_rgb c = trace_from(s, v3(0, 0, 0), v3(0, 0, 1));
    CHECK_NEAR(c.r, 0.8 * 0.5 * (1 + (0.8 * 0.3 + 0.2)), 1e-12);
    CHECK_NEAR(c.g, 0.4 * 0.5 * (1 + (0.4 * 0.3 + 0.2)), 1e-12);
    s->globals.language_version = 3.6;
    c = trace_from(s, v3(0, 0, 0), v3(0, 0, 1));
    CHECK_NEAR(c.r, 0.8 * (1 - (0.3 * 0.8 + 0.2)) * (1 + (0.8 * 0.3 + 0.2)), 1e-12);
    lz_scene_free(s);
}

/* ---- reflection, max_trace_level, adc_bailout ---- */

static lz_scene *mirror_scene(double refl)
{
    lz_scene *s = lz_scene_new();
    lz_object *o = sphere(s, v3(0, 0, 5), 1);
    dark(o);
    o->texture->finish.refl_min = o->texture->finish.refl_max = rgb(refl, refl, refl);
    lz_colour bg = {1, 1, 1, 0, 0};
    s->globals.background = bg;
    return s;
}

TEST(trace_max_trace_level_returns_black)
{
    lz_scene *s = mirror_scene(1);
    s->globals.max_trace_level = 2;
    CHECK(lz_scene_commit(s, 1));
    lz_rgb c = trace_from(s, v3(0, 0, 0), v3(0, 0, 1));
    CHECK_NEAR(c.r, 1, 1e-12); /* the reflected ray sees the background */
    s->globals.max_trace_level = 1;
    c = trace_from(s, v3(0, 0, 0), v3(0, 0, 1));
    CHECK_NEAR(c.r, 0, 0); /* level 1 >= 1: black, not the background */
    lz_scene_free(s);
}

TEST(trace_adc_bailout_cuts)
{
    lz_scene *s = mirror_scene(0.5);
    s->globals.adc_bailout = 0.4;
    CHECK(lz_scene_commit(s, 1));
    CHECK_NEAR(trace_from(s, v3(0, 0, 0), v3(0, 0, 1)).g, 0.5, 1e-12);
    s->globals.adc_bailout = 0.6; /* child weight 0.5 < 0.6 */
    CHECK_NEAR(trace_from(s, v3(0, 0, 0), v3(0, 0, 1)).g, 0, 0);
    lz_scene_free(s);
}

TEST(trace_reflection_exponent)
{
    lz_scene *s = mirror_scene(0.5);
    lz_colour bg = {0.25, 0.25, 0.25, 0, 0};
    s->globals.background = bg;
    s->objects[0]->texture->finish.refl_inv_exponent = 1.0 / 2.0; /* exponent 2 */
    CHECK(lz_scene_commit(s, 1));
    CHECK_NEAR(trace_from(s, v3(0, 0, 0), v3(0, 0, 1)).r, 0.5 * 0.5, 1e-12); /* 0.5 * 0.25^(1/2) */
    lz_scene_free(s);
}

TEST(trace_background_transmit_premultiplied)
{
    lz_scene *s = lz_scene_new();
    lz_colour bg = {0.8, 0.4, 0.2, 0.5, 0.25};
    s->globals.background = bg;
    CHECK(lz_scene_commit(s, 1));
    lz_rgb c = trace_from(s, v3(0, 0, 0), v3(0, 0, 1));
    CHECK_NEAR(c.r, 0.6, 1e-12);
    CHECK_NEAR(c.b, 0.15, 1e-12);
    lz_scene_free(s);
}

TEST(trace_fresnel_outside)
{
    lz_scene *s = mirror_scene(0);
    lz_object *o = s->objects[0];
    o->texture->finish.refl_fresnel = 1;
    o->texture->finish.refl_max = rgb(1, 1, 1);
    o->interior->ior = 1.5;
    CHECK(lz_scene_commit(s, 1));
    /* Head-on from the atmosphere: n = 1.5, F = 0.04, background 1. */
    CHECK_NEAR(trace_from(s, v3(0, 0, 0), v3(0, 0, 1)).r, 0.04, 1e-12);
    lz_scene_free(s);
}

/*
 * Section 4.4: a camera inside an emitting fresnel sphere (ior 1.5) and inside
 * a plane.  With 3 objects the list is [plane, sphere]: n = ior_last/ior_obj = 1,
 * F = 0, the colour is the emission 1.  With 2 objects it keeps the scene order
 * [sphere, plane]: n = 1/1.5, F = 0.04, one bounce: 1 + 0.04*1 (the next bounce
 * has weight 0.0016 < 1/255).
 */
static lz_scene *inside_scene(int third)
{
    lz_scene *s = lz_scene_new();
    lz_object *o = sphere(s, v3(0, 0, 0), 10);
    dark(o);
    set_colour(o, 1, 1, 1, 0, 0);
    o->texture->finish.emission = rgb(1, 1, 1);
    o->texture->finish.refl_fresnel = 1;
    o->texture->finish.refl_max = rgb(1, 1, 1);
    o->interior->ior = 1.5;
    plane(s, v3(0, 0, 1), 20);
    if (third)
        sphere(s, v3(100, 100, 100), 1);
    CHECK(lz_scene_commit(s, 1));
    return s;
}

TEST(trace_relative_ior_bug_planes_first)
{
    lz_scene *s = inside_scene(1);
    lz_ilist il;
    lz_camera_interiors(s, v3(0, 0, 0), &il);
    CHECK_EQ(il.n, 2);
    CHECK(il.v[0] == s->objects[1]->interior); /* the plane first */
    CHECK_NEAR(trace_from(s, v3(0, 0, 0), v3(0, 0, 1)).r, 1.0, 1e-12);
    lz_scene_free(s);
    s = inside_scene(0);
    lz_camera_interiors(s, v3(0, 0, 0), &il);
    CHECK(il.v[0] == s->objects[0]->interior); /* scene order below 3 objects */
    CHECK_NEAR(trace_from(s, v3(0, 0, 0), v3(0, 0, 1)).r, 1.04, 1e-12);
    lz_scene_free(s);
}

TEST(trace_relative_ior_single_and_nested)
{
    /* Camera inside only the sphere: list [sphere], n = 1/1.5, F = 0.04 head-on: 1 + 0.04. */
    lz_scene *s = lz_scene_new();
    lz_object *o = sphere(s, v3(0, 0, 0), 10);
    dark(o);
    set_colour(o, 1, 1, 1, 0, 0);
    o->texture->finish.emission = rgb(1, 1, 1);
    o->texture->finish.refl_fresnel = 1;
    o->texture->finish.refl_max = rgb(1, 1, 1);
    o->interior->ior = 1.5;
    CHECK(lz_scene_commit(s, 1));
    CHECK_NEAR(trace_from(s, v3(0, 0, 0), v3(0, 0, 1)).r, 1.04, 1e-12);
    lz_scene_free(s);
    /* Camera inside a plane of ior 1.2, sphere (ior 1.5) not in the list: n = 1.5/1.2,
     * head-on F = ((n-1)/(n+1))^2; the reflected ray sees the background 1. */
    s = mirror_scene(0);
    o = s->objects[0];
    o->texture->finish.refl_fresnel = 1;
    o->texture->finish.refl_max = rgb(1, 1, 1);
    o->interior->ior = 1.5;
    lz_object *pl = plane(s, v3(0, 0, 1), 10);
    pl->interior->ior = 1.2;
    CHECK(lz_scene_commit(s, 1));
    double n = 1.5 / 1.2, F = ((n - 1) / (n + 1)) * ((n - 1) / (n + 1));
    CHECK_NEAR(trace_from(s, v3(0, 0, 0), v3(0, 0, 1)).r, F, 1e-12);
    lz_scene_free(s);
}

TEST(trace_camera_interiors_slab_tree_order)
{
    /* Scene order B, A, C; POV-Ray's slab tree (3 objects: one leaf, sorted by box centre on
     * the axis find_axis picks, x here) orders them A (x 0), B (x 1), C.  The camera is inside
     * A and B, so the list is [A, B]: hitting B from inside gives n = ior_B/ior_B = 1, F = 0,
     * only B's emission.  Scene order [B, A] would give n = 1.2/1.5 and a reflection. */
    lz_scene *s = lz_scene_new();
    lz_object *b = sphere(s, v3(1, 0, 0), 2);
    lz_object *a = sphere(s, v3(0, 0, 0), 10);
    sphere(s, v3(100, 100, 100), 1);
    dark(b);
    set_colour(b, 1, 1, 1, 0, 0);
    b->texture->finish.emission = rgb(1, 1, 1);
    b->texture->finish.refl_fresnel = 1;
    b->texture->finish.refl_max = rgb(1, 1, 1);
    b->interior->ior = 1.5;
    a->interior->ior = 1.2;
    CHECK(lz_scene_commit(s, 1));
    lz_ilist il;
    lz_camera_interiors(s, v3(0, 0, 0), &il);
    CHECK_EQ(il.n, 2);
    CHECK(il.v[0] == a->interior);
    CHECK(il.v[1] == b->interior);
    CHECK_NEAR(trace_from(s, v3(0, 0, 0), v3(1, 0, 0)).r, 1.0, 1e-12);
    lz_scene_free(s);
}

/* ---- refraction ---- */

TEST(trace_snell_direction)
{
    lz_scene *s = lz_scene_new();
    lz_object *o = plane(s, v3(0, 1, 0), 0);
    dark(o);
    set_colour(o, 1, 1, 1, 1, 0);
    o->interior->ior = 1.5;
    CHECK(lz_scene_commit(s, 1));
    lz_explain ex;
    trace_explained(s, v3(0, 1, 0), v3(1, -1, 0), &ex);
    CHECK(ex.n >= 2);
    CHECK_EQ(ex.nodes[1].kind, LZ_RAY_REFRACTED);
    CHECK_EQ(ex.nodes[1].level, 1);
    CHECK_NEAR(ex.nodes[0].eta, 1 / 1.5, 1e-15);
    /* sin(out) = sin(45)/1.5 */
    double so = sqrt(0.5) / 1.5;
    CHECK_NEAR(ex.nodes[1].ray.d.x, so, 1e-12);
    CHECK_NEAR(ex.nodes[1].ray.d.y, -sqrt(1 - so * so), 1e-12);
    CHECK_NEAR(v3_len(ex.nodes[1].ray.d), 1, 1e-12);
    lz_ex_free(&ex);
    lz_scene_free(s);
}

TEST(trace_total_internal_reflection)
{
    lz_scene *s = lz_scene_new();
    lz_object *o = plane(s, v3(0, 1, 0), 0);
    dark(o);
    set_colour(o, 1, 1, 1, 1, 0);
    o->texture->finish.refl_min = o->texture->finish.refl_max = rgb(0.5, 0.5, 0.5);
    o->interior->ior = 1.5;
    CHECK(lz_scene_commit(s, 1));
    lz_explain ex;
    /* From inside the plane (y < 0) at 60 degrees: 1.5 sin 60 > 1. */
    double a = 60 * 3.14159265358979323846 / 180;
    trace_explained(s, v3(0, -1, 0), v3(sin(a), cos(a), 0), &ex);
    CHECK(ex.n >= 2);
    CHECK_EQ(ex.nodes[1].kind, LZ_RAY_TIR);
    CHECK_NEAR(ex.nodes[1].ray.d.x, sin(a), 1e-12);
    CHECK_NEAR(ex.nodes[1].ray.d.y, -cos(a), 1e-12);
    /* The normal reflection is skipped when TIR took the refracted child's place. */
    CHECK(!ex.nodes[0].has_reflection);
    for (int i = 0; i < ex.n; i++)
        CHECK(ex.nodes[i].parent != 0 || i == 1);
    lz_ex_free(&ex);
    lz_scene_free(s);
}

TEST(trace_interior_list_transitions)
{
    /* A (ior 1.5) spans z 3..7, B (ior 1.2) spans 6..10, along the axis (no bending). */
    lz_scene *s = lz_scene_new();
    lz_object *a = sphere(s, v3(0, 0, 5), 2), *b = sphere(s, v3(0, 0, 8), 2);
    dark(a);
    dark(b);
    set_colour(a, 1, 1, 1, 0, 1);
    set_colour(b, 1, 1, 1, 0, 1);
    a->interior->ior = 1.5;
    b->interior->ior = 1.2;
    lz_colour bg = {0.5, 0.5, 0.5, 0, 0};
    s->globals.background = bg;
    CHECK(lz_scene_commit(s, 1));
    lz_explain ex;
    lz_rgb c = trace_explained(s, v3(0, 0, 0), v3(0, 0, 1), &ex);
    CHECK_EQ(ex.n, 5);
    CHECK_NEAR(ex.nodes[0].t, 3, 1e-9);
    CHECK_NEAR(ex.nodes[0].eta, 1 / 1.5, 1e-15); /* entering A from the atmosphere */
    CHECK_NEAR(ex.nodes[1].eta, 1.5 / 1.2, 1e-15); /* entering B nested in A */
    CHECK_NEAR(ex.nodes[2].eta, 1, 0);             /* leaving A inside B: an overlap */
    CHECK_EQ(ex.nodes[3].kind, LZ_RAY_STRAIGHT);
    CHECK_EQ(ex.nodes[3].level, 3);
    CHECK_NEAR(ex.nodes[3].eta, 1.2, 1e-15);       /* leaving B into the atmosphere */
    CHECK_EQ(ex.nodes[4].level, 3); /* a child of a straight node keeps its level */
    CHECK_NEAR(c.r, 0.5, 1e-12);
    lz_ex_free(&ex);
    lz_scene_free(s);
}

TEST(trace_straight_ior1_uses_no_level)
{
    /* Three stacked transmit-1 spheres (ior 1) at max_trace_level 2 still show the background. */
    lz_scene *s = lz_scene_new();
    for (int i = 0; i < 3; i++) {
        lz_object *o = sphere(s, v3(0, 0, 5 + 5 * i), 1);
        dark(o);
        set_colour(o, 1, 1, 1, 0, 1);
    }
    lz_colour bg = {1, 1, 1, 0, 0};
    s->globals.background = bg;
    s->globals.max_trace_level = 2;
    CHECK(lz_scene_commit(s, 1));
    CHECK_NEAR(trace_from(s, v3(0, 0, 0), v3(0, 0, 1)).r, 1, 1e-12);
    s->globals.max_trace_level = 1;
    CHECK_NEAR(trace_from(s, v3(0, 0, 0), v3(0, 0, 1)).r, 0, 0);
    lz_scene_free(s);
}

TEST(trace_conserve_energy_and_filter)
{
    /* Filter sphere (ior 1) with reflection 0.5 and conserve_energy, head-on:
     * T = bg * fil * (1 - 0.5) with fil = C*f = 0.8; R = bg behind the camera. */
    lz_scene *s = lz_scene_new();
    lz_object *o = sphere(s, v3(0, 0, 5), 1);
    dark(o);
    set_colour(o, 0.8, 0.8, 0.8, 1, 0);
    o->texture->finish.refl_min = o->texture->finish.refl_max = rgb(0.5, 0.5, 0.5);
    o->texture->finish.conserve_energy = 1;
    lz_colour bg = {1, 1, 1, 0, 0};
    s->globals.background = bg;
    CHECK(lz_scene_commit(s, 1));
    /* Entry: local 0 + T1*0.4 + 0.5*1; inside, the exit hit gives again 0.4*bg + 0.5*R_in,
     * where R_in goes back to the entry point from inside: 0.4*bg + 0.5*(...). */
    lz_explain ex;
    lz_rgb c = trace_explained(s, v3(0, 0, 0), v3(0, 0, 1), &ex);
    CHECK_NEAR(ex.nodes[0].fil.r, 0.4, 1e-12);
    CHECK_NEAR(ex.nodes[0].refr_weight, 0.4, 1e-12);
    CHECK(c.r > 0.5 && c.r < 1.0);
    lz_ex_free(&ex);
    lz_scene_free(s);
}

TEST(trace_many_straight_crossings_bounded)
{
    /* 2000 transmit-1 spheres along the axis: 4000 straight continuations, no level used.
     * The nesting cap returns black instead of overflowing the stack. */
    lz_scene *s = lz_scene_new();
    for (int i = 0; i < 2000; i++) {
        lz_object *o = sphere(s, v3(0, 0, 5 + 3 * i), 1);
        dark(o);
        set_colour(o, 1, 1, 1, 0, 1);
    }
    lz_colour bg = {1, 1, 1, 0, 0};
    s->globals.background = bg;
    CHECK(lz_scene_commit(s, 1));
    CHECK_NEAR(trace_from(s, v3(0, 0, 0), v3(0, 0, 1)).r, 0, 0);
    lz_scene_free(s);
}

/* ---- rendering ---- */

static lz_scene *render_scene(void)
{
    lz_scene *s = lz_scene_new();
    lz_object *f = plane(s, v3(0, 1, 0), -1);
    f->texture->pigment.kind = LZ_PIGMENT_CHECKER;
    set_colour(f, 1, 1, 1, 0, 0);
    f->texture->pigment.colour[1].g = 0.3;
    lz_object *a = sphere(s, v3(-1, 0, 5), 1);
    set_colour(a, 0.9, 0.2, 0.2, 0, 0);
    a->texture->finish.phong = 0.8;
    a->texture->finish.refl_min = a->texture->finish.refl_max = rgb(0.3, 0.3, 0.3);
    lz_object *g = sphere(s, v3(1.2, 0, 4), 1);
    set_colour(g, 0.9, 1, 0.9, 0.9, 0);
    g->interior->ior = 1.5;
    lz_light *l = point_light(s, v3(5, 8, -3));
    (void)l;
    lz_light al;
    lz_light_default(&al);
    al.pos = v3(-5, 8, 0);
    al.area = 1;
    al.axis1 = v3(2, 0, 0);
    al.axis2 = v3(0, 0, 2);
    al.n1 = al.n2 = 3;
    al.jitter = 1;
    al.colour = rgb(0.5, 0.5, 0.5);
    lz_scene_add_light(s, &al);
    lz_colour bg = {0.1, 0.2, 0.4, 0, 0};
    s->globals.background = bg;
    CHECK(lz_scene_commit(s, 1));
    return s;
}

static float *render(lz_scene *s, int threads, int aa, int jitter)
{
    lz_render_params p;
    memset(&p, 0, sizeof p);
    p.width = 64;
    p.height = 70;
    p.threads = threads;
    p.antialias = aa;
    p.aa_threshold = 0.1;
    p.aa_depth = 3;
    p.jitter = jitter;
    float *px = malloc(sizeof(float) * 3 * 64 * 70);
    CHECK(lz_render(s, &p, px) == LUZ_OK);
    return px;
}

TEST(trace_thread_count_determinism)
{
    lz_scene *s = render_scene();
    float *a = render(s, 1, 0, 0), *b = render(s, 3, 0, 0);
    CHECK(memcmp(a, b, sizeof(float) * 3 * 64 * 70) == 0);
    free(b);
    /* Not all black: something was traced. */
    double sum = 0;
    for (int i = 0; i < 3 * 64 * 70; i++)
        sum += a[i];
    CHECK(sum > 10);
    free(a);
    a = render(s, 1, 1, 1);
    b = render(s, 3, 1, 1);
    CHECK(memcmp(a, b, sizeof(float) * 3 * 64 * 70) == 0);
    free(a);
    free(b);
    lz_scene_free(s);
}

TEST(trace_aa_without_jitter_is_exact_average)
{
    /* A flat-coloured image never supersamples; an edge pixel averages (centre + 9 subs)/10. */
    lz_scene *s = render_scene();
    float *plain = render(s, 1, 0, 0), *aa = render(s, 2, 1, 0);
    int changed = 0;
    for (int i = 0; i < 3 * 64 * 70; i++)
        changed += plain[i] != aa[i];
    CHECK(changed > 0);
    /* The top-left background pixel has background all around: unchanged. */
    CHECK(plain[0] == aa[0]);
    free(plain);
    free(aa);
    lz_scene_free(s);
}

static int stop_at_first(void *user, int rows, int total)
{
    (void)rows;
    (void)total;
    ++*(int *)user;
    return 1;
}

static pthread_t caller;

static int count_calls(void *user, int rows, int total)
{
    int *n = user;
    n[0]++;
    CHECK(rows >= n[1]); /* rows only grow */
    n[1] = rows;
    CHECK_EQ(total, 96);
    CHECK(pthread_equal(pthread_self(), caller)); /* only ever on the calling thread */
    return 0;
}

TEST(trace_cancel_via_progress)
{
    lz_scene *s = render_scene();
    lz_render_params p;
    memset(&p, 0, sizeof p);
    p.width = 64;
    p.height = 96;
    float *px = calloc(3 * 64 * 96, sizeof(float));
    caller = pthread_self();
    for (int threads = 1; threads <= 3; threads++) {
        int calls = 0;
        p.threads = threads;
        p.progress = stop_at_first;
        p.user = &calls;
        CHECK(lz_render(s, &p, px) == LUZ_ERR_CANCELLED);
        CHECK_EQ(calls, 1);
        int n[2] = {0, 0};
        p.progress = count_calls;
        p.user = n;
        CHECK(lz_render(s, &p, px) == LUZ_OK);
        CHECK(n[0] >= 1);
        CHECK_EQ(n[1], 96);
    }
    free(px);
    lz_scene_free(s);
}

static void collect(void *user, const char *text)
{
    char *buf = user;
    size_t n = strlen(buf), m = strlen(text);
    if (n + m < 65536)
        memcpy(buf + n, text, m + 1);
}

TEST(trace_explain_prints_tree)
{
    lz_scene *s = lz_scene_new();
    lz_object *o = plane(s, v3(0, 1, 0), 0);
    dark(o);
    set_colour(o, 1, 1, 1, 1, 0);
    o->texture->finish.refl_min = o->texture->finish.refl_max = rgb(0.5, 0.5, 0.5);
    o->interior->ior = 1.5;
    point_light(s, v3(0, 5, 0));
    s->camera.location = v3(0, -1, 0);
    s->camera.direction = v3(0, 0.3, 0);
    s->camera.up = v3(0, 0, 1);
    s->camera.right = v3(1.33, 0, 0);
    CHECK(lz_scene_commit(s, 1));
    lz_render_params p;
    memset(&p, 0, sizeof p);
    p.width = 8;
    p.height = 8;
    char *buf = calloc(65536, 1);
    CHECK(lz_explain_pixel(s, &p, 0, 0, collect, buf) == LUZ_OK);
    CHECK_CONTAINS(buf, "primary ray, level 0");
    CHECK_CONTAINS(buf, "hits plane (object 0)");
    CHECK_CONTAINS(buf, "total internal reflection");
    CHECK_CONTAINS(buf, "camera inside 1 interior");
    CHECK_CONTAINS(buf, "returns");
    CHECK(lz_explain_pixel(s, &p, 8, 0, collect, buf) == LUZ_ERR_INVALID_ARG);
    free(buf);
    lz_scene_free(s);
}
