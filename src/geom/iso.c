/* SPDX-License-Identifier: MIT */
/*
 * iso.c - the isosurface: the function evaluator and the Lipschitz ray
 * search (see iso.h).  Object space is the isosurface's own; the ray
 * direction is normalised there (length len) and roots are world
 * parameters s / len, kept above the surface's accuracy so that a ray
 * leaving the surface does not find it again at its origin.
 */
#include "geom/iso.h"

#include <math.h>

static double b2d(int b) { return b ? 1.0 : 0.0; }

static double eval_at(const lz_fn *f, const double v[3], int depth)
{
    double st[LZ_FN_STACK];
    int sp = 0;
    if (f->depth > LZ_FN_STACK || depth > 32)
        return 0.0;
    for (int i = 0; i < f->n; i++) {
        int a = f->arg[i];
        double *t = st + sp - 1; /* top */
        switch (f->op[i]) {
        case LZ_FN_CONST: st[sp++] = f->k[a]; break;
        case LZ_FN_VAR: st[sp++] = v[a]; break;
        case LZ_FN_ADD: t[-1] += t[0]; sp--; break;
        case LZ_FN_SUB: t[-1] -= t[0]; sp--; break;
        case LZ_FN_MUL: t[-1] *= t[0]; sp--; break;
        case LZ_FN_DIV: t[-1] /= t[0]; sp--; break;
        case LZ_FN_POW: t[-1] = pow(t[-1], t[0]); sp--; break;
        case LZ_FN_NEG: t[0] = -t[0]; break;
        case LZ_FN_NOT: t[0] = b2d(t[0] == 0.0); break;
        case LZ_FN_LT: t[-1] = b2d(t[-1] < t[0]); sp--; break;
        case LZ_FN_LE: t[-1] = b2d(t[-1] <= t[0]); sp--; break;
        case LZ_FN_GT: t[-1] = b2d(t[-1] > t[0]); sp--; break;
        case LZ_FN_GE: t[-1] = b2d(t[-1] >= t[0]); sp--; break;
        case LZ_FN_EQ: t[-1] = b2d(t[-1] == t[0]); sp--; break;
        case LZ_FN_NE: t[-1] = b2d(t[-1] != t[0]); sp--; break;
        case LZ_FN_AND: t[-1] = b2d(t[-1] != 0.0 && t[0] != 0.0); sp--; break;
        case LZ_FN_OR: t[-1] = b2d(t[-1] != 0.0 || t[0] != 0.0); sp--; break;
        case LZ_FN_COND: t[-2] = t[-2] != 0.0 ? t[-1] : t[0]; sp -= 2; break;
        case LZ_FN_SIN: t[0] = sin(t[0]); break;
        case LZ_FN_COS: t[0] = cos(t[0]); break;
        case LZ_FN_TAN: t[0] = tan(t[0]); break;
        case LZ_FN_ASIN: t[0] = asin(t[0]); break;
        case LZ_FN_ACOS: t[0] = acos(t[0]); break;
        case LZ_FN_ATAN: t[0] = atan(t[0]); break;
        case LZ_FN_SINH: t[0] = sinh(t[0]); break;
        case LZ_FN_COSH: t[0] = cosh(t[0]); break;
        case LZ_FN_TANH: t[0] = tanh(t[0]); break;
        case LZ_FN_ASINH: t[0] = asinh(t[0]); break;
        case LZ_FN_ACOSH: t[0] = acosh(t[0]); break;
        case LZ_FN_ATANH: t[0] = atanh(t[0]); break;
        case LZ_FN_SQRT: t[0] = sqrt(t[0]); break;
        case LZ_FN_EXP: t[0] = exp(t[0]); break;
        case LZ_FN_LN: t[0] = log(t[0]); break;
        case LZ_FN_LOG: t[0] = log10(t[0]); break;
        case LZ_FN_ABS: t[0] = fabs(t[0]); break;
        case LZ_FN_FLOOR: t[0] = floor(t[0]); break;
        case LZ_FN_CEIL: t[0] = ceil(t[0]); break;
        case LZ_FN_INT: t[0] = trunc(t[0]); break;
        case LZ_FN_DEGREES: t[0] *= 180.0 / 3.14159265358979323846; break;
        case LZ_FN_RADIANS: t[0] *= 3.14159265358979323846 / 180.0; break;
        case LZ_FN_ATAN2: t[-1] = atan2(t[-1], t[0]); sp--; break;
        case LZ_FN_MOD: t[-1] = fmod(t[-1], t[0]); sp--; break;
        case LZ_FN_DIV_INT: t[-1] = trunc(t[-1] / t[0]); sp--; break;
        case LZ_FN_MIN: t[-1] = t[0] < t[-1] ? t[0] : t[-1]; sp--; break;
        case LZ_FN_MAX: t[-1] = t[0] > t[-1] ? t[0] : t[-1]; sp--; break;
        case LZ_FN_SELECT3: t[-2] = t[-2] < 0.0 ? t[-1] : t[0]; sp -= 2; break;
        case LZ_FN_SELECT4:
            t[-3] = t[-3] < 0.0 ? t[-2] : t[-3] == 0.0 ? t[-1] : t[0];
            sp -= 3;
            break;
        case LZ_FN_CALL: {
            double args[3] = { t[-2], t[-1], t[0] };
            sp -= 2;
            st[sp - 1] = eval_at(f->calls[a], args, depth + 1);
            break;
        }
        default: return 0.0;
        }
    }
    return sp > 0 ? st[sp - 1] : 0.0;
}

