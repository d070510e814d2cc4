/* SPDX-License-Identifier: MIT */
/*
 * test_parser.c - the parser's values: small scenes parsed from strings and
 * the resulting scene structs checked against hand-computed numbers
 * (povray-semantics.md sections 1, 2, 3, 5, 7, 9).  Errors are in
 * parser_errors.c, directives and macros in parser_directives.c.
 */
#include <math.h>

#include "parser_util.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

TEST(parser_sphere_and_colour)
{
    pt_result r;
    pt_parse(&r, "sphere { <1, 2, 3>, 4 pigment { rgb <0.1, 0.2, 0.3> } }");
    PT_OK(&r);
    CHECK_EQ(r.s->nobjects, 1);
    lz_object *o = r.s->objects[0];
    CHECK_EQ(o->shape, LZ_SHAPE_SPHERE);
    CHECK_NEAR(o->u.sphere.centre.x, 1, 0);
    CHECK_NEAR(o->u.sphere.centre.z, 3, 0);
    CHECK_NEAR(o->u.sphere.radius, 4, 0);
    CHECK_EQ(o->has_xform, 0);
    CHECK(o->texture != NULL);
    /* colours are stored rounded to float (section 3) */
    CHECK(o->texture->pigment.colour[0].r == (double)0.1f);
    CHECK(o->texture->pigment.colour[0].g == (double)0.2f);
    CHECK(o->texture->pigment.colour[0].b == (double)0.3f);
    CHECK_NEAR(o->pos.line, 1, 0);
    CHECK_NEAR(o->pos.col, 1, 0);
    pt_free(&r);
}

TEST(parser_colour_forms)
{
    pt_result r;
    pt_parse(&r, "#declare White = rgb 1;\n"
                 "#declare C1 = color red 0.8 green 0.5 blue 0.25;\n"
                 "#declare C2 = White * 0.4;\n"
                 "#declare C3 = rgbf <0.5, 0.5, 0.5, 0.25>;\n"
                 "#declare C4 = rgbt <1, 1, 1, 0.75>;\n"
                 "#declare C5 = rgbft <1, 0.5, 0.25, 0.125, 0.0625>;\n"
                 "sphere { 0, C1.red } sphere { 0, C1.green } sphere { 0, C1.blue }\n"
                 "sphere { 0, C2.green } sphere { 0, C2.filter } sphere { 0, C3.filter }\n"
                 "sphere { 0, C4.transmit } sphere { 0, C5.t } sphere { 0, C5.transmit }\n"
                 "sphere { 0, 1 pigment { colour C5 filter 0.5 } }\n");
    PT_OK(&r);
    CHECK_NEAR(pt_radius(&r, 0), 0.8, 1e-15);
    CHECK_NEAR(pt_radius(&r, 1), 0.5, 1e-15);
    CHECK_NEAR(pt_radius(&r, 2), 0.25, 1e-15);
    CHECK_NEAR(pt_radius(&r, 3), 0.4, 1e-15);
    CHECK_NEAR(pt_radius(&r, 4), 0, 0);
    CHECK_NEAR(pt_radius(&r, 5), 0.25, 0);
    CHECK_NEAR(pt_radius(&r, 6), 0.75, 0);
    CHECK_NEAR(pt_radius(&r, 7), 0.125, 0);
    CHECK_NEAR(pt_radius(&r, 8), 0.0625, 0);
    lz_colour c = r.s->objects[9]->texture->pigment.colour[0];
    CHECK_NEAR(c.r, 1, 0);
    CHECK_NEAR(c.g, 0.5, 0);
    CHECK_NEAR(c.f, 0.5, 0);
    CHECK_NEAR(c.t, 0.0625, 0);
    pt_free(&r);
}

