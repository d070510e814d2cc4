/* SPDX-License-Identifier: MIT */
/*
 * diff.c - the metrics behind tools/imgdiff (issue 3, "The harness").
 *
 * Errors are absolute differences per channel in units of 1/65535 (linear
 * 16-bit, the cross-check's scale); a pixel's error is the largest of its
 * three channel errors, and the over-k shares count pixels whose error
 * exceeds k.  Mean, RMSE and PSNR are taken over all channel samples.
 * The HDR variant compares unclamped floats (EXR/PFM against each other):
 * absolute error below 1, relative error above, on the same 1/65535 scale.
 */
#include "image/diff.h"

#include <math.h>

void lz_image_to_u16(const float *v, size_t n, int maxval, uint16_t *out)
{
    size_t i;
    for (i = 0; i < n; i++) {
        double x = v[i];
        if (maxval > 0) {
            /* Recover the stored code first, then rescale: exact for 8-bit
             * (code x 257) and identity for 16-bit. */
            double code = floor(x * maxval + 0.5);
            if (!(code >= 0))
                code = 0;
            if (code > maxval)
                code = maxval;
            out[i] = (uint16_t)floor(code * 65535.0 / maxval + 0.5);
        } else {
            if (!(x > 0))
                x = 0; /* also NaN */
            if (x > 1)
                x = 1;
            out[i] = (uint16_t)floor(x * 65535.0 + 0.5);
        }
    }
}

/* Running sums behind lz_diff_stats. */
typedef struct accum {
    double sum, sum2;
    size_t np;
} accum;

static void acc_start(accum *acc, lz_diff_stats *s, int w, int h)
{
    acc->sum = acc->sum2 = 0;
    acc->np = (size_t)w * (size_t)h;
    s->w = w;
    s->h = h;
    s->max = 0;
    s->n_over1 = s->n_over2 = s->n_over8 = s->n_over_max = 0;
}

/* Adds one pixel's three channel errors; returns the pixel's error. */
static uint32_t acc_pixel(accum *acc, lz_diff_stats *s, const uint32_t e[3], unsigned max_abs)
{
    uint32_t pe = 0;
    int c;
    for (c = 0; c < 3; c++) {
        acc->sum += e[c];
        acc->sum2 += (double)e[c] * e[c];
        if (e[c] > pe)
            pe = e[c];
    }
    if (pe > s->max)
        s->max = pe;
    s->n_over1 += pe > 1;
    s->n_over2 += pe > 2;
    s->n_over8 += pe > 8;
    s->n_over_max += pe > max_abs;
    return pe;
}

static void acc_finish(const accum *acc, lz_diff_stats *s)
{
    double np = (double)acc->np, mse;
    if (acc->np == 0) {
        s->mean = s->rmse = 0;
        s->psnr = INFINITY;
        s->over1 = s->over2 = s->over8 = 0;
        return;
    }
    s->mean = acc->sum / (3.0 * np);
    mse = acc->sum2 / (3.0 * np);
    s->rmse = sqrt(mse);
    s->psnr = mse > 0 ? 10.0 * log10(65535.0 * 65535.0 / mse) : INFINITY;
    s->over1 = (double)s->n_over1 / np;
    s->over2 = (double)s->n_over2 / np;
    s->over8 = (double)s->n_over8 / np;
}

/* HDR error of two floats in 1/65535 units: absolute up to 1, relative to
 * the larger magnitude above 1, so that half-float EXR values of any size
 * compare on one scale.  Equal values (also equal infinities, or two NaNs)
 * give 0; NaN against a number, or infinity against a finite value, gives
 * the largest error, 65535. */
static uint32_t hdr_error(float fa, float fb)
{
    double a = fa, b = fb, d, m;
    if (a != a || b != b)
        return (a != a && b != b) ? 0 : 65535u;
    if (a == b)
        return 0;
    if (isinf(a) || isinf(b))
        return 65535u;
    d = fabs(a - b);
    m = fmax(1.0, fmax(fabs(a), fabs(b)));
    d = floor(d / m * 65535.0 + 0.5);
    return d > 65535.0 ? 65535u : (uint32_t)d;
}

void lz_image_diff(const uint16_t *a, const uint16_t *b, int w, int h, unsigned max_abs,
                   lz_diff_stats *s)
{
    accum acc;
    size_t p;
    acc_start(&acc, s, w, h);
    for (p = 0; p < acc.np; p++) {
        uint32_t e[3];
        int c;
        for (c = 0; c < 3; c++) {
            uint16_t x = a[3 * p + (size_t)c], y = b[3 * p + (size_t)c];
            e[c] = (uint32_t)(x > y ? x - y : y - x);
        }
        acc_pixel(&acc, s, e, max_abs);
    }
    acc_finish(&acc, s);
}

void lz_image_diff_hdr(const float *a, const float *b, int w, int h, unsigned max_abs,
                       lz_diff_stats *s, uint16_t *heat)
{
    accum acc;
    size_t p;
    acc_start(&acc, s, w, h);
    for (p = 0; p < acc.np; p++) {
        uint32_t e[3], pe;
        int c;
        for (c = 0; c < 3; c++)
            e[c] = hdr_error(a[3 * p + (size_t)c], b[3 * p + (size_t)c]);
        pe = acc_pixel(&acc, s, e, max_abs);
        if (heat)
            lz_diff_heat_colour(pe, heat + 3 * p);
    }
    acc_finish(&acc, s);
}

void lz_diff_heat_colour(unsigned err, uint16_t rgb[3])
{
    /* Control points of the ramp over t = log(err) / log(65535). */
    static const double pt[7][4] = {
        {0.00, 40, 60, 200},  /* err 1: blue */
        {0.10, 100, 40, 210}, /* err ~3 */
        {0.20, 170, 40, 200}, /* err ~9: purple */
        {0.35, 225, 40, 110}, /* err ~48: magenta-red */
        {0.50, 255, 110, 0},  /* err ~256: orange */
        {0.70, 255, 210, 0},  /* err ~2300: yellow */
        {1.00, 255, 255, 255} /* err 65535: white */
    };
    double t;
    int k, c;

    if (err == 0) {
        rgb[0] = rgb[1] = rgb[2] = 0;
        return;
    }
    t = log((double)err) / log(65535.0);
    if (t > 1)
        t = 1;
    for (k = 0; k < 5 && t > pt[k + 1][0]; k++)
        ;
    {
        double f = (t - pt[k][0]) / (pt[k + 1][0] - pt[k][0]);
        if (f < 0)
            f = 0;
        if (f > 1)
            f = 1;
        for (c = 0; c < 3; c++)
            rgb[c] = (uint16_t)floor(pt[k][c + 1] + f * (pt[k + 1][c + 1] - pt[k][c + 1]) + 0.5);
    }
}

void lz_image_diff_heat(const uint16_t *a, const uint16_t *b, int w, int h, uint16_t *heat)
{
    size_t np = (size_t)w * (size_t)h, p;
    for (p = 0; p < np; p++) {
        unsigned pe = 0;
        int c;
        for (c = 0; c < 3; c++) {
            int d = (int)a[3 * p + (size_t)c] - (int)b[3 * p + (size_t)c];
            unsigned e = (unsigned)(d < 0 ? -d : d);
            if (e > pe)
                pe = e;
        }
        lz_diff_heat_colour(pe, heat + 3 * p);
    }
}
