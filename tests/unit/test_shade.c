/* SPDX-License-Identifier: MIT */
/*
 * test_shade.c - pigments and every finish term against values computed by
 * hand from povray-semantics.md sections 2 and 3.
 */
#include "harness/test.h"
#include "scene/scene.h"
#include "shade/shade.h"

#define PI_ 3.14159265358979323846

static lz_finish fin(void)
{
    lz_finish f;
    lz_finish_default(&f);
    return f;
}

TEST(shade_finish_defaults)
{
    lz_finish f = fin();
    CHECK_NEAR(f.ambient.r, 0.1, 0);
    CHECK_NEAR(f.diffuse, 0.6, 0);
    CHECK_NEAR(f.brilliance, 1, 0);
    CHECK_NEAR(f.phong_size, 40, 0);
    CHECK_NEAR(f.roughness_exp, 20, 1e-12);
}

TEST(shade_checker_parity_and_tolerance)
{
    CHECK_EQ(lz_checker_value(v3(0.5, 0.5, 0.5)), 0);
    CHECK_EQ(lz_checker_value(v3(1.5, 0.5, 0.5)), 1);
    CHECK_EQ(lz_checker_value(v3(-0.5, 0.5, 0.5)), 1); /* floor(-0.5) = -1: odd */
    CHECK_EQ(lz_checker_value(v3(1.5, 1.5, 0.5)), 0);
    /* floor(x + 1e-10), as probed on POV-Ray 3.7: 1e-9 below an integer is still the lower
     * square, 1e-11 below already the upper one. */
    CHECK_EQ(lz_checker_value(v3(1 - 1e-9, 0.5, 0.5)), 0);
    CHECK_EQ(lz_checker_value(v3(1 - 1e-11, 0.5, 0.5)), 1);
    CHECK_EQ(lz_checker_value(v3(0.9995, 0.5, 0.5)), 0);
}

TEST(shade_checker_pattern_transform)
{
    lz_pigment p;
    lz_pigment_default(&p);
    p.kind = LZ_PIGMENT_CHECKER;
    p.colour[0].r = 1;
    p.colour[1].g = 1;
    CHECK(lz_xform_scale(v3(0.5, 0.5, 0.5), &p.pattern)); /* checker ... scale 0.5 */
    lz_colour c = lz_pigment_eval(&p, v3(0.25, 0.25, 0.25)); /* pattern point 0.5: square 0 */
    CHECK_NEAR(c.r, 1, 0);
    c = lz_pigment_eval(&p, v3(0.75, 0.25, 0.25)); /* pattern x = 1.5: square 1 */
    CHECK_NEAR(c.g, 1, 0);
    CHECK_NEAR(c.r, 0, 0);
}

TEST(shade_opacity_and_transm)
{
    lz_colour c = {0.8, 0.4, 0.2, 0.3, 0.2};
    CHECK_NEAR(lz_colour_opacity(&c), 0.5, 1e-15);
    lz_rgb t = lz_colour_transm(&c); /* C*f + t */
    CHECK_NEAR(t.r, 0.8 * 0.3 + 0.2, 1e-15);
    CHECK_NEAR(t.g, 0.4 * 0.3 + 0.2, 1e-15);
    CHECK_NEAR(t.b, 0.2 * 0.3 + 0.2, 1e-15);
}

TEST(shade_ambient_emission_scaled_by_att)
{
    lz_finish f = fin();
    f.emission = rgb(0.5, 0, 0);
    lz_rgb a = lz_shade_ambient(&f, rgb(1, 0.5, 0.2), 0.5, rgb(1, 2, 1));
    CHECK_NEAR(a.r, 1 * 0.1 * 1 * 0.5 + 1 * 0.5 * 0.5, 1e-15);
    CHECK_NEAR(a.g, 0.5 * 0.1 * 2 * 0.5, 1e-15);
    CHECK_NEAR(a.b, 0.2 * 0.1 * 1 * 0.5, 1e-15);
}

