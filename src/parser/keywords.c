/* SPDX-License-Identifier: MIT */
/*
 * keywords.c - keyword lookup: an open-addressing hash table built once per
 * parse, holding luz's keywords and POV-Ray 3.7's other reserved words
 * (those map to KW_UNSUPPORTED, see keywords.h).
 */
#include "parser/keywords.h"

#include <string.h>

#define LZ_POV_KW_NAME(n) #n,
static const char *const kw_names[] = { "", LZ_POV_KEYWORDS(LZ_POV_KW_NAME) "unsupported" };
#undef LZ_POV_KW_NAME

/* POV-Ray 3.7 reserved words that luz does not implement. */
static const char *const unsupported[] = {
    "aa_level", "aa_threshold", "absorption", "accuracy", "agate", "agate_turb", "all",
    "all_intersections", "alpha", "altitude", "always_sample", "aoi", "aperture", "append",
    "arc_angle", "area_illumination", "ascii", "average", "b_spline", "bezier_spline",
    "bicubic_patch", "black_hole", "blob", "blur_samples", "bounded_by", "boxed", "bozo",
    "brick", "brick_size", "brightness", "bump_map", "bump_size", "bumps", "camera_direction",
    "camera_location", "camera_right", "camera_type", "camera_up", "caustics", "cells",
    "collect", "color_map", "colour_map", "component", "composite", "contained_by",
    "control0", "control1", "count", "crackle", "crand", "cube", "cubic",
    "cubic_spline", "cubic_wave", "cutaway_textures", "cylindrical", "datetime", "density",
    "density_file", "density_map", "dents", "df3", "difference", "sphere_sweep", "lemon", "reflection_dummy", "dispersion", "dispersion_samples",
    "dist_exp", "distance", "eccentricity", "error_bound", "evaluate", "expand_thresholds",
    "extinction", "face_indices_dummy", "facets", "fclose", "file_gamma", "fisheye",
    "flatness", "flip", "focal_point", "fog", "fog_alt", "fog_offset", "fog_type", "fopen",
    "form", "fresnel_dummy", "function", "gamma", "gather", "gif", "global_lights",
    "gradient", "granite", "gray_threshold", "height_field", "hexagon", "hypercomplex",
    "iff", "image_map", "image_pattern", "importance", "inside", "interior_texture",
    "interpolate", "intersection", "intervals", "irid", "jpeg", "julia",
    "julia_fractal", "lambda", "lathe", "leopard", "linear_spline", "linear_sweep",
    "load_file", "looks_like", "low_error_factor", "magnet", "major_radius", "mandel",
    "map_type", "marble", "material_map", "max_extent", "max_gradient", "max_iteration",
    "max_sample", "media", "media_attenuation", "media_interaction", "merge", "method",
    "min_extent", "minimum_reuse", "mm_per_unit", "mortar", "natural_spline", "nearest_count",
    "no_bump_scale", "no_radiosity", "noise_generator_dummy", "normal", "normal_map",
    "octaves", "offset", "omega", "omnimax", "onion", "orthographic", "panoramic",
    "parametric", "pass_through", "pattern", "pavement", "pgm", "phase", "photons",
    "pigment_map", "pigment_pattern", "planar", "png", "point_at_dummy", "poly",
    "poly_wave", "polygon", "pot", "povray_dummy", "precision", "precompute", "pretrace_end",
    "pretrace_start", "prism", "prod", "projected_through", "pwr", "quadratic_spline",
    "quadric", "quartic", "quaternion", "quilted", "radial", "radiosity", "rainbow", "ramp_wave",
    "ratio", "read", "reciprocal", "recursion_limit", "refraction", "render",
    "repeat", "ripples", "samples", "save_file", "scallop_wave", "scattering",
    "shadowless_dummy", "sine_wave", "sint16be", "sint16le", "sint32be", "sint32le", "sint8",
    "sky_sphere", "slice", "slope", "slope_map", "smooth", "sor", "spacing",
    "specular_dummy", "spherical", "spiral1", "spiral2", "spline", "split_union",
    "spotted", "square", "statistics", "strength", "subsurface", "sum", "superellipsoid",
    "sys", "tga", "thickness", "threshold", "tiff", "tile2", "tiles", "tolerance", "toroidal",
    "trace", "translucency", "triangular", "ttf", "turb_depth", "turbulence",
    "uint16be", "uint16le", "uint8", "ultra_wide_angle", "use_alpha", "use_color",
    "use_colour", "use_index", "utf8", "uv_mapping", "variance", "vturbulence", "warp",
    "water_level", "waves", "wood", "wrinkles", "write", "emission_dummy",
    "fopen_dummy", "text", "lambda_dummy", "cylindrical_dummy", "ovus", "mesh_camera",
    "user_defined", "cubic_dummy", "brick_dummy", "fade_dummy", "nested_dummy", "clipped_by",
    "image_pattern_dummy", "texture_list", "texture_map", "normal_dummy", "finish_dummy",
    "conic_sweep", "uv_dummy", "adaptive_dummy", "exterior", "autostop", "ambient_dummy",
};

static unsigned hash(const char *s, int len)
{
    unsigned h = 2166136261u;
    for (int i = 0; i < len; i++)
        h = (h ^ (unsigned char)s[i]) * 16777619u;
    return h;
}

static void insert(kw_table *t, const char *name, int id)
{
    int len = (int)strlen(name);
    unsigned i = hash(name, len) & (LZ_POV_KWT_SIZE - 1);
    while (t->name[i]) {
        if (t->len[i] == len && memcmp(t->name[i], name, (size_t)len) == 0)
            return; /* first definition wins: luz's own keywords go in first */
        i = (i + 1) & (LZ_POV_KWT_SIZE - 1);
    }
    t->name[i] = name;
    t->len[i] = (unsigned char)len;
    t->id[i] = (short)id;
}

void lz_pov_kw_init(kw_table *t)
{
    memset(t, 0, sizeof *t);
    for (int k = 1; k < KW_UNSUPPORTED; k++)
        insert(t, kw_names[k], k);
    for (size_t k = 0; k < sizeof unsupported / sizeof unsupported[0]; k++)
        if (!strstr(unsupported[k], "_dummy"))
            insert(t, unsupported[k], KW_UNSUPPORTED);
}

int lz_pov_kw_lookup(const kw_table *t, const char *s, int len)
{
    if (len > 40)
        return KW_NONE;
    unsigned i = hash(s, len) & (LZ_POV_KWT_SIZE - 1);
    while (t->name[i]) {
        if (t->len[i] == len && memcmp(t->name[i], s, (size_t)len) == 0)
            return t->id[i];
        i = (i + 1) & (LZ_POV_KWT_SIZE - 1);
    }
    return KW_NONE;
}

const char *lz_pov_kw_name(int kw)
{
    return kw > 0 && kw <= KW_UNSUPPORTED ? kw_names[kw] : "?";
}
