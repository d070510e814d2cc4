/* SPDX-License-Identifier: MIT */
/*
 * checksum.c - the byte buffer shared by the encoders, and the two checksums
 * PNG needs: CRC-32 over every chunk's type and data (PNG spec section 5.5)
 * and Adler-32 at the end of the zlib stream inside IDAT (RFC 1950).
 */
#include "image/codec.h"

#include <stdlib.h>
#include <string.h>

void lz_bytes_free(lz_bytes *b)
{
    free(b->data);
    b->data = NULL;
    b->len = b->cap = 0;
}

int lz_bytes_reserve(lz_bytes *b, size_t extra)
{
    size_t need, cap;
    unsigned char *p;

    if (b->failed)
        return -1;
    if (extra > (size_t)-1 - b->len) {
        b->failed = 1;
        return -1;
    }
    need = b->len + extra;
    if (need <= b->cap)
        return 0;
    cap = b->cap ? b->cap : 256;
    while (cap < need)
        cap = cap > (size_t)-1 / 2 ? need : cap * 2;
    p = realloc(b->data, cap);
    if (!p) {
        b->failed = 1;
        return -1;
    }
    b->data = p;
    b->cap = cap;
    return 0;
}

void lz_bytes_put(lz_bytes *b, const void *p, size_t n)
{
    if (n == 0 || lz_bytes_reserve(b, n) != 0)
        return;
    memcpy(b->data + b->len, p, n);
    b->len += n;
}

void lz_bytes_put_u8(lz_bytes *b, unsigned v)
{
    unsigned char c = (unsigned char)v;
    lz_bytes_put(b, &c, 1);
}

void lz_bytes_put_be32(lz_bytes *b, uint32_t v)
{
    unsigned char c[4];
    c[0] = (unsigned char)(v >> 24);
    c[1] = (unsigned char)(v >> 16);
    c[2] = (unsigned char)(v >> 8);
    c[3] = (unsigned char)v;
    lz_bytes_put(b, c, 4);
}

/* CRC-32 four bits at a time: a 16-entry table of the reflected polynomial
 * 0xEDB88320 (entry n = CRC of the nibble n), small enough to write out and
 * free of any lazy initialisation that threads would race on. */
static const uint32_t crc_nibble[16] = {
    0x00000000u, 0x1db71064u, 0x3b6e20c8u, 0x26d930acu, 0x76dc4190u, 0x6b6b51f4u,
    0x4db26158u, 0x5005713cu, 0xedb88320u, 0xf00f9344u, 0xd6d6a3e8u, 0xcb61b38cu,
    0x9b64c2b0u, 0x86d3d2d4u, 0xa00ae278u, 0xbdbdf21cu
};

uint32_t lz_crc32(uint32_t crc, const void *data, size_t len)
{
    const unsigned char *p = data;
    size_t i;

    crc = ~crc;
    for (i = 0; i < len; i++) {
        crc ^= p[i];
        crc = (crc >> 4) ^ crc_nibble[crc & 15u];
        crc = (crc >> 4) ^ crc_nibble[crc & 15u];
    }
    return ~crc;
}

uint32_t lz_adler32(uint32_t adler, const void *data, size_t len)
{
    /* 5552 is the largest n with 255n(n+1)/2 + (n+1)(65520) < 2^32, so the
     * sums may be reduced once per block instead of per byte (RFC 1950). */
    const unsigned char *p = data;
    uint32_t a = adler & 0xffffu, b = adler >> 16;

    while (len > 0) {
        size_t n = len < 5552 ? len : 5552;
        len -= n;
        while (n--) {
            a += *p++;
            b += a;
        }
        a %= 65521u;
        b %= 65521u;
    }
    return (b << 16) | a;
}
