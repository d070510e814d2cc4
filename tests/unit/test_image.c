/* SPDX-License-Identifier: MIT */
/*
 * test_image.c - unit tests of src/image: section 10's channel encoding,
 * the checksums, deflate/inflate, PNG/PPM/PFM layout and round trips on an
 * asymmetric image, atomic writing, robustness on corrupt files, and the
 * imgdiff metrics.  Expected values are worked out by hand (or are the
 * published check values of CRC-32 and Adler-32).
 */
#include "harness/test.h"
#include "image/codec.h"
#include "image/diff.h"
#include "image/image.h"

#include <dirent.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- helpers ---------------------------------------------------------- */

static char tmpdir[64];

static const char *tmp_path(const char *name)
{
    static char buf[4][128];
    static int k;
    if (!tmpdir[0]) {
        strcpy(tmpdir, "/tmp/luz_test_image_XXXXXX");
        if (!mkdtemp(tmpdir))
            return name;
    }
    k = (k + 1) & 3;
    snprintf(buf[k], sizeof buf[k], "%s/%s", tmpdir, name);
    return buf[k];
}

static unsigned char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    unsigned char *d;
    long n;
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    d = malloc((size_t)n + 1);
    if (d && fread(d, 1, (size_t)n, f) != (size_t)n) {
        free(d);
        d = NULL;
    }
    fclose(f);
    *len = (size_t)n;
    return d;
}

static void spit(const char *path, const void *d, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (f) {
        fwrite(d, 1, n, f);
        fclose(f);
    }
}

/* Removes tmpdir and everything in it (the runner's children end with
 * _exit, so there is no atexit hook: each test that made files calls this). */
static void rm_tree(const char *path)
{
    DIR *d = opendir(path);
    struct dirent *e;
    if (d) {
        while ((e = readdir(d)) != NULL) {
            size_t n = strlen(path) + strlen(e->d_name) + 2;
            char *sub;
            if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
                continue;
            sub = malloc(n);
            if (!sub)
                break;
            memcpy(sub, path, strlen(path));
            sub[strlen(path)] = '/';
            memcpy(sub + strlen(path) + 1, e->d_name, strlen(e->d_name) + 1);
            chmod(sub, 0755);
            rm_tree(sub);
            free(sub);
        }
        closedir(d);
        rmdir(path);
    } else {
        unlink(path);
    }
}

static void cleanup(void)
{
    if (tmpdir[0])
        rm_tree(tmpdir);
    tmpdir[0] = '\0';
}

