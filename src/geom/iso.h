/* SPDX-License-Identifier: MIT */
/*
 * iso.h - POV-Ray's isosurface (chapter branch, issue 5): a compiled
 * function of x, y, z, its container, and the ray search.
 *
 * Functions are stack code (postfix), compiled by parser/chapter.c from
 * POV-Ray's function language: numbers, x y z (or the declared parameter
 * names), + - * / ^, unary - + !, comparisons < <= > >= = != (1 or 0),
 * & |, c ? a : b, the usual one- and two-argument functions (sin ... atanh,
 * sqrt, exp, ln, log, abs, floor, ceil, int, degrees, radians, atan2, pow,
 * mod, div, min, max (any count), select (3 or 4 arguments)) and calls of
 * declared functions.
 *
 * The surface is where f = threshold; inside is f <= threshold (and inside
 * the container).  The ray search is POV-Ray 3.7's (IsoSurface::All_Intersections
 * and Function_Find_Root_R): max_trace roots per ray, by default one.  The container
 * segment [a, b] with end values f1, f2 (relative to the threshold, sign
 * flipped when the search starts inside) is halved, near half first, while
 * f1 + f2 < G |D| (b - a) (G = max_gradient); an interval shorter than
 * `accuracy` holds the root at its far end if f < 0 there.  Roots are thus
 * located only to within `accuracy`, on the inside of the surface, and a
 * feature thinner than `accuracy` can be stepped over.  Without `open` the
 * container's own surface closes the shape where the function is inside.
 * Normals: the gradient by forward differences with the step `accuracy`
 * (POV-Ray's IsoSurface::Normal); box container faces take the face normal.
 */
#ifndef LZ_GEOM_ISO_H
#define LZ_GEOM_ISO_H

#include "geom/shapes.h"

enum {
    LZ_FN_CONST, LZ_FN_VAR, /* arg: constant index / variable 0..2 */
    LZ_FN_ADD, LZ_FN_SUB, LZ_FN_MUL, LZ_FN_DIV, LZ_FN_POW, LZ_FN_NEG, LZ_FN_NOT,
    LZ_FN_LT, LZ_FN_LE, LZ_FN_GT, LZ_FN_GE, LZ_FN_EQ, LZ_FN_NE, LZ_FN_AND, LZ_FN_OR,
    LZ_FN_COND,   /* c a b -> c != 0 ? a : b */
    LZ_FN_SIN, LZ_FN_COS, LZ_FN_TAN, LZ_FN_ASIN, LZ_FN_ACOS, LZ_FN_ATAN, LZ_FN_SINH,
    LZ_FN_COSH, LZ_FN_TANH, LZ_FN_ASINH, LZ_FN_ACOSH, LZ_FN_ATANH, LZ_FN_SQRT, LZ_FN_EXP,
    LZ_FN_LN, LZ_FN_LOG, LZ_FN_ABS, LZ_FN_FLOOR, LZ_FN_CEIL, LZ_FN_INT, LZ_FN_DEGREES,
    LZ_FN_RADIANS,
    LZ_FN_ATAN2, LZ_FN_MOD, LZ_FN_DIV_INT, LZ_FN_MIN, LZ_FN_MAX,
    LZ_FN_SELECT3, LZ_FN_SELECT4,
    LZ_FN_CALL    /* arg: index in calls[]; pops 3 arguments */
};

#define LZ_FN_STACK 64

typedef struct lz_fn {
    int n, cap;
    int *op, *arg;
    double *k;
    int nk, capk;
    const struct lz_fn **calls;
    int ncalls, capcalls;
    int depth;  /* stack depth the code needs (checked at compile time) */
    /* A function given by luz.h instead of code: called as callback(user, x, y, z). */
    double (*callback)(void *user, double x, double y, double z);
    void *user;
} lz_fn;

/* f(x, y, z); 0 for code deeper than LZ_FN_STACK (the compiler refuses such code). */
double lz_fn_eval(const lz_fn *f, double x, double y, double z);

typedef struct lz_iso {
    const lz_fn *fn;
    int container;   /* 0 box, 1 sphere */
    lz_vec3 lo, hi;  /* box */
    lz_vec3 centre;  /* sphere */
    double radius;
    double threshold, accuracy, max_gradient;
    int open;
    int max_trace;   /* roots searched per ray (POV-Ray's max_trace; 0 means 1) */
} lz_iso;

enum { LZ_ISO_SURFACE = 0, LZ_ISO_CONTAINER = 1 };

void lz_iso_roots(const lz_object *o, const lz_ray *r, lz_roots *out);
lz_vec3 lz_iso_normal(const lz_object *o, int part, lz_vec3 p_world);
int lz_iso_inside(const lz_object *o, lz_vec3 p_world);
lz_bbox lz_iso_bounds(const lz_object *o);

/*
 * The root of g(t) = f(P + tD) - threshold in [a, b] (object space, D of
 * any length), at most one: the subdivision described above with the
 * sign +1.  Returns 1 and *out, or 0 (also when max < 1).  Exposed for the
 * unit tests.
 */
int lz_iso_search(const lz_iso *iso, lz_vec3 P, lz_vec3 D, double a, double b, double *out,
                  int max);

#endif
