/* SPDX-License-Identifier: MIT */
/*
 * preview_api.c - the optional features in luz.h: the OSMesa preview, the
 * GLFW window, and feature queries.  The GL work is in src/preview/.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api/api.h"
#include "image/image.h"
#include "preview/preview.h"

int luz_has_feature(const char *name)
{
    if (!name)
        return 0;
    if (strcmp(name, "openexr") == 0)
        return lz_image_have_exr();
    if (strcmp(name, "osmesa") == 0)
        return lz_preview_have_osmesa();
    if (strcmp(name, "glfw") == 0)
        return lz_preview_have_window();
    return 0;
}

luz_status luz_render_preview_gl(luz_scene *sc, const luz_render_options *opt, luz_image *im)
{
    lz_render_params p;
    luz_status st = lz_api_prepare(sc, opt, im, &p);
    if (st)
        return st;
    char err[512] = "";
    st = lz_preview_osmesa(lz_api_scene(sc), p.width, p.height, luz_image_pixels(im), err,
                           sizeof err);
    if (st)
        return lz_api_fail(sc, st, "%s", err[0] ? err : luz_status_string(st));
    return LUZ_OK;
}

void luz_window_options_init(luz_window_options *o)
{
    if (!o)
        return;
    memset(o, 0, sizeof *o);
    luz_render_options_init(&o->render);
}

luz_status luz_window_run(luz_scene *sc, const luz_window_options *opt)
{
    luz_window_options o;
    luz_window_options_init(&o);
    if (opt)
        o = *opt;
    luz_image *im = luz_image_create(1, 1);
    if (!im)
        return LUZ_ERR_NOMEM;
    lz_render_params p;
    luz_status st = lz_api_prepare(sc, &o.render, im, &p);
    luz_image_destroy(im);
    if (st)
        return st;
    lz_window_opts w;
    lz_window_opts_init(&w);
    w.width = p.width;
    w.height = p.height;
    w.threads = p.threads;
    w.antialias = p.antialias;
    w.aa_threshold = p.aa_threshold;
    w.aa_depth = p.aa_depth;
    if (o.title)
        w.title = o.title;
    lz_save_target save = {o.save_path, o.save_bits, o.save_linear};
    if (o.save_path) {
        w.save = lz_save_file;
        w.save_user = &save;
    }
    lz_scene_watch watch;
    if (o.watch_path) {
        lz_scene_watch_init(&watch, o.watch_path, o.watch_parse);
        lz_scene_watch_track(&watch, lz_api_scene(sc)); /* its includes too */
        w.watch = lz_scene_watch_poll;
        w.watch_user = &watch;
    }
    char err[512] = "";
    st = lz_preview_window(lz_api_scene(sc), &w, err, sizeof err);
    if (o.watch_path)
        lz_scene_watch_free(&watch);
    if (st)
        return lz_api_fail(sc, st, "%s", err[0] ? err : luz_status_string(st));
    return LUZ_OK;
}