TEST(shade_diffuse_brilliance)
{
    lz_finish f = fin();
    CHECK_NEAR(lz_shade_diffuse(&f, 0.5, 1.0, 0), 0.6 * 0.5, 1e-15);
    f.brilliance = 2;
    CHECK_NEAR(lz_shade_diffuse(&f, 0.5, 1.0, 0), 0.6 * 0.25, 1e-15);
    CHECK_NEAR(lz_shade_diffuse(&f, 0.5, 0.5, 0), 0.6 * 0.25 * 0.5, 1e-15);
    f.diffuse_back = 0.3;
    CHECK_NEAR(lz_shade_diffuse(&f, -0.5, 1.0, 1), 0.3 * 0.25, 1e-15);
    f.diffuse = 0;
    CHECK_NEAR(lz_shade_diffuse(&f, 0.5, 1.0, 0), 0, 0);
}

TEST(shade_phong_value)
{
    lz_finish f = fin();
    f.phong = 1;
    /* D = +z onto N = -z: R = -z; L = (0.6, 0, -0.8): c = R.L = 0.8. */
    double i = lz_shade_phong(&f, v3(0, 0, 1), v3(0, 0, -1), v3(0.6, 0, -0.8));
    CHECK_NEAR(i, pow(0.8, 40), 1e-18);
    f.phong = 0.5;
    f.phong_size = 10;
    i = lz_shade_phong(&f, v3(0, 0, 1), v3(0, 0, -1), v3(0.6, 0, -0.8));
    CHECK_NEAR(i, 0.5 * pow(0.8, 10), 1e-15);
    /* R.L <= 0: nothing. */
    CHECK_NEAR(lz_shade_phong(&f, v3(0, 0, 1), v3(0, 0, -1), v3(0, 0, 1)), 0, 0);
}

TEST(shade_phong_size60_cut)
{
    lz_finish f = fin();
    f.phong = 1;
    double c = 0.0005, s = sqrt(1 - c * c);
    lz_vec3 L = v3(s, 0, -c); /* R = -z, so R.L = c */
    f.phong_size = 60;
    CHECK_NEAR(lz_shade_phong(&f, v3(0, 0, 1), v3(0, 0, -1), L), 0, 0);
    f.phong_size = 59;
    CHECK(lz_shade_phong(&f, v3(0, 0, 1), v3(0, 0, -1), L) > 0);
    CHECK_NEAR(lz_shade_phong(&f, v3(0, 0, 1), v3(0, 0, -1), L) / pow(c, 59), 1, 1e-9);
    /* Above the cut phong_size 60 is used normally: c = 0.9. */
    f.phong_size = 60;
    L = v3(sqrt(1 - 0.81), 0, -0.9);
    CHECK_NEAR(lz_shade_phong(&f, v3(0, 0, 1), v3(0, 0, -1), L), pow(0.9, 60), 1e-15);
}

TEST(shade_specular_roughness)
{
    lz_finish f = fin();
    f.specular = 0.8;
    /* L at 45 degrees: H = (L - D)/2 makes 22.5 degrees with N. */
    double r2 = sqrt(0.5);
    double i = lz_shade_specular(&f, v3(0, 0, 1), v3(0, 0, -1), v3(r2, 0, -r2));
    CHECK_NEAR(i, 0.8 * pow(cos(PI_ / 8), 20), 1e-14);
    f.roughness_exp = 1.0 / 0.5; /* roughness 0.5 */
    i = lz_shade_specular(&f, v3(0, 0, 1), v3(0, 0, -1), v3(r2, 0, -r2));
    CHECK_NEAR(i, 0.8 * pow(cos(PI_ / 8), 2), 1e-14);
    /* Light straight back along the view ray: H = N, c = 1. */
    CHECK_NEAR(lz_shade_specular(&f, v3(0, 0, 1), v3(0, 0, -1), v3(0, 0, -1)), 0.8, 1e-15);
}

TEST(shade_metallic_fresnel_formula)
{
    /* x = acos(c)/(pi/2); F = 0.014567225/(x-1.12)^2 - 0.011612903, clamped. */
    CHECK_NEAR(lz_metallic_fresnel(1.0), 0.0, 0); /* 0.0116129027 - 0.011612903 < 0 */
    CHECK_NEAR(lz_metallic_fresnel(0.0), 0.014567225 / (0.12 * 0.12) - 0.011612903, 1e-12);
    double x = 2.0 / 3.0; /* acos(0.5) = pi/3 */
    CHECK_NEAR(lz_metallic_fresnel(0.5), 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903,
               1e-12);
    CHECK_NEAR(lz_metallic_fresnel(0.5), 0.05927000, 1e-7);
}

