/* SPDX-License-Identifier: MIT */
/*
 * object.c - shapes, object modifiers, union, object { Name ... }, and the
 * hand-over of finished objects to the scene.
 *
 * Objects are built as prototypes (lz_pov_obj) first, because a declared object
 * can be instanced and modified many times.  A union is flattened into its
 * children as it is parsed: its transforms are applied to every child (and
 * to the children's textures), its own texture and interior are kept aside
 * and given at the end to the children that have none, and its flags are
 * or'ed into them (POV-Ray's Post_Process gives a CSG's texture to its
 * texture-less children the same way).  Shape parameters stay untransformed;
 * transforms accumulate in lz_object.xform (object -> world).
 */
#include "parser/pstate.h"
#include "parser/chapter.h" /* luz-only chapter hooks (issue 5) */

#include <math.h>
#include <string.h>

int lz_pov_is_object_kw(int kw)
{
    switch (kw) {
    case KW_sphere: case KW_plane: case KW_box: case KW_cylinder: case KW_cone: case KW_disc:
    case KW_triangle: case KW_smooth_triangle: case KW_mesh: case KW_mesh2: case KW_union:
    case KW_object: case KW_light_source:
    case KW_torus: case KW_isosurface: /* chapter branch (issue 5) */
        return 1;
    default: return 0;
    }
}

lz_pov_obj *lz_pov_new_obj(lz_pov *P, lz_pov_okind kind, const lz_pov_tok *at)
{
    lz_pov_obj *o = lz_pov_alloc_obj(P, sizeof *o);
    o->kind = kind;
    o->o.xform = lz_xform_identity();
    o->o.pos.file = at->file;
    o->o.pos.line = at->line;
    o->o.pos.col = at->col;
    if (kind == PO_LIGHT) {
        lz_light_default(&o->light);
        o->light.pos_src = o->o.pos;
    }
    return o;
}

static lz_texture *tex_copy(lz_pov *P, const lz_texture *t)
{
    if (!t)
        return NULL;
    lz_texture *c = lz_pov_alloc_obj(P, sizeof *c);
    *c = *t;
    return c;
}

static lz_interior *int_copy(lz_pov *P, const lz_interior *i)
{
    if (!i)
        return NULL;
    lz_interior *c = lz_pov_alloc_obj(P, sizeof *c);
    *c = *i;
    return c;
}

lz_pov_obj *lz_pov_obj_copy(lz_pov *P, const lz_pov_obj *o)
{
    lz_pov_obj *c = lz_pov_alloc_obj(P, sizeof *c);
    *c = *o;
    c->o.texture = tex_copy(P, o->o.texture);
    c->o.interior = int_copy(P, o->o.interior);
    c->tex = tex_copy(P, o->tex);
    c->interior = int_copy(P, o->interior);
    if (o->kind == PO_GROUP && o->nkids) {
        c->kids = lz_pov_alloc_obj(P, (size_t)o->nkids * sizeof *c->kids);
        c->capkids = o->nkids;
        for (int i = 0; i < o->nkids; i++)
            c->kids[i] = lz_pov_obj_copy(P, o->kids[i]);
    }
    return c;
}

/* ---- transforms of objects ---- */

void lz_pov_apply_xform(lz_pov_obj *ob, const lz_xform *x)
{
    switch (ob->kind) {
    case PO_SHAPE:
        ob->o.xform = lz_xform_then(&ob->o.xform, x);
        ob->o.has_xform = 1;
        if (ob->o.texture)
            lz_pov_texture_transform(ob->o.texture, x);
        break;
    case PO_LIGHT: {
        lz_light *l = &ob->light;
        l->pos = lz_xform_point(x, l->pos);
        l->point_at = lz_xform_point(x, l->point_at);
        l->axis1 = lz_xform_dir(x, l->axis1);
        l->axis2 = lz_xform_dir(x, l->axis2);
        break;
    }
    case PO_GROUP:
        for (int i = 0; i < ob->nkids; i++)
            lz_pov_apply_xform(ob->kids[i], x);
        if (ob->tex)
            lz_pov_texture_transform(ob->tex, x);
        break;
    }
}

/* ---- unions ---- */