TEST(parser_expressions)
{
    pt_result r;
    pt_parse(&r, "sphere { 0, 1 + 2 * 3 - 4 / 2 }\n"          /* 5 */
                 "sphere { 0, -2 * -3 }\n"                     /* 6 */
                 "sphere { 0, (1 < 2) + (2 <= 2) + (3 = 3) + (1 != 1) }\n" /* 3 */
                 "sphere { 0, (1 & 0) + (1 | 0) + !0 }\n"      /* 2 */
                 "sphere { 0, 1 > 2 ? 10 : 20 }\n"              /* 20 */
                 "sphere { 0, vlength(<3, 4, 0>) }\n"           /* 5 */
                 "sphere { 0, vdot(x, <2, 3, 4>) + vcross(x, y).z }\n" /* 3 */
                 "sphere { 0, sqrt(16) + pow(2, 3) + abs(-1) }\n" /* 13 */
                 "sphere { 0, min(3, 1, 2) + max(3, 1, 2) }\n"  /* 4 */
                 "sphere { 0, floor(2.5) + ceil(2.5) + int(-2.5) + mod(7, 3) }\n" /* 2+3-2+1 = 4 */
                 "sphere { 0, select(-1, 10, 20) + select(1, 10, 20) }\n" /* 30 */
                 "sphere { 0, degrees(pi) + radians(180) }\n"    /* 180 + pi */
                 "sphere { 0, vrotate(x, <0, 0, 90>).y }\n"      /* 1 */
                 "sphere { 0, vnormalize(<0, 0, 5>).z + (2 * <1, 2, 3>).y }\n" /* 5 */
                 "sphere { 0, atan2(1, 1) * 4 + log(100) + ln(exp(1)) }\n" /* pi + 2 + 1 */
                 "sphere { 0, vaxis_rotate(y, x, 90).z }\n"      /* y about x by 90: z = 1 */
                 "sphere { 0, strlen(concat(\"ab\", str(1.5, 0, 1), chr(65))) }\n" /* "ab1.5A" 6 */
                 "sphere { 0, true + yes + on + false + no + off }\n"); /* 3 */
    PT_OK(&r);
    double want[] = { 5, 6, 3, 2, 20, 5, 3, 13, 4, 4, 30, 180 + M_PI, 1, 5, M_PI + 3, 1, 6, 3 };
    CHECK_EQ(r.s->nobjects, sizeof want / sizeof want[0]);
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
        CHECK_NEAR(pt_radius(&r, i), want[i], 1e-12);
    pt_free(&r);
}

TEST(parser_vector_promotion)
{
    pt_result r;
    pt_parse(&r, "#declare V = <1, 2, 3> + 1;\n"
                 "#declare W = <1, 2> * <3, 4>;\n"
                 "#declare F = <1, 2, 3, 4, 5>;\n"
                 "sphere { V, V.z } sphere { 0, W.u + W.v } sphere { 0, F.t + F.transmit }\n"
                 "box { -1, <1, 2, 3> }\n");
    PT_OK(&r);
    CHECK_NEAR(r.s->objects[0]->u.sphere.centre.x, 2, 0);
    CHECK_NEAR(pt_radius(&r, 0), 4, 0);
    CHECK_NEAR(pt_radius(&r, 1), 11, 0);
    CHECK_NEAR(pt_radius(&r, 2), 9, 0);
    CHECK_NEAR(r.s->objects[3]->u.box.lo.y, -1, 0);
    CHECK_NEAR(r.s->objects[3]->u.box.hi.z, 3, 0);
    pt_free(&r);
}

/* ---- camera (section 1) ---- */

TEST(parser_camera_look_at)
{
    pt_result r;
    pt_parse(&r, "camera { location <0, 2, -5> look_at <0, 0, 0> right x*4/3 }");
    PT_OK(&r);
    lz_camera *c = &r.s->camera;
    double s29 = sqrt(29.0);
    CHECK_NEAR(c->location.y, 2, 0);
    /* D = (0,-2,5)/sqrt29, R = sky x D = x, U = D x R = (0,5,2)/sqrt29 */
    CHECK_NEAR(c->direction.x, 0, 1e-15);
    CHECK_NEAR(c->direction.y, -2 / s29, 1e-15);
    CHECK_NEAR(c->direction.z, 5 / s29, 1e-15);
    CHECK_NEAR(c->right.x, 4.0 / 3.0, 1e-15);
    CHECK_NEAR(c->right.y, 0, 1e-15);
    CHECK_NEAR(c->right.z, 0, 1e-15);
    CHECK_NEAR(c->up.x, 0, 1e-15);
    CHECK_NEAR(c->up.y, 5 / s29, 1e-15);
    CHECK_NEAR(c->up.z, 2 / s29, 1e-15);
    pt_free(&r);
}

TEST(parser_camera_fixed_order)
{
    /* Written backwards: POV-Ray still applies right, direction, angle, up,
     * sky, location, look_at. */
    pt_result r;
    pt_parse(&r, "camera { look_at <1, 0, 1> location <0, 0, 0> angle 90 direction 2*z right x*2 }");
    PT_OK(&r);
    lz_camera *c = &r.s->camera;
    /* angle 90 with |right| 2: |direction| = 2/(2 tan 45) = 1; then look_at
     * turns it to (1,0,1)/sqrt2 keeping the length 1. */
    double h = sqrt(0.5);
    CHECK_NEAR(c->direction.x, h, 1e-15);
    CHECK_NEAR(c->direction.z, h, 1e-15);
    /* R = y x D = (D.z, 0, -D.x) normalised = (h, 0, -h), length 2 */
    CHECK_NEAR(c->right.x, 2 * h, 1e-15);
    CHECK_NEAR(c->right.z, -2 * h, 1e-15);
    CHECK_NEAR(c->up.y, 1, 1e-15);
    pt_free(&r);
}