TEST(shade_highlights_untinted_unless_metallic)
{
    lz_finish f = fin();
    f.phong = 1;
    f.phong_size = 1;
    lz_rgb C = rgb(1, 0.5, 0.25);
    lz_vec3 D = v3(0, 0, 1), N = v3(0, 0, -1), L = v3(0.6, 0, -0.8);
    lz_rgb d, h;
    /* att 0.5 scales the diffuse but not the highlight. */
    lz_shade_light(&f, C, 0.5, D, N, L, 1.0, rgb(1, 1, 1), 0, 0, &d, &h);
    CHECK_NEAR(d.r, 1 * 0.6 * 0.8 * 0.5, 1e-15);
    CHECK_NEAR(d.g, 0.5 * 0.6 * 0.8 * 0.5, 1e-15);
    CHECK_NEAR(h.r, 0.8, 1e-15);
    CHECK_NEAR(h.g, 0.8, 1e-15);
    CHECK_NEAR(h.b, 0.8, 1e-15);
    /* metallic 1: Lc*(1 + (1-F)(C-1)), F from N.L = 0.8. */
    f.metallic = 1;
    double F = lz_metallic_fresnel(0.8);
    lz_shade_light(&f, C, 0.5, D, N, L, 1.0, rgb(1, 1, 1), 0, 0, &d, &h);
    CHECK_NEAR(h.r, 0.8, 1e-15);
    CHECK_NEAR(h.g, 0.8 * (1 + (1 - F) * (0.5 - 1)), 1e-15);
    CHECK_NEAR(h.b, 0.8 * (1 + (1 - F) * (0.25 - 1)), 1e-15);
    /* A shadowless (fill) light gives no highlight at all. */
    lz_shade_light(&f, C, 0.5, D, N, L, 1.0, rgb(1, 1, 1), 1, 0, &d, &h);
    CHECK_NEAR(h.r + h.g + h.b, 0, 0);
    CHECK_NEAR(d.r, 0.6 * 0.8 * 0.5, 1e-15);
}

TEST(shade_reflection_plain_and_falloff)
{
    lz_finish f = fin();
    f.refl_min = f.refl_max = rgb(0.5, 0.5, 0.5); /* reflection 0.5 */
    lz_rgb r;
    double w = 1;
    lz_shade_reflectivity(&f, 0.6, 1, rgb(1, 1, 1), &r, &w);
    CHECK_NEAR(r.r, 0.5, 1e-15);
    CHECK_NEAR(w, 0.5, 1e-15);
    f.refl_min = rgb(0.1, 0.1, 0.1);
    f.refl_max = rgb(0.9, 0.2, 0.9);
    w = 2;
    lz_shade_reflectivity(&f, 0.6, 1, rgb(1, 1, 1), &r, &w); /* frac = 1 - 0.6 */
    CHECK_NEAR(r.r, 0.4 * 0.9 + 0.6 * 0.1, 1e-15);
    CHECK_NEAR(r.g, 0.4 * 0.2 + 0.6 * 0.1, 1e-15);
    CHECK_NEAR(w, 2 * 0.9, 1e-15); /* max(max3(max), max3(min)) */
    f.refl_falloff = 2;
    lz_shade_reflectivity(&f, 0.6, 1, rgb(1, 1, 1), &r, &w); /* frac = 0.4^2 */
    CHECK_NEAR(r.r, 0.16 * 0.9 + 0.84 * 0.1, 1e-15);
    /* Head-on: exactly min; grazing: exactly max. */
    lz_shade_reflectivity(&f, 1.0, 1, rgb(1, 1, 1), &r, &w);
    CHECK_NEAR(r.r, 0.1, 0);
    f.refl_falloff = 1;
    lz_shade_reflectivity(&f, 0.0, 1, rgb(1, 1, 1), &r, &w);
    CHECK_NEAR(r.r, 0.9, 0);
}

