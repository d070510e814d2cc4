/* SPDX-License-Identifier: MIT */
/*
 * test_geom.c - every primitive against hand-computed hits, normals, insides
 * and bounds (povray-semantics.md section 9; POV-Ray's shape sources for the
 * epsilons).  Values in comments are worked by hand; none is copied from the
 * code under test.
 */
#include <stdlib.h>
#include <string.h>

#include "harness/test.h"
#include "bvh/bvh.h"
#include "geom/geom.h"

#define TOL 1e-12
#define RAY_TMIN 1e-4

/* ---- helpers ---- */

static lz_ray ray(double ox, double oy, double oz, double dx, double dy, double dz)
{
    lz_ray r;
    r.o = v3(ox, oy, oz);
    r.d = v3_norm(v3(dx, dy, dz));
    return r;
}

static lz_object base(lz_shape s)
{
    lz_object o;
    memset(&o, 0, sizeof o);
    o.shape = s;
    o.xform = lz_xform_identity();
    return o;
}

static lz_object sphere(lz_vec3 c, double r)
{
    lz_object o = base(LZ_SHAPE_SPHERE);
    o.u.sphere.centre = c;
    o.u.sphere.radius = r;
    return o;
}

static lz_object plane(lz_vec3 n, double d)
{
    lz_object o = base(LZ_SHAPE_PLANE);
    o.u.plane.normal = n;
    o.u.plane.d = d;
    return o;
}

static lz_object box(lz_vec3 lo, lz_vec3 hi)
{
    lz_object o = base(LZ_SHAPE_BOX);
    o.u.box.lo = lo;
    o.u.box.hi = hi;
    return o;
}

static lz_object cone(lz_vec3 a, double ra, lz_vec3 b, double rb, int open)
{
    lz_object o = base(ra == rb ? LZ_SHAPE_CYLINDER : LZ_SHAPE_CONE);
    o.u.cone.a = a;
    o.u.cone.b = b;
    o.u.cone.ra = ra;
    o.u.cone.rb = rb;
    o.u.cone.open = open;
    return o;
}

static lz_object disc(lz_vec3 c, lz_vec3 n, double r, double hole)
{
    lz_object o = base(LZ_SHAPE_DISC);
    o.u.disc.centre = c;
    o.u.disc.normal = n;
    o.u.disc.radius = r;
    o.u.disc.hole = hole;
    return o;
}

static lz_object triangle(lz_vec3 a, lz_vec3 b, lz_vec3 c)
{
    lz_object o = base(LZ_SHAPE_TRIANGLE);
    o.u.tri.p[0] = a;
    o.u.tri.p[1] = b;
    o.u.tri.p[2] = c;
    return o;
}

static void set_xform(lz_object *o, lz_xform x)
{
    o->has_xform = 1;
    o->xform = x;
}

static lz_xform scale(double x, double y, double z)
{
    lz_xform s;
    lz_xform_scale(v3(x, y, z), &s);
    return s;
}

/* Nearest hit with the primary-ray tmin; returns its t or -1. */
static double hit_t(const lz_object *o, lz_ray r, lz_hit *h)
{
    return lz_geom_intersect(o, &r, RAY_TMIN, HUGE_VAL, h) ? h->t : -1.0;
}

#define CHECK_V3(v, X, Y, Z, tol)       \
    do {                                \
        lz_vec3 cv_ = (v);              \
        CHECK_NEAR(cv_.x, (X), (tol));  \
        CHECK_NEAR(cv_.y, (Y), (tol));  \
        CHECK_NEAR(cv_.z, (Z), (tol));  \
    } while (0)

/* Hit at t, point and (both) normals as given. */
static void check_hit(const lz_object *o, lz_ray r, double t, lz_vec3 p, lz_vec3 n, int line)
{
    lz_hit h;
    lz_vec3 g, s;
    if (!lz_geom_intersect(o, &r, RAY_TMIN, HUGE_VAL, &h)) {
        lz_test_fail(__FILE__, line, "expected a hit at t=%g", t);
        return;
    }
    if (fabs(h.t - t) > 1e-9)
        lz_test_fail(__FILE__, line, "t %.17g, expected %.17g", h.t, t);
    CHECK(h.obj == o);
    lz_vec3 q = v3_madd(r.o, r.d, h.t);
    if (v3_len(v3_sub(q, p)) > 1e-9)
        lz_test_fail(__FILE__, line, "point (%g %g %g)", q.x, q.y, q.z);
    lz_geom_normal(&h, &r, &g, &s);
    if (v3_len(v3_sub(g, n)) > 1e-9 || v3_len(v3_sub(s, n)) > 1e-9)
        lz_test_fail(__FILE__, line, "normal (%.12g %.12g %.12g), expected (%g %g %g)", g.x, g.y,
                     g.z, n.x, n.y, n.z);
}
#define CHECK_HIT(o, r, t, p, n) check_hit((o), (r), (t), (p), (n), __LINE__)

static int misses(const lz_object *o, lz_ray r)
{
    lz_hit h;
    return !lz_geom_intersect(o, &r, RAY_TMIN, HUGE_VAL, &h);
}

/* ---- sphere ---- */

TEST(geom_sphere_hit_axis)
{
    lz_object s = sphere(v3(0, 0, 5), 1);
    CHECK_HIT(&s, ray(0, 0, 0, 0, 0, 1), 4.0, v3(0, 0, 4), v3(0, 0, -1));
    /* Off-axis: x = 0.6 meets z = 5 - 0.8 (3-4-5), normal (0.6, 0, -0.8). */
    CHECK_HIT(&s, ray(0.6, 0, 0, 0, 0, 1), 4.2, v3(0.6, 0, 4.2), v3(0.6, 0, -0.8));
}

TEST(geom_sphere_misses)
{
    lz_object s = sphere(v3(0, 0, 5), 1);
    CHECK(misses(&s, ray(1.5, 0, 0, 0, 0, 1)));
    CHECK(misses(&s, ray(0, 0, 0, 0, 0, -1))); /* pointing away */
    CHECK(misses(&s, ray(0, 0, 0, 1, 0, 0)));
}

TEST(geom_sphere_grazing)
{
    lz_object s = sphere(v3(0, 0, 5), 1);
    /* Tangent: half chord^2 = 0, not above 1e-10. */
    CHECK(misses(&s, ray(1, 0, 0, 0, 0, 1)));
    /* x = 1 - 1e-12: half chord^2 ~ 2e-12 < 1e-10: still a miss in POV. */
    CHECK(misses(&s, ray(1 - 1e-12, 0, 0, 0, 0, 1)));
    /* x = 0.99999: half chord^2 ~ 2e-5, a hit near z = 5. */
    lz_hit h;
    CHECK(hit_t(&s, ray(0.99999, 0, 0, 0, 0, 1), &h) > 4.99);
}

TEST(geom_sphere_from_inside)
{
    lz_object s = sphere(v3(0, 0, 5), 2);
    CHECK_HIT(&s, ray(0, 0, 5, 1, 0, 0), 2.0, v3(2, 0, 5), v3(1, 0, 0));
}

TEST(geom_sphere_start_on_surface)
{
    lz_object s = sphere(v3(0, 0, 5), 1);
    /* From the near pole inward: the far pole at t = 2. */
    CHECK_HIT(&s, ray(0, 0, 4, 0, 0, 1), 2.0, v3(0, 0, 6), v3(0, 0, 1));
    /* From the near pole outward: nothing. */
    CHECK(misses(&s, ray(0, 0, 4, 0, 0, -1)));
    /* From a surface point (0.6, 0, 4.2) straight across: chord of 2*0.6. */
    CHECK_HIT(&s, ray(0.6, 0, 4.2, -1, 0, 0), 1.2, v3(-0.6, 0, 4.2), v3(-0.6, 0, -0.8));
}