TEST(parser_camera_left_handed_right_and_sky)
{
    pt_result r;
    pt_parse(&r, "camera { right -x*4/3 location <0, 0, -1> look_at 0 }\n"
                 "#declare C = camera { sky <1, 0, 0> look_at <0, 0, 1> }\n"
                 "camera { C translate <1, 2, 3> }\n");
    PT_OK(&r);
    lz_camera *c = &r.s->camera; /* the last camera wins */
    /* sky x: R = x cross z = (0,-1,0); U = D x R = z x (0,-1,0) = (1,0,0) */
    CHECK_NEAR(c->right.y, -1.33, 1e-15);
    CHECK_NEAR(c->up.x, 1, 1e-15);
    CHECK_NEAR(c->location.x, 1, 0);
    CHECK_NEAR(c->location.z, 3, 0);
    CHECK_NEAR(c->direction.z, 1, 0);
    pt_free(&r);

    pt_parse(&r, "camera { right -x*4/3 location <0, 0, -1> look_at <0, 0, 5> }");
    PT_OK(&r);
    /* h = (up x dir).right = (y x z).(-x) = -1.33 < 0: right stays -x */
    CHECK_NEAR(r.s->camera.right.x, -4.0 / 3.0, 1e-15);
    pt_free(&r);
}

/* ---- finish (section 2) ---- */

TEST(parser_finish_storage)
{
    pt_result r;
    pt_parse(&r, "sphere { 0, 1 finish { ambient 0.2 diffuse 0.5, 0.25 brilliance 2 phong 0.5 "
                 "phong_size 20 specular 0.4 roughness 0.05 metallic emission rgb <0.1, 0.2, 0.3> "
                 "reflection 0.3 conserve_energy } }\n"
                 "sphere { 0, 1 finish { reflection { 0.1, 0.9 fresnel on falloff 2 exponent 2 "
                 "metallic 0.5 } } }\n"
                 "sphere { 0, 1 finish { reflection { rgb <0.5, 0.6, 0.7> fresnel } metallic 0.25 } }\n"
                 "sphere { 0, 1 finish { reflection { 0.4 } ambient rgb <0.1, 0.2, 0.3> } }\n"
                 "sphere { 0, 1 finish { brilliance 3 diffuse albedo 0.5 phong_size 9 phong albedo 1 "
                 "roughness 0.5 specular albedo 1 } }\n");
    PT_OK(&r);
    lz_finish *f = &r.s->objects[0]->texture->finish;
    CHECK(f->ambient.r == (double)0.2f && f->ambient.b == (double)0.2f);
    CHECK(f->diffuse == (double)0.5f);
    CHECK(f->diffuse_back == (double)0.25f);
    CHECK_NEAR(f->brilliance, 2, 0);
    CHECK_NEAR(f->phong_size, 20, 0);
    CHECK_NEAR(f->roughness_exp, 20, 1e-5); /* stored as 1/roughness */
    CHECK_NEAR(f->metallic, 1, 0);           /* metallic alone = 1 */
    CHECK(f->emission.g == (double)0.2f);
    CHECK(f->refl_min.r == (double)0.3f && f->refl_max.r == (double)0.3f);
    CHECK_EQ(f->refl_fresnel, 0);
    CHECK_EQ(f->conserve_energy, 1);

    f = &r.s->objects[1]->texture->finish;
    CHECK(f->refl_min.g == (double)0.1f);
    CHECK(f->refl_max.g == (double)0.9f);
    CHECK_EQ(f->refl_fresnel, 1);
    CHECK_NEAR(f->refl_falloff, 2, 0);
    CHECK_NEAR(f->refl_inv_exponent, 0.5, 0); /* stored as 1/exponent */
    CHECK_NEAR(f->refl_metallic, 0.5, 0);
    CHECK_NEAR(f->diffuse, 0.6, 1e-7);         /* defaults kept */
    CHECK_NEAR(f->ambient.r, 0.1, 1e-7);

    f = &r.s->objects[2]->texture->finish;
    /* fresnel with one colour: min 0, max the colour */
    CHECK_NEAR(f->refl_min.r, 0, 0);
    CHECK(f->refl_max.b == (double)0.7f);
    CHECK_NEAR(f->metallic, 0.25, 0);

    f = &r.s->objects[3]->texture->finish;
    CHECK(f->refl_min.r == (double)0.4f && f->refl_max.r == (double)0.4f);
    CHECK(f->ambient.b == (double)0.3f);

    f = &r.s->objects[4]->texture->finish;
    CHECK_NEAR(f->diffuse, 0.5 * (3 + 1) / 2.0, 1e-7);     /* (brilliance+1)/2 */
    CHECK_NEAR(f->phong, 1 * (9 + 1) / 2.0, 1e-6);         /* (phong_size+1)/2 */
    /* k = 1/0.5 = 2: (k+2)/(4(2-2^-1)) = 4/6 */
    CHECK_NEAR(f->specular, 4.0 / 6.0, 1e-7);
    pt_free(&r);
}

