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
    if (f->callback)
        return f->callback(f->user, x, y, z);
    const double v[3] = { x, y, z };
    return eval_at(f, v, 0);
}

/* sign * (f(P + tD) - threshold): POV-Ray's Float_Function with its Inv3 sign. */
static double g_at(const lz_iso *iso, lz_vec3 P, lz_vec3 D, double t, double sign)
{
    lz_vec3 p = v3_madd(P, D, t);
    return sign * (lz_fn_eval(iso->fn, p.x, p.y, p.z) - iso->threshold);
}

/*
 * POV-Ray's recursive subdivision (Function_Find_Root_R): an interval of
 * parameter length w with end values f1, f2 and slope bound dt = G |D| w is
 * halved, near half first, while f1 + f2 < dt (so a zero is possible; note
 * the test is on the signed values, not |f1| + |f2|).  Once w < accuracy it
 * stops: the root is the interval's FAR end if f is negative there, else
 * there is none in this interval.  The root is thus only located to within
 * `accuracy`, and always on the inside of the surface.
 */
static int subdivide(const lz_iso *iso, lz_vec3 P, lz_vec3 D, double sign, double t1,
                     double f1, double t2, double f2, double dt, double w, double *root)
{
    if (w < iso->accuracy) {
        if (f2 < 0.0) {
            *root = t2;
            return 1;
        }
        return 0;
    }
    if (!(f1 + f2 - dt < 0.0))
        return 0;
    w *= 0.5;
    dt *= 0.5;
    double tm = t1 + w, fm = g_at(iso, P, D, tm, sign);
    return subdivide(iso, P, D, sign, t1, f1, tm, fm, dt, w, root) ||
           subdivide(iso, P, D, sign, tm, fm, t2, f2, dt, w, root);
}

/*
 * POV-Ray's Function_Find_Root without its per-thread cache: one root in
 * [a, b] or none.  Open surfaces flip the sign when the start is inside, so
 * a ray starting inside looks for the way out.  *sign is updated as POV's
 * Inv3 is.
 */
static int find_root(const lz_iso *iso, lz_vec3 P, lz_vec3 D, double a, double b,
                     double *sign, double *root)
{
    double f1 = g_at(iso, P, D, a, *sign);
    if (iso->open && f1 < 0.0) {
        *sign = -*sign;
        f1 = -f1;
    }
    double f2 = g_at(iso, P, D, b, *sign);
    double w = b - a;
    return subdivide(iso, P, D, *sign, a, f1, b, f2, iso->max_gradient * v3_len(D) * w, w,
                     root);
}

int lz_iso_search(const lz_iso *iso, lz_vec3 P, lz_vec3 D, double a, double b, double *out,
                  int max)
{
    double sign = 1.0;
    if (max < 1 || !(a < b))
        return 0;
    return find_root(iso, P, D, a, b, &sign, out);
}

/*
 * Container segment of P + tD (object space, D not normalised, t the world
 * parameter), as POV-Ray's IsoSurface::All_Intersections gets it.  Sphere:
 * Sphere::Intersect on the normalised direction (a miss when the origin is
 * outside and the centre behind, or the half chord squared <= EPSILON).
 * Box: Box::Intersect's slab test from t = 0 with its face choice (box.c);
 * side = the box face + 1, 0 for the sphere.
 */
