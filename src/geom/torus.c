/* SPDX-License-Identifier: MIT */
/*
 * torus.c - POV-Ray's torus (torus.cpp; povray-semantics.md section 9 for
 * the conventions): major radius R about the object's y axis, minor radius
 * r, always intersected in object space with the direction normalised
 * there (length len).  The ray origin is first moved to within R + 2r of
 * the centre when it is farther (POV-Ray does the same, for precision);
 * roots are kept when depth / len > 1e-4 (torus.cpp's DEPTH_TOLERANCE, in
 * the world ray's parameter) and below MAX_DISTANCE.
 *
 * Roots: the quartic q(s) = (|P + sD|^2 + R^2 - r^2)^2 - 4R^2((Px + sDx)^2 + (Pz + sDz)^2)
 * is searched over the segment where the ray is inside the bounding sphere
 * R + r, split at the real roots of q' (a cubic, solved in closed form and
 * polished) into pieces on which q is monotonic; each piece with a sign
 * change holds exactly one root, found by safeguarded Newton / bisection to
 * full double precision.  `sturm` is accepted and changes nothing: this
 * search is already as robust as POV-Ray's Sturm sequences (a tangent
 * double root, where q touches 0 without a sign change, is a grazing hit
 * that both may miss).
 *
 * Normal: P - M with M the nearest point of the core circle (torus.cpp);
 * inside: distance to the core circle <= r, `inverse` flipping it.
 */
#include "geom/shapes.h"
#include "geom/torus.h"

#include <math.h>

#define TORUS_DEPTH_TOL 1e-4

/* q(s) and q'(s) for the coefficients c[0..4] of s^4..s^0. */
static double poly4(const double c[5], double s)
{
    return (((c[0] * s + c[1]) * s + c[2]) * s + c[3]) * s + c[4];
}
static double dpoly4(const double c[5], double s)
{
    return ((4.0 * c[0] * s + 3.0 * c[1]) * s + 2.0 * c[2]) * s + c[3];
}

int lz_cubic_real_roots(double a, double b, double c, double d, double out[3])
{
    /* a s^3 + b s^2 + c s + d: the depressed cubic by Viete / Cardano. */
    if (a == 0.0) {
        if (b == 0.0) {
            if (c == 0.0)
                return 0;
            out[0] = -d / c;
            return 1;
        }
        double disc = c * c - 4.0 * b * d;
        if (disc < 0.0)
            return 0;
        double q = -0.5 * (c + (c >= 0.0 ? sqrt(disc) : -sqrt(disc)));
        int n = 0;
        if (q != 0.0)
            out[n++] = d / q;
        out[n++] = q / b;
        return n;
    }
    double A = b / a, B = c / a, C = d / a;
    double Q = (A * A - 3.0 * B) / 9.0;
    double R = (2.0 * A * A * A - 9.0 * A * B + 27.0 * C) / 54.0;
    int n;
    if (R * R < Q * Q * Q) {
        double th = acos(R / sqrt(Q * Q * Q));
        double m = -2.0 * sqrt(Q);
        out[0] = m * cos(th / 3.0) - A / 3.0;
        out[1] = m * cos((th + 2.0 * 3.14159265358979323846) / 3.0) - A / 3.0;
        out[2] = m * cos((th - 2.0 * 3.14159265358979323846) / 3.0) - A / 3.0;
        n = 3;
    } else {
        double AA = -cbrt(fabs(R) + sqrt(R * R - Q * Q * Q));
        if (R < 0.0)
            AA = -AA;
        double BB = AA != 0.0 ? Q / AA : 0.0;
        out[0] = AA + BB - A / 3.0;
        n = 1;
    }
    /* two Newton steps against the rounding of the closed form */
    for (int i = 0; i < n; i++)
        for (int k = 0; k < 2; k++) {
            double s = out[i];
            double f = ((a * s + b) * s + c) * s + d, df = (3.0 * a * s + 2.0 * b) * s + c;
            if (df != 0.0)
                out[i] = s - f / df;
        }
    return n;
}

/* The one root of q in [lo, hi] given f(lo), f(hi) of opposite signs. */
static double refine(const double c[5], double lo, double hi, double flo)
{
    double s = 0.5 * (lo + hi);
    for (int it = 0; it < 100; it++) {
        double f = poly4(c, s);
        if (f == 0.0)
            return s;
        if ((f < 0.0) == (flo < 0.0))
            lo = s, flo = f;
        else
            hi = s;
        double df = dpoly4(c, s), ns = df != 0.0 ? s - f / df : lo - 1.0;
        if (!(ns > lo && ns < hi))
            ns = 0.5 * (lo + hi); /* Newton left the bracket: bisect */
        if (fabs(ns - s) <= 1e-15 * (fabs(s) + 1e-300) || hi - lo <= 1e-15 * fabs(hi))
            return ns;
        s = ns;
    }
    return s;
}

