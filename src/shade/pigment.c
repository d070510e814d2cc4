/* SPDX-License-Identifier: MIT */
/*
 * pigment.c - pigment colours at a point: solid colours and the checker
 * pattern (povray-semantics.md section 3).  The pigment's lz_xform maps
 * pattern space to world space (every transform of the pigment, its texture
 * and the object, in order), so the pattern is evaluated at the inverse of
 * the world point.
 */
#include "shade/shade.h"

#include <math.h>

/*
 * Added before flooring so faces lying exactly on an integer plane pick the
 * same square consistently.  Old POV-Ray sources use SMALL_TOLERANCE (1e-3)
 * here, but POV-Ray 3.7.0.10 itself behaves as EPSILON = 1e-10: probed with
 * povray, a point 1e-9 below an integer still lies in the lower square and one
 * 1e-11 below already in the upper one.  With 1e-3, far checker floors differed
 * from POV-Ray on about 0.1% of the pixels.
 */
#define CHECKER_TOLERANCE 1e-10

int lz_checker_value(lz_vec3 p)
{
    double s = floor(p.x + CHECKER_TOLERANCE) + floor(p.y + CHECKER_TOLERANCE) +
               floor(p.z + CHECKER_TOLERANCE);
    /* POV-Ray converts the sum to int before taking the parity; far beyond
     * the int range that is undefined, so fold it with fmod instead. */
    if (fabs(s) < 2147483647.0)
        return ((int)s) & 1;
    return fmod(fabs(s), 2.0) != 0.0;
}

lz_colour lz_pigment_eval(const lz_pigment *p, lz_vec3 p_world)
{
    switch (p->kind) {
    case LZ_PIGMENT_CHECKER: {
        lz_vec3 q = lz_xform_is_identity(&p->pattern) ? p_world
                                                        : lz_xform_inv_point(&p->pattern, p_world);
        return p->colour[lz_checker_value(q)];
    }
    case LZ_PIGMENT_SOLID:
    default:
        return p->colour[0];
    }
}