static void push_kid(lz_pov *P, lz_pov_obj *g, lz_pov_obj *k)
{
    if (g->nkids == g->capkids) {
        int ncap = g->capkids ? g->capkids * 2 : 8;
        lz_pov_obj **n = lz_pov_alloc_obj(P, (size_t)ncap * sizeof *n);
        if (g->nkids)
            memcpy(n, g->kids, (size_t)g->nkids * sizeof *n);
        g->kids = n;
        g->capkids = ncap;
    }
    g->kids[g->nkids++] = k;
}

/* Gives a group's own texture, interior and flags to a child (issue 2: union). */
static void inherit(lz_pov *P, lz_pov_obj *k, const lz_pov_obj *g)
{
    if (k->kind != PO_SHAPE)
        return;
    if (!k->o.texture && g->tex)
        k->o.texture = tex_copy(P, g->tex);
    if (!k->o.interior && g->interior)
        k->o.interior = int_copy(P, g->interior);
    k->o.flags |= g->flags & ~(unsigned)LZ_OBJ_INVERSE;
    k->o.flags ^= g->flags & LZ_OBJ_INVERSE;
}

static void add_child(lz_pov *P, lz_pov_obj *g, lz_pov_obj *c)
{
    if (c->kind != PO_GROUP) {
        push_kid(P, g, c);
        return;
    }
    for (int i = 0; i < c->nkids; i++) {
        inherit(P, c->kids[i], c);
        push_kid(P, g, c->kids[i]);
    }
}

static lz_pov_obj *parse_union(lz_pov *P, const lz_pov_tok *kw)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'union'");
    lz_pov_obj *g = lz_pov_new_obj(P, PO_GROUP, kw);
    for (;;) {
        lz_pov_tok t = *lz_pov_peek(P);
        if (t.type != TK_KW)
            break;
        if (lz_pov_is_object_kw(t.kw)) {
            lz_pov_next(P);
            add_child(P, g, lz_pov_parse_object(P, &t));
        } else if (t.kw == KW_UNSUPPORTED) {
            lz_pov_next(P);
            if (lz_pov_peek(P)->type != '{')
                lz_pov_fatal_at(P, &t, "'%.*s' is not supported by luz", t.len, t.s);
            lz_pov_unsupported(P, &t);
            lz_pov_skip_block(P);
        } else {
            break;
        }
    }
    lz_pov_object_mods(P, g);
    lz_pov_close(P, &open, "union");
    return g;
}

/* object { Name | shape  modifiers } */
static lz_pov_obj *parse_object_ref(lz_pov *P, const lz_pov_tok *kw)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'object'");
    lz_pov_tok t = *lz_pov_next(P);
    lz_pov_obj *ob;
    if (t.type == TK_IDENT) {
        lz_pov_sym *s = lz_pov_lookup(P, t.s, t.len);
        if (!s)
            lz_pov_fatal_at(P, &t, "unknown identifier '%.*s'", t.len, t.s);
        if (s->val.type != PV_OBJECT)
            lz_pov_fatal_at(P, &t, "wrong type: '%.*s' is not an object", t.len, t.s);
        ob = lz_pov_obj_copy(P, s->val.ptr);
    } else if (t.type == TK_KW && lz_pov_is_object_kw(t.kw)) {
        ob = lz_pov_parse_object(P, &t);
    } else if (t.type == TK_KW && t.kw == KW_UNSUPPORTED) {
        lz_pov_fatal_at(P, &t, "'%.*s' is not supported by luz", t.len, t.s);
    } else {
        char b[64];
        lz_pov_fatal_at(P, &t, "expected an object identifier or an object, found %s",
                    lz_pov_tok_desc(P, &t, b, sizeof b));
    }
    (void)kw;
    lz_pov_object_mods(P, ob);
    lz_pov_close(P, &open, "object");
    return ob;
}

/* ---- modifiers ---- */

static lz_texture **texture_slot(lz_pov_obj *ob)
{
    return ob->kind == PO_GROUP ? &ob->tex : &ob->o.texture;
}