TEST(parser_declared_finish_and_texture)
{
    pt_result r;
    pt_parse(&r, "#declare F = finish { phong 1 phong_size 200 }\n"
                 "#declare T = texture { pigment { rgb <1, 0, 0> } finish { F } }\n"
                 "sphere { 0, 1 texture { T finish { diffuse 0.9 } } }\n"
                 "sphere { 0, 1 texture { T } pigment { rgb 0.5 } }\n"
                 "sphere { 0, 1 interior { ior 1.5 fade_distance 2 fade_power 3 fade_colour rgb 0.5 } }\n");
    PT_OK(&r);
    lz_texture *t = r.s->objects[0]->texture;
    CHECK_NEAR(t->finish.phong, 1, 0);
    CHECK_NEAR(t->finish.phong_size, 200, 0);
    CHECK(t->finish.diffuse == (double)0.9f);
    CHECK_NEAR(t->pigment.colour[0].r, 1, 0);
    t = r.s->objects[1]->texture;
    CHECK_NEAR(t->pigment.colour[0].g, 0.5, 0);
    CHECK_NEAR(t->finish.phong, 1, 0);
    lz_interior *in = r.s->objects[2]->interior;
    CHECK(in != NULL);
    CHECK_NEAR(in->ior, 1.5, 0);
    CHECK_NEAR(in->fade_distance, 2, 0);
    CHECK_NEAR(in->fade_power, 3, 0);
    CHECK_NEAR(in->fade_colour.g, 0.5, 0);
    pt_free(&r);
}

TEST(parser_checker)
{
    pt_result r;
    pt_parse(&r, "plane { y, -1 pigment { checker } }\n"
                 "plane { y, -1 pigment { checker rgb <1, 0, 0>, rgb <0, 0, 0> scale 0.5 } }\n"
                 "plane { y, -1 pigment { checker color rgb 1 } }\n");
    PT_OK(&r);
    lz_pigment *p = &r.s->objects[0]->texture->pigment;
    /* POV-Ray's default checker colours: blue then green */
    CHECK_EQ(p->kind, LZ_PIGMENT_CHECKER);
    CHECK_NEAR(p->colour[0].b, 1, 0);
    CHECK_NEAR(p->colour[1].g, 1, 0);
    p = &r.s->objects[1]->texture->pigment;
    CHECK_NEAR(p->colour[0].r, 1, 0);
    CHECK_NEAR(p->colour[1].r, 0, 0);
    lz_vec3 q = lz_xform_point(&p->pattern, v3(1, 1, 1));
    CHECK_NEAR(q.x, 0.5, 0);
    p = &r.s->objects[2]->texture->pigment;
    CHECK_NEAR(p->colour[0].g, 1, 0);
    CHECK_NEAR(p->colour[1].g, 1, 0); /* second stays the default green */
    CHECK_NEAR(p->colour[1].r, 0, 0);
    pt_free(&r);
}

/* ---- transforms (section 9) ---- */

TEST(parser_transform_order_and_texture)
{
    pt_result r;
    pt_parse(&r, "sphere { 0, 1 pigment { checker scale 2 } translate x }\n"
                 "sphere { 0, 1 translate x pigment { checker scale 2 } }\n"
                 "sphere { 0, 1 scale <1, 2, 3> rotate z*90 translate <0, 0, 5> }\n"
                 "sphere { 0, 1 texture { pigment { checker } scale 3 } rotate y*90 }\n"
                 "sphere { 0, 1 matrix <1,0,0, 0,1,0, 0,0,1, 4,5,6> scale 2 inverse }\n");
    PT_OK(&r);
    /* pattern = pigment's scale, then the object's translate */
    lz_vec3 q = lz_xform_point(&r.s->objects[0]->texture->pigment.pattern, v3(1, 0, 0));
    CHECK_NEAR(q.x, 3, 1e-15);
    /* a pigment given after the translate is not moved by it */
    q = lz_xform_point(&r.s->objects[1]->texture->pigment.pattern, v3(1, 0, 0));
    CHECK_NEAR(q.x, 2, 1e-15);
    lz_object *o = r.s->objects[2];
    CHECK_EQ(o->has_xform, 1);
    /* (1,1,1) scaled (1,2,3), rotated 90 about z: (x,y) -> (-y, x), then +5 z */
    q = lz_xform_point(&o->xform, v3(1, 1, 1));
    CHECK_NEAR(q.x, -2, 1e-15);
    CHECK_NEAR(q.y, 1, 1e-15);
    CHECK_NEAR(q.z, 8, 1e-15);
    CHECK_NEAR(o->u.sphere.radius, 1, 0); /* parameters stay untransformed */
    q = lz_xform_point(&r.s->objects[3]->texture->pigment.pattern, v3(1, 0, 0));
    CHECK_NEAR(q.x, 0, 1e-15); /* scale 3 then rotate y 90: x -> -z */
    CHECK_NEAR(q.z, -3, 1e-15);
    o = r.s->objects[4];
    q = lz_xform_point(&o->xform, v3(0, 0, 0));
    CHECK_NEAR(q.x, 8, 1e-15);
    CHECK(o->flags & LZ_OBJ_INVERSE);
    pt_free(&r);
}

