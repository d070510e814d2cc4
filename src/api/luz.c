/* SPDX-License-Identifier: MIT */
/*
 * luz.c - the public API (include/luz.h) over the internal modules.
 * Argument checks at this boundary are always on and return
 * LUZ_ERR_INVALID_ARG; nothing here prints, exits or aborts.
 */
#include "luz.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api/api.h"
#include "base/diag.h"
#include "geom/geom.h"
#include "image/image.h"
#include "parser/parser.h"
#include "preview/preview.h"
#include "scene/accel.h"
#include "scene/scene.h"
#include "shade/chapter.h"
#include "geom/chapter.h"
#include "geom/iso.h"
#include "trace/aov.h"
#include "trace/raytree.h"
#include "trace/trace.h"

struct luz_scene {
    lz_scene *s;
    lz_diag_list diags;
    char **texts;            /* printable form of each diagnostic, built on demand */
    size_t ntexts;
    lz_texture **materials;  /* material ids -> textures (with their interior) */
    lz_interior **material_interiors;
    size_t nmaterials, cap_materials;
    char error[1024];
};

struct luz_image {
    int w, h;
    float *px;
    float *layers[LUZ_LAYER_COUNT]; /* NULL unless the last render computed them */
    char camera[320];               /* the camera of the last render, for EXR headers */
    char error[512];
};

static void free_layers(luz_image *im)
{
    for (int k = 0; k < LUZ_LAYER_COUNT; k++) {
        free(im->layers[k]);
        im->layers[k] = NULL;
    }
}

const char *luz_version_string(void) { return LUZ_VERSION_STRING; }

const char *luz_status_string(luz_status st)
{
    switch (st) {
    case LUZ_OK: return "success";
    case LUZ_ERR_NOMEM: return "out of memory";
    case LUZ_ERR_INVALID_ARG: return "invalid argument";
    case LUZ_ERR_BAD_STATE: return "call not allowed in this state";
    case LUZ_ERR_IO: return "input/output error";
    case LUZ_ERR_PARSE: return "scene has errors";
    case LUZ_ERR_UNSUPPORTED: return "not supported";
    case LUZ_ERR_CANCELLED: return "cancelled";
    case LUZ_STATUS_COUNT: break;
    }
    return "unknown status";
}

luz_status lz_api_fail(luz_scene *sc, luz_status st, const char *fmt, ...)
{
    if (sc) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(sc->error, sizeof sc->error, fmt, ap);
        va_end(ap);
    }
    return st;
}

#define fail lz_api_fail

const lz_scene *lz_api_scene(const luz_scene *sc) { return sc ? sc->s : NULL; }

static void free_texts(luz_scene *sc)
{
    for (size_t i = 0; i < sc->ntexts; i++)
        free(sc->texts[i]);
    free(sc->texts);
    sc->texts = NULL;
    sc->ntexts = 0;
}

luz_scene *luz_scene_create(void)
{
    luz_scene *sc = calloc(1, sizeof *sc);
    if (!sc)
        return NULL;
    sc->s = lz_scene_new();
    if (!sc->s) {
        free(sc);
        return NULL;
    }
    lz_diag_init(&sc->diags);
    return sc;
}

void luz_scene_destroy(luz_scene *sc)
{
    if (!sc)
        return;
    lz_scene_free(sc->s);
    lz_diag_free(&sc->diags);
    free_texts(sc);
    free(sc->materials);
    free(sc->material_interiors);
    free(sc);
}

const char *luz_scene_last_error(const luz_scene *sc) { return sc ? sc->error : ""; }

size_t luz_scene_diagnostic_count(const luz_scene *sc) { return sc ? sc->diags.count : 0; }

luz_status luz_scene_diagnostic(const luz_scene *csc, size_t i, luz_diagnostic *out)
{
    luz_scene *sc = (luz_scene *)csc; /* the printable texts are a cache */
    if (!sc || !out || i >= sc->diags.count)
        return LUZ_ERR_INVALID_ARG;
    if (sc->ntexts != sc->diags.count) {
        free_texts(sc);
        sc->texts = calloc(sc->diags.count, sizeof *sc->texts);
        if (!sc->texts)
            return LUZ_ERR_NOMEM;
        sc->ntexts = sc->diags.count;
    }
    const lz_diag *g = &sc->diags.items[i];
    if (!sc->texts[i]) {
        size_t n = lz_diag_format(g, NULL, 0) + 1;
        sc->texts[i] = malloc(n);
        if (!sc->texts[i])
            return LUZ_ERR_NOMEM;
        lz_diag_format(g, sc->texts[i], n);
    }
    out->severity = g->severity;
    out->file = g->file;
    out->line = g->line;
    out->column = g->col;
    out->message = g->message;
    out->text = sc->texts[i];
    return LUZ_OK;
}

void luz_parse_options_init(luz_parse_options *opt)
{
    if (opt)
        memset(opt, 0, sizeof *opt);
}

/* After a failed load the scene is emptied but stays valid (luz.h). */
static void reset_scene(luz_scene *sc)
{
    lz_scene *fresh = lz_scene_new();
    if (fresh) {
        lz_scene_free(sc->s);
        sc->s = fresh;
    }
    sc->nmaterials = 0;
}

static int scene_is_empty(const luz_scene *sc)
{
    return sc->s->nobjects == 0 && sc->s->nlights == 0 && !sc->s->committed;
}

