/* SPDX-License-Identifier: MIT */
/*
 * gldraw.c - draws a committed luz scene with OpenGL 1.x's fixed-function
 * pipeline: the preview behind `luz --preview-gl` (OSMesa) and the image
 * shown while orbiting in `luz --window` (GLFW).
 *
 * How POV-Ray's scene maps onto GL (what cannot be mapped is absent by
 * nature of a rasteriser: shadows, reflection, refraction):
 *   - Camera (povray-semantics.md section 1): the image plane spans exactly
 *     `right` and `up` at `direction`.  The modelview is a rigid map into an
 *     orthonormal eye frame (mirrored for POV-Ray's left-handed default), so
 *     GL's eye-space lighting sees true angles and distances; the projection
 *     matrix carries the rest (the lengths of the three vectors, and any
 *     skew), so a world point lands on the pixel whose centre ray
 *     (lz_camera_ray) passes through it.  Far plane at infinity.
 *   - Geometry: spheres, cylinders, cones and discs are tessellated finely,
 *     boxes with subdivided faces, planes as a large grid around the camera's
 *     foot point whose cells grow with distance; triangles and meshes as
 *     they are, GL_FLAT for flat faces and GL_SMOOTH for faces with vertex
 *     normals.  Normals are turned towards the viewer per face, as POV-Ray
 *     turns them per hit (section 2.0).
 *   - Finish (section 2.1) as GL material: ambient = C*ambient*att (times
 *     GL_LIGHT_MODEL_AMBIENT = ambient_light), diffuse = C*diffuse*att,
 *     emission = C*emission*att, one Blinn-Phong highlight: `specular` maps
 *     exactly (POV-Ray's specular is (N.H)^(1/roughness)); `phong` (R.L)^n is
 *     approximated by (N.H)^(4n); GL caps the exponent at 128.  brilliance
 *     and the metallic Fresnel term are not modelled (metallic tints the
 *     highlight by the pigment).  Checker pigments are a 2x2x2 3D texture
 *     (GL 1.2) indexed by the pattern-space point, so each fragment gets
 *     POV-Ray's checker colour exactly; it modulates a white material's lit
 *     colour (exact unless that exceeds 1 and GL clamps first), and the
 *     highlight is added after texturing (GL_SEPARATE_SPECULAR_COLOR), so
 *     it stays untinted as in POV-Ray.  Without GL 1.2 each triangle takes
 *     the colour at its centroid.
 *   - Lights (section 5): point (w=1), parallel (w=0, towards the light),
 *     spotlight with GL_SPOT_CUTOFF = falloff and an exponent of tightness
 *     plus a fit of the radius-falloff smoothstep (cos^e = 1/2 half way);
 *     `fade_power` 1 or 2 map exactly to linear or quadratic attenuation
 *     (2/(1+(d/fd)^p) = 1/(0.5 + 0.5 (d/fd)^p)), other powers to the nearer
 *     one; the chapter's attenuation models map to constant/linear/
 *     quadratic.  shadowless lights get no highlight (as in POV-Ray).  GL
 *     has eight lights; further ones are dropped with a note.
 *   - Lighting is per vertex in eye space and the lit colour is clamped to
 *     [0,1] before interpolation (Gouraud), unlike luz's per-pixel shading.
 *   - filter/transmit (sections 2.3, 3): drawn after the opaque objects, far
 *     to near, back faces then front faces, each as dst = dst*fil + local
 *     with fil = C*f + t (a multiplying pass, then an adding one), which is
 *     POV-Ray's result for ior 1.  Refraction (ior != 1) does not bend the
 *     view: what is behind is seen straight through.
 */
#if LUZ_HAVE_OSMESA || LUZ_HAVE_GLFW

#include "preview/gldraw.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "math/xform.h"

#define PI 3.14159265358979323846

/* Tessellation: fine enough that a sphere's silhouette is within 0.2% of its radius. */
enum { SPHERE_LON = 96, SPHERE_LAT = 48, ROUND_SEG = 96, CONE_RINGS = 8, DISC_RINGS = 6,
       BOX_SUB = 8 };