static int container_segment(const lz_iso *iso, lz_vec3 P, lz_vec3 D, double *t0, double *t1,
                             int *side0, int *side1)
{
    *side0 = *side1 = 0;
    if (iso->container == 1) {
        double len = v3_len(D);
        lz_vec3 Dn = v3_scale(D, 1.0 / len);
        lz_vec3 oc = v3_sub(iso->centre, P);
        double oc2 = v3_dot(oc, oc), tca = v3_dot(oc, Dn), r2 = iso->radius * iso->radius;
        if (oc2 >= r2 && tca < LZ_EPSILON)
            return 0;
        double h2 = r2 - oc2 + tca * tca;
        if (!(h2 > LZ_EPSILON))
            return 0;
        double h = sqrt(h2);
        *t0 = (tca - h) / len;
        *t1 = (tca + h) / len;
        return 1;
    }
    static const int lo_s[3] = { LZ_BOX_X0, LZ_BOX_Y0, LZ_BOX_Z0 };
    static const int hi_s[3] = { LZ_BOX_X1, LZ_BOX_Y1, LZ_BOX_Z1 };
    const double p[3] = { P.x, P.y, P.z }, d[3] = { D.x, D.y, D.z };
    const double lo[3] = { iso->lo.x, iso->lo.y, iso->lo.z },
                 hi[3] = { iso->hi.x, iso->hi.y, iso->hi.z };
    double tmin = 0.0, tmax = LZ_BOUND_HUGE;
    int smin = LZ_BOX_X0, smax = LZ_BOX_X0;
    for (int a = 0; a < 3; a++) {
        double near_c, far_c, dabs;
        int near_s, far_s;
        if (d[a] < -LZ_EPSILON) {
            near_c = hi[a], far_c = lo[a], near_s = hi_s[a], far_s = lo_s[a], dabs = -d[a];
        } else if (d[a] > LZ_EPSILON) {
            near_c = lo[a], far_c = hi[a], near_s = lo_s[a], far_s = hi_s[a], dabs = d[a];
        } else {
            if (p[a] < lo[a] || p[a] > hi[a])
                return 0;
            continue;
        }
        double tol = a == 0 ? 0.0 : 1e-6; /* CLOSE_TOLERANCE on y and z only */
        double t = (far_c - p[a]) / d[a];
        if (t < tmin)
            return 0;
        if (t <= tmax - tol) {
            smax = far_s;
            tmax = t;
        } else if (a > 0 && t <= tmax + tol) {
            int prev = smax >> 1;
            if (a == 1 ? dabs > fabs(d[0]) : prev < 2 && dabs > fabs(d[prev]))
                smax = far_s;
        }
        t = (near_c - p[a]) / d[a];
        if (t >= tmin + tol) {
            if (t > tmax)
                return 0;
            smin = near_s;
            tmin = t;
        } else if (a > 0 && t >= tmin - tol) {
            int prev = smin >> 1;
            if (a == 1 ? dabs > fabs(d[0]) : prev < 2 && dabs > fabs(d[prev]))
                smin = near_s;
        }
    }
    if (tmax < LZ_DEPTH_TOL)
        return 0;
    *t0 = tmin;
    *t1 = tmax;
    *side0 = smin + 1;
    *side1 = smax + 1;
    return 1;
}

/* The object-space value f - threshold at P + tD. */
static double f_at(const lz_iso *iso, lz_vec3 P, lz_vec3 D, double t)
{
    return g_at(iso, P, D, t, 1.0);
}

/*
 * POV-Ray's IsoSurface::All_Intersections: the container segment [t0, t1] (t0 clamped to 0); without `open`,
 * a ray entering the container (t0 > accuracy) where f < 0 hits the
 * container there and nothing else; a ray starting in the container (t0 <=
 * accuracy) starts its search at 5 accuracy, with the sign flipped if the
 * function is inside there (it then looks for the way out), and hits the
 * container's far side if f < 0 there.  A segment shorter than accuracy has
 * no hit at all.  Then up to max_trace roots are searched (find_root), from
 * 5 accuracy if the ray starts on the surface.  Parts: LZ_ISO_SURFACE (0) for roots,
 * LZ_ISO_CONTAINER + side for container hits.  POV's per-thread cache of the
 * last failed search (a shortcut that can skip roots) is not reproduced.
 */
