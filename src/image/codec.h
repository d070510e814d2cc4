/* SPDX-License-Identifier: MIT */
/*
 * codec.h - the image module's internal building blocks: a growable byte
 * buffer, CRC-32 (PNG chunks) and Adler-32 (zlib trailer), a deflate encoder
 * (LZ77 + fixed Huffman) and an inflate decoder (stored, fixed and dynamic
 * blocks), and the per-format encoders/decoders behind lz_image_write and
 * lz_image_read.  Internal to src/image and its unit tests; nothing here is
 * part of luz.h.
 */
#ifndef LZ_IMAGE_CODEC_H
#define LZ_IMAGE_CODEC_H

#include <stddef.h>
#include <stdint.h>

#include "luz.h"

/* A growable byte buffer; on allocation failure `failed` is set and later
 * appends do nothing, so callers check once at the end. */
typedef struct lz_bytes {
    unsigned char *data;
    size_t len, cap;
    int failed;
} lz_bytes;

void lz_bytes_free(lz_bytes *b);
int lz_bytes_reserve(lz_bytes *b, size_t extra);
void lz_bytes_put(lz_bytes *b, const void *p, size_t n);
void lz_bytes_put_u8(lz_bytes *b, unsigned v);
void lz_bytes_put_be32(lz_bytes *b, uint32_t v);

/* CRC-32 (ISO 3309 / PNG, reflected polynomial 0xEDB88320).  Start with
 * crc = 0; feed the previous result to continue a running CRC. */
uint32_t lz_crc32(uint32_t crc, const void *data, size_t len);
/* Adler-32 (RFC 1950).  Start with adler = 1. */
uint32_t lz_adler32(uint32_t adler, const void *data, size_t len);

/* Appends a complete zlib stream (RFC 1950 header, deflate data, Adler-32)
 * of in[0..len) to out.  Returns 0, or -1 if out ran out of memory. */
int lz_zlib_compress(const unsigned char *in, size_t len, lz_bytes *out);

/* Decodes a zlib stream into out[0..outcap).  *outlen receives the number of
 * bytes produced.  Returns 0 on success, else -1 with a static message in
 * *why (truncated stream, bad code, distance too far, output overflow, bad
 * checksum ...).  Never reads past in[len) or writes past out[outcap). */
int lz_zlib_decompress(const unsigned char *in, size_t len, unsigned char *out, size_t outcap,
                       size_t *outlen, const char **why);

/* Raw deflate decode (no zlib header); *used receives the input bytes
 * consumed (rounded up to a whole byte). */
int lz_inflate(const unsigned char *in, size_t len, unsigned char *out, size_t outcap,
               size_t *outlen, size_t *used, const char **why);

/*
 * Encoders: codes[] holds w*h*3 channel codes, already quantised to bits
 * (0..255 or 0..65535), row-major from the top.  They append the whole
 * file to out and return 0, or -1 on allocation failure.
 */
int lz_png_encode(const uint16_t *codes, int w, int h, int bits, int linear, lz_bytes *out);
int lz_ppm_encode(const uint16_t *codes, int w, int h, int bits, lz_bytes *out);
/* PFM: linear floats, little-endian (negative scale), rows bottom-up. */
int lz_pfm_encode(const float *rgb, int w, int h, lz_bytes *out);

/*
 * Decoders: data[0..len) is the whole file.  On success *rgb (malloc'd,
 * w*h*3 floats, top row first) holds code/maxval (or the stored floats for
 * PFM).  On failure they return LUZ_ERR_IO (corrupt/truncated: message in
 * err without the path; the caller prefixes it), LUZ_ERR_UNSUPPORTED or
 * LUZ_ERR_NOMEM.
 */
luz_status lz_png_decode(const unsigned char *data, size_t len, float **rgb, int *w, int *h,
                         int *maxval, char *err, size_t errsize);
luz_status lz_ppm_decode(const unsigned char *data, size_t len, float **rgb, int *w, int *h,
                         int *maxval, char *err, size_t errsize);
luz_status lz_pfm_decode(const unsigned char *data, size_t len, float **rgb, int *w, int *h,
                         char *err, size_t errsize);

/* Writes buf to a temporary file beside path, then renames it over path;
 * on failure nothing is left behind (see write.c). */
luz_status lz_write_file_atomic(const char *path, const unsigned char *buf, size_t len,
                                char *err, size_t errsize);

/* The largest width or height luz reads or writes (keeps w*h*3*8 in size_t
 * on 32-bit machines too, and a hostile header from allocating terabytes). */
#define LZ_IMAGE_MAX_DIM 65535
#define LZ_IMAGE_MAX_PIXELS ((size_t)1 << 26)

/* RFC 1951's length and distance tables and the code-length order (deflate.c). */
extern const unsigned short lz_deflate_len_base[29];
extern const unsigned char lz_deflate_len_extra[29];
extern const unsigned short lz_deflate_dist_base[30];
extern const unsigned char lz_deflate_dist_extra[30];
extern const unsigned char lz_deflate_clen_order[19];

#endif