/* Files in tmpdir whose name starts with '.': leftovers of a failed write. */
static int count_hidden(void)
{
    DIR *d = opendir(tmpdir);
    struct dirent *e;
    int n = 0;
    if (!d)
        return -1;
    while ((e = readdir(d)) != NULL)
        if (e->d_name[0] == '.' && strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            n++;
    closedir(d);
    return n;
}

/* A 5x7 capital F, red (1,0,0) on blue (0,0,1), plus one grey 0.5 pixel at
 * the bottom right: a flip, a transpose or a channel swap all show. */
#define FW 5
#define FH 7
static const char *fglyph[FH] = {"RRRRB", "RBBBB", "RRRBB", "RBBBB", "RBBBB", "RBBBB", "BBBBG"};

static float *make_f(void)
{
    float *p = malloc(sizeof *p * FW * FH * 3);
    int x, y;
    for (y = 0; y < FH; y++)
        for (x = 0; x < FW; x++) {
            float *q = p + 3 * (y * FW + x);
            char c = fglyph[y][x];
            q[0] = c == 'R' ? 1.0f : c == 'G' ? 0.5f : 0.0f;
            q[1] = c == 'G' ? 0.5f : 0.0f;
            q[2] = c == 'B' ? 1.0f : c == 'G' ? 0.5f : 0.0f;
        }
    return p;
}

/* Checks a read-back F image: codes for 'R'/'B' are 0 or maxval exactly,
 * grey 0.5 linear must come back as grey_code/maxval (maxval 1: floats). */
static void check_f(const float *r, int w, int h, int maxval, double grey_code)
{
    int x, y;
    CHECK_EQ(w, FW);
    CHECK_EQ(h, FH);
    if (w != FW || h != FH)
        return;
    for (y = 0; y < FH; y++)
        for (x = 0; x < FW; x++) {
            const float *q = r + 3 * (y * FW + x);
            char c = fglyph[y][x];
            if (c == 'G') {
                CHECK_NEAR(q[0] * maxval, grey_code, 1e-3);
                CHECK_NEAR(q[1] * maxval, grey_code, 1e-3);
                CHECK_NEAR(q[2] * maxval, grey_code, 1e-3);
            } else {
                CHECK_NEAR(q[0], c == 'R' ? 1.0 : 0.0, 0);
                CHECK_NEAR(q[1], 0.0, 0);
                CHECK_NEAR(q[2], c == 'B' ? 1.0 : 0.0, 0);
            }
        }
}

static uint32_t rd32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* Finds chunk `type` in a PNG; returns its data or NULL, length in *n. */
static const unsigned char *find_chunk(const unsigned char *d, size_t len, const char *type,
                                       uint32_t *n)
{
    size_t pos = 8;
    while (pos + 12 <= len) {
        uint32_t cn = rd32(d + pos);
        if (memcmp(d + pos + 4, type, 4) == 0) {
            *n = cn;
            return d + pos + 8;
        }
        pos += 12 + cn;
    }
    return NULL;
}

static void add_chunk(lz_bytes *b, const char *type, const unsigned char *d, size_t n)
{
    lz_bytes_put_be32(b, (uint32_t)n);
    lz_bytes_put(b, type, 4);
    lz_bytes_put(b, d, n);
    lz_bytes_put_be32(b, lz_crc32(lz_crc32(0, type, 4), d, n));
}

/* A PNG built by hand from already filtered scanlines. */
static void make_png(lz_bytes *b, int w, int h, int depth, int ctype, int interlace,
                     const unsigned char *filtered, size_t n)
{
    static const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    unsigned char ihdr[13] = {0};
    lz_bytes z = {0};
    ihdr[3] = (unsigned char)w;
    ihdr[7] = (unsigned char)h;
    ihdr[8] = (unsigned char)depth;
    ihdr[9] = (unsigned char)ctype;
    ihdr[12] = (unsigned char)interlace;
    lz_bytes_put(b, sig, 8);
    add_chunk(b, "IHDR", ihdr, 13);
    lz_zlib_compress(filtered, n, &z);
    add_chunk(b, "IDAT", z.data, z.len);
    add_chunk(b, "IEND", NULL, 0);
    lz_bytes_free(&z);
}

/* ---- encoding (section 10) --------------------------------------------- */

TEST(image_encode_linear_edges)
{
    CHECK_EQ(lz_encode_channel(0.0, 16, 1), 0);
    CHECK_EQ(lz_encode_channel(1.0, 16, 1), 65535);
    CHECK_EQ(lz_encode_channel(1.7, 16, 1), 65535);
    CHECK_EQ(lz_encode_channel(-0.2, 16, 1), 0);
    CHECK_EQ(lz_encode_channel(NAN, 16, 1), 0);
    CHECK_EQ(lz_encode_channel(NAN, 8, 0), 0);
    CHECK_EQ(lz_encode_channel(INFINITY, 8, 1), 255);
    CHECK_EQ(lz_encode_channel(-INFINITY, 8, 0), 0);
    /* 0.5 * 65535 + 0.5 = 32768.0 exactly; 0.5 * 255 + 0.5 = 128.0 */
    CHECK_EQ(lz_encode_channel(0.5, 16, 1), 32768);
    CHECK_EQ(lz_encode_channel(0.5, 8, 1), 128);
    /* 1/65535 is one unit; 0.49/65535 rounds down, 0.51/65535 up */
    CHECK_EQ(lz_encode_channel(1.0 / 65535, 16, 1), 1);
    CHECK_EQ(lz_encode_channel(0.49 / 65535, 16, 1), 0);
    CHECK_EQ(lz_encode_channel(0.51 / 65535, 16, 1), 1);
    CHECK_EQ(lz_encode_channel(0.51 / 255, 8, 1), 1);
}

TEST(image_encode_srgb_curve)
{
    /* At the threshold 0.0031308 the linear segment gives 12.92 * v =
     * 0.040449936: 10.31 in 8 bits, 2650.89 in 16 bits. */
    CHECK_EQ(lz_encode_channel(0.0031308, 8, 0), 10);
    CHECK_EQ(lz_encode_channel(0.0031308, 16, 0), 2651);
    /* Just above, the power segment: 1.055 v^(1/2.4) - 0.055 = 0.0404512 */
    CHECK_EQ(lz_encode_channel(0.0031309, 16, 0), 2651);
    /* 0.001 -> 0.01292 -> 3.29 (8-bit), 846.71 (16-bit) */
    CHECK_EQ(lz_encode_channel(0.001, 8, 0), 3);
    CHECK_EQ(lz_encode_channel(0.001, 16, 0), 847);
    /* 0.5 -> 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357 -> 187.52 / 48191.62 */
    CHECK_EQ(lz_encode_channel(0.5, 8, 0), 188);
    CHECK_EQ(lz_encode_channel(0.5, 16, 0), 48192);
    /* 0.25 -> 0.537099 -> 136.96 */
    CHECK_EQ(lz_encode_channel(0.25, 8, 0), 137);
    CHECK_EQ(lz_encode_channel(1.0, 16, 0), 65535);
    CHECK_EQ(lz_encode_channel(3.0, 8, 0), 255);
    CHECK_EQ(lz_encode_channel(-0.5, 16, 0), 0);
}

/* ---- checksums and deflate --------------------------------------------- */

TEST(image_crc32_known)
{
    const char *fox = "The quick brown fox jumps over the lazy dog";
    CHECK_EQ(lz_crc32(0, "123456789", 9), 0xCBF43926u);
    CHECK_EQ(lz_crc32(0, "", 0), 0);
    CHECK_EQ(lz_crc32(0, fox, strlen(fox)), 0x414FA339u);
    /* Every PNG ends with IEND's CRC, AE 42 60 82. */
    CHECK_EQ(lz_crc32(0, "IEND", 4), 0xAE426082u);
    /* Running CRC over two pieces equals the CRC of the whole. */
    CHECK_EQ(lz_crc32(lz_crc32(0, "1234", 4), "56789", 5), 0xCBF43926u);
}

TEST(image_adler32_known)
{
    CHECK_EQ(lz_adler32(1, "Wikipedia", 9), 0x11E60398u);
    CHECK_EQ(lz_adler32(1, "123456789", 9), 0x091E01DEu);
    CHECK_EQ(lz_adler32(1, "", 0), 1);
}

static int roundtrip(const unsigned char *in, size_t n, size_t *zlen)
{
    lz_bytes z = {0};
    unsigned char *out = malloc(n + 1);
    size_t outlen = 0;
    const char *why = NULL;
    int ok;
    if (lz_zlib_compress(in, n, &z) != 0) {
        free(out);
        return 0;
    }
    *zlen = z.len;
    ok = lz_zlib_decompress(z.data, z.len, out, n + 1, &outlen, &why) == 0 && outlen == n &&
         (n == 0 || memcmp(in, out, n) == 0);
    lz_bytes_free(&z);
    free(out);
    return ok;
}

TEST(image_deflate_roundtrip)
{
    size_t n = 300000, i, zlen = 0;
    unsigned char *buf = malloc(n);
    uint32_t seed = 12345;

    CHECK(roundtrip((const unsigned char *)"", 0, &zlen));
    CHECK(roundtrip((const unsigned char *)"a", 1, &zlen));
    CHECK(roundtrip((const unsigned char *)"abcabcabcabcabcabcabcabc", 24, &zlen));
    /* A long run: matches of 258 at distance 1 -> a few hundred bytes. */
    memset(buf, 7, n);
    CHECK(roundtrip(buf, n, &zlen));
    CHECK(zlen < 2000);
    /* Noise: must survive, incompressible so about the input size. */
    for (i = 0; i < n; i++) {
        seed = seed * 1103515245u + 12345u;
        buf[i] = (unsigned char)(seed >> 23);
    }
    CHECK(roundtrip(buf, n, &zlen));
    /* Mixed: short repeats at all distances, many blocks of tokens. */
    for (i = 0; i < n; i++)
        buf[i] = (unsigned char)((i % 1000 < 500) ? (i * 7 / 13) & 0x3f : buf[i]);
    CHECK(roundtrip(buf, n, &zlen));
    CHECK(zlen < n);
    free(buf);
}

TEST(image_inflate_known_streams)
{
    /* zlib's own fixed-Huffman encoding of "hello" */
    static const unsigned char hello[] = {0x78, 0xda, 0xcb, 0x48, 0xcd, 0xc9, 0xc9,
                                          0x07, 0x00, 0x06, 0x2c, 0x02, 0x15};
    /* A stored block by hand: BFINAL=1 BTYPE=00, LEN 5, NLEN ~5, "luz!!" */
    static const unsigned char stored[] = {0x78, 0x01, 0x01, 0x05, 0x00, 0xfa, 0xff, 'l',
                                           'u',  'z',  '!',  '!',  0x05, 0xc6, 0x01, 0x9e};
    /* zlib -9 of the text below: a dynamic-Huffman block (BTYPE 2) */
    static const char *dyn_hex =
        "78da6dd2cb0d83400c04d056b60458f6ab5483a2dc38417280ea5380df75e4f978ec251dbf277dcf"
        "fdfdb9d2b9dfd72bad112a119a20b688e51ab10d73057a0db603e936d8825a7ac47a06170e706d98"
        "9bda16f1fa82f6a057c19d6a4f07d21da5076e45be810ab06e46cb03dc0adb8c0a861e434f802c2b"
        "e606ea6bc0fe15920c9d";
    unsigned char out[1024], dyn[200];
    char text[1024];
    size_t outlen, n = 0, i, tl = 0;
    const char *why = NULL;

    CHECK(lz_zlib_decompress(hello, sizeof hello, out, sizeof out, &outlen, &why) == 0);
    CHECK_EQ(outlen, 5);
    CHECK(memcmp(out, "hello", 5) == 0);

    /* a = 1+108+117+122+33+33 = 414, b = 109+226+348+381+414 = 1478 */
    CHECK_EQ(lz_adler32(1, "luz!!", 5), 0x05c6019eu);
    CHECK(lz_zlib_decompress(stored, sizeof stored, out, sizeof out, &outlen, &why) == 0);
    CHECK_EQ(outlen, 5);
    CHECK(memcmp(out, "luz!!", 5) == 0);

    for (i = 0; dyn_hex[i] && dyn_hex[i + 1]; i += 2) {
        unsigned v;
        sscanf(dyn_hex + i, "%2x", &v);
        dyn[n++] = (unsigned char)v;
    }
    CHECK_EQ((dyn[2] >> 1) & 3, 2);
    for (i = 0; i < 40; i++)
        tl += (size_t)sprintf(text + tl, "%d luz traces rays; ", (int)(i * i % 97));
    CHECK(lz_zlib_decompress(dyn, n, out, sizeof out, &outlen, &why) == 0);
    CHECK_EQ(outlen, tl);
    CHECK(memcmp(out, text, tl) == 0);

    /* Output larger than the buffer is an error, not an overflow. */
    CHECK(lz_zlib_decompress(dyn, n, out, 100, &outlen, &why) != 0);
    CHECK_CONTAINS(why, "more decompressed data");
}

TEST(image_inflate_corrupt_streams)
{
    /* Every truncation and every single-bit flip of a compressed stream must
     * fail cleanly or decode within bounds (ASan watches). */
    unsigned char in[4000], out[5000];
    lz_bytes z = {0};
    size_t i, outlen;
    const char *why;
    int bit;

    for (i = 0; i < sizeof in; i++)
        in[i] = (unsigned char)((i / 3) ^ (i % 17 == 0 ? i * 31 : 0));
    CHECK(lz_zlib_compress(in, sizeof in, &z) == 0);
    for (i = 0; i < z.len; i++) {
        why = NULL;
        CHECK(lz_zlib_decompress(z.data, i, out, sizeof out, &outlen, &why) != 0);
        CHECK(why != NULL);
    }
    for (i = 0; i < z.len; i++)
        for (bit = 0; bit < 8; bit++) {
            z.data[i] ^= (unsigned char)(1u << bit);
            why = NULL;
            if (lz_zlib_decompress(z.data, z.len, out, sizeof out, &outlen, &why) != 0)
                CHECK(why != NULL);
            CHECK(outlen <= sizeof out);
            z.data[i] ^= (unsigned char)(1u << bit);
        }
    lz_bytes_free(&z);
}

/* ---- format choice and argument errors ---------------------------------- */

TEST(image_format_of)
{
    CHECK_EQ(lz_image_format_of("a.png"), LZ_FORMAT_PNG);
    CHECK_EQ(lz_image_format_of("dir/A.PNG"), LZ_FORMAT_PNG);
    CHECK_EQ(lz_image_format_of("x.ppm"), LZ_FORMAT_PPM);
    CHECK_EQ(lz_image_format_of("x.Pfm"), LZ_FORMAT_PFM);
    CHECK_EQ(lz_image_format_of("x.exr"), LZ_FORMAT_EXR);
    CHECK_EQ(lz_image_format_of("x.png.bmp"), LZ_FORMAT_UNKNOWN);
    CHECK_EQ(lz_image_format_of("dir.png/x"), LZ_FORMAT_UNKNOWN);
    CHECK_EQ(lz_image_format_of("png"), LZ_FORMAT_UNKNOWN);
}

TEST(image_write_argument_errors)
{
    float px[3] = {0.5f, 0.5f, 0.5f};
    char err[256];

    err[0] = 0;
    if (!lz_image_have_exr()) {
        CHECK_EQ(lz_image_write(px, 1, 1, tmp_path("a.exr"), 16, 0, err, sizeof err),
                 LUZ_ERR_UNSUPPORTED);
        CHECK_CONTAINS(err,
                       "EXR output needs luz built with OpenEXR (Debian package libopenexr-dev)");
        CHECK_CONTAINS(err, "a.exr");
    }
    CHECK_EQ(lz_image_write(px, 1, 1, tmp_path("a.bmp"), 8, 0, err, sizeof err),
             LUZ_ERR_UNSUPPORTED);
    CHECK_CONTAINS(err, ".png");
    CHECK_CONTAINS(err, ".ppm");
    CHECK_CONTAINS(err, ".pfm");
    CHECK_EQ(lz_image_write(px, 1, 1, tmp_path("a.png"), 12, 0, err, sizeof err),
             LUZ_ERR_INVALID_ARG);
    CHECK_EQ(lz_image_write(px, 1, 1, tmp_path("a.ppm"), 32, 0, err, sizeof err),
             LUZ_ERR_INVALID_ARG);
    CHECK_EQ(lz_image_write(px, 1, 1, tmp_path("a.pfm"), 8, 1, err, sizeof err),
             LUZ_ERR_INVALID_ARG);
    CHECK_EQ(lz_image_write(px, 1, 1, tmp_path("a.pfm"), 16, 1, err, sizeof err),
             LUZ_ERR_INVALID_ARG);
    CHECK_EQ(lz_image_write(px, 0, 1, tmp_path("a.png"), 8, 0, err, sizeof err),
             LUZ_ERR_INVALID_ARG);
    CHECK_EQ(lz_image_write(px, 1, -3, tmp_path("a.png"), 8, 0, err, sizeof err),
             LUZ_ERR_INVALID_ARG);
    CHECK_EQ(lz_image_write(NULL, 1, 1, tmp_path("a.png"), 8, 0, err, sizeof err),
             LUZ_ERR_INVALID_ARG);
    /* None of these left a file behind. */
    CHECK_EQ(count_hidden(), 0);
    CHECK(access(tmp_path("a.png"), F_OK) != 0);
    CHECK(access(tmp_path("a.bmp"), F_OK) != 0);
    CHECK(access(tmp_path("a.pfm"), F_OK) != 0);
    /* bits 0 is every format's default: 8 for PNG (0.5 -> 128) */
    CHECK_EQ(lz_image_write(px, 1, 1, tmp_path("d.png"), 0, 1, err, sizeof err), LUZ_OK);
    {
        float *r = NULL;
        int w, h, mv;
        CHECK_EQ(lz_image_read(tmp_path("d.png"), &r, &w, &h, &mv, err, sizeof err), LUZ_OK);
        CHECK_EQ(mv, 255);
        if (r)
            CHECK_NEAR(r[0] * 255.0, 128, 1e-3);
        free(r);
    }
    /* bits 0 and 32 are PFM's float default */
    CHECK_EQ(lz_image_write(px, 1, 1, tmp_path("a.pfm"), 0, 1, err, sizeof err), LUZ_OK);
    CHECK_EQ(lz_image_write(px, 1, 1, tmp_path("b.pfm"), 32, 1, err, sizeof err), LUZ_OK);
    cleanup();
}

/* ---- round trips --------------------------------------------------------- */

static void roundtrip_f(const char *name, int bits, int linear, int want_maxval,
                        double grey_code)
{
    float *img = make_f(), *r = NULL;
    char err[256];
    int w = 0, h = 0, mv = -1;
    const char *path = tmp_path(name);

    CHECK_EQ(lz_image_write(img, FW, FH, path, bits, linear, err, sizeof err), LUZ_OK);
    CHECK_EQ(lz_image_read(path, &r, &w, &h, &mv, err, sizeof err), LUZ_OK);
    if (r) {
        CHECK_EQ(mv, want_maxval);
        check_f(r, w, h, want_maxval ? want_maxval : 1, grey_code);
    }
    free(r);
    free(img);
    cleanup();
}

/* Grey 0.5: linear -> 128 / 32768; sRGB -> 188 / 48192 (see above). */
TEST(image_roundtrip_png8) { roundtrip_f("f8.png", 8, 0, 255, 188); }
TEST(image_roundtrip_png8_linear) { roundtrip_f("f8l.png", 8, 1, 255, 128); }
TEST(image_roundtrip_png16) { roundtrip_f("f16.png", 16, 1, 65535, 32768); }
TEST(image_roundtrip_png16_srgb) { roundtrip_f("f16s.png", 16, 0, 65535, 48192); }
TEST(image_roundtrip_ppm8) { roundtrip_f("f8.ppm", 8, 1, 255, 128); }
TEST(image_roundtrip_ppm16) { roundtrip_f("f16.ppm", 16, 1, 65535, 32768); }
TEST(image_roundtrip_pfm) { roundtrip_f("f.pfm", 0, 1, 0, 0.5); }

TEST(image_roundtrip_png_large)
{
    /* A rendered-looking 200x150 image through 16-bit PNG: exact codes back,
     * and deflate clearly beats stored blocks (raw size 180,150 bytes). */
    int w = 200, h = 150, x, y, rw, rh, mv, bad = 0;
    float *img = malloc(sizeof *img * (size_t)w * h * 3), *r = NULL;
    char err[256];
    size_t len, i;
    unsigned char *file;

    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            float *q = img + 3 * (y * w + x);
            int dx = x - 100, dy = y - 75;
            if (dx * dx + dy * dy < 50 * 50) {
                q[0] = (float)(0.5 + dx / 120.0);
                q[1] = (float)(0.2 + dy / 200.0);
                q[2] = 0.1f;
            } else {
                q[0] = q[1] = q[2] = ((x / 25 + y / 25) & 1) ? 0.9f : 0.05f;
            }
        }
    CHECK_EQ(lz_image_write(img, w, h, tmp_path("big.png"), 16, 1, err, sizeof err), LUZ_OK);
    file = slurp(tmp_path("big.png"), &len);
    CHECK(file != NULL);
    CHECK(len < 180150 / 4);
    free(file);
    CHECK_EQ(lz_image_read(tmp_path("big.png"), &r, &rw, &rh, &mv, err, sizeof err), LUZ_OK);
    if (r) {
        for (i = 0; i < (size_t)w * h * 3; i++)
            bad += (unsigned)floor(r[i] * 65535.0 + 0.5) != lz_encode_channel(img[i], 16, 1);
        CHECK_EQ(bad, 0);
    }
    free(r);
    free(img);
    cleanup();
}

