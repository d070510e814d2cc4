/* SPDX-License-Identifier: MIT */
/*
 * image.h - encoders and decoders for luz's image files.
 *
 * Pixels are linear float RGB, row-major from the top, 3 floats a pixel.
 * Encoding follows povray-semantics.md section 10:
 *   q = floor(clip(encode(v), 0, 1) * (2^bits - 1) + 0.5),
 * encode = identity when linear, else the sRGB curve.
 * Files are written to a temporary name beside the target and renamed on
 * success; on failure nothing is left behind and an existing file is kept.
 */
#ifndef LZ_IMAGE_IMAGE_H
#define LZ_IMAGE_IMAGE_H

#include <stddef.h>
#include <stdint.h>

#include "luz.h"

typedef enum lz_image_format {
    LZ_FORMAT_UNKNOWN,
    LZ_FORMAT_PNG,
    LZ_FORMAT_PPM,
    LZ_FORMAT_PFM,
    LZ_FORMAT_EXR,
    LZ_FORMAT_COUNT
} lz_image_format;

/* Format from the file name's extension (case-insensitive). */
lz_image_format lz_image_format_of(const char *path);

/*
 * Writes rgb (w x h) to path in the format of its extension.  bits: 8 or 16
 * (PNG/PPM; must be 0 or 32 for PFM).  linear: 1 for linear values, 0 for
 * sRGB (PNG/PPM only; PFM is always linear).  On failure writes a message to
 * err (if not NULL) and returns LUZ_ERR_IO, LUZ_ERR_INVALID_ARG,
 * LUZ_ERR_UNSUPPORTED or LUZ_ERR_NOMEM.
 */
luz_status lz_image_write(const float *rgb, int w, int h, const char *path, int bits,
                          int linear, char *err, size_t errsize);

/*
 * Like lz_image_write, but from channel codes already quantised to bits
 * (w*h*3 values, 0..255 or 0..65535, top row first); PNG and PPM only.
 * linear selects the PNG's gAMA/sRGB chunks.  Used by tools/imgdiff for
 * heat maps and conversions.
 */
luz_status lz_image_write_codes(const uint16_t *codes, int w, int h, const char *path,
                                int bits, int linear, char *err, size_t errsize);

/* One channel value encoded for a file: section 10's formula. */
unsigned lz_encode_channel(double v, int bits, int linear);

/*
 * Reads a binary PPM (P6, 8 or 16 bit, '#' comments allowed in the header),
 * a PFM, or a PNG written by luz or POV-Ray (8/16-bit RGB/RGBA/grey), into
 * linear-as-stored float values in [0,1] (no gamma decoding: values are
 * code/maxval).  *rgb is malloc'd.  *maxval receives 255, 65535 or 0 (PFM).
 */
luz_status lz_image_read(const char *path, float **rgb, int *w, int *h, int *maxval, char *err,
                         size_t errsize);

#endif
