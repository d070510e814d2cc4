/* SPDX-License-Identifier: MIT */
/* xform.c - affine transforms; see xform.h for the conventions. */
#include "math/xform.h"

#include <string.h>

static const double DEG = 3.14159265358979323846 / 180.0;

static void set_identity(double m[3][4])
{
    memset(m, 0, sizeof(double) * 12);
    m[0][0] = m[1][1] = m[2][2] = 1.0;
}

lz_xform lz_xform_identity(void)
{
    lz_xform x;
    set_identity(x.m);
    set_identity(x.inv);
    return x;
}

lz_xform lz_xform_translate(lz_vec3 t)
{
    lz_xform x = lz_xform_identity();
    x.m[0][3] = t.x;
    x.m[1][3] = t.y;
    x.m[2][3] = t.z;
    x.inv[0][3] = -t.x;
    x.inv[1][3] = -t.y;
    x.inv[2][3] = -t.z;
    return x;
}

int lz_xform_scale(lz_vec3 s, lz_xform *out)
{
    if (s.x == 0.0 || s.y == 0.0 || s.z == 0.0)
        return 0;
    *out = lz_xform_identity();
    out->m[0][0] = s.x;
    out->m[1][1] = s.y;
    out->m[2][2] = s.z;
    out->inv[0][0] = 1.0 / s.x;
    out->inv[1][1] = 1.0 / s.y;
    out->inv[2][2] = 1.0 / s.z;
    return 1;
}

/* c = a * b for 3x4 affine matrices (apply b first, then a). */
static void mul(double c[3][4], const double a[3][4], const double b[3][4])
{
    double r[3][4];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 4; j++) {
            double s = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
            if (j == 3)
                s += a[i][3];
            r[i][j] = s;
        }
    }
    memcpy(c, r, sizeof r);
}

lz_xform lz_xform_then(const lz_xform *a, const lz_xform *b)
{
    lz_xform x;
    mul(x.m, b->m, a->m);
    mul(x.inv, a->inv, b->inv);
    return x;
}

/* One axis rotation, angle in radians, POV-Ray's sense (section 9). */
static lz_xform axis_rotation(int axis, double a)
{
    lz_xform x = lz_xform_identity();
    double c = cos(a), s = sin(a);
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    /* X: y' = y c - z s, z' = y s + z c; Y: z' = z c - x s ... written as
       cyclic (i, j) = (y,z), (z,x), (x,y). */
    x.m[i][i] = c;
    x.m[i][j] = -s;
    x.m[j][i] = s;
    x.m[j][j] = c;
    /* The inverse of a rotation is its transpose. */
    x.inv[i][i] = c;
    x.inv[i][j] = s;
    x.inv[j][i] = -s;
    x.inv[j][j] = c;
    return x;
}

lz_xform lz_xform_rotate(lz_vec3 deg)
{
    lz_xform x = lz_xform_identity();
    const double a[3] = {deg.x, deg.y, deg.z};
    for (int k = 0; k < 3; k++) {
        if (a[k] != 0.0) {
            lz_xform r = axis_rotation(k, a[k] * DEG);
            x = lz_xform_then(&x, &r);
        }
    }
    return x;
}

/* Inverse of the 3x4 affine matrix m into out; returns 0 if singular. */
static int invert(double out[3][4], double m[3][4])
{
    double a = m[0][0], b = m[0][1], c = m[0][2];
    double d = m[1][0], e = m[1][1], f = m[1][2];
    double g = m[2][0], h = m[2][1], i = m[2][2];
    double A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
    double det = a * A + b * B + c * C;
    if (det == 0.0 || !isfinite(det))
        return 0;
    double r = 1.0 / det;
    double inv[3][3] = {
        {A * r, -(b * i - c * h) * r, (b * f - c * e) * r},
        {B * r, (a * i - c * g) * r, -(a * f - c * d) * r},
        {C * r, -(a * h - b * g) * r, (a * e - b * d) * r},
    };
    for (int k = 0; k < 3; k++) {
        out[k][0] = inv[k][0];
        out[k][1] = inv[k][1];
        out[k][2] = inv[k][2];
        out[k][3] = -(inv[k][0] * m[0][3] + inv[k][1] * m[1][3] + inv[k][2] * m[2][3]);
    }
    return 1;
}

int lz_xform_matrix(const double v[12], lz_xform *out)
{
    /* Row-vector p' = p M with M rows (v0 v1 v2), (v3 v4 v5), (v6 v7 v8), (v9 v10 v11):
       column-vector form is the transpose of the 3x3 part plus translation. */
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            out->m[i][j] = v[j * 3 + i];
        out->m[i][3] = v[9 + i];
    }
    return invert(out->inv, out->m);
}

lz_xform lz_xform_inverse(const lz_xform *a)
{
    lz_xform x;
    memcpy(x.m, a->inv, sizeof x.m);
    memcpy(x.inv, a->m, sizeof x.inv);
    return x;
}

int lz_xform_is_identity(const lz_xform *a)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++)
            if (a->m[i][j] != (i == j ? 1.0 : 0.0))
                return 0;
    return 1;
}

static lz_vec3 apply_point(const double m[3][4], lz_vec3 p)
{
    return v3(m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
              m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
              m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]);
}

static lz_vec3 apply_dir(const double m[3][4], lz_vec3 d)
{
    return v3(m[0][0] * d.x + m[0][1] * d.y + m[0][2] * d.z,
              m[1][0] * d.x + m[1][1] * d.y + m[1][2] * d.z,
              m[2][0] * d.x + m[2][1] * d.y + m[2][2] * d.z);
}

lz_vec3 lz_xform_point(const lz_xform *a, lz_vec3 p) { return apply_point(a->m, p); }
lz_vec3 lz_xform_dir(const lz_xform *a, lz_vec3 d) { return apply_dir(a->m, d); }
lz_vec3 lz_xform_inv_point(const lz_xform *a, lz_vec3 p) { return apply_point(a->inv, p); }
lz_vec3 lz_xform_inv_dir(const lz_xform *a, lz_vec3 d) { return apply_dir(a->inv, d); }

lz_vec3 lz_xform_normal(const lz_xform *a, lz_vec3 n)
{
    const double (*m)[4] = a->inv;
    return v3(m[0][0] * n.x + m[1][0] * n.y + m[2][0] * n.z,
              m[0][1] * n.x + m[1][1] * n.y + m[2][1] * n.z,
              m[0][2] * n.x + m[1][2] * n.y + m[2][2] * n.z);
}

lz_bbox lz_xform_bbox(const lz_xform *a, lz_bbox b)
{
    if (!lz_bbox_is_bounded(b))
        return lz_bbox_unbounded();
    lz_bbox r = lz_bbox_empty();
    for (int k = 0; k < 8; k++) {
        lz_vec3 p = v3(k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z);
        r = lz_bbox_add_point(r, lz_xform_point(a, p));
    }
    return r;
}
