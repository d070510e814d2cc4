/* SPDX-License-Identifier: MIT */
/* aov.h - the extra image layers (depth, normal, albedo, illuminance, object id); see aov.c. */
#ifndef LZ_TRACE_AOV_H
#define LZ_TRACE_AOV_H

#include "luz.h"
#include "scene/scene.h"

typedef enum lz_aov {
    LZ_AOV_DEPTH,
    LZ_AOV_NORMAL,
    LZ_AOV_ALBEDO,
    LZ_AOV_ILLUMINANCE,
    LZ_AOV_OBJECT,
    LZ_AOV_COUNT
} lz_aov;

/* 1 (depth, object) or 3 (normal, albedo, illuminance). */
int lz_aov_channels(lz_aov kind);
/* The layer's name in files: "depth", "normal", ... */
const char *lz_aov_name(lz_aov kind);

/*
 * Fills out[k] (w*h*channels floats, or NULL to skip) for every layer k in
 * mask (bit k) of the committed scene s.  LUZ_ERR_NOMEM on out of memory.
 */
luz_status lz_render_aovs(const lz_scene *s, int w, int h, unsigned mask, float *const out[]);

#endif
