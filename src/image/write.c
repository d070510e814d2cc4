/* SPDX-License-Identifier: MIT */
/*
 * write.c - lz_image_write and lz_image_read: format choice by extension
 * (writing) or by magic bytes (reading), section 10's channel encoding, and
 * the atomic file writing every format shares.
 *
 * A file is encoded completely in memory, written to a temporary file
 * ".name.XXXXXX" created with O_EXCL in the target's directory (so the
 * rename cannot cross file systems), fsync'd, and renamed over the target.
 * Any failure unlinks the temporary file and leaves an existing target as
 * it was.
 */
#include "image/image.h"
#include "image/codec.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static void set_err(char *err, size_t errsize, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static void set_err(char *err, size_t errsize, const char *fmt, ...)
{
    va_list ap;
    if (!err || !errsize)
        return;
    va_start(ap, fmt);
    vsnprintf(err, errsize, fmt, ap);
    va_end(ap);
}

static int lower(int c)
{
    return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c;
}

static int ext_is(const char *ext, const char *want)
{
    while (*ext && *want && lower((unsigned char)*ext) == *want) {
        ext++;
        want++;
    }
    return *ext == '\0' && *want == '\0';
}

lz_image_format lz_image_format_of(const char *path)
{
    const char *slash, *dot;
    if (!path)
        return LZ_FORMAT_UNKNOWN;
    slash = strrchr(path, '/');
    dot = strrchr(slash ? slash + 1 : path, '.');
    if (!dot)
        return LZ_FORMAT_UNKNOWN;
    dot++;
    if (ext_is(dot, "png"))
        return LZ_FORMAT_PNG;
    if (ext_is(dot, "ppm"))
        return LZ_FORMAT_PPM;
    if (ext_is(dot, "pfm"))
        return LZ_FORMAT_PFM;
    if (ext_is(dot, "exr"))
        return LZ_FORMAT_EXR;
    return LZ_FORMAT_UNKNOWN;
}

/* Section 10: q = floor(clip(encode(v), 0, 1) * (2^bits - 1) + 0.5), encode
 * = identity (File_Gamma=1.0) or the sRGB curve; NaN counts as 0. */
unsigned lz_encode_channel(double v, int bits, int linear)
{
    double maxq = bits == 16 ? 65535.0 : 255.0;
    if (v != v)
        return 0;
    if (!linear)
        v = v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
    if (v <= 0.0)
        return 0;
    if (v >= 1.0)
        return (unsigned)maxq;
    /*
     * POV-Ray keeps pixels as float and scales them in float arithmetic
     * (value * max with both float), then adds 0.5 in double and floors.
     * The float product matters: linear 0.7 gives 45874.5f and so 45875,
     * where the double product would give 45874.49999... and 45874.
     */
    float scaled = (float)v * (float)maxq;
    return (unsigned)floor((double)scaled + 0.5);
}

/* Writes buf to a fresh temporary file beside path and renames it over
 * path.  The temporary name is made unique with O_EXCL, which (unlike
 * mkstemp's fixed mode 0600) lets the process umask apply to the result. */
luz_status lz_write_file_atomic(const char *path, const unsigned char *buf, size_t len,
                                char *err, size_t errsize)
{
    const char *slash = strrchr(path, '/');
    size_t dirlen = slash ? (size_t)(slash - path) + 1 : 0;
    const char *base = path + dirlen;
    size_t tlen = strlen(path) + 32;
    char *tmp = malloc(tlen);
    int fd = -1, tries, e;
    size_t off = 0;

    if (!tmp) {
        set_err(err, errsize, "%s: %s", path, strerror(ENOMEM));
        return LUZ_ERR_NOMEM;
    }
    for (tries = 0; tries < 100; tries++) {
        /* No shared counter (threads may write concurrently): pid, clock
         * and attempt number; O_EXCL settles any collision. */
        struct timespec ts;
        unsigned long r;
        clock_gettime(CLOCK_REALTIME, &ts);
        r = (unsigned long)getpid() * 2654435761u ^ (unsigned long)ts.tv_nsec * 40503u ^
            (unsigned long)ts.tv_sec ^ (unsigned long)tries * 7919u;
        snprintf(tmp, tlen, "%.*s.%s.%06lx", (int)dirlen, path, base, r & 0xffffffu);
        fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
        if (fd >= 0 || errno != EEXIST)
            break;
    }
    if (fd < 0) {
        e = errno;
        set_err(err, errsize, "%s: cannot create a temporary file beside it: %s", path,
                strerror(e));
        free(tmp);
        return LUZ_ERR_IO;
    }
    while (off < len) {
        ssize_t n = write(fd, buf + off, len - off);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            e = n < 0 ? errno : EIO;
            goto fail;
        }
        off += (size_t)n;
    }
    if (fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
        e = errno;
        goto fail;
    }
    if (close(fd) != 0) {
        e = errno;
        fd = -1;
        goto fail;
    }
    fd = -1;
    if (rename(tmp, path) != 0) {
        e = errno;
        goto fail;
    }
    free(tmp);
    return LUZ_OK;
