/* SPDX-License-Identifier: MIT */
/*
 * accel.c - scene-level ray queries.
 * PLACEHOLDER: a plain loop over the objects until the BVH lands (bvh issue).
 */
#include "scene/accel.h"

#include <stdlib.h>

#include "geom/geom.h"

struct lz_accel {
    int unused;
};

int lz_accel_build(lz_scene *s, int threads)
{
    (void)threads;
    s->accel = calloc(1, sizeof *s->accel);
    return s->accel != NULL;
}

void lz_accel_free(struct lz_accel *a) { free(a); }

int lz_scene_closest(const lz_scene *s, const lz_ray *r, double tmin, double tmax,
                     unsigned skip_flags, lz_hit *hit)
{
    int found = 0;
    for (size_t i = 0; i < s->nobjects; i++) {
        const lz_object *o = s->objects[i];
        if (o->flags & skip_flags)
            continue;
        lz_hit h;
        if (lz_geom_intersect(o, r, tmin, tmax, &h)) {
            *hit = h;
            tmax = h.t;
            found = 1;
        }
    }
    return found;
}

int lz_scene_occluded(const lz_scene *s, const lz_ray *r, double tmin, double tmax,
                      unsigned skip_flags, unsigned need_flags)
{
    for (size_t i = 0; i < s->nobjects; i++) {
        const lz_object *o = s->objects[i];
        if ((o->flags & skip_flags) || (o->flags & need_flags) != need_flags)
            continue;
        lz_hit h;
        if (lz_geom_intersect(o, r, tmin, tmax, &h))
            return 1;
    }
    return 0;
}
