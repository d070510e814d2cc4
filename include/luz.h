/* SPDX-License-Identifier: MIT */
/*
 * luz.h - the whole public API of luz, a ray tracer that renders scenes
 * written in a subset of POV-Ray 3.7's scene language, as POV-Ray would.
 *
 * Lifecycle (as Embree's): create a scene; fill it by loading a .pov file or
 * string, or by the building calls; commit it (validates it and builds the
 * acceleration structure); then render it or trace single rays through it,
 * from any number of threads; destroy it.  Building calls after commit
 * return LUZ_ERR_BAD_STATE.
 *
 * Conventions:
 *   - Every fallible call returns a luz_status.  The library never prints,
 *     exits or aborts.  The message of the last failing call on a scene is
 *     luz_scene_last_error(); scene-file problems are also kept as a list of
 *     diagnostics (severity, file, line, column, message).
 *   - Inputs are copied before a call returns; returned pointers are borrowed
 *     and stay valid until the next call on the same object, unless said.
 *   - Destroying NULL is a no-op.
 *   - Coordinates are POV-Ray's: left-handed, x right, y up, z into the screen.
 *   - A committed scene is read-only and thread-safe; building calls on one
 *     scene must be serialised by the caller.
 */
#ifndef LUZ_H
#define LUZ_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(LUZ_BUILDING_SHARED) && defined(__GNUC__)
#define LUZ_API __attribute__((visibility("default")))
#else
#define LUZ_API
#endif

#define LUZ_VERSION_MAJOR 0
#define LUZ_VERSION_MINOR 1
#define LUZ_VERSION_PATCH 0
#define LUZ_VERSION_STRING "0.1.0"

/* The library's version, to compare with LUZ_VERSION_STRING. */
LUZ_API const char *luz_version_string(void);

/* ------------------------------------------------------------------------ */
/* Status and diagnostics                                                   */

typedef enum luz_status {
    LUZ_OK = 0,
    LUZ_ERR_NOMEM,       /* an allocation failed; the object is unchanged and valid */
    LUZ_ERR_INVALID_ARG, /* NULL where an object is needed, a negative size, NaN ... */
    LUZ_ERR_BAD_STATE,   /* e.g. building after commit, rendering before it */
    LUZ_ERR_IO,          /* a file could not be read or written */
    LUZ_ERR_PARSE,       /* the scene text has errors (see the diagnostics) */
    LUZ_ERR_UNSUPPORTED, /* a feature this build or this version of luz lacks */
    LUZ_ERR_CANCELLED,   /* the progress callback asked to stop */
    LUZ_STATUS_COUNT
} luz_status;

/* Static text for a status ("out of memory", ...). */
LUZ_API const char *luz_status_string(luz_status status);

typedef enum luz_severity {
    LUZ_SEVERITY_NOTE,
    LUZ_SEVERITY_WARNING,
    LUZ_SEVERITY_ERROR,
    LUZ_SEVERITY_COUNT
} luz_severity;

typedef struct luz_diagnostic {
    luz_severity severity;
    const char *file;    /* NULL when the message has no position */
    int line;            /* 1-based; 0 when unknown */
    int column;          /* 1-based; 0 when unknown */
    const char *message; /* the text alone, e.g. "'media' is not supported by luz" */
    const char *text;    /* the printable form, e.g. "a.pov:3:5: error: ..." */
} luz_diagnostic;

/* ------------------------------------------------------------------------ */
/* Plain data                                                               */

typedef struct luz_vec3 {
    double x, y, z;
} luz_vec3;

typedef struct luz_color {
    double r, g, b;
} luz_color;

/* ------------------------------------------------------------------------ */
/* Scenes                                                                   */

typedef struct luz_scene luz_scene;

/* A new, empty scene with POV-Ray's default camera and globals; NULL on out of memory. */
LUZ_API luz_scene *luz_scene_create(void);
LUZ_API void luz_scene_destroy(luz_scene *scene);

/*
 * The message of the last failing call on this scene ("" if none).  For a
 * parse failure it is the first error, "file:line:col: error: ...".
 * Valid until the next call on the scene.
 */
LUZ_API const char *luz_scene_last_error(const luz_scene *scene);

