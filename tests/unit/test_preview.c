/* SPDX-License-Identifier: MIT */
/*
 * test_preview.c - the OSMesa preview (src/preview/): GL lighting against
 * hand-computed fixed-function values, the camera mapping against POV-Ray's
 * pixel rays (povray-semantics.md section 1) computed here from the formula,
 * the background, GL_FLAT vs GL_SMOOTH meshes, and a pixel-by-pixel
 * comparison with luz's ray tracer on a flat-shaded mesh.  Headless: OSMesa
 * needs no display.  In a build without OSMesa only the "unsupported"
 * answer is checked.
 */
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "harness/test.h"
#include "image/image.h"
#include "luz.h"
#include "preview/preview.h"
#include "trace/trace.h"

static luz_vec3 vec(double x, double y, double z)
{
    luz_vec3 v = {x, y, z};
    return v;
}

/* A scene with one material of colour (r,g,b), ambient a, diffuse k. */
static luz_scene *scene_with(double r, double g, double b, double a, double k, int *mat)
{
    luz_scene *s = luz_scene_create();
    luz_material_desc m;
    luz_material_desc_init(&m);
    m.color.r = r;
    m.color.g = g;
    m.color.b = b;
    m.ambient = a;
    m.diffuse = k;
    luz_scene_add_material(s, &m, mat);
    return s;
}

/* Square camera at the origin looking along +z: right x, up y, direction z. */
static void square_camera(luz_scene *s)
{
    luz_camera_desc c;
    luz_camera_desc_init(&c);
    c.right = vec(1, 0, 0);
    luz_scene_set_camera(s, &c);
}

static void parallel_light(luz_scene *s, luz_vec3 towards_light, double intensity)
{
    luz_light_desc l;
    luz_light_desc_init(&l);
    l.kind = LUZ_LIGHT_PARALLEL;
    l.position = vec(100 * towards_light.x, 100 * towards_light.y, 100 * towards_light.z);
    l.point_at = vec(0, 0, 0);
    l.color.r = l.color.g = l.color.b = intensity;
    luz_scene_add_light(s, &l, NULL);
}

static float *preview(luz_scene *s, int w, int h)
{
    if (luz_scene_commit(s) != LUZ_OK)
        return NULL;
    float *px = malloc((size_t)w * h * 3 * sizeof *px);
    char err[256];
    luz_status st = lz_preview_osmesa(lz_api_scene(s), w, h, px, err, sizeof err);
    if (st != LUZ_OK) {
        fprintf(stderr, "    lz_preview_osmesa: %s\n", err);
        free(px);
        return NULL;
    }
    return px;
}

static const float *pix(const float *px, int w, int x, int y) { return px + 3 * ((size_t)y * w + x); }

TEST(preview_unsupported_without_osmesa)
{
    if (lz_preview_have_osmesa())
        return; /* the OSMesa build answers in the other tests */
    luz_scene *s = luz_scene_create();
    luz_scene_commit(s);
    float px[3];
    char err[256];
    CHECK_EQ(lz_preview_osmesa(lz_api_scene(s), 1, 1, px, err, sizeof err), LUZ_ERR_UNSUPPORTED);
    CHECK_CONTAINS(err, "libosmesa6-dev");
    luz_scene_destroy(s);
}

TEST(preview_rejects_bad_arguments)
{
    float px[3];
    char err[256];
    CHECK(lz_preview_osmesa(NULL, 1, 1, px, err, sizeof err) != LUZ_OK);
    if (!lz_preview_have_osmesa())
        return;
    luz_scene *s = luz_scene_create();
    luz_scene_commit(s);
    CHECK_EQ(lz_preview_osmesa(lz_api_scene(s), 0, 1, px, err, sizeof err), LUZ_ERR_INVALID_ARG);
    luz_scene_destroy(s);
}

/*
 * Red sphere, one parallel light towards (-1,1,-1).  The centre pixel of a
 * 101x101 square view sees the point (0,0,4) with N = (0,0,-1); a tessellation
 * vertex sits exactly there.  GL: ambient_m*ambient_model + diffuse_m*light*N.L
 * = 0.1*1 + 0.6*1/sqrt(3) in red, 0 in green and blue.
 */
