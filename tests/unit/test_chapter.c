/* SPDX-License-Identifier: MIT */
/*
 * test_chapter.c - the illumination chapter's luz-only models (issue 5)
 * against values computed by hand (independently of the code: closed forms,
 * or the textbook a/b form of the conductor Fresnel equations), and the
 * luz-only syntax that selects them.
 */
#include <math.h>
#include <string.h>

#include "harness/test.h"
#include "light/chapter.h"
#include "light/light.h"
#include "parser_util.h"
#include "scene/scene.h"
#include "shade/chapter.h"
#include "shade/shade.h"
#include "trace/explain.h"
#include "trace/raytree.h"
#include "trace/trace.h"
#include "geom/chapter.h"
#include "geom/geom.h"
#include "geom/torus.h"
#include "geom/iso.h"
#include <stdlib.h>

#define S2 0.70710678118654752440 /* 1/sqrt 2 */
#define DEG (3.14159265358979323846 / 180.0)

/* ---- specular terms ---- */

TEST(chapter_fs_phong)
{
    lz_vec3 N = v3(0, 0, 1), L = v3(S2, 0, S2);
    /* R = 2N(N.L) - L = (-s, 0, s); V on the normal: R.V = s, squared 0.5 */
    CHECK_NEAR(lz_chapter_fs(LZ_SPECULAR_PHONG, 2, v3(0, 0, 1), N, L, 1), 0.5, 1e-15);
    /* V along R: the peak, 1 for any n */
    CHECK_NEAR(lz_chapter_fs(LZ_SPECULAR_PHONG, 50, v3(-S2, 0, S2), N, L, 1), 1.0, 1e-13);
    /* V on L's side beyond 90 degrees from R: R.V = 0, no highlight */
    CHECK_NEAR(lz_chapter_fs(LZ_SPECULAR_PHONG, 2, v3(S2, 0, S2), N, L, 1), 0.0, 0);
}

TEST(chapter_fs_blinn)
{
    lz_vec3 N = v3(0, 0, 1), L = v3(S2, 0, S2), V = v3(0, 0, 1);
    /* H bisects 0 and 45 degrees: N.H = cos 22.5, n = 4: ((1 + cos 45)/2)^2 = 0.72855339 */
    CHECK_NEAR(lz_chapter_fs(LZ_SPECULAR_BLINN, 4, V, N, L, 1), 0.7285533905932737, 1e-14);
    /* mirror configuration: H = N */
    CHECK_NEAR(lz_chapter_fs(LZ_SPECULAR_BLINN, 30, v3(-S2, 0, S2), N, L, 1), 1.0, 1e-13);
}

TEST(chapter_blinn_half_angle)
{
    CHECK_NEAR(lz_chapter_blinn_exponent(60), 1.0, 1e-12);  /* -ln2 / ln 0.5 */
    CHECK_NEAR(lz_chapter_blinn_exponent(45), 2.0, 1e-12);  /* -ln2 / ln(2^-1/2) */
    CHECK_NEAR(lz_chapter_blinn_exponent(10), 45.277602154026354, 1e-9);
    /* the highlight falls to one half when N.H = cos beta */
    double n = lz_chapter_blinn_exponent(25);
    CHECK_NEAR(pow(cos(25 * DEG), n), 0.5, 1e-14);
    CHECK_NEAR(lz_chapter_blinn_exponent(0), 0.0, 0);
}

TEST(chapter_fs_romney)
{
    lz_vec3 N = v3(0, 0, 1);
    /* (N.L)^2 / d^4: on the normal at d = 2: 1/16 */
    CHECK_NEAR(lz_chapter_fs(LZ_SPECULAR_ROMNEY, 0, v3(0, 0, 1), N, N, 2), 0.0625, 1e-15);
    /* 60 degrees, d = 1: 0.25; d = 0.5: 0.25 * 16 = 4 (scene units, no clamp) */
    lz_vec3 L = v3(sin(60 * DEG), 0, 0.5);
    CHECK_NEAR(lz_chapter_fs(LZ_SPECULAR_ROMNEY, 0, N, N, L, 1), 0.25, 1e-15);
    CHECK_NEAR(lz_chapter_fs(LZ_SPECULAR_ROMNEY, 0, N, N, L, 0.5), 4.0, 1e-14);
    CHECK_NEAR(lz_chapter_fs(LZ_SPECULAR_ROMNEY, 0, N, N, v3(1, 0, 0), 1), 0.0, 0);
}

TEST(chapter_pov_finish_untouched)
{
    lz_finish f;
    lz_finish_default(&f);
    CHECK_EQ(lz_chapter_local(&f), 0);
    CHECK_EQ(f.fresnel_split, 0);
    CHECK_EQ(f.ks_rule, 0);
    lz_light l;
    lz_light_default(&l);
    CHECK_NEAR(lz_chapter_spot_factor(&l, v3(0, 0, -1)), 1.0, 0);
}

TEST(chapter_shade_light_blinn)
{
    lz_finish f;
    lz_finish_default(&f);
    f.diffuse = 0.5;
    f.specular_model = LZ_SPECULAR_BLINN;
    f.ks = 0.25;
    f.kn = 4;
    lz_rgb d, h;
    /* eye on the normal (D = -z), light at 45 degrees: diffuse k_d cos45, highlight
     * k_s cos^4(22.5) */
    lz_chapter_shade_light(&f, rgb(1, 0.5, 0), 1, v3(0, 0, -1), v3(0, 0, 1), v3(S2, 0, S2), 3,
                           1, rgb(2, 2, 2), 0, 0, &d, &h);
    CHECK_NEAR(d.r, 2 * 0.5 * S2, 1e-15);
    CHECK_NEAR(d.g, 0.5 * S2, 1e-15);
    CHECK_NEAR(d.b, 0, 0);
    CHECK_NEAR(h.r, 2 * 0.25 * 0.7285533905932737, 1e-14);
    CHECK_NEAR(h.b, h.r, 0); /* untinted */
    /* a shadowless (fill) light gives no highlight */
    lz_chapter_shade_light(&f, rgb(1, 1, 1), 1, v3(0, 0, -1), v3(0, 0, 1), v3(S2, 0, S2), 3, 1,
                           rgb(1, 1, 1), 1, 0, &d, &h);
    CHECK_NEAR(h.r, 0, 0);
}

TEST(chapter_shade_light_romney_distance)
{
    lz_finish f;
    lz_finish_default(&f);
    f.diffuse = 0;
    f.specular_model = LZ_SPECULAR_ROMNEY;
    f.ks = 0.5;
    lz_rgb d, h;
    lz_chapter_shade_light(&f, rgb(1, 1, 1), 1, v3(0, 0, -1), v3(0, 0, 1), v3(0, 0, 1), 2, 1,
                           rgb(1, 1, 1), 0, 0, &d, &h);
    CHECK_NEAR(h.g, 0.5 / 16.0, 1e-15);
}