static luz_status after_parse(luz_scene *sc, luz_status st)
{
    if (st == LUZ_OK && sc->diags.errors == 0)
        return LUZ_OK;
    if (st == LUZ_OK)
        st = LUZ_ERR_PARSE;
    sc->error[0] = 0;
    for (size_t i = 0; i < sc->diags.count; i++) {
        if (sc->diags.items[i].severity == LUZ_SEVERITY_ERROR) {
            lz_diag_format(&sc->diags.items[i], sc->error, sizeof sc->error);
            break;
        }
    }
    if (!sc->error[0])
        snprintf(sc->error, sizeof sc->error, "%s", luz_status_string(st));
    reset_scene(sc);
    return st;
}

static void to_opts(const luz_parse_options *opt, lz_parse_opts *o)
{
    memset(o, 0, sizeof *o);
    if (opt) {
        o->include_dirs = opt->include_dirs;
        o->ninclude_dirs = opt->include_dir_count;
        o->no_system_includes = opt->no_system_includes;
        o->image_width = opt->image_width;
        o->image_height = opt->image_height;
    }
}

luz_status luz_scene_load_pov_file(luz_scene *sc, const char *path, const luz_parse_options *opt)
{
    if (!sc || !path)
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_load_pov_file: NULL argument");
    if (!scene_is_empty(sc))
        return fail(sc, LUZ_ERR_BAD_STATE, "luz_scene_load_pov_file: the scene is not empty");
    lz_parse_opts o;
    to_opts(opt, &o);
    return after_parse(sc, lz_parse_file(sc->s, path, &o, &sc->diags));
}

luz_status luz_scene_load_pov_string(luz_scene *sc, const char *text, const char *name,
                                     const luz_parse_options *opt)
{
    if (!sc || !text)
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_load_pov_string: NULL argument");
    if (!scene_is_empty(sc))
        return fail(sc, LUZ_ERR_BAD_STATE, "luz_scene_load_pov_string: the scene is not empty");
    lz_parse_opts o;
    to_opts(opt, &o);
    return after_parse(sc, lz_parse_string(sc->s, text, name ? name : "<string>", &o, &sc->diags));
}

/* ---- building by calls ---- */

static lz_vec3 V(luz_vec3 a) { return v3(a.x, a.y, a.z); }
static luz_vec3 LV(lz_vec3 a)
{
    luz_vec3 r = {a.x, a.y, a.z};
    return r;
}
static int finite3(luz_vec3 a) { return isfinite(a.x) && isfinite(a.y) && isfinite(a.z); }

static luz_status check_building(luz_scene *sc, const char *fn)
{
    if (!sc)
        return LUZ_ERR_INVALID_ARG;
    if (sc->s->committed)
        return fail(sc, LUZ_ERR_BAD_STATE, "%s: the scene is committed", fn);
    return LUZ_OK;
}

void luz_camera_desc_init(luz_camera_desc *d)
{
    if (!d)
        return;
    memset(d, 0, sizeof *d);
    d->direction.z = 1;
    d->right.x = 1.33;
    d->up.y = 1;
    d->sky.y = 1;
}

luz_status luz_scene_set_camera(luz_scene *sc, const luz_camera_desc *d)
{
    luz_status st = check_building(sc, "luz_scene_set_camera");
    if (st)
        return st;
    if (!d || !finite3(d->location) || !finite3(d->direction) || !finite3(d->right) ||
        !finite3(d->up) || !finite3(d->sky) || !finite3(d->look_at) || !isfinite(d->angle_deg) ||
        d->angle_deg < 0 || d->angle_deg >= 180)
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_set_camera: invalid camera");
    /* POV-Ray's modifier order (section 1): right, direction, angle, up, sky, location, look_at. */
    lz_camera c;
    c.right = V(d->right);
    c.direction = V(d->direction);
    c.up = V(d->up);
    c.location = V(d->location);
    if (d->angle_deg > 0) {
        double rl = v3_len(c.right);
        c.direction = v3_scale(v3_norm(c.direction),
                               rl / (2.0 * tan(d->angle_deg * 3.14159265358979323846 / 360.0)));
    }
    if (d->has_look_at) {
        double dl = v3_len(c.direction), ul = v3_len(c.up), rl = v3_len(c.right);
        double h = v3_dot(v3_cross(c.up, c.direction), c.right);
        lz_vec3 D = v3_norm(v3_sub(V(d->look_at), c.location));
        lz_vec3 R = v3_cross(V(d->sky), D);
        if (v3_len(R) > 1e-12) {
            R = v3_norm(R);
            c.right = v3_scale(R, h < 0 ? -rl : rl);
        }
        lz_vec3 U = v3_cross(D, v3_norm(c.right));
        if (h < 0)
            U = v3_neg(U);
        c.direction = v3_scale(D, dl);
        c.up = v3_scale(v3_norm(U), ul);
    }
    sc->s->camera = c;
    return LUZ_OK;
}

void luz_globals_desc_init(luz_globals_desc *d)
{
    if (!d)
        return;
    memset(d, 0, sizeof *d);
    d->max_trace_level = 5;
    d->adc_bailout = 1.0 / 255.0;
    d->ambient_light.r = d->ambient_light.g = d->ambient_light.b = 1;
}

luz_status luz_scene_set_globals(luz_scene *sc, const luz_globals_desc *d)
{
    luz_status st = check_building(sc, "luz_scene_set_globals");
    if (st)
        return st;
    if (!d || d->max_trace_level < 1 || !(d->adc_bailout >= 0))
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_set_globals: invalid settings");
    lz_globals *g = &sc->s->globals;
    g->max_trace_level = d->max_trace_level > 256 ? 256 : d->max_trace_level;
    g->adc_bailout = d->adc_bailout;
    g->ambient_light = rgb(d->ambient_light.r, d->ambient_light.g, d->ambient_light.b);
    g->background.r = d->background.r;
    g->background.g = d->background.g;
    g->background.b = d->background.b;
    return LUZ_OK;
}

