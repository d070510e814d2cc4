/* SPDX-License-Identifier: MIT */
/*
 * vec3.h - 3-vectors in double precision, all static inline.
 *
 * Geometry and shading are computed in double, as POV-Ray does
 * (povray-semantics.md, introduction).  Colours used in shading are lz_rgb,
 * also double; what POV-Ray stores as float is rounded with lz_f32() at the
 * place it is stored.  Depends on nothing but <math.h>.
 */
#ifndef LZ_MATH_VEC3_H
#define LZ_MATH_VEC3_H

#include <math.h>

typedef struct lz_vec3 {
    double x, y, z;
} lz_vec3;

/* Linear RGB colour used in shading. */
typedef struct lz_rgb {
    double r, g, b;
} lz_rgb;

/* Round a double to single precision and back: for values POV-Ray stores as float. */
static inline double lz_f32(double v) { return (double)(float)v; }

static inline lz_vec3 v3(double x, double y, double z) { lz_vec3 r; r.x = x; r.y = y; r.z = z; return r; }
static inline lz_vec3 v3_add(lz_vec3 a, lz_vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline lz_vec3 v3_sub(lz_vec3 a, lz_vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline lz_vec3 v3_mul(lz_vec3 a, lz_vec3 b) { return v3(a.x * b.x, a.y * b.y, a.z * b.z); }
static inline lz_vec3 v3_scale(lz_vec3 a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static inline lz_vec3 v3_neg(lz_vec3 a) { return v3(-a.x, -a.y, -a.z); }
static inline double v3_dot(lz_vec3 a, lz_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline lz_vec3 v3_cross(lz_vec3 a, lz_vec3 b)
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline double v3_len(lz_vec3 a) { return sqrt(v3_dot(a, a)); }
/* a + b*s */
static inline lz_vec3 v3_madd(lz_vec3 a, lz_vec3 b, double s)
{
    return v3(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s);
}
/* Unit vector; the zero vector stays zero (callers that care test the length first). */
static inline lz_vec3 v3_norm(lz_vec3 a)
{
    double l = v3_len(a);
    return l > 0.0 ? v3_scale(a, 1.0 / l) : a;
}
static inline double v3_comp(lz_vec3 a, int axis) { return axis == 0 ? a.x : axis == 1 ? a.y : a.z; }
static inline lz_vec3 v3_min(lz_vec3 a, lz_vec3 b)
{
    return v3(a.x < b.x ? a.x : b.x, a.y < b.y ? a.y : b.y, a.z < b.z ? a.z : b.z);
}
static inline lz_vec3 v3_max(lz_vec3 a, lz_vec3 b)
{
    return v3(a.x > b.x ? a.x : b.x, a.y > b.y ? a.y : b.y, a.z > b.z ? a.z : b.z);
}
static inline int v3_isfinite(lz_vec3 a) { return isfinite(a.x) && isfinite(a.y) && isfinite(a.z); }

static inline lz_rgb rgb(double r, double g, double b) { lz_rgb c; c.r = r; c.g = g; c.b = b; return c; }
static inline lz_rgb rgb_add(lz_rgb a, lz_rgb b) { return rgb(a.r + b.r, a.g + b.g, a.b + b.b); }
static inline lz_rgb rgb_mul(lz_rgb a, lz_rgb b) { return rgb(a.r * b.r, a.g * b.g, a.b * b.b); }
static inline lz_rgb rgb_scale(lz_rgb a, double s) { return rgb(a.r * s, a.g * s, a.b * s); }
/* a + b*c, per channel */
static inline lz_rgb rgb_madd(lz_rgb a, lz_rgb b, lz_rgb c)
{
    return rgb(a.r + b.r * c.r, a.g + b.g * c.g, a.b + b.b * c.b);
}
static inline double rgb_max3(lz_rgb a)
{
    double m = a.r > a.g ? a.r : a.g;
    return m > a.b ? m : a.b;
}
/* POV-Ray's greyscale weights (povray-semantics.md section 3). */
static inline double rgb_grey(lz_rgb a) { return 0.297 * a.r + 0.589 * a.g + 0.114 * a.b; }

#endif
