/* SPDX-License-Identifier: MIT */
/*
 * pnm.c - binary PPM (P6) and PFM encoders and decoders.
 *
 * PPM: 8-bit (maxval 255) or 16-bit big-endian (maxval 65535, the Netpbm
 * standard; POV-Ray's +FP16 writes the same with a '#' comment line in the
 * header, which the reader skips).  PFM: "PF" (RGB) or "Pf" (grey) header,
 * the scale's sign gives the byte order (negative = little-endian), rows
 * run bottom-up, values are linear floats written without clamping.
 */
#include "image/codec.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int lz_ppm_encode(const uint16_t *codes, int w, int h, int bits, lz_bytes *out)
{
    char head[64];
    size_t n = (size_t)w * (size_t)h * 3, i;
    int hl = snprintf(head, sizeof head, "P6\n%d %d\n%d\n", w, h, bits == 16 ? 65535 : 255);

    lz_bytes_put(out, head, (size_t)hl);
    if (lz_bytes_reserve(out, n * (bits == 16 ? 2 : 1)) != 0)
        return -1;
    for (i = 0; i < n; i++) {
        if (bits == 16)
            out->data[out->len++] = (unsigned char)(codes[i] >> 8);
        out->data[out->len++] = (unsigned char)(codes[i] & 0xff);
    }
    return 0;
}

int lz_pfm_encode(const float *rgb, int w, int h, lz_bytes *out)
{
    char head[64];
    size_t rowvals = (size_t)w * 3, x;
    int hl = snprintf(head, sizeof head, "PF\n%d %d\n-1.0\n", w, h), y;

    lz_bytes_put(out, head, (size_t)hl);
    if (lz_bytes_reserve(out, rowvals * 4 * (size_t)h) != 0)
        return -1;
    for (y = h - 1; y >= 0; y--) {
        const float *row = rgb + (size_t)y * rowvals;
        for (x = 0; x < rowvals; x++) {
            uint32_t u;
            memcpy(&u, &row[x], 4);
            out->data[out->len++] = (unsigned char)u;
            out->data[out->len++] = (unsigned char)(u >> 8);
            out->data[out->len++] = (unsigned char)(u >> 16);
            out->data[out->len++] = (unsigned char)(u >> 24);
        }
    }
    return 0;
}

/* Header scanning shared by P6 and PF: skips whitespace and (when allowed)
 * '#' comments running to the end of the line. */
typedef struct scanner {
    const unsigned char *p;
    size_t len, pos;
} scanner;

