/* SPDX-License-Identifier: MIT */
/*
 * parser.c - the entry points and the top level of a scene file: objects,
 * lights, camera, background, global_settings.  See pstate.h for how the
 * parser's files fit together.
 */
#include "parser/parser.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#include "parser/pstate.h"

/* ---- background, global_settings (section 7) ---- */

static void parse_background(lz_pov *P)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'background'");
    P->scene->globals.background = lz_pov_round_colour(lz_pov_colour(P));
    lz_pov_close(P, &open, "background");
}

static int clamp_int(double v, int lo, int hi)
{
    return v < lo ? lo : v > hi ? hi : (int)v;
}

static void global_item(lz_pov *P, const lz_pov_tok *kw)
{
    lz_globals *g = &P->scene->globals;
    switch (kw->kw) {
    case KW_max_trace_level: g->max_trace_level = clamp_int(lz_pov_float(P), 1, 256); return;
    case KW_adc_bailout: g->adc_bailout = lz_pov_float(P); return;
    case KW_assumed_gamma:
        g->assumed_gamma = lz_pov_float(P);
        P->gamma_set = 1;
        return;
    case KW_ambient_light: g->ambient_light = lz_pov_round_rgb(lz_pov_colour(P)); return;
    /*
     * Accepted and ignored because they cannot change a luz render:
     * charset (string decoding of text objects), noise_generator and
     * number_of_waves (patterns other than checker), hf_gray_16 (height
     * field output), irid_wavelength (irid), max_intersections (obsolete).
     */
    case KW_charset: lz_pov_next(P); return;
    case KW_noise_generator:
    case KW_number_of_waves:
    case KW_max_intersections: lz_pov_float(P); return;
    case KW_hf_gray_16:
        if (lz_pov_starts_float(P))
            lz_pov_float(P);
        return;
    case KW_irid_wavelength: lz_pov_colour(P); return;
    default:
        /* radiosity, photons, subsurface, mm_per_unit ... */
        lz_pov_unsupported(P, kw);
        if (lz_pov_peek(P)->type == '{')
            lz_pov_skip_block(P);
        else if (lz_pov_starts_float(P))
            lz_pov_float(P);
        return;
    }
}

static void parse_global_settings(lz_pov *P)
{
    lz_pov_tok open = *lz_pov_expect(P, '{', "after 'global_settings'");
    for (;;) {
        lz_pov_tok kw = *lz_pov_next(P);
        if (kw.type != TK_KW) {
            lz_pov_unget(P);
            break;
        }
        global_item(P, &kw);
    }
    lz_pov_close(P, &open, "global_settings");
}

/* ---- top level ---- */

static void statement(lz_pov *P, const lz_pov_tok *t)
{
    char b[64];
    if (t->type == TK_KW) {
        if (lz_pov_is_object_kw(t->kw)) {
            P->temp = 1; /* the prototypes only live until they are in the scene */
            lz_pov_emit(P, lz_pov_parse_object(P, t));
            P->temp = 0;
            lz_pov_temp_reset(P);
            return;
        }
        switch (t->kw) {
        case KW_camera: {
            P->temp = 1;
            lz_pov_camera *c = lz_pov_parse_camera(P, NULL);
            lz_pov_camera_store(P, c);
            P->temp = 0;
            lz_pov_temp_reset(P);
            return;
        }
        case KW_background: parse_background(P); return;
        case KW_global_settings: parse_global_settings(P); return;
        case KW_UNSUPPORTED:
            lz_pov_unsupported(P, t);
            if (lz_pov_peek(P)->type != '{')
                lz_pov_fatal_at(P, t, "cannot go on after '%.*s'", t->len, t->s);
            lz_pov_skip_block(P);
            return;
        default: break;
        }
    }
    if (t->type == ';')
        return;
    if (t->type == TK_IDENT) {
        lz_pov_sym *s = lz_pov_lookup(P, t->s, t->len);
        if (!s)
            lz_pov_fatal_at(P, t, "unknown identifier '%.*s'", t->len, t->s);
        if (s->val.type == PV_OBJECT)
            lz_pov_fatal_at(P, t, "a declared object is placed with object { %.*s }", t->len, t->s);
    }
    lz_pov_fatal_at(P, t, "expected an object, light_source, camera, background or global_settings, "
                      "found %s", lz_pov_tok_desc(P, t, b, sizeof b));
}

static void predeclare(lz_pov *P)
{
    /* luz-only blocks: #ifdef (luz) ... #end; POV-Ray skips them */
    lz_pov_sym *s = lz_pov_define(P, "luz", 3, 0);
    s->val.type = PV_NUM;
    s->val.n = 1;
    s->val.v[0] = 1;
}

static void release(lz_pov *P)
{
    lz_pov_src *s = P->srcs;
    while (s) {
        lz_pov_src *n = s->next;
        if (s->mapped)
            munmap(s->text, s->len);
        else
            free(s->text);
        s = n;
    }
    P->srcs = NULL;
    lz_pov_arena_free(P);
}

static luz_status run(lz_scene *s, const char *path, const char *text, const char *name,
                      const lz_parse_opts *opt, lz_diag_list *d)
{
    lz_pov *P = calloc(1, sizeof *P);
    if (!P) {
        lz_diag_add(d, LUZ_SEVERITY_ERROR, name, 0, 0, "out of memory");
        return LUZ_ERR_NOMEM;
    }
    P->scene = s;
    P->diag = d;
    if (opt)
        P->opt = *opt;
    P->version = 3.7;
    lz_pigment_default(&P->deftex.pigment);
    lz_finish_default(&P->deftex.finish);
    lz_pov_kw_init(&P->kwt);
    luz_status st = LUZ_OK;
    if (setjmp(P->fail) == 0) {
        lz_pov_symtab_init(P);
        predeclare(P);
        lz_pov_src *src;
        if (path) {
            src = lz_pov_load_file(P, path, NULL);
            if (!src) {
                lz_diag_add(d, LUZ_SEVERITY_ERROR, path, 0, 0, "cannot open '%s': %s", path,
                            strerror(errno));
                release(P);
                free(P);
                return LUZ_ERR_IO;
            }
        } else {
            src = lz_pov_add_text(P, text, name ? name : "<string>");
        }
        P->main_dir = src->dir;
        lz_pov_push_frame(P, src, src->text, 1, src->text, FR_FILE);
        for (;;) {
            lz_pov_tok t = *lz_pov_next(P);
            if (t.type == TK_EOF)
                break;
            statement(P, &t);
        }
        lz_pov_debug_flush(P);
        s->globals.language_version = P->version;
        if (P->version >= 3.7 - 1e-9 && !P->gamma_set)
            lz_diag_add(d, LUZ_SEVERITY_WARNING, P->frames[0].src->name, 0, 0,
                        "assumed_gamma not specified in this #version 3.7 scene: 1.0 is "
                        "used (as POV-Ray does)");
    }
    lz_pov_debug_flush(P); /* also after an error: what #debug printed so far */
    if (P->nerrors)
        st = LUZ_ERR_PARSE;
    release(P);
    free(P);
    return st;
}

luz_status lz_parse_file(lz_scene *s, const char *path, const lz_parse_opts *opt,
                         lz_diag_list *d)
{
    return run(s, path, NULL, path, opt, d);
}

luz_status lz_parse_string(lz_scene *s, const char *text, const char *name,
                           const lz_parse_opts *opt, lz_diag_list *d)
{
    return run(s, NULL, text ? text : "", name, opt, d);
}
