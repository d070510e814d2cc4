/* SPDX-License-Identifier: MIT */
/* progress.c - the progress bar; see progress.h. */
#include "cli/progress.h"

#include <stdio.h>
#include <time.h>
#include <unistd.h>

/* Redraw at most this often, so the bar never costs render time. */
static const double REDRAW_SECONDS = 0.1;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

void lz_progress_init(lz_progress *p, int width, int enabled)
{
    p->enabled = enabled && isatty(STDERR_FILENO);
    p->width = width;
    p->start = now();
    p->last_draw = 0;
    p->drawn = 0;
}

static void format_time(char *buf, size_t n, double s)
{
    int t = (int)(s + 0.5);
    if (t >= 3600)
        snprintf(buf, n, "%dh%02dm", t / 3600, t / 60 % 60);
    else
        snprintf(buf, n, "%dm%02ds", t / 60, t % 60);
}

void lz_progress_update(lz_progress *p, int rows_done, int rows_total)
{
    if (!p->enabled || rows_total <= 0)
        return;
    double t = now();
    if (rows_done < rows_total && t - p->last_draw < REDRAW_SECONDS)
        return;
    p->last_draw = t;
    double elapsed = t - p->start;
    double frac = (double)rows_done / rows_total;
    double rays = (double)rows_done * p->width / (elapsed > 1e-9 ? elapsed : 1e-9);
    char left[32] = "--";
    if (rows_done > 0)
        format_time(left, sizeof left, elapsed * (1.0 - frac) / frac);
    enum { BAR = 30 };
    char bar[BAR + 1];
    int fill = (int)(frac * BAR);
    for (int i = 0; i < BAR; i++)
        bar[i] = i < fill ? '#' : '.';
    bar[BAR] = 0;
    fprintf(stderr, "\r[%s] %3d%%  %d/%d rows  %.2f Mrays/s  %s left ", bar, (int)(frac * 100),
            rows_done, rows_total, rays / 1e6, left);
    fflush(stderr);
    p->drawn = 1;
}

void lz_progress_finish(lz_progress *p, int ok)
{
    if (!p->enabled || !p->drawn)
        return;
    (void)ok;
    fputc('\n', stderr);
}