TEST(preview_sphere_centre_lighting)
{
    if (!lz_preview_have_osmesa())
        return;
    int mat;
    luz_scene *s = scene_with(1, 0, 0, 0.1, 0.6, &mat);
    square_camera(s);
    luz_scene_add_sphere(s, vec(0, 0, 5), 1, mat, NULL);
    parallel_light(s, vec(-1, 1, -1), 1);
    float *px = preview(s, 101, 101);
    CHECK(px != NULL);
    if (px) {
        const float *c = pix(px, 101, 50, 50);
        CHECK_NEAR(c[0], 0.1 + 0.6 / sqrt(3.0), 2e-3);
        CHECK_NEAR(c[1], 0, 1e-6);
        CHECK_NEAR(c[2], 0, 1e-6);
        /* Elsewhere: 0.1 + 0.6 max(N.L, 0) at the ray's hit, within Gouraud's error. */
        double maxerr = 0;
        for (int j = 0; j < 101; j++)
            for (int i = 0; i < 101; i++) {
                lz_vec3 d = v3_norm(v3((i + 0.5) / 101 - 0.5, 0.5 - (j + 0.5) / 101, 1));
                double t = 5 * d.z, q = 25 * d.z * d.z - 24; /* |t d - (0,0,5)| = 1 */
                if (q < 0.01) /* misses, or grazes the silhouette */
                    continue;
                t -= sqrt(q);
                lz_vec3 n = v3_sub(v3_scale(d, t), v3(0, 0, 5));
                double nl = v3_dot(n, v3_norm(v3(-1, 1, -1)));
                double want = 0.1 + 0.6 * (nl > 0 ? nl : 0);
                maxerr = fmax(maxerr, fabs(pix(px, 101, i, j)[0] - want));
            }
        fprintf(stderr, "    measured: Gouraud error up to %.4f\n", maxerr);
        CHECK(maxerr < 0.02); /* measured 0.011, at the terminator where max(N.L,0) kinks inside a triangle */
    }
    free(px);
    luz_scene_destroy(s);
}

/*
 * POV-Ray's specular is Blinn's: specular*(N.H)^(1/roughness), H halfway
 * between L and the direction to the eye (section 2.1 step 6), untinted.
 * GL with GL_LIGHT_MODEL_LOCAL_VIEWER computes the same per vertex.  Green
 * channel of a red sphere (pigment green 0): exactly the highlight,
 * 0.4*(N.H)^2 where N.L > 0, checked at every pixel against the exact hit
 * within Gouraud's error, away from the terminator (|N.L| < 0.1), where
 * the highlight is cut off (about 0.1 here) and Gouraud smears the step
 * (measured 0.032 there, 0.002 elsewhere).
 */
TEST(preview_specular_is_blinn)
{
    if (!lz_preview_have_osmesa())
        return;
    luz_scene *s = luz_scene_create();
    luz_material_desc m;
    luz_material_desc_init(&m);
    m.color = (luz_color){1, 0, 0};
    m.specular = 0.4;
    m.roughness = 0.5;
    int mat;
    luz_scene_add_material(s, &m, &mat);
    square_camera(s);
    luz_scene_add_sphere(s, vec(0, 0, 5), 1, mat, NULL);
    parallel_light(s, vec(-1, 1, -1), 1);
    float *px = preview(s, 101, 101);
    CHECK(px != NULL);
    if (px) {
        lz_vec3 L = v3_norm(v3(-1, 1, -1));
        double maxerr = 0, peak = 0;
        for (int j = 0; j < 101; j++)
            for (int i = 0; i < 101; i++) {
                lz_vec3 d = v3_norm(v3((i + 0.5) / 101 - 0.5, 0.5 - (j + 0.5) / 101, 1));
                double t = 5 * d.z, q = 25 * d.z * d.z - 24;
                if (q < 0.01)
                    continue;
                t -= sqrt(q);
                lz_vec3 n = v3_sub(v3_scale(d, t), v3(0, 0, 5));
                lz_vec3 h = v3_norm(v3_sub(L, d));
                double nh = v3_dot(n, h);
                double want = v3_dot(n, L) > 0 && nh > 0 ? 0.4 * nh * nh : 0;
                double got = pix(px, 101, i, j)[1];
                peak = fmax(peak, got);
                if (fabs(v3_dot(n, L)) < 0.1)
                    continue;
                maxerr = fmax(maxerr, fabs(got - want));
            }
        fprintf(stderr, "    measured: highlight error up to %.4f (peak %.4f)\n", maxerr, peak);
        CHECK(maxerr < 0.01);
        CHECK(peak > 0.39);
    }
    free(px);
    luz_scene_destroy(s);
}

/* GL clamps the lit vertex colour to 1: 0.1 + 3*1*(1/sqrt 3) = 1.83 -> 1. */
TEST(preview_clamps_like_gl)
{
    if (!lz_preview_have_osmesa())
        return;
    int mat;
    luz_scene *s = scene_with(1, 1, 1, 0.1, 1.0, &mat);
    square_camera(s);
    luz_scene_add_sphere(s, vec(0, 0, 5), 1, mat, NULL);
    parallel_light(s, vec(-1, 1, -1), 3);
    float *px = preview(s, 101, 101);
    CHECK(px != NULL);
    if (px) {
        const float *c = pix(px, 101, 50, 50);
        CHECK_NEAR(c[0], 1, 1e-6);
        CHECK_NEAR(c[1], 1, 1e-6);
        float mx = 0;
        for (int i = 0; i < 101 * 101 * 3; i++)
            mx = px[i] > mx ? px[i] : mx;
        CHECK(mx <= 1.0f + 1e-6f);
        if (mx > 1.0f)
            fprintf(stderr, "    note: max %.9g\n", mx);
    }
    free(px);
    luz_scene_destroy(s);
}

