/* SPDX-License-Identifier: MIT */
/*
 * scene.h - the scene as luz renders it: camera, globals, lights, textures,
 * interiors, objects and shared meshes.
 *
 * Stages: the parser (or the luz.h building calls) fill an lz_scene through
 * the lz_scene_add_* functions below; lz_scene_commit() validates it, computes
 * derived data (opacity flags, bounds, the BVH) and freezes it.  The tracer
 * only ever sees a committed scene, which is read-only and may be shared by
 * any number of threads.
 *
 * Values follow POV-Ray 3.7's meaning and defaults (povray-semantics.md); the
 * section of that document is named beside each field.  Colours POV-Ray
 * stores as float are rounded to float precision by whoever stores them
 * (lz_f32), so the tracer can compute in double throughout.
 */
#ifndef LZ_SCENE_SCENE_H
#define LZ_SCENE_SCENE_H

#include <stddef.h>
#include <stdint.h>

#include "math/bbox.h"
#include "math/vec3.h"
#include "math/xform.h"

/* Source position of a scene element, for --explain and messages. */
typedef struct lz_srcpos {
    const char *file; /* owned by the scene's string pool; may be NULL */
    int line, col;
} lz_srcpos;

/* A POV-Ray colour: rgb plus filter and transmit (section 3). */
typedef struct lz_colour {
    double r, g, b, f, t;
} lz_colour;

/* ---- pigment, finish, texture, interior (sections 2, 3, 4) ---- */

typedef enum lz_pigment_kind {
    LZ_PIGMENT_SOLID,
    LZ_PIGMENT_CHECKER,
    LZ_PIGMENT_KIND_COUNT
} lz_pigment_kind;

typedef struct lz_pigment {
    lz_pigment_kind kind;
    lz_colour colour[2]; /* solid: colour[0]; checker: the two colours */
    /*
     * Pattern space -> world space: every transform written on the pigment,
     * its texture and (after them) the object, in order.  The pattern is
     * evaluated at lz_xform_inv_point(&pattern, p_world).
     */
    lz_xform pattern;
} lz_pigment;

typedef enum lz_specular_model {
    LZ_SPECULAR_POV,    /* POV-Ray's phong + specular terms (section 2.1) */
    LZ_SPECULAR_PHONG,  /* chapter: (R.V)^n with R = 2N(N.L) - L */
    LZ_SPECULAR_BLINN,  /* chapter: (N.H)^n */
    LZ_SPECULAR_ROMNEY, /* chapter: (N.L)^2 / d^4 */
    LZ_SPECULAR_MODEL_COUNT
} lz_specular_model;

typedef struct lz_finish {
    lz_rgb ambient;         /* default 0.1 */
    lz_rgb emission;        /* default 0 */
    double diffuse;         /* default 0.6 */
    double diffuse_back;    /* `diffuse a, b`: backside diffuse, default 0 */
    double brilliance;      /* default 1 */
    double phong;           /* default 0 */
    double phong_size;      /* default 40 */
    double specular;        /* default 0 */
    double roughness_exp;   /* 1/roughness, default 1/0.05 = 20 */
    double metallic;        /* default 0; `metallic` alone means 1 */
    lz_rgb refl_min;        /* reflection (section 2.2) */
    lz_rgb refl_max;
    int refl_fresnel;       /* bool */
    double refl_falloff;    /* default 1 */
    double refl_inv_exponent; /* stored as 1/exponent, default 1 */
    double refl_metallic;   /* default 0 */
    int conserve_energy;    /* bool */
    /* luz-only extensions (chapter models); LZ_SPECULAR_POV is POV-Ray's own. */
    lz_specular_model specular_model;
    double ks, kn;          /* chapter k_s and exponent n for the non-POV models */
    /* luz-only chapter extensions, continued (issue 5; src/shade/chapter.h).  All zero
     * (off) by default, so POV-Ray's path never sees them. */
    int ks_rule;            /* derive k_s = 1 - k_d (the chapter's k_d + k_s = 1) */
    int ks_fresnel;         /* k_s = Fresnel reflectance at the light's incidence angle */
    double ks_fresnel_ior;  /* ior for ks_fresnel; 0: the object's interior ior */
    int fresnel_split;      /* ray tree children weighted by exact F_r and F_t = 1 - F_r */
    int conductor;          /* Fresnel from the complex index (cond_n + i cond_k) per channel */
    lz_rgb cond_n, cond_k;
} lz_finish;

