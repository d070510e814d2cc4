/* SPDX-License-Identifier: MIT */
/*
 * chapter.h - the luz-only scene syntax of the illumination chapter
 * (issue 5), meant to be written inside `#ifdef (luz) ... #end` so that
 * POV-Ray skips it.  The words are plain identifiers to the scanner (not
 * POV-Ray keywords); the finish, light_source and mesh parsers offer them
 * to these functions through one-line hooks.
 *
 * finish { ...
 *   specular_model pov | phong | blinn | romney   highlight term f_s (default pov)
 *   ks K                 chapter k_s (default 0)
 *   kn N                 exponent n of phong / blinn
 *   blinn_half_angle B   n = -ln 2 / ln(cos B), B in degrees (0 < B < 90); selects blinn
 *                        when no model was chosen
 *   ks_rule              derive k_s = 1 - k_d (the chapter's k_d + k_s = 1)
 *   ks_fresnel [IOR]     k_s = Fresnel reflectance at the light's incidence angle (IOR, or
 *                        the object's interior ior); selects blinn when no model was chosen
 *   fresnel_split [on|off]  reflected / transmitted children weighted by exact F_r, 1 - F_r
 *   conductor <n_r,n_g,n_b>, <k_r,k_g,k_b>  complex index per channel for the Fresnel terms
 * }
 * light_source { ...
 *   ambient COLOUR                      per-light ambient I_a,i (default 0)
 *   attenuation none | inverse_square | quadratic C1, C2, C3
 *   spot_exponent C  spot_cutoff GAMMA  the chapter spot I cos^C(theta), theta <= GAMMA (deg)
 *   distant                             constant-luminance distant light along location - point_at
 *   area_samples N  area_seed S         stratified-jittered area_light sampling
 * }
 * mesh / mesh2 { triangles or lists ...      (after them, among the object modifiers)
 *   tonalization pov | flat | gouraud | phong   crease_angle DEG (default 60)
 * }
 * A finish using a chapter model warns (with the position) when k_a, k_d or
 * k_s lies outside [0, 1].
 */
#ifndef LZ_PARSER_CHAPTER_H
#define LZ_PARSER_CHAPTER_H

#include "parser/pstate.h"

/* 1 if t is one of the chapter's finish words (so not a declared finish's name). */
int lz_pov_chapter_finish_word(const lz_pov_tok *t);
/* t: the peeked token in a finish body; takes it and its values and returns 1 if it is a chapter word. */
int lz_pov_chapter_finish_item(lz_pov *P, lz_finish *f, const lz_pov_tok *t);
/* After a finish body: derived values and the [0,1] warnings, reported at `at`. */
void lz_pov_chapter_finish_done(lz_pov *P, lz_finish *f, const lz_pov_tok *at);
/* t: the token just taken in a light_source; returns 1 if it was a chapter word (values taken). */
int lz_pov_chapter_light_item(lz_pov *P, lz_light *l, const lz_pov_tok *t);
/* After a light_source body: consistency of the chapter settings. */
void lz_pov_chapter_light_done(lz_pov *P, lz_light *l, const lz_pov_tok *at);
/* In a mesh or mesh2 after its triangles: takes one chapter word and its value (1), or nothing (0). */
int lz_pov_chapter_mesh_item(lz_pov *P, lz_pov_obj *ob);
/* After a mesh body: computed vertex normals for gouraud / phong meshes without normals. */
void lz_pov_chapter_mesh_done(lz_pov *P, lz_pov_obj *ob, const lz_pov_tok *kw);

/* torus { R, r [sturm] ... }: the parameters after the '{' (the torus is luz's, issue 5). */
int lz_pov_chapter_torus_params(lz_pov *P, lz_pov_obj *ob);

/* isosurface { function { ... } contained_by { box | sphere } threshold accuracy max_gradient open }. */
lz_pov_obj *lz_pov_chapter_parse_isosurface(lz_pov *P, const lz_pov_tok *kw);
/* 1 if t is the word `function` (a POV-Ray keyword luz leaves to this file). */
int lz_pov_chapter_function_start(const lz_pov_tok *t);
/* After `function`: [ (a, b, c) ] { expression }: compiled, stored in the scene. */
const struct lz_fn *lz_pov_chapter_function(lz_pov *P);

#endif
