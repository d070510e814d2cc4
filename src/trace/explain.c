/* SPDX-License-Identifier: MIT */
/*
 * explain.c - recording and printing one pixel's ray tree (--explain).
 *
 * This is the only part of trace/ that allocates per ray, and it runs only
 * for the one pixel being explained.  The printed tree gives, for every
 * node: its level, kind (primary / reflected / refracted, with straight-
 * through and total-internal-reflection nodes labelled), the object (shape,
 * source position and id), distance, point and normal, the local terms
 * (ambient + emission, and per light the diffuse and highlight colours and
 * the shadow factor), the weights of its children and the colour it returns.
 */
#include "trace/explain.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int lz_ex_node_new(lz_explain *ex, lz_ray_kind kind, int level, double weight, const lz_ray *r)
{
    if (ex->n == ex->cap) {
        int ncap = ex->cap ? ex->cap * 2 : 16;
        lz_ex_node *n = realloc(ex->nodes, (size_t)ncap * sizeof *n);
        if (!n) {
            ex->oom = 1;
            return -1;
        }
        ex->nodes = n;
        ex->cap = ncap;
    }
    lz_ex_node *e = &ex->nodes[ex->n];
    memset(e, 0, sizeof *e);
    e->parent = ex->cur;
    e->kind = kind;
    e->level = level;
    e->weight = weight;
    e->ray = *r;
    e->first_light = ex->nl;
    return ex->n++;
}

lz_ex_light *lz_ex_light_new(lz_explain *ex, int node)
{
    (void)node;
    if (ex->nl == ex->capl) {
        int ncap = ex->capl ? ex->capl * 2 : 16;
        lz_ex_light *n = realloc(ex->lights, (size_t)ncap * sizeof *n);
        if (!n) {
            ex->oom = 1;
            return NULL;
        }
        ex->lights = n;
        ex->capl = ncap;
    }
    lz_ex_light *l = &ex->lights[ex->nl++];
    memset(l, 0, sizeof *l);
    return l;
}

void lz_ex_free(lz_explain *ex)
{
    free(ex->nodes);
    free(ex->lights);
    memset(ex, 0, sizeof *ex);
}

/* ---- printing ---- */

typedef struct out {
    void (*write)(void *user, const char *text);
    void *user;
    int indent;
} out;

static void line(out *o, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void line(out *o, const char *fmt, ...)
{
    char buf[512];
    int n = 0;
    for (int i = 0; i < o->indent && n < 200; i++)
        buf[n++] = ' ';
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf + n, sizeof buf - (size_t)n - 1, fmt, ap);
    va_end(ap);
    size_t len = strlen(buf);
    buf[len] = '\n';
    buf[len + 1] = 0;
    o->write(o->user, buf);
}

static const char *kind_name(lz_ray_kind k)
{
    switch (k) {
    case LZ_RAY_PRIMARY: return "primary";
    case LZ_RAY_REFLECTED: return "reflected";
    case LZ_RAY_REFRACTED: return "refracted";
    case LZ_RAY_STRAIGHT: return "refracted (straight through, ior 1: same level)";
    case LZ_RAY_TIR: return "reflected (total internal reflection)";
    default: return "?";
    }
}

static const char *shape_name(lz_shape s)
{
    switch (s) {
    case LZ_SHAPE_SPHERE: return "sphere";
    case LZ_SHAPE_PLANE: return "plane";
    case LZ_SHAPE_BOX: return "box";
    case LZ_SHAPE_CYLINDER: return "cylinder";
    case LZ_SHAPE_CONE: return "cone";
    case LZ_SHAPE_DISC: return "disc";
    case LZ_SHAPE_TRIANGLE: return "triangle";
    case LZ_SHAPE_MESH: return "mesh";
    default: return "object";
    }
}

static const char *light_name(const lz_light *l)
{
    int spot = l->kind == LZ_LIGHT_SPOT, par = l->kind == LZ_LIGHT_PARALLEL || l->parallel;
    if (l->area)
        return spot ? (par ? "parallel area spotlight" : "area spotlight")
                    : (par ? "parallel area light" : "area light");
    return spot ? (par ? "parallel spotlight" : "spotlight") : (par ? "parallel" : "point");
}

#define V3F "<%.6g, %.6g, %.6g>"
#define V3A(v) (v).x + 0.0, (v).y + 0.0, (v).z + 0.0 /* + 0.0 prints -0 as 0 */
#define RGBA(c) (c).r + 0.0, (c).g + 0.0, (c).b + 0.0