/* ---- file layout ----------------------------------------------------------- */

TEST(image_png_structure)
{
    float *img = make_f();
    char err[256];
    unsigned char *d;
    size_t len;
    uint32_t n;
    const unsigned char *c;

    CHECK_EQ(lz_image_write(img, FW, FH, tmp_path("s.png"), 16, 1, err, sizeof err), LUZ_OK);
    d = slurp(tmp_path("s.png"), &len);
    CHECK(d && len > 45);
    if (!d) {
        cleanup();
        return;
    }
    CHECK(memcmp(d, "\x89PNG\r\n\x1a\n", 8) == 0);
    CHECK_EQ(rd32(d + 8), 13);
    CHECK(memcmp(d + 12, "IHDR", 4) == 0);
    CHECK_EQ(rd32(d + 16), FW);
    CHECK_EQ(rd32(d + 20), FH);
    CHECK_EQ(d[24], 16); /* bit depth */
    CHECK_EQ(d[25], 2);  /* colour type RGB */
    CHECK_EQ(d[26], 0);
    CHECK_EQ(d[27], 0);
    CHECK_EQ(d[28], 0); /* not interlaced */
    CHECK_EQ(rd32(d + 29), lz_crc32(0, d + 12, 17));
    c = find_chunk(d, len, "gAMA", &n);
    CHECK(c != NULL);
    if (c) {
        CHECK_EQ(n, 4);
        CHECK_EQ(rd32(c), 100000);
    }
    CHECK(find_chunk(d, len, "sRGB", &n) == NULL);
    CHECK(find_chunk(d, len, "IDAT", &n) != NULL);
    CHECK(memcmp(d + len - 12, "\0\0\0\0IEND\xae\x42\x60\x82", 12) == 0);
    free(d);

    CHECK_EQ(lz_image_write(img, FW, FH, tmp_path("s8.png"), 8, 0, err, sizeof err), LUZ_OK);
    d = slurp(tmp_path("s8.png"), &len);
    CHECK(d != NULL);
    if (!d) {
        free(img);
        cleanup();
        return;
    }
    CHECK_EQ(d[24], 8);
    CHECK_EQ(d[25], 2);
    c = find_chunk(d, len, "gAMA", &n);
    CHECK(c != NULL);
    if (c)
        CHECK_EQ(rd32(c), 45455);
    c = find_chunk(d, len, "sRGB", &n);
    CHECK(c != NULL);
    if (c) {
        CHECK_EQ(n, 1);
        CHECK_EQ(c[0], 0);
    }
    free(d);
    free(img);
    cleanup();
}

