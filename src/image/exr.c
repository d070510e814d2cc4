/* SPDX-License-Identifier: MIT */
/*
 * exr.c - OpenEXR output and input through OpenEXRCore's C API (issue 6).
 *
 * The only file of luz that includes OpenEXR headers, and it does so only
 * when built with LUZ_HAVE_OPENEXR (flags from `pkg-config OpenEXR`, link
 * -lOpenEXRCore-3_1).  Without it the same functions exist and fail with a
 * message naming the Debian package.
 *
 * Writing: one scanline part with R, G, B (half floats by default, 32-bit
 * with full_float), linear and unclamped, plus any extra layers as
 * "<layer>.<channel>" channels, zip/piz/none compression, optional string
 * attributes and a worldToCamera matrix.  OpenEXR writes through a callback
 * into memory and the bytes then go to disk atomically like every other
 * format (write.c), so a failure never leaves a partial file.  Reading goes
 * through a callback over a memory buffer too; OpenEXR's messages are
 * caught instead of printed, since library code never prints.
 */
#include "image/image.h"
#include "image/codec.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define EXR_MISSING_MSG "EXR output needs luz built with OpenEXR (Debian package libopenexr-dev)"

void lz_exr_options_init(lz_exr_options *opt)
{
    memset(opt, 0, sizeof *opt);
    opt->compression = LZ_EXR_ZIP;
}

#ifndef LUZ_HAVE_OPENEXR

int lz_image_have_exr(void)
{
    return 0;
}

luz_status lz_image_write_exr(const float *rgb, int w, int h, const char *path,
                              const lz_exr_options *opt, char *err, size_t errsize)
{
    (void)rgb;
    (void)w;
    (void)h;
    (void)opt;
    if (err && errsize)
        snprintf(err, errsize, "%s: %s", path ? path : "(null)", EXR_MISSING_MSG);
    return LUZ_ERR_UNSUPPORTED;
}

luz_status lz_exr_decode(const unsigned char *data, size_t len, const char *const *names,
                         int n, float **out, int *w, int *h, char *err, size_t errsize)
{
    (void)data;
    (void)len;
    (void)names;
    (void)n;
    *out = NULL;
    *w = *h = 0;
    if (err && errsize)
        snprintf(err, errsize, "reading EXR needs luz built with OpenEXR (Debian package "
                               "libopenexr-dev)");
    return LUZ_ERR_UNSUPPORTED;
}

#else /* LUZ_HAVE_OPENEXR */

/* OpenEXRCore's headers use an anonymous union, which -pedantic C99 flags;
 * the construct is theirs, so silence that one diagnostic for them only. */
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#endif
#include <openexr.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

/* User data of a context: the memory stream and the last message. */
typedef struct exr_io {
    lz_bytes *sink;              /* writing */
    const unsigned char *src;    /* reading */
    size_t srclen;
    char msg[256];
} exr_io;

static void on_error(exr_const_context_t ctxt, exr_result_t code, const char *msg)
{
    void *ud = NULL;
    exr_io *io;
    if (exr_get_user_data(ctxt, &ud) != EXR_ERR_SUCCESS || !ud)
        return;
    io = ud;
    if (!io->msg[0])
        snprintf(io->msg, sizeof io->msg, "%s", msg ? msg : exr_get_default_error_message(code));
}

static int64_t mem_write(exr_const_context_t ctxt, void *ud, const void *buf, uint64_t sz,
                         uint64_t offset, exr_stream_error_func_ptr_t error_cb)
{
    exr_io *io = ud;
    lz_bytes *b = io->sink;
    size_t end;
    if (offset > (uint64_t)(size_t)-1 - sz) {
        error_cb(ctxt, EXR_ERR_OUT_OF_MEMORY, "file too large");
        return -1;
    }
    end = (size_t)(offset + sz);
    if (end > b->len) {
        if (lz_bytes_reserve(b, end - b->len) != 0) {
            error_cb(ctxt, EXR_ERR_OUT_OF_MEMORY, "out of memory");
            return -1;
        }
        memset(b->data + b->len, 0, end - b->len);
        b->len = end;
    }
    memcpy(b->data + offset, buf, (size_t)sz);
    return (int64_t)sz;
}

static int64_t mem_read(exr_const_context_t ctxt, void *ud, void *buf, uint64_t sz,
                        uint64_t offset, exr_stream_error_func_ptr_t error_cb)
{
    exr_io *io = ud;
    uint64_t n;
    (void)ctxt;
    (void)error_cb;
    if (offset >= io->srclen)
        return 0; /* end of file: OpenEXR reports the short read */
    n = io->srclen - offset;
    if (n > sz)
        n = sz;
    memcpy(buf, io->src + offset, (size_t)n);
    return (int64_t)n;
}