TEST(chapter_ks_fresnel)
{
    lz_finish f;
    lz_finish_default(&f);
    f.diffuse = 0;
    f.specular_model = LZ_SPECULAR_BLINN;
    f.kn = 1;
    f.ks_fresnel = 1;
    lz_chapter_finish_resolve(&f);
    lz_rgb d, h;
    /* normal incidence on ior 1.5: ((1.5-1)/(1.5+1))^2 = 0.04; V = L = N so f_s = 1 */
    lz_chapter_shade_light(&f, rgb(1, 1, 1), 1, v3(0, 0, -1), v3(0, 0, 1), v3(0, 0, 1), 1, 1.5,
                           rgb(1, 1, 1), 0, 0, &d, &h);
    CHECK_NEAR(h.r, 0.04, 1e-15);
    /* the finish's own ior wins over the object's: 2.4 -> (1.4/3.4)^2 */
    f.ks_fresnel_ior = 2.4;
    lz_chapter_shade_light(&f, rgb(1, 1, 1), 1, v3(0, 0, -1), v3(0, 0, 1), v3(0, 0, 1), 1, 1.5,
                           rgb(1, 1, 1), 0, 0, &d, &h);
    CHECK_NEAR(h.r, (1.4 / 3.4) * (1.4 / 3.4), 1e-15);
}

TEST(chapter_ks_rule)
{
    lz_finish f;
    lz_finish_default(&f);
    f.diffuse = 0.7;
    f.ks_rule = 1;
    lz_chapter_finish_resolve(&f);
    CHECK_NEAR(f.ks, 0.3, 1e-15);
}

TEST(chapter_light_ambient_sum)
{
    lz_scene *s = lz_scene_new();
    lz_light l;
    lz_light_default(&l);
    l.ambient = rgb(0.2, 0.2, 0.2);
    lz_scene_add_light(s, &l);
    l.ambient = rgb(0.3, 0.1, 0);
    lz_scene_add_light(s, &l);
    lz_finish f;
    lz_finish_default(&f);
    f.ambient = rgb(0.5, 0.5, 0.5);
    /* k_a * (I_a,1 + I_a,2) * C * att: 0.5 * 0.5 * 1 * 0.8 = 0.2 in red */
    lz_rgb a = lz_chapter_light_ambient(s, &f, rgb(1, 1, 1), 0.8);
    CHECK_NEAR(a.r, 0.2, 1e-15);
    CHECK_NEAR(a.g, 0.5 * 0.3 * 0.8, 1e-15);
    CHECK_NEAR(a.b, 0.5 * 0.2 * 0.8, 1e-15);
    lz_scene_free(s);
}

/* ---- Fresnel ---- */

TEST(chapter_fresnel_dielectric_values)
{
    double rs, rp;
    CHECK_NEAR(lz_fresnel_dielectric(1, 1, 1.5, &rs, &rp), 0.04, 1e-15);
    CHECK_NEAR(rs, 0.04, 1e-15);
    CHECK_NEAR(rp, 0.04, 1e-15);
    /* 45 degrees air -> glass: Rs 0.0920133630, Rp 0.0084664590 */
    CHECK_NEAR(lz_fresnel_dielectric(S2, 1, 1.5, &rs, &rp), 0.05023991101223594, 1e-14);
    CHECK_NEAR(rs, 0.0920133630455244, 1e-14);
    CHECK_NEAR(rp, 0.008466458978947477, 1e-14);
    /* Brewster's angle, tan theta = 1.5: Rp vanishes */
    lz_fresnel_dielectric(cos(atan(1.5)), 1, 1.5, &rs, &rp);
    CHECK_NEAR(rp, 0, 1e-15);
    /* water at 60 degrees */
    CHECK_NEAR(lz_fresnel_dielectric(0.5, 1, 1.33, NULL, NULL), 0.05912559924739229, 1e-14);
    /* grazing: 1 */
    CHECK_NEAR(lz_fresnel_dielectric(0, 1, 1.5, NULL, NULL), 1.0, 1e-15);
}

TEST(chapter_fresnel_total_internal_reflection)
{
    /* glass -> air: critical angle asin(1/1.5) = 41.81 degrees */
    CHECK_NEAR(lz_fresnel_dielectric(cos(40 * DEG), 1.5, 1, NULL, NULL), 0.24529120428691079,
               1e-13);
    CHECK_NEAR(lz_fresnel_dielectric(cos(42 * DEG), 1.5, 1, NULL, NULL), 1.0, 0);
    CHECK_NEAR(lz_fresnel_dielectric(S2, 1.5, 1, NULL, NULL), 1.0, 0);
    CHECK_NEAR(lz_fresnel_transmittance(S2, 1.5, 1), 0.0, 0);
}

TEST(chapter_fresnel_energy_conservation)
{
    /* Non-absorbing dielectrics: R (from the reflection amplitudes) + T (from the
     * transmission amplitudes, scaled by n_t cos_t / n_i cos_i) = 1, both ways across the
     * surface, over a sweep of angles and indices. */
    static const double ior[] = { 1.0003, 1.1, 1.33, 1.5, 1.9, 2.42, 4.0 };
    int n = 0;
    double worst = 0;
    for (size_t k = 0; k < sizeof ior / sizeof ior[0]; k++)
        for (int dir = 0; dir < 2; dir++)
            for (int a = 0; a < 90; a++) {
                double ci = cos(a * DEG);
                double ni = dir ? ior[k] : 1.0, nt = dir ? 1.0 : ior[k];
                double R = lz_fresnel_dielectric(ci, ni, nt, NULL, NULL);
                double T = lz_fresnel_transmittance(ci, ni, nt);
                CHECK(R >= 0 && R <= 1);
                double e = fabs(R + T - 1.0);
                if (e > worst)
                    worst = e;
                n++;
            }
    CHECK_EQ(n, 7 * 2 * 90);
    CHECK_NEAR(worst, 0, 1e-13);
}

TEST(chapter_fresnel_conductor)
{
    /* normal incidence: ((n-1)^2 + k^2) / ((n+1)^2 + k^2) */
    CHECK_NEAR(lz_fresnel_conductor(1, 0.2, 3), 9.64 / 10.44, 1e-14);
    /* 60 degrees, from the textbook a/b form (Rs with a, b; Rp = Rs*((a - s t)^2 + b^2)/...) */
    CHECK_NEAR(lz_fresnel_conductor(0.5, 0.2, 3), 0.9184110846593687, 1e-12);
    /* k = 0 is the dielectric */
    CHECK_NEAR(lz_fresnel_conductor(S2, 1.5, 0), 0.05023991101223594, 1e-14);
    CHECK_NEAR(lz_fresnel_conductor(0, 0.2, 3), 1.0, 1e-12);
    lz_rgb F = lz_fresnel_conductor_rgb(1, rgb(0.2, 1.5, 0.2), rgb(3, 0, 0));
    CHECK_NEAR(F.r, 9.64 / 10.44, 1e-14);
    CHECK_NEAR(F.g, 0.04, 1e-15);
    CHECK_NEAR(F.b, 0.64 / 1.44, 1e-15); /* n = 0.2, k = 0: (0.8/1.2)^2 */
}