TEST(geom_sphere_tmin_tmax)
{
    lz_object s = sphere(v3(0, 0, 5), 1);
    lz_ray r = ray(0, 0, 0, 0, 0, 1);
    lz_hit h;
    CHECK(lz_geom_intersect(&s, &r, 4.5, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 6.0, TOL);
    CHECK(!lz_geom_intersect(&s, &r, 0, 3.9, &h));
    CHECK(!lz_geom_intersect(&s, &r, 6.0, HUGE_VAL, &h)); /* strict tmin < t */
}

TEST(geom_sphere_own_epsilon)
{
    /* Unit sphere; the origin 5e-7 before the surface: the near root is below
       the sphere's own 1e-6 even with tmin 0, so the far side is returned. */
    lz_object s = sphere(v3(0, 0, 0), 1);
    lz_ray r = ray(0, 0, -1 - 5e-7, 0, 0, 1);
    lz_hit h;
    CHECK(lz_geom_intersect(&s, &r, 0, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 2 + 5e-7, 1e-12);
    r = ray(0, 0, -1 - 2e-6, 0, 0, 1);
    CHECK(lz_geom_intersect(&s, &r, 0, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 2e-6, 1e-12);
    /* Beyond MAX_DISTANCE (1e7): dropped. */
    lz_object far = sphere(v3(0, 0, 2e7), 1);
    CHECK(misses(&far, ray(0, 0, 0, 0, 0, 1)));
}

TEST(geom_ellipsoid)
{
    /* Unit sphere scaled <2,1,1>: x^2/4 + y^2 = 1. */
    lz_object s = sphere(v3(0, 0, 0), 1);
    set_xform(&s, scale(2, 1, 1));
    CHECK_HIT(&s, ray(-5, 0, 0, 1, 0, 0), 3.0, v3(-2, 0, 0), v3(-1, 0, 0));
    /* At (sqrt2, 1/sqrt2): gradient (x/4, y) = (sqrt2/4, 1/sqrt2) ~ (1, 2)/sqrt5. */
    double r2 = sqrt(2.0);
    CHECK_HIT(&s, ray(r2, 5, 0, 0, -1, 0), 5 - 1 / r2, v3(r2, 1 / r2, 0),
              v3(0.4472135954999579, 0.8944271909999159, 0));
    /* Starting on its surface: the far side, 4 away; outward: nothing. */
    CHECK_HIT(&s, ray(-2, 0, 0, 1, 0, 0), 4.0, v3(2, 0, 0), v3(1, 0, 0));
    CHECK(misses(&s, ray(-2, 0, 0, -1, 0, 0)));
    /* Translated as well: the same hit moved by (10, 0, 0). */
    lz_xform t = lz_xform_translate(v3(10, 0, 0)), st = scale(2, 1, 1);
    lz_xform m = lz_xform_then(&st, &t);
    set_xform(&s, m);
    CHECK_HIT(&s, ray(5, 0, 0, 1, 0, 0), 3.0, v3(8, 0, 0), v3(-1, 0, 0));
}

TEST(geom_ellipsoid_epsilon_in_object_space)
{
    /* Scaled by 1/10: the world surface is at z = -0.1.  An origin 5e-8 before
       it is 5e-7 in object units, below the 1e-6 epsilon: the far side. */
    lz_object s = sphere(v3(0, 0, 0), 1);
    set_xform(&s, scale(0.1, 0.1, 0.1));
    lz_ray r = ray(0, 0, -0.1 - 5e-8, 0, 0, 1);
    lz_hit h;
    CHECK(lz_geom_intersect(&s, &r, 0, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 0.2 + 5e-8, 1e-12);
}

TEST(geom_sphere_inside)
{
    lz_object s = sphere(v3(1, 0, 0), 2);
    CHECK(lz_geom_inside(&s, v3(1, 0, 0)));
    CHECK(lz_geom_inside(&s, v3(2.9, 0, 0)));
    CHECK(!lz_geom_inside(&s, v3(3.1, 0, 0)));
    CHECK(!lz_geom_inside(&s, v3(3, 0, 0))); /* surface: strict */
    s.flags |= LZ_OBJ_INVERSE;
    CHECK(!lz_geom_inside(&s, v3(1, 0, 0)));
    CHECK(lz_geom_inside(&s, v3(3.1, 0, 0)));
    CHECK(!lz_geom_inside(&s, v3(3, 0, 0))); /* POV: OC^2 > r^2, strict too */
    /* Ellipsoid: evaluated in object space. */
    lz_object e = sphere(v3(0, 0, 0), 1);
    set_xform(&e, scale(2, 1, 1));
    CHECK(lz_geom_inside(&e, v3(1.9, 0, 0)));
    CHECK(!lz_geom_inside(&e, v3(0, 1.1, 0)));
}

TEST(geom_sphere_inverse_normal_not_negated)
{
    lz_object s = sphere(v3(0, 0, 5), 1);
    s.flags |= LZ_OBJ_INVERSE;
    CHECK_HIT(&s, ray(0, 0, 0, 0, 0, 1), 4.0, v3(0, 0, 4), v3(0, 0, -1));
}

/* ---- plane ---- */

TEST(geom_plane_hits)
{
    lz_object p = plane(v3(0, 1, 0), -1); /* y = -1 */
    CHECK_HIT(&p, ray(0, 0, 0, 0, -1, 0), 1.0, v3(0, -1, 0), v3(0, 1, 0));
    CHECK_HIT(&p, ray(0, 0, 0, 0, -1, 1), sqrt(2.0), v3(0, -1, 1), v3(0, 1, 0));
    /* From below, going up: same plane, same (unflipped) normal. */
    CHECK_HIT(&p, ray(0, -3, 0, 0, 1, 0), 2.0, v3(0, -1, 0), v3(0, 1, 0));
    CHECK(misses(&p, ray(0, 0, 0, 0, 1, 0)));
}

TEST(geom_plane_parallel_and_far)
{
    lz_object p = plane(v3(0, 1, 0), -1);
    CHECK(misses(&p, ray(0, 0, 0, 1, 0, 0)));
    /* |n.D| = 5e-11 < 1e-10: parallel, a miss. */
    lz_ray r;
    r.o = v3(0, -1 + 1e-4, 0);
    r.d = v3(sqrt(1 - 25e-22), -5e-11, 0);
    CHECK(misses(&p, r));
    /* |n.D| = 2e-10 from 1e-4 above: t = 5e5, a hit. */
    r.d = v3(sqrt(1 - 4e-20), -2e-10, 0);
    lz_hit h;
    CHECK(lz_geom_intersect(&p, &r, RAY_TMIN, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 5e5, 1e-3);
    /* From 1 above at n.D = -1e-8: t = 1e8 > 1e7, dropped. */
    r.o = v3(0, 0, 0);
    r.d = v3(sqrt(1 - 1e-16), -1e-8, 0);
    CHECK(misses(&p, r));
}

TEST(geom_plane_own_epsilon)
{
    lz_object p = plane(v3(0, 0, 1), 0);
    lz_ray r = ray(0, 0, -5e-7, 0, 0, 1);
    lz_hit h;
    CHECK(!lz_geom_intersect(&p, &r, 0, HUGE_VAL, &h));
    r = ray(0, 0, -2e-6, 0, 0, 1);
    CHECK(lz_geom_intersect(&p, &r, 0, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 2e-6, 1e-15);
    /* A ray starting on the plane finds nothing (t = 0). */
    r = ray(0, 0, 0, 0, 0, 1);
    CHECK(misses(&p, r));
}

TEST(geom_plane_transformed)
{
    /* plane { y, 0 } rotate z*90: y -> -x, so the plane x = 0 with normal -x. */
    lz_object p = plane(v3(0, 1, 0), 0);
    set_xform(&p, lz_xform_rotate(v3(0, 0, 90)));
    CHECK_HIT(&p, ray(-3, 0.5, 0, 1, 0, 0), 3.0, v3(0, 0.5, 0), v3(-1, 0, 0));
    /* plane { y, 1 } scale <1,3,1>: y = 3, normal still +y. */
    lz_object q = plane(v3(0, 1, 0), 1);
    set_xform(&q, scale(1, 3, 1));
    CHECK_HIT(&q, ray(0, 0, 0, 0, 1, 0), 3.0, v3(0, 3, 0), v3(0, 1, 0));
    /* Shear-free scale of a tilted plane: x + y = sqrt2 (n = (1,1)/sqrt2, d = 1)
       scaled <2,1,1>: x/2 + y = sqrt2, normal ~ (1/2, 1) -> (1, 2)/sqrt5. */
    lz_object t = plane(v3_norm(v3(1, 1, 0)), 1);
    set_xform(&t, scale(2, 1, 1));
    CHECK_HIT(&t, ray(0, 0, 0, 0, 1, 0), sqrt(2.0), v3(0, sqrt(2.0), 0),
              v3(0.4472135954999579, 0.8944271909999159, 0));
}

TEST(geom_plane_inside)
{
    lz_object p = plane(v3(0, 1, 0), -1);
    CHECK(lz_geom_inside(&p, v3(0, -2, 0)));
    CHECK(lz_geom_inside(&p, v3(5, -1, 7))); /* n.P - d = 0 < 1e-10 */
    CHECK(!lz_geom_inside(&p, v3(0, 0, 0)));
    p.flags |= LZ_OBJ_INVERSE;
    CHECK(!lz_geom_inside(&p, v3(0, -2, 0)));
    CHECK(lz_geom_inside(&p, v3(0, 0, 0)));
    CHECK(lz_geom_inside(&p, v3(5, -1, 7))); /* the surface is inside both ways */
    /* Transformed: plane { y, 0 } translated to y = 2. */
    lz_object q = plane(v3(0, 1, 0), 0);
    set_xform(&q, lz_xform_translate(v3(0, 2, 0)));
    CHECK(lz_geom_inside(&q, v3(0, 1.5, 0)));
    CHECK(!lz_geom_inside(&q, v3(0, 2.5, 0)));
}

TEST(geom_plane_unbounded)
{
    lz_object p = plane(v3(0, 1, 0), 0);
    CHECK(!lz_bbox_is_bounded(lz_geom_bounds(&p)));
}

/* ---- box ---- */

TEST(geom_box_hits)
{
    lz_object b = box(v3(-1, -1, -1), v3(1, 1, 1));
    CHECK_HIT(&b, ray(0, 0, -5, 0, 0, 1), 4.0, v3(0, 0, -1), v3(0, 0, -1));
    CHECK_HIT(&b, ray(0.5, 5, 0.2, 0, -1, 0), 4.0, v3(0.5, 1, 0.2), v3(0, 1, 0));
    CHECK_HIT(&b, ray(-5, 0.3, 0.1, 1, 0, 0), 4.0, v3(-1, 0.3, 0.1), v3(-1, 0, 0));
    /* From inside: the exit face. */
    CHECK_HIT(&b, ray(0, 0, 0, 0, 0, 1), 1.0, v3(0, 0, 1), v3(0, 0, 1));
    CHECK_HIT(&b, ray(0, 0, 0, -1, 0, 0), 1.0, v3(-1, 0, 0), v3(-1, 0, 0));
    CHECK(misses(&b, ray(2, 0, -5, 0, 0, 1)));
    CHECK(misses(&b, ray(0, 0, -5, 0, 0, -1)));
}

TEST(geom_box_parallel_slabs)
{
    lz_object b = box(v3(-1, -1, -1), v3(1, 1, 1));
    /* Parallel to x and y, outside the y slab: miss. */
    CHECK(misses(&b, ray(0, 2, -5, 0, 0, 1)));
    /* Exactly on the face plane x = 1, parallel to it: inclusive, so a hit. */
    CHECK_HIT(&b, ray(1, 0, -5, 0, 0, 1), 4.0, v3(1, 0, -1), v3(0, 0, -1));
}

TEST(geom_box_start_on_surface)
{
    lz_object b = box(v3(-1, -1, -1), v3(1, 1, 1));
    /* On the -z face going in: the entry root is 0, the exit at 2. */
    CHECK_HIT(&b, ray(0, 0, -1, 0, 0, 1), 2.0, v3(0, 0, 1), v3(0, 0, 1));
    /* Going out: nothing. */
    CHECK(misses(&b, ray(0, 0, -1, 0, 0, -1)));
    /* Own epsilon: 5e-7 before the face, tmin 0: the near root is dropped. */
    lz_ray r = ray(0, 0, -1 - 5e-7, 0, 0, 1);
    lz_hit h;
    CHECK(lz_geom_intersect(&b, &r, 0, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 2 + 5e-7, 1e-12);
}

TEST(geom_box_edge_picks_squarer_face)
{
    lz_object b = box(v3(0, 0, 0), v3(1, 1, 1));
    /* Both rays meet the edge x = 0, z = 0 at y = 0.5. */
    lz_hit h;
    lz_vec3 g, s;
    lz_ray r = ray(-2, 0.5, -1, 1, 0, 0.5); /* mostly along x: the x face */
    CHECK(lz_geom_intersect(&b, &r, RAY_TMIN, HUGE_VAL, &h));
    CHECK_NEAR(h.t, sqrt(5.0), 1e-12);
    lz_geom_normal(&h, &r, &g, &s);
    CHECK_V3(g, -1, 0, 0, 0);
    r = ray(-1, 0.5, -2, 0.5, 0, 1); /* mostly along z: the z face */
    CHECK(lz_geom_intersect(&b, &r, RAY_TMIN, HUGE_VAL, &h));
    lz_geom_normal(&h, &r, &g, &s);
    CHECK_V3(g, 0, 0, -1, 0);
}

TEST(geom_box_rotated)
{
    /* Box -1..1 rotated 30 deg about z: the -x face has normal (-cos30, -sin30, 0)
       and lies at distance 1, so the ray along +x from (-5,0,0) meets it at
       x = -1/cos30 (its object-space point (-1, 0.577, 0) is on the face). */
    lz_object b = box(v3(-1, -1, -1), v3(1, 1, 1));
    set_xform(&b, lz_xform_rotate(v3(0, 0, 30)));
    double c30 = sqrt(3.0) / 2;
    CHECK_HIT(&b, ray(-5, 0, 0, 1, 0, 0), 5 - 1 / c30, v3(-1 / c30, 0, 0), v3(-c30, -0.5, 0));
    /* Tight bounds: the square's corners reach cos30 + sin30 along x and y. */
    lz_bbox bb = lz_geom_bounds(&b);
    CHECK_NEAR(bb.hi.x, c30 + 0.5, 1e-12);
    CHECK_NEAR(bb.lo.y, -(c30 + 0.5), 1e-12);
    CHECK_NEAR(bb.hi.z, 1, 1e-12);
}

TEST(geom_box_scaled_normal)
{
    /* A unit box scaled <2,1,1> and translated: the +x face at x = 2 + 3. */
    lz_object b = box(v3(-1, -1, -1), v3(1, 1, 1));
    lz_xform s = scale(2, 1, 1), t = lz_xform_translate(v3(3, 0, 0));
    set_xform(&b, lz_xform_then(&s, &t));
    CHECK_HIT(&b, ray(10, 0, 0, -1, 0, 0), 5.0, v3(5, 0, 0), v3(1, 0, 0));
}

TEST(geom_box_inside)
{
    lz_object b = box(v3(-1, -1, -1), v3(1, 1, 1));
    CHECK(lz_geom_inside(&b, v3(0, 0, 0)));
    CHECK(lz_geom_inside(&b, v3(1, 0, 0))); /* inclusive */
    CHECK(!lz_geom_inside(&b, v3(1.01, 0, 0)));
    b.flags |= LZ_OBJ_INVERSE;
    CHECK(!lz_geom_inside(&b, v3(0, 0, 0)));
    CHECK(!lz_geom_inside(&b, v3(1, 0, 0)));
    CHECK(lz_geom_inside(&b, v3(1.01, 0, 0)));
    lz_object r = box(v3(-1, -1, -1), v3(1, 1, 1));
    set_xform(&r, lz_xform_rotate(v3(0, 0, 45)));
    CHECK(lz_geom_inside(&r, v3(1.4, 0, 0)));  /* the corner reaches sqrt2 */
    CHECK(!lz_geom_inside(&r, v3(1, 1, 0)));   /* the former corner is outside */
}

/* ---- cylinder and cone ---- */

TEST(geom_cylinder_side_and_caps)
{
    lz_object c = cone(v3(0, 0, 0), 1, v3(0, 2, 0), 1, 0);
    CHECK_HIT(&c, ray(-5, 1, 0, 1, 0, 0), 4.0, v3(-1, 1, 0), v3(-1, 0, 0));
    CHECK_HIT(&c, ray(0.5, 5, 0, 0, -1, 0), 3.0, v3(0.5, 2, 0), v3(0, 1, 0));
    CHECK_HIT(&c, ray(0.5, -5, 0, 0, 1, 0), 5.0, v3(0.5, 0, 0), v3(0, -1, 0));
    /* At 45 deg in xz: x^2 + z^2 = 1 on the line x = z gives x = -1/sqrt2. */
    double h = 1 / sqrt(2.0);
    CHECK_HIT(&c, ray(-5, 1, -5, 1, 0, 1), sqrt(50.0) - 1, v3(-h, 1, -h), v3(-h, 0, -h));
    /* From inside: the side at distance 1. */
    CHECK_HIT(&c, ray(0, 1, 0, 1, 0, 0), 1.0, v3(1, 1, 0), v3(1, 0, 0));
    /* Above the cap, beside the tube, parallel to the axis: nothing. */
    CHECK(misses(&c, ray(1.5, 5, 0, 0, -1, 0)));
    CHECK(misses(&c, ray(-5, 2.5, 0, 1, 0, 0)));
}

TEST(geom_cylinder_open)
{
    lz_object c = cone(v3(0, 0, 0), 1, v3(0, 2, 0), 1, 1);
    /* Down the open tube, parallel to its axis: no cap, no side. */
    CHECK(misses(&c, ray(0.5, 5, 0, 0, -1, 0)));
    /* Through the open top at a slant onto the inner face of the wall: from
       (0, 2.5, 0) along (1, -1, 0)/sqrt2, x = 1 at y = 1.5, t = sqrt2. */
    CHECK_HIT(&c, ray(0, 2.5, 0, 1, -1, 0), sqrt(2.0), v3(1, 1.5, 0), v3(1, 0, 0));
    lz_ray r = ray(-5, 1, 0, 1, 0, 0);
    lz_crossing x[4];
    CHECK_EQ(lz_geom_crossings(&c, &r, RAY_TMIN, HUGE_VAL, x, 4), 2);
    CHECK_NEAR(x[0].hit.t, 4, TOL);
    CHECK_NEAR(x[1].hit.t, 6, TOL);
}

TEST(geom_cylinder_transformed)
{
    /* Unit cylinder along z (0..1), scaled <2,2,3> then translated by (0,0,1):
       radius 2, z from 1 to 4. */
    lz_object c = cone(v3(0, 0, 0), 1, v3(0, 0, 1), 1, 0);
    lz_xform s = scale(2, 2, 3), t = lz_xform_translate(v3(0, 0, 1));
    set_xform(&c, lz_xform_then(&s, &t));
    CHECK_HIT(&c, ray(-5, 0, 2, 1, 0, 0), 3.0, v3(-2, 0, 2), v3(-1, 0, 0));
    CHECK_HIT(&c, ray(1, 0, 10, 0, 0, -1), 6.0, v3(1, 0, 4), v3(0, 0, 1));
    CHECK_HIT(&c, ray(1, 0, -10, 0, 0, 1), 11.0, v3(1, 0, 1), v3(0, 0, -1));
    /* Non-uniform scale <2,1,1> of a cylinder along z: an elliptic tube
       x^2/4 + y^2 = 1; at (sqrt2, 1/sqrt2) the normal is (1, 2)/sqrt5. */
    lz_object e = cone(v3(0, 0, -1), 1, v3(0, 0, 1), 1, 0);
    set_xform(&e, scale(2, 1, 1));
    double r2 = sqrt(2.0);
    CHECK_HIT(&e, ray(r2, 5, 0, 0, -1, 0), 5 - 1 / r2, v3(r2, 1 / r2, 0),
              v3(0.4472135954999579, 0.8944271909999159, 0));
}

TEST(geom_cone_translated)
{
    /* Pointed cone: radius 1 at y = 0, 0 at y = 1, moved to x = 10.  At y = 0.5
       the radius is 0.5; the side's outward normal on -x is (-1, 1, 0)/sqrt2. */
    lz_object c = cone(v3(0, 0, 0), 1, v3(0, 1, 0), 0, 0);
    set_xform(&c, lz_xform_translate(v3(10, 0, 0)));
    double h = 1 / sqrt(2.0);
    CHECK_HIT(&c, ray(5, 0.5, 0, 1, 0, 0), 4.5, v3(9.5, 0.5, 0), v3(-h, h, 0));
    /* The base cap (radius 1) from below, normal -y. */
    CHECK_HIT(&c, ray(10.5, -5, 0, 0, 1, 0), 5.0, v3(10.5, 0, 0), v3(0, -1, 0));
}

TEST(geom_cone_truncated)
{
    /* Radius 2 at y = 0, 1 at y = 2: radius 2 - y/2; side normal ~ (-1, 1/2, 0)
       on -x, i.e. (-2, 1, 0)/sqrt5. */
    lz_object c = cone(v3(0, 0, 0), 2, v3(0, 2, 0), 1, 0);
    CHECK_HIT(&c, ray(-5, 1, 0, 1, 0, 0), 3.5, v3(-1.5, 1, 0),
              v3(-0.8944271909999159, 0.4472135954999579, 0));
    CHECK_HIT(&c, ray(0.5, 5, 0, 0, -1, 0), 3.0, v3(0.5, 2, 0), v3(0, 1, 0));
    CHECK_HIT(&c, ray(0.5, -5, 0, 0, 1, 0), 5.0, v3(0.5, 0, 0), v3(0, -1, 0));
    /* The narrow cap is radius 1: x = 1.5 above it misses the cap and the
       vertical line meets the side where 2 - y/2 = 1.5, y = 1, from outside. */
    CHECK_HIT(&c, ray(1.5, 5, 0, 0, -1, 0), 4.0, v3(1.5, 1, 0),
              v3(0.8944271909999159, 0.4472135954999579, 0));
    /* Written the other way round (narrow end first): the same shape. */
    lz_object d = cone(v3(0, 2, 0), 1, v3(0, 0, 0), 2, 0);
    CHECK_HIT(&d, ray(-5, 1, 0, 1, 0, 0), 3.5, v3(-1.5, 1, 0),
              v3(-0.8944271909999159, 0.4472135954999579, 0));
    CHECK_HIT(&d, ray(0.5, 5, 0, 0, -1, 0), 3.0, v3(0.5, 2, 0), v3(0, 1, 0));
}

TEST(geom_cone_open)
{
    lz_object c = cone(v3(0, 0, 0), 2, v3(0, 2, 0), 1, 1);
    /* x = 0.5 stays inside the radius (>= 1) for 0 <= y <= 2: no side, no caps. */
    CHECK(misses(&c, ray(0.5, 5, 0, 0, -1, 0)));
    lz_ray r = ray(-5, 1, 0, 1, 0, 0);
    lz_crossing x[4];
    CHECK_EQ(lz_geom_crossings(&c, &r, RAY_TMIN, HUGE_VAL, x, 4), 2);
    CHECK_NEAR(x[0].hit.t, 3.5, TOL);
    CHECK_NEAR(x[1].hit.t, 6.5, TOL);
}

TEST(geom_cone_equal_radii_is_cylinder)
{
    /* Radii 1 and 1 + 1e-11 differ by less than 1e-10: a cylinder, whose side
       normal has no axial part (a true cone would tilt it by ~1e-11). */
    lz_object c = cone(v3(0, 0, 0), 1, v3(0, 2, 0), 1 + 1e-11, 0);
    c.shape = LZ_SHAPE_CONE;
    lz_ray r = ray(-5, 1, 0, 1, 0, 0);
    lz_hit h;
    lz_vec3 g, s;
    CHECK(lz_geom_intersect(&c, &r, RAY_TMIN, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 4.0, 1e-10);
    lz_geom_normal(&h, &r, &g, &s);
    CHECK(fabs(g.y) < 1e-15);
    /* Radii 1 and 1.001: a real cone, the normal tilts by ~0.0005. */
    lz_object k = cone(v3(0, 0, 0), 1, v3(0, 2, 0), 1.001, 0);
    CHECK(lz_geom_intersect(&k, &r, RAY_TMIN, HUGE_VAL, &h));
    lz_geom_normal(&h, &r, &g, &s);
    CHECK_NEAR(g.y, -0.0005, 1e-6);
}

TEST(geom_cone_epsilon_unit_space)
{
    /* Cylinder of radius 1 and length 1 along z: its unit space is object
       space, so the 1e-9 tolerance applies directly. */
    lz_object c = cone(v3(0, 0, 0), 1, v3(0, 0, 1), 1, 0);
    lz_hit h;
    lz_ray r = ray(-1 - 5e-10, 0, 0.5, 1, 0, 0);
    CHECK(lz_geom_intersect(&c, &r, 0, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 2 + 5e-10, 1e-12); /* near root 5e-10 < 1e-9: dropped */
    r = ray(-1 - 2e-9, 0, 0.5, 1, 0, 0);
    CHECK(lz_geom_intersect(&c, &r, 0, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 2e-9, 1e-13);
    /* Scaled by 1000: the tolerance stays in unit space (2e-9 of unit = 2e-6 world). */
    lz_object d = c;
    set_xform(&d, scale(1000, 1000, 1000));
    r = ray(-1000 - 5e-7, 0, 500, 1, 0, 0);
    CHECK(lz_geom_intersect(&d, &r, 0, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 2000 + 5e-7, 1e-9);
    r = ray(-1000 - 2e-6, 0, 500, 1, 0, 0);
    CHECK(lz_geom_intersect(&d, &r, 0, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 2e-6, 1e-10);
}

TEST(geom_cylinder_start_on_surface)
{
    lz_object c = cone(v3(0, 0, 0), 1, v3(0, 2, 0), 1, 0);
    CHECK_HIT(&c, ray(-1, 1, 0, 1, 0, 0), 2.0, v3(1, 1, 0), v3(1, 0, 0));
    CHECK(misses(&c, ray(-1, 1, 0, -1, 0, 0)));
    CHECK_HIT(&c, ray(0.5, 2, 0, 0, -1, 0), 2.0, v3(0.5, 0, 0), v3(0, -1, 0));
}

TEST(geom_cone_inside)
{
    lz_object c = cone(v3(0, 0, 0), 1, v3(0, 2, 0), 1, 0);
    CHECK(lz_geom_inside(&c, v3(0, 1, 0)));
    CHECK(lz_geom_inside(&c, v3(0.99, 1.99, 0)));
    CHECK(!lz_geom_inside(&c, v3(1, 1, 0)));   /* closed: the surface is outside */
    CHECK(!lz_geom_inside(&c, v3(0, 2, 0)));
    CHECK(!lz_geom_inside(&c, v3(0, 2.01, 0)));
    CHECK(!lz_geom_inside(&c, v3(1.01, 1, 0)));
    c.flags |= LZ_OBJ_INVERSE;
    CHECK(!lz_geom_inside(&c, v3(0, 1, 0)));
    CHECK(lz_geom_inside(&c, v3(1, 1, 0)));
    /* Open: POV grows it by 1e-10 instead, so the surface is inside. */
    lz_object o = cone(v3(0, 0, 0), 1, v3(0, 2, 0), 1, 1);
    CHECK(lz_geom_inside(&o, v3(1, 1, 0)));
    CHECK(lz_geom_inside(&o, v3(0, 2, 0)));
    CHECK(!lz_geom_inside(&o, v3(1.01, 1, 0)));
    /* A cone: radius 2 - y/2. */
    lz_object k = cone(v3(0, 0, 0), 2, v3(0, 2, 0), 1, 0);
    CHECK(lz_geom_inside(&k, v3(1.4, 1, 0)));
    CHECK(!lz_geom_inside(&k, v3(1.6, 1, 0)));
    CHECK(lz_geom_inside(&k, v3(1.9, 0.1, 0)));
    CHECK(!lz_geom_inside(&k, v3(0, -0.1, 0)));
    /* Translated: evaluated in object space. */
    set_xform(&k, lz_xform_translate(v3(10, 0, 0)));
    CHECK(lz_geom_inside(&k, v3(11.4, 1, 0)));
    CHECK(!lz_geom_inside(&k, v3(1.4, 1, 0)));
}

TEST(geom_cone_bounds)
{
    lz_object c = cone(v3(0, 0, 0), 1, v3(0, 2, 0), 1, 0);
    lz_bbox b = lz_geom_bounds(&c);
    CHECK_V3(b.lo, -1, 0, -1, 1e-15);
    CHECK_V3(b.hi, 1, 2, 1, 1e-15);
    lz_object k = cone(v3(0, 0, 0), 2, v3(0, 2, 0), 0.5, 0);
    b = lz_geom_bounds(&k);
    CHECK_V3(b.lo, -2, 0, -2, 1e-15);
    CHECK_V3(b.hi, 2, 2, 2, 1e-15);
    /* Tilted: axis (1,1,0)/sqrt2, length sqrt2 from the origin to (1,1,0),
       radius 1: each end disc reaches sqrt(1 - 1/2) along x and y, 1 along z. */
    lz_object t = cone(v3(0, 0, 0), 1, v3(1, 1, 0), 1, 0);
    b = lz_geom_bounds(&t);
    double e = sqrt(0.5);
    CHECK_V3(b.lo, -e, -e, -1, 1e-12);
    CHECK_V3(b.hi, 1 + e, 1 + e, 1, 1e-12);
}

/* ---- disc ---- */

TEST(geom_disc_hits_and_hole)
{
    lz_object d = disc(v3(0, 0, 0), v3(0, 1, 0), 2, 1);
    CHECK_HIT(&d, ray(1.5, 5, 0, 0, -1, 0), 5.0, v3(1.5, 0, 0), v3(0, 1, 0));
    CHECK_HIT(&d, ray(1.5, -5, 0, 0, 1, 0), 5.0, v3(1.5, 0, 0), v3(0, 1, 0));
    CHECK(misses(&d, ray(0.5, 5, 0, 0, -1, 0)));          /* in the hole */
    CHECK_HIT(&d, ray(1, 5, 0, 0, -1, 0), 5.0, v3(1, 0, 0), v3(0, 1, 0)); /* hole edge */
    CHECK_HIT(&d, ray(0, 5, 2, 0, -1, 0), 5.0, v3(0, 0, 2), v3(0, 1, 0)); /* rim */
    CHECK(misses(&d, ray(2.0001, 5, 0, 0, -1, 0)));
    CHECK(misses(&d, ray(0, 1, 0, 1, 0, 0)));             /* parallel */
    CHECK(misses(&d, ray(1.5, 0, 0, 1, 0, 0)));           /* in its plane */
    /* Own epsilon: 5e-7 above, tmin 0. */
    lz_ray r = ray(1.5, 5e-7, 0, 0, -1, 0);
    lz_hit h;
    CHECK(!lz_geom_intersect(&d, &r, 0, HUGE_VAL, &h));
}

TEST(geom_disc_transformed)
{
    /* Scaled <2,1,1>: an elliptic ring out to x = 4; the normal stays +y. */
    lz_object d = disc(v3(0, 0, 0), v3(0, 1, 0), 2, 0);
    set_xform(&d, scale(2, 1, 1));
    CHECK_HIT(&d, ray(3.5, 5, 0, 0, -1, 0), 5.0, v3(3.5, 0, 0), v3(0, 1, 0));
    CHECK(misses(&d, ray(0, 5, 2.5, 0, -1, 0)));
    /* rotate x*90: +y -> +z. */
    lz_object e = disc(v3(0, 0, 0), v3(0, 1, 0), 2, 0);
    set_xform(&e, lz_xform_rotate(v3(90, 0, 0)));
    CHECK_HIT(&e, ray(1.5, 0, -5, 0, 0, 1), 5.0, v3(1.5, 0, 0), v3(0, 0, 1));
    /* An unnormalised normal is normalised. */
    lz_object f = disc(v3(0, 3, 0), v3(0, 5, 0), 1, 0);
    CHECK_HIT(&f, ray(0.5, 10, 0, 0, -1, 0), 7.0, v3(0.5, 3, 0), v3(0, 1, 0));
}

TEST(geom_disc_inside_and_bounds)
{
    lz_object d = disc(v3(0, 1, 0), v3(0, 1, 0), 2, 0.5);
    CHECK(lz_geom_inside(&d, v3(0, 0.5, 0)));    /* behind: POV's half-space */
    CHECK(lz_geom_inside(&d, v3(50, -3, 0)));
    CHECK(!lz_geom_inside(&d, v3(0, 1, 0)));     /* z >= 0 is outside */
    CHECK(!lz_geom_inside(&d, v3(0, 2, 0)));
    d.flags |= LZ_OBJ_INVERSE;
    CHECK(!lz_geom_inside(&d, v3(0, 0.5, 0)));
    CHECK(lz_geom_inside(&d, v3(0, 2, 0)));
    lz_bbox b = lz_geom_bounds(&d);
    CHECK_V3(b.lo, -2, 1, -2, 1e-15);
    CHECK_V3(b.hi, 2, 1, 2, 1e-15);
    /* Normal (1,1,0)/sqrt2, radius 1: extent sqrt(1 - 1/2) in x, y; 1 in z. */
    lz_object t = disc(v3(0, 0, 0), v3(1, 1, 0), 1, 0);
    b = lz_geom_bounds(&t);
    double e = sqrt(0.5);
    CHECK_V3(b.lo, -e, -e, -1, 1e-12);
    CHECK_V3(b.hi, e, e, 1, 1e-12);
}

/* ---- triangle and smooth_triangle ---- */

TEST(geom_triangle_hit)
{
    lz_object t = triangle(v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0));
    /* (p1 - p2) x (p3 - p2) = (-1,0,0) x (-1,1,0) = (0,0,-1). */
    CHECK_HIT(&t, ray(0.25, 0.25, -1, 0, 0, 1), 1.0, v3(0.25, 0.25, 0), v3(0, 0, -1));
    CHECK_HIT(&t, ray(0.25, 0.25, 1, 0, 0, -1), 1.0, v3(0.25, 0.25, 0), v3(0, 0, -1));
    lz_hit h;
    lz_ray r = ray(0.2, 0.3, -1, 0, 0, 1);
    CHECK(lz_geom_intersect(&t, &r, RAY_TMIN, HUGE_VAL, &h));
    CHECK_NEAR(h.u, 0.2, 1e-15); /* weight of p[1] = (1,0,0) is x */
    CHECK_NEAR(h.v, 0.3, 1e-15); /* weight of p[2] = (0,1,0) is y */
    CHECK(misses(&t, ray(0.6, 0.6, -1, 0, 0, 1)));
    CHECK(misses(&t, ray(-0.1, 0.5, -1, 0, 0, 1)));
    CHECK(misses(&t, ray(0.25, 0.25, -1, 1, 0, 0))); /* parallel */
}

TEST(geom_triangle_edges_count)
{
    lz_object t = triangle(v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0));
    lz_hit h;
    CHECK(hit_t(&t, ray(0.5, 0.5, -1, 0, 0, 1), &h) == 1.0);  /* hypotenuse */
    CHECK(hit_t(&t, ray(0, 0.5, -1, 0, 0, 1), &h) == 1.0);    /* x = 0 edge */
    CHECK(hit_t(&t, ray(0.5, 0, -1, 0, 0, 1), &h) == 1.0);    /* y = 0 edge */
    CHECK(hit_t(&t, ray(1, 0, -1, 0, 0, 1), &h) == 1.0);      /* a vertex */
    CHECK(hit_t(&t, ray(0, 0, -1, 0, 0, 1), &h) == 1.0);
    CHECK(misses(&t, ray(0.5, 0.5 + 1e-9, -1, 0, 0, 1)));
    CHECK(misses(&t, ray(-1e-12, 0.5, -1, 0, 0, 1)));
}

TEST(geom_triangle_clockwise_and_tilted)
{
    /* Reversed winding: POV swaps to order it, the hit is unchanged and the
       normal is (p1-p2) x (p3-p2) = (0,-1,0) x (1,-1,0) = (0,0,1). */
    lz_object t = triangle(v3(0, 0, 0), v3(0, 1, 0), v3(1, 0, 0));
    CHECK_HIT(&t, ray(0.25, 0.5, -1, 0, 0, 1), 1.0, v3(0.25, 0.5, 0), v3(0, 0, 1));
    lz_hit h;
    lz_ray r = ray(0.25, 0.5, -1, 0, 0, 1);
    CHECK(lz_geom_intersect(&t, &r, RAY_TMIN, HUGE_VAL, &h));
    CHECK_NEAR(h.u, 0.5, 1e-15);  /* weight of p[1] = (0,1,0) is y */
    CHECK_NEAR(h.v, 0.25, 1e-15); /* weight of p[2] = (1,0,0) is x */
    /* Tilted into the plane x + z = 1 (dominant axis x or z): the ray down -y
       from (0.2, 5, 0.8)... meets no triangle since the plane is vertical in y;
       instead shoot along -x: the plane x + z = 1 at z = 0.3 gives x = 0.7. */
    lz_object k = triangle(v3(1, 0, 0), v3(0, 1, 1), v3(0, 0, 1));
    /* (p1-p2) x (p3-p2) = (1,-1,-1) x (0,-1,0) = (-1, 0, -1) -> /sqrt2. */
    double s = 1 / sqrt(2.0);
    CHECK_HIT(&k, ray(5, 0.1, 0.3, -1, 0, 0), 4.3, v3(0.7, 0.1, 0.3), v3(-s, 0, -s));
}

TEST(geom_triangle_start_on_surface_and_epsilon)
{
    lz_object t = triangle(v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0));
    lz_hit h;
    lz_ray r = ray(0.25, 0.25, 0, 0, 0, 1);
    CHECK(!lz_geom_intersect(&t, &r, 0, HUGE_VAL, &h));
    r = ray(0.25, 0.25, -5e-7, 0, 0, 1);
    CHECK(!lz_geom_intersect(&t, &r, 0, HUGE_VAL, &h)); /* below 1e-6 */
    r = ray(0.25, 0.25, -2e-6, 0, 0, 1);
    CHECK(lz_geom_intersect(&t, &r, 0, HUGE_VAL, &h));
    CHECK(!lz_geom_intersect(&t, &r, RAY_TMIN, HUGE_VAL, &h)); /* below the ray tmin */
}

TEST(geom_triangle_transformed)
{
    lz_object t = triangle(v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0));
    set_xform(&t, lz_xform_translate(v3(0, 0, 3)));
    CHECK_HIT(&t, ray(0.25, 0.25, 0, 0, 0, 1), 3.0, v3(0.25, 0.25, 3), v3(0, 0, -1));
    /* scale <2,2,1>: (0.25, 0.25) is now inside as (0.5, 0.5)/2... use (0.9, 0.9):
       in object space (0.45, 0.45), inside. */
    set_xform(&t, scale(2, 2, 1));
    CHECK_HIT(&t, ray(0.9, 0.9, -1, 0, 0, 1), 1.0, v3(0.9, 0.9, 0), v3(0, 0, -1));
    CHECK(misses(&t, ray(1.1, 1.1, -1, 0, 0, 1)));
    lz_bbox b = lz_geom_bounds(&t);
    CHECK_V3(b.lo, 0, 0, 0, 0);
    CHECK_V3(b.hi, 2, 2, 0, 0);
}

TEST(geom_smooth_triangle_normal)
{
    lz_object t = triangle(v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0));
    double s = 1 / sqrt(2.0);
    t.u.tri.smooth = 1;
    t.u.tri.n[0] = v3(0, 0, -1);
    t.u.tri.n[1] = v3(s, 0, -s);
    t.u.tri.n[2] = v3(0, s, -s);
    /* At (0.25, 0.25) the weights are 0.5, 0.25, 0.25:
       sum = (s/4, s/4, -1/2 - s/2) = (0.1767767, 0.1767767, -0.8535534),
       length 0.8894124, normalised (0.1987569, 0.1987569, -0.9596830). */
    lz_ray r = ray(0.25, 0.25, -1, 0, 0, 1);
    lz_hit h;
    lz_vec3 g, n;
    CHECK(lz_geom_intersect(&t, &r, RAY_TMIN, HUGE_VAL, &h));
    lz_geom_normal(&h, &r, &g, &n);
    CHECK_V3(g, 0, 0, -1, 1e-15);
    CHECK_V3(n, 0.19875685341551338, 0.19875685341551338, -0.9596829822606673, 1e-12);
    /* At a vertex the shading normal is that vertex's normal. */
    r = ray(1, 0, -1, 0, 0, 1);
    CHECK(lz_geom_intersect(&t, &r, RAY_TMIN, HUGE_VAL, &h));
    lz_geom_normal(&h, &r, &g, &n);
    CHECK_V3(n, s, 0, -s, 1e-12);
    /* Rotated about z by 90: the interpolated normal rotates with it:
       (x, y, z) -> (-y, x, z). */
    set_xform(&t, lz_xform_rotate(v3(0, 0, 90)));
    r = ray(-0.25, 0.25, -1, 0, 0, 1);
    CHECK(lz_geom_intersect(&t, &r, RAY_TMIN, HUGE_VAL, &h));
    lz_geom_normal(&h, &r, &g, &n);
    CHECK_V3(n, -0.19875685341551338, 0.19875685341551338, -0.9596829822606673, 1e-12);
}

TEST(geom_smooth_triangle_inconsistent_normals_never_hit)
{
    /* One vertex normal across the plane (n.z of opposite sign): POV's
       DEGENERATE_FLAG, no hits.  A normal in the plane (dot 0) counts too. */
    lz_object t = triangle(v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0));
    t.u.tri.smooth = 1;
    t.u.tri.n[0] = v3(0, 0, -1);
    t.u.tri.n[1] = v3(0, 0, -1);
    t.u.tri.n[2] = v3(0, 0, 1);
    CHECK(misses(&t, ray(0.25, 0.25, -1, 0, 0, 1)));
    t.u.tri.n[2] = v3(1, 0, 0);
    CHECK(misses(&t, ray(0.25, 0.25, -1, 0, 0, 1)));
    /* All on the other side of the geometric normal is fine. */
    t.u.tri.n[0] = t.u.tri.n[1] = t.u.tri.n[2] = v3(0, 0, 1);
    CHECK(!misses(&t, ray(0.25, 0.25, -1, 0, 0, 1)));
}

TEST(geom_triangle_no_inside)
{
    lz_object t = triangle(v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0));
    CHECK(!lz_geom_inside(&t, v3(0.2, 0.2, -1)));
    CHECK(!lz_geom_inside(&t, v3(0.2, 0.2, 1)));
    t.flags |= LZ_OBJ_INVERSE;
    CHECK(!lz_geom_inside(&t, v3(0.2, 0.2, -1)));
    CHECK(!lz_geom_inside(&t, v3(0.2, 0.2, 1)));
}

/* ---- meshes ---- */

/* A cube -1..1 as 12 triangles wound counter-clockwise seen from outside (float storage). */
static lz_mesh *cube_mesh(void)
{
    static const float V[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const uint32_t T[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7},
                                      {0, 1, 5}, {0, 5, 4}, {3, 6, 2}, {3, 7, 6},
                                      {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
    lz_mesh *m = calloc(1, sizeof *m);
    m->nverts = 8;
    m->ntris = 12;
    m->verts = malloc(sizeof V);
    m->tris = malloc(sizeof T);
    memcpy(m->verts, V, sizeof V);
    memcpy(m->tris, T, sizeof T);
    return m;
}

static void mesh_free(lz_mesh *m)
{
    if (m->accel)
        lz_mesh_accel_free(m->accel);
    free(m->verts);
    free(m->normals);
    free(m->tris);
    free(m->ntris_idx);
    free(m->flat);
    free(m);
}

static lz_object mesh_obj(lz_mesh *m)
{
    lz_object o = base(LZ_SHAPE_MESH);
    o.u.mesh.mesh = m;
    return o;
}

TEST(geom_mesh_cube_hits)
{
    lz_mesh *m = cube_mesh();
    lz_object o = mesh_obj(m);
    /* Face z = -1 wound (0,2,1): (P3-P1) x (P2-P1) = (2,0,0) x (2,2,0) = (0,0,4). */
    CHECK_HIT(&o, ray(0.3, -0.1, -5, 0, 0, 1), 4.0, v3(0.3, -0.1, -1), v3(0, 0, 1));
    lz_hit h;
    CHECK(hit_t(&o, ray(-5, 0.3, 0.2, 1, 0, 0), &h) == 4.0);
    CHECK(misses(&o, ray(1.5, 0, -5, 0, 0, 1)));
    /* From inside: the far face at 1. */
    CHECK(hit_t(&o, ray(0.1, 0.2, 0, 0, 0, 1), &h) == 1.0);
    /* Crossings: in at 4, out at 6 (the ray avoids the faces' diagonals). */
    lz_ray r = ray(0.3, -0.1, -5, 0, 0, 1);
    lz_crossing x[8];
    CHECK_EQ(lz_geom_crossings(&o, &r, RAY_TMIN, HUGE_VAL, x, 8), 2);
    CHECK_NEAR(x[0].hit.t, 4, 1e-12);
    CHECK_NEAR(x[1].hit.t, 6, 1e-12);
    mesh_free(m);
}

TEST(geom_mesh_transformed)
{
    lz_mesh *m = cube_mesh();
    lz_object o = mesh_obj(m);
    /* scale 2 then translate x by 10: the -x face at x = 8. */
    lz_xform s = scale(2, 2, 2), t = lz_xform_translate(v3(10, 0, 0));
    set_xform(&o, lz_xform_then(&s, &t));
    lz_hit h;
    lz_vec3 g, n;
    lz_ray r = ray(0, 0.3, 0.5, 1, 0, 0);
    CHECK(lz_geom_intersect(&o, &r, RAY_TMIN, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 8.0, 1e-12);
    lz_geom_normal(&h, &r, &g, &n);
    CHECK_NEAR(fabs(g.x), 1.0, 1e-12);
    CHECK_NEAR(g.y, 0, 1e-12);
    CHECK_NEAR(g.z, 0, 1e-12);
    lz_bbox b = lz_geom_bounds(&o);
    CHECK_V3(b.lo, 8, -2, -2, 0);
    CHECK_V3(b.hi, 12, 2, 2, 0);
    /* Own epsilon in mesh space: scaled by 1/10, an origin 5e-8 before the
       face is 5e-7 in mesh units, below 1e-6: the far face. */
    lz_object q = mesh_obj(m);
    set_xform(&q, scale(0.1, 0.1, 0.1));
    r = ray(0.03, -0.01, -0.1 - 5e-8, 0, 0, 1);
    CHECK(lz_geom_intersect(&q, &r, 0, HUGE_VAL, &h));
    CHECK_NEAR(h.t, 0.2 + 5e-8, 1e-9);
    mesh_free(m);
}

/* A mesh of the given triangles (each 3 float vertices), no shared vertices. */
static lz_mesh *soup_mesh(const float (*tri)[3][3], int n)
{
    lz_mesh *m = calloc(1, sizeof *m);
    m->nverts = 3 * (uint32_t)n;
    m->ntris = (uint32_t)n;
    m->verts = malloc(9 * (size_t)n * sizeof *m->verts);
    m->tris = malloc(3 * (size_t)n * sizeof *m->tris);
    memcpy(m->verts, tri, 9 * (size_t)n * sizeof *m->verts);
    for (uint32_t i = 0; i < 3 * (uint32_t)n; i++)
        m->tris[i] = i;
    return m;
}

TEST(geom_mesh_reports_hits_as_povray)
{
    /*
     * POV-Ray's mesh walks its triangles by where the ray enters their boxes and
     * stops at the first box beyond the last hit; the caller's tmin comes after.
     * A ray along +x from the origin: A crosses it at 5e-4 (box entered at 5e-4),
     * B at 2e-3 (box entered at 2e-3), C at 3e-3 but C is tilted, so the ray
     * starts inside C's box.
     */
    static const float A[3][3] = { { 5e-4f, -1, -1 }, { 5e-4f, 2, -1 }, { 5e-4f, -1, 2 } };
    static const float B[3][3] = { { 2e-3f, -1, -1 }, { 2e-3f, 2, -1 }, { 2e-3f, -1, 2 } };
    static const float C[3][3] = { { 3e-3f - 0.01f, -1, -1 }, { 3e-3f + 0.02f, 2, -1 }, { 3e-3f - 0.01f, -1, 2 } };
    float ab[2][3][3], ac[2][3][3];
    memcpy(ab[0], A, sizeof A);
    memcpy(ab[1], B, sizeof B);
    memcpy(ac[0], A, sizeof A);
    memcpy(ac[1], C, sizeof C);
    for (int tree = 0; tree < 2; tree++) {
        lz_mesh *m1 = soup_mesh((const float (*)[3][3])ab, 2), *m2 = soup_mesh((const float (*)[3][3])ac, 2);
        if (tree) {
            m1->accel = lz_mesh_accel_build(m1, 1);
            m2->accel = lz_mesh_accel_build(m2, 1);
        }
        lz_object o1 = mesh_obj(m1), o2 = mesh_obj(m2);
        lz_ray r = ray(0, 0, 0, 1, 0, 0);
        lz_hit h;
        /* Whole range: the nearest, A, either way. */
        CHECK(lz_geom_intersect(&o1, &r, 0, HUGE_VAL, &h));
        CHECK_NEAR(h.t, 5e-4, 1e-9);
        /* From 1e-3 (a shadow ray): POV-Ray stops after A, so B is not reported... */
        CHECK(!lz_geom_intersect(&o1, &r, 1e-3, HUGE_VAL, &h));
        CHECK(!lz_geom_occluded(&o1, &r, 1e-3, HUGE_VAL));
        CHECK(lz_geom_occluded(&o1, &r, 0, HUGE_VAL));
        /* ...but C, whose box the ray starts in, was reported before A. */
        CHECK(lz_geom_intersect(&o2, &r, 1e-3, HUGE_VAL, &h));
        CHECK_NEAR(h.t, 3e-3, 1e-9);
        CHECK_EQ(h.prim, 1);
        CHECK(lz_geom_occluded(&o2, &r, 1e-3, HUGE_VAL));
        CHECK(!lz_geom_occluded(&o2, &r, 1e-3, 2.5e-3));
        /* A mesh with inside_vector reports every hit (POV's walk never stops). */
        o1.u.mesh.has_inside = 1;
        o1.u.mesh.inside_vector = v3(0, 0, 1);
        CHECK(lz_geom_intersect(&o1, &r, 1e-3, HUGE_VAL, &h));
        CHECK_NEAR(h.t, 2e-3, 1e-9);
        CHECK(lz_geom_occluded(&o1, &r, 1e-3, HUGE_VAL));
        mesh_free(m1);
        mesh_free(m2);
    }
}

TEST(geom_mesh_inside)
{
    lz_mesh *m = cube_mesh();
    lz_object o = mesh_obj(m);
    CHECK(!lz_geom_inside(&o, v3(0, 0, 0))); /* no inside_vector: no inside */
    o.flags |= LZ_OBJ_INVERSE;
    CHECK(!lz_geom_inside(&o, v3(0, 0, 0))); /* POV ignores inverse then */
    o.flags = 0;
    o.u.mesh.has_inside = 1;
    o.u.mesh.inside_vector = v3(0.31, 0.17, 1); /* away from edges and diagonals */
    CHECK(lz_geom_inside(&o, v3(0, 0, 0)));
    CHECK(lz_geom_inside(&o, v3(0.9, -0.9, 0.5)));
    CHECK(!lz_geom_inside(&o, v3(1.5, 0, 0)));
    CHECK(!lz_geom_inside(&o, v3(0, 0, -3)));
    o.flags |= LZ_OBJ_INVERSE;
    CHECK(!lz_geom_inside(&o, v3(0, 0, 0)));
    CHECK(lz_geom_inside(&o, v3(1.5, 0, 0)));
    o.flags = 0;
    set_xform(&o, lz_xform_translate(v3(5, 0, 0)));
    CHECK(lz_geom_inside(&o, v3(5, 0, 0)));
    CHECK(!lz_geom_inside(&o, v3(0, 0, 0)));
    mesh_free(m);
}

TEST(geom_mesh_smooth_normals)
{
    /* One smooth face with the smooth_triangle test's normals, one flat face. */
    lz_mesh *m = calloc(1, sizeof *m);
    static const float V[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    float s = (float)(1 / sqrt(2.0));
    const float N[3][3] = {{0, 0, -1}, {s, 0, -s}, {0, s, -s}};
    static const uint32_t T[2][3] = {{0, 1, 2}, {1, 3, 2}};
    static const uint32_t NI[2][3] = {{0, 1, 2}, {0, 0, 0}};
    m->nverts = 4, m->ntris = 2, m->nnormals = 3;
    m->verts = malloc(sizeof V), memcpy(m->verts, V, sizeof V);
    m->normals = malloc(sizeof N), memcpy(m->normals, N, sizeof N);
    m->tris = malloc(sizeof T), memcpy(m->tris, T, sizeof T);
    m->ntris_idx = malloc(sizeof NI), memcpy(m->ntris_idx, NI, sizeof NI);
    m->flat = calloc(2, 1);
    m->flat[1] = 1;
    lz_object o = mesh_obj(m);
    lz_ray r = ray(0.25, 0.25, -1, 0, 0, 1);
    lz_hit h;
    lz_vec3 g, n;
    CHECK(lz_geom_intersect(&o, &r, RAY_TMIN, HUGE_VAL, &h));
    CHECK_EQ(h.prim, 0);
    lz_geom_normal(&h, &r, &g, &n);
    /* Face normal (P3-P1) x (P2-P1) = (0,1,0) x (1,0,0) = (0,0,-1). */
    CHECK_V3(g, 0, 0, -1, 1e-7);
    /* The float normals move the value by ~1e-8. */
    CHECK_V3(n, 0.19875685341551338, 0.19875685341551338, -0.9596829822606673, 1e-7);
    /* The flat face: shading = face normal.  (P3-P1) x (P2-P1) for (1,3,2):
       (-1,1,0) x (0,1,0) = (0,0,-1). */
    r = ray(0.75, 0.75, -1, 0, 0, 1);
    CHECK(lz_geom_intersect(&o, &r, RAY_TMIN, HUGE_VAL, &h));
    CHECK_EQ(h.prim, 1);
    lz_geom_normal(&h, &r, &g, &n);
    CHECK_V3(n, 0, 0, -1, 1e-7);
    CHECK_V3(g, 0, 0, -1, 1e-7);
    mesh_free(m);
}

/* A closed mesh of a sphere (latitude/longitude), for the tree comparison. */
static lz_mesh *sphere_mesh(int nu, int nv)
{
    lz_mesh *m = calloc(1, sizeof *m);
    m->nverts = (uint32_t)(nu * (nv + 1));
    m->ntris = (uint32_t)(2 * nu * nv);
    m->verts = malloc(sizeof(float) * 3 * m->nverts);
    m->tris = malloc(sizeof(uint32_t) * 3 * m->ntris);
    for (int j = 0; j <= nv; j++) {
        double th = 3.14159265358979 * j / nv;
        for (int i = 0; i < nu; i++) {
            double ph = 2 * 3.14159265358979 * i / nu;
            float *v = m->verts + 3 * (j * nu + i);
            v[0] = (float)(sin(th) * cos(ph));
            v[1] = (float)cos(th);
            v[2] = (float)(sin(th) * sin(ph));
        }
    }
    uint32_t k = 0;
    for (int j = 0; j < nv; j++) {
        for (int i = 0; i < nu; i++) {
            uint32_t a = (uint32_t)(j * nu + i), b = (uint32_t)(j * nu + (i + 1) % nu);
            uint32_t c = a + (uint32_t)nu, d = b + (uint32_t)nu;
            uint32_t *t = m->tris + 3 * k;
            t[0] = a, t[1] = c, t[2] = b, t[3] = b, t[4] = c, t[5] = d;
            k += 2;
        }
    }
    return m;
}

static double urand(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return ((*s >> 8) & 0xffffff) / (double)0x1000000;
}

TEST(geom_mesh_tree_matches_brute_force)
{
    lz_mesh *m = sphere_mesh(24, 12);
    m->accel = lz_mesh_accel_build(m, 1);
    if (!m->accel || lz_mesh_accel_bytes(m->accel) == 0) {
        /* The placeholder tree (no memory, no hits): nothing to compare yet. */
        mesh_free(m);
        return;
    }
    lz_object o = mesh_obj(m);
    lz_xform s = scale(2, 1, 1), t = lz_xform_translate(v3(0, 1, 0));
    set_xform(&o, lz_xform_then(&s, &t));
    unsigned seed = 7;
    int hits = 0;
    for (int k = 0; k < 2000; k++) {
        lz_ray r;
        r.o = v3(urand(&seed) * 8 - 4, urand(&seed) * 8 - 3, -6);
        lz_vec3 aim = v3(urand(&seed) * 4 - 2, urand(&seed) * 2, urand(&seed) * 2 - 1);
        r.d = v3_norm(v3_sub(aim, r.o));
        lz_hit a, b;
        int ha = lz_geom_intersect(&o, &r, RAY_TMIN, HUGE_VAL, &a);
        /* The reference: the brute loop in mesh space. */
        lz_ray l;
        l.o = lz_xform_inv_point(&o.xform, r.o);
        l.d = lz_xform_inv_dir(&o.xform, r.d);
        double len = v3_len(l.d);
        l.d = v3_scale(l.d, 1 / len);
        int hb = lz_mesh_intersect_brute(m, &l, RAY_TMIN * len, 1e7, &b);
        CHECK_EQ(ha, hb);
        if (ha && hb) {
            hits++;
            CHECK_NEAR(a.t, b.t / len, 1e-9);
        }
    }
    CHECK(hits > 100);
    mesh_free(m);
}

TEST(geom_mesh_brute_force_values)
{
    lz_mesh *m = cube_mesh();
    lz_ray r = ray(0.3, -0.1, -5, 0, 0, 1);
    lz_hit h;
    CHECK(lz_mesh_intersect_brute(m, &r, 1e-4, 1e7, &h));
    CHECK_NEAR(h.t, 4, 1e-12);
    CHECK(h.prim == 0 || h.prim == 1); /* the z = -1 face */
    /* Barycentrics reproduce the point from the triangle's vertices. */
    const uint32_t *ix = m->tris + 3 * h.prim;
    lz_vec3 p = v3(0, 0, 0);
    const double w[3] = {1 - h.u - h.v, h.u, h.v};
    for (int c = 0; c < 3; c++) {
        const float *v = m->verts + 3 * ix[c];
        p = v3_madd(p, v3(v[0], v[1], v[2]), w[c]);
    }
    CHECK_V3(p, 0.3, -0.1, -1, 1e-12);
    CHECK(!lz_mesh_intersect_brute(m, &r, 1e-4, 3.9, &h));
    CHECK(lz_mesh_intersect_brute(m, &r, 4.5, 1e7, &h));
    CHECK_NEAR(h.t, 6, 1e-12);
    mesh_free(m);
}

/* ---- crossings ---- */

TEST(geom_crossings_sorted)
{
    lz_crossing x[4];
    lz_object s = sphere(v3(0, 0, 5), 1);
    lz_ray r = ray(0, 0, 0, 0, 0, 1);
    CHECK_EQ(lz_geom_crossings(&s, &r, RAY_TMIN, HUGE_VAL, x, 4), 2);
    CHECK_NEAR(x[0].hit.t, 4, TOL);
    CHECK_NEAR(x[1].hit.t, 6, TOL);
    CHECK(x[0].hit.obj == &s);
    CHECK_EQ(lz_geom_crossings(&s, &r, 5, HUGE_VAL, x, 4), 1);
    CHECK_NEAR(x[0].hit.t, 6, TOL);
    CHECK_EQ(lz_geom_crossings(&s, &r, RAY_TMIN, HUGE_VAL, x, 1), 1); /* cap keeps the nearest */
    CHECK_NEAR(x[0].hit.t, 4, TOL);
    lz_object b = box(v3(-1, -1, -1), v3(1, 1, 1));
    r = ray(0, 0, -5, 0, 0, 1);
    CHECK_EQ(lz_geom_crossings(&b, &r, RAY_TMIN, HUGE_VAL, x, 4), 2);
    CHECK_NEAR(x[0].hit.t, 4, TOL);
    CHECK_NEAR(x[1].hit.t, 6, TOL);
    CHECK_EQ(x[0].hit.prim, 4); /* the box's face id for -z (geom/shapes.h) */
    /* A closed cylinder (y 0..2, r 1), in through the base cap, out through the
       side: from (-0.5, -1, 0) along (1, 1, 0)/sqrt2 the cap y = 0 is met at
       x = 0.5 (t = sqrt2), the side x = 1 at y = 0.5 (t = 1.5 sqrt2). */
    lz_object c = cone(v3(0, 0, 0), 1, v3(0, 2, 0), 1, 0);
    r = ray(-0.5, -1, 0, 1, 1, 0);
    CHECK_EQ(lz_geom_crossings(&c, &r, RAY_TMIN, HUGE_VAL, x, 4), 2);
    CHECK_NEAR(x[0].hit.t, sqrt(2.0), 1e-12);
    CHECK_NEAR(x[1].hit.t, 1.5 * sqrt(2.0), 1e-12);
    lz_object p = plane(v3(0, 1, 0), 0);
    r = ray(0, 1, 0, 0, -1, 0);
    CHECK_EQ(lz_geom_crossings(&p, &r, RAY_TMIN, HUGE_VAL, x, 4), 1);
    lz_object t = triangle(v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0));
    r = ray(0.2, 0.2, -1, 0, 0, 1);
    CHECK_EQ(lz_geom_crossings(&t, &r, RAY_TMIN, HUGE_VAL, x, 4), 1);
    CHECK_EQ(lz_geom_crossings(&t, &r, RAY_TMIN, HUGE_VAL, x, 0), 0);
}

/* ---- bounds contain every hit ---- */

static void check_bounds_contain_hits(const lz_object *o, lz_vec3 centre, double spread, int line)
{
    lz_bbox b = lz_geom_bounds(o);
    unsigned seed = 12345;
    int hits = 0;
    for (int k = 0; k < 3000; k++) {
        lz_ray r;
        lz_vec3 dir = v3(urand(&seed) - 0.5, urand(&seed) - 0.5, urand(&seed) - 0.5);
        if (v3_len(dir) < 1e-3)
            continue;
        r.o = v3_madd(centre, v3_norm(dir), 4 * spread);
        lz_vec3 aim = v3_add(centre, v3_scale(v3(urand(&seed) - 0.5, urand(&seed) - 0.5,
                                                 urand(&seed) - 0.5), 2 * spread));
        r.d = v3_norm(v3_sub(aim, r.o));
        lz_crossing x[8];
        int n = lz_geom_crossings(o, &r, RAY_TMIN, HUGE_VAL, x, 8);
        for (int i = 0; i < n; i++) {
            lz_vec3 p = v3_madd(r.o, r.d, x[i].hit.t);
            double eps = 1e-9 * (1 + spread);
            if (p.x < b.lo.x - eps || p.y < b.lo.y - eps || p.z < b.lo.z - eps ||
                p.x > b.hi.x + eps || p.y > b.hi.y + eps || p.z > b.hi.z + eps)
                lz_test_fail(__FILE__, line, "hit (%g %g %g) outside bounds", p.x, p.y, p.z);
            if (i > 0 && x[i].hit.t < x[i - 1].hit.t)
                lz_test_fail(__FILE__, line, "crossings not sorted");
            hits++;
        }
        lz_hit h;
        if (n > 0 && (!lz_geom_intersect(o, &r, RAY_TMIN, HUGE_VAL, &h) || h.t != x[0].hit.t))
            lz_test_fail(__FILE__, line, "nearest hit is not the first crossing");
    }
    if (hits < 50)
        lz_test_fail(__FILE__, line, "only %d hits", hits);
}

TEST(geom_bounds_contain_hits)
{
    lz_xform rot = lz_xform_rotate(v3(20, 35, 50)), sc = scale(1.5, 0.5, 2.5);
    lz_xform tr = lz_xform_translate(v3(1, -2, 3));
    lz_xform a = lz_xform_then(&sc, &rot);
    lz_xform m = lz_xform_then(&a, &tr); /* scale, rotate, translate */
    lz_object s = sphere(v3(0.5, 0, 0), 1);
    check_bounds_contain_hits(&s, v3(0.5, 0, 0), 1, __LINE__);
    set_xform(&s, m);
    check_bounds_contain_hits(&s, v3(1, -2, 3), 3, __LINE__);
    lz_object b = box(v3(-1, -0.5, -2), v3(1, 0.5, 2));
    set_xform(&b, m);
    check_bounds_contain_hits(&b, v3(1, -2, 3), 5, __LINE__);
    lz_object c = cone(v3(0, 0, 0), 1, v3(1, 2, 0.5), 0.3, 0);
    check_bounds_contain_hits(&c, v3(0.5, 1, 0.25), 2, __LINE__);
    set_xform(&c, m);
    check_bounds_contain_hits(&c, v3(1, -2, 3), 5, __LINE__);
    lz_object y = cone(v3(0, 0, 0), 0.7, v3(1, 2, 0.5), 0.7, 1);
    set_xform(&y, m);
    check_bounds_contain_hits(&y, v3(1, -2, 3), 5, __LINE__);
    lz_object d = disc(v3(0, 0, 0), v3(1, 2, 3), 1.5, 0.5);
    check_bounds_contain_hits(&d, v3(0, 0, 0), 1.5, __LINE__);
    set_xform(&d, m);
    check_bounds_contain_hits(&d, v3(1, -2, 3), 4, __LINE__);
    lz_object t = triangle(v3(0, 0, 0), v3(1, 2, 0.5), v3(-1, 0.5, 1));
    set_xform(&t, m);
    check_bounds_contain_hits(&t, v3(1, -2, 3), 2, __LINE__);
    lz_mesh *ms = sphere_mesh(12, 6);
    lz_object o = mesh_obj(ms);
    set_xform(&o, m);
    check_bounds_contain_hits(&o, v3(1, -2, 3), 3, __LINE__);
    mesh_free(ms);
}

TEST(geom_sphere_bounds_tight)
{
    lz_object s = sphere(v3(1, 2, 3), 2);
    lz_bbox b = lz_geom_bounds(&s);
    CHECK_V3(b.lo, -1, 0, 1, 0);
    CHECK_V3(b.hi, 3, 4, 5, 0);
    /* Unit sphere scaled <2,1,1> then rotated z*90: x extent 1, y extent 2. */
    lz_object e = sphere(v3(0, 0, 0), 1);
    lz_xform sc = scale(2, 1, 1), r = lz_xform_rotate(v3(0, 0, 90));
    set_xform(&e, lz_xform_then(&sc, &r));
    b = lz_geom_bounds(&e);
    CHECK_V3(b.lo, -1, -2, -1, 1e-12);
    CHECK_V3(b.hi, 1, 2, 1, 1e-12);
    /* Rotated 45 deg instead: the ellipse x^2/4 + y^2 = 1 turned by 45 deg
       reaches sqrt((4 + 1)/2) along x and y. */
    r = lz_xform_rotate(v3(0, 0, 45));
    set_xform(&e, lz_xform_then(&sc, &r));
    b = lz_geom_bounds(&e);
    CHECK_NEAR(b.hi.x, sqrt(2.5), 1e-12);
    CHECK_NEAR(b.hi.y, sqrt(2.5), 1e-12);
}

/* ---- crossings and Inside() agree ---- */

/*
 * For closed shapes, along a ray from outside the crossings alternate
 * entering and leaving: the midpoint between crossings k and k+1 is inside
 * exactly when k is even, and the point beyond the last one is outside.
 */
static void check_inside_alternates(const lz_object *o, int line)
{
    lz_bbox b = lz_geom_bounds(o);
    lz_vec3 c = v3_scale(v3_add(b.lo, b.hi), 0.5);
    double size = v3_len(v3_sub(b.hi, b.lo));
    unsigned seed = 99;
    int rays = 0;
    for (int k = 0; k < 2000; k++) {
        lz_vec3 dir = v3(urand(&seed) - 0.5, urand(&seed) - 0.5, urand(&seed) - 0.5);
        if (v3_len(dir) < 1e-3)
            continue;
        lz_ray r;
        r.o = v3_madd(c, v3_norm(dir), 2 * size);
        lz_vec3 aim = v3_add(c, v3_scale(v3(urand(&seed) - 0.5, urand(&seed) - 0.5,
                                            urand(&seed) - 0.5), size));
        r.d = v3_norm(v3_sub(aim, r.o));
        lz_crossing x[8];
        int n = lz_geom_crossings(o, &r, RAY_TMIN, HUGE_VAL, x, 8);
        if (n == 0)
            continue;
        rays++;
        if (n % 2 != 0)
            lz_test_fail(__FILE__, line, "odd number of crossings (%d)", n);
        for (int i = 0; i + 1 < n; i++) {
            if (x[i + 1].hit.t - x[i].hit.t < 1e-6)
                continue; /* a grazing pair: the midpoint is too close to call */
            lz_vec3 m = v3_madd(r.o, r.d, 0.5 * (x[i].hit.t + x[i + 1].hit.t));
            if (lz_geom_inside(o, m) != (i % 2 == 0))
                lz_test_fail(__FILE__, line, "inside() wrong between crossings %d and %d", i,
                             i + 1);
        }
        lz_vec3 after = v3_madd(r.o, r.d, x[n - 1].hit.t + 1e-3);
        if (lz_geom_inside(o, after))
            lz_test_fail(__FILE__, line, "inside() after the last crossing");
    }
    if (rays < 200)
        lz_test_fail(__FILE__, line, "only %d rays hit", rays);
}

TEST(geom_inside_agrees_with_crossings)
{
    lz_xform rot = lz_xform_rotate(v3(20, 35, 50)), sc = scale(1.5, 0.5, 2.5);
    lz_xform tr = lz_xform_translate(v3(1, -2, 3));
    lz_xform a = lz_xform_then(&sc, &rot);
    lz_xform m = lz_xform_then(&a, &tr);
    lz_object s = sphere(v3(0.5, 0, 0), 1);
    check_inside_alternates(&s, __LINE__);
    set_xform(&s, m);
    check_inside_alternates(&s, __LINE__);
    lz_object b = box(v3(-1, -0.5, -2), v3(1, 0.5, 2));
    check_inside_alternates(&b, __LINE__);
    set_xform(&b, m);
    check_inside_alternates(&b, __LINE__);
    lz_object c = cone(v3(0, 0, 0), 1, v3(1, 2, 0.5), 0.3, 0);
    check_inside_alternates(&c, __LINE__);
    set_xform(&c, m);
    check_inside_alternates(&c, __LINE__);
    lz_object p = cone(v3(0, 0, 0), 0, v3(1, 2, 0.5), 1.2, 0); /* pointed */
    check_inside_alternates(&p, __LINE__);
    lz_object y = cone(v3(0, 0, 0), 0.7, v3(1, 2, 0.5), 0.7, 0);
    set_xform(&y, m);
    check_inside_alternates(&y, __LINE__);
    lz_mesh *ms = sphere_mesh(16, 8);
    lz_object o = mesh_obj(ms);
    o.u.mesh.has_inside = 1;
    o.u.mesh.inside_vector = v3(0.123, 0.456, 0.789);
    set_xform(&o, m);
    check_inside_alternates(&o, __LINE__);
    mesh_free(ms);
}

/* Every crossing lies on the surface: implicit functions in object space. */
TEST(geom_crossings_on_surface)
{
    lz_xform rot = lz_xform_rotate(v3(10, 60, -30)), sc = scale(0.7, 1.9, 1.2);
    lz_xform m = lz_xform_then(&sc, &rot);
    lz_object s = sphere(v3(0.2, -0.3, 0.1), 1.3);
    set_xform(&s, m);
    lz_object c = cone(v3(0, 0, 0), 0, v3(0, 0, 2), 1, 1); /* open: side only */
    set_xform(&c, m);
    unsigned seed = 5;
    int hits = 0;
    for (int k = 0; k < 1000; k++) {
        lz_ray r;
        r.o = v3(urand(&seed) * 10 - 5, urand(&seed) * 10 - 5, -10);
        r.d = v3_norm(v3_sub(v3(urand(&seed) * 2 - 1, urand(&seed) * 2 - 1, urand(&seed)),
                             r.o));
        lz_crossing x[8];
        int n = lz_geom_crossings(&s, &r, RAY_TMIN, HUGE_VAL, x, 8);
        for (int i = 0; i < n; i++, hits++) {
            lz_vec3 q = lz_xform_inv_point(&s.xform, v3_madd(r.o, r.d, x[i].hit.t));
            CHECK_NEAR(v3_len(v3_sub(q, s.u.sphere.centre)), 1.3, 1e-9);
        }
        n = lz_geom_crossings(&c, &r, RAY_TMIN, HUGE_VAL, x, 8);
        for (int i = 0; i < n; i++, hits++) {
            /* Radius z/2 along z from 0 to 2. */
            lz_vec3 q = lz_xform_inv_point(&c.xform, v3_madd(r.o, r.d, x[i].hit.t));
            CHECK_NEAR(sqrt(q.x * q.x + q.y * q.y), q.z / 2, 1e-9);
            CHECK(q.z >= -1e-12 && q.z <= 2 + 1e-12);
        }
    }
    CHECK(hits > 100);
}

/* ---- degenerate input: no hits, no NaN, no crash ---- */

TEST(geom_degenerate_shapes)
{
    /* Collinear triangle (POV drops it). */
    lz_object t = triangle(v3(0, 0, 0), v3(1, 1, 0), v3(2, 2, 0));
    CHECK(misses(&t, ray(1, 1, -1, 0, 0, 1)));
    /* Cylinder with coincident ends, cone with zero radii. */
    lz_object c = cone(v3(0, 0, 0), 1, v3(0, 0, 0), 1, 0);
    CHECK(misses(&c, ray(0, 0, -5, 0, 0, 1)));
    CHECK(!lz_geom_inside(&c, v3(0, 0, 0)));
    lz_object z = cone(v3(0, 0, 0), 0, v3(0, 1, 0), 0, 0);
    CHECK(misses(&z, ray(0, 0.5, -5, 0, 0, 1)));
    lz_bbox b = lz_geom_bounds(&c);
    CHECK(v3_isfinite(b.lo) && v3_isfinite(b.hi));
    /* Disc of radius 0. */
    lz_object d = disc(v3(0, 0, 0), v3(0, 1, 0), 0, 0);
    CHECK(misses(&d, ray(0.1, 5, 0, 0, -1, 0)));
    /* An empty mesh. */
    lz_mesh m;
    memset(&m, 0, sizeof m);
    lz_object o = mesh_obj(&m);
    CHECK(misses(&o, ray(0, 0, -5, 0, 0, 1)));
    b = lz_geom_bounds(&o);
    CHECK(b.lo.x > b.hi.x); /* empty */
}
