/* SPDX-License-Identifier: MIT */
/*
 * imgdiff.c - compares two images pixel by pixel in linear 16-bit units,
 * the measuring stick of the POV-Ray cross-check (issue 3, "The harness").
 *
 *   imgdiff [options] A B       metrics, one summary line, exit 0/1/2
 *   imgdiff --convert [--srgb] [--bits N] IN OUT
 *
 * A and B may be PNG (8/16-bit), binary PPM (8/16-bit, '#' comments), PFM
 * or (built with OpenEXR) EXR, in any combination; floats are clipped to
 * [0,1] before the comparison (unless --hdr); 8-bit values count as code x 257.  The cross-check
 * scripts call these exact options, so they are kept stable.
 */
#include "image/diff.h"
#include "image/image.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *f)
{
    fprintf(f,
            "usage: imgdiff [options] A B\n"
            "       imgdiff --convert [--srgb] [--bits 8|16] IN OUT\n"
            "Compares two images (PNG, binary PPM or PFM) in units of 1/65535 per channel\n"
            "and prints one line:\n"
            "  imgdiff: A vs B WxH max=N mean=X rmse=X psnr=XdB over1=P%% over2=P%% "
            "over8=P%% PASS|FAIL\n"
            "A pixel's error is the largest of its channel errors; overK is the share of\n"
            "pixels whose error exceeds K.\n"
            "options:\n"
            "  --diff FILE      write a heat map (.png or .ppm): black where equal, then\n"
            "                   blue (1 unit) .. orange (257 = 1/255) .. white by log(error)\n"
            "  --max-abs N      largest allowed pixel error (default 257 = 1/255)\n"
            "  --max-over2 F    largest allowed fraction of pixels over 2 units (default 0.001)\n"
            "  --allow N        up to N pixels may exceed --max-abs (default 0)\n"
            "  --json           also print the metrics as one JSON object on a second line\n"
            "  --quiet          do not print the summary line (errors and --json still print)\n"
            "  --hdr            compare unclamped floats (EXR/PFM): a channel's error is\n"
            "                   |a-b|/max(1,|a|,|b|) in 1/65535 units (absolute up to 1,\n"
            "                   relative above); NaN/inf against a number counts 65535\n"
            "  --convert IN OUT convert IN to OUT's format (.png, .ppm, .pfm, .exr when\n"
            "                   built with OpenEXR); values are copied as stored, 8-bit\n"
            "                   unless --bits 16 (PFM/EXR: floats as stored)\n"
            "  --srgb           with --convert: treat IN as linear and encode it with the\n"
            "                   sRGB curve (linear 16-bit renders -> viewable 8-bit PNG)\n"
            "exit status: 0 within thresholds, 1 over them, 2 on error\n");
}

static int parse_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 10);
    if (errno || end == s || *end || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

static int parse_frac(const char *s, double *out)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end || !(v >= 0 && v <= 1))
        return -1;
    *out = v;
    return 0;
}

/* Reads an image and converts it to 16-bit units; returns NULL after
 * printing a message. */
static uint16_t *load(const char *path, int *w, int *h, float **keep, int *maxval)
{
    char err[512];
    float *rgb;
    uint16_t *u;
    size_t n;
    luz_status st = lz_image_read(path, &rgb, w, h, maxval, err, sizeof err);

    if (st != LUZ_OK) {
        fprintf(stderr, "imgdiff: %s\n", err);
        return NULL;
    }
    n = (size_t)*w * (size_t)*h * 3;
    u = malloc(sizeof *u * n);
    if (!u) {
        fprintf(stderr, "imgdiff: %s: out of memory\n", path);
        free(rgb);
        return NULL;
    }
    lz_image_to_u16(rgb, n, *maxval, u);
    if (keep)
        *keep = rgb;
    else
        free(rgb);
    return u;
}

static void json_str(const char *s)
{
    putchar('"');
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            printf("\\%c", c);
        else if (c < 0x20)
            printf("\\u%04x", c);
        else
            putchar(c);
    }
    putchar('"');
}

