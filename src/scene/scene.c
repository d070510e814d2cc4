/* SPDX-License-Identifier: MIT */
/*
 * scene.c - scene storage and POV-Ray 3.7's defaults (povray-semantics.md).
 * Everything a scene owns hangs off its pool and is freed with it.
 */
#include "scene/scene.h"

#include <stdlib.h>
#include <string.h>

#include "bvh/bvh.h"
#include "scene/accel.h"

/* A list of owned blocks; textures, interiors, meshes and strings live here. */
typedef struct lz_pool {
    void **blocks;
    size_t count, cap;
    lz_mesh **meshes;
    size_t nmeshes, cap_meshes;
} lz_pool;

static void *pool_alloc(lz_pool *p, size_t size)
{
    if (p->count == p->cap) {
        size_t ncap = p->cap ? p->cap * 2 : 64;
        void **n = realloc(p->blocks, ncap * sizeof *n);
        if (!n)
            return NULL;
        p->blocks = n;
        p->cap = ncap;
    }
    void *b = calloc(1, size ? size : 1);
    if (b)
        p->blocks[p->count++] = b;
    return b;
}

void lz_finish_default(lz_finish *f)
{
    memset(f, 0, sizeof *f);
    f->ambient = rgb(0.1, 0.1, 0.1);
    f->diffuse = 0.6;
    f->brilliance = 1.0;
    f->phong_size = 40.0;
    f->roughness_exp = 1.0 / 0.05;
    f->refl_falloff = 1.0;
    f->refl_inv_exponent = 1.0;
    f->specular_model = LZ_SPECULAR_POV;
}

void lz_pigment_default(lz_pigment *p)
{
    memset(p, 0, sizeof *p);
    p->kind = LZ_PIGMENT_SOLID;
    p->pattern = lz_xform_identity();
}

void lz_interior_default(lz_interior *i)
{
    memset(i, 0, sizeof *i);
    i->ior = 1.0;
}

void lz_light_default(lz_light *l)
{
    memset(l, 0, sizeof *l);
    l->kind = LZ_LIGHT_POINT;
    l->colour = rgb(1, 1, 1);
    l->point_at = v3(0, 0, 1);
    l->radius_deg = 30.0;
    l->falloff_deg = 45.0;
    l->tightness = 0.0;
    l->n1 = l->n2 = 1;
    l->adaptive = 100;
}

void lz_camera_default(lz_camera *c)
{
    c->location = v3(0, 0, 0);
    c->direction = v3(0, 0, 1);
    c->right = v3(1.33, 0, 0);
    c->up = v3(0, 1, 0);
}

void lz_globals_default(lz_globals *g)
{
    memset(g, 0, sizeof *g);
    g->max_trace_level = 5;
    g->adc_bailout = 1.0 / 255.0;
    g->assumed_gamma = 1.0;
    g->ambient_light = rgb(1, 1, 1);
}

lz_scene *lz_scene_new(void)
{
    lz_scene *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->pool = calloc(1, sizeof *s->pool);
    if (!s->pool) {
        free(s);
        return NULL;
    }
    lz_camera_default(&s->camera);
    lz_globals_default(&s->globals);
    return s;
}

static void mesh_free(lz_mesh *m)
{
    lz_mesh_accel_free(m->accel);
    free(m->verts);
    free(m->normals);
    free(m->tris);
    free(m->ntris_idx);
    free(m->flat);
    free(m);
}

void lz_scene_free(lz_scene *s)
{
    if (!s)
        return;
    lz_accel_free(s->accel);
    for (size_t i = 0; i < s->nobjects; i++)
        free(s->objects[i]);
    free(s->objects);
    free(s->lights);
    free(s->files);
    if (s->pool) {
        for (size_t i = 0; i < s->pool->count; i++)
            free(s->pool->blocks[i]);
        free(s->pool->blocks);
        for (size_t i = 0; i < s->pool->nmeshes; i++)
            mesh_free(s->pool->meshes[i]);
        free(s->pool->meshes);
        free(s->pool);
    }
    free(s);
}

lz_texture *lz_scene_new_texture(lz_scene *s)
{
    lz_texture *t = pool_alloc(s->pool, sizeof *t);
    if (t) {
        lz_pigment_default(&t->pigment);
        lz_finish_default(&t->finish);
    }
    return t;
}

lz_interior *lz_scene_new_interior(lz_scene *s)
{
    lz_interior *i = pool_alloc(s->pool, sizeof *i);
    if (i)
        lz_interior_default(i);
    return i;
}

lz_mesh *lz_scene_new_mesh(lz_scene *s)
{
    lz_pool *p = s->pool;
    if (p->nmeshes == p->cap_meshes) {
        size_t ncap = p->cap_meshes ? p->cap_meshes * 2 : 8;
        lz_mesh **n = realloc(p->meshes, ncap * sizeof *n);
        if (!n)
            return NULL;
        p->meshes = n;
        p->cap_meshes = ncap;
    }
    lz_mesh *m = calloc(1, sizeof *m);
    if (m)
        p->meshes[p->nmeshes++] = m;
    return m;
}

const char *lz_scene_intern(lz_scene *s, const char *str)
{
    if (!str)
        return NULL;
    size_t n = strlen(str) + 1;
    char *c = pool_alloc(s->pool, n);
    if (c)
        memcpy(c, str, n);
    return c;
}

int lz_scene_add_object(lz_scene *s, const lz_object *o)
{
    if (s->nobjects == s->cap_objects) {
        size_t ncap = s->cap_objects ? s->cap_objects * 2 : 16;
        lz_object **n = realloc(s->objects, ncap * sizeof *n);
        if (!n)
            return -1;
        s->objects = n;
        s->cap_objects = ncap;
    }
    lz_object *c = malloc(sizeof *c);
    if (!c)
        return -1;
    *c = *o;
    c->id = (int)s->nobjects;
    s->objects[s->nobjects++] = c;
    return c->id;
}

int lz_scene_add_light(lz_scene *s, const lz_light *l)
{
    if (s->nlights == s->cap_lights) {
        size_t ncap = s->cap_lights ? s->cap_lights * 2 : 8;
        lz_light *n = realloc(s->lights, ncap * sizeof *n);
        if (!n)
            return -1;
        s->lights = n;
        s->cap_lights = ncap;
    }
    s->lights[s->nlights] = *l;
    return (int)s->nlights++;
}

/* chapter branch (issue 5): plain storage owned by the scene, for isosurface functions. */
void *lz_scene_alloc(lz_scene *s, size_t size)
{
    void *p = pool_alloc(s->pool, size ? size : 1);
    if (p)
        memset(p, 0, size);
    return p;
}

int lz_scene_add_file(lz_scene *s, const char *path)
{
    for (size_t i = 0; i < s->nfiles; i++)
        if (strcmp(s->files[i], path) == 0)
            return 1;
    if (s->nfiles == s->cap_files) {
        size_t ncap = s->cap_files ? s->cap_files * 2 : 8;
        const char **n = realloc(s->files, ncap * sizeof *n);
        if (!n)
            return 0;
        s->files = n;
        s->cap_files = ncap;
    }
    const char *c = lz_scene_intern(s, path);
    if (!c)
        return 0;
    s->files[s->nfiles++] = c;
    return 1;
}