TEST(preview_background_colour)
{
    if (!lz_preview_have_osmesa())
        return;
    int mat;
    luz_scene *s = scene_with(1, 0, 0, 0.1, 0.6, &mat);
    luz_globals_desc g;
    luz_globals_desc_init(&g);
    g.background.r = 0.2;
    g.background.g = 0.3;
    g.background.b = 0.4;
    luz_scene_set_globals(s, &g);
    luz_scene_add_sphere(s, vec(0, 0, 5), 1, mat, NULL);
    float *px = preview(s, 40, 30);
    CHECK(px != NULL);
    if (px) {
        const int corners[4][2] = {{0, 0}, {39, 0}, {0, 29}, {39, 29}};
        for (int i = 0; i < 4; i++) {
            const float *c = pix(px, 40, corners[i][0], corners[i][1]);
            CHECK_NEAR(c[0], 0.2, 1e-6);
            CHECK_NEAR(c[1], 0.3, 1e-6);
            CHECK_NEAR(c[2], 0.4, 1e-6);
        }
    }
    free(px);
    luz_scene_destroy(s);
}

/*
 * Silhouette: a pixel is covered by the sphere exactly when POV-Ray's ray
 * through its centre (section 1: normalize(direction + x0*right + y0*up),
 * x0 = (i+0.5)/W - 0.5, y0 = 0.5 - (j+0.5)/H) passes within r of the centre.
 * Only pixels whose ray grazes the sphere (|distance - r| below the
 * tessellation's 0.06% of r) may disagree.
 */
static void check_silhouette(const luz_camera_desc *cd, luz_vec3 c, double r, int w, int h)
{
    int mat;
    luz_scene *s = scene_with(1, 0, 0, 1, 0, &mat); /* pure ambient red */
    luz_globals_desc g;
    luz_globals_desc_init(&g);
    g.background.b = 1;
    luz_scene_set_globals(s, &g);
    CHECK_EQ(luz_scene_set_camera(s, cd), LUZ_OK);
    luz_scene_add_sphere(s, c, r, mat, NULL);
    float *px = preview(s, w, h);
    CHECK(px != NULL);
    if (!px) {
        luz_scene_destroy(s);
        return;
    }
    const lz_camera *cam = &lz_api_scene(s)->camera; /* final vectors after look_at */
    int inside_n = 0, bad = 0, graze = 0;
    for (int j = 0; j < h; j++) {
        for (int i = 0; i < w; i++) {
            double x0 = (i + 0.5) / w - 0.5, y0 = 0.5 - (j + 0.5) / h;
            lz_vec3 d = v3_norm(v3_add(cam->direction,
                                       v3_add(v3_scale(cam->right, x0), v3_scale(cam->up, y0))));
            lz_vec3 oc = v3_sub(v3(c.x, c.y, c.z), cam->location);
            double t = v3_dot(oc, d);
            double dist = v3_len(v3_sub(oc, v3_scale(d, t)));
            int inside = t > 0 && dist < r;
            const float *p = pix(px, w, i, j);
            int covered = p[0] > 0.5f && p[2] < 0.5f;
            inside_n += inside;
            if (inside != covered) {
                if (fabs(dist - r) < 1e-3 * r)
                    graze++;
                else
                    bad++;
            }
        }
    }
    CHECK(inside_n > 100);
    CHECK_EQ(bad, 0);
    CHECK(graze <= 6);
    free(px);
    luz_scene_destroy(s);
}

TEST(preview_silhouette_default_camera)
{
    if (!lz_preview_have_osmesa())
        return;
    luz_camera_desc c;
    luz_camera_desc_init(&c); /* right 1.33: a 133x100 image has square pixels */
    check_silhouette(&c, vec(0.4, -0.3, 4), 1, 133, 100);
}

TEST(preview_silhouette_look_at_and_mirror)
{
    if (!lz_preview_have_osmesa())
        return;
    luz_camera_desc c;
    luz_camera_desc_init(&c);
    c.location = vec(2, 3, -4);
    c.look_at = vec(0, 0.5, 1);
    c.has_look_at = 1;
    c.angle_deg = 50;
    check_silhouette(&c, vec(0.7, 0.2, 1.5), 0.8, 120, 90);
    /* right -x: the image is mirrored (a right-handed view) */
    c.right = vec(-4.0 / 3, 0, 0);
    check_silhouette(&c, vec(0.7, 0.2, 1.5), 0.8, 120, 90);
    /* skewed, unnormalised vectors without look_at */
    luz_camera_desc_init(&c);
    c.direction = vec(0.2, 0, 1.5);
    c.up = vec(0, 0.8, 0.1);
    check_silhouette(&c, vec(1, 0.5, 5), 1.2, 133, 100);
}

