/* SPDX-License-Identifier: MIT */
/* test_math.c - transforms against hand-computed values (povray-semantics.md section 9). */
#include "harness/test.h"
#include "math/xform.h"

TEST(math_rotate_x_left_handed)
{
    /* rotate x*90: y -> z (y' = y cos a - z sin a, z' = y sin a + z cos a). */
    lz_xform r = lz_xform_rotate(v3(90, 0, 0));
    lz_vec3 p = lz_xform_point(&r, v3(0, 1, 0));
    CHECK_NEAR(p.x, 0, 1e-15);
    CHECK_NEAR(p.y, 0, 1e-15);
    CHECK_NEAR(p.z, 1, 1e-15);
}

TEST(math_rotate_order_xyz)
{
    /* rotate <90,90,0>: x first (y->z), then y (z->x): y ends on +x. */
    lz_xform r = lz_xform_rotate(v3(90, 90, 0));
    lz_vec3 p = lz_xform_point(&r, v3(0, 1, 0));
    CHECK_NEAR(p.x, 1, 1e-15);
    CHECK_NEAR(p.y, 0, 1e-15);
    CHECK_NEAR(p.z, 0, 1e-15);
}

TEST(math_then_and_inverse)
{
    lz_xform s, t = lz_xform_translate(v3(1, 2, 3));
    CHECK(lz_xform_scale(v3(2, 4, 8), &s));
    lz_xform st = lz_xform_then(&s, &t); /* scale, then translate */
    lz_vec3 p = lz_xform_point(&st, v3(1, 1, 1));
    CHECK_NEAR(p.x, 3, 0);
    CHECK_NEAR(p.y, 6, 0);
    CHECK_NEAR(p.z, 11, 0);
    lz_vec3 q = lz_xform_inv_point(&st, p);
    CHECK_NEAR(q.x, 1, 1e-15);
    CHECK_NEAR(q.y, 1, 1e-15);
    CHECK_NEAR(q.z, 1, 1e-15);
    /* Normals by the inverse transpose: the plane x+y=0 scaled by (2,4,8). */
    lz_vec3 n = lz_xform_normal(&s, v3(1, 1, 0));
    CHECK_NEAR(n.x / n.y, 2.0, 1e-15);
}

TEST(math_matrix_row_vector_convention)
{
    /* POV: matrix <1,0,0, 0,1,0, 0,0,1, 5,6,7> translates by <5,6,7>; a shear m10=1: x' = x + y. */
    const double m[12] = {1, 0, 0, 1, 1, 0, 0, 0, 1, 5, 6, 7};
    lz_xform x;
    CHECK(lz_xform_matrix(m, &x));
    lz_vec3 p = lz_xform_point(&x, v3(0, 1, 0));
    CHECK_NEAR(p.x, 6, 0);
    CHECK_NEAR(p.y, 7, 0);
    CHECK_NEAR(p.z, 7, 0);
    const double z[12] = {0};
    CHECK(!lz_xform_matrix(z, &x));
}
