/* SPDX-License-Identifier: MIT */
/*
 * parser_errors.c - every error (and warning) message with its position,
 * and garbage input that must never crash the parser.
 */
#include <stdlib.h>

#include "parser_util.h"

/* Parses text and checks the first error's printable form. */
static void expect_error(const char *text, const char *want, int line)
{
    pt_result r;
    pt_parse(&r, text);
    if (r.st != LUZ_ERR_PARSE)
        lz_test_fail(__FILE__, line, "status %d, not LUZ_ERR_PARSE", (int)r.st);
    if (!strstr(r.first, want))
        lz_test_fail(__FILE__, line, "first error \"%s\" lacks \"%s\"", r.first, want);
    pt_free(&r);
}

#define EXPECT_ERROR(text, want) expect_error(text, want, __LINE__)

TEST(parser_error_missing_file)
{
    pt_result r;
    pt_parse_file(&r, "tests/unit/fixtures/parser/no_such_scene.pov", 0);
    CHECK_EQ(r.st, LUZ_ERR_IO);
    CHECK_CONTAINS(r.first, "no_such_scene.pov: error: cannot open");
    pt_free(&r);
    pt_parse_file(&r, "tests/unit/fixtures/parser", 0); /* a folder */
    CHECK_EQ(r.st, LUZ_ERR_IO);
    CHECK_CONTAINS(r.first, "parser: error: cannot open");
    pt_free(&r);
    pt_parse_file(&r, "tests/unit/fixtures/parser/missing_inc.pov", 0);
    CHECK_EQ(r.st, LUZ_ERR_PARSE);
    CHECK_CONTAINS(r.first, "missing_inc.pov:2:10: error: cannot find include file 'no_such_file.inc'");
    pt_free(&r);
}

TEST(parser_error_syntax)
{
    EXPECT_ERROR("sphere { <0, 0, 0>, 1 ]", "t.pov:1:23: error: expected '}' to close sphere, found ']'");
    EXPECT_ERROR("\n  sphere <0,0,0>", "t.pov:2:10: error: expected '{' after the shape keyword, found '<'");
    EXPECT_ERROR("sphere { <0, 0 0>, 1 }", "t.pov:1:16: error: expected ',' or '>' in the vector, found number 0");
    EXPECT_ERROR("box { 0, 1 } 42", "t.pov:1:14: error: expected an object, light_source, camera");
    EXPECT_ERROR("sphere { 0, 1 } @", "t.pov:1:17: error: unexpected character '@'");
}

TEST(parser_error_unknown_identifier)
{
    EXPECT_ERROR("sphere { <0, 0, 0>,\n   Radius }", "t.pov:2:4: error: unknown identifier 'Radius'");
    EXPECT_ERROR("sphere { 0, 1 pigment { Nothing } }", "t.pov:1:25: error: unknown identifier 'Nothing'");
    EXPECT_ERROR("object { Nothing }", "t.pov:1:10: error: unknown identifier 'Nothing'");
}

TEST(parser_error_wrong_type)
{
    EXPECT_ERROR("#declare T = texture { }\nsphere { 0, T }", "t.pov:2:13: error: wrong type: 'T' is not a float");
    EXPECT_ERROR("#declare F = 1;\nsphere { 0, 1 texture { F } }", "t.pov:2:25: error: wrong type: 'F' is not a texture");
    EXPECT_ERROR("#declare V = <1, 2, 3>;\nsphere { 0, V }", "t.pov:2:13: error: wrong type: expected a float, found a 3-component vector");
    EXPECT_ERROR("#declare S = sphere { 0, 1 }\nsphere { 0, 1 finish { S } }", "t.pov:2:24: error: wrong type: 'S' is not a finish");
}

TEST(parser_error_unterminated)
{
    /* reported at the opening brace */
    EXPECT_ERROR("sphere { 0, 1\n  pigment { rgb 1 }\n", "t.pov:1:8: error: unterminated sphere: this '{' is never closed");
    EXPECT_ERROR("union {\n sphere { 0, 1 }\n", "t.pov:1:7: error: unterminated union");
    EXPECT_ERROR("#debug \"abc\n", "t.pov:1:8: error: unterminated string");
    EXPECT_ERROR("sphere { 0, 1 }\n  /* comment /* nested */ still open\n", "t.pov:2:3: error: unterminated comment");
    EXPECT_ERROR("#if (1)\n sphere { 0, 1 }\n", "t.pov:1:1: error: this directive has no matching #end");
    EXPECT_ERROR("#if (0)\n sphere { 0, 1 }\n", "t.pov:1:1: error: #if has no matching #end");
    EXPECT_ERROR("#macro M(A)\n A\n", "t.pov:1:1: error: #macro has no matching #end");
}