TEST(chapter_fresnel_split_indices)
{
    lz_interior glass, water;
    lz_interior_default(&glass);
    lz_interior_default(&water);
    glass.ior = 1.5;
    water.ior = 1.33;
    lz_ilist il;
    il.n = 0;
    double ni, nt;
    lz_chapter_indices(&il, &glass, &ni, &nt);
    CHECK_NEAR(ni, 1, 0);
    CHECK_NEAR(nt, 1.5, 0);
    lz_ilist_append(&il, &water);
    lz_chapter_indices(&il, &glass, &ni, &nt); /* glass inside water */
    CHECK_NEAR(ni, 1.33, 0);
    CHECK_NEAR(nt, 1.5, 0);
    lz_ilist_append(&il, &glass);
    lz_chapter_indices(&il, &glass, &ni, &nt); /* leaving the glass into the water */
    CHECK_NEAR(ni, 1.5, 0);
    CHECK_NEAR(nt, 1.33, 0);

    lz_finish f;
    lz_finish_default(&f);
    f.fresnel_split = 1;
    lz_rgb refl;
    double rw, ft;
    il.n = 0;
    lz_chapter_fresnel_split(&f, 1, &il, &glass, 0.5, &refl, &rw, &ft);
    CHECK_NEAR(refl.r, 0.04, 1e-15);
    CHECK_NEAR(ft, 0.96, 1e-15);
    CHECK_NEAR(refl.r + ft, 1.0, 0);
    CHECK_NEAR(rw, 0.02, 1e-15);
}

/* ---- lights ---- */

TEST(chapter_attenuation_kinds)
{
    lz_light l;
    lz_light_default(&l);
    lz_vec3 L = v3(0, 0, 1);
    CHECK_NEAR(lz_light_attenuation(&l, L, 2), 1.0, 0); /* none */
    l.atten_kind = 1;
    CHECK_NEAR(lz_light_attenuation(&l, L, 2), 0.25, 0);
    l.atten_kind = 2;
    l.c1 = 1;
    l.c2 = 0.5;
    l.c3 = 0.25;
    CHECK_NEAR(lz_light_attenuation(&l, L, 2), 1.0 / 3.0, 1e-15); /* 1 + 1 + 1 */
    l.c1 = 0.1;
    l.c2 = l.c3 = 0;
    CHECK_NEAR(lz_light_attenuation(&l, L, 2), 1.0, 0); /* min(1/0.1, 1) */
}

TEST(chapter_spot_model)
{
    lz_light l;
    lz_light_default(&l);
    l.pos = v3(0, 0, 0);
    l.point_at = v3(0, 0, 5);
    l.chapter_spot = 1;
    l.spot_exponent = 2;
    l.spot_cutoff_deg = 30;
    /* L points from the surface point back to the light: a point 20 degrees off the axis */
    lz_vec3 to_point = v3(sin(20 * DEG), 0, cos(20 * DEG));
    CHECK_NEAR(lz_chapter_spot_factor(&l, v3_neg(to_point)), 0.8830222215594891, 1e-14);
    CHECK_NEAR(lz_light_attenuation(&l, v3_neg(to_point), 3), 0.8830222215594891, 1e-14);
    to_point = v3(sin(35 * DEG), 0, cos(35 * DEG));
    CHECK_NEAR(lz_chapter_spot_factor(&l, v3_neg(to_point)), 0.0, 0);
    CHECK_NEAR(lz_chapter_spot_factor(&l, v3(0, 0, -1)), 1.0, 1e-15); /* on the axis */
    l.spot_exponent = 0; /* a hard-edged cone */
    to_point = v3(sin(29 * DEG), 0, cos(29 * DEG));
    CHECK_NEAR(lz_chapter_spot_factor(&l, v3_neg(to_point)), 1.0, 0);
}

TEST(chapter_distant_light)
{
    lz_light l;
    lz_light_default(&l);
    l.pos = v3(0, 10, 0);
    l.point_at = v3(0, 0, 0);
    l.distant = 1;
    l.parallel = 1;
    l.kind = LZ_LIGHT_PARALLEL;
    lz_vec3 L;
    double d;
    /* a point far beyond the light's location still sees it, along +y */
    lz_light_ray(&l, v3(3, 50, -2), v3(0, 0, 0), &L, &d);
    CHECK_NEAR(L.y, 1.0, 1e-15);
    CHECK_NEAR(d, LZ_MAX_DISTANCE, 0);
    CHECK_NEAR(lz_light_attenuation(&l, L, d), 1.0, 0);
}

TEST(chapter_stratified_samples)
{
    /* 16 samples: one in each cell of the 4x4 grid, all inside the light */
    int count[16] = { 0 };
    for (int k = 0; k < 16; k++) {
        double u, v;
        lz_chapter_stratified(16, k, 7, 99, &u, &v);
        CHECK(u >= -0.5 && u < 0.5 && v >= -0.5 && v < 0.5);
        int i = (int)floor((u + 0.5) * 4), j = (int)floor((v + 0.5) * 4);
        count[j * 4 + i]++;
    }
    for (int c = 0; c < 16; c++)
        CHECK_EQ(count[c], 1);
    /* reproducible for a seed, different for another */
    double u1, v1, u2, v2, u3, v3_;
    lz_chapter_stratified(5, 4, 1, 123, &u1, &v1);
    lz_chapter_stratified(5, 4, 1, 123, &u2, &v2);
    lz_chapter_stratified(5, 4, 2, 123, &u3, &v3_);
    CHECK_NEAR(u1, u2, 0);
    CHECK_NEAR(v1, v2, 0);
    CHECK(u1 != u3 || v1 != v3_);
    /* the mean of many samples is the light's centre */
    double su = 0, sv = 0;
    for (int k = 0; k < 400; k++) {
        double u, v;
        lz_chapter_stratified(400, k, 3, 5, &u, &v);
        su += u;
        sv += v;
    }
    CHECK_NEAR(su / 400, 0, 2e-3);
    CHECK_NEAR(sv / 400, 0, 2e-3);
}

