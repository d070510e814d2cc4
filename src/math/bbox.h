/* SPDX-License-Identifier: MIT */
/*
 * bbox.h - axis-aligned bounding boxes in double precision.
 * An empty box has lo = +inf, hi = -inf; lz_bbox_unbounded() marks objects
 * (planes) that the BVH keeps in a separate list.
 */
#ifndef LZ_MATH_BBOX_H
#define LZ_MATH_BBOX_H

#include "math/vec3.h"

typedef struct lz_bbox {
    lz_vec3 lo, hi;
} lz_bbox;

static inline lz_bbox lz_bbox_empty(void)
{
    lz_bbox b;
    b.lo = v3(HUGE_VAL, HUGE_VAL, HUGE_VAL);
    b.hi = v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
    return b;
}
static inline lz_bbox lz_bbox_unbounded(void)
{
    lz_bbox b;
    b.lo = v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
    b.hi = v3(HUGE_VAL, HUGE_VAL, HUGE_VAL);
    return b;
}
static inline int lz_bbox_is_bounded(lz_bbox b) { return v3_isfinite(b.lo) && v3_isfinite(b.hi); }
static inline lz_bbox lz_bbox_add_point(lz_bbox b, lz_vec3 p)
{
    b.lo = v3_min(b.lo, p);
    b.hi = v3_max(b.hi, p);
    return b;
}
static inline lz_bbox lz_bbox_union(lz_bbox a, lz_bbox b)
{
    a.lo = v3_min(a.lo, b.lo);
    a.hi = v3_max(a.hi, b.hi);
    return a;
}

#endif
