/* SPDX-License-Identifier: MIT */
/*
 * png.c - PNG encoder and decoder (PNG spec, ISO/IEC 15948), zlib-free.
 *
 * Writing follows povray-semantics.md section 10: 8- or 16-bit RGB (colour
 * type 2, no alpha, not interlaced); with linear output a gAMA chunk of 1.0,
 * otherwise sRGB (perceptual intent) plus gAMA 0.45455, as POV-Ray writes.
 * Each row gets the filter (none/sub/up/average/Paeth) with the smallest
 * sum of absolute signed bytes, the usual heuristic, before deflate.
 *
 * Reading accepts what luz and POV-Ray write and a little more: 8/16-bit
 * grey, grey+alpha, RGB and RGBA, all five filters, any chunk order that
 * the spec allows; alpha is dropped.  Palette, sub-byte depths and
 * interlacing are refused with a message saying so.
 */
#include "image/codec.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const unsigned char png_sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};

static void put_chunk(lz_bytes *out, const char *type, const unsigned char *data, size_t n)
{
    uint32_t crc;
    lz_bytes_put_be32(out, (uint32_t)n);
    lz_bytes_put(out, type, 4);
    lz_bytes_put(out, data, n);
    crc = lz_crc32(0, type, 4);
    crc = lz_crc32(crc, data, n);
    lz_bytes_put_be32(out, crc);
}

static void be32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v >> 24);
    p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

static int paeth(int a, int b, int c)
{
    int p = a + b - c;
    int pa = abs(p - a), pb = abs(p - b), pc = abs(p - c);
    if (pa <= pb && pa <= pc)
        return a;
    return pb <= pc ? b : c;
}

/* Filters row cur (prev = previous raw row or NULL) with type t into dst. */
static void filter_row(int t, const unsigned char *cur, const unsigned char *prev, size_t n,
                       size_t bpp, unsigned char *dst)
{
    size_t i;
    for (i = 0; i < n; i++) {
        int a = i >= bpp ? cur[i - bpp] : 0;
        int b = prev ? prev[i] : 0;
        int c = (prev && i >= bpp) ? prev[i - bpp] : 0;
        int x = cur[i], v;
        switch (t) {
        case 1: v = x - a; break;
        case 2: v = x - b; break;
        case 3: v = x - ((a + b) >> 1); break;
        case 4: v = x - paeth(a, b, c); break;
        default: v = x; break;
        }
        dst[i] = (unsigned char)(v & 0xff);
    }
}

int lz_png_encode(const uint16_t *codes, int w, int h, int bits, int linear, lz_bytes *out)
{
    size_t bpp = bits == 16 ? 6 : 3;
    size_t rowbytes = (size_t)w * bpp, y, x;
    unsigned char ihdr[13], buf[4];
    unsigned char *raw = NULL, *filt = NULL, *trial = NULL;
    lz_bytes z = {0};
    int rc = -1;

    raw = malloc(rowbytes * 2);
    filt = malloc((rowbytes + 1) * (size_t)h);
    trial = malloc(rowbytes);
    if (!raw || !filt || !trial)
        goto done;

    for (y = 0; y < (size_t)h; y++) {
        unsigned char *cur = raw + (y & 1) * rowbytes;
        const unsigned char *prev = y ? raw + ((y - 1) & 1) * rowbytes : NULL;
        unsigned char *dst = filt + y * (rowbytes + 1);
        const uint16_t *src = codes + y * (size_t)w * 3;
        unsigned long best_cost = (unsigned long)-1;
        int t, best = 0;

        for (x = 0; x < (size_t)w * 3; x++) {
            if (bits == 16) {
                cur[2 * x] = (unsigned char)(src[x] >> 8); /* PNG is big-endian */
                cur[2 * x + 1] = (unsigned char)(src[x] & 0xff);
            } else {
                cur[x] = (unsigned char)src[x];
            }
        }
        for (t = 0; t < 5; t++) {
            unsigned long cost = 0;
            filter_row(t, cur, prev, rowbytes, bpp, trial);
            for (x = 0; x < rowbytes; x++)
                cost += trial[x] < 128 ? trial[x] : 256u - trial[x];
            if (cost < best_cost) {
                best_cost = cost;
                best = t;
            }
        }
        dst[0] = (unsigned char)best;
        filter_row(best, cur, prev, rowbytes, bpp, dst + 1);
    }
    if (lz_zlib_compress(filt, (rowbytes + 1) * (size_t)h, &z) != 0)
        goto done;

    lz_bytes_put(out, png_sig, 8);
    be32(ihdr, (uint32_t)w);
    be32(ihdr + 4, (uint32_t)h);
    ihdr[8] = (unsigned char)bits;
    ihdr[9] = 2;  /* colour type: RGB */
    ihdr[10] = 0; /* deflate */
    ihdr[11] = 0; /* adaptive filtering */
    ihdr[12] = 0; /* not interlaced */
    put_chunk(out, "IHDR", ihdr, 13);
    if (linear) {
        be32(buf, 100000); /* gAMA 1.0: File_Gamma=1.0 (section 10) */
        put_chunk(out, "gAMA", buf, 4);
    } else {
        buf[0] = 0; /* rendering intent: perceptual */
        put_chunk(out, "sRGB", buf, 1);
        be32(buf, 45455); /* the gAMA an sRGB file carries for old readers */
        put_chunk(out, "gAMA", buf, 4);
    }
    /* IDAT chunks of at most 1 MiB keep chunk lengths far from 2^31. */
    for (x = 0; x < z.len || x == 0; x += 1u << 20) {
        size_t n = z.len - x < (1u << 20) ? z.len - x : (1u << 20);
        put_chunk(out, "IDAT", z.data + x, n);
    }
    put_chunk(out, "IEND", NULL, 0);
    rc = out->failed ? -1 : 0;
done:
    free(raw);
    free(filt);
    free(trial);
    lz_bytes_free(&z);
    return rc;
}