/* Half of a square light hidden by a wall through its centre: the stratified average tends to 1/2. */
TEST(chapter_area_half_shadow)
{
    pt_result r;
    pt_parse(&r, "light_source { <0, 10, 0> rgb 1 area_light <2, 0, 0>, <0, 0, 2>, 2, 2\n"
                 "#ifdef (luz) area_samples 64 area_seed 3 #end }\n"
                 "box { <0, 4.9, -5>, <5, 5, 5> }\n");
    PT_OK(&r);
    CHECK_EQ(r.s->lights[0].area_samples, 64);
    CHECK(lz_scene_commit(r.s, 1));
    lz_shadow_ctx ctx;
    CHECK(lz_shadow_ctx_init(&ctx, r.s));
    lz_ilist il;
    il.n = 0;
    lz_vec3 L = v3(0, 1, 0);
    /* a point right below the wall's edge: the half of the light with x > 0 is hidden */
    lz_rgb c = lz_light_shadow(&ctx, &r.s->lights[0], 0, v3(0, 0, 0), L, 10, &il, rgb(1, 1, 1));
    CHECK_NEAR(c.r, 0.5, 1e-12); /* 8x8 strata split exactly at the centre line */
    lz_shadow_ctx_free(&ctx);
    pt_free(&r);
}

/* ---- syntax ---- */

TEST(chapter_parse_finish)
{
    pt_result r;
    pt_parse(&r, "sphere { 0, 1 finish { diffuse 0.7\n"
                 "#ifdef (luz) specular_model phong ks 0.2 kn 12 #end } }\n"
                 "sphere { 0, 1 finish { diffuse 0.7\n"
                 "#ifdef (luz) blinn_half_angle 60 ks_rule #end } }\n"
                 "sphere { 0, 1 finish { #ifdef (luz) specular_model romney ks 1\n"
                 "fresnel_split conductor <0.2, 0.5, 1.1>, <3, 2.5, 2> #end } }\n"
                 "sphere { 0, 1 finish { #ifdef (luz) ks_fresnel 1.7 fresnel_split off #end } }\n");
    PT_OK(&r);
    const lz_finish *f = &r.s->objects[0]->texture->finish;
    CHECK_EQ(f->specular_model, LZ_SPECULAR_PHONG);
    CHECK_NEAR(f->ks, 0.2, 0);
    CHECK_NEAR(f->kn, 12, 0);
    f = &r.s->objects[1]->texture->finish;
    CHECK_EQ(f->specular_model, LZ_SPECULAR_BLINN);
    CHECK_NEAR(f->kn, 1.0, 1e-12);
    CHECK_NEAR(f->ks, 1.0 - lz_f32(0.7), 1e-15);
    f = &r.s->objects[2]->texture->finish;
    CHECK_EQ(f->specular_model, LZ_SPECULAR_ROMNEY);
    CHECK_EQ(f->fresnel_split, 1);
    CHECK_EQ(f->conductor, 1);
    CHECK_NEAR(f->cond_n.g, 0.5, 0);
    CHECK_NEAR(f->cond_k.b, 2, 0);
    f = &r.s->objects[3]->texture->finish;
    CHECK_EQ(f->ks_fresnel, 1);
    CHECK_NEAR(f->ks_fresnel_ior, 1.7, 0);
    CHECK_EQ(f->fresnel_split, 0);
    CHECK(strstr(r.all, "warning: k_") == NULL); /* no range warning for these */
    pt_free(&r);
}

TEST(chapter_parse_range_warnings)
{
    pt_result r;
    pt_parse(&r, "sphere { 0, 1 finish {\n"
                 "  diffuse 1.2 #ifdef (luz) specular_model blinn ks 1.5 kn 3 #end } }\n"
                 "sphere { 0, 1 finish { diffuse 1.2 ambient 2 } }\n");
    PT_OK(&r);
    CHECK_CONTAINS(r.all, "t.pov:2:3: warning: k_d (diffuse 1.2");
    CHECK_CONTAINS(r.all, "t.pov:2:3: warning: k_s (ks 1.5)");
    /* exactly two: the POV-Ray finish on line 3 is not the chapter's business */
    int nwarn = 0;
    for (const char *p = r.all; (p = strstr(p, "outside [0, 1]")) != NULL; p++)
        nwarn++;
    CHECK_EQ(nwarn, 2);
    pt_free(&r);
    pt_parse(&r, "sphere { 0, 1 finish { #ifdef (luz) blinn_half_angle 95 #end } }\n");
    CHECK(r.st != LUZ_OK);
    CHECK_CONTAINS(r.first, "blinn_half_angle must lie between 0 and 90");
    pt_free(&r);
    pt_parse(&r, "sphere { 0, 1 finish { #ifdef (luz) specular_model cook #end } }\n");
    CHECK(r.st != LUZ_OK);
    CHECK_CONTAINS(r.first, "t.pov:1:52: error: expected pov, phong, blinn or romney");
    pt_free(&r);
}

TEST(chapter_parse_light)
{
    pt_result r;
    pt_parse(&r, "light_source { <0, 5, 0> rgb 1\n"
                 "#ifdef (luz) ambient rgb <0.1, 0.2, 0.3> attenuation quadratic 1, 0.5, 0.25\n"
                 "spot_exponent 4 spot_cutoff 25 #end point_at <0, 0, 0> }\n"
                 "light_source { <0, 5, 0> rgb 1 #ifdef (luz) attenuation inverse_square #end }\n"
                 "light_source { <1, 1, 1> rgb 1 #ifdef (luz) distant #end }\n");
    PT_OK(&r);
    const lz_light *l = &r.s->lights[0];
    CHECK_NEAR(l->ambient.g, lz_f32(0.2), 0);
    CHECK_EQ(l->atten_kind, 2);
    CHECK_NEAR(l->c2, 0.5, 0);
    CHECK_NEAR(l->c3, 0.25, 0);
    CHECK_EQ(l->chapter_spot, 1);
    CHECK_NEAR(l->spot_exponent, 4, 0);
    CHECK_NEAR(l->spot_cutoff_deg, 25, 0);
    CHECK_EQ(l->kind, LZ_LIGHT_POINT);
    CHECK_EQ(r.s->lights[1].atten_kind, 1);
    CHECK_EQ(r.s->lights[2].distant, 1);
    CHECK_EQ(r.s->lights[2].kind, LZ_LIGHT_PARALLEL);
    pt_free(&r);
    pt_parse(&r, "light_source { 0 rgb 1 #ifdef (luz) attenuation linear #end }\n");
    CHECK(r.st != LUZ_OK);
    CHECK_CONTAINS(r.first, "expected none, inverse_square or quadratic");
    pt_free(&r);
}

/* ---- in the ray tree ---- */

