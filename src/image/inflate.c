/* SPDX-License-Identifier: MIT */
/*
 * inflate.c - luz's own zlib/deflate decoder (RFC 1950, RFC 1951) for
 * reading PNG files: stored, fixed-Huffman and dynamic-Huffman blocks.
 *
 * Written for robustness rather than speed: every input read and output
 * write is bounds-checked, Huffman codes are validated (over-subscribed
 * codes are rejected, incomplete ones allowed only where RFC 1951 allows a
 * single code), and errors come back as a short static message.  Symbols
 * are decoded canonically, one bit at a time, from per-length counts.
 */
#include "image/codec.h"

#include <string.h>

#define MAXBITS 15

typedef struct inflater {
    const unsigned char *in;
    size_t len, pos;     /* input and next byte */
    uint32_t bitbuf;
    int bitcnt;
    unsigned char *out;
    size_t outcap, outlen;
    const char *why;
} inflater;

/* A canonical Huffman code: count[l] codes of length l; symbol[] sorted by
 * code. */
typedef struct huffman {
    short count[MAXBITS + 1];
    short symbol[288];
} huffman;

static int need_bits(inflater *s, int n, uint32_t *v)
{
    while (s->bitcnt < n) {
        if (s->pos >= s->len) {
            s->why = "truncated compressed data";
            return -1;
        }
        s->bitbuf |= (uint32_t)s->in[s->pos++] << s->bitcnt;
        s->bitcnt += 8;
    }
    *v = s->bitbuf & ((1u << n) - 1u);
    s->bitbuf >>= n;
    s->bitcnt -= n;
    return 0;
}

/* Decodes one symbol; codes arrive most significant bit first. */
static int decode(inflater *s, const huffman *h)
{
    int code = 0, first = 0, index = 0, l;
    for (l = 1; l <= MAXBITS; l++) {
        uint32_t b;
        int count;
        if (need_bits(s, 1, &b) != 0)
            return -1;
        code |= (int)b;
        count = h->count[l];
        if (code - first < count)
            return h->symbol[index + (code - first)];
        index += count;
        first = (first + count) << 1;
        code <<= 1;
    }
    s->why = "invalid Huffman code";
    return -1;
}

/* Builds h from lengths; returns 0 for a complete code, >0 for an
 * incomplete one, -1 for an over-subscribed one. */
static int build(huffman *h, const unsigned char *lens, int n)
{
    short offs[MAXBITS + 1];
    int left = 1, l, i;

    memset(h->count, 0, sizeof h->count);
    for (i = 0; i < n; i++)
        h->count[lens[i]]++;
    if (h->count[0] == n)
        return 0; /* no codes: complete, but decoding anything fails */
    for (l = 1; l <= MAXBITS; l++) {
        left <<= 1;
        left -= h->count[l];
        if (left < 0)
            return -1;
    }
    offs[1] = 0;
    for (l = 1; l < MAXBITS; l++)
        offs[l + 1] = (short)(offs[l] + h->count[l]);
    for (i = 0; i < n; i++)
        if (lens[i])
            h->symbol[offs[lens[i]]++] = (short)i;
    return left;
}

/* RFC 1951's tables live in deflate.c (codec.h). */
#define len_base lz_deflate_len_base
#define len_extra lz_deflate_len_extra
#define dist_base lz_deflate_dist_base
#define dist_extra lz_deflate_dist_extra

static int put_byte(inflater *s, unsigned char c)
{
    if (s->outlen >= s->outcap) {
        s->why = "more decompressed data than expected";
        return -1;
    }
    s->out[s->outlen++] = c;
    return 0;
}

static int codes(inflater *s, const huffman *lc, const huffman *dc)
{
    for (;;) {
        int sym = decode(s, lc);
        if (sym < 0)
            return -1;
        if (sym < 256) {
            if (put_byte(s, (unsigned char)sym) != 0)
                return -1;
        } else if (sym == 256) {
            return 0;
        } else {
            uint32_t e;
            size_t len, dist, k;
            sym -= 257;
            if (sym >= 29) {
                s->why = "invalid length code";
                return -1;
            }
            if (need_bits(s, len_extra[sym], &e) != 0)
                return -1;
            len = len_base[sym] + e;
            sym = decode(s, dc);
            if (sym < 0)
                return -1;
            if (sym >= 30) {
                s->why = "invalid distance code";
                return -1;
            }
            if (need_bits(s, dist_extra[sym], &e) != 0)
                return -1;
            dist = dist_base[sym] + e;
            if (dist > s->outlen) {
                s->why = "distance too far back";
                return -1;
            }
            if (len > s->outcap - s->outlen) {
                s->why = "more decompressed data than expected";
                return -1;
            }
            for (k = 0; k < len; k++) {
                s->out[s->outlen] = s->out[s->outlen - dist];
                s->outlen++;
            }
        }
    }
}

static int stored(inflater *s)
{
    unsigned n, nc;
    s->bitbuf = 0;
    s->bitcnt = 0; /* skip to the byte boundary */
    if (s->len - s->pos < 4) {
        s->why = "truncated stored block";
        return -1;
    }
    n = s->in[s->pos] | (unsigned)s->in[s->pos + 1] << 8;
    nc = s->in[s->pos + 2] | (unsigned)s->in[s->pos + 3] << 8;
    s->pos += 4;
    if (n != (~nc & 0xffffu)) {
        s->why = "stored block length check failed";
        return -1;
    }
    if (s->len - s->pos < n) {
        s->why = "truncated stored block";
        return -1;
    }
    if (n > s->outcap - s->outlen) {
        s->why = "more decompressed data than expected";
        return -1;
    }
    memcpy(s->out + s->outlen, s->in + s->pos, n);
    s->outlen += n;
    s->pos += n;
    return 0;
}

