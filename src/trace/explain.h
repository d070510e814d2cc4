/* SPDX-License-Identifier: MIT */
/*
 * explain.h - recording one pixel's ray tree for `luz --explain X,Y`
 * (internal to trace/).
 *
 * lz_trace_ray fills an lz_explain only when lz_tracer.ex is set; on the
 * normal path the pointer is NULL and each hook is a single test.  Nodes are
 * kept in creation order with their parent's index, so the tree prints
 * depth-first without pointers into a growing array.
 */
#ifndef LZ_TRACE_EXPLAIN_H
#define LZ_TRACE_EXPLAIN_H

#include "trace/raytree.h"

typedef enum lz_ex_light_status {
    LZ_EXL_LIT,       /* contributed (possibly partly shadowed) */
    LZ_EXL_NO_LIGHT,  /* colour after spot/fade is 0: outside the cone */
    LZ_EXL_BEHIND,    /* N.L < 1e-10: the light is behind the surface */
    LZ_EXL_SHADOWED,  /* every shadow ray was blocked */
    LZ_EXL_COUNT
} lz_ex_light_status;

typedef struct lz_ex_light {
    int light;            /* index in scene->lights */
    lz_ex_light_status status;
    double ndotl;
    lz_rgb lc;            /* light colour after spot and fade, before shadows */
    lz_rgb shadow;        /* visibility per channel (1 = unshadowed) */
    lz_rgb diffuse, highlight;
} lz_ex_light;

typedef enum lz_ex_cut {
    LZ_EXC_TRACED,
    LZ_EXC_MAX_LEVEL,  /* level >= max_trace_level: black */
    LZ_EXC_BAILOUT,    /* weight < adc_bailout: black */
    LZ_EXC_COUNT
} lz_ex_cut;

typedef struct lz_ex_node {
    int parent;           /* -1 for the root */
    lz_ray_kind kind;
    int level;
    double weight;
    lz_ray ray;
    lz_ex_cut cut;
    int hit;
    const lz_object *obj;
    double t;
    lz_vec3 point, normal;
    lz_colour pigment;
    lz_rgb ambient;       /* ambient + emission */
    int first_light, nlights;
    lz_rgb refl;          /* reflectivity; child weight below */
    double refl_weight;
    int has_reflection;
    lz_rgb fil;           /* C*f + t (after conserve_energy) */
    double trans, refr_weight, eta;
    lz_rgb fade;          /* interior fade on the transmitted colour */
    int has_transmission;
    lz_rgb colour;        /* what the ray returns */
} lz_ex_node;

typedef struct lz_explain {
    lz_ex_node *nodes;
    int n, cap;
    lz_ex_light *lights;
    int nl, capl;
    int cur;              /* node being shaded: parent of the next node */
    int oom;              /* an allocation failed: the record is incomplete */
} lz_explain;

/* New node under ex->cur; returns its index or -1 (out of memory). */
int lz_ex_node_new(lz_explain *ex, lz_ray_kind kind, int level, double weight, const lz_ray *r);
/* New light entry for node; returns a pointer valid until the next call, or NULL. */
lz_ex_light *lz_ex_light_new(lz_explain *ex, int node);
void lz_ex_free(lz_explain *ex);

/* Prints the tree as indented text. */
void lz_ex_print(const lz_explain *ex, const lz_scene *s,
                 void (*write)(void *user, const char *text), void *user);

#endif