static lz_texture *target_texture(lz_pov *P, lz_pov_obj *ob, const lz_pov_tok *kw)
{
    if (ob->kind == PO_LIGHT)
        lz_pov_fatal_at(P, kw, "'%.*s' cannot be used on a light_source", kw->len, kw->s);
    lz_texture **slot = texture_slot(ob);
    if (!*slot) {
        *slot = lz_pov_alloc_obj(P, sizeof **slot);
        **slot = P->deftex;
    }
    return *slot;
}

static int texture_opaque(const lz_texture *t)
{
    int n = t->pigment.kind == LZ_PIGMENT_CHECKER ? 2 : 1;
    for (int i = 0; i < n; i++)
        if (t->pigment.colour[i].f != 0 || t->pigment.colour[i].t != 0)
            return 0;
    return 1;
}

/*
 * A texture given to an object that already has one.  POV-Ray layers the
 * new one on top; luz has no layered textures, but under an opaque top
 * layer POV-Ray sees nothing of the layers below (their weight is the top
 * layer's transmission, 0), so replacing the old texture is exact then.
 */
static void set_texture(lz_pov *P, lz_texture **slot, const lz_pov_tok *kw)
{
    lz_pov_tok at = *lz_pov_peek(P);
    lz_texture *t = lz_pov_texture_block(P);
    if (*slot && !texture_opaque(t))
        lz_pov_fatal_at(P, &at, "layered textures (a second, transparent texture on one object) are "
                            "not supported by luz");
    (void)kw;
    *slot = t;
}

static void material(lz_pov *P, lz_pov_obj *ob, const lz_pov_tok *kw)
{
    lz_pov_tok at = *lz_pov_peek(P);
    lz_pov_material *m = lz_pov_material_block(P);
    lz_texture **slot = texture_slot(ob);
    if (m->tex) {
        if (*slot && !texture_opaque(m->tex))
            lz_pov_fatal_at(P, &at, "layered textures (a second, transparent texture on one object) "
                                "are not supported by luz");
        *slot = m->tex;
    }
    if (m->interior)
        *(ob->kind == PO_GROUP ? &ob->interior : &ob->o.interior) = m->interior;
    (void)kw;
}

static unsigned flag_of(int kw)
{
    switch (kw) {
    case KW_no_shadow: return LZ_OBJ_NO_SHADOW;
    case KW_no_image: return LZ_OBJ_NO_IMAGE;
    case KW_no_reflection: return LZ_OBJ_NO_REFLECTION;
    case KW_double_illuminate: return LZ_OBJ_DOUBLE_ILLUMINATE;
    default: return 0;
    }
}

static unsigned *flags_of(lz_pov_obj *ob) { return ob->kind == PO_GROUP ? &ob->flags : &ob->o.flags; }