static uint32_t rd32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* Reverses filter_row in place; prev is the previous unfiltered row or NULL. */
static int unfilter_row(int t, unsigned char *cur, const unsigned char *prev, size_t n,
                        size_t bpp)
{
    size_t i;
    for (i = 0; i < n; i++) {
        int a = i >= bpp ? cur[i - bpp] : 0;
        int b = prev ? prev[i] : 0;
        int c = (prev && i >= bpp) ? prev[i - bpp] : 0;
        int v;
        switch (t) {
        case 0: v = 0; break;
        case 1: v = a; break;
        case 2: v = b; break;
        case 3: v = (a + b) >> 1; break;
        case 4: v = paeth(a, b, c); break;
        default: return -1;
        }
        cur[i] = (unsigned char)((cur[i] + v) & 0xff);
    }
    return 0;
}

luz_status lz_png_decode(const unsigned char *data, size_t len, float **rgb, int *w, int *h,
                         int *maxval, char *err, size_t errsize)
{
    size_t pos = 8, idat_len = 0, channels = 0, bpp, rowbytes, rawlen, outlen, y, x;
    uint32_t width = 0, height = 0;
    int depth = 0, ctype = -1, seen_ihdr = 0, seen_iend = 0;
    unsigned char *idat = NULL, *raw = NULL;
    float *pix = NULL;
    const char *why = NULL;
    luz_status st = LUZ_ERR_IO;

    if (len < 8 || memcmp(data, png_sig, 8) != 0) {
        snprintf(err, errsize, "not a PNG file (bad signature)");
        return LUZ_ERR_IO;
    }
    while (!seen_iend) {
        uint32_t n;
        const unsigned char *type, *body;
        if (len - pos < 12) {
            snprintf(err, errsize, "truncated PNG (no IEND chunk)");
            goto fail;
        }
        n = rd32(data + pos);
        type = data + pos + 4;
        body = data + pos + 8;
        if (n > 0x7fffffffu || len - pos - 12 < n) {
            snprintf(err, errsize, "truncated or corrupt PNG chunk '%.4s'", (const char *)type);
            goto fail;
        }
        if (lz_crc32(lz_crc32(0, type, 4), body, n) != rd32(body + n)) {
            snprintf(err, errsize, "CRC mismatch in PNG chunk '%.4s' (corrupt file)",
                     (const char *)type);
            goto fail;
        }
        if (!seen_ihdr && memcmp(type, "IHDR", 4) != 0) {
            snprintf(err, errsize, "corrupt PNG: first chunk is not IHDR");
            goto fail;
        }
        if (memcmp(type, "IHDR", 4) == 0) {
            if (seen_ihdr || n != 13) {
                snprintf(err, errsize, "corrupt PNG: bad IHDR chunk");
                goto fail;
            }
            seen_ihdr = 1;
            width = rd32(body);
            height = rd32(body + 4);
            depth = body[8];
            ctype = body[9];
            if (width == 0 || height == 0 || body[10] != 0 || body[11] != 0 || body[12] > 1) {
                snprintf(err, errsize, "corrupt PNG: bad IHDR fields");
                goto fail;
            }
            if (body[12] == 1) {
                snprintf(err, errsize, "interlaced (Adam7) PNG is not supported; "
                                       "write it without interlacing");
                st = LUZ_ERR_UNSUPPORTED;
                goto fail;
            }
            if (width > LZ_IMAGE_MAX_DIM || height > LZ_IMAGE_MAX_DIM ||
                (size_t)width * height > LZ_IMAGE_MAX_PIXELS) {
                snprintf(err, errsize, "PNG too large (%lux%lu)", (unsigned long)width,
                         (unsigned long)height);
                st = LUZ_ERR_UNSUPPORTED;
                goto fail;
            }
            channels = ctype == 0 ? 1 : ctype == 2 ? 3 : ctype == 4 ? 2 : ctype == 6 ? 4 : 0;
            if (channels == 0 || (depth != 8 && depth != 16)) {
                snprintf(err, errsize,
                         "PNG colour type %d with bit depth %d is not supported "
                         "(8/16-bit grey, grey+alpha, RGB or RGBA only)",
                         ctype, depth);
                st = LUZ_ERR_UNSUPPORTED;
                goto fail;
            }
        } else if (memcmp(type, "IDAT", 4) == 0) {
            unsigned char *p = realloc(idat, idat_len + n + 1);
            if (!p) {
                st = LUZ_ERR_NOMEM;
                snprintf(err, errsize, "out of memory");
                goto fail;
            }
            idat = p;
            memcpy(idat + idat_len, body, n);
            idat_len += n;
        } else if (memcmp(type, "IEND", 4) == 0) {
            seen_iend = 1;
        } else if (!(type[0] & 0x20)) {
            /* A critical chunk we do not know (bit 5 of the first byte clear). */
            snprintf(err, errsize, "PNG chunk '%.4s' is not supported", (const char *)type);
            st = LUZ_ERR_UNSUPPORTED;
            goto fail;
        }
        pos += 12 + (size_t)n;
    }
    if (!idat) {
        snprintf(err, errsize, "corrupt PNG: no IDAT chunk");
        goto fail;
    }

    bpp = channels * (size_t)depth / 8;
    rowbytes = (size_t)width * bpp;
    rawlen = (rowbytes + 1) * height;
    /* Deflate expands at most 1032:1 (a 258-byte match coded in 2 bits), so
     * an IHDR promising more than that from the IDAT data is corrupt (or
     * hostile): refuse it before allocating for it. */
    if (rawlen / 1032 > idat_len + 64) {
        snprintf(err, errsize, "corrupt PNG: %lu bytes of image data cannot hold a %lux%lu image",
                 (unsigned long)idat_len, (unsigned long)width, (unsigned long)height);
        goto fail;
    }
    raw = malloc(rawlen);
    pix = malloc(sizeof *pix * (size_t)width * height * 3);
    if (!raw || !pix) {
        st = LUZ_ERR_NOMEM;
        snprintf(err, errsize, "out of memory");
        goto fail;
    }
    if (lz_zlib_decompress(idat, idat_len, raw, rawlen, &outlen, &why) != 0) {
        snprintf(err, errsize, "corrupt PNG image data: %s", why);
        goto fail;
    }
    if (outlen != rawlen) {
        snprintf(err, errsize, "corrupt PNG: image data is %lu bytes short",
                 (unsigned long)(rawlen - outlen));
        goto fail;
    }
    for (y = 0; y < height; y++) {
        unsigned char *row = raw + y * (rowbytes + 1);
        const unsigned char *prev = y ? row - rowbytes : NULL;
        if (unfilter_row(row[0], row + 1, prev, rowbytes, bpp) != 0) {
            snprintf(err, errsize, "corrupt PNG: bad filter type %d in row %lu", row[0],
                     (unsigned long)y);
            goto fail;
        }
    }
    for (y = 0; y < height; y++) {
        const unsigned char *row = raw + y * (rowbytes + 1) + 1;
        float *dst = pix + y * (size_t)width * 3;
        for (x = 0; x < width; x++) {
            float v[4];
            size_t c;
            for (c = 0; c < channels; c++) {
                const unsigned char *s = row + (x * channels + c) * (size_t)(depth / 8);
                v[c] = depth == 16 ? (float)((s[0] << 8 | s[1]) / 65535.0)
                                   : (float)(s[0] / 255.0);
            }
            if (channels <= 2) {
                dst[3 * x] = dst[3 * x + 1] = dst[3 * x + 2] = v[0];
            } else {
                dst[3 * x] = v[0];
                dst[3 * x + 1] = v[1];
                dst[3 * x + 2] = v[2];
            }
        }
    }
    free(idat);
    free(raw);
    *rgb = pix;
    *w = (int)width;
    *h = (int)height;
    *maxval = depth == 16 ? 65535 : 255;
    return LUZ_OK;
fail:
    free(idat);
    free(raw);
    free(pix);
    return st;
}
