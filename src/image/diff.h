/* SPDX-License-Identifier: MIT */
/*
 * diff.h - image comparison for tools/imgdiff and the POV-Ray cross-check
 * (issue 3): per-channel errors in units of 1/65535, summary metrics,
 * and a heat-map colour ramp.
 */
#ifndef LZ_IMAGE_DIFF_H
#define LZ_IMAGE_DIFF_H

#include <stddef.h>
#include <stdint.h>

typedef struct lz_diff_stats {
    int w, h;
    unsigned max;          /* largest channel error */
    double mean;           /* mean absolute error over all channel samples */
    double rmse;           /* root mean square error over all channel samples */
    double psnr;           /* 10 log10(65535^2 / MSE) in dB; INFINITY when equal */
    size_t n_over1, n_over2, n_over8; /* pixels whose error (max over channels) > k */
    size_t n_over_max;     /* pixels whose error > the max_abs given */
    double over1, over2, over8; /* the same counts as fractions of all pixels */
} lz_diff_stats;

/*
 * Converts n channel values as lz_image_read returns them (code/maxval, or
 * floats for maxval 0) to 16-bit units: 8-bit codes x257, other maxvals
 * rescaled and rounded, floats clipped to [0,1] and rounded (NaN -> 0).
 */
void lz_image_to_u16(const float *v, size_t n, int maxval, uint16_t *out);

/* Compares two w x h RGB images of 16-bit units. */
void lz_image_diff(const uint16_t *a, const uint16_t *b, int w, int h, unsigned max_abs,
                   lz_diff_stats *s);

/*
 * Compares two w x h RGB float images unclamped (for HDR output, issue 6):
 * each channel's error is |a-b| / max(1, |a|, |b|) in 1/65535 units
 * (absolute up to 1, relative above), NaN or infinity against a finite
 * value counting 65535.  heat (w*h*3 8-bit codes, as lz_image_diff_heat)
 * may be NULL.
 */
void lz_image_diff_hdr(const float *a, const float *b, int w, int h, unsigned max_abs,
                      lz_diff_stats *s, uint16_t *heat);

/*
 * Heat-map colour (8-bit sRGB codes) for an error in 1/65535 units: black
 * for 0, then a ramp blue -> purple -> red -> orange -> yellow -> white by
 * log(err)/log(65535), so an error of 1 is clearly visible (blue) and one of
 * 257 (1/255) is orange.
 */
void lz_diff_heat_colour(unsigned err, uint16_t rgb[3]);

/* Heat map of a against b: w*h*3 8-bit codes into heat. */
void lz_image_diff_heat(const uint16_t *a, const uint16_t *b, int w, int h, uint16_t *heat);

#endif
