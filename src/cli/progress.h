/* SPDX-License-Identifier: MIT */
/*
 * progress.h - the command line's progress bar on stderr: rows done, rays
 * per second and the time left.  Shown only when stderr is a terminal.
 */
#ifndef LZ_CLI_PROGRESS_H
#define LZ_CLI_PROGRESS_H

typedef struct lz_progress {
    int enabled;
    int width;        /* pixels a row: one primary ray each */
    double start;     /* seconds, monotonic */
    double last_draw;
    int drawn;
} lz_progress;

/* enabled is also cleared when stderr is not a terminal. */
void lz_progress_init(lz_progress *p, int width, int enabled);
void lz_progress_update(lz_progress *p, int rows_done, int rows_total);
/* Ends the bar's line; ok = 0 leaves it as it was. */
void lz_progress_finish(lz_progress *p, int ok);

#endif