/* One modifier; returns 0 if kw is not one. */
static int object_mod(lz_pov *P, lz_pov_obj *ob, const lz_pov_tok *kw)
{
    lz_xform x;
    if (lz_pov_parse_transform_item(P, kw, &x)) {
        lz_pov_apply_xform(ob, &x);
        return 1;
    }
    if (kw->type != TK_KW)
        return 0;
    unsigned fl = flag_of(kw->kw);
    if (fl) {
        if (ob->kind != PO_LIGHT)
            *flags_of(ob) |= fl;
        return 1;
    }
    switch (kw->kw) {
    case KW_inverse:
        if (ob->kind != PO_LIGHT)
            *flags_of(ob) ^= LZ_OBJ_INVERSE;
        return 1;
    case KW_hollow: /* only changes media and fog, which luz does not have */
        if (lz_pov_starts_float(P))
            lz_pov_float(P);
        return 1;
    case KW_sturm: /* a root solver choice for shapes luz does not have */
        if (lz_pov_starts_float(P))
            lz_pov_float(P);
        return 1;
    case KW_open:
        if (ob->kind != PO_SHAPE || ob->o.shape != LZ_SHAPE_CONE)
            lz_pov_fatal_at(P, kw, "'open' only applies to a cylinder or cone");
        ob->o.u.cone.open = 1;
        return 1;
    case KW_texture: {
        if (ob->kind == PO_LIGHT)
            lz_pov_fatal_at(P, kw, "'texture' cannot be used on a light_source");
        set_texture(P, texture_slot(ob), kw);
        return 1;
    }
    case KW_pigment: lz_pov_pigment_block(P, &target_texture(P, ob, kw)->pigment); return 1;
    case KW_finish: lz_pov_finish_block(P, &target_texture(P, ob, kw)->finish); return 1;
    case KW_interior: {
        if (ob->kind == PO_LIGHT)
            lz_pov_fatal_at(P, kw, "'interior' cannot be used on a light_source");
        lz_interior **slot = ob->kind == PO_GROUP ? &ob->interior : &ob->o.interior;
        lz_pov_tok open = *lz_pov_expect(P, '{', "after 'interior'");
        if (!*slot) {
            *slot = lz_pov_alloc_obj(P, sizeof **slot);
            lz_interior_default(*slot);
        }
        lz_pov_parse_interior_body(P, *slot);
        lz_pov_close(P, &open, "interior");
        return 1;
    }
    case KW_material: material(P, ob, kw); return 1;
    case KW_inside_vector:
        if (ob->kind != PO_SHAPE || ob->o.shape != LZ_SHAPE_MESH)
            lz_pov_fatal_at(P, kw, "'inside_vector' only applies to a mesh");
        ob->o.u.mesh.inside_vector = lz_pov_vector(P);
        ob->o.u.mesh.has_inside = 1;
        return 1;
    case KW_UNSUPPORTED:
        lz_pov_unsupported(P, kw);
        if (lz_pov_peek(P)->type == '{')
            lz_pov_skip_block(P);
        else if (lz_pov_starts_float(P))
            lz_pov_float(P);
        return 1;
    default: return 0;
    }
}

void lz_pov_object_mods(lz_pov *P, lz_pov_obj *ob)
{
    for (;;) {
        lz_pov_tok kw = *lz_pov_next(P);
        if (!object_mod(P, ob, &kw)) {
            lz_pov_unget(P);
            return;
        }
    }
}

/* ---- shapes (section 9) ---- */

static lz_vec3 unit_normal(lz_pov *P, const lz_pov_tok *at, lz_vec3 n, const char *what)
{
    double l = v3_len(n);
    if (l == 0)
        lz_pov_fatal_at(P, at, "the %s normal is a zero vector", what);
    return v3_scale(n, 1.0 / l);
}

static void sep(lz_pov *P) { lz_pov_accept(P, ','); }

static void parse_cone_like(lz_pov *P, lz_pov_obj *ob, const lz_pov_tok *kw)
{
    lz_object *o = &ob->o;
    o->shape = LZ_SHAPE_CONE;
    o->u.cone.a = lz_pov_vector(P);
    sep(P);
    if (kw->kw == KW_cone) {
        o->u.cone.ra = lz_pov_float(P);
        sep(P);
        o->u.cone.b = lz_pov_vector(P);
        sep(P);
        o->u.cone.rb = lz_pov_float(P);
    } else {
        o->u.cone.b = lz_pov_vector(P);
        sep(P);
        o->u.cone.ra = o->u.cone.rb = lz_pov_float(P);
    }
    if (v3_len(v3_sub(o->u.cone.b, o->u.cone.a)) < 1e-10)
        lz_pov_error_at(P, kw, "degenerate %s: the two end points are the same", lz_pov_kw_name(kw->kw));
    /* POV-Ray: radii equal within EPSILON make a cone a cylinder */
    if (kw->kw == KW_cone && fabs(o->u.cone.ra - o->u.cone.rb) < 1e-10)
        o->u.cone.rb = o->u.cone.ra;
}