void luz_material_desc_init(luz_material_desc *d)
{
    if (!d)
        return;
    memset(d, 0, sizeof *d);
    d->checker_scale = 1;
    d->ambient = 0.1;
    d->diffuse = 0.6;
    d->brilliance = 1;
    d->phong_size = 40;
    d->roughness = 0.05;
    d->ior = 1;
}

static lz_colour colour5(luz_color c, double f, double t)
{
    lz_colour r;
    r.r = lz_f32(c.r);
    r.g = lz_f32(c.g);
    r.b = lz_f32(c.b);
    r.f = lz_f32(f);
    r.t = lz_f32(t);
    return r;
}

luz_status luz_scene_add_material(luz_scene *sc, const luz_material_desc *d, int *id)
{
    luz_status st = check_building(sc, "luz_scene_add_material");
    if (st)
        return st;
    if (!d || !(d->roughness > 0) || !(d->ior > 0) || !(d->checker_scale != 0))
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_material: invalid material");
    if (sc->nmaterials == sc->cap_materials) {
        size_t ncap = sc->cap_materials ? sc->cap_materials * 2 : 8;
        lz_texture **t = realloc(sc->materials, ncap * sizeof *t);
        if (!t)
            return LUZ_ERR_NOMEM;
        sc->materials = t;
        lz_interior **i = realloc(sc->material_interiors, ncap * sizeof *i);
        if (!i)
            return LUZ_ERR_NOMEM;
        sc->material_interiors = i;
        sc->cap_materials = ncap;
    }
    lz_texture *t = lz_scene_new_texture(sc->s);
    lz_interior *in = lz_scene_new_interior(sc->s);
    if (!t || !in)
        return LUZ_ERR_NOMEM;
    t->pigment.colour[0] = colour5(d->color, d->filter, d->transmit);
    if (d->checker) {
        t->pigment.kind = LZ_PIGMENT_CHECKER;
        t->pigment.colour[1] = colour5(d->color2, d->filter, d->transmit);
        double k = d->checker_scale;
        lz_xform_scale(v3(k, k, k), &t->pigment.pattern);
    }
    lz_finish *f = &t->finish;
    f->ambient = rgb(d->ambient, d->ambient, d->ambient);
    f->emission = rgb(d->emission, d->emission, d->emission);
    f->diffuse = d->diffuse;
    f->brilliance = d->brilliance;
    f->phong = d->phong;
    f->phong_size = d->phong_size;
    f->specular = d->specular;
    f->roughness_exp = 1.0 / d->roughness;
    f->metallic = d->metallic;
    f->refl_max = rgb(d->reflection.r, d->reflection.g, d->reflection.b);
    f->refl_min = d->reflection_fresnel ? rgb(0, 0, 0) : f->refl_max;
    f->refl_fresnel = d->reflection_fresnel;
    f->conserve_energy = d->conserve_energy;
    /* The chapter's models (luz-only). */
    if ((int)d->specular_model < 0 || d->specular_model >= LUZ_SPECULAR_MODEL_COUNT)
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_material: unknown specular model");
    f->specular_model = (lz_specular_model)d->specular_model; /* same order as LZ_SPECULAR_* */
    f->ks = d->ks;
    f->kn = d->kn;
    if (d->blinn_half_angle_deg > 0) {
        if (!(d->blinn_half_angle_deg < 90))
            return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_material: half angle >= 90");
        /* n = -ln 2 / ln(cos beta): the highlight falls to half at beta */
        f->kn = -log(2.0) / log(cos(d->blinn_half_angle_deg * 3.14159265358979323846 / 180.0));
    }
    f->ks_rule = d->ks_rule;
    f->ks_fresnel = d->ks_fresnel;
    f->ks_fresnel_ior = d->ks_fresnel_ior;
    f->fresnel_split = d->fresnel_split;
    f->conductor = d->conductor;
    f->cond_n = rgb(d->cond_n.r, d->cond_n.g, d->cond_n.b);
    f->cond_k = rgb(d->cond_k.r, d->cond_k.g, d->cond_k.b);
    lz_chapter_finish_resolve(f);
    in->ior = d->ior;
    sc->materials[sc->nmaterials] = t;
    sc->material_interiors[sc->nmaterials] = in;
    if (id)
        *id = (int)sc->nmaterials;
    sc->nmaterials++;
    return LUZ_OK;
}

static luz_status add_object(luz_scene *sc, lz_object *o, int material, int *id, const char *fn)
{
    luz_status st = check_building(sc, fn);
    if (st)
        return st;
    if (material < 0 || (size_t)material >= sc->nmaterials)
        return fail(sc, LUZ_ERR_INVALID_ARG, "%s: no material %d", fn, material);
    /* Each object owns a texture, so transforming one never moves another's pattern. */
    lz_texture *t = lz_scene_new_texture(sc->s);
    lz_interior *in = lz_scene_new_interior(sc->s);
    if (!t || !in)
        return LUZ_ERR_NOMEM;
    *t = *sc->materials[material];
    *in = *sc->material_interiors[material];
    o->texture = t;
    o->interior = in;
    int k = lz_scene_add_object(sc->s, o);
    if (k < 0)
        return LUZ_ERR_NOMEM;
    if (id)
        *id = k;
    return LUZ_OK;
}

luz_status luz_scene_add_sphere(luz_scene *sc, luz_vec3 c, double r, int material, int *id)
{
    if (!finite3(c) || !(r > 0) || !isfinite(r))
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_sphere: invalid sphere");
    lz_object o;
    memset(&o, 0, sizeof o);
    o.shape = LZ_SHAPE_SPHERE;
    o.u.sphere.centre = V(c);
    o.u.sphere.radius = r;
    return add_object(sc, &o, material, id, "luz_scene_add_sphere");
}

