/* SPDX-License-Identifier: MIT */
/*
 * test_api.c - the public API's own logic: camera construction (POV-Ray's
 * modifier order and look_at rule, povray-semantics.md section 1), argument
 * checks, status strings, transforms in POV-Ray's row-vector form.
 */
#include "harness/test.h"
#include "luz.h"

static luz_vec3 vec(double x, double y, double z)
{
    luz_vec3 v = {x, y, z};
    return v;
}

TEST(api_status_strings)
{
    CHECK_STR(luz_status_string(LUZ_OK), "success");
    CHECK_STR(luz_status_string(LUZ_ERR_NOMEM), "out of memory");
    CHECK_STR(luz_status_string((luz_status)999), "unknown status");
    CHECK_STR(luz_version_string(), LUZ_VERSION_STRING);
}

TEST(api_null_is_safe)
{
    luz_scene_destroy(NULL);
    luz_image_destroy(NULL);
    CHECK_EQ(luz_scene_commit(NULL), LUZ_ERR_INVALID_ARG);
    CHECK_EQ(luz_scene_load_pov_file(NULL, "x", NULL), LUZ_ERR_INVALID_ARG);
    CHECK(luz_image_create(0, 10) == NULL);
    CHECK(luz_image_create(10, -1) == NULL);
}

TEST(api_bad_arguments)
{
    luz_scene *s = luz_scene_create();
    luz_material_desc m;
    luz_material_desc_init(&m);
    int id;
    CHECK_EQ(luz_scene_add_material(s, &m, &id), LUZ_OK);
    CHECK_EQ(luz_scene_add_sphere(s, vec(0, 0, 0), 1, id + 1, NULL), LUZ_ERR_INVALID_ARG);
    CHECK_CONTAINS(luz_scene_last_error(s), "no material");
    CHECK_EQ(luz_scene_add_sphere(s, vec(0, NAN, 0), 1, id, NULL), LUZ_ERR_INVALID_ARG);
    CHECK_EQ(luz_scene_add_plane(s, vec(0, 0, 0), 1, id, NULL), LUZ_ERR_INVALID_ARG);
    const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint32_t bad[3] = {0, 1, 3};
    CHECK_EQ(luz_scene_add_mesh(s, v, 3, bad, 1, NULL, id, NULL), LUZ_ERR_INVALID_ARG);
    CHECK_CONTAINS(luz_scene_last_error(s), "out of range");
    luz_render_options o;
    luz_render_options_init(&o);
    o.width = -4;
    luz_image *img = luz_image_create(4, 4);
    CHECK_EQ(luz_render(s, &o, img), LUZ_ERR_INVALID_ARG);
    CHECK_CONTAINS(luz_scene_last_error(s), "invalid image size");
    luz_image_destroy(img);
    luz_scene_destroy(s);
}

TEST(api_transform_row_vector_form)
{
    /* translate <1,2,3> in POV's matrix form: the last row is the translation. */
    luz_transform t = luz_transform_translate(vec(1, 2, 3));
    CHECK_NEAR(t.m[9], 1, 0);
    CHECK_NEAR(t.m[10], 2, 0);
    CHECK_NEAR(t.m[11], 3, 0);
    /* scale then translate: (1,1,1) -> (2,2,2) + (1,2,3) */
    luz_transform st = luz_transform_then(luz_transform_scale(vec(2, 2, 2)), t);
    CHECK_NEAR(st.m[0], 2, 0);
    CHECK_NEAR(st.m[9], 1, 0);
    /* rotate y*90 takes +z to +x (x' = x cos b + z sin b) */
    luz_transform r = luz_transform_rotate(vec(0, 90, 0));
    /* row-vector p' = p M: p = (0,0,1) gives row 2 of M = (m6, m7, m8) */
    CHECK_NEAR(r.m[6], 1, 1e-15);
    CHECK_NEAR(r.m[8], 0, 1e-15);
}