void lz_iso_roots(const lz_object *o, const lz_ray *r, lz_roots *out)
{
    out->n = 0;
    const lz_iso *iso = o->u.iso.iso;
    if (!iso || !iso->fn)
        return;
    double wl = v3_len(r->d);
    if (!(wl > 0.0))
        return;
    /* t in world distance (POV-Ray's rays are unit length); roots go out as t / wl */
    lz_vec3 P = r->o, D = v3_scale(r->d, 1.0 / wl);
    if (o->has_xform) {
        P = lz_obj_point(o, P);
        D = lz_obj_dir(o, D);
    }
    double t0, t1;
    int s0, s1;
    if (!container_segment(iso, P, D, &t0, &t1, &s0, &s1))
        return;
    if (t0 < 0.0)
        t0 = 0.0;
    const double acc = iso->accuracy, mg = iso->max_gradient;
    double sign = 1.0;
    int searched = 0; /* the container hit on entry counts as one of the max_trace */
    if (!iso->open) {
        double f0 = f_at(iso, P, D, t0);
        if (t0 > acc) {
            if (f0 < 0.0) {
                lz_roots_push(out, t0 / wl, LZ_ISO_CONTAINER + s0);
                searched = 1;
                sign = -1.0;
            }
        } else {
            if (f0 < mg * acc * 4.0) {
                t0 = acc * 5.0;
                if (f_at(iso, P, D, t0) < 0.0)
                    sign = -1.0;
            }
            if (f_at(iso, P, D, t1) < 0.0)
                lz_roots_push(out, t1 / wl, LZ_ISO_CONTAINER + s1);
        }
    }
    if (t1 > LZ_BOUND_HUGE)
        t1 = LZ_BOUND_HUGE;
    if (t0 > t1)
        t0 = t1;
    if (t1 - t0 < acc) {
        out->n = out->n > 0 ? out->n - 1 : 0; /* POV pops the one hit it pushed */
        return;
    }
    if (t0 < acc && sign == 1.0 && fabs(f_at(iso, P, D, t0)) < mg * acc * 4.0) {
        t0 = acc * 5.0; /* the ray starts on the surface: step off it */
        if (f_at(iso, P, D, t0) < 0.0)
            sign = -1.0;
    }
    /* max_trace searches, each from 5 accuracy beyond the last root with the sign flipped
     * (the next one is the way back out); luz's root list holds 4 */
    int max_trace = iso->max_trace > 0 ? iso->max_trace : 1;
    for (int itrace = searched; itrace < max_trace; itrace++) {
        double root;
        if (!find_root(iso, P, D, t0, t1, &sign, &root))
            break;
        if (out->n < 4)
            lz_roots_push(out, root / wl, LZ_ISO_SURFACE);
        t0 = root + acc * 5.0;
        if (t1 - t0 < acc)
            break;
        sign = -sign;
    }
}

lz_vec3 lz_iso_normal(const lz_object *o, int part, lz_vec3 p)
{
    const lz_iso *iso = o->u.iso.iso;
    if (o->has_xform)
        p = lz_obj_point(o, p);
    lz_vec3 n;
    if (part > LZ_ISO_CONTAINER) {
        /* a box container face (Box::Intersect's side) */
        int face = part - LZ_ISO_CONTAINER - 1;
        double s = (face & 1) ? 1.0 : -1.0;
        n = v3(0, 0, 0);
        if (face >> 1 == 0)
            n.x = s;
        else if (face >> 1 == 1)
            n.y = s;
        else
            n.z = s;
        return lz_obj_normal_to_world(o, n);
    }
    if (iso->container == 1) {
        /* IsoSurface::Normal: a point on the container sphere takes its normal */
        n = v3_sub(p, iso->centre);
        if (fabs(v3_len(n) - iso->radius) < LZ_EPSILON)
            return lz_obj_normal_to_world(o, n);
    }
    /* forward differences with the step `accuracy`, as POV-Ray's IsoSurface::Normal */
    double h = iso->accuracy;
    const lz_fn *f = iso->fn;
    double f0 = lz_fn_eval(f, p.x, p.y, p.z);
    n = v3(lz_fn_eval(f, p.x + h, p.y, p.z) - f0, lz_fn_eval(f, p.x, p.y + h, p.z) - f0,
           lz_fn_eval(f, p.x, p.y, p.z + h) - f0);
    if (n.x == 0.0 && n.y == 0.0 && n.z == 0.0)
        n = v3(1, 0, 0);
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
    in = in && !(lz_fn_eval(iso->fn, p.x, p.y, p.z) - iso->threshold > 0.0);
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