static int is_space(int c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

static void skip_space(scanner *s, int comments)
{
    while (s->pos < s->len) {
        int c = s->p[s->pos];
        if (is_space(c)) {
            s->pos++;
        } else if (comments && c == '#') {
            while (s->pos < s->len && s->p[s->pos] != '\n' && s->p[s->pos] != '\r')
                s->pos++;
        } else {
            break;
        }
    }
}

/* Reads a decimal integer in [1, max]; returns -1 if absent or out of range. */
static long read_uint(scanner *s, int comments, long max)
{
    long v = 0;
    int digits = 0;
    skip_space(s, comments);
    while (s->pos < s->len && s->p[s->pos] >= '0' && s->p[s->pos] <= '9') {
        v = v * 10 + (s->p[s->pos++] - '0');
        if (v > max)
            return -1;
        digits++;
    }
    if (!digits || v < 1)
        return -1;
    return v;
}

luz_status lz_ppm_decode(const unsigned char *data, size_t len, float **rgb, int *w, int *h,
                         int *maxval, char *err, size_t errsize)
{
    scanner s;
    long width, height, maxv;
    size_t n, i, bytes;
    float *pix;

    s.p = data;
    s.len = len;
    s.pos = 2;
    if (len < 2 || data[0] != 'P' || data[1] != '6') {
        snprintf(err, errsize, "not a binary PPM (P6) file");
        return LUZ_ERR_IO;
    }
    width = read_uint(&s, 1, LZ_IMAGE_MAX_DIM);
    height = width < 0 ? -1 : read_uint(&s, 1, LZ_IMAGE_MAX_DIM);
    maxv = height < 0 ? -1 : read_uint(&s, 1, 65535);
    if (width < 0 || height < 0 || maxv < 0) {
        snprintf(err, errsize, "corrupt PPM header (width, height and maxval 1..65535 "
                               "expected, at most %d pixels a side)", LZ_IMAGE_MAX_DIM);
        return LUZ_ERR_IO;
    }
    /* Exactly one whitespace byte separates the header from the raster. */
    if (s.pos >= len || !is_space(data[s.pos])) {
        snprintf(err, errsize, "corrupt PPM header (no whitespace after maxval)");
        return LUZ_ERR_IO;
    }
    s.pos++;
    n = (size_t)width * (size_t)height * 3;
    if (n / 3 > LZ_IMAGE_MAX_PIXELS) {
        snprintf(err, errsize, "PPM too large (%ldx%ld)", width, height);
        return LUZ_ERR_UNSUPPORTED;
    }
    bytes = maxv > 255 ? 2 : 1;
    if ((len - s.pos) / bytes < n) {
        snprintf(err, errsize, "truncated PPM: %lu bytes of pixel data, %lu expected",
                 (unsigned long)(len - s.pos), (unsigned long)(n * bytes));
        return LUZ_ERR_IO;
    }
    pix = malloc(sizeof *pix * n);
    if (!pix) {
        snprintf(err, errsize, "out of memory");
        return LUZ_ERR_NOMEM;
    }
    for (i = 0; i < n; i++) {
        const unsigned char *q = data + s.pos + i * bytes;
        unsigned v = bytes == 2 ? (unsigned)(q[0] << 8 | q[1]) : q[0];
        if (v > (unsigned)maxv)
            v = (unsigned)maxv; /* out-of-range samples: clamp, as Netpbm readers do */
        pix[i] = (float)((double)v / (double)maxv);
    }
    *rgb = pix;
    *w = (int)width;
    *h = (int)height;
    *maxval = (int)maxv;
    return LUZ_OK;
}

luz_status lz_pfm_decode(const unsigned char *data, size_t len, float **rgb, int *w, int *h,
                         char *err, size_t errsize)
{
    scanner s;
    long width, height;
    char num[64];
    size_t k = 0, n, ch, i, x;
    double scale;
    char *end;
    int little, y;
    float *pix;

    if (len < 2 || data[0] != 'P' || (data[1] != 'F' && data[1] != 'f')) {
        snprintf(err, errsize, "not a PFM file");
        return LUZ_ERR_IO;
    }
    ch = data[1] == 'F' ? 3 : 1;
    s.p = data;
    s.len = len;
    s.pos = 2;
    width = read_uint(&s, 0, LZ_IMAGE_MAX_DIM);
    height = width < 0 ? -1 : read_uint(&s, 0, LZ_IMAGE_MAX_DIM);
    if (width < 0 || height < 0) {
        snprintf(err, errsize, "corrupt PFM header (bad width or height)");
        return LUZ_ERR_IO;
    }
    skip_space(&s, 0);
    while (s.pos < len && !is_space(data[s.pos]) && k < sizeof num - 1)
        num[k++] = (char)data[s.pos++];
    num[k] = '\0';
    scale = strtod(num, &end);
    if (k == 0 || *end != '\0' || scale == 0.0 || !isfinite(scale) || s.pos >= len) {
        snprintf(err, errsize, "corrupt PFM header (bad scale)");
        return LUZ_ERR_IO;
    }
    s.pos++; /* the single whitespace byte before the raster */
    little = scale < 0;
    n = (size_t)width * (size_t)height;
    if (n > LZ_IMAGE_MAX_PIXELS) {
        snprintf(err, errsize, "PFM too large (%ldx%ld)", width, height);
        return LUZ_ERR_UNSUPPORTED;
    }
    if ((len - s.pos) / 4 / ch < n) {
        snprintf(err, errsize, "truncated PFM: %lu bytes of pixel data, %lu expected",
                 (unsigned long)(len - s.pos), (unsigned long)(n * ch * 4));
        return LUZ_ERR_IO;
    }
    pix = malloc(sizeof *pix * n * 3);
    if (!pix) {
        snprintf(err, errsize, "out of memory");
        return LUZ_ERR_NOMEM;
    }
    i = s.pos;
    for (y = (int)height - 1; y >= 0; y--) {
        float *row = pix + (size_t)y * (size_t)width * 3;
        for (x = 0; x < (size_t)width; x++) {
            size_t c;
            for (c = 0; c < ch; c++) {
                const unsigned char *q = data + i;
                uint32_t u = little ? (uint32_t)q[0] | (uint32_t)q[1] << 8 |
                                          (uint32_t)q[2] << 16 | (uint32_t)q[3] << 24
                                    : (uint32_t)q[3] | (uint32_t)q[2] << 8 |
                                          (uint32_t)q[1] << 16 | (uint32_t)q[0] << 24;
                float f;
                memcpy(&f, &u, 4);
                row[3 * x + c] = f;
                i += 4;
            }
            if (ch == 1)
                row[3 * x + 1] = row[3 * x + 2] = row[3 * x];
        }
    }
    *rgb = pix;
    *w = (int)width;
    *h = (int)height;
    return LUZ_OK;
}