TEST(chapter_trace_fresnel_split)
{
    /* A glass sphere seen head-on: the hit's reflectivity is F_r = 0.04 and its transmission
     * filter F_t = 0.96 (pigment transmit 1). */
    pt_result r;
    pt_parse(&r, "sphere { <0, 0, 5>, 1 pigment { rgbt 1 } finish { ambient 0 diffuse 0\n"
                 "#ifdef (luz) fresnel_split #end } interior { ior 1.5 } }\n");
    PT_OK(&r);
    CHECK(lz_scene_commit(r.s, 1));
    lz_tracer t;
    CHECK(lz_tracer_init(&t, r.s));
    lz_explain ex;
    memset(&ex, 0, sizeof ex);
    ex.cur = -1;
    t.ex = &ex;
    lz_ray ray;
    ray.o = v3(0, 0, 0);
    ray.d = v3(0, 0, 1);
    lz_ilist il;
    il.n = 0;
    lz_trace_ray(&t, &ray, &il, 0, 1.0, LZ_RAY_PRIMARY, LZ_RAYF_IMAGE);
    CHECK(ex.n > 1);
    CHECK_NEAR(ex.nodes[0].refl.r, 0.04, 1e-12);
    CHECK_NEAR(ex.nodes[0].fil.r, 0.96, 1e-12);
    lz_ex_free(&ex);
    lz_tracer_free(&t);
    pt_free(&r);
}

/* ---- tonalization of meshes ---- */

/* A unit cube as 12 triangles (two per face, split along different diagonals). */
static void cube_mesh(lz_mesh *m)
{
    static const float v[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 },
                                   { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
    static const int q[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 },
                                 { 3, 7, 6, 2 }, { 0, 4, 7, 3 }, { 1, 2, 6, 5 } };
    memset(m, 0, sizeof *m);
    m->ntris = 12;
    m->nverts = 36;
    m->verts = malloc(36 * 3 * sizeof(float));
    m->tris = malloc(36 * sizeof(uint32_t));
    for (int f = 0; f < 6; f++) {
        /* outward winding; odd faces split along the other diagonal */
        int a[6] = { q[f][0], q[f][1], q[f][2], q[f][0], q[f][2], q[f][3] };
        int b[6] = { q[f][0], q[f][1], q[f][3], q[f][1], q[f][2], q[f][3] };
        const int *c = (f & 1) ? b : a;
        for (int i = 0; i < 6; i++) {
            memcpy(m->verts + 3 * (f * 6 + i), v[c[i]], 3 * sizeof(float));
            m->tris[f * 6 + i] = (uint32_t)(f * 6 + i);
        }
    }
}

static void mesh_release(lz_mesh *m)
{
    free(m->verts);
    free(m->tris);
    free(m->normals);
    free(m->ntris_idx);
    free(m->flat);
}

/* Normal of the corner of triangle t at the vertex nearest p. */
static lz_vec3 corner_normal(const lz_mesh *m, uint32_t t, lz_vec3 p)
{
    for (int c = 0; c < 3; c++) {
        const float *v = m->verts + 3 * m->tris[3 * t + (uint32_t)c];
        if (fabs(v[0] - p.x) + fabs(v[1] - p.y) + fabs(v[2] - p.z) < 1e-6) {
            const float *n = m->normals + 3 * m->ntris_idx[3 * t + (uint32_t)c];
            return v3(n[0], n[1], n[2]);
        }
    }
    return v3(0, 0, 0);
}

TEST(chapter_mesh_normals_crease)
{
    lz_mesh m;
    cube_mesh(&m);
    /* crease 60: the faces meet at 90 degrees, so each corner keeps its face's normal */
    CHECK(lz_chapter_mesh_normals(&m, 60));
    CHECK_EQ(m.nnormals, 36);
    for (uint32_t t = 0; t < 12; t++)
        CHECK_EQ(m.flat[t], 1);
    lz_vec3 n = corner_normal(&m, 0, v3(0, 0, 0)); /* bottom face z = 0, outward -z */
    CHECK_NEAR(fabs(n.z), 1, 1e-7);
    mesh_release(&m);
    /* crease 100: averaged across the edges, angle-weighted: every face has 90 degrees at a
     * cube corner however it is split, so the corner normal is (1,1,1)/sqrt 3 in magnitude */
    cube_mesh(&m);
    CHECK(lz_chapter_mesh_normals(&m, 100));
    for (uint32_t t = 0; t < 12; t++) {
        n = corner_normal(&m, t, v3(1, 1, 1));
        if (n.x == 0 && n.y == 0 && n.z == 0)
            continue; /* triangle without that corner */
        CHECK_NEAR(fabs(n.x), 1 / sqrt(3.0), 1e-6);
        CHECK_NEAR(fabs(n.y), 1 / sqrt(3.0), 1e-6);
        CHECK_NEAR(fabs(n.z), 1 / sqrt(3.0), 1e-6);
    }
    mesh_release(&m);
}

static lz_rgb tonal_pixel(const char *mode, lz_vec3 target)
{
    char text[600];
    snprintf(text, sizeof text,
             "light_source { 0 rgb 1 }\n"
             "mesh { triangle { <-1, -1, 5>, <1, -1, 5>, <0, 1, 5> }\n"
             "#ifdef (luz) tonalization %s #end\n"
             "pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n",
             mode);
    pt_result r;
    pt_parse(&r, text);
    PT_OK(&r);
    CHECK(lz_scene_commit(r.s, 1));
    lz_ray ray;
    ray.o = v3(0, 0, 0);
    ray.d = v3_norm(target);
    lz_rgb c = lz_trace_primary(r.s, &ray);
    pt_free(&r);
    return c;
}

TEST(chapter_tonal_flat_gouraud_phong)
{
    /* Light at the eye: N.L at a point of the plane z = 5 is 5/|p|.  Vertices: 5/sqrt 27
     * (twice) and 5/sqrt 26; the centroid (0, -1/3, 5): 5/sqrt(25 + 1/9). */
    double v0 = 5 / sqrt(27.0), v2 = 5 / sqrt(26.0), cen = 5 / sqrt(25 + 1.0 / 9.0);
    /* at (0, 0, 5): barycentric weights 1/4, 1/4, 1/2 */
    lz_rgb flat = tonal_pixel("flat", v3(0, 0, 5));
    lz_rgb gour = tonal_pixel("gouraud", v3(0, 0, 5));
    lz_rgb phong = tonal_pixel("phong", v3(0, 0, 5));
    lz_rgb pov = tonal_pixel("pov", v3(0, 0, 5));
    CHECK_NEAR(flat.r, cen, 1e-6);
    CHECK_NEAR(gour.r, 0.5 * v0 + 0.5 * v2, 1e-6);
    CHECK_NEAR(phong.r, 1.0, 1e-9);
    CHECK_NEAR(pov.r, 1.0, 1e-9);
    /* flat: the same colour anywhere on the triangle */
    lz_rgb flat2 = tonal_pixel("flat", v3(0.3, -0.8, 5));
    CHECK_NEAR(flat2.r, cen, 1e-6);
    /* gouraud at a vertex's neighbourhood tends to that vertex's colour */
    lz_rgb g2 = tonal_pixel("gouraud", v3(0, 0.999, 5));
    CHECK_NEAR(g2.r, v2, 1e-3);
}

