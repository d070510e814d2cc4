/* SPDX-License-Identifier: MIT */
/*
 * mesh_api.c - meshes from OBJ/PLY files in luz.h: added to a scene, or
 * framed automatically for `luz model.ply` (camera, lights, floor).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api/api.h"
#include "meshio/meshio.h"

/* Field of view of the framing camera, horizontal, in degrees. */
static const double FRAME_ANGLE_DEG = 40.0;
/* The bounding sphere over-fills the narrower field by this factor: models rarely fill their sphere. */
static const double FRAME_FILL = 1.2;

luz_status luz_scene_add_mesh_file(luz_scene *sc, const char *path, int material, int *id)
{
    if (!sc || !path)
        return lz_api_fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_mesh_file: NULL argument");
    lz_mesh m;
    memset(&m, 0, sizeof m);
    if (!lz_mesh_load(path, &m, lz_api_diags(sc)))
        return lz_api_fail_diag(sc, LUZ_ERR_PARSE, path);
    luz_status st = lz_api_add_loaded_mesh(sc, &m, material, id);
    lz_mesh_arrays_free(&m);
    return st;
}

/* (x, y, z) -> (x, z, -y): a z-up model stood up in POV-Ray's y-up frame. */
static void z_up(float *v, uint32_t n)
{
    for (uint32_t i = 0; v && i < n; i++) {
        float y = v[3 * i + 1], z = v[3 * i + 2];
        v[3 * i + 1] = z;
        v[3 * i + 2] = -y;
    }
}

luz_status luz_scene_load_mesh_framed(luz_scene *sc, const char *path, double aspect,
                                      unsigned flags)
{
    if (!sc || !path || !(aspect > 0) || !isfinite(aspect))
        return lz_api_fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_load_mesh_framed: bad argument");
    lz_mesh m;
    memset(&m, 0, sizeof m);
    if (!lz_mesh_load(path, &m, lz_api_diags(sc)))
        return lz_api_fail_diag(sc, LUZ_ERR_PARSE, path);
    if (m.nverts == 0 || m.ntris == 0) {
        lz_mesh_arrays_free(&m);
        return lz_api_fail(sc, LUZ_ERR_PARSE, "%s: the mesh has no triangles", path);
    }
    if (flags & LUZ_MESH_Z_UP) {
        z_up(m.verts, m.nverts);
        z_up(m.normals, m.nnormals);
    }
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (uint32_t i = 0; i < m.nverts; i++)
        for (int k = 0; k < 3; k++) {
            double v = m.verts[3 * i + k];
            lo[k] = v < lo[k] ? v : lo[k];
            hi[k] = v > hi[k] ? v : hi[k];
        }
    luz_vec3 c = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
    double dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
    double radius = 0.5 * sqrt(dx * dx + dy * dy + dz * dz);
    if (!(radius > 0))
        radius = 1;

    luz_material_desc mat;
    luz_material_desc_init(&mat);
    mat.color.r = 0.82;
    mat.color.g = 0.78;
    mat.color.b = 0.72;
    mat.ambient = 0.12;
    mat.diffuse = 0.75;
    mat.phong = 0.25;
    mat.phong_size = 30;
    int model_mat, floor_mat;
    luz_status st = luz_scene_add_material(sc, &mat, &model_mat);
    if (st == LUZ_OK)
        st = lz_api_add_loaded_mesh(sc, &m, model_mat, NULL);
    lz_mesh_arrays_free(&m);
    if (st)
        return st;

    luz_material_desc fl;
    luz_material_desc_init(&fl);
    fl.checker = 1;
    fl.color.r = fl.color.g = fl.color.b = 0.85;
    fl.color2.r = 0.35;
    fl.color2.g = 0.38;
    fl.color2.b = 0.45;
    fl.checker_scale = radius / 2;
    fl.ambient = 0.1;
    fl.diffuse = 0.7;
    if ((st = luz_scene_add_material(sc, &fl, &floor_mat)))
        return st;
    luz_vec3 up = {0, 1, 0};
    if ((st = luz_scene_add_plane(sc, up, lo[1], floor_mat, NULL)))
        return st;

    /* Distance at which the bounding sphere fits the narrower field of view. */
    double half_h = tan(FRAME_ANGLE_DEG * 3.14159265358979323846 / 360.0);
    double half = aspect >= 1 ? half_h / aspect : half_h;
    double dist = radius / (FRAME_FILL * sin(atan(half)));
    luz_vec3 dir = {-0.45, 0.32, -1.0}; /* from the model toward the camera (left-handed) */
    double dl = sqrt(dir.x * dir.x + dir.y * dir.y + dir.z * dir.z);
    luz_camera_desc cam;
    luz_camera_desc_init(&cam);
    cam.location.x = c.x + dir.x / dl * dist;
    cam.location.y = c.y + dir.y / dl * dist;
    cam.location.z = c.z + dir.z / dl * dist;
    cam.look_at = c;
    cam.has_look_at = 1;
    cam.right.x = aspect;
    cam.right.y = cam.right.z = 0;
    cam.angle_deg = FRAME_ANGLE_DEG;
    if ((st = luz_scene_set_camera(sc, &cam)))
        return st;

    luz_light_desc key, fill;
    luz_light_desc_init(&key);
    key.position.x = c.x - 2.5 * radius;
    key.position.y = c.y + 4.0 * radius;
    key.position.z = c.z - 3.0 * radius;
    key.color.r = key.color.g = key.color.b = 0.85;
    if ((st = luz_scene_add_light(sc, &key, NULL)))
        return st;
    luz_light_desc_init(&fill);
    fill.position.x = c.x + 4.0 * radius;
    fill.position.y = c.y + 2.0 * radius;
    fill.position.z = c.z - 2.0 * radius;
    fill.color.r = fill.color.g = fill.color.b = 0.3;
    fill.shadowless = 1;
    if ((st = luz_scene_add_light(sc, &fill, NULL)))
        return st;
    luz_globals_desc g;
    luz_globals_desc_init(&g);
    g.background.r = 0.6;
    g.background.g = 0.7;
    g.background.b = 0.85;
    return luz_scene_set_globals(sc, &g);
}
