/* SPDX-License-Identifier: MIT */
/*
 * accel.h - ray queries against a committed scene: the top level of the
 * two-level BVH (bounded objects in an lz_bvh, unbounded ones beside it).
 */
#ifndef LZ_SCENE_ACCEL_H
#define LZ_SCENE_ACCEL_H

#include "math/ray.h"
#include "scene/scene.h"

/* Builds scene->accel; called by lz_scene_commit.  Returns 0 on out of memory. */
int lz_accel_build(lz_scene *s, int threads);
void lz_accel_free(struct lz_accel *a);

/* Nearest hit with tmin < t < tmax over all objects except those with any of skip_flags. */
int lz_scene_closest(const lz_scene *s, const lz_ray *r, double tmin, double tmax,
                     unsigned skip_flags, lz_hit *hit);
/* Any hit with tmin < t < tmax on an object without skip_flags and with all of need_flags. */
int lz_scene_occluded(const lz_scene *s, const lz_ray *r, double tmin, double tmax,
                      unsigned skip_flags, unsigned need_flags);

#endif