luz_status luz_scene_add_plane(luz_scene *sc, luz_vec3 n, double d, int material, int *id)
{
    double l = sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (!finite3(n) || !(l > 0) || !isfinite(d))
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_plane: invalid plane");
    lz_object o;
    memset(&o, 0, sizeof o);
    o.shape = LZ_SHAPE_PLANE;
    o.u.plane.normal = v3_scale(V(n), 1.0 / l);
    o.u.plane.d = d;
    return add_object(sc, &o, material, id, "luz_scene_add_plane");
}

luz_status luz_scene_add_box(luz_scene *sc, luz_vec3 a, luz_vec3 b, int material, int *id)
{
    if (!finite3(a) || !finite3(b))
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_box: invalid box");
    lz_object o;
    memset(&o, 0, sizeof o);
    o.shape = LZ_SHAPE_BOX;
    o.u.box.lo = v3_min(V(a), V(b));
    o.u.box.hi = v3_max(V(a), V(b));
    return add_object(sc, &o, material, id, "luz_scene_add_box");
}

luz_status luz_scene_add_torus(luz_scene *sc, double major, double minor, int material, int *id)
{
    if (!(major >= 0) || !(minor > 0) || !isfinite(major) || !isfinite(minor))
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_torus: invalid radii");
    lz_object o;
    memset(&o, 0, sizeof o);
    o.shape = LZ_SHAPE_TORUS;
    o.u.torus.major = major;
    o.u.torus.minor = minor;
    return add_object(sc, &o, material, id, "luz_scene_add_torus");
}

void luz_isosurface_desc_init(luz_isosurface_desc *d)
{
    if (!d)
        return;
    memset(d, 0, sizeof *d);
    d->container = LUZ_CONTAINER_BOX;
    d->box_lo.x = d->box_lo.y = d->box_lo.z = -1;
    d->box_hi.x = d->box_hi.y = d->box_hi.z = 1;
    d->radius = 1;
    d->accuracy = 0.001;
    d->max_gradient = 1.1;
    d->max_trace = 1;
}

luz_status luz_scene_add_isosurface(luz_scene *sc, const luz_isosurface_desc *d, int material,
                                    int *id)
{
    luz_status st = check_building(sc, "luz_scene_add_isosurface");
    if (st)
        return st;
    if (!d || !d->function || (int)d->container < 0 || d->container >= LUZ_CONTAINER_COUNT ||
        !finite3(d->box_lo) || !finite3(d->box_hi) || !finite3(d->centre) ||
        !(d->radius > 0) || !(d->accuracy > 0) || !(d->max_gradient > 0) ||
        !isfinite(d->threshold) || d->max_trace < 1 || d->max_trace > 4)
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_isosurface: invalid description");
    lz_fn *fn = lz_scene_alloc(sc->s, sizeof *fn);
    lz_iso *iso = lz_scene_alloc(sc->s, sizeof *iso);
    if (!fn || !iso)
        return LUZ_ERR_NOMEM;
    fn->callback = d->function;
    fn->user = d->user;
    iso->fn = fn;
    iso->container = d->container == LUZ_CONTAINER_SPHERE;
    iso->lo = v3_min(V(d->box_lo), V(d->box_hi));
    iso->hi = v3_max(V(d->box_lo), V(d->box_hi));
    iso->centre = V(d->centre);
    iso->radius = d->radius;
    iso->threshold = d->threshold;
    iso->accuracy = d->accuracy;
    iso->max_gradient = d->max_gradient;
    iso->open = d->open;
    iso->max_trace = d->max_trace;
    lz_object o;
    memset(&o, 0, sizeof o);
    o.shape = LZ_SHAPE_ISOSURFACE;
    o.u.iso.iso = iso;
    return add_object(sc, &o, material, id, "luz_scene_add_isosurface");
}

luz_status luz_scene_add_triangle(luz_scene *sc, luz_vec3 p1, luz_vec3 p2, luz_vec3 p3,
                                  int material, int *id)
{
    if (!finite3(p1) || !finite3(p2) || !finite3(p3))
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_triangle: invalid triangle");
    lz_object o;
    memset(&o, 0, sizeof o);
    o.shape = LZ_SHAPE_TRIANGLE;
    o.u.tri.p[0] = V(p1);
    o.u.tri.p[1] = V(p2);
    o.u.tri.p[2] = V(p3);
    return add_object(sc, &o, material, id, "luz_scene_add_triangle");
}