static void print_node(out *o, const lz_explain *ex, const lz_scene *s, int i)
{
    const lz_ex_node *e = &ex->nodes[i];
    line(o, "[%d] %s ray, level %d, weight %.6g", i, kind_name(e->kind), e->level, e->weight);
    o->indent += 4;
    line(o, "from " V3F " along " V3F, V3A(e->ray.o), V3A(e->ray.d));
    if (e->cut == LZ_EXC_MAX_LEVEL) {
        line(o, "not traced: level %d >= max_trace_level %d, returns black", e->level,
             s->globals.max_trace_level);
    } else if (e->cut == LZ_EXC_BAILOUT) {
        line(o, "not traced: weight %.6g < adc_bailout %.6g, returns black", e->weight,
             s->globals.adc_bailout);
    } else if (!e->hit) {
        line(o, "hits nothing: background");
    } else {
        const lz_object *ob = e->obj;
        if (ob->pos.file)
            line(o, "hits %s (object %d, %s:%d:%d) at distance %.9g", shape_name(ob->shape), ob->id,
                 ob->pos.file, ob->pos.line, ob->pos.col, e->t);
        else if (ob->pos.line > 0)
            line(o, "hits %s (object %d, line %d:%d) at distance %.9g", shape_name(ob->shape),
                 ob->id, ob->pos.line, ob->pos.col, e->t);
        else
            line(o, "hits %s (object %d) at distance %.9g", shape_name(ob->shape), ob->id, e->t);
        line(o, "point " V3F ", normal " V3F " (facing the ray)", V3A(e->point), V3A(e->normal));
        line(o, "pigment rgb <%.6g, %.6g, %.6g> filter %.6g transmit %.6g", e->pigment.r,
             e->pigment.g, e->pigment.b, e->pigment.f, e->pigment.t);
        line(o, "ambient + emission " V3F, RGBA(e->ambient));
        for (int k = 0; k < e->nlights; k++) {
            const lz_ex_light *l = &ex->lights[e->first_light + k];
            const lz_light *ls = &s->lights[l->light];
            switch (l->status) {
            case LZ_EXL_NO_LIGHT:
                line(o, "light %d (%s): no light reaches this point (spot/fade factor 0)", l->light,
                     light_name(ls));
                break;
            case LZ_EXL_BEHIND:
                line(o, "light %d (%s): behind the surface (N.L = %.6g < 1e-10), skipped",
                     l->light, light_name(ls), l->ndotl);
                break;
            case LZ_EXL_SHADOWED:
                line(o, "light %d (%s): N.L %.6g, light " V3F ", fully shadowed", l->light,
                     light_name(ls), l->ndotl, RGBA(l->lc));
                break;
            default:
                line(o, "light %d (%s): N.L %.6g, light " V3F ", shadow factor " V3F "%s",
                     l->light, light_name(ls), l->ndotl, RGBA(l->lc), RGBA(l->shadow),
                     ls->shadowless ? " (shadowless)" : "");
                line(o, "    diffuse " V3F ", highlight " V3F, RGBA(l->diffuse),
                     RGBA(l->highlight));
                break;
            }
        }
        if (e->has_transmission)
            line(o, "transmission: fil " V3F ", trans %.6g, eta (n_from/n_to) %.6g, fade " V3F
                    ", child weight %.6g",
                 RGBA(e->fil), e->trans, e->eta, RGBA(e->fade), e->refr_weight);
        else
            line(o, "transmission: none (opaque or below adc_bailout)");
        if (e->has_reflection)
            line(o, "reflection: reflectivity " V3F ", child weight %.6g", RGBA(e->refl),
                 e->refl_weight);
        else
            line(o, "reflection: none");
    }
    line(o, "returns " V3F, RGBA(e->colour));
    for (int c = i + 1; c < ex->n; c++)
        if (ex->nodes[c].parent == i)
            print_node(o, ex, s, c);
    o->indent -= 4;
}

void lz_ex_print(const lz_explain *ex, const lz_scene *s,
                 void (*write)(void *user, const char *text), void *user)
{
    out o;
    o.write = write;
    o.user = user;
    o.indent = 0;
    for (int i = 0; i < ex->n; i++)
        if (ex->nodes[i].parent < 0)
            print_node(&o, ex, s, i);
    if (ex->oom)
        line(&o, "(out of memory: the tree above is incomplete)");
}