TEST(image_ppm16_big_endian)
{
    /* 2x1: (1, 0.5, 0) and (1/65535, 0, 0.25) linear 16-bit */
    float px[6] = {1.0f, 0.5f, 0.0f, (float)(1.0 / 65535), 0.0f, 0.25f};
    static const unsigned char want[] = "P6\n2 1\n65535\n"
                                        "\xff\xff\x80\x00\x00\x00"
                                        "\x00\x01\x00\x00\x40\x00";
    char err[256];
    unsigned char *d;
    size_t len;

    CHECK_EQ(lz_image_write(px, 2, 1, tmp_path("p.ppm"), 16, 1, err, sizeof err), LUZ_OK);
    d = slurp(tmp_path("p.ppm"), &len);
    CHECK(d != NULL);
    CHECK_EQ(len, sizeof want - 1);
    if (d && len == sizeof want - 1)
        CHECK(memcmp(d, want, len) == 0);
    free(d);
    /* 8-bit: 0.25 * 255 + 0.5 = 64.25 -> 64 */
    CHECK_EQ(lz_image_write(px, 2, 1, tmp_path("p8.ppm"), 8, 1, err, sizeof err), LUZ_OK);
    d = slurp(tmp_path("p8.ppm"), &len);
    CHECK(d != NULL);
    CHECK_EQ(len, 11 + 6);
    if (d && len == 17)
        CHECK(memcmp(d, "P6\n2 1\n255\n\xff\x80\x00\x00\x00\x40", 17) == 0);
    free(d);
    cleanup();
}