/* Number of diagnostics (errors, warnings, #debug output) kept on the scene. */
LUZ_API size_t luz_scene_diagnostic_count(const luz_scene *scene);
/* Diagnostic i (0-based); its strings live as long as the scene. */
LUZ_API luz_status luz_scene_diagnostic(const luz_scene *scene, size_t i, luz_diagnostic *out);

/* Options for loading .pov scene text.  Zero-initialise or call luz_parse_options_init. */
typedef struct luz_parse_options {
    const char *const *include_dirs; /* searched after the scene's folder, in order */
    size_t include_dir_count;
    int no_system_includes;          /* 1: do not search POV-Ray's installed include folder */
    int image_width, image_height;   /* what image_width/image_height read; 0: 640 x 480 */
} luz_parse_options;

LUZ_API void luz_parse_options_init(luz_parse_options *opt);

/*
 * Parse a POV-Ray scene file into the scene (which must be empty and not
 * committed).  On LUZ_ERR_PARSE the diagnostics hold every error and the
 * scene is left empty and valid.  opt may be NULL.
 */
LUZ_API luz_status luz_scene_load_pov_file(luz_scene *scene, const char *path,
                                           const luz_parse_options *opt);
/* The same from text in memory; name is used in messages (e.g. "<string>"). */
LUZ_API luz_status luz_scene_load_pov_string(luz_scene *scene, const char *text,
                                             const char *name, const luz_parse_options *opt);
/* luz's built-in default scene (mirror and glass spheres over a checker floor). */
LUZ_API luz_status luz_scene_load_default(luz_scene *scene);
/* The text of the built-in default scene, in the scene language. */
LUZ_API const char *luz_default_scene_text(void);

/* ---- building a scene by calls ---- */

/* Camera, as POV-Ray's camera block (perspective). */
typedef struct luz_camera_desc {
    luz_vec3 location;  /* default 0,0,0 */
    luz_vec3 direction; /* default 0,0,1 */
    luz_vec3 right;     /* default 1.33,0,0 */
    luz_vec3 up;        /* default 0,1,0 */
    luz_vec3 sky;       /* default 0,1,0 */
    luz_vec3 look_at;   /* used when has_look_at */
    int has_look_at;
    double angle_deg;   /* horizontal field of view; 0 = keep the direction length */
} luz_camera_desc;

LUZ_API void luz_camera_desc_init(luz_camera_desc *desc);
LUZ_API luz_status luz_scene_set_camera(luz_scene *scene, const luz_camera_desc *desc);

/* Global settings. */
typedef struct luz_globals_desc {
    int max_trace_level;     /* default 5 */
    double adc_bailout;      /* default 1/255 */
    luz_color ambient_light; /* default 1,1,1 */
    luz_color background;    /* default black */
} luz_globals_desc;

LUZ_API void luz_globals_desc_init(luz_globals_desc *desc);
LUZ_API luz_status luz_scene_set_globals(luz_scene *scene, const luz_globals_desc *desc);

/* A material: POV-Ray's pigment (solid or checker), finish and interior. */
typedef struct luz_material_desc {
    luz_color color;          /* default black, as POV-Ray's default pigment */
    double filter, transmit;  /* default 0 */
    int checker;              /* 1: checker of color and color2 */
    luz_color color2;
    double checker_scale;     /* default 1 */
    double ambient;           /* default 0.1 */
    double emission;          /* default 0 */
    double diffuse;           /* default 0.6 */
    double brilliance;        /* default 1 */
    double phong, phong_size; /* default 0, 40 */
    double specular, roughness; /* default 0, 0.05 */
    double metallic;          /* default 0 */
    luz_color reflection;     /* default 0 (plain reflection, min = max) */
    int reflection_fresnel;   /* default 0 */
    int conserve_energy;      /* default 0 */
    double ior;               /* default 1 */
    /* luz-only: the illumination chapter's models (README, "Chapter models"). */
    int specular_model;       /* LUZ_SPECULAR_POV (default), _PHONG, _BLINN or _ROMNEY */
    double ks, kn;            /* chapter k_s and exponent n (Phong, Blinn) */
    double blinn_half_angle_deg; /* > 0: Blinn's n from the half-intensity angle */
    int ks_rule;              /* 1: k_s = 1 - k_d */
    int ks_fresnel;           /* 1: k_s is the Fresnel reflectance at the light's angle */
    double ks_fresnel_ior;    /* its ior; 0: the material's ior */
    int fresnel_split;        /* 1: reflected/refracted children weighted by exact F_r, 1 - F_r */
    int conductor;            /* 1: Fresnel of a conductor with index cond_n + i cond_k */
    luz_color cond_n, cond_k; /* per channel */
} luz_material_desc;