TEST(parser_declared_transform)
{
    pt_result r;
    pt_parse(&r, "#declare T = transform { scale 2 translate x }\n"
                 "sphere { 0, 1 transform T }\n"
                 "sphere { 0, 1 transform { T inverse } }\n");
    PT_OK(&r);
    lz_vec3 q = lz_xform_point(&r.s->objects[0]->xform, v3(1, 0, 0));
    CHECK_NEAR(q.x, 3, 1e-15);
    q = lz_xform_point(&r.s->objects[1]->xform, v3(3, 0, 0));
    CHECK_NEAR(q.x, 1, 1e-15);
    pt_free(&r);
}

/* ---- shapes ---- */

TEST(parser_shapes)
{
    pt_result r;
    pt_parse(&r, "plane { <0, 2, 0>, 3 }\n"
                 "box { <1, 5, -1>, <-1, 2, 4> }\n"
                 "cylinder { 0, y*2, 0.5 open }\n"
                 "cone { 0, 1, y, 0.5 }\n"
                 "disc { <1, 0, 0>, <0, 0, 3>, 2, 0.5 }\n"
                 "triangle { <0,0,0>, <1,0,0>, <0,1,0> }\n"
                 "smooth_triangle { <0,0,0>, <0,0,2>, <1,0,0>, <0,3,0>, <0,1,0>, <4,0,0> }\n");
    PT_OK(&r);
    CHECK_EQ(r.s->nobjects, 7);
    lz_object *o = r.s->objects[0];
    CHECK_NEAR(o->u.plane.normal.y, 1, 0);
    CHECK_NEAR(o->u.plane.d, 3, 0); /* not divided by |n| */
    o = r.s->objects[1];
    CHECK_NEAR(o->u.box.lo.x, -1, 0);
    CHECK_NEAR(o->u.box.lo.y, 2, 0);
    CHECK_NEAR(o->u.box.hi.y, 5, 0);
    CHECK_NEAR(o->u.box.hi.z, 4, 0);
    o = r.s->objects[2];
    CHECK_EQ(o->shape, LZ_SHAPE_CONE);
    CHECK_NEAR(o->u.cone.ra, 0.5, 0);
    CHECK_NEAR(o->u.cone.rb, 0.5, 0);
    CHECK_EQ(o->u.cone.open, 1);
    o = r.s->objects[3];
    CHECK_NEAR(o->u.cone.ra, 1, 0);
    CHECK_NEAR(o->u.cone.rb, 0.5, 0);
    CHECK_NEAR(o->u.cone.b.y, 1, 0);
    CHECK_EQ(o->u.cone.open, 0);
    o = r.s->objects[4];
    CHECK_NEAR(o->u.disc.normal.z, 1, 0);
    CHECK_NEAR(o->u.disc.radius, 2, 0);
    CHECK_NEAR(o->u.disc.hole, 0.5, 0);
    o = r.s->objects[5];
    CHECK_EQ(o->u.tri.smooth, 0);
    CHECK_NEAR(o->u.tri.p[1].x, 1, 0);
    o = r.s->objects[6];
    CHECK_EQ(o->u.tri.smooth, 1);
    CHECK_NEAR(o->u.tri.n[0].z, 1, 0); /* normalised at parse */
    CHECK_NEAR(o->u.tri.n[1].y, 1, 0);
    CHECK_NEAR(o->u.tri.n[2].x, 1, 0);
    pt_free(&r);
}

TEST(parser_union_flattening)
{
    pt_result r;
    pt_parse(&r, "union {\n"
                 "  sphere { 0, 1 }\n"
                 "  sphere { 0, 2 pigment { rgb <1, 0, 0> } }\n"
                 "  union { sphere { 0, 3 } pigment { rgb <0, 1, 0> } }\n"
                 "  pigment { rgb <0, 0, 1> }\n"
                 "  translate y no_shadow\n"
                 "}\n");
    PT_OK(&r);
    CHECK_EQ(r.s->nobjects, 3);
    for (int i = 0; i < 3; i++) {
        lz_object *o = r.s->objects[i];
        CHECK_EQ(o->has_xform, 1);
        CHECK(o->flags & LZ_OBJ_NO_SHADOW);
        lz_vec3 q = lz_xform_point(&o->xform, v3(0, 0, 0));
        CHECK_NEAR(q.y, 1, 0);
        CHECK(o->texture != NULL);
    }
    CHECK_NEAR(r.s->objects[0]->texture->pigment.colour[0].b, 1, 0); /* the union's */
    CHECK_NEAR(r.s->objects[1]->texture->pigment.colour[0].r, 1, 0); /* its own */
    CHECK_NEAR(r.s->objects[2]->texture->pigment.colour[0].g, 1, 0); /* inner union's */
    pt_free(&r);
}