TEST(image_pfm_layout)
{
    /* 1x2: top (1, 2, 3), bottom (4, -5, NaN): stored unclamped, bottom row
     * first, little-endian with scale -1.0. 4.0f = 0x40800000. */
    float px[6] = {1.0f, 2.0f, 3.0f, 4.0f, -5.0f, NAN};
    char err[256];
    unsigned char *d;
    size_t len;
    float *r = NULL;
    int w, h, mv;

    CHECK_EQ(lz_image_write(px, 1, 2, tmp_path("l.pfm"), 0, 1, err, sizeof err), LUZ_OK);
    d = slurp(tmp_path("l.pfm"), &len);
    CHECK(d != NULL);
    CHECK_EQ(len, 12 + 24);
    if (d && len == 36) {
        CHECK(memcmp(d, "PF\n1 2\n-1.0\n", 12) == 0);
        CHECK(memcmp(d + 12, "\x00\x00\x80\x40", 4) == 0);       /* 4 */
        CHECK(memcmp(d + 16, "\x00\x00\xa0\xc0", 4) == 0);       /* -5 */
        CHECK(memcmp(d + 24, "\x00\x00\x80\x3f", 4) == 0);       /* 1 */
    }
    free(d);
    CHECK_EQ(lz_image_read(tmp_path("l.pfm"), &r, &w, &h, &mv, err, sizeof err), LUZ_OK);
    if (r) {
        CHECK_EQ(mv, 0);
        CHECK_NEAR(r[0], 1.0, 0);
        CHECK_NEAR(r[2], 3.0, 0);
        CHECK_NEAR(r[3], 4.0, 0);
        CHECK_NEAR(r[4], -5.0, 0);
        CHECK(r[5] != r[5]);
    }
    free(r);
    cleanup();
}

TEST(image_pfm_big_endian_read)
{
    /* Positive scale: big-endian.  1x1 grey "Pf" and 1x1 RGB "PF". */
    static const unsigned char rgb[] = "PF\n1 1\n1.0\n\x3f\x80\x00\x00\x40\x00\x00\x00"
                                       "\x40\x40\x00\x00";
    static const unsigned char grey[] = "Pf 1 1 2.5\n\xbf\x00\x00\x00";
    char err[256];
    float *r = NULL;
    int w, h, mv;

    spit(tmp_path("be.pfm"), rgb, sizeof rgb - 1);
    CHECK_EQ(lz_image_read(tmp_path("be.pfm"), &r, &w, &h, &mv, err, sizeof err), LUZ_OK);
    if (r) {
        CHECK_NEAR(r[0], 1.0, 0);
        CHECK_NEAR(r[1], 2.0, 0);
        CHECK_NEAR(r[2], 3.0, 0);
    }
    free(r);
    r = NULL;
    spit(tmp_path("g.pfm"), grey, sizeof grey - 1);
    CHECK_EQ(lz_image_read(tmp_path("g.pfm"), &r, &w, &h, &mv, err, sizeof err), LUZ_OK);
    if (r) {
        CHECK_NEAR(r[0], -0.5, 0);
        CHECK_NEAR(r[2], -0.5, 0);
    }
    free(r);
    cleanup();
}

TEST(image_ppm_comments_read)
{
    /* POV-Ray writes '#' comment lines after the magic number. */
    static const unsigned char d[] = "P6\n# Software: POV-Ray 3.7\n# Render Date: x\n2 1\n"
                                     "# more\n65535\n\x01\x01\x00\x00\xff\xff"
                                     "\x80\x00\x00\x01\x00\x02";
    char err[256];
    float *r = NULL;
    int w, h, mv;

    spit(tmp_path("c.ppm"), d, sizeof d - 1);
    CHECK_EQ(lz_image_read(tmp_path("c.ppm"), &r, &w, &h, &mv, err, sizeof err), LUZ_OK);
    CHECK_EQ(w, 2);
    CHECK_EQ(h, 1);
    CHECK_EQ(mv, 65535);
    if (r) {
        CHECK_NEAR(r[0] * 65535.0, 257, 1e-3);
        CHECK_NEAR(r[1], 0, 0);
        CHECK_NEAR(r[2], 1, 0);
        CHECK_NEAR(r[3] * 65535.0, 32768, 1e-3);
        CHECK_NEAR(r[5] * 65535.0, 2, 1e-3);
    }
    free(r);
    cleanup();
}

/* ---- PNG reading: filters and colour types ------------------------------- */