static int64_t mem_size(exr_const_context_t ctxt, void *ud)
{
    (void)ctxt;
    return (int64_t)((exr_io *)ud)->srclen;
}

int lz_image_have_exr(void)
{
    return 1;
}

/* A channel to encode: its name and where its values sit (interleaved). */
typedef struct src_chan {
    char name[96];
    const float *base; /* first value of row 0 */
    int stride;        /* floats from one pixel to the next */
} src_chan;

static void fail_msg(char *err, size_t errsize, const char *path, const exr_io *io,
                     exr_result_t rc)
{
    if (err && errsize)
        snprintf(err, errsize, "%s: writing EXR failed: %s", path,
                 io->msg[0] ? io->msg : exr_get_default_error_message(rc));
}

luz_status lz_image_write_exr(const float *rgb, int w, int h, const char *path,
                              const lz_exr_options *opt, char *err, size_t errsize)
{
    static const char *const rgba[4] = {"R", "G", "B", "A"};
    static const char *const y1[1] = {"Y"};
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    exr_context_t ctxt = NULL;
    exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
    lz_exr_options defaults;
    lz_bytes sink = {0};
    exr_io io;
    src_chan *chans = NULL;
    int nch = 0, part = 0, spc = 1, y, i, k, have_enc = 0;
    exr_compression_t comp;
    exr_result_t rc = EXR_ERR_SUCCESS;
    luz_status st = LUZ_ERR_IO;

    if (!opt) {
        lz_exr_options_init(&defaults);
        opt = &defaults;
    }
    if (!rgb || !path || w <= 0 || h <= 0 || w > LZ_IMAGE_MAX_DIM || h > LZ_IMAGE_MAX_DIM ||
        (size_t)w * (size_t)h > LZ_IMAGE_MAX_PIXELS || opt->nlayers < 0 || opt->nattrs < 0 ||
        (opt->nlayers > 0 && !opt->layers) ||
        (opt->nattrs > 0 && (!opt->attr_names || !opt->attr_values))) {
        if (err && errsize)
            snprintf(err, errsize, "%s: bad arguments for EXR output", path ? path : "(null)");
        return LUZ_ERR_INVALID_ARG;
    }
    comp = opt->compression == LZ_EXR_PIZ    ? EXR_COMPRESSION_PIZ
           : opt->compression == LZ_EXR_NONE ? EXR_COMPRESSION_NONE
                                             : EXR_COMPRESSION_ZIP;

    /* The channel list: R G B, then each layer's channels. */
    chans = calloc((size_t)3 + 4u * (size_t)opt->nlayers, sizeof *chans);
    if (!chans) {
        if (err && errsize)
            snprintf(err, errsize, "%s: out of memory", path);
        return LUZ_ERR_NOMEM;
    }
    for (k = 0; k < 3; k++) {
        snprintf(chans[nch].name, sizeof chans[nch].name, "%s", rgba[k]);
        chans[nch].base = rgb + k;
        chans[nch++].stride = 3;
    }
    for (i = 0; i < opt->nlayers; i++) {
        const lz_exr_layer *L = &opt->layers[i];
        const char *const *cn = L->channel_names ? L->channel_names : L->channels == 1 ? y1 : rgba;
        if (!L->name || !L->name[0] || !L->data || L->channels < 1 || L->channels > 4) {
            if (err && errsize)
                snprintf(err, errsize, "%s: bad EXR layer %d", path, i);
            free(chans);
            return LUZ_ERR_INVALID_ARG;
        }
        for (k = 0; k < L->channels; k++) {
            snprintf(chans[nch].name, sizeof chans[nch].name, "%s.%s", L->name, cn[k]);
            chans[nch].base = L->data + k;
            chans[nch++].stride = L->channels;
        }
    }

    memset(&io, 0, sizeof io);
    io.sink = &sink;
    init.user_data = &io;
    init.write_fn = mem_write;
    init.error_handler_fn = on_error;
    rc = exr_start_write(&ctxt, path, EXR_WRITE_FILE_DIRECTLY, &init);
    if (rc != EXR_ERR_SUCCESS)
        goto done;
    rc = exr_add_part(ctxt, "rgb", EXR_STORAGE_SCANLINE, &part);
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_initialize_required_attr_simple(ctxt, part, w, h, comp);
    for (i = 0; rc == EXR_ERR_SUCCESS && i < nch; i++) {
        int r = exr_add_channel(ctxt, part, chans[i].name,
                                opt->full_float ? EXR_PIXEL_FLOAT : EXR_PIXEL_HALF,
                                EXR_PERCEPTUALLY_LINEAR, 1, 1);
        if (r != EXR_ERR_SUCCESS)
            rc = r;
    }
    for (i = 0; rc == EXR_ERR_SUCCESS && i < opt->nattrs; i++)
        if (opt->attr_names[i] && opt->attr_values[i])
            rc = exr_attr_set_string(ctxt, part, opt->attr_names[i], opt->attr_values[i]);
    if (rc == EXR_ERR_SUCCESS && opt->world_to_camera) {
        exr_attr_m44f_t m;
        for (i = 0; i < 16; i++)
            m.m[i] = opt->world_to_camera[i];
        rc = exr_attr_set_m44f(ctxt, part, "worldToCamera", &m);
    }
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_write_header(ctxt);
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_get_scanlines_per_chunk(ctxt, part, &spc);

    for (y = 0; rc == EXR_ERR_SUCCESS && y < h; y += spc) {
        exr_chunk_info_t cinfo;
        rc = exr_write_scanline_chunk_info(ctxt, part, y, &cinfo);
        if (rc != EXR_ERR_SUCCESS)
            break;
        rc = have_enc ? exr_encoding_update(ctxt, part, &cinfo, &enc)
                      : exr_encoding_initialize(ctxt, part, &cinfo, &enc);
        if (rc != EXR_ERR_SUCCESS)
            break;
        for (k = 0; k < enc.channel_count; k++) {
            exr_coding_channel_info_t *c = &enc.channels[k];
            const src_chan *s = NULL;
            for (i = 0; i < nch; i++)
                if (!strcmp(chans[i].name, c->channel_name))
                    s = &chans[i];
            if (!s) {
                rc = EXR_ERR_INVALID_ARGUMENT;
                break;
            }
            c->user_data_type = EXR_PIXEL_FLOAT;
            c->user_bytes_per_element = 4;
            c->user_pixel_stride = s->stride * 4;
            c->user_line_stride = w * s->stride * 4;
            c->encode_from_ptr = (const uint8_t *)(s->base + (size_t)y * (size_t)w * s->stride);
        }
        if (rc == EXR_ERR_SUCCESS && !have_enc)
            rc = exr_encoding_choose_default_routines(ctxt, part, &enc);
        have_enc = 1;
        if (rc == EXR_ERR_SUCCESS)
            rc = exr_encoding_run(ctxt, part, &enc);
    }
done:
    if (have_enc)
        exr_encoding_destroy(ctxt, &enc);
    if (ctxt) {
        exr_result_t frc = exr_finish(&ctxt);
        if (rc == EXR_ERR_SUCCESS)
            rc = frc;
    }
    free(chans);
    if (rc != EXR_ERR_SUCCESS || sink.failed) {
        fail_msg(err, errsize, path, &io, rc != EXR_ERR_SUCCESS ? rc : EXR_ERR_OUT_OF_MEMORY);
        lz_bytes_free(&sink);
        return sink.failed ? LUZ_ERR_NOMEM : LUZ_ERR_IO;
    }
    st = lz_write_file_atomic(path, sink.data, sink.len, err, errsize);
    lz_bytes_free(&sink);
    return st;
}