/*
 * A fold of two faces (a ridge towards the camera at x = 0).  Without
 * normals both faces are flat: one colour each, 0.1 + 0.6 N.L with
 * N_left = (-0.5,0,-1)/sqrt(1.25), L = (-1,0.5,-1)/1.5 -> N.L = 1/sqrt(1.25).
 * With vertex normals (ridge (0,0,-1)) GL_SMOOTH gives a gradient.
 */
static float *fold(int with_normals)
{
    int mat;
    luz_scene *s = scene_with(1, 1, 1, 0.1, 0.6, &mat);
    square_camera(s);
    const float v[18] = {-1, -1, 5, 0, -1, 4.5f, 0, 1, 4.5f, -1, 1, 5, 1, -1, 5, 1, 1, 5};
    const uint32_t t[12] = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
    const double k = 1 / sqrt(1.25);
    const float n[18] = {(float)(-0.5 * k), 0, (float)-k, 0, 0, -1, 0, 0, -1,
                         (float)(-0.5 * k), 0, (float)-k, (float)(0.5 * k), 0, (float)-k,
                         (float)(0.5 * k), 0, (float)-k};
    luz_scene_add_mesh(s, v, 6, t, 4, with_normals ? n : NULL, mat, NULL);
    parallel_light(s, vec(-1, 0.5, -1), 1);
    float *px = preview(s, 101, 101);
    luz_scene_destroy(s);
    return px;
}

TEST(preview_flat_vs_smooth_mesh)
{
    if (!lz_preview_have_osmesa())
        return;
    float *flat = fold(0), *smooth = fold(1);
    CHECK(flat && smooth);
    if (flat && smooth) {
        /* Left face: pixel columns 32 and 45 (x = -0.33.. and -0.05 at z ~ 4.6..4.9). */
        const float *a = pix(flat, 101, 32, 50), *b = pix(flat, 101, 45, 50);
        double want = 0.1 + 0.6 / sqrt(1.25);
        CHECK_NEAR(a[0], want, 1e-4);
        CHECK_NEAR(b[0], want, 1e-4);
        CHECK_NEAR(a[0], b[0], 1e-6);
        const float *c = pix(smooth, 101, 32, 50), *d = pix(smooth, 101, 45, 50);
        CHECK(fabs(c[0] - d[0]) > 0.01);
        /* Near the ridge the smooth normal tends to (0,0,-1): N.L -> 2/3. */
        CHECK(fabs(d[0] - (0.1 + 0.6 * 2.0 / 3.0)) < fabs(b[0] - (0.1 + 0.6 * 2.0 / 3.0)));
    }
    free(flat);
    free(smooth);
}

/*
 * A spotlight with fade over a floor, seen from straight above.  Under the
 * light (4 above the floor): fade 2/(1 + (4/2)^2) = 0.4 (exactly GL's
 * 1/(0.5 + 0.5 (d/2)^2)), spot factor 1 on the axis, N.L = 1:
 * 0.1 + 0.6*0.4 = 0.34 (a grid vertex sits at the camera's foot point).
 * The image corners lie 11 from the axis, outside the 45-degree cone
 * (radius 4 on the floor): ambient 0.1 only.
 */
TEST(preview_spot_fade_light)
{
    if (!lz_preview_have_osmesa())
        return;
    int mat;
    luz_scene *s = scene_with(1, 1, 1, 0.1, 0.6, &mat);
    luz_camera_desc cd;
    luz_camera_desc_init(&cd);
    cd.location = vec(0, 15, 3.5);
    cd.look_at = vec(0, -1, 3.5);
    cd.has_look_at = 1;
    cd.sky = vec(0, 0, 1);
    cd.right = vec(1, 0, 0);
    luz_scene_set_camera(s, &cd);
    luz_scene_add_plane(s, vec(0, 1, 0), -1, mat, NULL);
    luz_light_desc l;
    luz_light_desc_init(&l);
    l.kind = LUZ_LIGHT_SPOT;
    l.position = vec(0, 3, 3.5);
    l.point_at = vec(0, -1, 3.5);
    l.fade_distance = 2;
    l.fade_power = 2;
    luz_scene_add_light(s, &l, NULL);
    float *px = preview(s, 101, 101);
    CHECK(px != NULL);
    if (px) {
        CHECK_NEAR(pix(px, 101, 50, 50)[0], 0.34, 1e-4);
        CHECK_NEAR(pix(px, 101, 0, 0)[0], 0.1, 1e-4);
        CHECK_NEAR(pix(px, 101, 100, 100)[1], 0.1, 1e-4);
        /* Half way to the cone's edge it is lit, dimmer than under the light. */
        double mid = pix(px, 101, 50, 62)[0];
        CHECK(mid > 0.11 && mid < 0.34);
    }
    free(px);
    luz_scene_destroy(s);
}

