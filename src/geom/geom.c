/* SPDX-License-Identifier: MIT */
/* geom.c - PLACEHOLDER dispatch until the shapes land. */
#include "geom/geom.h"

lz_bbox lz_geom_bounds(const lz_object *o) { (void)o; return lz_bbox_unbounded(); }
int lz_geom_intersect(const lz_object *o, const lz_ray *r, double tmin, double tmax, lz_hit *hit)
{
    (void)o; (void)r; (void)tmin; (void)tmax; (void)hit;
    return 0;
}
int lz_geom_crossings(const lz_object *o, const lz_ray *r, double tmin, double tmax,
                      lz_crossing *out, int cap)
{
    (void)o; (void)r; (void)tmin; (void)tmax; (void)out; (void)cap;
    return 0;
}
void lz_geom_normal(const lz_hit *hit, const lz_ray *r, lz_vec3 *geometric, lz_vec3 *shading)
{
    (void)hit; (void)r;
    *geometric = *shading = v3(0, 1, 0);
}
int lz_geom_inside(const lz_object *o, lz_vec3 p) { (void)o; (void)p; return 0; }
