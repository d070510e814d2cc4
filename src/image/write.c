/* SPDX-License-Identifier: MIT */
/* write.c - PLACEHOLDER until the image module lands. */
#include "image/image.h"

#include <stdio.h>

luz_status lz_image_write(const float *rgb, int w, int h, const char *path, int bits,
                          int linear, char *err, size_t errsize)
{
    (void)rgb; (void)w; (void)h; (void)bits; (void)linear;
    if (err)
        snprintf(err, errsize, "%s: image writing is not written yet", path);
    return LUZ_ERR_UNSUPPORTED;
}

luz_status lz_image_read(const char *path, float **rgb, int *w, int *h, int *maxval, char *err,
                         size_t errsize)
{
    (void)rgb; (void)w; (void)h; (void)maxval;
    if (err)
        snprintf(err, errsize, "%s: image reading is not written yet", path);
    return LUZ_ERR_UNSUPPORTED;
}
