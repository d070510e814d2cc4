/* SPDX-License-Identifier: MIT */
/*
 * test_regress.c - one regression test per bug found by the cross-check,
 * each named after the bug.
 */
#include "harness/test.h"
#include <sys/stat.h>
#include <sys/time.h>

#include "parser/parser.h"
#include "preview/preview.h"
#include "scene/scene.h"

static lz_scene *parse(const char *text, lz_diag_list *d)
{
    lz_scene *s = lz_scene_new();
    lz_parse_opts o;
    memset(&o, 0, sizeof o);
    o.no_system_includes = 1;
    lz_diag_init(d);
    if (lz_parse_string(s, text, "regress.pov", &o, d) != LUZ_OK) {
        for (size_t i = 0; i < d->count; i++)
            fprintf(stderr, "    %s:%d:%d: %s\n", d->items[i].file, d->items[i].line,
                    d->items[i].col, d->items[i].message);
    }
    return s;
}

/* lang_loops: a macro called as the first thing inside #if recursed forever. */
TEST(regress_macro_call_first_in_if)
{
    lz_diag_list d;
    lz_scene *s = parse("#macro Ball(P, R) sphere { P, R } #end\n"
                        "#declare J = -2;\n"
                        "#while (J <= 2)\n"
                        "  #if (J = 0) Ball(<0,0,0>, 0.25) #end\n"
                        "  #if (J = 1) Ball(<1,0,0>, 0.5) #else sphere { 0, 2 } #end\n"
                        "  #declare J = J + 1;\n"
                        "#end\n",
                        &d);
    CHECK_EQ(d.errors, 0);
    CHECK_EQ(s->nobjects, 6); /* J=0 and J=1 call the macro, four #else spheres */
    lz_diag_free(&d);
    lz_scene_free(s);
}

/* prim_plane: `checker rgb 0.9 rgb <...>` lost its first colour. */
TEST(regress_checker_two_rgb_colours)
{
    lz_diag_list d;
    lz_scene *s = parse("plane { y, 0 pigment { checker rgb 0.9 rgb <0.3, 0.2, 0.1> } }\n", &d);
    CHECK_EQ(d.errors, 0);
    CHECK_EQ(s->nobjects, 1);
    if (s->nobjects == 1) {
        const lz_pigment *p = &s->objects[0]->texture->pigment;
        CHECK_EQ(p->kind, LZ_PIGMENT_CHECKER);
        CHECK_NEAR(p->colour[0].r, lz_f32(0.9), 0);
        CHECK_NEAR(p->colour[0].g, lz_f32(0.9), 0);
        CHECK_NEAR(p->colour[1].r, lz_f32(0.3), 0);
        CHECK_NEAR(p->colour[1].b, lz_f32(0.1), 0);
    }
    lz_diag_free(&d);
    lz_scene_free(s);
}

/* --watch must also notice a change to a file the scene includes (issue 6). */
TEST(regress_watch_sees_included_files)
{
    mkdir("build/test/watch", 0755);
    FILE *f = fopen("build/test/watch/a.pov", "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fputs("#version 3.7;\nglobal_settings { assumed_gamma 1 }\n#include \"b.inc\"\n"
          "sphere { 0, R pigment { rgb 1 } }\n", f);
    fclose(f);
    f = fopen("build/test/watch/b.inc", "w");
    fputs("#declare R = 1;\n", f);
    fclose(f);
    struct timeval tv[2] = {{1000000, 0}, {1000000, 0}};
    utimes("build/test/watch/a.pov", tv);
    utimes("build/test/watch/b.inc", tv);
    luz_scene *sc = luz_scene_create();
    CHECK_EQ(luz_scene_load_pov_file(sc, "build/test/watch/a.pov", NULL), LUZ_OK);
    CHECK_EQ(luz_scene_commit(sc), LUZ_OK);
    const lz_scene *s = lz_api_scene(sc);
    CHECK_EQ(s->nfiles, 2);
    lz_scene_watch w;
    lz_scene_watch_init(&w, "build/test/watch/a.pov", NULL);
    lz_scene_watch_track(&w, s);
    CHECK_EQ(w.nfiles, 1);
    const lz_scene *ns = NULL;
    char msg[256];
    CHECK_EQ(lz_scene_watch_poll(&w, &ns, msg, sizeof msg), 0);
    f = fopen("build/test/watch/b.inc", "w");
    fputs("#declare R = 2;\n", f);
    fclose(f);
    struct timeval tv2[2] = {{2000000, 0}, {2000000, 0}};
    utimes("build/test/watch/b.inc", tv2);
    CHECK_EQ(lz_scene_watch_poll(&w, &ns, msg, sizeof msg), 1);
    CHECK(ns != NULL && ns->nobjects == 1 && ns->objects[0]->u.sphere.radius == 2);
    CHECK_EQ(lz_scene_watch_poll(&w, &ns, msg, sizeof msg), 0);
    lz_scene_watch_free(&w);
    luz_scene_destroy(sc);
}