TEST(image_png_read_filters)
{
    /* 3x3 grey: rows Sub, Up, Average, filtered by hand from
     *   10 20 30 / 15 40 50 / 200 100 5
     * Average row: 200-(0+15)/2=193, 100-(200+40)/2=-20=236, 5-(100+50)/2=-70=186 */
    static const unsigned char f1[] = {1, 10, 10, 10, 2, 5, 20, 20, 3, 193, 236, 186};
    static const unsigned char v1[] = {10, 20, 30, 15, 40, 50, 200, 100, 5};
    /* 3x2 grey: None then Paeth of 10 5 200 under 7 8 9:
     * x0 pred b=7 -> 3; x1 a=10,b=8,c=7: p=11 nearest a -> -5=251;
     * x2 a=5,b=9,c=8: p=6 nearest a -> 195 */
    static const unsigned char f2[] = {0, 7, 8, 9, 4, 3, 251, 195};
    static const unsigned char v2[] = {7, 8, 9, 10, 5, 200};
    lz_bytes b = {0};
    float *r = NULL;
    int w, h, mv, i;
    char err[256];

    make_png(&b, 3, 3, 8, 0, 0, f1, sizeof f1);
    CHECK_EQ(lz_png_decode(b.data, b.len, &r, &w, &h, &mv, err, sizeof err), LUZ_OK);
    if (r) {
        CHECK_EQ(w, 3);
        CHECK_EQ(h, 3);
        for (i = 0; i < 9; i++) {
            CHECK_NEAR(r[3 * i] * 255.0, v1[i], 1e-3);
            CHECK_NEAR(r[3 * i + 2] * 255.0, v1[i], 1e-3);
        }
    }
    free(r);
    r = NULL;
    lz_bytes_free(&b);
    make_png(&b, 3, 2, 8, 0, 0, f2, sizeof f2);
    CHECK_EQ(lz_png_decode(b.data, b.len, &r, &w, &h, &mv, err, sizeof err), LUZ_OK);
    if (r)
        for (i = 0; i < 6; i++)
            CHECK_NEAR(r[3 * i + 1] * 255.0, v2[i], 1e-3);
    free(r);
    lz_bytes_free(&b);
}

TEST(image_png_read_rgba16_and_grey_alpha)
{
    /* 1x1 RGBA 16: R 0x1234, G 0xffff, B 0, A 0x8000 (alpha dropped) */
    static const unsigned char f[] = {0, 0x12, 0x34, 0xff, 0xff, 0, 0, 0x80, 0};
    /* 2x1 grey+alpha 8 with Sub: values 100, 50 (alpha 255, 255) */
    static const unsigned char ga[] = {1, 100, 255, 206, 0};
    lz_bytes b = {0};
    float *r = NULL;
    int w, h, mv;
    char err[256];

    make_png(&b, 1, 1, 16, 6, 0, f, sizeof f);
    CHECK_EQ(lz_png_decode(b.data, b.len, &r, &w, &h, &mv, err, sizeof err), LUZ_OK);
    CHECK_EQ(mv, 65535);
    if (r) {
        CHECK_NEAR(r[0] * 65535.0, 0x1234, 1e-3);
        CHECK_NEAR(r[1], 1.0, 0);
        CHECK_NEAR(r[2], 0.0, 0);
    }
    free(r);
    r = NULL;
    lz_bytes_free(&b);
    make_png(&b, 2, 1, 8, 4, 0, ga, sizeof ga);
    CHECK_EQ(lz_png_decode(b.data, b.len, &r, &w, &h, &mv, err, sizeof err), LUZ_OK);
    if (r) {
        CHECK_NEAR(r[0] * 255.0, 100, 1e-3);
        CHECK_NEAR(r[3] * 255.0, 50, 1e-3);
        CHECK_NEAR(r[5] * 255.0, 50, 1e-3);
    }
    free(r);
    lz_bytes_free(&b);
}

TEST(image_png_read_rejects)
{
    static const unsigned char f[] = {0, 1, 2, 3};
    lz_bytes b = {0};
    float *r = NULL;
    int w, h, mv;
    char err[256];

    make_png(&b, 1, 1, 8, 2, 1, f, sizeof f);
    CHECK_EQ(lz_png_decode(b.data, b.len, &r, &w, &h, &mv, err, sizeof err),
             LUZ_ERR_UNSUPPORTED);
    CHECK_CONTAINS(err, "interlaced");
    lz_bytes_free(&b);
    make_png(&b, 1, 1, 8, 3, 0, f, 2); /* palette */
    CHECK_EQ(lz_png_decode(b.data, b.len, &r, &w, &h, &mv, err, sizeof err),
             LUZ_ERR_UNSUPPORTED);
    CHECK_CONTAINS(err, "colour type 3");
    lz_bytes_free(&b);
    make_png(&b, 1, 1, 4, 0, 0, f, 2); /* 4-bit grey */
    CHECK_EQ(lz_png_decode(b.data, b.len, &r, &w, &h, &mv, err, sizeof err),
             LUZ_ERR_UNSUPPORTED);
    CHECK_CONTAINS(err, "bit depth 4");
    lz_bytes_free(&b);
    make_png(&b, 1, 1, 8, 2, 0, f, 3); /* one byte short */
    CHECK_EQ(lz_png_decode(b.data, b.len, &r, &w, &h, &mv, err, sizeof err), LUZ_ERR_IO);
    CHECK_CONTAINS(err, "short");
    lz_bytes_free(&b);
    CHECK(r == NULL);
}

/* ---- robustness on damaged files ------------------------------------------ */

static void damage_file(const char *name, int bits)
{
    float *img = make_f(), *r;
    char err[256];
    unsigned char *d;
    size_t len, i;
    int w, h, mv, bit;
    const char *path = tmp_path(name), *bad = tmp_path("damaged");

    CHECK_EQ(lz_image_write(img, FW, FH, path, bits, 1, err, sizeof err), LUZ_OK);
    d = slurp(path, &len);
    CHECK(d != NULL);
    if (!d) {
        free(img);
        cleanup();
        return;
    }
    /* Every truncation fails with a message. */
    for (i = 0; i < len; i++) {
        spit(bad, d, i);
        r = NULL;
        err[0] = 0;
        CHECK(lz_image_read(bad, &r, &w, &h, &mv, err, sizeof err) != LUZ_OK);
        CHECK(r == NULL);
        CHECK(err[0] != 0);
    }
    /* Every bit flip either fails with a message or reads an image of a
     * sane size; nothing crashes or reads out of bounds. */
    for (i = 0; i < len; i++)
        for (bit = 0; bit < 8; bit += 3) {
            luz_status st;
            d[i] ^= (unsigned char)(1u << bit);
            spit(bad, d, len);
            r = NULL;
            err[0] = 0;
            st = lz_image_read(bad, &r, &w, &h, &mv, err, sizeof err);
            if (st != LUZ_OK)
                CHECK(err[0] != 0);
            else
                CHECK(r != NULL && w > 0 && h > 0);
            free(r);
            d[i] ^= (unsigned char)(1u << bit);
        }
    free(d);
    free(img);
    cleanup();
}

TEST(image_read_damaged_png) { damage_file("d.png", 16); }
TEST(image_read_damaged_ppm) { damage_file("d.ppm", 16); }
TEST(image_read_damaged_pfm) { damage_file("d.pfm", 0); }