static int convert(const char *in, const char *out, int srgb, int bits)
{
    int w, h, maxval;
    float *rgb;
    char err[512];
    luz_status st = lz_image_read(in, &rgb, &w, &h, &maxval, err, sizeof err);

    if (st != LUZ_OK) {
        fprintf(stderr, "imgdiff: %s\n", err);
        return 2;
    }
    if (lz_image_format_of(out) == LZ_FORMAT_PFM || lz_image_format_of(out) == LZ_FORMAT_EXR) {
        /* Float formats: values as stored, linear, unclamped (EXR: half). */
        st = lz_image_write(rgb, w, h, out, 0, 1, err, sizeof err);
    } else {
        size_t n = (size_t)w * (size_t)h * 3, i;
        uint16_t *codes = malloc(sizeof *codes * n);
        if (!codes) {
            free(rgb);
            fprintf(stderr, "imgdiff: out of memory\n");
            return 2;
        }
        /* Without --srgb the stored values are requantised as they are;
         * either way the result is meant to be displayed as sRGB. */
        for (i = 0; i < n; i++)
            codes[i] = (uint16_t)lz_encode_channel(rgb[i], bits, !srgb);
        st = lz_image_write_codes(codes, w, h, out, bits, 0, err, sizeof err);
        free(codes);
    }
    free(rgb);
    if (st != LUZ_OK) {
        fprintf(stderr, "imgdiff: %s\n", err);
        return 2;
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *pos[2] = {NULL, NULL}, *diff_path = NULL;
    long max_abs = 257, allow = 0, bits = 8;
    double max_over2 = 0.001;
    int npos = 0, json = 0, quiet = 0, do_convert = 0, srgb = 0, hdr = 0, i, pass, aw, ah, bw,
        bh, am, bm;
    uint16_t *a, *b, *heat = NULL;
    float *af = NULL, *bf = NULL;
    lz_diff_stats s;
    char psnr[32];

    for (i = 1; i < argc; i++) {
        const char *o = argv[i];
        if (!strcmp(o, "--help") || !strcmp(o, "-h")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(o, "--json")) {
            json = 1;
        } else if (!strcmp(o, "--quiet") || !strcmp(o, "-q")) {
            quiet = 1;
        } else if (!strcmp(o, "--convert")) {
            do_convert = 1;
        } else if (!strcmp(o, "--srgb")) {
            srgb = 1;
        } else if (!strcmp(o, "--hdr")) {
            hdr = 1;
        } else if (!strcmp(o, "--diff") || !strcmp(o, "--max-abs") ||
                   !strcmp(o, "--max-over2") || !strcmp(o, "--allow") ||
                   !strcmp(o, "--bits")) {
            const char *v;
            if (i + 1 >= argc) {
                fprintf(stderr, "imgdiff: %s needs a value\n", o);
                return 2;
            }
            v = argv[++i];
            if (!strcmp(o, "--diff")) {
                diff_path = v;
            } else if (!strcmp(o, "--max-abs") ? parse_long(v, 0, 65535, &max_abs)
                       : !strcmp(o, "--allow") ? parse_long(v, 0, 2147483647L, &allow)
                       : !strcmp(o, "--bits")  ? parse_long(v, 8, 16, &bits)
                                               : parse_frac(v, &max_over2)) {
                fprintf(stderr, "imgdiff: bad value '%s' for %s\n", v, o);
                return 2;
            }
        } else if (o[0] == '-' && o[1] != '\0') {
            fprintf(stderr, "imgdiff: unknown option '%s' (try --help)\n", o);
            return 2;
        } else if (npos < 2) {
            pos[npos++] = o;
        } else {
            fprintf(stderr, "imgdiff: too many arguments (try --help)\n");
            return 2;
        }
    }
    if (npos != 2) {
        usage(stderr);
        return 2;
    }
    if (do_convert) {
        if (bits != 8 && bits != 16) {
            fprintf(stderr, "imgdiff: --bits must be 8 or 16\n");
            return 2;
        }
        return convert(pos[0], pos[1], srgb, (int)bits);
    }

    a = load(pos[0], &aw, &ah, hdr ? &af : NULL, &am);
    if (!a)
        return 2;
    b = load(pos[1], &bw, &bh, hdr ? &bf : NULL, &bm);
    if (!b) {
        free(a);
        free(af);
        return 2;
    }
    if (aw != bw || ah != bh) {
        fprintf(stderr, "imgdiff: size mismatch: %s is %dx%d, %s is %dx%d\n", pos[0], aw, ah,
                pos[1], bw, bh);
        free(a);
        free(b);
        free(af);
        free(bf);
        return 2;
    }
    if (diff_path) {
        heat = malloc(sizeof *heat * (size_t)aw * (size_t)ah * 3);
        if (!heat) {
            fprintf(stderr, "imgdiff: out of memory for the heat map\n");
            free(a);
            free(b);
            free(af);
            free(bf);
            return 2;
        }
    }
    if (hdr) {
        lz_image_diff_hdr(af, bf, aw, ah, (unsigned)max_abs, &s, heat);
    } else {
        lz_image_diff(a, b, aw, ah, (unsigned)max_abs, &s);
        if (heat)
            lz_image_diff_heat(a, b, aw, ah, heat);
    }
    free(a);
    free(b);
    free(af);
    free(bf);
    pass = s.n_over_max <= (size_t)allow && s.over2 <= max_over2;

    if (heat) {
        char err[512];
        luz_status st = lz_image_write_codes(heat, aw, ah, diff_path, 8, 0, err, sizeof err);
        free(heat);
        if (st != LUZ_OK) {
            fprintf(stderr, "imgdiff: %s\n", err);
            return 2;
        }
    }

    if (isinf(s.psnr))
        snprintf(psnr, sizeof psnr, "inf");
    else
        snprintf(psnr, sizeof psnr, "%.2f", s.psnr);
    if (!quiet)
        printf("imgdiff: %s vs %s %dx%d max=%u mean=%.4f rmse=%.4f psnr=%sdB over1=%.4f%% "
               "over2=%.4f%% over8=%.4f%% %s\n",
               pos[0], pos[1], aw, ah, s.max, s.mean, s.rmse, psnr, 100 * s.over1,
               100 * s.over2, 100 * s.over8, pass ? "PASS" : "FAIL");
    if (json) {
        printf("{\"a\":");
        json_str(pos[0]);
        printf(",\"b\":");
        json_str(pos[1]);
        printf(",\"width\":%d,\"height\":%d,\"max\":%u,\"mean\":%.6f,\"rmse\":%.6f,\"psnr\":%s,"
               "\"over1_pct\":%.6f,\"over2_pct\":%.6f,\"over8_pct\":%.6f,"
               "\"n_over1\":%lu,\"n_over2\":%lu,\"n_over8\":%lu,\"n_over_max_abs\":%lu,"
               "\"max_abs\":%ld,\"max_over2\":%g,\"allow\":%ld,\"hdr\":%s,\"pass\":%s}\n",
               aw, ah, s.max, s.mean, s.rmse, isinf(s.psnr) ? "null" : psnr, 100 * s.over1,
               100 * s.over2, 100 * s.over8, (unsigned long)s.n_over1,
               (unsigned long)s.n_over2, (unsigned long)s.n_over8,
               (unsigned long)s.n_over_max, max_abs, max_over2, allow, hdr ? "true" : "false",
               pass ? "true" : "false");
    }
    return pass ? 0 : 1;
}