double lz_fn_eval(const lz_fn *f, double x, double y, double z)
{
    const double v[3] = { x, y, z };
    return eval_at(f, v, 0);
}

static double g_at(const lz_iso *iso, lz_vec3 P, lz_vec3 D, double s)
{
    lz_vec3 p = v3_madd(P, D, s);
    return lz_fn_eval(iso->fn, p.x, p.y, p.z) - iso->threshold;
}

/* The zero between a and b where g changes sign (fa != 0 on a's side): regula falsi
 * (Illinois) to full precision. */
static double refine(const lz_iso *iso, lz_vec3 P, lz_vec3 D, double a, double b, double fa,
                     double fb)
{
    int side = 0;
    for (int it = 0; it < 60 && b - a > 1e-14 * (fabs(a) + 1.0); it++) {
        double m = (a * fb - b * fa) / (fb - fa);
        if (!(m > a && m < b))
            m = 0.5 * (a + b);
        double fm = g_at(iso, P, D, m);
        if (fm == 0.0)
            return m;
        if ((fm < 0.0) == (fa < 0.0)) {
            a = m;
            fa = fm;
            if (side == -1)
                fb *= 0.5;
            side = -1;
        } else {
            b = m;
            fb = fm;
            if (side == 1)
                fa *= 0.5;
            side = 1;
        }
    }
    return (a * fb - b * fa) / (fb - fa);
}

/* Nearest zero in [a, b] (fa, fb the end values), or NAN. */
static double search(const lz_iso *iso, lz_vec3 P, lz_vec3 D, double a, double b, double fa,
                     double fb, int depth)
{
    if (fabs(fa) + fabs(fb) > iso->max_gradient * (b - a))
        return NAN; /* |g| cannot reach 0 inside with slope at most max_gradient */
    if (fa == 0.0)
        return a;
    if (b - a <= iso->accuracy || depth > 60) {
        if ((fa < 0.0) != (fb < 0.0))
            return refine(iso, P, D, a, b, fa, fb);
        /* No sign change over less than `accuracy`: look inside once more (a feature thinner
         * than the interval); a mere approach to the surface (a ray leaving it, or grazing)
         * has no zero and must not count. */
        for (int k = 1; k < 4; k++) {
            double m = a + (b - a) * k / 4.0, fm = g_at(iso, P, D, m);
            if ((fm < 0.0) != (fa < 0.0) || fm == 0.0)
                return fm == 0.0 ? m : refine(iso, P, D, a, m, fa, fm);
        }
        return NAN;
    }
    double m = 0.5 * (a + b), fm = g_at(iso, P, D, m);
    double t = search(iso, P, D, a, m, fa, fm, depth + 1);
    if (t == t)
        return t;
    return search(iso, P, D, m, b, fm, fb, depth + 1);
}

int lz_iso_search(const lz_iso *iso, lz_vec3 P, lz_vec3 D, double a, double b, double *out,
                  int max)
{
    int n = 0;
    double fa = g_at(iso, P, D, a), fb = g_at(iso, P, D, b);
    while (n < max && a < b) {
        double t = search(iso, P, D, a, b, fa, fb, 0);
        if (t != t)
            break;
        out[n++] = t;
        /* go on beyond this zero, past the region of width accuracy around it */
        a = t + iso->accuracy;
        if (a >= b)
            break;
        fa = g_at(iso, P, D, a);
        /* skip the rest of a touching contact: need a sign flip back before the next zero */
    }
    return n;
}

/* Container segment [s0, s1] of the unit ray P + sD; 0 if missed. */
static int container_segment(const lz_iso *iso, lz_vec3 P, lz_vec3 D, double *s0, double *s1)
{
    if (iso->container == 1) {
        lz_vec3 oc = v3_sub(P, iso->centre);
        double b = v3_dot(oc, D), c = v3_dot(oc, oc) - iso->radius * iso->radius;
        double disc = b * b - c;
        if (disc < 0.0)
            return 0;
        double q = sqrt(disc);
        *s0 = -b - q;
        *s1 = -b + q;
        return 1;
    }
    double lo = -HUGE_VAL, hi = HUGE_VAL;
    const double o[3] = { P.x, P.y, P.z }, d[3] = { D.x, D.y, D.z };
    const double bl[3] = { iso->lo.x, iso->lo.y, iso->lo.z },
                 bh[3] = { iso->hi.x, iso->hi.y, iso->hi.z };
    for (int i = 0; i < 3; i++) {
        if (fabs(d[i]) < 1e-15) {
            if (o[i] < bl[i] || o[i] > bh[i])
                return 0;
            continue;
        }
        double t1 = (bl[i] - o[i]) / d[i], t2 = (bh[i] - o[i]) / d[i];
        if (t1 > t2) {
            double tt = t1;
            t1 = t2;
            t2 = tt;
        }
        if (t1 > lo)
            lo = t1;
        if (t2 < hi)
            hi = t2;
    }
    if (lo > hi)
        return 0;
    *s0 = lo;
    *s1 = hi;
    return 1;
}

