/* SPDX-License-Identifier: MIT */
/* parser_util.h - helpers shared by the parser's unit tests. */
#ifndef LZ_TEST_PARSER_UTIL_H
#define LZ_TEST_PARSER_UTIL_H

#include <stdio.h>
#include <string.h>

#include "harness/test.h"
#include "parser/parser.h"

typedef struct pt_result {
    lz_scene *s;
    lz_diag_list d;
    luz_status st;
    char first[1200]; /* first error, formatted "file:line:col: error: ..." */
    char all[8192];   /* every diagnostic, one a line */
} pt_result;

static inline void pt_collect(pt_result *r)
{
    r->first[0] = r->all[0] = '\0';
    size_t used = 0;
    for (size_t i = 0; i < r->d.count; i++) {
        char buf[1200];
        lz_diag_format(&r->d.items[i], buf, sizeof buf);
        if (!r->first[0] && r->d.items[i].severity == LUZ_SEVERITY_ERROR)
            snprintf(r->first, sizeof r->first, "%s", buf);
        int n = snprintf(r->all + used, sizeof r->all - used, "%s\n", buf);
        if (n > 0 && used + (size_t)n < sizeof r->all)
            used += (size_t)n;
    }
}

static inline void pt_parse(pt_result *r, const char *text)
{
    r->s = lz_scene_new();
    lz_diag_init(&r->d);
    lz_parse_opts o;
    memset(&o, 0, sizeof o);
    r->st = lz_parse_string(r->s, text, "t.pov", &o, &r->d);
    pt_collect(r);
}

static inline void pt_parse_file(pt_result *r, const char *path, int system_includes)
{
    r->s = lz_scene_new();
    lz_diag_init(&r->d);
    lz_parse_opts o;
    memset(&o, 0, sizeof o);
    o.no_system_includes = !system_includes;
    r->st = lz_parse_file(r->s, path, &o, &r->d);
    pt_collect(r);
}

static inline void pt_free(pt_result *r)
{
    lz_scene_free(r->s);
    lz_diag_free(&r->d);
}

/* Radius of sphere i: the tests read computed values back through it. */
static inline double pt_radius(const pt_result *r, size_t i)
{
    if (i >= r->s->nobjects || r->s->objects[i]->shape != LZ_SHAPE_SPHERE)
        return -12345;
    return r->s->objects[i]->u.sphere.radius;
}

#define PT_OK(r)                                                              \
    do {                                                                      \
        if ((r)->st != LUZ_OK)                                                \
            lz_test_fail(__FILE__, __LINE__, "parse failed: %s", (r)->all);   \
    } while (0)

#endif