TEST(image_read_missing_and_unknown)
{
    char err[256];
    float *r = NULL;
    int w, h, mv;
    CHECK_EQ(lz_image_read(tmp_path("nope.png"), &r, &w, &h, &mv, err, sizeof err), LUZ_ERR_IO);
    CHECK_CONTAINS(err, "nope.png");
    CHECK_CONTAINS(err, "No such file");
    spit(tmp_path("x.gif"), "GIF89a....", 10);
    CHECK_EQ(lz_image_read(tmp_path("x.gif"), &r, &w, &h, &mv, err, sizeof err),
             LUZ_ERR_UNSUPPORTED);
    CHECK_CONTAINS(err, "unrecognised");
    CHECK(r == NULL);
    cleanup();
}

/* ---- atomic writing ---------------------------------------------------------- */

TEST(image_atomic_write)
{
    float *img = make_f(), *r = NULL;
    char err[256];
    unsigned char *d;
    size_t len;
    int w, h, mv;
    const char *dir;

    /* A failed write (bad bit depth) leaves an existing file untouched. */
    spit(tmp_path("keep.png"), "old", 3);
    CHECK_EQ(lz_image_write(img, FW, FH, tmp_path("keep.png"), 7, 0, err, sizeof err),
             LUZ_ERR_INVALID_ARG);
    d = slurp(tmp_path("keep.png"), &len);
    CHECK(d && len == 3 && memcmp(d, "old", 3) == 0);
    free(d);

    /* The rename fails (the target is a non-empty directory): the directory
     * survives and the temporary file is gone. */
    dir = tmp_path("isdir.png");
    CHECK(mkdir(dir, 0755) == 0);
    spit(tmp_path("isdir.png/inside"), "x", 1);
    CHECK_EQ(lz_image_write(img, FW, FH, dir, 8, 0, err, sizeof err), LUZ_ERR_IO);
    CHECK_CONTAINS(err, "isdir.png");
    CHECK(access(tmp_path("isdir.png/inside"), F_OK) == 0);
    CHECK_EQ(count_hidden(), 0);

    /* A missing directory: a clear message naming the path. */
    CHECK_EQ(lz_image_write(img, FW, FH, tmp_path("no/such/dir.png"), 8, 0, err, sizeof err),
             LUZ_ERR_IO);
    CHECK_CONTAINS(err, "no/such/dir.png");
    CHECK_CONTAINS(err, "No such file or directory");

    /* A read-only directory (meaningless for root, who may write anyway). */
    if (geteuid() != 0) {
        CHECK(mkdir(tmp_path("ro"), 0755) == 0);
        spit(tmp_path("ro/old.ppm"), "old", 3);
        chmod(tmp_path("ro"), 0555);
        CHECK_EQ(lz_image_write(img, FW, FH, tmp_path("ro/old.ppm"), 8, 0, err, sizeof err),
                 LUZ_ERR_IO);
        CHECK_CONTAINS(err, "Permission denied");
        d = slurp(tmp_path("ro/old.ppm"), &len);
        CHECK(d && len == 3);
        free(d);
        chmod(tmp_path("ro"), 0755);
    }

    /* A successful write replaces the old file completely. */
    CHECK_EQ(lz_image_write(img, FW, FH, tmp_path("keep.png"), 8, 1, err, sizeof err), LUZ_OK);
    CHECK_EQ(lz_image_read(tmp_path("keep.png"), &r, &w, &h, &mv, err, sizeof err), LUZ_OK);
    if (r)
        check_f(r, w, h, 255, 128);
    free(r);
    CHECK_EQ(count_hidden(), 0);
    free(img);
    cleanup();
}

/* ---- imgdiff metrics ------------------------------------------------------- */

TEST(image_diff_metrics)
{
    /* 2x2; pixel errors (max over channels) 0, 1, 3, 300.  Channel errors
     * 0 0 0 | 1 0 0 | 3 2 0 | 300 0 10: sum 316, squares 90114 over 12
     * samples: mean 26.3333, MSE 7509.5, RMSE 86.6574,
     * PSNR 10 log10(65535^2 / 7509.5) = 57.5734 dB. */
    static const uint16_t a[12] = {0};
    static const uint16_t b[12] = {0, 0, 0, 1, 0, 0, 3, 0, 2, 300, 0, 10};
    lz_diff_stats s;

    lz_image_diff(a, b, 2, 2, 257, &s);
    CHECK_EQ(s.max, 300);
    CHECK_NEAR(s.mean, 316.0 / 12.0, 1e-9);
    CHECK_NEAR(s.rmse, 86.6574, 1e-4);
    CHECK_NEAR(s.psnr, 57.5734, 1e-4);
    CHECK_EQ(s.n_over1, 2);
    CHECK_EQ(s.n_over2, 2);
    CHECK_EQ(s.n_over8, 1);
    CHECK_NEAR(s.over1, 0.5, 0);
    CHECK_NEAR(s.over8, 0.25, 0);
    CHECK_EQ(s.n_over_max, 1);
    /* Symmetric, and identical images give zero error and infinite PSNR. */
    lz_image_diff(b, a, 2, 2, 300, &s);
    CHECK_EQ(s.max, 300);
    CHECK_EQ(s.n_over_max, 0);
    lz_image_diff(b, b, 2, 2, 0, &s);
    CHECK_EQ(s.max, 0);
    CHECK(isinf(s.psnr));
    CHECK_EQ(s.n_over1, 0);
}

TEST(image_to_u16)
{
    float v8[3] = {1.0f, (float)(1.0 / 255.0), (float)(128.0 / 255.0)};
    float vf[5] = {1.5f, -0.1f, NAN, 0.5f, (float)(2.0 / 65535.0)};
    uint16_t o[5];

    lz_image_to_u16(v8, 3, 255, o);
    CHECK_EQ(o[0], 65535);
    CHECK_EQ(o[1], 257);
    CHECK_EQ(o[2], 128 * 257);
    lz_image_to_u16(vf, 5, 0, o);
    CHECK_EQ(o[0], 65535);
    CHECK_EQ(o[1], 0);
    CHECK_EQ(o[2], 0);
    CHECK_EQ(o[3], 32768);
    CHECK_EQ(o[4], 2);
}

TEST(image_diff_heat_colours)
{
    uint16_t c0[3], c1[3], c2[3], c257[3], cmax[3];
    lz_diff_heat_colour(0, c0);
    lz_diff_heat_colour(1, c1);
    lz_diff_heat_colour(2, c2);
    lz_diff_heat_colour(257, c257);
    lz_diff_heat_colour(65535, cmax);
    CHECK(c0[0] == 0 && c0[1] == 0 && c0[2] == 0);
    /* 1 unit is clearly visible, and distinct from 2 and from 257 */
    CHECK(c1[0] + c1[1] + c1[2] > 200);
    CHECK(c1[0] != c2[0] || c1[1] != c2[1] || c1[2] != c2[2]);
    CHECK(abs((int)c1[0] - (int)c257[0]) + abs((int)c1[2] - (int)c257[2]) > 200);
    CHECK(cmax[0] == 255 && cmax[1] == 255 && cmax[2] == 255);
}

