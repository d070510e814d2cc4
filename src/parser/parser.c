/* SPDX-License-Identifier: MIT */
/* parser.c - PLACEHOLDER until the parser lands. */
#include "parser/parser.h"

luz_status lz_parse_file(lz_scene *s, const char *path, const lz_parse_opts *opt,
                         lz_diag_list *d)
{
    (void)s;
    (void)opt;
    lz_diag_add(d, LUZ_SEVERITY_ERROR, path, 0, 0, "the parser is not written yet");
    return LUZ_ERR_UNSUPPORTED;
}

luz_status lz_parse_string(lz_scene *s, const char *text, const char *name,
                           const lz_parse_opts *opt, lz_diag_list *d)
{
    (void)text;
    return lz_parse_file(s, name, opt, d);
}