static int fixed(inflater *s)
{
    huffman lc, dc;
    unsigned char lens[288];
    int i;
    for (i = 0; i < 288; i++)
        lens[i] = (unsigned char)(i < 144 ? 8 : i < 256 ? 9 : i < 280 ? 7 : 8);
    build(&lc, lens, 288);
    for (i = 0; i < 30; i++)
        lens[i] = 5;
    build(&dc, lens, 30);
    return codes(s, &lc, &dc);
}

static int dynamic(inflater *s)
{
    const unsigned char *order = lz_deflate_clen_order;
    unsigned char lens[286 + 30];
    huffman lc, dc;
    uint32_t v;
    int nlen, ndist, ncode, i, r;

    if (need_bits(s, 5, &v) != 0)
        return -1;
    nlen = (int)v + 257;
    if (need_bits(s, 5, &v) != 0)
        return -1;
    ndist = (int)v + 1;
    if (need_bits(s, 4, &v) != 0)
        return -1;
    ncode = (int)v + 4;
    if (nlen > 286 || ndist > 30) {
        s->why = "bad dynamic block counts";
        return -1;
    }
    memset(lens, 0, sizeof lens);
    for (i = 0; i < ncode; i++) {
        if (need_bits(s, 3, &v) != 0)
            return -1;
        lens[order[i]] = (unsigned char)v;
    }
    if (build(&lc, lens, 19) != 0) {
        s->why = "bad code-length code";
        return -1;
    }
    i = 0;
    while (i < nlen + ndist) {
        int sym = decode(s, &lc), rep;
        unsigned char val = 0;
        if (sym < 0)
            return -1;
        if (sym < 16) {
            lens[i++] = (unsigned char)sym;
            continue;
        }
        if (sym == 16) {
            if (i == 0) {
                s->why = "repeat with no previous length";
                return -1;
            }
            val = lens[i - 1];
            if (need_bits(s, 2, &v) != 0)
                return -1;
            rep = 3 + (int)v;
        } else if (sym == 17) {
            if (need_bits(s, 3, &v) != 0)
                return -1;
            rep = 3 + (int)v;
        } else {
            if (need_bits(s, 7, &v) != 0)
                return -1;
            rep = 11 + (int)v;
        }
        if (i + rep > nlen + ndist) {
            s->why = "too many code lengths";
            return -1;
        }
        while (rep--)
            lens[i++] = val;
    }
    if (lens[256] == 0) {
        s->why = "no end-of-block code";
        return -1;
    }
    r = build(&lc, lens, nlen);
    if (r < 0 || (r > 0 && nlen - lc.count[0] != 1)) {
        s->why = "bad literal/length code";
        return -1;
    }
    r = build(&dc, lens + nlen, ndist);
    if (r < 0 || (r > 0 && ndist - dc.count[0] != 1)) {
        s->why = "bad distance code";
        return -1;
    }
    return codes(s, &lc, &dc);
}

int lz_inflate(const unsigned char *in, size_t len, unsigned char *out, size_t outcap,
               size_t *outlen, size_t *used, const char **why)
{
    inflater s;
    uint32_t last, type;
    int rc = 0;

    memset(&s, 0, sizeof s);
    s.in = in;
    s.len = len;
    s.out = out;
    s.outcap = outcap;
    do {
        if (need_bits(&s, 1, &last) != 0 || need_bits(&s, 2, &type) != 0) {
            rc = -1;
            break;
        }
        if (type == 0)
            rc = stored(&s);
        else if (type == 1)
            rc = fixed(&s);
        else if (type == 2)
            rc = dynamic(&s);
        else {
            s.why = "invalid block type";
            rc = -1;
        }
    } while (rc == 0 && !last);
    *outlen = s.outlen;
    if (used)
        *used = s.pos;
    if (why)
        *why = rc ? s.why : NULL;
    return rc;
}

int lz_zlib_decompress(const unsigned char *in, size_t len, unsigned char *out, size_t outcap,
                       size_t *outlen, const char **why)
{
    size_t used = 0;
    uint32_t want;

    *outlen = 0;
    if (len < 2) {
        *why = "truncated zlib header";
        return -1;
    }
    if ((in[0] & 0x0f) != 8 || (in[0] >> 4) > 7 || ((unsigned)in[0] << 8 | in[1]) % 31 != 0) {
        *why = "bad zlib header";
        return -1;
    }
    if (in[1] & 0x20) {
        *why = "zlib preset dictionary not allowed";
        return -1;
    }
    if (lz_inflate(in + 2, len - 2, out, outcap, outlen, &used, why) != 0)
        return -1;
    if (len - 2 - used < 4) {
        *why = "truncated zlib checksum";
        return -1;
    }
    want = (uint32_t)in[2 + used] << 24 | (uint32_t)in[3 + used] << 16 |
           (uint32_t)in[4 + used] << 8 | in[5 + used];
    if (lz_adler32(1, out, *outlen) != want) {
        *why = "zlib checksum mismatch";
        return -1;
    }
    return 0;
}
