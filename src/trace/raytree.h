/* SPDX-License-Identifier: MIT */
/*
 * raytree.h - the recursive binary ray tree (internal to trace/).
 *
 * lz_trace_ray is the one function that returns the colour of a ray: it
 * finds the hit, computes the local terms, and spawns the refracted (or
 * straight-through, or totally internally reflected) child and the reflected
 * child as POV-Ray 3.7 does (povray-semantics.md sections 2-4 and 7).
 * A tracer holds what one thread needs: the scene, the two bailouts read
 * once from global_settings, the shadow scratch, and an optional explain
 * recorder that is NULL on the normal path.
 */
#ifndef LZ_TRACE_RAYTREE_H
#define LZ_TRACE_RAYTREE_H

#include "light/light.h"
#include "math/ray.h"
#include "scene/scene.h"

/* POV-Ray's MIN_ISECT_DEPTH: every ray ignores hits closer than this (section 9). */
#define LZ_MIN_ISECT_DEPTH 1e-4

typedef enum lz_ray_kind {
    LZ_RAY_PRIMARY,
    LZ_RAY_REFLECTED,
    LZ_RAY_REFRACTED,
    LZ_RAY_STRAIGHT, /* ior-1 transmission: straight on, no trace level used (section 4.1) */
    LZ_RAY_TIR,      /* total internal reflection in place of the refracted child */
    LZ_RAY_KIND_COUNT
} lz_ray_kind;

/* Ray lineage flags, for no_image / no_reflection objects. */
enum {
    LZ_RAYF_IMAGE = 1u << 0,      /* primary or transmitted from it: skips no_image objects */
    LZ_RAYF_REFLECTION = 1u << 1  /* reflected: skips no_reflection objects */
};

struct lz_explain;

typedef struct lz_tracer {
    const lz_scene *scene;
    int max_level;        /* global_settings max_trace_level */
    double adc_bailout;   /* global_settings adc_bailout */
    lz_shadow_ctx shadow;
    struct lz_explain *ex; /* NULL unless --explain is recording */
    int depth;            /* rays being traced now, straight continuations included */
    lz_rgb ambient;       /* global ambient_light plus the lights' own ambient (issue 5) */
} lz_tracer;

/*
 * Straight ior-1 continuations use no trace level, so a ray through very many
 * transparent surfaces would recurse without bound; past this many nested rays
 * (far beyond any real scene: about 1 KiB of stack each) a ray returns black.
 */
#define LZ_MAX_RAY_NESTING 1024

/* 0 on out of memory (the area-light scratch). */
int lz_tracer_init(lz_tracer *t, const lz_scene *s);
void lz_tracer_free(lz_tracer *t);

/*
 * The interiors containing point p, as a primary ray from p starts with them
 * (section 4.4): below 3 objects (POV-Ray's Bounding_Threshold) in scene
 * order; otherwise planes and other unbounded objects first, then the others
 * in the leaf order of POV-Ray's bounding-slab tree (containers.c).
 */
void lz_camera_interiors(const lz_scene *s, lz_vec3 p, lz_ilist *out);

/*
 * Colour of ray r (unit direction) inside the interiors il.  level is the
 * trace level the ray is tested at (0 for a primary ray); a ray returns black
 * when level >= max_trace_level or weight < adc_bailout (section 7).
 */
lz_rgb lz_trace_ray(lz_tracer *t, const lz_ray *r, const lz_ilist *il, int level, double weight,
                    lz_ray_kind kind, unsigned flags);

#endif