/* Returns 0 for a degenerate triangle (dropped with a warning, as POV-Ray does). */
static int parse_triangle(lz_pov *P, lz_pov_obj *ob, const lz_pov_tok *kw)
{
    lz_object *o = &ob->o;
    int smooth = kw->kw == KW_smooth_triangle;
    lz_pov_tok zero_at;
    memset(&zero_at, 0, sizeof zero_at);
    o->shape = LZ_SHAPE_TRIANGLE;
    o->u.tri.smooth = smooth;
    for (int i = 0; i < 3; i++) {
        if (i)
            sep(P);
        o->u.tri.p[i] = lz_pov_vector(P);
        if (smooth) {
            sep(P);
            lz_pov_tok at = *lz_pov_peek(P);
            lz_vec3 n = lz_pov_vector(P);
            double l = v3_len(n);
            if (l == 0 && !zero_at.file)
                zero_at = at;
            o->u.tri.n[i] = l > 0 ? v3_scale(n, 1.0 / l) : n;
        }
    }
    if (zero_at.file) {
        /* POV-Ray finds such a smooth_triangle degenerate; it does not render */
        lz_pov_warn_at(P, &zero_at, LUZ_SEVERITY_WARNING,
                   "zero-length normal: degenerate smooth_triangle, dropped (as POV-Ray does)");
        return 0;
    }
    lz_vec3 c = v3_cross(v3_sub(o->u.tri.p[0], o->u.tri.p[1]), v3_sub(o->u.tri.p[2], o->u.tri.p[1]));
    if (v3_len(c) < 1e-10) {
        lz_pov_warn_at(P, kw, LUZ_SEVERITY_WARNING, "degenerate triangle, dropped (as POV-Ray does)");
        return 0;
    }
    return 1;
}

static int parse_shape_params(lz_pov *P, lz_pov_obj *ob, const lz_pov_tok *kw)
{
    lz_object *o = &ob->o;
    switch (kw->kw) {
    case KW_sphere:
        o->shape = LZ_SHAPE_SPHERE;
        o->u.sphere.centre = lz_pov_vector(P);
        sep(P);
        {
            lz_pov_tok at = *lz_pov_peek(P);
            o->u.sphere.radius = lz_pov_float(P);
            /* POV-Ray accepts a negative radius (it uses r squared); say so */
            if (o->u.sphere.radius < 0)
                lz_pov_warn_at(P, &at, LUZ_SEVERITY_WARNING, "negative sphere radius %g (POV-Ray renders "
                           "it like its absolute value)", o->u.sphere.radius);
        }
        return 1;
    case KW_plane: {
        o->shape = LZ_SHAPE_PLANE;
        lz_pov_tok at = *lz_pov_peek(P);
        o->u.plane.normal = unit_normal(P, &at, lz_pov_vector(P), "plane");
        sep(P);
        o->u.plane.d = lz_pov_float(P); /* not divided by |n| (section 9) */
        return 1;
    }
    case KW_box: {
        o->shape = LZ_SHAPE_BOX;
        lz_vec3 a = lz_pov_vector(P);
        sep(P);
        lz_vec3 b = lz_pov_vector(P);
        o->u.box.lo = v3_min(a, b);
        o->u.box.hi = v3_max(a, b);
        return 1;
    }
    case KW_cylinder:
    case KW_cone: parse_cone_like(P, ob, kw); return 1;
    case KW_disc: {
        o->shape = LZ_SHAPE_DISC;
        o->u.disc.centre = lz_pov_vector(P);
        sep(P);
        lz_pov_tok at = *lz_pov_peek(P);
        o->u.disc.normal = unit_normal(P, &at, lz_pov_vector(P), "disc");
        sep(P);
        o->u.disc.radius = lz_pov_float(P);
        if (lz_pov_accept(P, ','))
            o->u.disc.hole = lz_pov_float(P);
        return 1;
    }
    case KW_torus: return lz_pov_chapter_torus_params(P, ob); /* chapter hook (parser/chapter.c) */
    default: return parse_triangle(P, ob, kw);
    }
}

static lz_pov_obj *parse_shape(lz_pov *P, const lz_pov_tok *kw)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after the shape keyword");
    lz_pov_obj *ob = lz_pov_new_obj(P, PO_SHAPE, kw);
    const lz_pov_tok *t = lz_pov_peek(P);
    if (t->type == TK_IDENT) {
        /* POV-Ray also accepts a declared shape of the same kind here */
        lz_pov_tok id = *lz_pov_next(P);
        lz_pov_sym *s = lz_pov_lookup(P, id.s, id.len);
        if (!s)
            lz_pov_fatal_at(P, &id, "unknown identifier '%.*s'", id.len, id.s);
        if (s->val.type == PV_OBJECT) {
            lz_pov_obj *src = s->val.ptr;
            ob = lz_pov_obj_copy(P, src);
            lz_pov_object_mods(P, ob);
            lz_pov_close(P, &open, lz_pov_kw_name(kw->kw));
            return ob;
        }
        lz_pov_unget(P);
    }
    int keep = parse_shape_params(P, ob, kw);
    lz_pov_object_mods(P, ob);
    lz_pov_close(P, &open, lz_pov_kw_name(kw->kw));
    if (!keep)
        return lz_pov_new_obj(P, PO_GROUP, kw); /* an empty group: nothing is added */
    return ob;
}

