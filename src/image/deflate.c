/* SPDX-License-Identifier: MIT */
/*
 * deflate.c - luz's own zlib/deflate encoder (RFC 1950, RFC 1951) for PNG.
 *
 * LZ77 with hash chains over a 32 KiB window and one-step lazy matching
 * turns the input into literal/match tokens; each block of tokens is then
 * written with whichever Huffman code is smaller for it, the fixed one of
 * RFC 1951 section 3.2.6 or a dynamic one built from the block's symbol
 * counts (section 3.2.7).  Rendered images (large flat regions after PNG's
 * row filters) shrink several-fold, far below stored blocks.
 */
#include "image/codec.h"

#include <stdlib.h>
#include <string.h>

#define WSIZE 32768
#define WMASK (WSIZE - 1)
#define HASH_BITS 15
#define HASH_SIZE (1 << HASH_BITS)
#define MIN_MATCH 3
#define MAX_MATCH 258
#define MAX_CHAIN 96
#define NICE_MATCH 258
#define BLOCK_TOKENS (1 << 16)

/* RFC 1951's tables, shared with inflate.c (declared in codec.h). */
/* Length codes 257..285: base length and extra bits (3.2.5). */
const unsigned short lz_deflate_len_base[29] = {
    3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31,
    35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258
};
const unsigned char lz_deflate_len_extra[29] = {
    0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2,
    3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0
};
/* Distance codes 0..29. */
const unsigned short lz_deflate_dist_base[30] = {
    1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193,
    257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577
};
const unsigned char lz_deflate_dist_extra[30] = {
    0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6,
    7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13
};
/* Order in which code-length code lengths are sent (3.2.7). */
const unsigned char lz_deflate_clen_order[19] = {
    16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15
};
#define len_base lz_deflate_len_base
#define len_extra lz_deflate_len_extra
#define dist_base lz_deflate_dist_base
#define dist_extra lz_deflate_dist_extra
#define clen_order lz_deflate_clen_order

typedef struct bitwriter {
    lz_bytes *out;
    uint64_t buf;
    int n;
} bitwriter;

/* Appends the low `count` bits of v, least significant first (3.1.1). */
static void put_bits(bitwriter *bw, uint32_t v, int count)
{
    bw->buf |= (uint64_t)v << bw->n;
    bw->n += count;
    while (bw->n >= 8) {
        lz_bytes_put_u8(bw->out, (unsigned)(bw->buf & 0xffu));
        bw->buf >>= 8;
        bw->n -= 8;
    }
}

static void flush_bits(bitwriter *bw)
{
    if (bw->n > 0)
        lz_bytes_put_u8(bw->out, (unsigned)(bw->buf & 0xffu));
    bw->buf = 0;
    bw->n = 0;
}

/* Canonical codes from code lengths (3.2.2), stored bit-reversed because
 * Huffman codes are sent most significant bit first into an LSB-first
 * stream. */
static void make_codes(const unsigned char *lens, int n, uint16_t *codes)
{
    unsigned count[16] = {0}, next[16];
    unsigned code = 0;
    int i, b;

    for (i = 0; i < n; i++)
        count[lens[i]]++;
    count[0] = 0;
    for (b = 1; b < 16; b++) {
        code = (code + count[b - 1]) << 1;
        next[b] = code;
    }
    for (i = 0; i < n; i++) {
        unsigned c, r = 0;
        int l = lens[i];
        if (!l) {
            codes[i] = 0;
            continue;
        }
        c = next[l]++;
        for (b = 0; b < l; b++)
            r |= ((c >> b) & 1u) << (l - 1 - b);
        codes[i] = (uint16_t)r;
    }
}

/* Huffman code lengths for freq[0..n) limited to `limit` bits.  A plain
 * Huffman tree is built; if it is too deep the counts are halved (keeping
 * used symbols at least 1) and it is rebuilt, which converges quickly and
 * costs little compression.  At least two symbols get a code so that every
 * decoder sees a complete code. */
