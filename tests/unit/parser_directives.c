/* SPDX-License-Identifier: MIT */
/*
 * parser_directives.c - #declare/#local, conditionals, loops, macros,
 * arrays, includes and messages; results are read back through sphere
 * radii.
 */
#include <math.h>

#include "parser_util.h"

TEST(parser_if_else)
{
    pt_result r;
    pt_parse(&r, "#declare A = 2;\n"
                 "#if (A > 1) sphere { 0, 1 } #else sphere { 0, 2 } #end\n"
                 "#if (A < 1) sphere { 0, 3 } #elseif (A = 2) sphere { 0, 4 } #else sphere { 0, 5 } #end\n"
                 "#if (0) #if (1) sphere { 0, 6 } #end #else sphere { 0, 7 } #end\n"
                 "#ifdef (A) sphere { 0, 8 } #end\n"
                 "#ifndef (B) sphere { 0, 9 } #end\n"
                 "#ifdef (luz) sphere { 0, 10 } #else sphere { 0, 11 } #end\n"
                 "#undef A\n"
                 "#ifdef (A) sphere { 0, 12 } #end\n");
    PT_OK(&r);
    double want[] = { 1, 4, 7, 8, 9, 10 };
    CHECK_EQ(r.s->nobjects, 6);
    for (int i = 0; i < 6; i++)
        CHECK_NEAR(pt_radius(&r, (size_t)i), want[i], 0);
    pt_free(&r);
}

TEST(parser_directive_right_after_condition)
{
    /* the peek after "#if (A)" must not run the #declare of the branch first */
    pt_result r;
    pt_parse(&r, "#declare A = 0;\n"
                 "#if (A) #declare B = 1; #else #declare B = 2; #end\n"
                 "#declare I = 0;\n"
                 "#while (I < 3) #declare I = I + 1; #end\n"
                 "sphere { 0, B } sphere { 0, I }\n");
    PT_OK(&r);
    CHECK_NEAR(pt_radius(&r, 0), 2, 0);
    CHECK_NEAR(pt_radius(&r, 1), 3, 0);
    pt_free(&r);
}

TEST(parser_switch)
{
    pt_result r;
    pt_parse(&r, "#macro Pick(V)\n"
                 "  #switch (V)\n"
                 "    #case (1) 10 #break\n"
                 "    #range (2, 4) 20 #break\n"
                 "    #case (5)\n"
                 "    #case (6) 30 #break\n"
                 "    #else 40\n"
                 "  #end\n"
                 "#end\n"
                 "sphere { 0, Pick(1) } sphere { 0, Pick(3) } sphere { 0, Pick(5) }\n"
                 "sphere { 0, Pick(6) } sphere { 0, Pick(9) }\n");
    PT_OK(&r);
    double want[] = { 10, 20, 30, 30, 40 };
    CHECK_EQ(r.s->nobjects, 5);
    for (int i = 0; i < 5; i++)
        CHECK_NEAR(pt_radius(&r, (size_t)i), want[i], 0);
    pt_free(&r);
}

TEST(parser_loops)
{
    pt_result r;
    pt_parse(&r, "#declare S = 0;\n"
                 "#declare I = 1;\n"
                 "#while (I <= 10) #declare S = S + I; #declare I = I + 1; #end\n"
                 "sphere { 0, S }\n"                                   /* 55 */
                 "#declare T = 0;\n"
                 "#for (J, 0, 1, 0.25) #declare T = T + J; #end\n"    /* 2.5 */
                 "sphere { 0, T }\n"
                 "#for (K, 3, 1, -1) sphere { 0, K } #end\n"          /* 3 2 1 */
                 "#for (K, 1, 0) sphere { 0, 99 } #end\n"             /* no pass */
                 "#declare N = 0;\n"
                 "#while (1) #declare N = N + 1; #if (N = 4) #break #end #end\n"
                 "sphere { 0, N }\n");                                /* 4 */
    PT_OK(&r);
    double want[] = { 55, 2.5, 3, 2, 1, 4 };
    CHECK_EQ(r.s->nobjects, 6);
    for (int i = 0; i < 6; i++)
        CHECK_NEAR(pt_radius(&r, (size_t)i), want[i], 1e-12);
    pt_free(&r);
}

