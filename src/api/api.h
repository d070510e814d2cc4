/* SPDX-License-Identifier: MIT */
/*
 * api.h - what the files of src/api share: the public objects' insides.
 */
#ifndef LZ_API_API_H
#define LZ_API_API_H

#include "luz.h"
#include "trace/trace.h"

/* Records the message of a failing call on the scene (NULL allowed) and returns st. */
luz_status lz_api_fail(luz_scene *sc, luz_status st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/*
 * For the calls that make an image of a scene: commits the scene if
 * needed, checks the options into *p and resizes the image to their size.
 */
luz_status lz_api_prepare(luz_scene *sc, const luz_render_options *opt, luz_image *im,
                          lz_render_params *p);

struct lz_diag_list;
struct lz_mesh;
/* The scene's diagnostics list, for loaders that report into it. */
struct lz_diag_list *lz_api_diags(luz_scene *sc);
/* Like lz_api_fail with the first error diagnostic as the message (or what). */
luz_status lz_api_fail_diag(luz_scene *sc, luz_status st, const char *what);
/*
 * Adds an object instancing the mesh arrays of *m, which move into the
 * scene (m's array pointers are cleared).  material as luz_scene_add_*.
 */
luz_status lz_api_add_loaded_mesh(luz_scene *sc, struct lz_mesh *m, int material, int *id);

#endif