TEST(shade_reflection_fresnel_values)
{
    lz_finish f = fin();
    f.refl_fresnel = 1;
    f.refl_min = rgb(0, 0, 0);
    f.refl_max = rgb(1, 1, 1);
    lz_rgb r;
    double w = 1;
    /* n = 1.5 head-on: g = 1.5, F = 1/2 (0.5/2.5)^2 (1 + (2.5-1)^2/(0.5+1)^2) = 0.04. */
    lz_shade_reflectivity(&f, 1.0, 1.5, rgb(1, 1, 1), &r, &w);
    CHECK_NEAR(r.r, 0.04, 1e-15);
    CHECK_NEAR(w, 0.04, 1e-15);
    /* n = 1.5 at cos 0.5: g^2 = 2.25 + 0.25 - 1 = 1.5. */
    double c = 0.5, g = sqrt(1.5);
    double F = 0.5 * (g - c) * (g - c) / ((g + c) * (g + c)) *
               (1 + pow(c * (g + c) - 1, 2) / pow(c * (g - c) + 1, 2));
    w = 1;
    lz_shade_reflectivity(&f, c, 1.5, rgb(1, 1, 1), &r, &w);
    CHECK_NEAR(r.g, F, 1e-15);
    /* n = 1 (the 3.7 bug inside glass): F = 0, exactly min. */
    lz_shade_reflectivity(&f, 0.7, 1.0, rgb(1, 1, 1), &r, &w);
    CHECK_NEAR(r.b, 0, 1e-15);
    /* Inside glass past the critical angle, g^2 <= 0: refl = max. */
    lz_shade_reflectivity(&f, 0.5, 1 / 1.5, rgb(1, 1, 1), &r, &w);
    CHECK_NEAR(r.r, 1, 0);
}

TEST(shade_reflection_metallic)
{
    lz_finish f = fin();
    f.refl_min = f.refl_max = rgb(0.8, 0.8, 0.8);
    f.refl_metallic = 1;
    lz_rgb r;
    double w = 1;
    double F = lz_metallic_fresnel(0.5);
    lz_shade_reflectivity(&f, 0.5, 1, rgb(1, 0.5, 0.25), &r, &w);
    CHECK_NEAR(r.r, 0.8, 1e-15);
    CHECK_NEAR(r.g, 0.8 * (1 + (1 - F) * (0.5 - 1)), 1e-15);
    CHECK_NEAR(r.b, 0.8 * (1 + (1 - F) * (0.25 - 1)), 1e-15);
    CHECK_NEAR(w, 0.8, 1e-15); /* the weight is taken before the metallic tint */
}

TEST(shade_conserve_energy_factor)
{
    lz_rgb k = lz_shade_conserve(rgb(0.3, 0, -0.2)); /* min(1, 1 - refl) */
    CHECK_NEAR(k.r, 0.7, 1e-15);
    CHECK_NEAR(k.g, 1, 0);
    CHECK_NEAR(k.b, 1, 0);
}

TEST(shade_chapter_blinn_model)
{
    lz_finish f = fin();
    f.specular_model = LZ_SPECULAR_BLINN;
    f.ks = 0.5;
    f.kn = 4;
    lz_rgb d, h;
    /* V = -D = -z, L = -z: H = N, term ks * 1. */
    lz_shade_light(&f, rgb(1, 1, 1), 1, v3(0, 0, 1), v3(0, 0, -1), v3(0, 0, -1), 1.0,
                   rgb(1, 1, 1), 0, 0, &d, &h);
    CHECK_NEAR(h.r, 0.5, 1e-15);
}

TEST(shade_chapter_phong_and_romney)
{
    lz_finish f = fin();
    f.ks = 0.5;
    f.kn = 3;
    f.specular_model = LZ_SPECULAR_PHONG;
    /* N = -z, L = (0.6, 0, -0.8): R = 2N(N.L) - L = (-0.6, 0, -0.8); V = -z: R.V = 0.8. */
    CHECK_NEAR(lz_shade_chapter_highlight(&f, v3(0, 0, 1), v3(0, 0, -1), v3(0.6, 0, -0.8), 1),
               0.5 * pow(0.8, 3), 1e-15);
    f.specular_model = LZ_SPECULAR_ROMNEY;
    /* (N.L)^2 / d^4 = 0.64 / 16 at d = 2. */
    CHECK_NEAR(lz_shade_chapter_highlight(&f, v3(0, 0, 1), v3(0, 0, -1), v3(0.6, 0, -0.8), 2),
               0.5 * 0.64 / 16, 1e-15);
    /* POV-Ray's model ignores k_s. */
    f.specular_model = LZ_SPECULAR_POV;
    CHECK_NEAR(lz_shade_chapter_highlight(&f, v3(0, 0, 1), v3(0, 0, -1), v3(0.6, 0, -0.8), 2), 0,
               0);
}
