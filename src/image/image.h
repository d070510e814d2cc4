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
 * (PNG/PPM; must be 0 or 32 for PFM; 0, 16 (half) or 32 (float) for EXR);
 * 0 always means the format's default (8 for PNG/PPM, so an API default of
 * 0 suits every format).  linear: 1 for linear values, 0 for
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
 * The format comes from the file's first bytes, not its name.  Built with
 * OpenEXR it also reads EXR (channels R, G, B, or Y; floats as stored,
 * *maxval 0).  A PPM's maxval may be any 1..65535 and is returned as is.
 * maxval may be NULL.
 */
luz_status lz_image_read(const char *path, float **rgb, int *w, int *h, int *maxval, char *err,
                         size_t errsize);

/* ---- OpenEXR (issue 6), through OpenEXRCore in src/image/exr.c --------- */

typedef enum lz_exr_compression {
    LZ_EXR_ZIP = 0, /* the default: lossless, 16 scanlines a chunk */
    LZ_EXR_PIZ,
    LZ_EXR_NONE
} lz_exr_compression;

/* An extra layer: channels named "<name>.<channel name>". */
typedef struct lz_exr_layer {
    const char *name;                  /* e.g. "depth", "normal" */
    int channels;                      /* 1..4 */
    const char *const *channel_names;  /* NULL: "Y" for 1, else R G B A */
    const float *data;                 /* w*h*channels, row-major from the top */
} lz_exr_layer;

typedef struct lz_exr_options {
    int full_float;                 /* 0: half floats (default), 1: 32-bit floats */
    lz_exr_compression compression;
    const lz_exr_layer *layers;     /* extra layers, or NULL */
    int nlayers;
    const char *const *attr_names;  /* string header attributes, or NULL */
    const char *const *attr_values;
    int nattrs;
    const float *world_to_camera;   /* 16 floats, row-major, or NULL */
} lz_exr_options;

void lz_exr_options_init(lz_exr_options *opt);

/* 1 if this build writes and reads EXR (LUZ_HAVE_OPENEXR), else 0. */
int lz_image_have_exr(void);

/*
 * Writes rgb (linear, unclamped) and any extra layers to an OpenEXR file,
 * atomically like lz_image_write.  lz_image_write sends .exr here with the
 * defaults (bits 0 or 16: half, 32: float, 8: invalid).  Without OpenEXR
 * returns LUZ_ERR_UNSUPPORTED naming the Debian package.
 */
luz_status lz_image_write_exr(const float *rgb, int w, int h, const char *path,
                              const lz_exr_options *opt, char *err, size_t errsize);

/*
 * Reads the named channels (e.g. {"R","G","B"} or {"depth.Z"}) of the first
 * part of an EXR file held in memory, as w*h*n floats from the top row.
 * A channel the file lacks is an error.  lz_image_read uses it for EXR.
 */
luz_status lz_exr_decode(const unsigned char *data, size_t len, const char *const *names,
                         int n, float **out, int *w, int *h, char *err, size_t errsize);

#endif