TEST(parser_error_include_loop)
{
    pt_result r;
    pt_parse_file(&r, "tests/unit/fixtures/parser/loop.pov", 0);
    CHECK_EQ(r.st, LUZ_ERR_PARSE);
    CHECK_CONTAINS(r.first, "loop.inc:2:1: error: include loop: 'loop.inc' includes itself");
    pt_free(&r);
    pt_parse_file(&r, "tests/unit/fixtures/parser/inc_error.pov", 0);
    CHECK_EQ(r.st, LUZ_ERR_PARSE);
    CHECK_CONTAINS(r.first, "sub/bad.inc:2:8: error: unterminated sphere");
    pt_free(&r);
}

TEST(parser_error_nan_and_values)
{
    EXPECT_ERROR("sphere { <0, sqrt(-1), 0>, 1 }", "t.pov:1:10: error: the vector has a NaN or infinite component");
    EXPECT_ERROR("mesh2 { vertex_vectors { 1, <0, 1e999, 0> } face_indices { 0 } }",
                 "t.pov:1:29: error: the vector has a NaN or infinite component");
    EXPECT_ERROR("sphere { 0, 1/0 }", "t.pov:1:14: error: division by zero");
    EXPECT_ERROR("plane { <0, 0, 0>, 1 }", "t.pov:1:9: error: the plane normal is a zero vector");
    EXPECT_ERROR("cylinder { y, y, 1 }", "t.pov:1:1: error: degenerate cylinder");
    EXPECT_ERROR("camera { angle 180 }", "t.pov:1:10: error: camera angle must be between 0 and 180");
    EXPECT_ERROR("mesh2 { vertex_vectors { 2, <0,0,0>, <1,0,0> } face_indices { 1, <0, 1, 2> } }",
                 "t.pov:1:66: error: face_indices: index 2 out of range (2 vertices)");
    EXPECT_ERROR("mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0> } }",
                 "t.pov:1:46: error: vertex_vectors: expected 3 entries, found 2");
}

TEST(parser_error_directives)
{
    EXPECT_ERROR("sphere { 0, 1 }\n#end\n", "t.pov:2:1: error: #end without #if");
    EXPECT_ERROR("#else\n", "t.pov:1:1: error: #else without #if");
    EXPECT_ERROR("#if 1 #end\n", "t.pov:1:5: error: expected '(' before the condition, found number 1");
    EXPECT_ERROR("#macro M(A, B) A #end\nsphere { 0, M(1) }", "t.pov:2:13: error: macro 'M' takes 2 parameters, 1 given");
    EXPECT_ERROR("#error \"stop here\"\n", "t.pov:1:1: error: #error: stop here");
    pt_result r;
    pt_parse(&r, "#macro Bad(A)\n  A + Oops\n#end\nsphere { 0, Bad(1) }\n");
    CHECK_CONTAINS(r.first, "t.pov:2:7: error: unknown identifier 'Oops'");
    CHECK_CONTAINS(r.all, "t.pov:4:13: note: in macro 'Bad' called here");
    pt_free(&r);
    EXPECT_ERROR("#fopen F \"x\" read\n", "t.pov:1:1: error: '#fopen' is not supported by luz");
    EXPECT_ERROR("#frobnicate\n", "t.pov:1:1: error: unknown directive '#frobnicate'");
    EXPECT_ERROR("#while (1)\n #macro Ba#end\n#end\n", "t.pov:2:11: error: expected '(' after the macro name, found '#end'");
    EXPECT_ERROR("#declare sphere = 1;", "t.pov:1:10: error: 'sphere' is a keyword and cannot be declared");
    EXPECT_ERROR("#declare A = array[2];\nsphere { 0, A[2] }", "t.pov:2:15: error: array index 2 out of range 0..1");
}

TEST(parser_error_unsupported)
{
    EXPECT_ERROR("sphere { 0, 1 }\n  media { }\n", "t.pov:2:3: error: 'media' is not supported by luz");
    EXPECT_ERROR("difference { sphere { 0, 1 } box { 0, 1 } }", "t.pov:1:1: error: 'difference' is not supported by luz");
    EXPECT_ERROR("sphere { 0, 1 normal { bumps 0.5 } }", "t.pov:1:15: error: 'normal' is not supported by luz");
    EXPECT_ERROR("sphere { 0, 1 pigment { granite } }", "t.pov:1:25: error: 'granite' is not supported by luz");
    EXPECT_ERROR("camera { orthographic }", "t.pov:1:10: error: 'orthographic' is not supported by luz");
    EXPECT_ERROR("light_source { 0, 1 looks_like { sphere { 0, 1 } } }", "t.pov:1:21: error: 'looks_like' is not supported by luz");
    EXPECT_ERROR("global_settings { radiosity { } }", "t.pov:1:19: error: 'radiosity' is not supported by luz");
    EXPECT_ERROR("ovus { 1, 0.5 }", "t.pov:1:1: error: 'ovus' is not supported by luz");
    EXPECT_ERROR("sphere { 0, 1 texture { pigment { rgb 1 } } texture { pigment { rgbt 0.5 } } }",
                 "t.pov:1:53: error: layered textures");

    /* recoverable errors are all reported */
    pt_result r;
    pt_parse(&r, "ovus { 1, 0.5 }\nsphere { 0, 1 photons { target } }\nsphere { 0, 2 }\n");
    CHECK_EQ(r.st, LUZ_ERR_PARSE);
    CHECK_CONTAINS(r.all, "t.pov:1:1: error: 'ovus' is not supported by luz");
    CHECK_CONTAINS(r.all, "t.pov:2:15: error: 'photons' is not supported by luz");
    pt_free(&r);
}