typedef struct lz_texture {
    lz_pigment pigment;
    lz_finish finish;
    int opaque; /* computed at commit: no filter/transmit anywhere (section 3) */
} lz_texture;

typedef struct lz_interior {
    double ior;           /* default 1 */
    double fade_distance; /* default 0 (no fade) */
    double fade_power;    /* default 0 */
    lz_rgb fade_colour;   /* default 0 */
} lz_interior;

/* ---- shapes (section 9) ---- */

typedef enum lz_shape {
    LZ_SHAPE_SPHERE,
    LZ_SHAPE_PLANE,
    LZ_SHAPE_BOX,
    LZ_SHAPE_CYLINDER,
    LZ_SHAPE_CONE,
    LZ_SHAPE_DISC,
    LZ_SHAPE_TRIANGLE,        /* also smooth_triangle (has_normals) */
    LZ_SHAPE_MESH,            /* an instance of a shared lz_mesh */
    LZ_SHAPE_TORUS,           /* chapter branch (issue 5): geom/torus.c */
    LZ_SHAPE_ISOSURFACE,      /* chapter branch (issue 5): geom/iso.c */
    LZ_SHAPE_COUNT
} lz_shape;

/*
 * Triangle mesh data, shared by every object that instances it (issue: BVH,
 * two levels).  Stored as float like POV-Ray's mesh (section 9).
 */
typedef struct lz_mesh {
    uint32_t nverts, ntris, nnormals;
    float *verts;        /* 3*nverts */
    float *normals;      /* 3*nnormals, unit; NULL if none */
    uint32_t *tris;      /* 3*ntris vertex indices */
    uint32_t *ntris_idx; /* 3*ntris normal indices, or NULL (then flat) */
    uint8_t *flat;       /* per triangle: 1 if its three normals are equal (or none) */
    struct lz_mesh_accel *accel; /* built at commit by bvh/, owned by the mesh */
    int refcount;
    /* luz-only chapter tonalization (issue 5; src/geom/chapter.h): 0 POV-Ray's own. */
    int tonal;           /* LZ_TONAL_* */
    double crease_deg;   /* computed vertex normals average only across flatter edges */
} lz_mesh;

typedef struct lz_object {
    lz_shape shape;
    union {
        struct { lz_vec3 centre; double radius; } sphere;
        struct { lz_vec3 normal; double d; } plane; /* normal unit; surface n.P = d */
        struct { lz_vec3 lo, hi; } box;             /* corners sorted */
        struct { lz_vec3 a, b; double ra, rb; int open; } cone; /* cylinder: ra == rb */
        struct { lz_vec3 centre, normal; double radius, hole; } disc;
        struct {
            lz_vec3 p[3];
            lz_vec3 n[3];     /* smooth_triangle: unit vertex normals */
            int smooth;
        } tri;
        struct { lz_mesh *mesh; int has_inside; lz_vec3 inside_vector; } mesh;
        struct { double major, minor; int sturm; } torus; /* about the y axis */
        struct { const struct lz_iso *iso; } iso; /* owned by the scene (lz_scene_alloc) */
    } u;
    int has_xform;    /* 0: identity */
    lz_xform xform;   /* object -> world */
    lz_texture *texture;  /* owned by the scene; never NULL after commit */
    lz_interior *interior; /* owned by the scene; never NULL after commit (ior 1 default) */
    unsigned flags;   /* LZ_OBJ_* */
    lz_srcpos pos;    /* where the object was written */
    int id;           /* index in scene->objects */
    lz_bbox bounds;   /* world bounds, computed at commit; unbounded for planes */
} lz_object;

enum {
    LZ_OBJ_NO_SHADOW = 1u << 0,
    LZ_OBJ_INVERSE = 1u << 1,
    LZ_OBJ_OPAQUE = 1u << 2,  /* computed at commit */
    LZ_OBJ_OPEN = 1u << 3,    /* reserved */
    LZ_OBJ_NO_IMAGE = 1u << 4,
    LZ_OBJ_NO_REFLECTION = 1u << 5,
    LZ_OBJ_DOUBLE_ILLUMINATE = 1u << 6
};

/* ---- lights (section 5) ---- */

typedef enum lz_light_kind {
    LZ_LIGHT_POINT,
    LZ_LIGHT_SPOT,
    LZ_LIGHT_PARALLEL, /* POV-Ray's `parallel` point light */
    LZ_LIGHT_KIND_COUNT
} lz_light_kind;

