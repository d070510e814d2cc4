/* SPDX-License-Identifier: MIT */
/*
 * parser.h - POV-Ray 3.7 scene language (the subset luz supports) into an
 * lz_scene.  Every problem becomes a diagnostic with file:line:col; the
 * parser never prints.  Anything outside the subset is an error naming the
 * keyword ("'media' is not supported by luz").
 */
#ifndef LZ_PARSER_PARSER_H
#define LZ_PARSER_PARSER_H

#include <stddef.h>

#include "base/diag.h"
#include "luz.h"
#include "scene/scene.h"

typedef struct lz_parse_opts {
    const char *const *include_dirs; /* after the scene's folder, before POV-Ray's */
    size_t ninclude_dirs;
    int no_system_includes;          /* 1: skip POV-Ray's installed include folder */
    /* Added by the parser: the render size, for image_width / image_height
     * (0: POV-Ray's default 640x480). */
    int image_width, image_height;
} lz_parse_opts;

/*
 * Parses a file / text into s (an empty, uncommitted scene).  Returns LUZ_OK,
 * LUZ_ERR_IO (the main file cannot be read; a message is added too),
 * LUZ_ERR_PARSE (errors in d) or LUZ_ERR_NOMEM.  On failure the caller
 * discards the scene.  Warnings and #debug output are added to d as
 * LUZ_SEVERITY_WARNING / LUZ_SEVERITY_NOTE.
 */
luz_status lz_parse_file(lz_scene *s, const char *path, const lz_parse_opts *opt,
                         lz_diag_list *d);
luz_status lz_parse_string(lz_scene *s, const char *text, const char *name,
                           const lz_parse_opts *opt, lz_diag_list *d);

#endif