TEST(parser_macros)
{
    pt_result r;
    pt_parse(&r, "#macro Add(A, B) (A + B) #end\n"
                 "#macro Ball(R) sphere { 0, R } #end\n"
                 "#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end\n"
                 "#macro Unused(X) #local Y = this is never parsed X; #end\n"
                 "#macro Loc(A) #local Tmp = A * 2; Tmp #end\n"
                 "#declare X = Add(1, 2);\n"
                 "sphere { 0, X }\n"                 /* 3 */
                 "Ball(Add(2, 3))\n"                 /* 5 */
                 "sphere { 0, Fact(5) }\n"           /* 120 */
                 "#declare Tmp = 7;\n"
                 "sphere { 0, Loc(4) + Tmp }\n"     /* 8 + 7: the macro's Tmp is local */
                 "#macro Inc(V) #declare V = V + 1; #end\n"
                 "#macro Set(Out) #declare Out = 5; #end\n"
                 "#declare C = 1; Inc(C) Inc(C)\n"
                 "Set(New)\n"
                 "sphere { 0, C } sphere { 0, New }\n"); /* by reference: 3 and 5 */
    PT_OK(&r);
    double want[] = { 3, 5, 120, 15, 3, 5 };
    CHECK_EQ(r.s->nobjects, 6);
    for (int i = 0; i < 6; i++)
        CHECK_NEAR(pt_radius(&r, (size_t)i), want[i], 0);
    pt_free(&r);
}

TEST(parser_arrays)
{
    pt_result r;
    pt_parse(&r, "#declare A = array[3] { 1, 2, 3 }\n"
                 "#declare B = array[2][2] { { 1, 2 }, { 3, 4 } }\n"
                 "#declare C = array[2];\n"
                 "#declare C[1] = 7;\n"
                 "#declare T = array[2] { texture { pigment { rgb 1 } }, texture { pigment { rgb 0.5 } } }\n"
                 "sphere { 0, A[0] + A[2] }\n"                   /* 4 */
                 "sphere { 0, B[1][0] }\n"                       /* 3 */
                 "sphere { 0, C[1] + dimension_size(A, 1) }\n"  /* 10 */
                 "sphere { 0, dimensions(B) } \n"                /* 2 */
                 "sphere { 0, 1 texture { T[1] } }\n");
    PT_OK(&r);
    double want[] = { 4, 3, 10, 2 };
    for (int i = 0; i < 4; i++)
        CHECK_NEAR(pt_radius(&r, (size_t)i), want[i], 0);
    CHECK_NEAR(r.s->objects[4]->texture->pigment.colour[0].r, 0.5, 0);
    pt_free(&r);
}

TEST(parser_strings_and_messages)
{
    pt_result r;
    pt_parse(&r, "#declare S = concat(\"v=\", str(2.5, 0, 2), \"\\n\");\n"
                 "#debug S\n"
                 "#warning \"careful\"\n"
                 "sphere { 0, strlen(S) }\n"
                 "sphere { 0, val(\"12.5\") + strcmp(\"a\", \"b\") }\n"
                 "#for (I, 1, 3) #debug str(I, 0, 0) #end #debug \"\\n\"\n");
    PT_OK(&r);
    CHECK_CONTAINS(r.all, "t.pov:6:16: note: 123\n"); /* #debug is a stream, one note a line */
    CHECK_CONTAINS(r.all, "t.pov:2:1: note: v=2.50");
    CHECK_CONTAINS(r.all, "t.pov:3:1: warning: careful");
    CHECK_NEAR(pt_radius(&r, 0), 7, 0);
    CHECK_NEAR(pt_radius(&r, 1), 11.5, 0);
    pt_free(&r);
}

TEST(parser_comments_and_version)
{
    pt_result r;
    pt_parse(&r, "/* a /* nested */ comment */ // line\n"
                 "#version 3.6;\n"
                 "sphere { 0, version } // 3.6\n"
                 "#version 3.7;\n"
                 "sphere { 0, version + image_width / 640 + clock }\n");
    PT_OK(&r);
    CHECK_NEAR(pt_radius(&r, 0), 3.6, 1e-12);
    CHECK_NEAR(pt_radius(&r, 1), 4.7, 1e-12);
    CHECK_NEAR(r.s->globals.language_version, 3.7, 1e-12);
    pt_free(&r);
}

TEST(parser_include_search)
{
    pt_result r;
    pt_parse_file(&r, "tests/unit/fixtures/parser/main.pov", 0);
    PT_OK(&r);
    CHECK_EQ(r.s->nobjects, 1);
    CHECK_NEAR(pt_radius(&r, 0), 11, 0);
    pt_free(&r);
}

TEST(parser_default_texture)
{
    pt_result r;
    pt_parse(&r, "sphere { 0, 1 }\n"
                 "#default { finish { ambient 0.3 } }\n"
                 "sphere { 0, 2 }\n"
                 "sphere { 0, 3 pigment { rgb 1 } }\n"
                 "sphere { 0, 4 texture { finish { diffuse 0.2 } } }\n");
    PT_OK(&r);
    CHECK(r.s->objects[0]->texture == NULL); /* the scene's default applies */
    CHECK(r.s->objects[1]->texture->finish.ambient.r == (double)0.3f);
    CHECK(r.s->objects[2]->texture->finish.ambient.g == (double)0.3f);
    CHECK_NEAR(r.s->objects[2]->texture->pigment.colour[0].r, 1, 0);
    CHECK(r.s->objects[3]->texture->finish.ambient.b == (double)0.3f);
    CHECK(r.s->objects[3]->texture->finish.diffuse == (double)0.2f);
    pt_free(&r);
}