int lz_gl_load(lz_gl *gl, lz_gl_proc (*getproc)(const char *name), char *err, size_t errsize)
{
    memset(gl, 0, sizeof *gl);
#define LZ_GL_LOAD(ret, name, args)                                                   \
    {                                                                                 \
        lz_gl_proc p_ = getproc("gl" #name);                                          \
        if (!p_) {                                                                    \
            if (err && errsize)                                                       \
                snprintf(err, errsize, "the GL context has no gl%s", #name);          \
            return 0;                                                                 \
        }                                                                             \
        gl->name = (ret(APIENTRY *) args)p_;                                          \
    }
    LZ_GL_FUNCS(LZ_GL_LOAD)
#undef LZ_GL_LOAD
    gl->TexImage3D = (void(APIENTRY *)(GLenum, GLint, GLint, GLsizei, GLsizei, GLsizei, GLint,
                                       GLenum, GLenum, const GLvoid *))getproc("glTexImage3D");
    return 1;
}

/* ---- camera (section 1) ---- */

static int inv3(double a[3][3], double r[3][3])
{
    double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    if (fabs(det) < 1e-300)
        return 0;
    double k = 1.0 / det;
    r[0][0] = c00 * k;
    r[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * k;
    r[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * k;
    r[1][0] = c01 * k;
    r[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * k;
    r[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * k;
    r[2][0] = c02 * k;
    r[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * k;
    r[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * k;
    return 1;
}

/* Any unit vector perpendicular to the unit vector w. */
static lz_vec3 perp(lz_vec3 w)
{
    lz_vec3 a = fabs(w.x) < 0.6 ? v3(1, 0, 0) : fabs(w.y) < 0.6 ? v3(0, 1, 0) : v3(0, 0, 1);
    return v3_norm(v3_cross(w, a));
}

void lz_gl_camera_matrices(const lz_camera *cam, double near, double mv[16], double pr[16])
{
    /* Orthonormal eye frame: -z along direction, x along right, y along up (Gram-Schmidt). */
    lz_vec3 d = v3_norm(cam->direction);
    lz_vec3 x = v3_sub(cam->right, v3_scale(d, v3_dot(cam->right, d)));
    x = v3_len(x) > 1e-12 ? v3_norm(x) : perp(d);
    lz_vec3 y = v3_sub(cam->up, v3_scale(d, v3_dot(cam->up, d)));
    y = v3_sub(y, v3_scale(x, v3_dot(y, x)));
    y = v3_len(y) > 1e-12 ? v3_norm(y) : v3_cross(x, d);
    lz_vec3 z = v3_neg(d);
    lz_vec3 rows[3] = {x, y, z};
    memset(mv, 0, 16 * sizeof *mv);
    for (int i = 0; i < 3; i++) {
        mv[0 * 4 + i] = rows[i].x; /* column-major: element (i, j) at [j*4 + i] */
        mv[1 * 4 + i] = rows[i].y;
        mv[2 * 4 + i] = rows[i].z;
        mv[3 * 4 + i] = -v3_dot(rows[i], cam->location);
    }
    mv[15] = 1;
    /*
     * P - location = a*right + b*up + t*direction; the pixel is x0 = a/t,
     * y0 = b/t (section 1), i.e. NDC (2a/t, 2b/t).  With e = R(P - loc) the
     * eye point, (a, b, t) = K e where K = (R B)^-1, B = [right up direction].
     */
    lz_vec3 cols[3] = {cam->right, cam->up, cam->direction};
    double m[3][3], k[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m[i][j] = v3_dot(rows[i], cols[j]);
    if (!inv3(m, k)) { /* degenerate camera: plain 90-degree view */
        memset(k, 0, sizeof k);
        k[0][0] = k[1][1] = 0.5;
        k[2][2] = -1;
    }
    /* Depth: z_ndc = alpha + beta/t, -1 at t = near, just below 1 at infinity. */
    const double eps = 1e-6;
    double alpha = 1 - eps, beta = -(2 - eps) * near;
    memset(pr, 0, 16 * sizeof *pr);
    for (int j = 0; j < 3; j++) {
        pr[j * 4 + 0] = 2 * k[0][j];
        pr[j * 4 + 1] = 2 * k[1][j];
        pr[j * 4 + 2] = alpha * k[2][j];
        pr[j * 4 + 3] = k[2][j];
    }
    pr[3 * 4 + 2] = beta;
}

/* ---- drawing ---- */

typedef struct drawer {
    const lz_gl *gl;
    lz_vec3 eye;
    const lz_object *obj;
    const lz_pigment *pig;
    double att;     /* 1 - f - t of the current colour (section 2.1) */
    int checker;
    int tex3d;      /* the checker is the bound 3D texture */
    int last_idx;   /* checker colour last given to GL */
    const lz_finish *fin;
    GLuint tex_name; /* the 3D texture of checker pigments */
    double lv;       /* #version (0: 3.7), for the opacity formula */
    int pass;        /* 0 lit (opaque), 1 multiply by fil, 2 lit and added (transparent) */
    int face;        /* 0 every triangle; -1 / 1 only those seen from the back / front */
} drawer;

/* att = 1 - f - t; below #version 3.7, 1 - (f*max(C) + t) (section 2.1). */
static double opacity(const drawer *d, const lz_colour *c)
{
    if (d->lv > 0 && d->lv < 3.7 - 1e-9) {
        double m = c->r > c->g ? c->r : c->g;
        return 1 - (c->f * (m > c->b ? m : c->b) + c->t);
    }
    return 1 - c->f - c->t;
}

static void set_colour_material(drawer *d, const lz_colour *c)
{
    const lz_finish *f = d->fin;
    double att = opacity(d, c);
    GLfloat amb[4] = {(GLfloat)(c->r * f->ambient.r * att), (GLfloat)(c->g * f->ambient.g * att),
                      (GLfloat)(c->b * f->ambient.b * att), 1};
    GLfloat dif[4] = {(GLfloat)(c->r * f->diffuse * att), (GLfloat)(c->g * f->diffuse * att),
                      (GLfloat)(c->b * f->diffuse * att), 1};
    GLfloat emi[4] = {(GLfloat)(c->r * f->emission.r * att),
                      (GLfloat)(c->g * f->emission.g * att),
                      (GLfloat)(c->b * f->emission.b * att), 1};
    d->gl->Materialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
    d->gl->Materialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    d->gl->Materialfv(GL_FRONT_AND_BACK, GL_EMISSION, emi);
}

/* The one highlight GL has: strength and Blinn exponent from the finish. */
static void set_specular(drawer *d, const lz_colour *c)
{
    const lz_finish *f = d->fin;
    double ks = 0, n = 0;
    switch (f->specular_model) {
    case LZ_SPECULAR_POV:
        if (f->specular > 0 && f->specular >= f->phong) {
            ks = f->specular;
            n = f->roughness_exp;
        } else if (f->phong > 0) {
            ks = f->phong;
            n = 4 * f->phong_size; /* (R.L)^n ~ (N.H)^(4n) near the highlight */
        }
        break;
    case LZ_SPECULAR_BLINN:
        ks = f->ks;
        n = f->kn;
        break;
    case LZ_SPECULAR_PHONG:
        ks = f->ks;
        n = 4 * f->kn;
        break;
    default: /* Romney's (N.L)^2/d^4 has no GL form */
        break;
    }
    if (n > 128)
        n = 128;
    if (n < 0)
        n = 0;
    /* metallic tints the highlight by the pigment (section 2.1 step 7, Fresnel taken as 0). */
    double m = f->metallic;
    GLfloat sp[4] = {(GLfloat)(ks * (1 + m * (c->r - 1))), (GLfloat)(ks * (1 + m * (c->g - 1))),
                     (GLfloat)(ks * (1 + m * (c->b - 1))), 1};
    d->gl->Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, sp);
    d->gl->Materialf(GL_FRONT_AND_BACK, GL_SHININESS, (GLfloat)n);
}

static void begin_object(drawer *d, const lz_object *o)
{
    d->obj = o;
    d->pig = &o->texture->pigment;
    d->fin = &o->texture->finish;
    d->checker = d->pig->kind == LZ_PIGMENT_CHECKER;
    d->last_idx = -1;
    d->tex3d = 0;
    if (d->pass == 1)
        return; /* unlit: glColor per triangle in tri_world */
    set_colour_material(d, &d->pig->colour[0]);
    set_specular(d, &d->pig->colour[0]);
    if (d->checker && d->gl->TexImage3D) {
        /* Texel (i,j,k) = colour[(i+j+k) & 1] times its opacity; the material is white. */
        GLfloat tex[2 * 2 * 2 * 3];
        for (int k = 0; k < 8; k++) {
            const lz_colour *c = &d->pig->colour[((k & 1) + ((k >> 1) & 1) + (k >> 2)) & 1];
            double att = opacity(d, c);
            tex[3 * k] = (GLfloat)(c->r * att);
            tex[3 * k + 1] = (GLfloat)(c->g * att);
            tex[3 * k + 2] = (GLfloat)(c->b * att);
        }
        lz_colour white = {1, 1, 1, 0, 0};
        set_colour_material(d, &white);
        const lz_gl *gl = d->gl;
        gl->BindTexture(GL_TEXTURE_3D, d->tex_name);
        gl->TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl->TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl->TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        gl->TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        gl->TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT);
        gl->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        gl->TexImage3D(GL_TEXTURE_3D, 0, GL_RGB16, 2, 2, 2, 0, GL_RGB, GL_FLOAT, tex);
        gl->TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        gl->Enable(GL_TEXTURE_3D);
        d->tex3d = 1;
    }
}

static void end_object(drawer *d)
{
    if (d->tex3d)
        d->gl->Disable(GL_TEXTURE_3D);
    d->tex3d = 0;
}

/* POV-Ray's checker: the parity of the cell of the pattern-space point. */
static int checker_index(const lz_pigment *p, lz_vec3 w)
{
    lz_vec3 q = lz_xform_inv_point(&p->pattern, w);
    long s = (long)floor(q.x + 1e-6) + (long)floor(q.y + 1e-6) + (long)floor(q.z + 1e-6);
    return (int)(s & 1);
}

/*
 * One world-space triangle.  Each vertex normal is turned towards the eye
 * where it faces away, as POV-Ray turns the (interpolated) normal at each
 * hit (section 2.0): for flat faces that is the face's side, for smooth
 * ones it also darkens a grazing vertex as luz does near a silhouette.
 */
static void tri_world(drawer *d, const lz_vec3 p[3], const lz_vec3 n[3])
{
    lz_vec3 fn = v3_cross(v3_sub(p[1], p[0]), v3_sub(p[2], p[0]));
    double fl = v3_len(fn);
    if (!(fl > 0) || !isfinite(fl))
        return;
    lz_vec3 ns = v3_add(n[0], v3_add(n[1], n[2]));
    if (v3_dot(fn, ns) < 0)
        fn = v3_neg(fn);
    double side = v3_dot(fn, v3_sub(d->eye, p[0])) < 0 ? -1.0 : 1.0;
    if (d->face && side != d->face)
        return;
    if (d->pass == 1) { /* the filter pass: colour fil = C*f + t (section 3) */
        int idx = 0;
        if (d->checker)
            idx = checker_index(d->pig,
                                v3_scale(v3_add(p[0], v3_add(p[1], p[2])), 1.0 / 3.0));
        const lz_colour *c = &d->pig->colour[idx];
        d->gl->Color3f((GLfloat)(c->r * c->f + c->t), (GLfloat)(c->g * c->f + c->t),
                       (GLfloat)(c->b * c->f + c->t));
        for (int i = 0; i < 3; i++)
            d->gl->Vertex3d(p[i].x, p[i].y, p[i].z);
        return;
    }
    if (d->checker && !d->tex3d) {
        lz_vec3 c = v3_scale(v3_add(p[0], v3_add(p[1], p[2])), 1.0 / 3.0);
        int idx = checker_index(d->pig, c);
        if (idx != d->last_idx) {
            set_colour_material(d, &d->pig->colour[idx]);
            d->last_idx = idx;
        }
    }
    for (int i = 0; i < 3; i++) {
        if (d->tex3d) { /* texel size 1 in pattern space, the texture repeats every 2 */
            lz_vec3 q = lz_xform_inv_point(&d->pig->pattern, p[i]);
            d->gl->TexCoord3d(q.x / 2, q.y / 2, q.z / 2);
        }
        double sv = v3_dot(n[i], v3_sub(d->eye, p[i])) < 0 ? -1.0 : 1.0;
        d->gl->Normal3d(sv * n[i].x, sv * n[i].y, sv * n[i].z);
        d->gl->Vertex3d(p[i].x, p[i].y, p[i].z);
    }
}

/* A triangle in object space: transformed by the object's object->world map. */
static void tri_obj(drawer *d, lz_vec3 a, lz_vec3 b, lz_vec3 c, lz_vec3 na, lz_vec3 nb,
                    lz_vec3 nc)
{
    lz_vec3 p[3] = {a, b, c}, n[3] = {na, nb, nc};
    if (d->obj->has_xform) {
        for (int i = 0; i < 3; i++) {
            p[i] = lz_xform_point(&d->obj->xform, p[i]);
            n[i] = v3_norm(lz_xform_normal(&d->obj->xform, n[i]));
        }
    }
    tri_world(d, p, n);
}

static void quad_obj(drawer *d, lz_vec3 p00, lz_vec3 p10, lz_vec3 p11, lz_vec3 p01, lz_vec3 n00,
                     lz_vec3 n10, lz_vec3 n11, lz_vec3 n01)
{
    tri_obj(d, p00, p10, p11, n00, n10, n11);
    tri_obj(d, p00, p11, p01, n00, n11, n01);
}

static lz_vec3 sphere_dir(double th, double ph)
{
    return v3(sin(th) * cos(ph), cos(th), sin(th) * sin(ph));
}

static void draw_sphere(drawer *d, lz_vec3 c, double r)
{
    for (int i = 0; i < SPHERE_LAT; i++) {
        double t0 = PI * i / SPHERE_LAT, t1 = PI * (i + 1) / SPHERE_LAT;
        for (int j = 0; j < SPHERE_LON; j++) {
            double f0 = 2 * PI * j / SPHERE_LON, f1 = 2 * PI * (j + 1) / SPHERE_LON;
            lz_vec3 n00 = sphere_dir(t0, f0), n10 = sphere_dir(t0, f1);
            lz_vec3 n11 = sphere_dir(t1, f1), n01 = sphere_dir(t1, f0);
            quad_obj(d, v3_madd(c, n00, r), v3_madd(c, n10, r), v3_madd(c, n11, r),
                     v3_madd(c, n01, r), n00, n10, n11, n01);
        }
    }
}

/* Annulus hole..radius around centre, perpendicular to the unit normal n. */
static void draw_disc(drawer *d, lz_vec3 c, lz_vec3 n, double radius, double hole)
{
    lz_vec3 u = perp(n), v = v3_cross(n, u);
    for (int i = 0; i < DISC_RINGS; i++) {
        double r0 = hole + (radius - hole) * i / DISC_RINGS;
        double r1 = hole + (radius - hole) * (i + 1) / DISC_RINGS;
        for (int j = 0; j < ROUND_SEG; j++) {
            double f0 = 2 * PI * j / ROUND_SEG, f1 = 2 * PI * (j + 1) / ROUND_SEG;
            lz_vec3 e0 = v3_add(v3_scale(u, cos(f0)), v3_scale(v, sin(f0)));
            lz_vec3 e1 = v3_add(v3_scale(u, cos(f1)), v3_scale(v, sin(f1)));
            quad_obj(d, v3_madd(c, e0, r0), v3_madd(c, e1, r0), v3_madd(c, e1, r1),
                     v3_madd(c, e0, r1), n, n, n, n);
        }
    }
}

static void draw_cone(drawer *d, lz_vec3 a, lz_vec3 b, double ra, double rb, int open)
{
    lz_vec3 ax = v3_sub(b, a);
    double len = v3_len(ax);
    if (!(len > 0))
        return;
    lz_vec3 w = v3_scale(ax, 1 / len), u = perp(w), v = v3_cross(w, u);
    for (int i = 0; i < CONE_RINGS; i++) {
        double s0 = (double)i / CONE_RINGS, s1 = (double)(i + 1) / CONE_RINGS;
        double r0 = ra + (rb - ra) * s0, r1 = ra + (rb - ra) * s1;
        for (int j = 0; j < ROUND_SEG; j++) {
            double f0 = 2 * PI * j / ROUND_SEG, f1 = 2 * PI * (j + 1) / ROUND_SEG;
            lz_vec3 e0 = v3_add(v3_scale(u, cos(f0)), v3_scale(v, sin(f0)));
            lz_vec3 e1 = v3_add(v3_scale(u, cos(f1)), v3_scale(v, sin(f1)));
            /* Side normal: radial*len - axis*(rb - ra), perpendicular to the slant. */
            lz_vec3 n0 = v3_norm(v3_sub(v3_scale(e0, len), v3_scale(w, rb - ra)));
            lz_vec3 n1 = v3_norm(v3_sub(v3_scale(e1, len), v3_scale(w, rb - ra)));
            lz_vec3 c0 = v3_madd(a, ax, s0), c1 = v3_madd(a, ax, s1);
            quad_obj(d, v3_madd(c0, e0, r0), v3_madd(c0, e1, r0), v3_madd(c1, e1, r1),
                     v3_madd(c1, e0, r1), n0, n1, n1, n0);
        }
    }
    if (!open) {
        if (ra > 0)
            draw_disc(d, a, v3_neg(w), ra, 0);
        if (rb > 0)
            draw_disc(d, b, w, rb, 0);
    }
}

static void draw_box(drawer *d, lz_vec3 lo, lz_vec3 hi)
{
    for (int axis = 0; axis < 3; axis++) {
        int ua = (axis + 1) % 3, va = (axis + 2) % 3;
        for (int side = 0; side < 2; side++) {
            double lo3[3] = {lo.x, lo.y, lo.z}, hi3[3] = {hi.x, hi.y, hi.z};
            double n3[3] = {0, 0, 0};
            n3[axis] = side ? 1 : -1;
            lz_vec3 n = v3(n3[0], n3[1], n3[2]);
            for (int i = 0; i < BOX_SUB; i++) {
                for (int j = 0; j < BOX_SUB; j++) {
                    lz_vec3 q[4];
                    for (int k = 0; k < 4; k++) {
                        int di = (k == 1 || k == 2), dj = (k >= 2);
                        double c3[3];
                        c3[axis] = side ? hi3[axis] : lo3[axis];
                        c3[ua] = lo3[ua] + (hi3[ua] - lo3[ua]) * (i + di) / BOX_SUB;
                        c3[va] = lo3[va] + (hi3[va] - lo3[va]) * (j + dj) / BOX_SUB;
                        q[k] = v3(c3[0], c3[1], c3[2]);
                    }
                    quad_obj(d, q[0], q[1], q[2], q[3], n, n, n, n);
                }
            }
        }
    }
}

/*
 * An infinite plane as a grid centred on the camera's foot point, cells
 * growing geometrically from a fraction of the camera's height (so the
 * Gouraud lighting is fine where the plane is near) out to 1e5 times the
 * scene's size, beyond which the missing sliver is well under a pixel.
 */
static void draw_plane(drawer *d, lz_vec3 n, double dist, double scale)
{
    double h = fabs(v3_dot(n, d->eye) - dist);
    lz_vec3 foot = v3_sub(d->eye, v3_scale(n, v3_dot(n, d->eye) - dist));
    double cell = (h > 1e-3 * scale ? h : 1e-3 * scale) / 16;
    if (d->checker) { /* cells no larger than a quarter of a checker square */
        double k = v3_len(lz_xform_dir(&d->pig->pattern, v3(1, 0, 0)));
        double k2 = v3_len(lz_xform_dir(&d->pig->pattern, v3(0, 1, 0)));
        double k3 = v3_len(lz_xform_dir(&d->pig->pattern, v3(0, 0, 1)));
        k = fmin(k, fmin(k2, k3));
        if (k > 0 && cell > k / 4)
            cell = k / 4;
    }
    const double g = 1.15;
    double extent = 1e5 * (scale > h ? scale : h);
    enum { MAXK = 200 };
    double off[2 * MAXK + 1];
    int kmax = 0;
    double o = 0, step = cell;
    while (kmax < MAXK && o < extent) {
        o += step;
        step *= g;
        kmax++;
        off[MAXK + kmax] = o;
        off[MAXK - kmax] = -o;
    }
    off[MAXK] = 0;
    lz_vec3 u = perp(n), v = v3_cross(n, u);
    lz_vec3 no = v3_norm(n);
    /* A plane is given in object space; the foot point and axes are world ones. */
    const lz_object *obj = d->obj;
    lz_vec3 fo = foot, uo = u, vo = v;
    if (obj->has_xform) {
        /* Work in object space: foot point of the eye taken there. */
        lz_vec3 eo = lz_xform_inv_point(&obj->xform, d->eye);
        fo = v3_sub(eo, v3_scale(n, v3_dot(n, eo) - dist));
    }
    for (int i = MAXK - kmax; i < MAXK + kmax; i++) {
        for (int j = MAXK - kmax; j < MAXK + kmax; j++) {
            lz_vec3 p00 = v3_add(fo, v3_add(v3_scale(uo, off[i]), v3_scale(vo, off[j])));
            lz_vec3 p10 = v3_add(fo, v3_add(v3_scale(uo, off[i + 1]), v3_scale(vo, off[j])));
            lz_vec3 p11 = v3_add(fo, v3_add(v3_scale(uo, off[i + 1]), v3_scale(vo, off[j + 1])));
            lz_vec3 p01 = v3_add(fo, v3_add(v3_scale(uo, off[i]), v3_scale(vo, off[j + 1])));
            quad_obj(d, p00, p10, p11, p01, no, no, no, no);
        }
    }
}

static lz_vec3 fv3(const float *f) { return v3(f[0], f[1], f[2]); }

/*
 * Mesh triangles with flat == want_flat (GL_FLAT for flat faces, GL_SMOOTH
 * otherwise).  GL_FLAT colours a face by its last vertex, lit with the face
 * normal at that vertex's position; under a parallel light without a
 * highlight that is the face's one colour, as luz traces it.  When the
 * chapter's tonalization modes land (flat / gouraud / phong per mesh), flat
 * should select GL_FLAT and gouraud GL_SMOOTH here.
 */
static void draw_mesh(drawer *d, const lz_mesh *m, int want_flat)
{
    for (uint32_t t = 0; t < m->ntris; t++) {
        int flat = !m->ntris_idx || !m->normals || (m->flat && m->flat[t]);
        if (flat != want_flat)
            continue;
        const uint32_t *vi = &m->tris[3 * t];
        lz_vec3 a = fv3(&m->verts[3 * vi[0]]), b = fv3(&m->verts[3 * vi[1]]);
        lz_vec3 c = fv3(&m->verts[3 * vi[2]]);
        lz_vec3 na, nb, nc;
        if (flat) {
            na = nb = nc = v3_norm(v3_cross(v3_sub(b, a), v3_sub(c, a)));
        } else {
            const uint32_t *ni = &m->ntris_idx[3 * t];
            na = fv3(&m->normals[3 * ni[0]]);
            nb = fv3(&m->normals[3 * ni[1]]);
            nc = fv3(&m->normals[3 * ni[2]]);
        }
        tri_obj(d, a, b, c, na, nb, nc);
    }
}

static void draw_object(drawer *d, const lz_object *o, double scale)
{
    const lz_gl *gl = d->gl;
    begin_object(d, o);
    int flat = 0;
    if (o->shape == LZ_SHAPE_TRIANGLE)
        flat = !o->u.tri.smooth;
    if (o->shape == LZ_SHAPE_MESH) {
        gl->ShadeModel(GL_FLAT);
        gl->Begin(GL_TRIANGLES);
        draw_mesh(d, o->u.mesh.mesh, 1);
        gl->End();
        gl->ShadeModel(GL_SMOOTH);
        gl->Begin(GL_TRIANGLES);
        draw_mesh(d, o->u.mesh.mesh, 0);
        gl->End();
        end_object(d);
        return;
    }
    gl->ShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    gl->Begin(GL_TRIANGLES);
    switch (o->shape) {
    case LZ_SHAPE_SPHERE:
        draw_sphere(d, o->u.sphere.centre, o->u.sphere.radius);
        break;
    case LZ_SHAPE_PLANE:
        draw_plane(d, o->u.plane.normal, o->u.plane.d, scale);
        break;
    case LZ_SHAPE_BOX:
        draw_box(d, o->u.box.lo, o->u.box.hi);
        break;
    case LZ_SHAPE_CYLINDER:
    case LZ_SHAPE_CONE:
        draw_cone(d, o->u.cone.a, o->u.cone.b, o->u.cone.ra, o->u.cone.rb, o->u.cone.open);
        break;
    case LZ_SHAPE_DISC:
        draw_disc(d, o->u.disc.centre, v3_norm(o->u.disc.normal), o->u.disc.radius,
                  o->u.disc.hole);
        break;
    case LZ_SHAPE_TRIANGLE: {
        const lz_vec3 *p = o->u.tri.p;
        lz_vec3 fn = v3_norm(v3_cross(v3_sub(p[1], p[0]), v3_sub(p[2], p[0])));
        if (o->u.tri.smooth)
            tri_obj(d, p[0], p[1], p[2], o->u.tri.n[0], o->u.tri.n[1], o->u.tri.n[2]);
        else
            tri_obj(d, p[0], p[1], p[2], fn, fn, fn);
        break;
    }
    default:
        break;
    }
    gl->End();
    end_object(d);
}

/* Spotlight exponent: tightness plus cos^e = 1/2 half way between radius and falloff. */
static double spot_exponent(const lz_light *l)
{
    double e = l->tightness;
    if (l->falloff_deg > l->radius_deg) {
        double mid = 0.5 * (l->radius_deg + l->falloff_deg) * PI / 180;
        double c = cos(mid);
        if (c > 0 && c < 1)
            e += log(0.5) / log(c);
    }
    return e < 0 ? 0 : e > 128 ? 128 : e;
}

static void set_light(const lz_gl *gl, int i, const lz_light *l, char *note, size_t notesize)
{
    GLenum L = (GLenum)(GL_LIGHT0 + i);
    GLfloat col[4] = {(GLfloat)l->colour.r, (GLfloat)l->colour.g, (GLfloat)l->colour.b, 1};
    GLfloat zero[4] = {0, 0, 0, 1};
    GLfloat amb[4] = {(GLfloat)l->ambient.r, (GLfloat)l->ambient.g, (GLfloat)l->ambient.b, 1};
    gl->Enable(L);
    gl->Lightfv(L, GL_AMBIENT, amb);
    gl->Lightfv(L, GL_DIFFUSE, col);
    /* shadowless lights give no highlights (section 5). */
    gl->Lightfv(L, GL_SPECULAR, l->shadowless ? zero : col);
    int parallel = l->parallel || l->kind == LZ_LIGHT_PARALLEL;
    if (parallel) {
        lz_vec3 to = v3_norm(v3_sub(l->pos, l->point_at));
        GLfloat pos[4] = {(GLfloat)to.x, (GLfloat)to.y, (GLfloat)to.z, 0};
        gl->Lightfv(L, GL_POSITION, pos);
    } else {
        GLfloat pos[4] = {(GLfloat)l->pos.x, (GLfloat)l->pos.y, (GLfloat)l->pos.z, 1};
        gl->Lightfv(L, GL_POSITION, pos);
    }
    /* parallel + spotlight means a spot factor of 1 everywhere (section 5). */
    if (l->kind == LZ_LIGHT_SPOT && !parallel) {
        lz_vec3 dir = v3_norm(v3_sub(l->point_at, l->pos));
        GLfloat sd[3] = {(GLfloat)dir.x, (GLfloat)dir.y, (GLfloat)dir.z};
        double cut = l->falloff_deg > l->radius_deg ? l->falloff_deg : l->radius_deg;
        gl->Lightfv(L, GL_SPOT_DIRECTION, sd);
        gl->Lightf(L, GL_SPOT_CUTOFF, (GLfloat)(cut > 90 ? 90 : cut));
        gl->Lightf(L, GL_SPOT_EXPONENT, (GLfloat)spot_exponent(l));
    } else {
        gl->Lightf(L, GL_SPOT_CUTOFF, 180);
        gl->Lightf(L, GL_SPOT_EXPONENT, 0);
    }
    double c0 = 1, c1 = 0, c2 = 0;
    if (l->atten_kind == 1) {
        c0 = 0;
        c2 = 1;
    } else if (l->atten_kind == 2) {
        c0 = l->c1;
        c1 = l->c2;
        c2 = l->c3;
    } else if (l->fade_power > 0 && fabs(l->fade_distance) > 1e-10) {
        /* 2/(1 + (d/fd)^p) = 1/(0.5 + 0.5 (d/fd)^p): exact for p = 1 and 2. */
        c0 = 0.5;
        if (l->fade_power < 1.5)
            c1 = 0.5 / fabs(l->fade_distance);
        else
            c2 = 0.5 / (l->fade_distance * l->fade_distance);
        if (l->fade_power != 1 && l->fade_power != 2 && note && !note[0])
            snprintf(note, notesize, "fade_power %g is drawn as %s", l->fade_power,
                     l->fade_power < 1.5 ? "1" : "2");
    }
    gl->Lightf(L, GL_CONSTANT_ATTENUATION, (GLfloat)c0);
    gl->Lightf(L, GL_LINEAR_ATTENUATION, (GLfloat)c1);
    gl->Lightf(L, GL_QUADRATIC_ATTENUATION, (GLfloat)c2);
}

static int is_transparent(const lz_object *o)
{
    const lz_pigment *p = &o->texture->pigment;
    int n = p->kind == LZ_PIGMENT_CHECKER ? 2 : 1;
    for (int i = 0; i < n; i++)
        if (p->colour[i].f != 0 || p->colour[i].t != 0)
            return 1;
    return 0;
}

typedef struct depth_key {
    double dist;
    const lz_object *o;
} depth_key;

static int farther_first(const void *a, const void *b)
{
    double da = ((const depth_key *)a)->dist, db = ((const depth_key *)b)->dist;
    return da > db ? -1 : da < db ? 1 : 0;
}

/* Transparent objects far to near; back faces, then front faces; multiply, then add. */
static int draw_transparent(drawer *d, const lz_scene *s, double scale)
{
    const lz_gl *gl = d->gl;
    size_t n = 0;
    depth_key *keys = malloc(s->nobjects * sizeof *keys);
    if (!keys)
        return 0;
    for (size_t i = 0; i < s->nobjects; i++) {
        const lz_object *o = s->objects[i];
        if ((o->flags & LZ_OBJ_NO_IMAGE) || !is_transparent(o))
            continue;
        keys[n].o = o;
        if (lz_bbox_is_bounded(o->bounds)) {
            lz_vec3 c = v3_scale(v3_add(o->bounds.lo, o->bounds.hi), 0.5);
            keys[n].dist = v3_len(v3_sub(c, d->eye));
        } else {
            keys[n].dist = HUGE_VAL; /* planes: behind everything bounded */
        }
        n++;
    }
    qsort(keys, n, sizeof *keys, farther_first);
    gl->DepthMask(GL_FALSE);
    gl->Enable(GL_BLEND);
    for (size_t i = 0; i < n; i++) {
        for (int face = -1; face <= 1; face += 2) {
            d->face = face;
            d->pass = 1;
            gl->Disable(GL_LIGHTING);
            gl->BlendFunc(GL_ZERO, GL_SRC_COLOR);
            draw_object(d, keys[i].o, scale);
            d->pass = 2;
            gl->Enable(GL_LIGHTING);
            gl->BlendFunc(GL_ONE, GL_ONE);
            draw_object(d, keys[i].o, scale);
        }
    }
    d->face = 0;
    d->pass = 0;
    gl->Disable(GL_BLEND);
    gl->DepthMask(GL_TRUE);
    free(keys);
    return 1;
}

static double bbox_dist(const lz_bbox *b, lz_vec3 p, double *farthest)
{
    double dx = fmax(fmax(b->lo.x - p.x, 0), p.x - b->hi.x);
    double dy = fmax(fmax(b->lo.y - p.y, 0), p.y - b->hi.y);
    double dz = fmax(fmax(b->lo.z - p.z, 0), p.z - b->hi.z);
    double fx = fmax(fabs(b->lo.x - p.x), fabs(b->hi.x - p.x));
    double fy = fmax(fabs(b->lo.y - p.y), fabs(b->hi.y - p.y));
    double fz = fmax(fabs(b->lo.z - p.z), fabs(b->hi.z - p.z));
    *farthest = sqrt(fx * fx + fy * fy + fz * fz);
    return sqrt(dx * dx + dy * dy + dz * dz);
}

int lz_gl_draw_scene(const lz_gl *gl, const lz_scene *s, const lz_camera *cam, int w, int h,
                     char *note, size_t notesize)
{
    if (note && notesize)
        note[0] = 0;
    drawer d;
    memset(&d, 0, sizeof d);
    d.gl = gl;
    d.eye = cam->location;
    d.lv = s->globals.language_version;
    /* Scene size and the nearest surface, for the near plane and the plane grids. */
    double scale = 0, nearest = HUGE_VAL;
    for (size_t i = 0; i < s->nobjects; i++) {
        const lz_object *o = s->objects[i];
        if (o->shape == LZ_SHAPE_PLANE) {
            lz_vec3 eo = o->has_xform ? lz_xform_inv_point(&o->xform, d.eye) : d.eye;
            double hgt = fabs(v3_dot(o->u.plane.normal, eo) - o->u.plane.d);
            if (o->has_xform) /* object-space distance; scale by the normal map */
                hgt /= fmax(1e-12, v3_len(lz_xform_normal(&o->xform, o->u.plane.normal)));
            nearest = fmin(nearest, hgt);
            continue;
        }
        double far;
        double dist = bbox_dist(&o->bounds, d.eye, &far);
        if (isfinite(far))
            scale = fmax(scale, far);
        nearest = fmin(nearest, dist);
    }
    if (!(scale > 0))
        scale = fmax(1, v3_len(cam->direction));
    /*
     * The near plane is in units of t, the multiple of `direction` (section
     * 1): a point at distance D has t >= D / |direction + x0 right + y0 up|.
     */
    double raylen = v3_len(cam->direction) + 0.5 * v3_len(cam->right) + 0.5 * v3_len(cam->up);
    double near = 0.9 * nearest / raylen;
    if (!(near >= 1e-3 * scale / raylen))
        near = 1e-3 * scale / raylen;
    double mv[16], pr[16];
    lz_gl_camera_matrices(cam, near, mv, pr);

    gl->Viewport(0, 0, w, h);
    const lz_colour *bg = &s->globals.background;
    gl->ClearColor((GLfloat)bg->r, (GLfloat)bg->g, (GLfloat)bg->b, 1);
    gl->ClearDepth(1);
    gl->DepthMask(GL_TRUE);
    gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl->Disable(GL_TEXTURE_2D);
    gl->Disable(GL_BLEND);
    gl->Enable(GL_DEPTH_TEST);
    gl->DepthFunc(GL_LESS);
    gl->Enable(GL_LIGHTING);
    gl->Enable(GL_NORMALIZE);
    gl->MatrixMode(GL_PROJECTION);
    gl->LoadMatrixd(pr);
    gl->MatrixMode(GL_MODELVIEW);
    gl->LoadMatrixd(mv);

    const lz_rgb *al = &s->globals.ambient_light;
    GLfloat amb[4] = {(GLfloat)al->r, (GLfloat)al->g, (GLfloat)al->b, 1};
    gl->LightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    gl->LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    gl->LightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    /* Highlights added after texturing: untinted by checker colours (section 2.1 step 5). */
    gl->LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    if (gl->TexImage3D)
        gl->GenTextures(1, &d.tex_name);
    /* Lights are given in world space: GL transforms them by the modelview now set. */
    for (int i = 0; i < 8; i++) {
        if ((size_t)i < s->nlights)
            set_light(gl, i, &s->lights[i], note, notesize);
        else
            gl->Disable((GLenum)(GL_LIGHT0 + i));
    }
    if (s->nlights > 8 && note && notesize)
        snprintf(note, notesize, "GL has 8 lights: %zu of the scene's %zu are not drawn",
                 s->nlights - 8, s->nlights);

    size_t ntrans = 0;
    for (size_t i = 0; i < s->nobjects; i++) {
        const lz_object *o = s->objects[i];
        if (o->flags & LZ_OBJ_NO_IMAGE)
            continue;
        if (is_transparent(o))
            ntrans++;
        else
            draw_object(&d, o, scale);
    }
    if (ntrans && !draw_transparent(&d, s, scale))
        return 0;
    if (d.tex_name)
        gl->DeleteTextures(1, &d.tex_name);
    gl->Disable(GL_LIGHTING);
    gl->Disable(GL_DEPTH_TEST);
    gl->Finish();
    return 1;
}

#else
typedef int lz_gldraw_absent; /* ISO C wants a declaration in every file */
#endif