TEST(parser_object_instances)
{
    pt_result r;
    pt_parse(&r, "#declare S = sphere { 0, 1 pigment { checker } }\n"
                 "object { S translate x }\n"
                 "object { S scale 2 }\n"
                 "#declare L = light_source { <1, 2, 3> rgb 1 }\n"
                 "object { L translate x }\n");
    PT_OK(&r);
    CHECK_EQ(r.s->nobjects, 2);
    CHECK_EQ(r.s->nlights, 1);
    lz_vec3 q = lz_xform_point(&r.s->objects[0]->xform, v3(0, 0, 0));
    CHECK_NEAR(q.x, 1, 0);
    q = lz_xform_point(&r.s->objects[1]->texture->pigment.pattern, v3(1, 0, 0));
    CHECK_NEAR(q.x, 2, 0); /* the object's scale also scales its texture */
    q = lz_xform_point(&r.s->objects[0]->texture->pigment.pattern, v3(1, 0, 0));
    CHECK_NEAR(q.x, 2, 0); /* the first instance is unaffected by the second */
    CHECK_NEAR(r.s->lights[0].pos.x, 2, 0);
    pt_free(&r);

    /* an opaque texture over an existing one replaces it (POV-Ray's top layer hides the rest) */
    pt_parse(&r, "#declare S = sphere { 0, 1 texture { pigment { rgbt 0.5 } } }\n"
                 "object { S texture { pigment { rgb <0, 1, 0> } } }\n");
    PT_OK(&r);
    CHECK_NEAR(r.s->objects[0]->texture->pigment.colour[0].g, 1, 0);
    CHECK_NEAR(r.s->objects[0]->texture->pigment.colour[0].t, 0, 0);
    pt_free(&r);
}

/* ---- meshes ---- */

TEST(parser_mesh2_shared)
{
    pt_result r;
    pt_parse(&r, "#declare M = mesh2 {\n"
                 "  vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0>, <0.1,0.2,0.3> }\n"
                 "  normal_vectors { 4, <0,0,2>, <0,0,1>, <0,0,1>, <1,0,0> }\n"
                 "  face_indices { 2, <0,1,2>, <1,2,3> }\n"
                 "}\n"
                 "object { M }\n"
                 "object { M translate x pigment { rgb 1 } }\n");
    PT_OK(&r);
    CHECK_EQ(r.s->nobjects, 2);
    lz_mesh *m = r.s->objects[0]->u.mesh.mesh;
    CHECK(m == r.s->objects[1]->u.mesh.mesh); /* shared, not copied */
    CHECK_EQ(m->refcount, 2);
    CHECK_EQ(m->nverts, 4);
    CHECK_EQ(m->ntris, 2);
    CHECK(m->verts[9] == 0.1f); /* stored as float */
    CHECK(m->verts[11] == 0.3f);
    CHECK(m->normals[2] == 1.0f); /* normalised */
    /* same counts and no normal_indices: normal indices = face indices */
    CHECK(m->ntris_idx != NULL);
    CHECK_EQ(m->ntris_idx[3], 1);
    CHECK_EQ(m->ntris_idx[5], 3);
    CHECK_EQ(m->flat[0], 1); /* three equal normals after normalising */
    CHECK_EQ(m->flat[1], 0);
    CHECK_EQ(r.s->objects[0]->has_xform, 0);
    CHECK_EQ(r.s->objects[1]->has_xform, 1);
    pt_free(&r);
}

TEST(parser_mesh2_normal_indices_and_inside)
{
    pt_result r;
    pt_parse(&r, "mesh2 {\n"
                 "  vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n"
                 "  normal_vectors { 2, <0,0,1>, <0,1,0> }\n"
                 "  uv_vectors { 3, <0,0>, <1,0>, <0,1> }\n"
                 "  face_indices { 1, <0,1,2> }\n"
                 "  normal_indices { 1, <0,0,1> }\n"
                 "  inside_vector y\n"
                 "}\n");
    PT_OK(&r);
    lz_object *o = r.s->objects[0];
    lz_mesh *m = o->u.mesh.mesh;
    CHECK_EQ(m->nnormals, 2);
    CHECK_EQ(m->ntris_idx[2], 1);
    CHECK_EQ(m->flat[0], 0);
    CHECK_EQ(o->u.mesh.has_inside, 1);
    CHECK_NEAR(o->u.mesh.inside_vector.y, 1, 0);
    pt_free(&r);
}

TEST(parser_mesh_triangles)
{
    pt_result r;
    pt_parse(&r, "mesh {\n"
                 "  triangle { <0,0,0>, <1,0,0>, <0,1,0> }\n"
                 "  smooth_triangle { <0,0,0>, <0,0,3>, <1,0,0>, <0,1,0>, <0,1,0>, <1,0,0> }\n"
                 "  triangle { <0,0,0>, <1,0,0>, <2,0,0> }\n" /* degenerate: dropped */
                 "}\n");
    CHECK_EQ(r.st, LUZ_OK);
    lz_mesh *m = r.s->objects[0]->u.mesh.mesh;
    CHECK_EQ(m->ntris, 2);
    CHECK_EQ(m->flat[0], 1);
    CHECK_EQ(m->flat[1], 0);
    CHECK(m->normals[2] == 1.0f);
    CHECK_CONTAINS(r.all, "t.pov:4:3: warning: degenerate triangle");
    pt_free(&r);
}