static void make_lengths(const uint32_t *freq_in, int n, int limit, unsigned char *lens)
{
    uint32_t freq[288], w[2 * 288];
    int parent[2 * 288];
    unsigned char alive[2 * 288];
    int i, used, nodes, maxlen;

    for (i = 0; i < n; i++)
        freq[i] = freq_in[i];
    used = 0;
    for (i = 0; i < n; i++)
        used += freq[i] != 0;
    for (i = 0; i < n && used < 2; i++)
        if (!freq[i]) {
            freq[i] = 1;
            used++;
        }
    for (;;) {
        nodes = 0;
        for (i = 0; i < n; i++) {
            w[i] = freq[i];
            alive[i] = freq[i] != 0;
            parent[i] = -1;
        }
        nodes = n;
        for (;;) {
            int a = -1, b = -1, k;
            for (k = 0; k < nodes; k++) {
                if (!alive[k])
                    continue;
                if (a < 0 || w[k] < w[a]) {
                    b = a;
                    a = k;
                } else if (b < 0 || w[k] < w[b]) {
                    b = k;
                }
            }
            if (b < 0)
                break;
            w[nodes] = w[a] + w[b];
            alive[nodes] = 1;
            parent[nodes] = -1;
            alive[a] = alive[b] = 0;
            parent[a] = parent[b] = nodes;
            nodes++;
        }
        maxlen = 0;
        for (i = 0; i < n; i++) {
            int d = 0, p = i;
            if (!freq[i]) {
                lens[i] = 0;
                continue;
            }
            while (parent[p] >= 0) {
                p = parent[p];
                d++;
            }
            lens[i] = (unsigned char)d;
            if (d > maxlen)
                maxlen = d;
        }
        if (maxlen <= limit)
            return;
        for (i = 0; i < n; i++)
            if (freq[i])
                freq[i] = (freq[i] >> 1) | 1u;
    }
}

static int len_code(int len)
{
    int c = 0;
    while (c < 28 && len_base[c + 1] <= len)
        c++;
    return c;
}

