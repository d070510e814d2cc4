/* SPDX-License-Identifier: MIT */
/*
 * preview.h - luz's OpenGL previews of a committed scene.
 *
 * Two optional front ends share one fixed-function rasteriser (gldraw.c):
 *   - lz_preview_osmesa renders offscreen through OSMesa (`luz --preview-gl`),
 *     headless, into a float RGB image;
 *   - lz_preview_window opens a GLFW window (`luz --window`) showing luz's
 *     ray-traced image filling in coarse to fine, with the GL preview drawn
 *     while the camera is orbited with the mouse.
 * What GL draws is POV-Ray's local model with Gouraud shading only: the
 * preview has no shadows, no reflection and no refraction (they need rays;
 * filter/transmit are seen straight through), and lights, finishes and the
 * camera are mapped as gldraw.c explains.
 *
 * Only the files of src/preview include GL, OSMesa or GLFW headers.  A build without
 * a library keeps these functions; they then return LUZ_ERR_UNSUPPORTED with
 * a message naming the Debian package to install (none.c).  The build sets
 * LUZ_HAVE_OSMESA and LUZ_HAVE_GLFW (0/1) for the preview files only.
 */
#ifndef LZ_PREVIEW_PREVIEW_H
#define LZ_PREVIEW_PREVIEW_H

#include <stddef.h>

#include "luz.h"
#include "scene/scene.h"

/* Text for --help and the README: what the GL preview shows and what it cannot. */
extern const char lz_preview_help[];

/*
 * The internal scene behind a public one (src/api/scene_access.c), so the
 * CLI can hand a parsed luz_scene to the preview.  NULL for NULL.
 */
const lz_scene *lz_api_scene(const luz_scene *scene);

/* 1 if this build has the OSMesa preview / the GLFW window. */
int lz_preview_have_osmesa(void);
int lz_preview_have_window(void);

/*
 * Rasterises the committed scene s with OpenGL's fixed-function pipeline
 * into rgb_out (w*h*3 floats, row-major, top row first, linear values in
 * [0,1]: GL clamps lit colours to 1).  Camera, lights and finishes follow
 * the mapping in gldraw.c.  On failure writes a message to err (if not NULL)
 * and returns LUZ_ERR_INVALID_ARG, LUZ_ERR_NOMEM, LUZ_ERR_UNSUPPORTED (no
 * OSMesa in this build, or a size OSMesa cannot hold) or LUZ_ERR_IO (the GL
 * context failed).  On success err may hold a note (e.g. lights beyond GL's
 * eight were dropped), or "".
 */
luz_status lz_preview_osmesa(const lz_scene *s, int w, int h, float *rgb_out, char *err,
                             size_t errsize);

/* The same through an explicit camera instead of s->camera. */
luz_status lz_preview_osmesa_camera(const lz_scene *s, const lz_camera *cam, int w, int h,
                                    float *rgb_out, char *err, size_t errsize);

/*
 * --watch: called about 4 times a second from the window's thread.  Return 0
 * when nothing changed.  When the scene files changed, re-parse and commit,
 * store the new scene in *scene and return 1 (the window re-renders it; the
 * previous scene must stay valid until the next successful call or until
 * lz_preview_window returns), or return -1 if the new files fail to load
 * (the window keeps the old scene and shows the message in the title).
 */
typedef int (*lz_watch_fn)(void *user, const lz_scene **scene, char *msg, size_t msgsize);

/* S key: save the finished image (w*h*3 linear floats, top row first). Returns 0 on success. */
typedef int (*lz_save_fn)(void *user, const float *rgb, int w, int h, char *msg,
                          size_t msgsize);