luz_status luz_scene_add_mesh(luz_scene *sc, const float *v, size_t nv, const uint32_t *idx,
                              size_t nt, const float *normals, int material, int *id)
{
    luz_status st = check_building(sc, "luz_scene_add_mesh");
    if (st)
        return st;
    if (!v || !idx || nv == 0 || nt == 0 || nv > UINT32_MAX / 3 || nt > UINT32_MAX / 3)
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_mesh: invalid arrays");
    for (size_t i = 0; i < 3 * nv; i++)
        if (!isfinite(v[i]) || (normals && !isfinite(normals[i])))
            return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_mesh: vertex %zu is not finite",
                        i / 3);
    for (size_t i = 0; i < 3 * nt; i++)
        if (idx[i] >= nv)
            return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_mesh: index %u out of range",
                        (unsigned)idx[i]);
    lz_mesh *m = lz_scene_new_mesh(sc->s);
    if (!m)
        return LUZ_ERR_NOMEM;
    m->nverts = (uint32_t)nv;
    m->ntris = (uint32_t)nt;
    m->verts = malloc(nv * 3 * sizeof(float));
    m->tris = malloc(nt * 3 * sizeof(uint32_t));
    m->flat = calloc(nt, 1);
    if (!m->verts || !m->tris || !m->flat)
        return LUZ_ERR_NOMEM;
    memcpy(m->verts, v, nv * 3 * sizeof(float));
    memcpy(m->tris, idx, nt * 3 * sizeof(uint32_t));
    if (normals) {
        m->nnormals = (uint32_t)nv;
        m->normals = malloc(nv * 3 * sizeof(float));
        m->ntris_idx = malloc(nt * 3 * sizeof(uint32_t));
        if (!m->normals || !m->ntris_idx)
            return LUZ_ERR_NOMEM;
        for (size_t i = 0; i < nv; i++) {
            lz_vec3 n = v3_norm(v3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]));
            m->normals[3 * i] = (float)n.x;
            m->normals[3 * i + 1] = (float)n.y;
            m->normals[3 * i + 2] = (float)n.z;
        }
        memcpy(m->ntris_idx, idx, nt * 3 * sizeof(uint32_t));
    }
    for (size_t i = 0; i < nt; i++) {
        if (!normals) {
            m->flat[i] = 1;
            continue;
        }
        const uint32_t *t = &idx[3 * i];
        m->flat[i] = memcmp(&m->normals[3 * t[0]], &m->normals[3 * t[1]], 3 * sizeof(float)) == 0 &&
                     memcmp(&m->normals[3 * t[0]], &m->normals[3 * t[2]], 3 * sizeof(float)) == 0;
    }
    lz_object o;
    memset(&o, 0, sizeof o);
    o.shape = LZ_SHAPE_MESH;
    o.u.mesh.mesh = m;
    m->refcount = 1;
    return add_object(sc, &o, material, id, "luz_scene_add_mesh");
}

struct lz_diag_list *lz_api_diags(luz_scene *sc) { return &sc->diags; }

luz_status lz_api_fail_diag(luz_scene *sc, luz_status st, const char *what)
{
    for (size_t i = 0; i < sc->diags.count; i++) {
        if (sc->diags.items[i].severity == LUZ_SEVERITY_ERROR) {
            lz_diag_format(&sc->diags.items[i], sc->error, sizeof sc->error);
            return st;
        }
    }
    return fail(sc, st, "%s: %s", what, luz_status_string(st));
}

luz_status lz_api_add_loaded_mesh(luz_scene *sc, lz_mesh *src, int material, int *id)
{
    luz_status st = check_building(sc, "luz_scene_add_mesh");
    if (st)
        return st;
    lz_mesh *m = lz_scene_new_mesh(sc->s);
    if (!m)
        return LUZ_ERR_NOMEM;
    *m = *src;
    m->accel = NULL;
    m->refcount = 1;
    src->verts = src->normals = NULL;
    src->tris = src->ntris_idx = NULL;
    src->flat = NULL;
    lz_object o;
    memset(&o, 0, sizeof o);
    o.shape = LZ_SHAPE_MESH;
    o.u.mesh.mesh = m;
    return add_object(sc, &o, material, id, "luz_scene_add_mesh");
}

static lz_xform to_xform(luz_transform t, int *ok)
{
    lz_xform x;
    memset(&x, 0, sizeof x); /* a singular matrix leaves no inverse */
    *ok = lz_xform_matrix(t.m, &x);
    return x;
}

static luz_transform from_xform(const lz_xform *x)
{
    luz_transform t;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            t.m[j * 3 + i] = x->m[i][j];
        t.m[9 + i] = x->m[i][3];
    }
    return t;
}

luz_transform luz_transform_identity(void)
{
    lz_xform x = lz_xform_identity();
    return from_xform(&x);
}

luz_transform luz_transform_translate(luz_vec3 v)
{
    lz_xform x = lz_xform_translate(V(v));
    return from_xform(&x);
}

luz_transform luz_transform_scale(luz_vec3 s)
{
    luz_transform t = luz_transform_identity();
    t.m[0] = s.x;
    t.m[4] = s.y;
    t.m[8] = s.z;
    return t;
}

luz_transform luz_transform_rotate(luz_vec3 deg)
{
    lz_xform x = lz_xform_rotate(V(deg));
    return from_xform(&x);
}

luz_transform luz_transform_then(luz_transform a, luz_transform b)
{
    /* Only the forward maps are composed, so a singular a or b is fine here;
       luz_scene_transform_object refuses a singular result. */
    int ok;
    lz_xform xa = to_xform(a, &ok), xb = to_xform(b, &ok);
    lz_xform c = lz_xform_then(&xa, &xb);
    return from_xform(&c);
}

luz_status luz_scene_transform_object(luz_scene *sc, int object, luz_transform t)
{
    luz_status st = check_building(sc, "luz_scene_transform_object");
    if (st)
        return st;
    if (object < 0 || (size_t)object >= sc->s->nobjects)
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_transform_object: no object %d", object);
    for (int i = 0; i < 12; i++)
        if (!isfinite(t.m[i]))
            return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_transform_object: not finite");
    int ok;
    lz_xform x = to_xform(t, &ok);
    if (!ok)
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_transform_object: singular transform");
    lz_object *o = sc->s->objects[object];
    o->xform = o->has_xform ? lz_xform_then(&o->xform, &x) : x;
    o->has_xform = 1;
    o->texture->pigment.pattern = lz_xform_then(&o->texture->pigment.pattern, &x);
    return LUZ_OK;
}

void luz_light_desc_init(luz_light_desc *d)
{
    if (!d)
        return;
    memset(d, 0, sizeof *d);
    d->color.r = d->color.g = d->color.b = 1;
    d->point_at.z = 1;
    d->radius_deg = 30;
    d->falloff_deg = 45;
    d->area_n1 = d->area_n2 = 1;
    d->adaptive = 100;
}