luz_status lz_exr_decode(const unsigned char *data, size_t len, const char *const *names,
                         int n, float **out, int *w, int *h, char *err, size_t errsize)
{
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    exr_context_t ctxt = NULL;
    exr_decode_pipeline_t dec = EXR_DECODE_PIPELINE_INITIALIZER;
    exr_io io;
    exr_attr_box2i_t dw;
    exr_storage_t storage;
    const exr_attr_chlist_t *chl = NULL;
    float *pix = NULL;
    int32_t width, height, spc = 1, y;
    int i, k, have_dec = 0;
    exr_result_t rc;
    luz_status st = LUZ_ERR_IO;

    *out = NULL;
    *w = *h = 0;
    memset(&io, 0, sizeof io);
    io.src = data;
    io.srclen = len;
    init.user_data = &io;
    init.read_fn = mem_read;
    init.size_fn = mem_size;
    init.error_handler_fn = on_error;
    init.flags = EXR_CONTEXT_FLAG_DISABLE_CHUNK_RECONSTRUCTION;
    rc = exr_start_read(&ctxt, "memory", &init);
    if (rc != EXR_ERR_SUCCESS)
        goto fail;
    rc = exr_get_storage(ctxt, 0, &storage);
    if (rc != EXR_ERR_SUCCESS)
        goto fail;
    if (storage != EXR_STORAGE_SCANLINE) {
        snprintf(err, errsize, "only scanline EXR files are supported (this one is tiled or deep)");
        st = LUZ_ERR_UNSUPPORTED;
        goto cleanup;
    }
    rc = exr_get_data_window(ctxt, 0, &dw);
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_get_channels(ctxt, 0, &chl);
    if (rc == EXR_ERR_SUCCESS)
        rc = exr_get_scanlines_per_chunk(ctxt, 0, &spc);
    if (rc != EXR_ERR_SUCCESS)
        goto fail;
    width = dw.max.x - dw.min.x + 1;
    height = dw.max.y - dw.min.y + 1;
    if (width <= 0 || height <= 0 || width > LZ_IMAGE_MAX_DIM || height > LZ_IMAGE_MAX_DIM ||
        (size_t)width * (size_t)height * (size_t)n > LZ_IMAGE_MAX_PIXELS * 4) {
        snprintf(err, errsize, "EXR data window %dx%d is not supported", (int)width,
                 (int)height);
        st = LUZ_ERR_UNSUPPORTED;
        goto cleanup;
    }
    for (i = 0; i < n; i++) {
        int found = 0;
        for (k = 0; k < chl->num_channels; k++)
            if (!strcmp(chl->entries[k].name.str, names[i])) {
                found = 1;
                if (chl->entries[k].x_sampling != 1 || chl->entries[k].y_sampling != 1) {
                    snprintf(err, errsize, "EXR channel '%s' is subsampled (not supported)",
                             names[i]);
                    st = LUZ_ERR_UNSUPPORTED;
                    goto cleanup;
                }
            }
        if (!found) {
            snprintf(err, errsize, "EXR file has no channel '%s'", names[i]);
            goto cleanup;
        }
    }
    pix = calloc((size_t)width * (size_t)height * (size_t)n, sizeof *pix);
    if (!pix) {
        snprintf(err, errsize, "out of memory");
        st = LUZ_ERR_NOMEM;
        goto cleanup;
    }
    if (spc < 1)
        spc = 1;
    for (y = dw.min.y; y <= dw.max.y; y += spc) {
        exr_chunk_info_t cinfo;
        rc = exr_read_scanline_chunk_info(ctxt, 0, y, &cinfo);
        if (rc != EXR_ERR_SUCCESS)
            goto fail;
        rc = have_dec ? exr_decoding_update(ctxt, 0, &cinfo, &dec)
                      : exr_decoding_initialize(ctxt, 0, &cinfo, &dec);
        if (rc != EXR_ERR_SUCCESS)
            goto fail;
        have_dec = 1;
        for (k = 0; k < dec.channel_count; k++) {
            exr_coding_channel_info_t *c = &dec.channels[k];
            c->decode_to_ptr = NULL; /* not wanted: skipped */
            for (i = 0; i < n; i++)
                if (!strcmp(c->channel_name, names[i])) {
                    size_t row = (size_t)(cinfo.start_y - dw.min.y);
                    c->decode_to_ptr = (uint8_t *)(pix + row * (size_t)width * (size_t)n + i);
                    c->user_data_type = EXR_PIXEL_FLOAT;
                    c->user_bytes_per_element = 4;
                    c->user_pixel_stride = n * 4;
                    c->user_line_stride = (int32_t)width * n * 4;
                }
        }
        rc = exr_decoding_choose_default_routines(ctxt, 0, &dec);
        if (rc == EXR_ERR_SUCCESS)
            rc = exr_decoding_run(ctxt, 0, &dec);
        if (rc != EXR_ERR_SUCCESS)
            goto fail;
    }
    exr_decoding_destroy(ctxt, &dec);
    exr_finish(&ctxt);
    *out = pix;
    *w = (int)width;
    *h = (int)height;
    return LUZ_OK;
fail:
    snprintf(err, errsize, "corrupt or unreadable EXR: %s",
             io.msg[0] ? io.msg : exr_get_default_error_message(rc));
    st = LUZ_ERR_IO;
cleanup:
    if (have_dec)
        exr_decoding_destroy(ctxt, &dec);
    if (ctxt)
        exr_finish(&ctxt);
    free(pix);
    return st;
}

#endif /* LUZ_HAVE_OPENEXR */