typedef struct lz_light {
    lz_light_kind kind;
    int parallel;      /* `parallel` keyword (may combine with spotlight) */
    lz_vec3 pos;
    lz_rgb colour;
    lz_vec3 point_at;  /* default <0,0,1> */
    double radius_deg, falloff_deg, tightness; /* spotlight: 30, 45, 0 */
    double fade_distance, fade_power;          /* default 0, 0 */
    int shadowless;
    /* area_light */
    int area;
    lz_vec3 axis1, axis2;
    int n1, n2;
    int adaptive;      /* default 100 (every grid point) */
    int jitter, circular, orient;
    /* luz-only extensions (chapter): attenuation and spot model. */
    int atten_kind;    /* 0 none (POV), 1: 1/d^2, 2: min(1/(c1+c2 d+c3 d^2),1) */
    double c1, c2, c3;
    lz_rgb ambient;    /* per-light ambient intensity I_a,i (default 0) */
    lz_srcpos pos_src;
    /* luz-only chapter extensions, continued (issue 5; src/light/chapter.h). */
    int chapter_spot;        /* I cos^c(theta) inside the cut-off gamma, 0 outside */
    double spot_exponent;    /* c */
    double spot_cutoff_deg;  /* gamma, the cone's half-angle in degrees (OpenGL's cut-off) */
    int distant;             /* constant-luminance distant light along pos - point_at */
    int area_samples;        /* > 0: stratified-jittered area sampling with this many rays */
    uint32_t area_seed;      /* seed of that sampling (default 0) */
} lz_light;

/* ---- camera (section 1) ---- */

typedef struct lz_camera {
    /* Final vectors after POV-Ray's modifier order and look_at; transforms applied. */
    lz_vec3 location, direction, right, up;
} lz_camera;

typedef struct lz_globals {
    int max_trace_level;  /* default 5, clamped 1..256 */
    double adc_bailout;   /* default 1/255 */
    double assumed_gamma; /* default 1 */
    lz_rgb ambient_light; /* default 1 */
    lz_colour background; /* default black */
    /* #version in effect when parsing ended (POV-Ray's EffectiveLanguageVersion); 0 = unset,
     * read as 3.7.  Below 3.7 the opacity uses the legacy formula (section 2.1). */
    double language_version;
} lz_globals;

typedef struct lz_scene {
    lz_camera camera;
    lz_globals globals;
    lz_object **objects; size_t nobjects, cap_objects;
    lz_light *lights; size_t nlights, cap_lights;
    /* Owned storage: textures, interiors, meshes, strings; freed with the scene. */
    struct lz_pool *pool;
    struct lz_accel *accel; /* built at commit (bvh/) */
    int committed;
    /* The files the scene was read from (the scene file, then its includes), interned. */
    const char **files;
    size_t nfiles, cap_files;
} lz_scene;

/* Defaults (POV-Ray 3.7's, povray-semantics.md). */
void lz_finish_default(lz_finish *f);
void lz_pigment_default(lz_pigment *p); /* solid black */
void lz_interior_default(lz_interior *i);
void lz_light_default(lz_light *l);
void lz_camera_default(lz_camera *c);   /* location 0, direction z, up y, right 1.33 x */
void lz_globals_default(lz_globals *g);

lz_scene *lz_scene_new(void);
void lz_scene_free(lz_scene *s);

/* Storage owned by the scene (NULL on out of memory). */
lz_texture *lz_scene_new_texture(lz_scene *s);  /* default texture: black pigment, default finish */
lz_interior *lz_scene_new_interior(lz_scene *s);
lz_mesh *lz_scene_new_mesh(lz_scene *s);        /* zeroed; arrays allocated by the caller with malloc, owned by the scene afterwards */
const char *lz_scene_intern(lz_scene *s, const char *str);
/* Zeroed storage owned by the scene, freed with it (chapter branch: isosurface data). */
void *lz_scene_alloc(lz_scene *s, size_t size);
/* Adds an object (copied); returns its id or -1 on out of memory. */
int lz_scene_add_object(lz_scene *s, const lz_object *o);
int lz_scene_add_light(lz_scene *s, const lz_light *l);
/* Records a file the scene was read from (once each); 0 on out of memory. */
int lz_scene_add_file(lz_scene *s, const char *path);

#endif

#ifndef LZ_SCENE_COMMIT_DECLARED
#define LZ_SCENE_COMMIT_DECLARED
/*
 * Validates and freezes the scene: default textures and interiors for
 * objects without them, opacity flags (section 3), world bounds, mesh trees
 * and the scene BVH.  Returns 0 on out of memory.  threads: 0 = all cores.
 */
int lz_scene_commit(lz_scene *s, int threads);
#endif