lz_pov_obj *lz_pov_parse_object(lz_pov *P, const lz_pov_tok *kw)
{
    if (++P->depth > 200)
        lz_pov_fatal_at(P, kw, "objects nested too deeply");
    lz_pov_obj *ob;
    switch (kw->kw) {
    case KW_light_source: ob = lz_pov_parse_light(P, kw); break;
    case KW_object: ob = parse_object_ref(P, kw); break;
    case KW_union: ob = parse_union(P, kw); break;
    case KW_isosurface: ob = lz_pov_chapter_parse_isosurface(P, kw); break; /* chapter hook */
    case KW_mesh:
    case KW_mesh2: {
        lz_pov_tok open = *lz_pov_expect(P, '{', "after 'mesh'");
        ob = lz_pov_new_obj(P, PO_SHAPE, kw);
        if (kw->kw == KW_mesh)
            lz_pov_parse_mesh(P, ob);
        else
            lz_pov_parse_mesh2(P, ob);
        lz_pov_object_mods(P, ob);
        while (lz_pov_chapter_mesh_item(P, ob)) /* luz-only chapter hook (parser/chapter.c) */
            lz_pov_object_mods(P, ob);
        lz_pov_chapter_mesh_done(P, ob, kw);
        lz_pov_close(P, &open, lz_pov_kw_name(kw->kw));
        break;
    }
    default: ob = parse_shape(P, kw); break;
    }
    P->depth--;
    return ob;
}

/* ---- hand-over to the scene ---- */

static lz_texture *pool_texture(lz_pov *P, const lz_texture *t)
{
    if (!t)
        return NULL;
    if (P->last_tex && memcmp(&P->last_tex_value, t, sizeof *t) == 0)
        return P->last_tex; /* same texture as the previous object: share it */
    lz_texture *c = lz_scene_new_texture(P->scene);
    if (!c)
        lz_pov_fatal_at(P, NULL, "out of memory");
    *c = *t;
    P->last_tex = c;
    P->last_tex_value = *t;
    return c;
}

static lz_interior *pool_interior(lz_pov *P, const lz_interior *i)
{
    if (!i)
        return NULL;
    lz_interior *c = lz_scene_new_interior(P->scene);
    if (!c)
        lz_pov_fatal_at(P, NULL, "out of memory");
    *c = *i;
    return c;
}

void lz_pov_emit(lz_pov *P, lz_pov_obj *ob)
{
    switch (ob->kind) {
    case PO_SHAPE: {
        lz_object o = ob->o;
        /* no texture: POV-Ray's default texture, as #default has left it */
        o.texture = pool_texture(P, ob->o.texture ? ob->o.texture : P->deftex_set ? &P->deftex : NULL);
        o.interior = pool_interior(P, ob->o.interior);
        if (o.has_xform && lz_xform_is_identity(&o.xform))
            o.has_xform = 0;
        if (o.shape == LZ_SHAPE_MESH)
            o.u.mesh.mesh->refcount++;
        if (lz_scene_add_object(P->scene, &o) < 0)
            lz_pov_fatal_at(P, NULL, "out of memory");
        break;
    }
    case PO_LIGHT:
        if (lz_scene_add_light(P->scene, &ob->light) < 0)
            lz_pov_fatal_at(P, NULL, "out of memory");
        break;
    case PO_GROUP:
        for (int i = 0; i < ob->nkids; i++) {
            inherit(P, ob->kids[i], ob);
            lz_pov_emit(P, ob->kids[i]);
        }
        break;
    }
}
