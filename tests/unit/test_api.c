/* SPDX-License-Identifier: MIT */
/*
 * test_api.c - the public API's own logic: camera construction (POV-Ray's
 * modifier order and look_at rule, povray-semantics.md section 1), argument
 * checks, status strings, transforms in POV-Ray's row-vector form.
 */
#include "harness/test.h"
#include "luz.h"
#include "preview/preview.h"
#include "scene/scene.h"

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

/* The chapter's models through luz.h land in the scene as the parser would set them. */
TEST(api_chapter_models)
{
    luz_scene *s = luz_scene_create();
    luz_material_desc m;
    luz_material_desc_init(&m);
    m.specular_model = LUZ_SPECULAR_BLINN;
    m.ks = 0.4;
    m.blinn_half_angle_deg = 30; /* n = -ln 2 / ln cos 30deg = 4.81884... */
    int mat;
    CHECK_EQ(luz_scene_add_material(s, &m, &mat), LUZ_OK);
    const float v[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    const uint32_t t[12] = {0, 1, 2, 0, 1, 3, 0, 2, 3, 1, 2, 3};
    int mesh;
    CHECK_EQ(luz_scene_add_mesh(s, v, 4, t, 4, NULL, mat, &mesh), LUZ_OK);
    CHECK_EQ(luz_scene_set_tonalization(s, mesh, LUZ_TONAL_GOURAUD, 30), LUZ_OK);
    CHECK_EQ(luz_scene_set_tonalization(s, mesh, LUZ_TONAL_COUNT, 30), LUZ_ERR_INVALID_ARG);
    luz_light_desc l;
    luz_light_desc_init(&l);
    l.attenuation = LUZ_ATTEN_QUADRATIC;
    l.c1 = 1;
    l.c3 = 0.5;
    l.chapter_spot = 1;
    l.spot_exponent = 8;
    l.spot_cutoff_deg = 25;
    l.ambient.r = l.ambient.g = l.ambient.b = 0.2;
    CHECK_EQ(luz_scene_add_light(s, &l, NULL), LUZ_OK);
    const lz_scene *in = lz_api_scene(s);
    const lz_finish *f = &in->objects[mesh]->texture->finish;
    CHECK_EQ(f->specular_model, LZ_SPECULAR_BLINN);
    CHECK_NEAR(f->kn, 4.818841, 1e-5);
    CHECK_NEAR(f->ks, 0.4, 0);
    const lz_mesh *me = in->objects[mesh]->u.mesh.mesh;
    CHECK_EQ(me->tonal, 2);
    CHECK(me->normals != NULL); /* computed: the mesh had none */
    CHECK_EQ(in->lights[0].atten_kind, 2);
    CHECK_NEAR(in->lights[0].c3, 0.5, 0);
    CHECK(in->lights[0].chapter_spot);
    CHECK_NEAR(in->lights[0].spot_cutoff_deg, 25, 0);
    CHECK_NEAR(in->lights[0].ambient.g, 0.2, 0);
    CHECK_EQ(luz_scene_commit(s), LUZ_OK);
    luz_scene_destroy(s);
}

static double unit_sphere(void *user, double x, double y, double z)
{
    ++*(int *)user;
    return x * x + y * y + z * z - 1.0;
}

/* torus and isosurface through luz.h: hits where the formulas put them. */
TEST(api_torus_and_isosurface)
{
    luz_scene *s = luz_scene_create();
    luz_material_desc m;
    luz_material_desc_init(&m);
    int mat;
    luz_scene_add_material(s, &m, &mat);
    int torus, iso;
    CHECK_EQ(luz_scene_add_torus(s, 2, 0.5, mat, &torus), LUZ_OK);
    CHECK_EQ(luz_scene_add_torus(s, 2, 0, mat, NULL), LUZ_ERR_INVALID_ARG);
    int calls = 0;
    luz_isosurface_desc d;
    luz_isosurface_desc_init(&d);
    d.function = unit_sphere;
    d.user = &calls;
    d.container = LUZ_CONTAINER_BOX;
    d.box_lo = vec(-1.5, -1.5, -1.5); /* object space; the object is moved below */
    d.box_hi = vec(1.5, 1.5, 1.5);
    d.max_gradient = 6; /* |grad f| = 2|p| <= 2 sqrt(3) 1.5 in the box: honest */
    CHECK_EQ(luz_scene_add_isosurface(s, &d, mat, &iso), LUZ_OK);
    luz_transform t = luz_transform_translate(vec(0, 0, 10));
    CHECK_EQ(luz_scene_transform_object(s, iso, t), LUZ_OK);
    d.function = NULL;
    CHECK_EQ(luz_scene_add_isosurface(s, &d, mat, NULL), LUZ_ERR_INVALID_ARG);
    CHECK_EQ(luz_scene_commit(s), LUZ_OK);
    luz_hit h;
    /* The torus about y: on the ray (2, 0, z), (sqrt(4 + z^2) - 2)^2 = 0.25 at z = -1.5, t = 3.5. */
    CHECK_EQ(luz_scene_intersect(s, vec(2, 0, -5), vec(0, 0, 1), &h), LUZ_OK);
    CHECK(h.hit && h.object == torus);
    CHECK_NEAR(h.t, 3.5, 1e-9);
    /* The isosurface: f = |p|^2 - 1 moved to z = 10, aimed at its centre from (5, 0, 0)
       (clear of the torus): the surface 1 short of the centre, to accuracy 0.001. */
    CHECK_EQ(luz_scene_intersect(s, vec(5, 0, 0), vec(-5, 0, 10), &h), LUZ_OK);
    CHECK(h.hit && h.object == iso);
    CHECK_NEAR(h.t, sqrt(125.0) - 1.0, 0.002);
    CHECK(calls > 0);
    luz_scene_destroy(s);
}