typedef enum luz_specular_model {
    LUZ_SPECULAR_POV,    /* POV-Ray's phong and specular terms */
    LUZ_SPECULAR_PHONG,  /* (R.V)^n, R = 2N(N.L) - L */
    LUZ_SPECULAR_BLINN,  /* (N.H)^n */
    LUZ_SPECULAR_ROMNEY, /* (N.L)^2 / d^4, d the distance to the light in scene units */
    LUZ_SPECULAR_MODEL_COUNT
} luz_specular_model;

LUZ_API void luz_material_desc_init(luz_material_desc *desc);
/* Adds a material; *id receives its id (valid for the scene's life). */
LUZ_API luz_status luz_scene_add_material(luz_scene *scene, const luz_material_desc *desc,
                                          int *id);

/* Shapes: each returns its object id in *id (may be NULL). */
LUZ_API luz_status luz_scene_add_sphere(luz_scene *scene, luz_vec3 centre, double radius,
                                        int material, int *id);
/* The plane normal.P = d (normal need not be unit; d is not divided by its length). */
LUZ_API luz_status luz_scene_add_plane(luz_scene *scene, luz_vec3 normal, double d,
                                       int material, int *id);
LUZ_API luz_status luz_scene_add_box(luz_scene *scene, luz_vec3 corner1, luz_vec3 corner2,
                                     int material, int *id);
LUZ_API luz_status luz_scene_add_triangle(luz_scene *scene, luz_vec3 p1, luz_vec3 p2,
                                          luz_vec3 p3, int material, int *id);
/*
 * A triangle mesh: vertices (3 floats each), triangles (3 indices each) and
 * optionally unit normals per vertex (normals == NULL: flat faces).
 */
LUZ_API luz_status luz_scene_add_mesh(luz_scene *scene, const float *vertices,
                                      size_t vertex_count, const uint32_t *indices,
                                      size_t triangle_count, const float *normals, int material,
                                      int *id);

/*
 * Adds a triangle mesh read from a Wavefront OBJ or PLY file (ascii or
 * binary; told apart by content).  Errors ("file:line: error: ...") go to
 * the diagnostics and luz_scene_last_error.  *id receives the object id.
 */
LUZ_API luz_status luz_scene_add_mesh_file(luz_scene *scene, const char *path, int material,
                                           int *id);

/* POV-Ray's torus about the y axis: major radius (>= 0), minor radius (> 0). */
LUZ_API luz_status luz_scene_add_torus(luz_scene *scene, double major, double minor, int material,
                                       int *id);

/* A scalar function f(x, y, z) for an isosurface; called concurrently from render threads. */
typedef double (*luz_scalar_fn)(void *user, double x, double y, double z);

typedef enum luz_container {
    LUZ_CONTAINER_BOX,    /* the default, box { <-1,-1,-1>, <1,1,1> } */
    LUZ_CONTAINER_SPHERE,
    LUZ_CONTAINER_COUNT
} luz_container;

/* POV-Ray's isosurface: the surface f = threshold inside the container. */
typedef struct luz_isosurface_desc {
    luz_scalar_fn function;   /* required */
    void *user;               /* passed to function */
    luz_container container;
    luz_vec3 box_lo, box_hi;  /* box container */
    luz_vec3 centre;          /* sphere container */
    double radius;
    double threshold;         /* default 0 */
    double accuracy;          /* default 0.001: roots are located to this, as POV-Ray's */
    double max_gradient;      /* default 1.1: must bound |grad f| for no root to be missed */
    int open;                 /* 1: no container surface */
    int max_trace;            /* roots a ray may find, 1 (default) to 4 */
} luz_isosurface_desc;

LUZ_API void luz_isosurface_desc_init(luz_isosurface_desc *desc);
LUZ_API luz_status luz_scene_add_isosurface(luz_scene *scene, const luz_isosurface_desc *desc,
                                            int material, int *id);

