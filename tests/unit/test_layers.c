/* SPDX-License-Identifier: MIT */
/*
 * test_layers.c - the extra image layers (depth, normal, albedo,
 * illuminance, object) against hand-computed values on a tiny scene, and
 * their round trip through an EXR file read back with OpenEXR.
 */
#include <stdlib.h>

#include "harness/test.h"
#include "image/image.h"
#include "luz.h"

static luz_vec3 vec(double x, double y, double z)
{
    luz_vec3 v = {x, y, z};
    return v;
}

/*
 * Camera at the origin looking along +z; a sphere of radius 1 at z = 5 and a
 * plane far behind it; a point light of colour <1, 0.5, 0.25> at the camera.
 * At the centre pixel: depth 4, normal -z, N.L = 1, so illuminance = light.
 */
static luz_scene *tiny_scene(void)
{
    luz_scene *s = luz_scene_create();
    luz_camera_desc cam;
    luz_camera_desc_init(&cam);
    cam.right = vec(1, 0, 0); /* square pixels for a 9x9 image */
    luz_scene_set_camera(s, &cam);
    luz_material_desc m;
    luz_material_desc_init(&m);
    m.color.r = 0.25;
    m.color.g = 0.5;
    m.color.b = 0.75;
    int mat;
    luz_scene_add_material(s, &m, &mat);
    luz_scene_add_sphere(s, vec(0, 0, 5), 1, mat, NULL);
    luz_light_desc l;
    luz_light_desc_init(&l);
    l.color.r = 1;
    l.color.g = 0.5;
    l.color.b = 0.25;
    luz_scene_add_light(s, &l, NULL);
    luz_scene_commit(s);
    return s;
}

static luz_image *render_layers(luz_scene *s)
{
    luz_image *img = luz_image_create(9, 9);
    luz_render_options o;
    luz_render_options_init(&o);
    o.width = o.height = 9;
    o.threads = 1;
    o.layers = (1u << LUZ_LAYER_COUNT) - 1;
    CHECK_EQ(luz_render(s, &o, img), LUZ_OK);
    return img;
}

TEST(layers_hand_computed_values)
{
    luz_scene *s = tiny_scene();
    luz_image *img = render_layers(s);
    int ch = 0;
    const size_t c = 4 * 9 + 4, corner = 0;
    const float *depth = luz_image_layer(img, LUZ_LAYER_DEPTH, &ch);
    CHECK(depth && ch == 1);
    CHECK_NEAR(depth[c], 4.0, 1e-6);
    CHECK(isinf(depth[corner]));
    const float *n = luz_image_layer(img, LUZ_LAYER_NORMAL, &ch);
    CHECK(n && ch == 3);
    CHECK_NEAR(n[3 * c + 2], -1.0, 1e-6);
    CHECK_NEAR(n[3 * corner + 2], 0.0, 0);
    const float *a = luz_image_layer(img, LUZ_LAYER_ALBEDO, &ch);
    CHECK_NEAR(a[3 * c], 0.25, 1e-7);
    CHECK_NEAR(a[3 * c + 2], 0.75, 1e-7);
    const float *il = luz_image_layer(img, LUZ_LAYER_ILLUMINANCE, &ch);
    CHECK_NEAR(il[3 * c], 1.0, 1e-6);
    CHECK_NEAR(il[3 * c + 1], 0.5, 1e-6);
    CHECK_NEAR(il[3 * c + 2], 0.25, 1e-6);
    /* Off-centre pixel (5,4): the sphere point seen there has N.L = cos of the
       angle between the normal and the direction back to the camera. */
    {
        double x0 = (5 + 0.5) / 9 - 0.5; /* section 1 mapping, right = 1, direction = 1 */
        double dl = sqrt(x0 * x0 + 1);
        double dx = x0 / dl, dz = 1 / dl;
        /* ray o + t d hits |p - (0,0,5)| = 1 */
        double b = dz * 5, disc = b * b - (25 - 1), t = b - sqrt(disc);
        double px = t * dx, pz = t * dz - 5; /* p - centre */
        double cosang = -(px * dx + pz * dz); /* N.L with L = -d */
        CHECK_NEAR(depth[4 * 9 + 5], t, 1e-5);
        CHECK_NEAR(il[3 * (4 * 9 + 5)], cosang, 1e-5);
    }
    const float *id = luz_image_layer(img, LUZ_LAYER_OBJECT, &ch);
    CHECK_NEAR(id[c], 1, 0);
    CHECK_NEAR(id[corner], 0, 0);
    luz_image_destroy(img);
    luz_scene_destroy(s);
}

TEST(layers_exr_round_trip)
{
    if (!luz_has_feature("openexr")) {
        printf("    skipped: this build has no OpenEXR\n");
        return;
    }
    luz_scene *s = tiny_scene();
    luz_image *img = render_layers(s);
    luz_write_options w;
    luz_write_options_init(&w);
    w.exr_layers = (1u << LUZ_LAYER_DEPTH) | (1u << LUZ_LAYER_NORMAL);
    const char *path = "build/test/layers.exr";
    CHECK_EQ(luz_image_write(img, path, &w), LUZ_OK);
    FILE *f = fopen(path, "rb");
    CHECK(f != NULL);
    unsigned char buf[1 << 16];
    size_t len = f ? fread(buf, 1, sizeof buf, f) : 0;
    if (f)
        fclose(f);
    const char *names[5] = {"R", "depth.Y", "normal.X", "normal.Y", "normal.Z"};
    float *px = NULL;
    int ww = 0, hh = 0;
    char err[256];
    CHECK_EQ(lz_exr_decode(buf, len, names, 5, &px, &ww, &hh, err, sizeof err), LUZ_OK);
    CHECK(ww == 9 && hh == 9);
    if (px) {
        const float *rgbp = luz_image_pixels(img);
        const float *depth = luz_image_layer(img, LUZ_LAYER_DEPTH, NULL);
        for (int i = 0; i < 81; i++) {
            /* half precision: 11 significant bits */
            CHECK_NEAR(px[5 * i], rgbp[3 * i], fabs(rgbp[3 * i]) / 1024 + 1e-7);
            if (isinf(depth[i]))
                CHECK(isinf(px[5 * i + 1]));
            else
                CHECK_NEAR(px[5 * i + 1], depth[i], depth[i] / 1024);
        }
        CHECK_NEAR(px[5 * 40 + 4], -1.0, 1e-3);
    }
    free(px);
    /* A layer the render did not compute is refused. */
    luz_render_options o;
    luz_render_options_init(&o);
    o.width = o.height = 9;
    CHECK_EQ(luz_render(s, &o, img), LUZ_OK);
    CHECK_EQ(luz_image_write(img, path, &w), LUZ_ERR_INVALID_ARG);
    CHECK_CONTAINS(luz_image_last_error(img), "'depth' was not computed");
    luz_image_destroy(img);
    luz_scene_destroy(s);
}