/* ---- lights and globals (sections 5, 7) ---- */

TEST(parser_lights)
{
    pt_result r;
    pt_parse(&r, "light_source { <0, 10, 0> color rgb <1, 0.5, 0.25> spotlight point_at <0, 0, 1> "
                 "radius 10 falloff 20 tightness 5 fade_distance 3 fade_power 2 }\n"
                 "light_source { <1, 2, 3>, rgb 1 parallel point_at 0 shadowless }\n"
                 "light_source { <0, 0, 0> rgb 1 area_light x*2, z*4, 3, 5 adaptive 1 jitter "
                 "circular orient translate y }\n");
    PT_OK(&r);
    CHECK_EQ(r.s->nlights, 3);
    lz_light *l = &r.s->lights[0];
    CHECK_EQ(l->kind, LZ_LIGHT_SPOT);
    CHECK_NEAR(l->colour.g, 0.5, 0);
    CHECK_NEAR(l->point_at.z, 1, 0);
    CHECK_NEAR(l->radius_deg, 10, 0);
    CHECK_NEAR(l->falloff_deg, 20, 0);
    CHECK_NEAR(l->tightness, 5, 0);
    CHECK_NEAR(l->fade_distance, 3, 0);
    CHECK_NEAR(l->fade_power, 2, 0);
    l = &r.s->lights[1];
    CHECK_EQ(l->kind, LZ_LIGHT_PARALLEL);
    CHECK_EQ(l->parallel, 1);
    CHECK_EQ(l->shadowless, 1);
    l = &r.s->lights[2];
    CHECK_EQ(l->area, 1);
    CHECK_EQ(l->n1, 3);
    CHECK_EQ(l->n2, 5);
    CHECK_NEAR(l->axis2.z, 4, 0);
    CHECK_EQ(l->adaptive, 1);
    CHECK(l->jitter && l->circular && l->orient);
    CHECK_NEAR(l->pos.y, 1, 0);
    CHECK_NEAR(l->point_at.y, 1, 0); /* transforms move point_at too */
    pt_free(&r);
}

TEST(parser_globals_and_background)
{
    pt_result r;
    pt_parse(&r, "global_settings { max_trace_level 300 adc_bailout 0.01 assumed_gamma 1.0 "
                 "ambient_light rgb <0.5, 0.25, 1> charset utf8 noise_generator 2 }\n"
                 "background { color rgbt <0.1, 0.2, 0.3, 0.5> }\n");
    PT_OK(&r);
    CHECK_EQ(r.s->globals.max_trace_level, 256);
    CHECK_NEAR(r.s->globals.adc_bailout, 0.01, 0);
    CHECK_NEAR(r.s->globals.ambient_light.g, 0.25, 0);
    CHECK(r.s->globals.background.b == (double)0.3f);
    CHECK_NEAR(r.s->globals.background.t, 0.5, 0);
    pt_free(&r);
    pt_parse(&r, "global_settings { max_trace_level 0 }");
    PT_OK(&r);
    CHECK_EQ(r.s->globals.max_trace_level, 1);
    pt_free(&r);
}

/* ---- POV-Ray's own include files ---- */

#define POV_INC "/usr/share/povray-3.7/include"