/* Flags of luz_scene_load_mesh_framed. */
enum {
    LUZ_MESH_Z_UP = 1u << 0 /* the model is z-up (as San Miguel): turn it (x,y,z) -> (x,z,-y) */
};

/*
 * Loads a mesh file into an empty scene and frames it: a camera looking at
 * the model from the front-left-above so it fills the view for an image of
 * the given aspect (width / height), a key light, a fill light and a
 * checker floor under the model.  For `luz model.ply`.  flags: LUZ_MESH_*.
 */
LUZ_API luz_status luz_scene_load_mesh_framed(luz_scene *scene, const char *path, double aspect,
                                              unsigned flags);

/*
 * An affine transform in POV-Ray's form: p' = p * M, M given by its 12
 * values as in the `matrix` keyword (rows m00 m01 m02, m10.., m20.., and the
 * translation m30 m31 m32).
 */
typedef struct luz_transform {
    double m[12];
} luz_transform;

LUZ_API luz_transform luz_transform_identity(void);
LUZ_API luz_transform luz_transform_translate(luz_vec3 t);
LUZ_API luz_transform luz_transform_scale(luz_vec3 s);
/* Degrees, about x then y then z, as POV-Ray's rotate. */
LUZ_API luz_transform luz_transform_rotate(luz_vec3 degrees);
/* a, then b. */
LUZ_API luz_transform luz_transform_then(luz_transform a, luz_transform b);
/* Applies t after whatever the object already has (its material moves with it). */
LUZ_API luz_status luz_scene_transform_object(luz_scene *scene, int object, luz_transform t);

typedef enum luz_light_kind {
    LUZ_LIGHT_POINT,
    LUZ_LIGHT_SPOT,
    LUZ_LIGHT_PARALLEL,
    LUZ_LIGHT_KIND_COUNT
} luz_light_kind;

typedef struct luz_light_desc {
    luz_light_kind kind;       /* default point */
    luz_vec3 position;
    luz_color color;           /* default 1,1,1 */
    luz_vec3 point_at;         /* spot and parallel; default 0,0,1 */
    double radius_deg;         /* spot: default 30 */
    double falloff_deg;        /* spot: default 45 */
    double tightness;          /* spot: default 0 */
    double fade_distance;      /* default 0: no fade */
    double fade_power;         /* default 0 */
    int shadowless;
    luz_vec3 area_axis1, area_axis2; /* area light when area_n1*area_n2 > 1 */
    int area_n1, area_n2;
    int adaptive;              /* default 100 */
    int circular, orient;
    /* luz-only: the illumination chapter's light models. */
    luz_color ambient;         /* per-light ambient intensity I_a,i; default 0 */
    int attenuation;           /* LUZ_ATTEN_NONE (default), _INVERSE_SQUARE, _QUADRATIC */
    double c1, c2, c3;         /* _QUADRATIC: min(1/(c1 + c2 d + c3 d^2), 1) */
    int chapter_spot;          /* 1: I cos^c(theta) inside the cut-off gamma, 0 outside */
    double spot_exponent;      /* c */
    double spot_cutoff_deg;    /* gamma, the cone's half-angle */
    int distant;               /* 1: a constant-luminance distant light along point_at - position */
    int area_samples;          /* > 0: stratified-jittered area sampling with this many rays */
    unsigned area_seed;        /* its fixed seed */
} luz_light_desc;

typedef enum luz_attenuation {
    LUZ_ATTEN_NONE,
    LUZ_ATTEN_INVERSE_SQUARE,  /* 1/d^2 */
    LUZ_ATTEN_QUADRATIC,       /* min(1/(c1 + c2 d + c3 d^2), 1) */
    LUZ_ATTEN_COUNT
} luz_attenuation;

typedef enum luz_tonalization {
    LUZ_TONAL_POV,     /* POV-Ray's own: smooth where the mesh has normals */
    LUZ_TONAL_FLAT,    /* one colour per triangle */
    LUZ_TONAL_GOURAUD, /* the local model at the vertices, colours interpolated */
    LUZ_TONAL_PHONG,   /* normals interpolated, the model per pixel */
    LUZ_TONAL_COUNT
} luz_tonalization;

