/* SPDX-License-Identifier: MIT */
/* commit.c - turning a filled scene into the read-only one the tracer sees. */
#include <stdlib.h>

#include "bvh/bvh.h"
#include "geom/geom.h"
#include "scene/accel.h"
#include "scene/scene.h"

static int colour_opaque(const lz_colour *c) { return c->f == 0.0 && c->t == 0.0; }

static int texture_opaque(const lz_texture *t)
{
    const lz_pigment *p = &t->pigment;
    if (!colour_opaque(&p->colour[0]))
        return 0;
    if (p->kind == LZ_PIGMENT_CHECKER && !colour_opaque(&p->colour[1]))
        return 0;
    return 1;
}

int lz_scene_commit(lz_scene *s, int threads)
{
    if (s->committed)
        return 1;
    lz_texture *deftex = NULL;
    for (size_t i = 0; i < s->nobjects; i++) {
        lz_object *o = s->objects[i];
        if (!o->texture) {
            if (!deftex && !(deftex = lz_scene_new_texture(s)))
                return 0;
            o->texture = deftex;
        }
        if (!o->interior) {
            /* POV-Ray gives every object its own interior (section 3). */
            if (!(o->interior = lz_scene_new_interior(s)))
                return 0;
        }
        o->texture->opaque = texture_opaque(o->texture);
        if (o->texture->opaque)
            o->flags |= LZ_OBJ_OPAQUE;
        else
            o->flags &= ~(unsigned)LZ_OBJ_OPAQUE;
        if (o->shape == LZ_SHAPE_MESH && !o->u.mesh.mesh->accel) {
            o->u.mesh.mesh->accel = lz_mesh_accel_build(o->u.mesh.mesh, threads);
            if (!o->u.mesh.mesh->accel)
                return 0;
        }
        o->bounds = lz_geom_bounds(o);
    }
    if (!lz_accel_build(s, threads))
        return 0;
    s->committed = 1;
    return 1;
}