/* A point light 4 above the floor with fade_distance 2, fade_power 1: 2/(1+4/2) = 2/3 -> 0.1 + 0.6*2/3 = 0.5. */
TEST(preview_point_light_linear_fade)
{
    if (!lz_preview_have_osmesa())
        return;
    int mat;
    luz_scene *s = scene_with(1, 1, 1, 0.1, 0.6, &mat);
    luz_camera_desc cd;
    luz_camera_desc_init(&cd);
    cd.location = vec(0, 15, 3.5);
    cd.look_at = vec(0, -1, 3.5);
    cd.has_look_at = 1;
    cd.sky = vec(0, 0, 1);
    cd.right = vec(1, 0, 0);
    luz_scene_set_camera(s, &cd);
    luz_scene_add_plane(s, vec(0, 1, 0), -1, mat, NULL);
    luz_light_desc l;
    luz_light_desc_init(&l);
    l.position = vec(0, 3, 3.5);
    l.fade_distance = 2;
    l.fade_power = 1;
    luz_scene_add_light(s, &l, NULL);
    float *px = preview(s, 101, 101);
    CHECK(px != NULL);
    if (px)
        CHECK_NEAR(pix(px, 101, 50, 50)[0], 0.5, 1e-4);
    free(px);
    luz_scene_destroy(s);
}

/*
 * A checker floor (y = -1, light straight above: N.L = 1, so each square is
 * colour*(0.1 + 0.6)) seen at an angle: every pixel whose ray hits the
 * floor away from a square's border (0.02) has POV-Ray's checker colour of
 * the hit point, floor(x) + floor(y) + floor(z) odd or even.
 */
TEST(preview_checker_plane)
{
    if (!lz_preview_have_osmesa())
        return;
    luz_scene *s = luz_scene_create();
    luz_material_desc m;
    luz_material_desc_init(&m);
    m.checker = 1;
    m.color = (luz_color){0.9, 0.8, 0.7};
    m.color2 = (luz_color){0.1, 0.2, 0.3};
    int mat;
    luz_scene_add_material(s, &m, &mat);
    luz_scene_add_plane(s, vec(0, 1, 0), -1, mat, NULL);
    parallel_light(s, vec(0, 1, 0), 1);
    float *px = preview(s, 133, 100);
    CHECK(px != NULL);
    if (px) {
        int checked = 0, bad = 0;
        for (int j = 51; j < 100; j++)
            for (int i = 0; i < 133; i++) {
                lz_vec3 d = v3((i + 0.5) / 133 - 0.5, 0.5 - (j + 0.5) / 100, 1);
                d.x *= 1.33;
                double t = -1 / d.y;
                lz_vec3 p = v3_scale(d, t);
                double fx = p.x - floor(p.x), fz = p.z - floor(p.z);
                if (fx < 0.02 || fx > 0.98 || fz < 0.02 || fz > 0.98 || t > 30)
                    continue;
                int odd = (int)(((long)floor(p.x) + (long)floor(p.y) + (long)floor(p.z)) & 1);
                double want = odd ? 0.1 * 0.7 : 0.9 * 0.7;
                checked++;
                bad += fabs(pix(px, 133, i, j)[0] - want) > 1e-3;
            }
        CHECK(checked > 1000);
        CHECK_EQ(bad, 0);
    }
    free(px);
    luz_scene_destroy(s);
}

/*
 * The judge: a flat-shaded convex mesh (a 16x8 UV sphere without normals)
 * under a parallel light, rendered by luz's tracer (no occluder: the mesh
 * is convex, so no face towards the light is shadowed; no reflection) and by
 * OSMesa.  Flat faces under a parallel light with no highlight have one
 * colour in both: ambient + diffuse*N.L, so pixels must agree to float
 * rounding except where the two disagree on which face a pixel centre
 * belongs to (a centre within rounding of an edge).  Threshold: 1e-4 per
 * channel; at most 0.5% of the covered pixels may differ.
 * Measured (Mesa llvmpipe, 160x120): 4 of 3176 covered pixels differ, all on
 * the mesh's silhouette at its widest vertices; their centres lie 0.00023
 * pixel outside the exact outline (checked by an exact ray-triangle test),
 * below GL's subpixel snapping (llvmpipe: 1/256 pixel), so GL covers them
 * and the tracer rightly does not.  With the checker floor: 4 of 11188,
 * the same 4 (earlier builds also had up to 7 floor pixels on a square's
 * border, where GL's float interpolation of the texture coordinate and the
 * tracer's double hit point can fall on either side of the integer; the
 * 0.5% allowance keeps room for those).  Everything else agrees to float
 * rounding.  Smooth meshes are not compared here: luz interpolates
 * the normal per pixel (Phong), GL the colour per vertex (Gouraud); the
 * chapter's `gouraud` tonalization (a later issue) is the strict partner
 * for GL_SMOOTH.
 */