/*
 * Sets a mesh object's tonalization; vertex normals are computed
 * (angle-weighted, averaged only across edges flatter than crease_deg) when
 * the mode needs them and the mesh has none.
 */
LUZ_API luz_status luz_scene_set_tonalization(luz_scene *scene, int object,
                                              luz_tonalization mode, double crease_deg);

LUZ_API void luz_light_desc_init(luz_light_desc *desc);
LUZ_API luz_status luz_scene_add_light(luz_scene *scene, const luz_light_desc *desc, int *id);

/*
 * Validates the scene and builds what rendering needs.  After it the scene
 * is read-only.  Committing twice is allowed and does nothing.
 */
LUZ_API luz_status luz_scene_commit(luz_scene *scene);

/* ------------------------------------------------------------------------ */
/* Images                                                                   */

typedef struct luz_image luz_image;

/* A width x height linear float RGB image, black; NULL on out of memory or bad size. */
LUZ_API luz_image *luz_image_create(int width, int height);
LUZ_API void luz_image_destroy(luz_image *image);
LUZ_API int luz_image_width(const luz_image *image);
LUZ_API int luz_image_height(const luz_image *image);
/* Row-major, top row first, 3 floats a pixel (linear, not clamped). */
LUZ_API float *luz_image_pixels(luz_image *image);
LUZ_API const char *luz_image_last_error(const luz_image *image);

/*
 * Extra layers an image can carry beside its colour (computed by luz_render
 * when asked for in luz_render_options.layers, written as named layers of
 * an EXR file), all from the primary ray through each pixel centre.
 */
typedef enum luz_layer {
    LUZ_LAYER_DEPTH,       /* 1 channel: distance along the primary ray; +inf on a miss */
    LUZ_LAYER_NORMAL,      /* 3: world-space unit normal facing the viewer; 0 on a miss */
    LUZ_LAYER_ALBEDO,      /* 3: the pigment colour at the first hit */
    LUZ_LAYER_ILLUMINANCE, /* 3: sum of I_i * f_at,i * cos(theta_i) there, shadows included */
    LUZ_LAYER_OBJECT,      /* 1: the object id + 1; 0 on a miss */
    LUZ_LAYER_COUNT
} luz_layer;

/* The layer's name ("depth", "normal", ...), or NULL. */
LUZ_API const char *luz_layer_name(luz_layer layer);
/*
 * The pixels of a layer (row-major from the top, *channels floats a pixel),
 * or NULL if the last render did not compute it.  Borrowed from the image.
 */
LUZ_API const float *luz_image_layer(const luz_image *image, luz_layer layer, int *channels);

typedef enum luz_exr_compression {
    LUZ_EXR_ZIP,  /* the default */
    LUZ_EXR_PIZ,
    LUZ_EXR_NONE,
    LUZ_EXR_COMPRESSION_COUNT
} luz_exr_compression;

typedef struct luz_write_options {
    int bits;   /* 0 (default): the format's own (8 for PNG/PPM, half for EXR);
                   8 or 16 for PNG and PPM; 16 (half) or 32 (float) for EXR */
    int linear; /* 1: write linear values (POV-Ray's File_Gamma=1.0); 0: sRGB.  PFM and
                   EXR are always linear and unclamped */
    luz_exr_compression exr_compression; /* default zip */
    unsigned exr_layers; /* layers to write into an EXR file (bits 1u << LUZ_LAYER_...);
                            each must have been computed by the render */
} luz_write_options;

LUZ_API void luz_write_options_init(luz_write_options *opt);
/*
 * Writes the image; the format comes from the extension (.png, .ppm, .pfm,
 * and .exr in builds with OpenEXR).
 * The file is written under a temporary name beside the target and renamed,
 * so a failure never leaves a half-written file.  opt may be NULL.
 * Returns LUZ_ERR_UNSUPPORTED for an unknown extension or .exr in a build
 * without OpenEXR, LUZ_ERR_INVALID_ARG for bits with .pfm.
 */
LUZ_API luz_status luz_image_write(luz_image *image, const char *path,
                                   const luz_write_options *opt);

/* ------------------------------------------------------------------------ */
/* Rendering                                                                */