TEST(chapter_parse_tonalization)
{
    pt_result r;
    pt_parse(&r, "mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } triangle { <1,0,0>, <1,1,0>, "
                 "<0,1,0> }\n #ifdef (luz) tonalization gouraud crease_angle 30 #end }\n"
                 "mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } #ifdef (luz) tonalization "
                 "smooth #end }\n");
    CHECK(r.st != LUZ_OK);
    CHECK_CONTAINS(r.first, "t.pov:3:73: error: expected pov, flat, gouraud or phong");
    CHECK_EQ(r.s->objects[0]->u.mesh.mesh->tonal, LZ_TONAL_GOURAUD);
    CHECK_NEAR(r.s->objects[0]->u.mesh.mesh->crease_deg, 30, 0);
    CHECK(r.s->objects[0]->u.mesh.mesh->normals != NULL); /* computed */
    /* coplanar triangles: the shared vertices' normals are the common face normal */
    CHECK_EQ(r.s->objects[0]->u.mesh.mesh->flat[0], 1);
    pt_free(&r);
}

/* ---- the chapter's models that POV-Ray has under another name ---- */

TEST(chapter_phong_blinn_match_pov)
{
    /* (R.V)^n with R the mirrored light is POV-Ray's phong (R.L)^n with R the mirrored view
     * ray; (N.H)^n is POV-Ray's specular with roughness 1/n (section 2.1). */
    lz_finish f;
    lz_finish_default(&f);
    f.phong = 1;
    f.phong_size = 17;
    f.specular = 1;
    f.roughness_exp = 17;
    lz_vec3 N = v3_norm(v3(0.1, 1, -0.2));
    for (int i = 0; i < 20; i++) {
        lz_vec3 L = v3_norm(v3(cos(i * 0.7), 1.2, sin(i * 0.7)));
        lz_vec3 D = v3_norm(v3(0.3 * sin(i * 1.3), -1, 0.4 * cos(i * 0.4)));
        double pov_phong = lz_shade_phong(&f, D, N, L), pov_spec = lz_shade_specular(&f, D, N, L);
        CHECK_NEAR(lz_chapter_fs(LZ_SPECULAR_PHONG, 17, v3_neg(D), N, L, 1), pov_phong, 1e-12);
        CHECK_NEAR(lz_chapter_fs(LZ_SPECULAR_BLINN, 17, v3_neg(D), N, L, 1), pov_spec, 1e-12);
    }
}

TEST(chapter_fs_matches_shade_highlight)
{
    /* shade/finish.c's lz_shade_chapter_highlight (the tracer's path) is k_s * f_s too */
    lz_finish f;
    lz_finish_default(&f);
    f.ks = 0.7;
    f.kn = 9;
    lz_vec3 N = v3(0, 0, 1), L = v3(S2, 0, S2), D = v3_norm(v3(-0.2, 0.1, -1));
    for (int m = LZ_SPECULAR_PHONG; m <= LZ_SPECULAR_ROMNEY; m++) {
        f.specular_model = (lz_specular_model)m;
        CHECK_NEAR(lz_shade_chapter_highlight(&f, D, N, L, 1.7),
                   0.7 * lz_chapter_fs(f.specular_model, 9, v3_neg(D), N, L, 1.7), 1e-14);
    }
}

/* ---- torus ---- */

static lz_object torus_obj(double R, double r)
{
    lz_object o;
    memset(&o, 0, sizeof o);
    o.shape = LZ_SHAPE_TORUS;
    o.u.torus.major = R;
    o.u.torus.minor = r;
    o.xform = lz_xform_identity();
    return o;
}

TEST(chapter_cubic_roots)
{
    double s[3];
    CHECK_EQ(lz_cubic_real_roots(1, -6, 11, -6, s), 3); /* (s-1)(s-2)(s-3) */
    double lo = fmin(s[0], fmin(s[1], s[2])), hi = fmax(s[0], fmax(s[1], s[2]));
    CHECK_NEAR(lo, 1, 1e-12);
    CHECK_NEAR(hi, 3, 1e-12);
    CHECK_NEAR(s[0] + s[1] + s[2], 6, 1e-12);
    CHECK_EQ(lz_cubic_real_roots(1, 0, 1, -2, s), 1); /* s^3 + s - 2: only s = 1 */
    CHECK_NEAR(s[0], 1, 1e-12);
    CHECK_EQ(lz_cubic_real_roots(0, 1, -3, 2, s), 2); /* a quadratic: 1 and 2 */
}

TEST(chapter_torus_roots)
{
    lz_object o = torus_obj(2, 0.5);
    lz_ray r;
    r.o = v3(-5, 0, 0);
    r.d = v3(1, 0, 0);
    /* through both tubes along x: x = -2.5, -1.5, 1.5, 2.5 */
    lz_crossing c[4];
    CHECK_EQ(lz_geom_crossings(&o, &r, 0, HUGE_VAL, c, 4), 4);
    CHECK_NEAR(c[0].hit.t, 2.5, 1e-12);
    CHECK_NEAR(c[1].hit.t, 3.5, 1e-12);
    CHECK_NEAR(c[2].hit.t, 6.5, 1e-12);
    CHECK_NEAR(c[3].hit.t, 7.5, 1e-12);
    /* down the hole: nothing; down through the tube at x = 2: y = 0.5 and -0.5 */
    r.o = v3(0, 5, 0);
    r.d = v3(0, -1, 0);
    lz_hit h;
    CHECK_EQ(lz_geom_intersect(&o, &r, 0, HUGE_VAL, &h), 0);
    r.o = v3(2, 5, 0);
    CHECK_EQ(lz_geom_intersect(&o, &r, 0, HUGE_VAL, &h), 1);
    CHECK_NEAR(h.t, 4.5, 1e-12);
    lz_vec3 ng, ns;
    lz_geom_normal(&h, &r, &ng, &ns);
    CHECK_NEAR(ng.y, 1, 1e-12);
    /* a far-away origin (the solver works near the torus) and a scaled direction */
    r.o = v3(-1e5, 0, 0);
    r.d = v3(2, 0, 0);
    CHECK_EQ(lz_geom_intersect(&o, &r, 0, HUGE_VAL, &h), 1);
    CHECK_NEAR(h.t, (1e5 - 2.5) / 2, 1e-8);
    /* grazing the outer equator from above misses; just inside hits twice */
    r.o = v3(-5, 0.49, 0);
    r.d = v3(1, 0, 0);
    CHECK_EQ(lz_geom_crossings(&o, &r, 0, HUGE_VAL, c, 4), 4);
    r.o = v3(-5, 0.51, 0);
    CHECK_EQ(lz_geom_crossings(&o, &r, 0, HUGE_VAL, c, 4), 0);
}