luz_status luz_scene_add_light(luz_scene *sc, const luz_light_desc *d, int *id)
{
    luz_status st = check_building(sc, "luz_scene_add_light");
    if (st)
        return st;
    if (!d || !finite3(d->position) || !finite3(d->point_at) || d->area_n1 < 1 ||
        d->area_n2 < 1 || d->kind < 0 || d->kind >= LUZ_LIGHT_KIND_COUNT)
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_light: invalid light");
    lz_light l;
    lz_light_default(&l);
    l.kind = d->kind == LUZ_LIGHT_SPOT ? LZ_LIGHT_SPOT
             : d->kind == LUZ_LIGHT_PARALLEL ? LZ_LIGHT_PARALLEL
                                              : LZ_LIGHT_POINT;
    l.parallel = d->kind == LUZ_LIGHT_PARALLEL;
    l.pos = V(d->position);
    l.colour = rgb(lz_f32(d->color.r), lz_f32(d->color.g), lz_f32(d->color.b));
    l.point_at = V(d->point_at);
    l.radius_deg = d->radius_deg;
    l.falloff_deg = d->falloff_deg;
    l.tightness = d->tightness;
    l.fade_distance = d->fade_distance;
    l.fade_power = d->fade_power;
    l.shadowless = d->shadowless;
    if (d->area_n1 * d->area_n2 > 1) {
        l.area = 1;
        l.axis1 = V(d->area_axis1);
        l.axis2 = V(d->area_axis2);
        l.n1 = d->area_n1;
        l.n2 = d->area_n2;
        l.adaptive = d->adaptive;
        l.circular = d->circular;
        l.orient = d->orient;
    }
    /* The chapter's light models (luz-only), as the parser sets them. */
    if ((int)d->attenuation < 0 || d->attenuation >= LUZ_ATTEN_COUNT || d->area_samples < 0 ||
        d->spot_cutoff_deg < 0 || d->spot_cutoff_deg > 90)
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_add_light: invalid chapter model");
    l.ambient = rgb(d->ambient.r, d->ambient.g, d->ambient.b);
    l.atten_kind = d->attenuation;
    l.c1 = d->c1;
    l.c2 = d->c2;
    l.c3 = d->c3;
    if (d->chapter_spot) {
        l.chapter_spot = 1;
        l.spot_exponent = d->spot_exponent;
        l.spot_cutoff_deg = d->spot_cutoff_deg > 0 ? d->spot_cutoff_deg : 90.0;
        l.kind = l.parallel ? LZ_LIGHT_PARALLEL : LZ_LIGHT_POINT;
    }
    if (d->distant) {
        l.distant = 1;
        l.parallel = 1;
        l.kind = LZ_LIGHT_PARALLEL;
        l.atten_kind = 0;
        l.fade_power = 0;
        l.area = 0;
    }
    l.area_samples = l.area ? d->area_samples : 0;
    l.area_seed = d->area_seed;
    int k = lz_scene_add_light(sc->s, &l);
    if (k < 0)
        return LUZ_ERR_NOMEM;
    if (id)
        *id = k;
    return LUZ_OK;
}

luz_status luz_scene_set_tonalization(luz_scene *sc, int object, luz_tonalization mode,
                                      double crease_deg)
{
    luz_status st = check_building(sc, "luz_scene_set_tonalization");
    if (st)
        return st;
    if (object < 0 || (size_t)object >= sc->s->nobjects ||
        sc->s->objects[object]->shape != LZ_SHAPE_MESH)
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_set_tonalization: %d is not a mesh", object);
    if ((int)mode < 0 || mode >= LUZ_TONAL_COUNT || !(crease_deg >= 0 && crease_deg <= 180))
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_set_tonalization: invalid mode or angle");
    lz_mesh *m = sc->s->objects[object]->u.mesh.mesh;
    m->tonal = (int)mode; /* LUZ_TONAL_* and LZ_TONAL_* share their order */
    m->crease_deg = crease_deg > 0 ? crease_deg : LZ_CHAPTER_CREASE_DEFAULT;
    if ((mode == LUZ_TONAL_GOURAUD || mode == LUZ_TONAL_PHONG) && !(m->normals && m->ntris_idx) &&
        !lz_chapter_mesh_normals(m, m->crease_deg))
        return fail(sc, LUZ_ERR_NOMEM, "luz_scene_set_tonalization: out of memory");
    return LUZ_OK;
}

luz_status luz_scene_commit(luz_scene *sc)
{
    if (!sc)
        return LUZ_ERR_INVALID_ARG;
    if (!lz_scene_commit(sc->s, 0))
        return fail(sc, LUZ_ERR_NOMEM, "luz_scene_commit: out of memory");
    return LUZ_OK;
}

/* ---- images ---- */

luz_image *luz_image_create(int w, int h)
{
    if (w <= 0 || h <= 0 || (size_t)w > ((size_t)1 << 28) / (size_t)h)
        return NULL;
    luz_image *im = calloc(1, sizeof *im);
    if (!im)
        return NULL;
    im->px = calloc((size_t)w * (size_t)h * 3, sizeof(float));
    if (!im->px) {
        free(im);
        return NULL;
    }
    im->w = w;
    im->h = h;
    return im;
}

void luz_image_destroy(luz_image *im)
{
    if (!im)
        return;
    free_layers(im);
    free(im->px);
    free(im);
}

int luz_image_width(const luz_image *im) { return im ? im->w : 0; }
int luz_image_height(const luz_image *im) { return im ? im->h : 0; }
float *luz_image_pixels(luz_image *im) { return im ? im->px : NULL; }
const char *luz_image_last_error(const luz_image *im) { return im ? im->error : ""; }

