/* SPDX-License-Identifier: MIT */
/*
 * embed.c - how a C program embeds luz, using only luz.h; also a test.
 *
 * 1. Builds a scene by calls: a red sphere lit by a point light at the eye,
 *    renders it, checks the centre pixel against the hand-computed value
 *    (diffuse 1 * N.L 1 * light 1 = 1 in red) and writes a PPM.
 * 2. Traces single rays: the hit distance 2 and the normal facing the ray.
 * 3. Loads a scene from text with an error and reads the message with its
 *    position.
 * Exits non-zero on the first failed check.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "luz.h"

static int failures;

#define EXPECT(cond)                                                        \
    do {                                                                    \
        if (!(cond)) {                                                      \
            fprintf(stderr, "embed.c:%d: check failed: %s\n", __LINE__, #cond); \
            failures++;                                                     \
        }                                                                   \
    } while (0)

static luz_vec3 vec(double x, double y, double z)
{
    luz_vec3 v = {x, y, z};
    return v;
}

static int count_rows(void *user, int done, int total)
{
    *(int *)user = done;
    (void)total;
    return 0;
}

static void build_and_render(void)
{
    luz_scene *scene = luz_scene_create();
    EXPECT(scene != NULL);
    if (!scene)
        return;

    luz_camera_desc cam;
    luz_camera_desc_init(&cam);
    cam.location = vec(0, 0, -3);
    cam.look_at = vec(0, 0, 0);
    cam.has_look_at = 1;
    cam.right = vec(4.0 / 3.0, 0, 0);
    EXPECT(luz_scene_set_camera(scene, &cam) == LUZ_OK);

    luz_material_desc red;
    luz_material_desc_init(&red);
    red.color.r = 1;
    red.ambient = 0;
    red.diffuse = 1;
    int mat = -1;
    EXPECT(luz_scene_add_material(scene, &red, &mat) == LUZ_OK);

    int sphere = -1;
    EXPECT(luz_scene_add_sphere(scene, vec(0, 0, 0), 1, mat, &sphere) == LUZ_OK);
    EXPECT(luz_scene_add_sphere(scene, vec(0, 0, 0), -1, mat, NULL) == LUZ_ERR_INVALID_ARG);

    luz_light_desc light;
    luz_light_desc_init(&light);
    light.position = vec(0, 0, -3);
    EXPECT(luz_scene_add_light(scene, &light, NULL) == LUZ_OK);
    EXPECT(luz_scene_commit(scene) == LUZ_OK);
    /* Building after commit is refused. */
    EXPECT(luz_scene_add_sphere(scene, vec(0, 0, 0), 1, mat, NULL) == LUZ_ERR_BAD_STATE);

    luz_image *img = luz_image_create(1, 1);
    luz_render_options opt;
    luz_render_options_init(&opt);
    opt.width = 33; /* odd, so a pixel centre lies on the axis */
    opt.height = 25;
    opt.threads = 2;
    int rows = 0;
    opt.progress = count_rows;
    opt.progress_user = &rows;
    EXPECT(luz_render(scene, &opt, img) == LUZ_OK);
    EXPECT(luz_image_width(img) == 33 && luz_image_height(img) == 25);
    EXPECT(rows == 25);
    const float *px = luz_image_pixels(img);
    const float *centre = px + 3 * (12 * 33 + 16);
    EXPECT(fabs(centre[0] - 1.0) < 1e-6 && centre[1] == 0 && centre[2] == 0);
    EXPECT(px[0] == 0 && px[1] == 0 && px[2] == 0); /* corner: black background */
    luz_write_options w;
    luz_write_options_init(&w);
    EXPECT(luz_image_write(img, "build/test/embed.ppm", &w) == LUZ_OK);
    EXPECT(luz_image_write(img, "build/test/embed.xyz", &w) == LUZ_ERR_UNSUPPORTED);
    EXPECT(strlen(luz_image_last_error(img)) > 0);

    luz_hit hit;
    EXPECT(luz_scene_intersect(scene, vec(0, 0, -3), vec(0, 0, 1), &hit) == LUZ_OK);
    EXPECT(hit.hit && fabs(hit.t - 2) < 1e-12 && hit.object == sphere);
    EXPECT(fabs(hit.normal.z + 1) < 1e-12);
    luz_color c;
    EXPECT(luz_scene_trace(scene, vec(0, 0, -3), vec(0, 0, 1), &c) == LUZ_OK);
    EXPECT(fabs(c.r - 1) < 1e-12 && c.g == 0);
    EXPECT(luz_scene_intersect(scene, vec(0, 0, -3), vec(0, 1, 0), &hit) == LUZ_OK && !hit.hit);

    luz_image_destroy(img);
    luz_scene_destroy(scene);
}

static void parse_error(void)
{
    luz_scene *scene = luz_scene_create();
    const char *text = "#version 3.7;\nsphere { <0,0,0>, 1\n  pigment { color rgb 1 }\n";
    EXPECT(luz_scene_load_pov_string(scene, text, "broken.pov", NULL) == LUZ_ERR_PARSE);
    /* An unterminated block is reported at its opening brace. */
    EXPECT(strncmp(luz_scene_last_error(scene), "broken.pov:2:8: error:", 22) == 0);
    EXPECT(luz_scene_diagnostic_count(scene) >= 1);
    luz_diagnostic d;
    EXPECT(luz_scene_diagnostic(scene, 0, &d) == LUZ_OK && d.line == 2 && d.column == 8);
    luz_scene_destroy(scene);
}

int main(void)
{
    printf("luz %s (header %s)\n", luz_version_string(), LUZ_VERSION_STRING);
    build_and_render();
    parse_error();
    if (failures) {
        printf("embed: %d checks failed\n", failures);
        return 1;
    }
    printf("embed: all checks passed\n");
    return 0;
}