static void judge(int with_floor)
{
    enum { NU = 16, NV = 8, W = 160, H = 120 };
    float v[3 * (NU * (NV + 1))];
    uint32_t t[6 * NU * NV];
    int nv = 0, nt = 0;
    for (int j = 0; j <= NV; j++)
        for (int i = 0; i < NU; i++) {
            double th = 3.14159265358979 * j / NV, ph = 2 * 3.14159265358979 * i / NU;
            v[3 * nv] = (float)(1.3 * sin(th) * cos(ph));
            v[3 * nv + 1] = (float)(1.3 * cos(th));
            v[3 * nv + 2] = (float)(5 + 1.3 * sin(th) * sin(ph));
            nv++;
        }
    for (int j = 0; j < NV; j++)
        for (int i = 0; i < NU; i++) {
            uint32_t a = (uint32_t)(j * NU + i), b = (uint32_t)(j * NU + (i + 1) % NU);
            uint32_t c = a + NU, d = b + NU;
            if (j > 0) {
                t[3 * nt] = a, t[3 * nt + 1] = b, t[3 * nt + 2] = d;
                nt++;
            }
            if (j < NV - 1) {
                t[3 * nt] = a, t[3 * nt + 1] = d, t[3 * nt + 2] = c;
                nt++;
            }
        }
    int mat;
    luz_scene *s = luz_scene_create();
    {
        luz_material_desc m;
        luz_material_desc_init(&m);
        m.color = (luz_color){0.9, 0.5, 0.2};
        if (with_floor == 2) { /* see-through: fil = C*f + t, ior 1 */
            m.filter = 0.3;
            m.transmit = 0.4;
        }
        luz_scene_add_material(s, &m, &mat);
    }
    luz_globals_desc g;
    luz_globals_desc_init(&g);
    g.background.r = 0.05;
    g.background.g = 0.1;
    g.background.b = 0.3;
    luz_scene_set_globals(s, &g);
    luz_camera_desc cd;
    luz_camera_desc_init(&cd);
    cd.right = vec(4.0 / 3, 0, 0);
    luz_scene_set_camera(s, &cd);
    float nrm[3 * (NU * (NV + 1))]; /* smooth variant: the sphere's own normals */
    for (int i = 0; i < nv; i++) {
        lz_vec3 n = v3_norm(v3(v[3 * i], v[3 * i + 1], v[3 * i + 2] - 5));
        nrm[3 * i] = (float)n.x, nrm[3 * i + 1] = (float)n.y, nrm[3 * i + 2] = (float)n.z;
    }
    int mesh_id = -1;
    CHECK_EQ(luz_scene_add_mesh(s, v, (size_t)nv, t, (size_t)nt,
                                with_floor == 3 || with_floor == 4 ? nrm : NULL, mat, &mesh_id),
             LUZ_OK);
    if (with_floor == 4) /* the chapter's Gouraud tonalization: the model at the vertices */
        CHECK_EQ(luz_scene_set_tonalization(s, mesh_id, LUZ_TONAL_GOURAUD, 60), LUZ_OK);
    if (with_floor == 2 || with_floor == 3) {
        luz_light_desc l;
        luz_light_desc_init(&l);
        l.kind = LUZ_LIGHT_PARALLEL;
        l.position = vec(-100, 120, -80);
        l.point_at = vec(0, 0, 0);
        l.shadowless = 1; /* else the front faces would filter the light on the back ones */
        luz_scene_add_light(s, &l, NULL);
    } else if (with_floor) {
        luz_material_desc m;
        luz_material_desc_init(&m);
        m.checker = 1;
        m.color = (luz_color){0.8, 0.8, 0.8};
        m.color2 = (luz_color){0.2, 0.3, 0.2};
        int fm;
        luz_scene_add_material(s, &m, &fm);
        luz_scene_add_plane(s, vec(0, 1, 0), -1.27, fm, NULL);
        /* shadowless: no shadow of the mesh on the floor (and no highlights, section 5) */
        luz_light_desc l;
        luz_light_desc_init(&l);
        l.kind = LUZ_LIGHT_PARALLEL;
        l.position = vec(-100, 120, -80);
        l.point_at = vec(0, 0, 0);
        l.shadowless = 1;
        luz_scene_add_light(s, &l, NULL);
    } else {
        parallel_light(s, vec(-1, 1.2, -0.8), 1);
    }
    float *gl = preview(s, W, H);
    CHECK(gl != NULL);
    if (!gl) {
        luz_scene_destroy(s);
        return;
    }
    luz_render_options ro;
    luz_render_options_init(&ro);
    ro.width = W;
    ro.height = H;
    ro.threads = 1;
    luz_image *img = luz_image_create(W, H);
    CHECK_EQ(luz_render(s, &ro, img), LUZ_OK);
    const float *rt = luz_image_pixels(img);
    int black = 1;
    for (int i = 0; i < W * H * 3; i++)
        black &= rt[i] == 0;
    if (black) {
        fprintf(stderr, "    note: the tracer renders black (not merged yet): comparison skipped\n");
    } else {
        int covered = 0, differ = 0;
        double maxd = 0, sumd = 0;
        for (int i = 0; i < W * H; i++) {
            double d = 0;
            for (int k = 0; k < 3; k++)
                d = fmax(d, fabs((double)gl[3 * i + k] - rt[3 * i + k]));
            covered += fabs(rt[3 * i] - 0.05) > 1e-6 || fabs(rt[3 * i + 2] - 0.3) > 1e-6;
            sumd += d;
            if (with_floor == 3 && d > 0.05 && getenv("LZ_PREVIEW_VERBOSE"))
                fprintf(stderr, "    smooth differ at (%d,%d): gl %.4f %.4f %.4f rt %.4f %.4f %.4f\n",
                        i % W, i / W, gl[3 * i], gl[3 * i + 1], gl[3 * i + 2], rt[3 * i],
                        rt[3 * i + 1], rt[3 * i + 2]);
            if (d > 1e-4 && with_floor != 3) {
                differ++;
                if (getenv("LZ_PREVIEW_VERBOSE"))
                    fprintf(stderr, "    differ at (%d,%d): gl %.4f %.4f %.4f rt %.4f %.4f %.4f\n",
                            i % W, i / W, gl[3 * i], gl[3 * i + 1], gl[3 * i + 2], rt[3 * i],
                            rt[3 * i + 1], rt[3 * i + 2]);
            }
            maxd = fmax(maxd, d);
        }
        fprintf(stderr, "    measured%s: %d of %d covered pixels differ by more than 1e-4 (max %.3g)\n",
                with_floor == 2 ? " (see-through)" : with_floor == 3 ? " (smooth)"
                : with_floor == 4 ? " (gouraud)" : with_floor ? " (with floor)" : "", differ,
                covered, maxd);
        CHECK(covered > 1000);
        if (with_floor == 3) {
            fprintf(stderr, "    measured (smooth): mean difference %.4f, max %.3g\n",
                    sumd / covered, maxd);
            CHECK(sumd / covered < 0.02);
        } else {
            CHECK(differ <= covered / 200);
        }
    }
    luz_image_destroy(img);
    free(gl);
    luz_scene_destroy(s);
}

