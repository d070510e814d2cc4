/* SPDX-License-Identifier: MIT */
/*
 * torus.h - POV-Ray's torus (chapter branch, issue 5): its entries for the
 * dispatch in geom.c and the polynomial helpers the unit tests check.
 */
#ifndef LZ_GEOM_TORUS_H
#define LZ_GEOM_TORUS_H

#include "geom/shapes.h"

void lz_torus_roots(const lz_object *o, const lz_ray *r, lz_roots *out);
lz_vec3 lz_torus_normal(const lz_object *o, lz_vec3 p_world);
int lz_torus_inside(const lz_object *o, lz_vec3 p_world);
lz_bbox lz_torus_bounds(const lz_object *o);

/* Real roots of a s^3 + b s^2 + c s + d (any a, including 0); returns how many. */
int lz_cubic_real_roots(double a, double b, double c, double d, double out[3]);

/*
 * Roots in [lo, hi], ascending, of the torus quartic for the unit direction
 * D from P (object space, major R, minor r); returns how many (at most 4).
 */
int lz_torus_solve(double R, double r, lz_vec3 P, lz_vec3 D, double lo, double hi, double out[4]);

#endif