TEST(chapter_torus_normal_inside_bounds)
{
    lz_object o = torus_obj(2, 0.5);
    lz_ray r;
    r.o = v3(5, 0, 0);
    r.d = v3(-1, 0, 0);
    lz_hit h;
    CHECK_EQ(lz_geom_intersect(&o, &r, 0, HUGE_VAL, &h), 1);
    CHECK_NEAR(h.t, 2.5, 1e-12);
    lz_vec3 ng, ns;
    lz_geom_normal(&h, &r, &ng, &ns);
    CHECK_NEAR(ng.x, 1, 1e-12); /* P - M = (2.5,0,0) - (2,0,0) */
    CHECK_EQ(lz_geom_inside(&o, v3(2, 0, 0)), 1);
    CHECK_EQ(lz_geom_inside(&o, v3(0, 0, 2.5)), 1); /* on the surface counts (<=) */
    CHECK_EQ(lz_geom_inside(&o, v3(0, 0, 0)), 0);
    o.flags |= LZ_OBJ_INVERSE;
    CHECK_EQ(lz_geom_inside(&o, v3(0, 0, 0)), 1);
    lz_bbox b = lz_geom_bounds(&o);
    CHECK_NEAR(b.lo.x, -2.5, 0);
    CHECK_NEAR(b.hi.y, 0.5, 0);
    CHECK_NEAR(b.hi.z, 2.5, 0);
}

TEST(chapter_parse_torus)
{
    pt_result r;
    pt_parse(&r, "torus { 2, 0.5 sturm rotate 90 * x pigment { rgb 1 } }\n");
    PT_OK(&r);
    CHECK_EQ(r.s->objects[0]->shape, LZ_SHAPE_TORUS);
    CHECK_NEAR(r.s->objects[0]->u.torus.major, 2, 0);
    CHECK_NEAR(r.s->objects[0]->u.torus.minor, 0.5, 0);
    CHECK_EQ(r.s->objects[0]->has_xform, 1);
    pt_free(&r);
    pt_parse(&r, "torus { 1, 0 }\n");
    CHECK(r.st != LUZ_OK);
    CHECK_CONTAINS(r.first, "torus radii must be positive");
    pt_free(&r);
}

/* ---- isosurface and its function language ---- */

static const lz_iso *iso_of(pt_result *r, size_t i)
{
    if (i >= r->s->nobjects || r->s->objects[i]->shape != LZ_SHAPE_ISOSURFACE)
        return NULL;
    return r->s->objects[i]->u.iso.iso;
}

TEST(chapter_function_language)
{
    pt_result r;
    pt_parse(&r, "#declare K = 3;\n"
                 "#declare F = function { x * y + K }\n"
                 "#declare G = function(a, b, c) { a - b * c }\n"
                 "isosurface { function { 2 ^ 3 - -x + max(y, z, 1) + (x < y) + (y = 2 ? 10 : 20)"
                 " + select(x - 1, 100, 200, 300) + F(x, y, z) + G(y, z, 2) + abs(-2) * pi / pi"
                 " + atan2(1, 1) * 4 / pi + mod(7, 4) + floor(-1.5) + sqrt(16) } }\n");
    PT_OK(&r);
    const lz_iso *iso = iso_of(&r, 0);
    CHECK(iso != NULL);
    if (!iso) {
        pt_free(&r);
        return;
    }
    /* at (1, 2, 3): 8 + 1 + max(2,3,1)=3 + (1<2)=1 + (2=2)->10 + select(0,..)->200 (=0 case)
     * + F = 1*2+3 = 5 + G(2, 3, 2) = 2 - 6 = -4 + 2 + 1 + mod 3 + floor -2 + 4 */
    double want = 8 + 1 + 3 + 1 + 10 + 200 + 5 - 4 + 2 + 1 + 3 - 2 + 4;
    CHECK_NEAR(lz_fn_eval(iso->fn, 1, 2, 3), want, 1e-12);
    /* defaults as POV-Ray's: box -1..1, threshold 0, accuracy 0.001, max_gradient 1.1 */
    CHECK_NEAR(iso->lo.x, -1, 0);
    CHECK_NEAR(iso->hi.z, 1, 0);
    CHECK_NEAR(iso->accuracy, 0.001, 0);
    CHECK_NEAR(iso->max_gradient, 1.1, 0);
    pt_free(&r);
    pt_parse(&r, "isosurface { function { x + foo } }\n");
    CHECK(r.st != LUZ_OK);
    CHECK_CONTAINS(r.first, "t.pov:1:29: error: unexpected");
    pt_free(&r);
    pt_parse(&r, "isosurface { function { sin(x, y) } }\n");
    CHECK(r.st != LUZ_OK);
    CHECK_CONTAINS(r.first, "'sin' needs 1 argument");
    pt_free(&r);
}

TEST(chapter_isosurface_sphere)
{
    pt_result r;
    pt_parse(&r, "isosurface { function { sqrt(x*x + y*y + z*z) - 1 } threshold 0\n"
                 "  contained_by { box { -2, 2 } } accuracy 0.0001 max_gradient 1.01\n"
                 "  translate <0, 0, 5> }\n");
    PT_OK(&r);
    CHECK(lz_scene_commit(r.s, 1));
    const lz_object *o = r.s->objects[0];
    lz_ray ray;
    ray.o = v3(0, 0, 0);
    ray.d = v3(0, 0, 1);
    lz_hit h;
    CHECK_EQ(lz_geom_intersect(o, &ray, 1e-6, HUGE_VAL, &h), 1);
    /* the unit sphere around z = 5, located as POV-Ray does: the container segment [3, 7]
     * is halved to width 4 / 2^16 < accuracy and the root is the far end of the first
     * such interval where f < 0 (f(4) = 0 exactly is not inside): 3 + 16385 * 4 / 2^16 */
    CHECK_NEAR(h.t, 3.0 + 16385.0 * 4.0 / 65536.0, 1e-12);
    lz_vec3 ng, ns;
    lz_geom_normal(&h, &ray, &ng, &ns);
    CHECK_NEAR(ng.z, -1, 1e-3); /* forward differences over `accuracy` */
    lz_crossing c[4];
    /* POV-Ray (max_trace 1) keeps one root per ray: the exit at 6 is not reported */
    CHECK_EQ(lz_geom_crossings(o, &ray, 1e-6, HUGE_VAL, c, 4), 1);
    CHECK_EQ(lz_geom_inside(o, v3(0, 0.5, 5)), 1);
    CHECK_EQ(lz_geom_inside(o, v3(0, 1.5, 5)), 0);
    /* a ray from the sphere's centre starts inside the container where f < 0: the search
     * starts at 5 accuracy with the sign flipped, over [5e-4, 2] halved 15 times; the
     * first far end outside the sphere is 5e-4 + 16380 * 1.9995 / 2^15 */
    ray.o = v3(0, 0, 5);
    ray.d = v3(1, 0, 0);
    CHECK_EQ(lz_geom_intersect(o, &ray, 1e-6, HUGE_VAL, &h), 1);
    CHECK_NEAR(h.t, 5e-4 + 16380.0 * 1.9995 / 32768.0, 1e-12);
    pt_free(&r);
}