static int dist_code(int dist)
{
    int lo = 0, hi = 29;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (dist_base[mid] <= dist)
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

/* A token: literal byte (dist 0) or match (len 3..258, dist 1..32768). */
typedef struct token {
    uint16_t len_or_lit;
    uint16_t dist;
} token;

typedef struct block_code {
    unsigned char ll_len[288], d_len[30];
    uint16_t ll_code[288], d_code[30];
} block_code;

/* Code-length symbols of a dynamic header: RLE of the lengths (3.2.7). */
typedef struct clen_seq {
    unsigned char sym[288 + 30], extra[288 + 30];
    int n;
} clen_seq;

static void rle_lengths(const unsigned char *lens, int total, clen_seq *s)
{
    int i = 0;
    s->n = 0;
    while (i < total) {
        int run = 1, v = lens[i];
        while (i + run < total && lens[i + run] == v)
            run++;
        if (v == 0 && run >= 3) {
            int r = run > 138 ? 138 : run;
            if (r >= 11) {
                s->sym[s->n] = 18;
                s->extra[s->n++] = (unsigned char)(r - 11);
            } else {
                s->sym[s->n] = 17;
                s->extra[s->n++] = (unsigned char)(r - 3);
            }
            i += r;
        } else if (v != 0 && run >= 4) {
            int r = run - 1 > 6 ? 6 : run - 1;
            s->sym[s->n] = (unsigned char)v;
            s->extra[s->n++] = 0;
            s->sym[s->n] = 16;
            s->extra[s->n++] = (unsigned char)(r - 3);
            i += 1 + r;
        } else {
            s->sym[s->n] = (unsigned char)v;
            s->extra[s->n++] = 0;
            i++;
        }
    }
}

static void write_block(bitwriter *bw, const token *tok, size_t ntok, int final)
{
    uint32_t ll_freq[288] = {0}, d_freq[30] = {0}, cl_freq[19] = {0};
    block_code fixed, dyn;
    unsigned char all_len[288 + 30], cl_len[19];
    uint16_t cl_code[19];
    clen_seq seq;
    uint64_t cost_fixed = 3, cost_dyn = 3 + 5 + 5 + 4;
    int hlit, hdist, hclen, i;
    size_t t;
    const block_code *use;

    for (t = 0; t < ntok; t++) {
        if (tok[t].dist == 0) {
            ll_freq[tok[t].len_or_lit]++;
        } else {
            ll_freq[257 + len_code(tok[t].len_or_lit)]++;
            d_freq[dist_code(tok[t].dist)]++;
        }
    }
    ll_freq[256] = 1;

    /* The fixed code (3.2.6). */
    for (i = 0; i < 288; i++)
        fixed.ll_len[i] = (unsigned char)(i < 144 ? 8 : i < 256 ? 9 : i < 280 ? 7 : 8);
    for (i = 0; i < 30; i++)
        fixed.d_len[i] = 5;
    make_codes(fixed.ll_len, 288, fixed.ll_code);
    make_codes(fixed.d_len, 30, fixed.d_code);

    /* The dynamic code for this block. */
    make_lengths(ll_freq, 286, 15, dyn.ll_len);
    dyn.ll_len[286] = dyn.ll_len[287] = 0;
    make_lengths(d_freq, 30, 15, dyn.d_len);
    make_codes(dyn.ll_len, 288, dyn.ll_code);
    make_codes(dyn.d_len, 30, dyn.d_code);
    for (hlit = 286; hlit > 257 && dyn.ll_len[hlit - 1] == 0; hlit--)
        ;
    for (hdist = 30; hdist > 1 && dyn.d_len[hdist - 1] == 0; hdist--)
        ;
    memcpy(all_len, dyn.ll_len, (size_t)hlit);
    memcpy(all_len + hlit, dyn.d_len, (size_t)hdist);
    rle_lengths(all_len, hlit + hdist, &seq);
    for (i = 0; i < seq.n; i++)
        cl_freq[seq.sym[i]]++;
    make_lengths(cl_freq, 19, 7, cl_len);
    make_codes(cl_len, 19, cl_code);
    for (hclen = 19; hclen > 4 && cl_len[clen_order[hclen - 1]] == 0; hclen--)
        ;

    /* Compare the sizes; extra bits cost the same under both codes. */
    cost_dyn += 3u * (unsigned)hclen;
    for (i = 0; i < seq.n; i++) {
        int s = seq.sym[i];
        cost_dyn += cl_len[s] + (s == 16 ? 2 : s == 17 ? 3 : s == 18 ? 7 : 0);
    }
    for (i = 0; i < 286; i++) {
        cost_fixed += (uint64_t)ll_freq[i] * fixed.ll_len[i];
        cost_dyn += (uint64_t)ll_freq[i] * dyn.ll_len[i];
    }
    for (i = 0; i < 30; i++) {
        cost_fixed += (uint64_t)d_freq[i] * fixed.d_len[i];
        cost_dyn += (uint64_t)d_freq[i] * dyn.d_len[i];
    }

    if (cost_dyn < cost_fixed) {
        use = &dyn;
        put_bits(bw, (uint32_t)(final ? 1 : 0) | (2u << 1), 3);
        put_bits(bw, (uint32_t)(hlit - 257), 5);
        put_bits(bw, (uint32_t)(hdist - 1), 5);
        put_bits(bw, (uint32_t)(hclen - 4), 4);
        for (i = 0; i < hclen; i++)
            put_bits(bw, cl_len[clen_order[i]], 3);
        for (i = 0; i < seq.n; i++) {
            int s = seq.sym[i];
            put_bits(bw, cl_code[s], cl_len[s]);
            if (s == 16)
                put_bits(bw, seq.extra[i], 2);
            else if (s == 17)
                put_bits(bw, seq.extra[i], 3);
            else if (s == 18)
                put_bits(bw, seq.extra[i], 7);
        }
    } else {
        use = &fixed;
        put_bits(bw, (uint32_t)(final ? 1 : 0) | (1u << 1), 3);
    }

    for (t = 0; t < ntok; t++) {
        if (tok[t].dist == 0) {
            int s = tok[t].len_or_lit;
            put_bits(bw, use->ll_code[s], use->ll_len[s]);
        } else {
            int len = tok[t].len_or_lit, dist = tok[t].dist;
            int lc = len_code(len), dc = dist_code(dist);
            put_bits(bw, use->ll_code[257 + lc], use->ll_len[257 + lc]);
            if (len_extra[lc])
                put_bits(bw, (uint32_t)(len - len_base[lc]), len_extra[lc]);
            put_bits(bw, use->d_code[dc], use->d_len[dc]);
            if (dist_extra[dc])
                put_bits(bw, (uint32_t)(dist - dist_base[dc]), dist_extra[dc]);
        }
    }
    put_bits(bw, use->ll_code[256], use->ll_len[256]);
}

typedef struct matcher {
    const unsigned char *in;
    size_t len;
    int32_t *head, *prev;
} matcher;

static unsigned hash3(const unsigned char *p)
{
    return (((unsigned)p[0] << 10) ^ ((unsigned)p[1] << 5) ^ p[2]) & (HASH_SIZE - 1);
}

static void insert_pos(matcher *m, size_t pos)
{
    unsigned h;
    if (pos + MIN_MATCH > m->len)
        return;
    h = hash3(m->in + pos);
    m->prev[pos & WMASK] = m->head[h];
    m->head[h] = (int32_t)pos;
}

/* Longest earlier match for position pos (pos must not be inserted yet). */
static int longest_match(const matcher *m, size_t pos, int *dist)
{
    size_t maxlen = m->len - pos;
    int best = 0, chain = MAX_CHAIN;
    int32_t cand;

    if (maxlen < MIN_MATCH)
        return 0;
    if (maxlen > MAX_MATCH)
        maxlen = MAX_MATCH;
    cand = m->head[hash3(m->in + pos)];
    while (cand >= 0 && chain-- > 0) {
        size_t c = (size_t)cand, l = 0;
        int32_t next;
        if (pos - c > WSIZE)
            break;
        if (m->in[c + (size_t)best] == m->in[pos + (size_t)best]) {
            while (l < maxlen && m->in[c + l] == m->in[pos + l])
                l++;
            if ((int)l > best) {
                best = (int)l;
                *dist = (int)(pos - c);
                if (l >= NICE_MATCH || l >= maxlen)
                    break;
            }
        }
        next = m->prev[c & WMASK];
        if (next >= cand)
            break; /* the slot was reused by a newer position */
        cand = next;
    }
    return best >= MIN_MATCH ? best : 0;
}

int lz_zlib_compress(const unsigned char *in, size_t len, lz_bytes *out)
{
    matcher m;
    bitwriter bw;
    token *tok;
    size_t ntok = 0, pos = 0;
    int i;

    m.in = in;
    m.len = len;
    m.head = malloc(sizeof *m.head * HASH_SIZE);
    m.prev = malloc(sizeof *m.prev * WSIZE);
    tok = malloc(sizeof *tok * BLOCK_TOKENS);
    if (!m.head || !m.prev || !tok) {
        free(m.head);
        free(m.prev);
        free(tok);
        return -1;
    }
    for (i = 0; i < HASH_SIZE; i++)
        m.head[i] = -1;
    for (i = 0; i < WSIZE; i++)
        m.prev[i] = -1;

    /* CMF 0x78: deflate, 32 KiB window; FLG 0x9c makes 0x789c a multiple
     * of 31 with no preset dictionary (RFC 1950 2.2). */
    lz_bytes_put_u8(out, 0x78);
    lz_bytes_put_u8(out, 0x9c);
    bw.out = out;
    bw.buf = 0;
    bw.n = 0;

    while (pos < len) {
        int dist = 0, mlen = longest_match(&m, pos, &dist);
        if (mlen > 0 && mlen < NICE_MATCH && pos + 1 < len) {
            /* Lazy step: a longer match one byte on wins over this one. */
            int dist2 = 0, mlen2;
            insert_pos(&m, pos);
            mlen2 = longest_match(&m, pos + 1, &dist2);
            if (mlen2 > mlen) {
                tok[ntok].len_or_lit = in[pos];
                tok[ntok++].dist = 0;
                pos++;
                mlen = mlen2;
                dist = dist2;
            } else {
                /* pos is already inserted; the match starts at pos. */
                size_t k;
                tok[ntok].len_or_lit = (uint16_t)mlen;
                tok[ntok++].dist = (uint16_t)dist;
                for (k = 1; k < (size_t)mlen; k++)
                    insert_pos(&m, pos + k);
                pos += (size_t)mlen;
                goto next;
            }
        }
        if (mlen > 0) {
            size_t k;
            tok[ntok].len_or_lit = (uint16_t)mlen;
            tok[ntok++].dist = (uint16_t)dist;
            for (k = 0; k < (size_t)mlen; k++)
                insert_pos(&m, pos + k);
            pos += (size_t)mlen;
        } else {
            tok[ntok].len_or_lit = in[pos];
            tok[ntok++].dist = 0;
            insert_pos(&m, pos);
            pos++;
        }
    next:
        if (ntok >= BLOCK_TOKENS - 2) {
            write_block(&bw, tok, ntok, 0);
            ntok = 0;
        }
    }
    write_block(&bw, tok, ntok, 1);
    flush_bits(&bw);
    lz_bytes_put_be32(out, lz_adler32(1, in, len));

    free(m.head);
    free(m.prev);
    free(tok);
    return out->failed ? -1 : 0;
}