TEST(parser_povray_includes)
{
    FILE *f = fopen(POV_INC "/colors.inc", "r");
    if (!f) {
        printf("  (skipped: %s is missing)\n", POV_INC);
        return;
    }
    fclose(f);
    pt_result r;
    r.s = lz_scene_new();
    lz_diag_init(&r.d);
    lz_parse_opts o;
    memset(&o, 0, sizeof o);
    r.st = lz_parse_string(r.s,
                           "#version 3.7;\n"
                           "#include \"colors.inc\"\n#include \"finish.inc\"\n"
                           "#include \"metals.inc\"\n#include \"golds.inc\"\n"
                           "sphere { 0, version }\n"
                           "sphere { 0, 1 pigment { Orange } finish { Shiny } }\n"
                           "sphere { 0, 1 texture { T_Gold_1A } }\n"
                           "sphere { 0, 1 pigment { Gray40 } finish { F_MetalA } }\n"
                           "#declare C = CHSL2RGB(<240, 1, 0.5, 0, 0>);\n"
                           "sphere { 0, C.blue + C.red * 10 }\n",
                           "t.pov", &o, &r.d);
    pt_collect(&r);
    PT_OK(&r);
    CHECK_NEAR(pt_radius(&r, 0), 3.7, 1e-12); /* the includes restore #version */
    lz_texture *t = r.s->objects[1]->texture;
    CHECK_NEAR(t->pigment.colour[0].r, 1, 0);
    CHECK_NEAR(t->pigment.colour[0].g, 0.5, 0);
    CHECK_NEAR(t->finish.specular, 1, 0);
    CHECK_NEAR(t->finish.roughness_exp, 1000, 0.01);
    t = r.s->objects[2]->texture; /* golds.inc: P_Gold1 = <1, 0.675, 0.175> */
    CHECK_NEAR(t->pigment.colour[0].g, 0.675, 1e-7);
    CHECK_NEAR(t->finish.ambient.r, 0.22, 1e-7); /* P_Gold1*0.12 + 0.1 */
    CHECK_NEAR(t->finish.metallic, 1, 0);
    CHECK_NEAR(t->finish.roughness_exp, 20, 1e-4);
    t = r.s->objects[3]->texture; /* metals.inc's F_MetalA (declared after golds.inc's) */
    CHECK_NEAR(t->pigment.colour[0].r, 0.4, 1e-7);
    CHECK_NEAR(t->finish.ambient.r, 0.35, 1e-7);
    CHECK_NEAR(t->finish.diffuse, 0.3, 1e-7);
    CHECK_NEAR(pt_radius(&r, 4), 1, 1e-12); /* HSL hue 240 = blue */
    pt_free(&r);
}

TEST(parser_seed_rand)
{
    /* POV-Ray 3.7's streams: seed() returns the stream number; rand() steps
     * x = x * 1812433253 + 12345 (mod 2^32) and returns x / (2^32 - 1). */
    pt_result r;
    pt_parse(&r, "#declare A = seed(0);\n#declare B = seed(1);\n"
                 "sphere { 0, B } sphere { 0, rand(A) } sphere { 0, rand(B) } sphere { 0, rand(A) }\n"
                 "#declare deprecated once \"old\" Old = 2;\nsphere { 0, Old }\n");
    PT_OK(&r);
    CHECK_NEAR(pt_radius(&r, 0), 1, 0);
    CHECK_NEAR(pt_radius(&r, 1), 12345.0 / 4294967295.0, 1e-18);
    CHECK_NEAR(pt_radius(&r, 2), 1812445598.0 / 4294967295.0, 1e-15);
    /* second step of stream 0: 12345 * 1812433253 + 12345 mod 2^32 */
    unsigned long long x = (12345ull * 1812433253ull + 12345ull) & 0xFFFFFFFFull;
    CHECK_NEAR(pt_radius(&r, 3), (double)x / 4294967295.0, 1e-15);
    CHECK_NEAR(pt_radius(&r, 4), 2, 0);
    pt_free(&r);
}

TEST(parser_many_instances)
{
    /* every statement's prototypes are dropped once they are in the scene;
     * the declared values they were copied from must survive that */
    pt_result r;
    pt_parse(&r, "#declare T = texture { pigment { rgb <0.25, 0.5, 1> } }\n"
                 "#declare U = union { sphere { 0, 1 } sphere { x, 2 texture { T } } }\n"
                 "#for (I, 1, 3000) object { U translate y*I } #end\n"
                 "object { U pigment { rgb 0.5 } }\n");
    PT_OK(&r);
    CHECK_EQ(r.s->nobjects, 6002);
    lz_object *o = r.s->objects[5999];
    CHECK_NEAR(o->u.sphere.radius, 2, 0);
    CHECK_NEAR(o->texture->pigment.colour[0].g, 0.5, 0);
    lz_vec3 q = lz_xform_point(&o->xform, v3(0, 0, 0));
    CHECK_NEAR(q.y, 3000, 0);
    CHECK(r.s->objects[5998]->texture == NULL);
    CHECK_NEAR(r.s->objects[6000]->texture->pigment.colour[0].r, 0.5, 0);
    CHECK_NEAR(r.s->objects[6001]->texture->pigment.colour[0].r, 0.25, 0);
    pt_free(&r);
}

TEST(parser_material)
{
    pt_result r;
    pt_parse(&r, "#declare M = material { texture { pigment { rgbf <1, 1, 1, 0.9> } } interior { ior 1.5 } }\n"
                 "sphere { 0, 1 material { M } }\n"
                 "sphere { 0, 1 material { texture { pigment { checker } } interior { ior 1.33 } scale 2 } }\n");
    PT_OK(&r);
    CHECK(r.s->objects[0]->texture->pigment.colour[0].f == (double)0.9f);
    CHECK_NEAR(r.s->objects[0]->interior->ior, 1.5, 0);
    CHECK_NEAR(r.s->objects[1]->interior->ior, 1.33, 0);
    lz_vec3 q = lz_xform_point(&r.s->objects[1]->texture->pigment.pattern, v3(1, 0, 0));
    CHECK_NEAR(q.x, 2, 0);
    pt_free(&r);
}
