/* SPDX-License-Identifier: MIT */
/*
 * xform.h - affine transforms with their inverse.
 *
 * An lz_xform maps object space to world space: p_world = M p_object, with
 * column vectors (POV-Ray writes the same maps with row vectors, p' = p M;
 * povray-semantics.md section 9).  The inverse is kept beside it, so normals
 * (inverse transpose) and world-to-object rays cost no inversion at run time.
 * Transforms written one after the other in a scene apply in that order:
 * lz_xform_then(a, b) is "a, then b".
 */
#ifndef LZ_MATH_XFORM_H
#define LZ_MATH_XFORM_H

#include "math/bbox.h"
#include "math/vec3.h"

typedef struct lz_xform {
    double m[3][4];   /* object -> world: rows of the 3x4 affine matrix */
    double inv[3][4]; /* world -> object */
} lz_xform;

lz_xform lz_xform_identity(void);
lz_xform lz_xform_translate(lz_vec3 t);
/* Fails (returns 0) when a scale factor is zero: that map has no inverse. */
int lz_xform_scale(lz_vec3 s, lz_xform *out);
/* POV-Ray's rotate <a,b,c> in degrees: about x, then y, then z. */
lz_xform lz_xform_rotate(lz_vec3 deg);
/*
 * POV-Ray's matrix <m00,m01,m02, m10,m11,m12, m20,m21,m22, m30,m31,m32>
 * (row-vector convention, last row the translation).  Returns 0 if singular.
 */
int lz_xform_matrix(const double v[12], lz_xform *out);
/* a, then b. */
lz_xform lz_xform_then(const lz_xform *a, const lz_xform *b);
lz_xform lz_xform_inverse(const lz_xform *a);
int lz_xform_is_identity(const lz_xform *a);

lz_vec3 lz_xform_point(const lz_xform *a, lz_vec3 p);
lz_vec3 lz_xform_dir(const lz_xform *a, lz_vec3 d);
lz_vec3 lz_xform_inv_point(const lz_xform *a, lz_vec3 p);
lz_vec3 lz_xform_inv_dir(const lz_xform *a, lz_vec3 d);
/* Object-space normal to world space (inverse transpose), not normalised. */
lz_vec3 lz_xform_normal(const lz_xform *a, lz_vec3 n);
/* World box of the transformed object box (all eight corners). */
lz_bbox lz_xform_bbox(const lz_xform *a, lz_bbox b);

#endif
