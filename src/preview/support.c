/* SPDX-License-Identifier: MIT */
/*
 * support.c - ready-made callbacks for the window's caller (src/cli/main.c),
 * GL-free so they are unit-tested in every build:
 *   - lz_scene_watch_poll, an lz_watch_fn for --watch: re-parses the scene
 *     file when its modification time changes and hands the window the new
 *     committed scene, keeping the one before alive as lz_watch_fn asks;
 *   - lz_save_file, an lz_save_fn for the S key: writes the image with the
 *     CLI's output path and encoding.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "base/diag.h"
#include "image/image.h"
#include "preview/preview.h"

static int file_mtime(const char *path, long long *sec, long *nsec)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return 0;
    *sec = (long long)st.st_mtim.tv_sec;
    *nsec = st.st_mtim.tv_nsec;
    return 1;
}

void lz_scene_watch_init(lz_scene_watch *w, const char *path, const luz_parse_options *popt)
{
    memset(w, 0, sizeof *w);
    w->path = path;
    w->popt = popt;
    file_mtime(path, &w->sec, &w->nsec);
}

void lz_scene_watch_track(lz_scene_watch *w, const lz_scene *s)
{
    for (int i = 0; i < w->nfiles; i++)
        free(w->files[i]);
    w->nfiles = 0;
    for (size_t i = 0; s && i < s->nfiles && w->nfiles < LZ_WATCH_MAX_FILES; i++) {
        if (strcmp(s->files[i], w->path) == 0)
            continue;
        char *c = lz_strdup(s->files[i]);
        if (!c)
            break;
        w->files[w->nfiles] = c;
        if (!file_mtime(c, &w->fsec[w->nfiles], &w->fnsec[w->nfiles]))
            w->fsec[w->nfiles] = w->fnsec[w->nfiles] = -1;
        w->nfiles++;
    }
}

/* 1 if the scene file or one of its included files changed since last seen (and notes it). */
static int files_changed(lz_scene_watch *w)
{
    long long sec;
    long nsec;
    int changed = 0;
    if (file_mtime(w->path, &sec, &nsec) && (sec != w->sec || nsec != w->nsec)) {
        w->sec = sec;
        w->nsec = nsec;
        changed = 1;
    }
    for (int i = 0; i < w->nfiles; i++) {
        if (!file_mtime(w->files[i], &sec, &nsec))
            sec = nsec = -1;
        if (sec != w->fsec[i] || nsec != w->fnsec[i]) {
            w->fsec[i] = sec;
            w->fnsec[i] = nsec;
            changed = 1;
        }
    }
    return changed;
}

int lz_scene_watch_poll(void *user, const lz_scene **scene, char *msg, size_t msgsize)
{
    lz_scene_watch *w = user;
    if (!files_changed(w))
        return 0;
    luz_scene *s = luz_scene_create();
    if (!s) {
        snprintf(msg, msgsize, "out of memory");
        return -1;
    }
    luz_status st = luz_scene_load_pov_file(s, w->path, w->popt);
    if (st == LUZ_OK)
        st = luz_scene_commit(s);
    if (w->report)
        w->report(w->report_user, s);
    if (st != LUZ_OK) {
        snprintf(msg, msgsize, "%s", luz_scene_last_error(s));
        luz_scene_destroy(s);
        return -1;
    }
    /* The window used w->cur until now; the one before it is no longer in use. */
    luz_scene_destroy(w->old);
    w->old = w->cur;
    w->cur = s;
    *scene = lz_api_scene(s);
    lz_scene_watch_track(w, *scene);
    return 1;
}

void lz_scene_watch_free(lz_scene_watch *w)
{
    lz_scene_watch_track(w, NULL);
    luz_scene_destroy(w->old);
    luz_scene_destroy(w->cur);
    w->old = w->cur = NULL;
}

int lz_save_file(void *user, const float *rgb, int w, int h, char *msg, size_t msgsize)
{
    const lz_save_target *t = user;
    char err[400] = "";
    luz_status st = lz_image_write(rgb, w, h, t->path, t->bits, t->linear, err, sizeof err);
    if (st != LUZ_OK) {
        snprintf(msg, msgsize, "%s", err[0] ? err : luz_status_string(st));
        return -1;
    }
    snprintf(msg, msgsize, "saved %s", t->path);
    return 0;
}