fail:
    if (fd >= 0)
        close(fd);
    unlink(tmp);
    free(tmp);
    set_err(err, errsize, "%s: %s", path, strerror(e));
    return LUZ_ERR_IO;
}

static luz_status check_size(int w, int h, const char *path, char *err, size_t errsize)
{
    if (w <= 0 || h <= 0 || w > LZ_IMAGE_MAX_DIM || h > LZ_IMAGE_MAX_DIM ||
        (size_t)w * (size_t)h > LZ_IMAGE_MAX_PIXELS) {
        set_err(err, errsize, "%s: bad image size %dx%d", path, w, h);
        return LUZ_ERR_INVALID_ARG;
    }
    return LUZ_OK;
}

/* Common argument checks; returns the format or LZ_FORMAT_UNKNOWN with an
 * error set in *st. */
static lz_image_format check_format(const char *path, int bits, luz_status *st, char *err,
                                    size_t errsize)
{
    lz_image_format f = lz_image_format_of(path);
    *st = LUZ_OK;
    if (f == LZ_FORMAT_UNKNOWN) {
        set_err(err, errsize, "%s: unknown image format; the extension must be %s", path,
                lz_image_have_exr() ? ".png, .ppm, .pfm or .exr" : ".png, .ppm or .pfm");
        *st = LUZ_ERR_UNSUPPORTED;
    } else if (f == LZ_FORMAT_EXR && !lz_image_have_exr()) {
        set_err(err, errsize, "%s: %s", path,
                "EXR output needs luz built with OpenEXR (Debian package libopenexr-dev)");
        *st = LUZ_ERR_UNSUPPORTED;
    } else if (f == LZ_FORMAT_EXR) {
        if (bits != 0 && bits != 16 && bits != 32) {
            set_err(err, errsize, "%s: %s", path,
                    "EXR holds 16-bit (half) or 32-bit floats; bit depth must be 16 or 32");
            *st = LUZ_ERR_INVALID_ARG;
        }
    } else if (f == LZ_FORMAT_PFM && bits != 0 && bits != 32) {
        set_err(err, errsize, "%s: %s", path,
                "PFM is always 32-bit float; a bit depth does not apply to it");
        *st = LUZ_ERR_INVALID_ARG;
    } else if (f != LZ_FORMAT_PFM && bits != 0 && bits != 8 && bits != 16) {
        set_err(err, errsize, "%s: %s", path, "bit depth must be 8 or 16");
        *st = LUZ_ERR_INVALID_ARG;
    }
    return *st == LUZ_OK ? f : LZ_FORMAT_UNKNOWN;
}

static luz_status finish(lz_bytes *file, int enc_rc, const char *path, char *err,
                         size_t errsize)
{
    luz_status st;
    if (enc_rc != 0 || file->failed) {
        lz_bytes_free(file);
        set_err(err, errsize, "%s: %s", path, "out of memory while encoding the image");
        return LUZ_ERR_NOMEM;
    }
    st = lz_write_file_atomic(path, file->data, file->len, err, errsize);
    lz_bytes_free(file);
    return st;
}

luz_status lz_image_write_codes(const uint16_t *codes, int w, int h, const char *path,
                                int bits, int linear, char *err, size_t errsize)
{
    lz_bytes file = {0};
    luz_status st;
    lz_image_format f;
    int rc;

    if (!codes || !path) {
        set_err(err, errsize, "%s: no image or no path given", path ? path : "(null)");
        return LUZ_ERR_INVALID_ARG;
    }
    f = check_format(path, bits, &st, err, errsize);
    if (st != LUZ_OK)
        return st;
    if (bits == 0)
        bits = 8;
    if (f == LZ_FORMAT_PFM || f == LZ_FORMAT_EXR) {
        set_err(err, errsize, "%s: %s", path, "PFM and EXR hold floats, not integer codes");
        return LUZ_ERR_INVALID_ARG;
    }
    if ((st = check_size(w, h, path, err, errsize)) != LUZ_OK)
        return st;
    if (f == LZ_FORMAT_PNG)
        rc = lz_png_encode(codes, w, h, bits, linear, &file);
    else
        rc = lz_ppm_encode(codes, w, h, bits, &file);
    return finish(&file, rc, path, err, errsize);
}