void lz_iso_roots(const lz_object *o, const lz_ray *r, lz_roots *out)
{
    out->n = 0;
    const lz_iso *iso = o->u.iso.iso;
    if (!iso || !iso->fn)
        return;
    lz_vec3 P = r->o, D = r->d;
    if (o->has_xform) {
        P = lz_obj_point(o, P);
        D = lz_obj_dir(o, D);
    }
    double len = v3_len(D);
    if (!(len > 0.0))
        return;
    D = v3_scale(D, 1.0 / len);
    double s0, s1;
    if (!container_segment(iso, P, D, &s0, &s1) || s1 <= 0.0)
        return;
    double tol = iso->accuracy; /* depth tolerance: a ray leaving the surface ignores it */
    int entered_inside = 0;
    if (!iso->open && s0 > tol && g_at(iso, P, D, s0) < 0.0) {
        lz_roots_push(out, s0 / len, LZ_ISO_CONTAINER); /* the container closes the shape */
        entered_inside = 1;
    }
    double a = s0 > tol ? s0 : tol;
    double z[3];
    int n = a < s1 ? lz_iso_search(iso, P, D, a, s1, z, 3 - entered_inside) : 0;
    for (int i = 0; i < n && out->n < 3; i++)
        if (z[i] / len < LZ_MAX_DISTANCE)
            lz_roots_push(out, z[i] / len, LZ_ISO_SURFACE);
    if (!iso->open && s1 > tol && out->n < 4 && g_at(iso, P, D, s1) < 0.0)
        lz_roots_push(out, s1 / len, LZ_ISO_CONTAINER);
}

lz_vec3 lz_iso_normal(const lz_object *o, int part, lz_vec3 p)
{
    const lz_iso *iso = o->u.iso.iso;
    if (o->has_xform)
        p = lz_obj_point(o, p);
    lz_vec3 n;
    if (part == LZ_ISO_CONTAINER) {
        if (iso->container == 1) {
            n = v3_sub(p, iso->centre);
        } else {
            /* the box face the point lies on: the nearest one */
            double best = HUGE_VAL;
            n = v3(0, 1, 0);
            const double c[3] = { p.x, p.y, p.z };
            const double lo[3] = { iso->lo.x, iso->lo.y, iso->lo.z },
                         hi[3] = { iso->hi.x, iso->hi.y, iso->hi.z };
            for (int i = 0; i < 3; i++) {
                double dl = fabs(c[i] - lo[i]), dh = fabs(c[i] - hi[i]);
                if (dl < best) {
                    best = dl;
                    n = v3(i == 0 ? -1 : 0, i == 1 ? -1 : 0, i == 2 ? -1 : 0);
                }
                if (dh < best) {
                    best = dh;
                    n = v3(i == 0 ? 1 : 0, i == 1 ? 1 : 0, i == 2 ? 1 : 0);
                }
            }
        }
    } else {
        /* forward differences with the step `accuracy`, as POV-Ray's IsoSurface::Normal */
        double h = iso->accuracy;
        const lz_fn *f = iso->fn;
        double f0 = lz_fn_eval(f, p.x, p.y, p.z);
        n = v3(lz_fn_eval(f, p.x + h, p.y, p.z) - f0, lz_fn_eval(f, p.x, p.y + h, p.z) - f0,
               lz_fn_eval(f, p.x, p.y, p.z + h) - f0);
        if (!(v3_dot(n, n) > 0.0))
            n = v3(0, 1, 0);
    }
    return lz_obj_normal_to_world(o, n);
}

int lz_iso_inside(const lz_object *o, lz_vec3 p)
{
    const lz_iso *iso = o->u.iso.iso;
    if (o->has_xform)
        p = lz_obj_point(o, p);
    int in;
    if (iso->container == 1) {
        lz_vec3 d = v3_sub(p, iso->centre);
        in = v3_dot(d, d) <= iso->radius * iso->radius;
    } else {
        in = p.x >= iso->lo.x && p.x <= iso->hi.x && p.y >= iso->lo.y && p.y <= iso->hi.y &&
             p.z >= iso->lo.z && p.z <= iso->hi.z;
    }
    in = in && lz_fn_eval(iso->fn, p.x, p.y, p.z) < iso->threshold;
    return (o->flags & LZ_OBJ_INVERSE) ? !in : in;
}

lz_bbox lz_iso_bounds(const lz_object *o)
{
    const lz_iso *iso = o->u.iso.iso;
    lz_bbox b;
    if (iso->container == 1) {
        double r = iso->radius;
        b.lo = v3_sub(iso->centre, v3(r, r, r));
        b.hi = v3_add(iso->centre, v3(r, r, r));
    } else {
        b.lo = iso->lo;
        b.hi = iso->hi;
    }
    return o->has_xform ? lz_xform_bbox(&o->xform, b) : b;
}
