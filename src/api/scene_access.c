/* SPDX-License-Identifier: MIT */
/*
 * scene_access.c - the internal lz_scene behind a public luz_scene, for the
 * preview (src/preview/preview.h) which rasterises the internal data.
 *
 * struct luz_scene is private to luz.c; its first member is `lz_scene *s`,
 * and C guarantees that a pointer to a struct, converted, points to its
 * first member (C99 6.7.2.1p13).  TEMPORARY: the lead may replace this file
 * by the one-line definition `const lz_scene *lz_api_scene(const luz_scene
 * *sc) { return sc ? sc->s : NULL; }` in luz.c and drop it from
 * src/preview/module.mk.
 */
#include "preview/preview.h"

const lz_scene *lz_api_scene(const luz_scene *sc)
{
    if (!sc)
        return NULL;
    return *(lz_scene *const *)(const void *)sc;
}