void luz_write_options_init(luz_write_options *opt)
{
    if (opt) {
        memset(opt, 0, sizeof *opt);
        opt->bits = 0; /* the format's default: 8 for PNG/PPM, float for PFM, half for EXR */
        opt->exr_compression = LUZ_EXR_ZIP;
    }
}

const char *luz_layer_name(luz_layer layer)
{
    if ((int)layer < 0 || layer >= LUZ_LAYER_COUNT)
        return NULL;
    return lz_aov_name((lz_aov)layer);
}

const float *luz_image_layer(const luz_image *im, luz_layer layer, int *channels)
{
    if (!im || (int)layer < 0 || layer >= LUZ_LAYER_COUNT || !im->layers[layer])
        return NULL;
    if (channels)
        *channels = lz_aov_channels((lz_aov)layer);
    return im->layers[layer];
}

static luz_status write_exr(luz_image *im, const char *path, const luz_write_options *o)
{
    if (o->bits != 0 && o->bits != 16 && o->bits != 32) {
        snprintf(im->error, sizeof im->error,
                 "%s: EXR stores half (16) or float (32) values, not %d bits", path, o->bits);
        return LUZ_ERR_INVALID_ARG;
    }
    if ((int)o->exr_compression < 0 || o->exr_compression >= LUZ_EXR_COMPRESSION_COUNT) {
        snprintf(im->error, sizeof im->error, "%s: unknown EXR compression", path);
        return LUZ_ERR_INVALID_ARG;
    }
    lz_exr_layer layers[LUZ_LAYER_COUNT];
    static const char *const xyz[3] = {"X", "Y", "Z"};
    static const char *const id[1] = {"id"};
    int n = 0;
    for (int k = 0; k < LUZ_LAYER_COUNT; k++) {
        if (!(o->exr_layers & (1u << k)))
            continue;
        if (!im->layers[k]) {
            snprintf(im->error, sizeof im->error,
                     "%s: the layer '%s' was not computed by the render", path,
                     lz_aov_name((lz_aov)k));
            return LUZ_ERR_INVALID_ARG;
        }
        layers[n].name = lz_aov_name((lz_aov)k);
        layers[n].channels = lz_aov_channels((lz_aov)k);
        layers[n].channel_names = k == LUZ_LAYER_NORMAL ? xyz : k == LUZ_LAYER_OBJECT ? id : NULL;
        layers[n].data = im->layers[k];
        n++;
    }
    const char *names[2] = {"luz_version", "luz_camera"};
    const char *values[2] = {LUZ_VERSION_STRING, im->camera};
    lz_exr_options eo;
    lz_exr_options_init(&eo);
    eo.full_float = o->bits == 32;
    eo.compression = o->exr_compression == LUZ_EXR_PIZ    ? LZ_EXR_PIZ
                     : o->exr_compression == LUZ_EXR_NONE ? LZ_EXR_NONE
                                                          : LZ_EXR_ZIP;
    eo.layers = layers;
    eo.nlayers = n;
    eo.attr_names = names;
    eo.attr_values = values;
    eo.nattrs = im->camera[0] ? 2 : 1;
    return lz_image_write_exr(im->px, im->w, im->h, path, &eo, im->error, sizeof im->error);
}

luz_status luz_image_write(luz_image *im, const char *path, const luz_write_options *opt)
{
    if (!im || !path)
        return LUZ_ERR_INVALID_ARG;
    luz_write_options o;
    luz_write_options_init(&o);
    if (opt)
        o = *opt;
    im->error[0] = 0;
    if (lz_image_format_of(path) == LZ_FORMAT_EXR && lz_image_have_exr())
        return write_exr(im, path, &o);
    if (o.exr_layers) {
        snprintf(im->error, sizeof im->error, "%s: extra layers can only be written to .exr",
                 path);
        return LUZ_ERR_INVALID_ARG;
    }
    return lz_image_write(im->px, im->w, im->h, path, o.bits, o.linear, im->error,
                          sizeof im->error);
}

/* ---- rendering ---- */

void luz_render_options_init(luz_render_options *o)
{
    if (!o)
        return;
    memset(o, 0, sizeof *o);
    o->width = 640;
    o->height = 480;
    o->aa_threshold = 0.3;
    o->aa_depth = 3;
    o->jitter = 1;
}

static luz_status to_params(luz_scene *sc, const luz_render_options *opt, lz_render_params *p)
{
    luz_render_options o;
    luz_render_options_init(&o);
    if (opt)
        o = *opt;
    if (o.width <= 0 || o.height <= 0 || o.width > 65535 || o.height > 65535)
        return fail(sc, LUZ_ERR_INVALID_ARG, "invalid image size %dx%d", o.width, o.height);
    if (o.threads < 0 || o.aa_depth < 1 || o.aa_depth > 9 || !(o.aa_threshold >= 0))
        return fail(sc, LUZ_ERR_INVALID_ARG, "invalid render options");
    memset(p, 0, sizeof *p);
    p->width = o.width;
    p->height = o.height;
    p->threads = o.threads;
    p->antialias = o.antialias;
    p->aa_threshold = o.aa_threshold;
    p->aa_depth = o.aa_depth;
    p->jitter = o.jitter;
    p->progress = o.progress;
    p->user = o.progress_user;
    return LUZ_OK;
}

static luz_status ensure_committed(luz_scene *sc)
{
    if (!sc)
        return LUZ_ERR_INVALID_ARG;
    if (!sc->s->committed)
        return luz_scene_commit(sc);
    return LUZ_OK;
}