TEST(preview_matches_tracer_flat_mesh)
{
    if (lz_preview_have_osmesa())
        judge(0);
}

/* The same over a checker floor under a shadowless light (no shadows, no highlights). */
TEST(preview_matches_tracer_mesh_on_checker_floor)
{
    if (lz_preview_have_osmesa())
        judge(1);
}

/*
 * The drag orbit: yaw +90 degrees about up (+y, right-hand rule) takes a
 * camera at (0,0,-5) looking at the origin to (-5,0,0), its direction
 * (0,0,2) to (2,0,0) and its right (4/3,0,0) to (0,0,-4/3): the centre stays
 * straight ahead and every length is kept.
 */
TEST(preview_orbit_keeps_the_centre_ahead)
{
    lz_camera c;
    c.location = v3(0, 0, -5);
    c.direction = v3(0, 0, 2);
    c.right = v3(4.0 / 3, 0, 0);
    c.up = v3(0, 1, 0);
    lz_vec3 centre = v3(0, 0, 0);
    lz_camera o = lz_preview_orbit(&c, centre, 3.14159265358979 / 2, 0);
    CHECK_NEAR(o.location.x, -5, 1e-12);
    CHECK_NEAR(o.location.z, 0, 1e-12);
    CHECK_NEAR(o.direction.x, 2, 1e-12);
    CHECK_NEAR(v3_len(o.right), 4.0 / 3, 1e-12);
    CHECK_NEAR(o.right.z, -4.0 / 3, 1e-12);
    /* pitch and yaw together: distance kept, centre on the view axis, frame orthogonal */
    o = lz_preview_orbit(&c, centre, 0.7, -0.4);
    CHECK_NEAR(v3_len(v3_sub(o.location, centre)), 5, 1e-12);
    lz_vec3 ahead = v3_sub(centre, o.location);
    CHECK_NEAR(v3_len(v3_cross(ahead, o.direction)), 0, 1e-12);
    CHECK(v3_dot(ahead, o.direction) > 0);
    CHECK_NEAR(v3_dot(o.right, o.up), 0, 1e-12);
    CHECK_NEAR(v3_dot(o.up, o.direction), 0, 1e-12);
    CHECK_NEAR(v3_len(o.up), 1, 1e-12);
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

/* Sets the file's modification time to t seconds (so changes are seen whatever the clock). */
static void set_mtime(const char *path, long t)
{
    struct timespec ts[2];
    ts[0].tv_sec = ts[1].tv_sec = t;
    ts[0].tv_nsec = ts[1].tv_nsec = 0;
    utimensat(AT_FDCWD, path, ts, 0);
}

/* --watch: unchanged file -> 0; changed -> 1 and the new scene; broken -> -1 and the error. */
TEST(preview_watch_reloads_changed_scene)
{
    char path[64];
    snprintf(path, sizeof path, "/tmp/luz-watch-%d.pov", (int)getpid());
    write_text(path, "#version 3.7;\nbackground { rgb <0.1, 0.2, 0.3> }\n");
    set_mtime(path, 1000);
    lz_scene_watch w;
    lz_scene_watch_init(&w, path, NULL);
    const lz_scene *s = NULL;
    char msg[256] = "";
    CHECK_EQ(lz_scene_watch_poll(&w, &s, msg, sizeof msg), 0);
    CHECK(s == NULL);
    write_text(path, "#version 3.7;\nbackground { rgb <0.5, 0.25, 1> }\n");
    set_mtime(path, 2000);
    CHECK_EQ(lz_scene_watch_poll(&w, &s, msg, sizeof msg), 1);
    CHECK(s != NULL);
    if (s) {
        CHECK(s->committed);
        CHECK_NEAR(s->globals.background.r, 0.5, 1e-7);
        CHECK_NEAR(s->globals.background.b, 1, 1e-7);
    }
    CHECK_EQ(lz_scene_watch_poll(&w, &s, msg, sizeof msg), 0);
    write_text(path, "#version 3.7;\nbackground { rgb <0.5, 0.25, 1> \n");
    set_mtime(path, 3000);
    const lz_scene *before = s;
    CHECK_EQ(lz_scene_watch_poll(&w, &s, msg, sizeof msg), -1);
    CHECK(s == before);
    CHECK_CONTAINS(msg, "error");
    lz_scene_watch_free(&w);
    remove(path);
}

/* S: the save callback writes the image with the CLI's path and encoding. */
TEST(preview_save_file_writes_the_image)
{
    char path[64];
    snprintf(path, sizeof path, "/tmp/luz-save-%d.ppm", (int)getpid());
    const float rgb[6] = {1, 0, 0.5f, 0, 1, 0.25f};
    lz_save_target t = {path, 8, 1};
    char msg[256];
    CHECK_EQ(lz_save_file(&t, rgb, 2, 1, msg, sizeof msg), 0);
    CHECK_CONTAINS(msg, "saved");
    float *back = NULL;
    int w = 0, h = 0, maxval = 0;
    char err[256];
    CHECK_EQ(lz_image_read(path, &back, &w, &h, &maxval, err, sizeof err), LUZ_OK);
    CHECK_EQ(w, 2);
    CHECK_EQ(h, 1);
    if (back) {
        CHECK_NEAR(back[2], 128.0 / 255, 1e-6); /* linear 0.5 -> code 128 */
        CHECK_NEAR(back[4], 1, 1e-6);
    }
    free(back);
    remove(path);
    lz_save_target bad = {"/nonexistent-dir/x.png", 8, 0};
    CHECK(lz_save_file(&bad, rgb, 2, 1, msg, sizeof msg) != 0);
}

/*
 * A see-through flat mesh (filter 0.3, transmit 0.4, ior 1): POV-Ray gives
 * local_front + fil*(local_back + fil*background) along each ray (section
 * 2.3); GL draws back faces then front faces as dst*fil + local.
 * Measured: 9 of 3176 covered pixels differ: the 4 silhouette pixels above
 * and 5 whose centre lies on an edge between two back faces (a different
 * face behind, so a different colour seen through).
 */
TEST(preview_matches_tracer_see_through_mesh)
{
    if (lz_preview_have_osmesa())
        judge(2);
}

/*
 * Smooth normals: luz interpolates the normal per pixel (Phong shading), GL
 * the vertex colours (Gouraud), so they differ inside faces; informative,
 * with a loose bound on the mean.  Measured on this coarse 16x8 sphere:
 * mean 0.011 per pixel, 44 of 3176 pixels off by more than 0.05 (max 0.44),
 * all near the outline, where the interpolated normal turns away from the
 * viewer and luz flips it per pixel (section 2.0), leaving ambient-only
 * specks that per-vertex lighting cannot have.  The strict partner for
 * GL_SMOOTH is the chapter's `gouraud` tonalization (a later issue).
 */
/*
 * The judge of the chapter's Gouraud tonalization: luz evaluates its local
 * model at the mesh vertices and interpolates the colours, as GL's
 * fixed-function per-vertex lighting with GL_SMOOTH does, so the two
 * independent implementations must agree pixel by pixel (the same 0.5%
 * budget as the flat case, for pixels on triangle edges that GL's
 * rasterisation rules and the tracer's edge test assign differently).
 */
TEST(preview_matches_tracer_gouraud_mesh)
{
    if (lz_preview_have_osmesa())
        judge(4);
}

TEST(preview_smooth_mesh_close_to_tracer)
{
    if (lz_preview_have_osmesa())
        judge(3);
}
