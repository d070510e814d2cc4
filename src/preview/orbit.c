/* SPDX-License-Identifier: MIT */
/*
 * orbit.c - the camera motion of the window's mouse drag (no GL here, so it
 * is unit-tested in every build).  The camera turns rigidly around a centre
 * (POV-Ray's look_at point): pitch about its right vector, then yaw about
 * its up vector, both taken before the drag.  The vectors
 * keep their lengths and handedness (povray-semantics.md section 1), so the
 * field of view and the image's aspect stay as written in the scene.
 */
#include <math.h>

#include "preview/preview.h"

/* v rotated by angle a (radians) about the unit axis k (Rodrigues' formula). */
static lz_vec3 rotate(lz_vec3 v, lz_vec3 k, double a)
{
    double c = cos(a), s = sin(a);
    return v3_add(v3_add(v3_scale(v, c), v3_scale(v3_cross(k, v), s)),
                  v3_scale(k, v3_dot(k, v) * (1 - c)));
}

lz_camera lz_preview_orbit(const lz_camera *c0, lz_vec3 centre, double yaw, double pitch)
{
    lz_vec3 up = v3_norm(c0->up), right = v3_norm(c0->right);
    lz_camera c = *c0;
    lz_vec3 rel = v3_sub(c0->location, centre);
    lz_vec3 *vs[4] = {&rel, &c.direction, &c.right, &c.up};
    for (int i = 0; i < 4; i++)
        *vs[i] = rotate(rotate(*vs[i], right, pitch), up, yaw);
    c.location = v3_add(centre, rel);
    return c;
}