TEST(chapter_isosurface_max_trace)
{
    /* max_trace 2: after the entry root r1 = 3 + 16385 * 4 / 2^16 the search goes on from
     * r1 + 5 accuracy to 7 with the sign flipped, halved 15 times (width (7 - t0) / 2^15),
     * and reports the first interval end outside the sphere: t0 + 21844 (7 - t0) / 2^15. */
    pt_result r;
    pt_parse(&r, "isosurface { function { sqrt(x*x + y*y + z*z) - 1 }\n"
                 "  contained_by { box { -2, 2 } } accuracy 0.0001 max_gradient 1.01\n"
                 "  max_trace 2 translate <0, 0, 5> }\n");
    PT_OK(&r);
    CHECK(lz_scene_commit(r.s, 1));
    lz_ray ray;
    ray.o = v3(0, 0, 0);
    ray.d = v3(0, 0, 1);
    lz_crossing c[4];
    CHECK_EQ(lz_geom_crossings(r.s->objects[0], &ray, 1e-6, HUGE_VAL, c, 4), 2);
    double r1 = 3.0 + 16385.0 * 4.0 / 65536.0, t0 = r1 + 5e-4;
    CHECK_NEAR(c[0].hit.t, r1, 1e-12);
    CHECK_NEAR(c[1].hit.t, t0 + 21844.0 * (7.0 - t0) / 32768.0, 1e-12);
    pt_free(&r);
}

TEST(chapter_isosurface_thin_and_closed)
{
    /* A shell 0.004 thick (|r - 0.8| < 0.002, t in [1.198, 1.202] on this ray) with
     * accuracy 0.001: [0, 4] is halved to width 1/1024 and the first interval end inside
     * the shell is 1227/1024.  A gradient claimed too small (0.01) lets the search skip
     * it (1.198 + 1.198 > 0.01 * 4); so does accuracy 0.01, whose interval ends
     * (multiples of 1/128) step over the shell, as in POV-Ray. */
    lz_iso iso;
    memset(&iso, 0, sizeof iso);
    pt_result r;
    pt_parse(&r, "#declare S = function { abs(sqrt(x*x + y*y + z*z) - 0.8) - 0.002 }\n"
                 "isosurface { function { S(x, y, z) } }\n");
    PT_OK(&r);
    iso = *iso_of(&r, 0);
    iso.accuracy = 0.001;
    iso.max_gradient = 1.0;
    double z[3];
    int n = lz_iso_search(&iso, v3(0, 0, -2), v3(0, 0, 1), 0, 4, z, 3);
    CHECK_EQ(n, 1);
    CHECK_NEAR(z[0], 1227.0 / 1024.0, 1e-12);
    iso.accuracy = 0.01;
    CHECK_EQ(lz_iso_search(&iso, v3(0, 0, -2), v3(0, 0, 1), 0, 4, z, 3), 0);
    iso.accuracy = 0.001;
    iso.max_gradient = 0.01;
    CHECK_EQ(lz_iso_search(&iso, v3(0, 0, -2), v3(0, 0, 1), 0, 4, z, 3), 0);
    pt_free(&r);
    /* not open: the container closes a function that is inside everywhere */
    pt_parse(&r, "isosurface { function { -1 } contained_by { sphere { 0, 1 } } }\n"
                 "isosurface { function { -1 } contained_by { sphere { 0, 1 } } open }\n");
    PT_OK(&r);
    CHECK(lz_scene_commit(r.s, 1));
    lz_ray ray;
    ray.o = v3(0, 0, -3);
    ray.d = v3(0, 0, 1);
    lz_hit h;
    CHECK_EQ(lz_geom_intersect(r.s->objects[0], &ray, 1e-6, HUGE_VAL, &h), 1);
    CHECK_NEAR(h.t, 2, 1e-12);
    lz_vec3 ng, ns;
    lz_geom_normal(&h, &ray, &ng, &ns);
    CHECK_NEAR(ng.z, -1, 1e-12);
    CHECK_EQ(lz_geom_intersect(r.s->objects[1], &ray, 1e-6, HUGE_VAL, &h), 0);
    pt_free(&r);
}

TEST(chapter_trace_conductor_and_tir)
{
    /* A conductor seen head-on reflects ((n-1)^2 + k^2)/((n+1)^2 + k^2) per channel and
     * transmits nothing; a ray inside glass beyond the critical angle is reflected totally. */
    pt_result r;
    pt_parse(&r, "sphere { <0, 0, 5>, 1 pigment { rgb 0 } finish { ambient 0 diffuse 0\n"
                 "#ifdef (luz) fresnel_split conductor <0.2, 1.5, 1>, <3, 0, 1> #end } }\n");
    PT_OK(&r);
    CHECK(lz_scene_commit(r.s, 1));
    lz_tracer t;
    CHECK(lz_tracer_init(&t, r.s));
    lz_explain ex;
    memset(&ex, 0, sizeof ex);
    ex.cur = -1;
    t.ex = &ex;
    lz_ray ray;
    ray.o = v3(0, 0, 0);
    ray.d = v3(0, 0, 1);
    lz_ilist il;
    il.n = 0;
    lz_trace_ray(&t, &ray, &il, 0, 1.0, LZ_RAY_PRIMARY, LZ_RAYF_IMAGE);
    CHECK_NEAR(ex.nodes[0].refl.r, 9.64 / 10.44, 1e-12);
    CHECK_NEAR(ex.nodes[0].refl.g, 0.04, 1e-12);
    CHECK_NEAR(ex.nodes[0].refl.b, 1.0 / 5.0, 1e-12); /* (0^2 + 1)/(2^2 + 1) */
    CHECK_EQ(ex.nodes[0].has_transmission, 0);
    lz_ex_free(&ex);
    lz_tracer_free(&t);
    pt_free(&r);

    lz_interior glass;
    lz_interior_default(&glass);
    glass.ior = 1.5;
    lz_finish f;
    lz_finish_default(&f);
    f.fresnel_split = 1;
    il.n = 0;
    lz_ilist_append(&il, &glass); /* inside the glass, leaving it */
    lz_rgb refl;
    double rw, ft;
    lz_chapter_fresnel_split(&f, cos(45 * DEG), &il, &glass, 1.0, &refl, &rw, &ft);
    CHECK_NEAR(refl.r, 1.0, 0);
    CHECK_NEAR(ft, 0.0, 0);
}