int lz_torus_solve(double R, double r, lz_vec3 P, lz_vec3 D, double lo, double hi, double out[4])
{
    double k1 = v3_dot(P, P) + R * R - r * r, k2 = v3_dot(P, D);
    double c[5];
    c[0] = 1.0;
    c[1] = 4.0 * k2;
    c[2] = 4.0 * k2 * k2 + 2.0 * k1 - 4.0 * R * R * (D.x * D.x + D.z * D.z);
    c[3] = 4.0 * k2 * k1 - 8.0 * R * R * (P.x * D.x + P.z * D.z);
    c[4] = k1 * k1 - 4.0 * R * R * (P.x * P.x + P.z * P.z);
    double ext[3], cut[5];
    int ne = lz_cubic_real_roots(4.0, 3.0 * c[1], 2.0 * c[2], c[3], ext), nc = 0;
    cut[nc++] = lo;
    for (int i = 0; i < ne; i++)
        if (ext[i] > lo && ext[i] < hi)
            cut[nc++] = ext[i];
    cut[nc++] = hi;
    for (int i = 1; i < nc; i++) /* sort (at most 5) */
        for (int j = i; j > 0 && cut[j] < cut[j - 1]; j--) {
            double t = cut[j];
            cut[j] = cut[j - 1];
            cut[j - 1] = t;
        }
    int n = 0;
    double fa = poly4(c, cut[0]);
    for (int i = 0; i + 1 < nc && n < 4; i++) {
        double fb = poly4(c, cut[i + 1]);
        if (fa == 0.0)
            out[n++] = cut[i];
        else if ((fa < 0.0) != (fb < 0.0) && fb != 0.0)
            out[n++] = refine(c, cut[i], cut[i + 1], fa);
        fa = fb;
    }
    if (n < 4 && fa == 0.0)
        out[n++] = cut[nc - 1];
    return n;
}

void lz_torus_roots(const lz_object *o, const lz_ray *r, lz_roots *out)
{
    out->n = 0;
    double R = o->u.torus.major, rm = o->u.torus.minor;
    lz_vec3 P = r->o, D = r->d;
    if (o->has_xform) {
        P = lz_obj_point(o, P);
        D = lz_obj_dir(o, D);
    }
    double len = v3_len(D);
    if (!(len > 0.0))
        return;
    D = v3_scale(D, 1.0 / len);
    /* Move P to within R + 2r, as torus.cpp does, so q is evaluated near its roots. */
    double bs = R + rm + rm, closer = 0.0, dp2 = v3_dot(P, P);
    if (dp2 > bs * bs) {
        closer = sqrt(dp2) - bs;
        P = v3_madd(P, D, closer);
    }
    /* The segment inside the bounding sphere R + r (a little enlarged). */
    double rb = (R + rm) * (1.0 + 1e-9) + 1e-12;
    double b = v3_dot(P, D), cc = v3_dot(P, P) - rb * rb, disc = b * b - cc;
    if (disc < 0.0)
        return;
    double sq = sqrt(disc);
    double roots[4];
    int n = lz_torus_solve(R, rm, P, D, -b - sq, -b + sq, roots);
    for (int i = 0; i < n; i++) {
        double t = (roots[i] + closer) / len;
        if (t > TORUS_DEPTH_TOL && t < LZ_MAX_DISTANCE)
            lz_roots_push(out, t, 0);
    }
}

lz_vec3 lz_torus_normal(const lz_object *o, lz_vec3 p)
{
    if (o->has_xform)
        p = lz_obj_point(o, p);
    double dist = sqrt(p.x * p.x + p.z * p.z), R = o->u.torus.major;
    lz_vec3 m = dist > LZ_EPSILON ? v3(R * p.x / dist, 0.0, R * p.z / dist) : v3(0, 0, 0);
    return lz_obj_normal_to_world(o, v3_sub(p, m));
}

int lz_torus_inside(const lz_object *o, lz_vec3 p)
{
    if (o->has_xform)
        p = lz_obj_point(o, p);
    double rr = sqrt(p.x * p.x + p.z * p.z) - o->u.torus.major;
    int in = p.y * p.y + rr * rr <= o->u.torus.minor * o->u.torus.minor;
    return (o->flags & LZ_OBJ_INVERSE) ? !in : in;
}

lz_bbox lz_torus_bounds(const lz_object *o)
{
    double r1 = o->u.torus.minor, r2 = o->u.torus.major + o->u.torus.minor;
    lz_bbox b;
    b.lo = v3(-r2, -r1, -r2);
    b.hi = v3(r2, r1, r2);
    return o->has_xform ? lz_xform_bbox(&o->xform, b) : b;
}