/*
 * Progress callback: called on the calling thread of luz_render as rows
 * complete.  Return non-zero to cancel (luz_render then returns
 * LUZ_ERR_CANCELLED soon after).
 */
typedef int (*luz_progress_fn)(void *user, int rows_done, int rows_total);

typedef struct luz_render_options {
    int width, height;   /* default 640 x 480 */
    int threads;         /* 0 = all cores, 1 = the calling thread only */
    int antialias;       /* 0 off (default); 1: POV-Ray's method 1 (adaptive) */
    double aa_threshold; /* default 0.3 */
    int aa_depth;        /* +R, default 3 */
    int jitter;          /* default 1 when AA is on; luz's own reproducible jitter */
    luz_progress_fn progress;
    void *progress_user;
    unsigned layers;     /* extra layers to compute: bits (1u << LUZ_LAYER_...); default 0 */
} luz_render_options;

LUZ_API void luz_render_options_init(luz_render_options *opt);

/*
 * Renders the committed scene into image, which is resized to the options'
 * size.  The result is bit-identical for any thread count.
 */
LUZ_API luz_status luz_render(luz_scene *scene, const luz_render_options *opt,
                              luz_image *image);

/* ---- single rays ---- */

typedef struct luz_hit {
    int hit;         /* 0: the ray hit nothing */
    double t;        /* distance along the (normalised) direction */
    int object;      /* object id */
    luz_vec3 point;  /* world-space hit point */
    luz_vec3 normal; /* unit shading normal, facing the ray */
} luz_hit;

/* Nearest hit of the ray (direction normalised by luz) beyond POV-Ray's 1e-4. */
LUZ_API luz_status luz_scene_intersect(luz_scene *scene, luz_vec3 origin,
                                       luz_vec3 direction, luz_hit *hit);
/* The colour a primary ray along origin + t*direction returns. */
LUZ_API luz_status luz_scene_trace(luz_scene *scene, luz_vec3 origin, luz_vec3 direction,
                                   luz_color *color);

/*
 * Explains pixel (x, y) (0-based from the top-left) of a width x height
 * render: writes the binary ray tree, one node a line, through write().
 */
typedef void (*luz_text_fn)(void *user, const char *text);
LUZ_API luz_status luz_scene_explain_pixel(luz_scene *scene, const luz_render_options *opt,
                                           int x, int y, luz_text_fn write, void *user);

/* ------------------------------------------------------------------------ */
/* Optional features: OpenGL previews and OpenEXR                           */

/*
 * 1 if this build has the optional feature: "openexr" (.exr output),
 * "osmesa" (luz_render_preview_gl), "glfw" (luz_window_run); else 0.
 */
LUZ_API int luz_has_feature(const char *name);

/*
 * Rasterises the committed scene with OpenGL's fixed-function pipeline
 * through OSMesa, offscreen: POV-Ray's camera as a projection, lights as GL
 * lights, finishes as GL materials, Gouraud shading.  Shadows, reflection
 * and refraction are absent by nature.  The image is resized to the
 * options' size.  LUZ_ERR_UNSUPPORTED in a build without OSMesa (the
 * message names the Debian package).
 */
LUZ_API luz_status luz_render_preview_gl(luz_scene *scene, const luz_render_options *opt,
                                         luz_image *image);

typedef struct luz_window_options {
    luz_render_options render; /* size (also the window's), threads, anti-aliasing */
    const char *title;         /* default "luz" */
    const char *save_path;     /* the S key writes the image here; NULL: S does nothing */
    int save_bits;             /* as luz_write_options */
    int save_linear;
    const char *watch_path;    /* non-NULL: re-render when this scene file or its includes change */
    const luz_parse_options *watch_parse; /* options for re-loading it */
} luz_window_options;

LUZ_API void luz_window_options_init(luz_window_options *opt);

/*
 * Opens a window showing the ray-traced image filling in progressively
 * (progress in the title bar).  Keys: R re-render, S save, Q/Esc quit;
 * dragging orbits the camera around its look_at point (GL preview while
 * dragging, ray tracing again on release).  Returns when the window is
 * closed.  LUZ_ERR_UNSUPPORTED without GLFW or without a display.
 */
LUZ_API luz_status luz_window_run(luz_scene *scene, const luz_window_options *opt);

#ifdef __cplusplus
}
#endif

#endif
