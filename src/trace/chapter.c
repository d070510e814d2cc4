/* SPDX-License-Identifier: MIT */
/*
 * chapter.c - flat and Gouraud tonalization of meshes (issue 5): the local
 * model of raytree.c's shade_hit (povray-semantics.md section 2.1, with the
 * chapter's models of shade/chapter.c when the finish selects them)
 * evaluated at a triangle's centroid or at its vertices instead of at the
 * pixel's hit point.
 */
#include "trace/chapter.h"

#include <math.h>

#include "geom/chapter.h"
#include "geom/shapes.h"
#include "shade/chapter.h"
#include "shade/shade.h"

lz_rgb lz_chapter_local_at(lz_tracer *t, const lz_object *o, lz_vec3 Q, lz_vec3 N, lz_vec3 eye,
                           const lz_ilist *il)
{
    const lz_scene *s = t->scene;
    const lz_texture *tex = o->texture;
    const lz_finish *f = &tex->finish;
    lz_vec3 D = v3_norm(v3_sub(Q, eye));
    lz_colour pc = lz_pigment_eval(&tex->pigment, Q);
    lz_rgb C = lz_colour_rgb(&pc);
    double att = lz_colour_opacity(&pc);
    lz_rgb res = lz_shade_ambient(f, C, att, t->ambient); /* global + per-light ambient */
    for (size_t i = 0; i < s->nlights; i++) {
        const lz_light *l = &s->lights[i];
        lz_vec3 L;
        double dist;
        lz_light_ray(l, Q, v3(0, 0, 0), &L, &dist);
        lz_rgb lc = rgb_scale(l->colour, lz_light_attenuation(l, L, dist));
        if (fabs(lc.r) < LZ_EPSILON && fabs(lc.g) < LZ_EPSILON && fabs(lc.b) < LZ_EPSILON)
            continue;
        double ndotl = v3_dot(N, L);
        int back = 0;
        if (!(o->flags & LZ_OBJ_DOUBLE_ILLUMINATE) && ndotl < LZ_EPSILON) {
            if (f->diffuse_back == 0.0)
                continue;
            back = 1;
        }
        if (!l->shadowless)
            lc = lz_light_shadow(&t->shadow, l, (int)i, Q, L, dist, il, lc);
        lz_rgb d, hl;
        if (f->ks_fresnel)
            lz_chapter_shade_light(f, C, att, D, N, L, dist, o->interior->ior, lc,
                                   l->shadowless, back, &d, &hl);
        else
            lz_shade_light(f, C, att, D, N, L, dist, lc, l->shadowless, back, &d, &hl);
        res = rgb_add(res, rgb_add(d, hl));
    }
    return res;
}

static lz_vec3 to_world(const lz_object *o, lz_vec3 p)
{
    return o->has_xform ? lz_xform_point(&o->xform, p) : p;
}

lz_rgb lz_chapter_tonal_local(lz_tracer *t, const lz_ray *r, const lz_ilist *il,
                              const lz_hit *h, lz_vec3 P)
{
    const lz_object *o = h->obj;
    const lz_mesh *m = o->u.mesh.mesh;
    uint32_t k = (uint32_t)h->prim;
    lz_vec3 p[3];
    for (int c = 0; c < 3; c++) {
        const float *v = m->verts + 3 * (size_t)m->tris[3 * (size_t)k + (size_t)c];
        p[c] = v3(v[0], v[1], v[2]);
    }
    lz_vec3 fno = v3_cross(v3_sub(p[1], p[0]), v3_sub(p[2], p[0]));
    lz_vec3 fn = lz_obj_normal_to_world(o, fno);
    /* One orientation for the whole triangle: toward the viewer, after `inverse`. */
    double sign = (o->flags & LZ_OBJ_INVERSE) ? -1.0 : 1.0;
    if (sign * v3_dot(fn, r->d) > 0.0)
        sign = -sign;
    if (m->tonal == LZ_TONAL_FLAT) {
        lz_vec3 c = to_world(o, v3_scale(v3_add(v3_add(p[0], p[1]), p[2]), 1.0 / 3.0));
        return lz_chapter_local_at(t, o, c, v3_scale(fn, sign), r->o, il);
    }
    /* Gouraud: barycentric weights of P in object space (areas against the face normal). */
    lz_vec3 q = o->has_xform ? lz_obj_point(o, P) : P;
    double area = v3_dot(fno, fno), w[3];
    if (!(area > 0.0)) {
        w[0] = 1.0;
        w[1] = w[2] = 0.0;
    } else {
        w[1] = v3_dot(v3_cross(v3_sub(q, p[0]), v3_sub(p[2], p[0])), fno) / area;
        w[2] = v3_dot(v3_cross(v3_sub(p[1], p[0]), v3_sub(q, p[0])), fno) / area;
        w[0] = 1.0 - w[1] - w[2];
    }
    int smooth = m->normals && m->ntris_idx && !(m->flat && m->flat[k]);
    lz_rgb res = rgb(0, 0, 0);
    for (int c = 0; c < 3; c++) {
        lz_vec3 n = fn;
        if (smooth) {
            const float *nv = m->normals + 3 * (size_t)m->ntris_idx[3 * (size_t)k + (size_t)c];
            n = lz_obj_normal_to_world(o, v3(nv[0], nv[1], nv[2]));
            /* a vertex normal points to the face normal's side of the surface */
            if (v3_dot(n, fn) < 0.0)
                n = v3_neg(n);
        }
        lz_rgb col = lz_chapter_local_at(t, o, to_world(o, p[c]), v3_scale(n, sign), r->o, il);
        res = rgb_add(res, rgb_scale(col, w[c]));
    }
    return res;
}