/* ---- OpenEXR (issue 6) ---------------------------------------------------- */

TEST(image_exr_write_read)
{
    /* HDR values (above 1, negative, tiny) survive unclamped; half floats
     * keep 11 significant bits (relative error <= 2^-11), 32-bit floats are
     * exact.  An extra layer reads back under its "<layer>.<chan>" name. */
    int w = 7, h = 37, x, y, rw, rh, mv, c, comp;
    size_t n = (size_t)w * h * 3, i, len;
    float *img = malloc(sizeof *img * n), *depth = malloc(sizeof *depth * (size_t)w * h);
    float *r = NULL;
    char err[256];
    unsigned char *d;
    static const char *const an[1] = {"software"}, *const av[1] = {"luz test"};
    static const char *const dn[1] = {"depth.Y"};
    lz_exr_options o;
    lz_exr_layer L;

    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            float *q = img + 3 * (y * w + x);
            q[0] = (float)(x * 3.25);      /* up to 19.5 */
            q[1] = (float)(-0.125 * y);    /* negative */
            q[2] = (float)((x + 1) * 1e-3); /* small */
            depth[y * w + x] = (float)(100 + y * w + x);
        }
    if (!lz_image_have_exr()) {
        CHECK_EQ(lz_image_write(img, w, h, tmp_path("x.exr"), 0, 1, err, sizeof err),
                 LUZ_ERR_UNSUPPORTED);
        CHECK_CONTAINS(err, "libopenexr-dev");
        free(img);
        free(depth);
        cleanup();
        return;
    }
    /* The plain path: half floats, zip. bits 8 is refused. */
    CHECK_EQ(lz_image_write(img, w, h, tmp_path("x.exr"), 8, 1, err, sizeof err),
             LUZ_ERR_INVALID_ARG);
    CHECK_EQ(lz_image_write(img, w, h, tmp_path("x.exr"), 0, 1, err, sizeof err), LUZ_OK);
    CHECK_EQ(lz_image_read(tmp_path("x.exr"), &r, &rw, &rh, &mv, err, sizeof err), LUZ_OK);
    CHECK_EQ(rw, w);
    CHECK_EQ(rh, h);
    CHECK_EQ(mv, 0);
    if (r)
        for (i = 0; i < n; i++)
            CHECK_NEAR(r[i], img[i], fabs(img[i]) / 2048.0 + 1e-7);
    free(r);
    r = NULL;

    for (comp = 0; comp < 3; comp++) {
        lz_exr_options_init(&o);
        o.full_float = 1;
        o.compression = (lz_exr_compression)comp;
        L.name = "depth";
        L.channels = 1;
        L.channel_names = NULL;
        L.data = depth;
        o.layers = &L;
        o.nlayers = 1;
        o.attr_names = an;
        o.attr_values = av;
        o.nattrs = 1;
        CHECK_EQ(lz_image_write_exr(img, w, h, tmp_path("f.exr"), &o, err, sizeof err), LUZ_OK);
        CHECK_EQ(lz_image_read(tmp_path("f.exr"), &r, &rw, &rh, &mv, err, sizeof err), LUZ_OK);
        if (r)
            for (i = 0; i < n; i++)
                CHECK_NEAR(r[i], img[i], 0);
        free(r);
        r = NULL;
        d = slurp(tmp_path("f.exr"), &len);
        CHECK(d != NULL);
        if (d) {
            CHECK_EQ(lz_exr_decode(d, len, dn, 1, &r, &rw, &rh, err, sizeof err), LUZ_OK);
            if (r)
                for (c = 0; c < w * h; c++)
                    CHECK_NEAR(r[c], 100 + c, 0);
            free(r);
            r = NULL;
            /* Every truncation fails cleanly. */
            for (i = 0; i < len; i += 7) {
                CHECK(lz_exr_decode(d, i, dn, 1, &r, &rw, &rh, err, sizeof err) != LUZ_OK);
                CHECK(r == NULL);
            }
            CHECK(lz_exr_decode(d, len, an, 1, &r, &rw, &rh, err, sizeof err) != LUZ_OK);
            CHECK_CONTAINS(err, "no channel 'software'");
            free(d);
        }
    }
    CHECK_EQ(count_hidden(), 0);
    free(img);
    free(depth);
    cleanup();
}

TEST(image_diff_hdr_metrics)
{
    /* Pixel 0: 0.5 vs 0.5 + 3/65535 (absolute below 1): error 3.
     * Pixel 1: 10 vs 10.01 -> 0.01 / 10.01 * 65535 = 65.47 -> 65 (relative).
     * Pixel 2: -4 vs -2 -> 2 / 4 * 65535 = 32767.5 -> 32768; NaN vs NaN -> 0;
     *          inf vs inf -> 0.
     * Pixel 3: NaN vs 1 -> 65535. */
    float a[12] = {0.5f, 0, 0, 10.0f, 0, 0, -4.0f, NAN, INFINITY, NAN, 0, 0};
    float b[12] = {0, 0, 0, 10.01f, 0, 0, -2.0f, NAN, INFINITY, 1.0f, 0, 0};
    uint16_t heat[12];
    lz_diff_stats s;

    b[0] = (float)(0.5 + 3.0 / 65535.0);
    lz_image_diff_hdr(a, b, 4, 1, 257, &s, heat);
    CHECK_EQ(s.max, 65535);
    CHECK_EQ(s.n_over2, 4);
    CHECK_EQ(s.n_over8, 3);
    CHECK_EQ(s.n_over_max, 2);
    CHECK_NEAR(s.mean, (3.0 + 65 + 32768 + 65535) / 12.0, 1.0 / 12.0);
    CHECK(heat[0] != 0 || heat[1] != 0 || heat[2] != 0);
    lz_image_diff_hdr(a, a, 4, 1, 0, &s, NULL);
    CHECK_EQ(s.max, 0);
}

/* Regression: POV-Ray scales in float, so linear 0.7 (stored as float) is 45875, not 45874. */
TEST(image_encode_float_scaling_like_povray)
{
    CHECK_EQ(lz_encode_channel((float)0.7, 16, 1), 45875);
    CHECK_EQ(lz_encode_channel((float)0.55, 16, 1), 36044);
    CHECK_EQ(lz_encode_channel((float)0.95, 16, 1), 62258);
}