typedef struct lz_window_opts {
    int width, height;       /* image size, also the window's client size; default 640x480 */
    int threads;             /* ray-tracing threads; 0 = all cores */
    int antialias;           /* 1: after the progressive passes, a full lz_render with AA */
    double aa_threshold;     /* as lz_render_params */
    int aa_depth;
    const char *title;       /* e.g. the scene file name; default "luz" */
    int has_look_at;         /* orbit centre given */
    lz_vec3 look_at;         /* orbit centre; without it: the first surface on the view axis
                                (else location + direction) */
    int display_linear;      /* 1: show linear values; 0 (default): sRGB-encode as the PNG writer */
    lz_save_fn save;         /* S key; NULL: S does nothing */
    void *save_user;
    lz_watch_fn watch;       /* --watch; NULL: off */
    void *watch_user;
    /* For tests and scripted use. */
    int exit_when_done;      /* close once the first render is complete and shown */
    unsigned char *capture;  /* if not NULL: receives w*h*3 bytes of the final frame (glReadPixels, top row first) */
    unsigned char *capture_gl; /* if not NULL: receives the GL preview as GL drew it in the window (w*h*3 bytes, linear) */
    const char *test_keys;   /* keys pressed one per finished render, e.g. "RS" (R, S, Q) */
    int test_drag;           /* 1: script a drag by (test_drag_dx, test_drag_dy) pixels at start */
    double test_drag_dx, test_drag_dy; /* (capture_gl then gets the frame drawn while dragging) */
} lz_window_opts;

void lz_window_opts_init(lz_window_opts *o);

/*
 * The orbit of a mouse drag: c0 turned rigidly around centre, pitch radians
 * about its right vector, then yaw radians about its up vector.  Lengths
 * and handedness of the camera vectors are kept.
 */
lz_camera lz_preview_orbit(const lz_camera *c0, lz_vec3 centre, double yaw, double pitch);

/*
 * Opens a window on scene s and runs until it is closed (Q, Esc, the close
 * button, or exit_when_done).  Returns LUZ_OK, LUZ_ERR_UNSUPPORTED (no GLFW
 * in this build, or no display: the message says which) or LUZ_ERR_NOMEM.
 */
luz_status lz_preview_window(const lz_scene *s, const lz_window_opts *o, char *err,
                             size_t errsize);

/*
 * --watch for a scene file (support.c): lz_scene_watch_poll is an
 * lz_watch_fn taking an lz_scene_watch as user.  It re-parses and commits
 * the scene when the modification time of the scene file or of a file it
 * included changes (lz_scene_watch_track takes that list from a loaded
 * scene), and owns the scenes it loads; free them with lz_scene_watch_free
 * after lz_preview_window returns.  report (optional) sees every loaded
 * scene, e.g. to print its diagnostics.
 */
enum { LZ_WATCH_MAX_FILES = 64 };

typedef struct lz_scene_watch {
    const char *path;
    const luz_parse_options *popt;
    long long sec;   /* the scene file's modification time */
    long nsec;
    int nfiles;      /* included files, with their modification times */
    char *files[LZ_WATCH_MAX_FILES];
    long long fsec[LZ_WATCH_MAX_FILES];
    long fnsec[LZ_WATCH_MAX_FILES];
    luz_scene *cur, *old;
    void (*report)(void *user, const luz_scene *scene);
    void *report_user;
} lz_scene_watch;

void lz_scene_watch_init(lz_scene_watch *w, const char *path, const luz_parse_options *popt);
int lz_scene_watch_poll(void *user, const lz_scene **scene, char *msg, size_t msgsize);
/* Watches the files s was read from too (besides the scene file itself). */
void lz_scene_watch_track(lz_scene_watch *w, const lz_scene *s);
void lz_scene_watch_free(lz_scene_watch *w);

/* The S key (support.c): lz_save_file is an lz_save_fn taking an lz_save_target as user. */
typedef struct lz_save_target {
    const char *path; /* format from the extension, as luz_image_write */
    int bits;         /* as lz_image_write: 8 or 16, 0 = the format's default */
    int linear;       /* 1: linear values (File_Gamma=1.0) */
} lz_save_target;

int lz_save_file(void *user, const float *rgb, int w, int h, char *msg, size_t msgsize);

#endif