luz_status lz_api_prepare(luz_scene *sc, const luz_render_options *opt, luz_image *im,
                          lz_render_params *p)
{
    if (!sc || !im)
        return fail(sc, LUZ_ERR_INVALID_ARG, "NULL scene or image");
    luz_status st = ensure_committed(sc);
    if (st)
        return st;
    if ((st = to_params(sc, opt, p)))
        return st;
    if (im->w != p->width || im->h != p->height) {
        float *px = calloc((size_t)p->width * (size_t)p->height * 3, sizeof(float));
        if (!px)
            return fail(sc, LUZ_ERR_NOMEM, "out of memory for a %dx%d image", p->width,
                        p->height);
        free(im->px);
        im->px = px;
        im->w = p->width;
        im->h = p->height;
    }
    return LUZ_OK;
}

luz_status luz_render(luz_scene *sc, const luz_render_options *opt, luz_image *im)
{
    lz_render_params p;
    luz_status st = lz_api_prepare(sc, opt, im, &p);
    if (st)
        return st;
    free_layers(im);
    st = lz_render(sc->s, &p, im->px);
    if (st == LUZ_ERR_CANCELLED)
        return fail(sc, st, "render cancelled");
    if (st)
        return fail(sc, st, "render failed: %s", luz_status_string(st));
    const lz_camera *c = &sc->s->camera;
    snprintf(im->camera, sizeof im->camera,
             "location <%.9g, %.9g, %.9g> direction <%.9g, %.9g, %.9g> right <%.9g, %.9g, %.9g> "
             "up <%.9g, %.9g, %.9g>",
             c->location.x, c->location.y, c->location.z, c->direction.x, c->direction.y,
             c->direction.z, c->right.x, c->right.y, c->right.z, c->up.x, c->up.y, c->up.z);
    unsigned mask = opt ? opt->layers & ((1u << LUZ_LAYER_COUNT) - 1) : 0;
    if (mask) {
        size_t npx = (size_t)p.width * (size_t)p.height;
        for (int k = 0; k < LUZ_LAYER_COUNT; k++) {
            if (!(mask & (1u << k)))
                continue;
            im->layers[k] = malloc(npx * (size_t)lz_aov_channels((lz_aov)k) * sizeof(float));
            if (!im->layers[k]) {
                free_layers(im);
                return fail(sc, LUZ_ERR_NOMEM, "out of memory for the image layers");
            }
        }
        st = lz_render_aovs(sc->s, p.width, p.height, mask, im->layers);
        if (st) {
            free_layers(im);
            return fail(sc, st, "render failed: %s", luz_status_string(st));
        }
    }
    return LUZ_OK;
}

/* The checks and set-up the single-ray calls share: a committed scene, a unit direction. */
static luz_status single_ray(luz_scene *sc, luz_vec3 o, luz_vec3 d, int have_out, const char *fn,
                             lz_ray *r)
{
    if (!sc || !have_out || !finite3(o) || !finite3(d))
        return fail(sc, LUZ_ERR_INVALID_ARG, "%s: invalid ray", fn);
    luz_status st = ensure_committed(sc);
    if (st)
        return st;
    r->o = V(o);
    r->d = v3_norm(V(d));
    if (v3_len(r->d) == 0)
        return fail(sc, LUZ_ERR_INVALID_ARG, "%s: zero direction", fn);
    return LUZ_OK;
}

luz_status luz_scene_intersect(luz_scene *sc, luz_vec3 o, luz_vec3 d, luz_hit *out)
{
    lz_ray r;
    luz_status st = single_ray(sc, o, d, out != NULL, "luz_scene_intersect", &r);
    if (st)
        return st;
    memset(out, 0, sizeof *out);
    lz_hit h;
    if (!lz_scene_closest(sc->s, &r, LZ_MIN_ISECT_DEPTH, HUGE_VAL, 0, &h))
        return LUZ_OK;
    lz_vec3 ng, ns;
    lz_geom_normal(&h, &r, &ng, &ns);
    if (h.obj->flags & LZ_OBJ_INVERSE)
        ns = v3_neg(ns);
    if (v3_dot(ns, r.d) > 0)
        ns = v3_neg(ns); /* facing the ray, as the tracer shades (section 2.0) */
    out->hit = 1;
    out->t = h.t;
    out->object = h.obj->id;
    out->point = LV(v3_madd(r.o, r.d, h.t));
    out->normal = LV(ns);
    return LUZ_OK;
}

luz_status luz_scene_trace(luz_scene *sc, luz_vec3 o, luz_vec3 d, luz_color *out)
{
    lz_ray r;
    luz_status st = single_ray(sc, o, d, out != NULL, "luz_scene_trace", &r);
    if (st)
        return st;
    lz_rgb c = lz_trace_primary(sc->s, &r);
    out->r = c.r;
    out->g = c.g;
    out->b = c.b;
    return LUZ_OK;
}

luz_status luz_scene_explain_pixel(luz_scene *sc, const luz_render_options *opt, int x, int y,
                                   luz_text_fn write, void *user)
{
    if (!sc || !write)
        return fail(sc, LUZ_ERR_INVALID_ARG, "luz_scene_explain_pixel: NULL argument");
    luz_status st = ensure_committed(sc);
    if (st)
        return st;
    lz_render_params p;
    if ((st = to_params(sc, opt, &p)))
        return st;
    if (x < 0 || y < 0 || x >= p.width || y >= p.height)
        return fail(sc, LUZ_ERR_INVALID_ARG, "pixel %d,%d is outside the %dx%d image", x, y,
                    p.width, p.height);
    return lz_explain_pixel(sc->s, &p, x, y, write, user);
}