luz_status lz_image_write(const float *rgb, int w, int h, const char *path, int bits,
                          int linear, char *err, size_t errsize)
{
    lz_bytes file = {0};
    luz_status st;
    lz_image_format f;
    uint16_t *codes;
    size_t n, i;

    if (!rgb || !path) {
        set_err(err, errsize, "%s: no image or no path given", path ? path : "(null)");
        return LUZ_ERR_INVALID_ARG;
    }
    f = check_format(path, bits, &st, err, errsize);
    if (bits == 0 && (f == LZ_FORMAT_PNG || f == LZ_FORMAT_PPM))
        bits = 8; /* 0: the format's default */
    if (st != LUZ_OK)
        return st;
    if ((st = check_size(w, h, path, err, errsize)) != LUZ_OK)
        return st;
    if (f == LZ_FORMAT_PFM)
        return finish(&file, lz_pfm_encode(rgb, w, h, &file), path, err, errsize);
    if (f == LZ_FORMAT_EXR) {
        lz_exr_options eo;
        lz_exr_options_init(&eo);
        eo.full_float = bits == 32;
        return lz_image_write_exr(rgb, w, h, path, &eo, err, errsize);
    }

    n = (size_t)w * (size_t)h * 3;
    codes = malloc(sizeof *codes * n);
    if (!codes) {
        set_err(err, errsize, "%s: %s", path, "out of memory while encoding the image");
        return LUZ_ERR_NOMEM;
    }
    for (i = 0; i < n; i++)
        codes[i] = (uint16_t)lz_encode_channel(rgb[i], bits, linear);
    st = lz_image_write_codes(codes, w, h, path, bits, linear, err, errsize);
    free(codes);
    return st;
}

luz_status lz_image_read(const char *path, float **rgb, int *w, int *h, int *maxval, char *err,
                         size_t errsize)
{
    FILE *fp;
    unsigned char *data = NULL;
    size_t len = 0, cap = 0;
    char msg[256];
    luz_status st;
    int mv = 0;

    *rgb = NULL;
    *w = *h = 0;
    if (maxval)
        *maxval = 0;
    fp = fopen(path, "rb");
    if (!fp) {
        set_err(err, errsize, "%s: %s", path, strerror(errno));
        return LUZ_ERR_IO;
    }
    for (;;) {
        size_t got;
        if (len == cap) {
            unsigned char *p;
            /* Limit: the largest raster luz accepts plus header room. */
            if (cap >= LZ_IMAGE_MAX_PIXELS * 12 + 4096) {
                fclose(fp);
                free(data);
                set_err(err, errsize, "%s: %s", path, "file too large for an image");
                return LUZ_ERR_UNSUPPORTED;
            }
            cap = cap ? cap * 2 : 65536;
            p = realloc(data, cap);
            if (!p) {
                fclose(fp);
                free(data);
                set_err(err, errsize, "%s: %s", path, strerror(ENOMEM));
                return LUZ_ERR_NOMEM;
            }
            data = p;
        }
        got = fread(data + len, 1, cap - len, fp);
        len += got;
        if (got == 0)
            break;
    }
    if (ferror(fp)) {
        int e = errno;
        fclose(fp);
        free(data);
        set_err(err, errsize, "%s: %s", path, strerror(e));
        return LUZ_ERR_IO;
    }
    fclose(fp);

    msg[0] = '\0';
    if (len == 0) {
        st = LUZ_ERR_IO;
        snprintf(msg, sizeof msg, "empty file");
    } else if (len >= 8 && data[0] == 137 && data[1] == 'P' && data[2] == 'N' && data[3] == 'G')
        st = lz_png_decode(data, len, rgb, w, h, &mv, msg, sizeof msg);
    else if (len >= 2 && data[0] == 'P' && data[1] == '6')
        st = lz_ppm_decode(data, len, rgb, w, h, &mv, msg, sizeof msg);
    else if (len >= 2 && data[0] == 'P' && (data[1] == 'F' || data[1] == 'f'))
        st = lz_pfm_decode(data, len, rgb, w, h, msg, sizeof msg);
    else if (len >= 4 && data[0] == 0x76 && data[1] == 0x2f && data[2] == 0x31 &&
             data[3] == 0x01) {
        static const char *const rgbn[3] = {"R", "G", "B"};
        static const char *const yn[1] = {"Y"};
        st = lz_exr_decode(data, len, rgbn, 3, rgb, w, h, msg, sizeof msg);
        if (st == LUZ_ERR_IO && strstr(msg, "no channel")) {
            /* A luminance-only file: grey, replicated to RGB. */
            float *grey = NULL;
            char msg2[256];
            if (lz_exr_decode(data, len, yn, 1, &grey, w, h, msg2, sizeof msg2) == LUZ_OK) {
                size_t n = (size_t)*w * (size_t)*h, i;
                *rgb = malloc(sizeof **rgb * n * 3);
                if (*rgb) {
                    for (i = 0; i < n; i++)
                        (*rgb)[3 * i] = (*rgb)[3 * i + 1] = (*rgb)[3 * i + 2] = grey[i];
                    st = LUZ_OK;
                } else {
                    st = LUZ_ERR_NOMEM;
                    snprintf(msg, sizeof msg, "out of memory");
                }
                free(grey);
            }
        }
    } else {
        st = LUZ_ERR_UNSUPPORTED;
        snprintf(msg, sizeof msg, "unrecognised image format (PNG, binary PPM P6, PFM or "
                                  "OpenEXR expected)");
    }
    free(data);
    if (st != LUZ_OK) {
        *rgb = NULL;
        set_err(err, errsize, "%s: %s", path, msg);
        return st;
    }
    if (maxval)
        *maxval = mv;
    return LUZ_OK;
}