TEST(parser_warnings)
{
    pt_result r;
    pt_parse(&r, "triangle { <0,0,0>, <1,1,1>, <2,2,2> }\n"
                 "smooth_triangle { <0,0,0>, <0,0,0>, <1,0,0>, y, <0,1,0>, y }\n"
                 "sphere { 0, 1 finish { roughness 0 } }\n");
    CHECK_EQ(r.st, LUZ_OK);
    /* POV-Ray drops both triangles (checked with POV-Ray 3.7.0.10: they do not render) */
    CHECK_EQ(r.s->nobjects, 1);
    CHECK_CONTAINS(r.all, "t.pov:1:1: warning: degenerate triangle, dropped");
    CHECK_CONTAINS(r.all, "t.pov:2:28: warning: zero-length normal: degenerate smooth_triangle, dropped");
    CHECK_CONTAINS(r.all, "t.pov:3:34: warning: zero roughness");
    CHECK_NEAR(r.s->objects[0]->texture->finish.roughness_exp, 0, 0);
    pt_free(&r);

    /* in a mesh a zero normal becomes <1,0,0>, as POV-Ray does */
    pt_parse(&r, "mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n"
                 "  normal_vectors { 3, <0,0,1>, <0,0,0>, <0,0,1> } face_indices { 1, <0,1,2> } }\n"
                 "mesh { smooth_triangle { <0,0,0>, 0, <1,0,0>, z, <0,1,0>, z } }\n");
    CHECK_EQ(r.st, LUZ_OK);
    CHECK_CONTAINS(r.all, "t.pov:2:32: warning: normal vector in mesh2 cannot be zero");
    CHECK_CONTAINS(r.all, "t.pov:3:35: warning: normal vector in mesh cannot be zero");
    CHECK(r.s->objects[0]->u.mesh.mesh->normals[3] == 1.0f);
    CHECK(r.s->objects[1]->u.mesh.mesh->normals[0] == 1.0f);
    pt_free(&r);

    /* scale by zero: POV-Ray warns and scales that axis by 1 */
    pt_parse(&r, "sphere { 0, 1 scale <2, 0, 1> }");
    CHECK_EQ(r.st, LUZ_OK);
    CHECK_CONTAINS(r.all, "t.pov:1:21: warning: scale by zero in y: changed to 1");
    lz_vec3 q = lz_xform_point(&r.s->objects[0]->xform, v3(1, 1, 1));
    CHECK_NEAR(q.x, 2, 0);
    CHECK_NEAR(q.y, 1, 0);
    pt_free(&r);
}

TEST(parser_many_errors_stop)
{
    char text[4000] = "";
    for (int i = 0; i < 40; i++)
        strcat(text, "ovus { 1, 0.5 }\n");
    pt_result r;
    pt_parse(&r, text);
    CHECK_EQ(r.st, LUZ_ERR_PARSE);
    CHECK(r.d.errors <= 21);
    CHECK_CONTAINS(r.all, "too many errors");
    pt_free(&r);
}

/* Random bytes and random token soup: any result is fine, a crash is not. */
TEST(parser_garbage_never_crashes)
{
    static const char *const words[] = {
        "sphere", "{", "}", "<", ">", ",", "1", "0.5", "#declare", "#if", "#end", "#else",
        "#while", "#macro", "M", "(", ")", "A", "=", ";", "pigment", "rgb", "texture",
        "union", "mesh2", "vertex_vectors", "face_indices", "\"s\"", "/*", "*/", "//",
        "#include", "camera", "look_at", "+", "-", "*", "/", "[", "]", "array", "#switch",
        "#case", "#break", "#for", "object", "x", "light_source", "finish", "reflection",
        "#local", "#undef", "?", ":", "!", "\n", "#", ".", "red", "#version", "#debug"
    };
    unsigned seed = 12345;
    char text[600];
    for (int iter = 0; iter < 400; iter++) {
        size_t n = 0;
        if (iter % 2) {
            int len = (int)((seed = seed * 1103515245u + 12345u) >> 16) % 500;
            for (int i = 0; i < len; i++) {
                seed = seed * 1103515245u + 12345u;
                char c = (char)(seed >> 16);
                text[n++] = c ? c : ' ';
            }
        } else {
            for (int i = 0; i < 80 && n < 500; i++) {
                seed = seed * 1103515245u + 12345u;
                const char *w = words[(seed >> 16) % (sizeof words / sizeof words[0])];
                size_t l = strlen(w);
                memcpy(text + n, w, l);
                n += l;
                text[n++] = ' ';
            }
        }
        text[n] = '\0';
        pt_result r;
        pt_parse(&r, text);
        CHECK(r.st == LUZ_OK || r.st == LUZ_ERR_PARSE);
        pt_free(&r);
    }
}
