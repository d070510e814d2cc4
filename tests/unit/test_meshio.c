/* SPDX-License-Identifier: MIT */
/*
 * test_meshio.c - the OBJ and PLY readers: the fixtures of
 * tests/unit/fixtures/mesh/ (written by hand, expected values worked out
 * from the files), binary PLY built byte by byte here, the error messages
 * for bad input, and the real models of ../shared/models when present
 * (counts and boxes from ../shared/models/README.md; skipped with a message
 * otherwise).
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness/test.h"
#include "meshio/meshio.h"

#define FIX "tests/unit/fixtures/mesh/"

/* The first error (or warning if want_warning) formatted, or "" */
static const char *first_msg(const lz_diag_list *d, int sev, char *buf, size_t n)
{
    buf[0] = 0;
    for (size_t i = 0; i < d->count; i++)
        if ((int)d->items[i].severity == sev) {
            lz_diag_format(&d->items[i], buf, n);
            break;
        }
    return buf;
}

static int load(const char *path, lz_mesh *m, lz_diag_list *d)
{
    memset(m, 0, sizeof *m);
    lz_diag_init(d);
    return lz_mesh_load(path, m, d);
}

static int tri_is(const lz_mesh *m, uint32_t t, uint32_t a, uint32_t b, uint32_t c)
{
    return m->tris[3 * t] == a && m->tris[3 * t + 1] == b && m->tris[3 * t + 2] == c;
}

TEST(meshio_obj_all_face_forms)
{
    lz_mesh m;
    lz_diag_list d;
    CHECK(load(FIX "forms.obj", &m, &d));
    CHECK_EQ(m.nverts, 5);
    CHECK_EQ(m.ntris, 5);
    CHECK(tri_is(&m, 0, 0, 1, 2));  /* f 1 2 3 */
    CHECK(tri_is(&m, 1, 0, 2, 3));  /* f v/vt */
    CHECK(tri_is(&m, 2, 0, 1, 4));  /* f v//vn */
    CHECK(tri_is(&m, 3, 0, 1, 2));  /* f v/vt/vn, negative, a quad fanned (0,1,2) */
    CHECK(tri_is(&m, 4, 0, 2, 3));  /*                                  and (0,2,3) */
    CHECK_NEAR(m.verts[3 * 4 + 2], 1.0, 0);
    /* Some corners have no normal: flat mesh, with a warning. */
    CHECK(m.normals == NULL && m.ntris_idx == NULL);
    CHECK(m.flat != NULL && m.flat[0] == 1);
    char buf[512];
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_WARNING, buf, sizeof buf), "normals are ignored");
    CHECK_EQ(d.errors, 0);
    lz_mesh_arrays_free(&m);
    lz_diag_free(&d);
}

TEST(meshio_obj_normals_and_big_polygon)
{
    /* Every corner has a normal: kept (normalised), with per-corner indices. */
    char src[4096];
    size_t n = 0;
    n += (size_t)snprintf(src + n, sizeof src - n, "vn 0 0 3\nvn 0 4 0\n");
    for (int i = 0; i < 70; i++)
        n += (size_t)snprintf(src + n, sizeof src - n, "v %d %d 0\n", i, i * i);
    n += (size_t)snprintf(src + n, sizeof src - n, "f");
    for (int i = 0; i < 70; i++)
        n += (size_t)snprintf(src + n, sizeof src - n, " %d//%d", i + 1, i < 35 ? 1 : -1);
    n += (size_t)snprintf(src + n, sizeof src - n, "\n");
    lz_mesh m;
    memset(&m, 0, sizeof m);
    lz_diag_list d;
    lz_diag_init(&d);
    CHECK(lz_mesh_load_obj_mem("mem.obj", src, n, &m, &d));
    CHECK_EQ(m.ntris, 68);
    CHECK(tri_is(&m, 67, 0, 68, 69));
    CHECK_EQ(m.nnormals, 2);
    CHECK_NEAR(m.normals[2], 1.0, 0);
    CHECK_NEAR(m.normals[4], 1.0, 0);
    CHECK(m.ntris_idx != NULL);
    CHECK_EQ(m.ntris_idx[3 * 0 + 1], 0);  /* corner 2 of triangle 0: vertex 2, normal 1 */
    CHECK_EQ(m.ntris_idx[3 * 67 + 2], 1); /* vertex 70 uses the last normal */
    CHECK_EQ(m.flat[0], 1);
    CHECK_EQ(m.flat[33], 0); /* (0, 34, 35): normals 0, 0, 1 */
    lz_mesh_arrays_free(&m);
    lz_diag_free(&d);
}

TEST(meshio_obj_errors)
{
    lz_mesh m;
    lz_diag_list d;
    char buf[512];
    CHECK(!load(FIX "bad_index.obj", &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, buf, sizeof buf),
                   "bad_index.obj:5:1: error: index out of range: 4 (the file has 3 vertices)");
    CHECK(m.verts == NULL && m.tris == NULL);
    lz_diag_free(&d);
    CHECK(!load(FIX "bad_nan.obj", &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, buf, sizeof buf), "bad_nan.obj:2:");
    CHECK_CONTAINS(buf, "NaN in a vertex");
    lz_diag_free(&d);
    CHECK(!load(FIX "short_vertex.obj", &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, buf, sizeof buf), "short_vertex.obj:2:");
    CHECK_CONTAINS(buf, "needs 3 coordinates");
    lz_diag_free(&d);
    /* A negative index reaching before the first vertex; a face of two corners. */
    const char *a = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n";
    memset(&m, 0, sizeof m);
    lz_diag_init(&d);
    CHECK(!lz_mesh_load_obj_mem("neg.obj", a, strlen(a), &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, buf, sizeof buf), "neg.obj:4:");
    CHECK_CONTAINS(buf, "index out of range: -4 (3 vertices so far)");
    lz_diag_free(&d);
    const char *b = "v 0 0 0\nv 1 0 0\nf 1 2\n";
    lz_diag_init(&d);
    CHECK(!lz_mesh_load_obj_mem("two.obj", b, strlen(b), &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, buf, sizeof buf), "two.obj:3:");
    CHECK_CONTAINS(buf, "at least 3 vertices");
    lz_diag_free(&d);
    const char *c = "v 0 0 0\nv 1 0 0\nv 1 1e39 0\nf 1 2 3\n";
    lz_diag_init(&d);
    CHECK(!lz_mesh_load_obj_mem("big.obj", c, strlen(c), &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, buf, sizeof buf), "big.obj:3:");
    lz_diag_free(&d);
}

TEST(meshio_numbers)
{
    /* Values a float keeps exactly, and the double rounding of a long form. */
    const char *a = "v 0.5 -1.25e2 3E-1\nv +7 .25 -0\nv 0.1000000000000000055511151231257827 1e-300 123456789012345678\n";
    lz_mesh m;
    memset(&m, 0, sizeof m);
    lz_diag_list d;
    lz_diag_init(&d);
    CHECK(lz_mesh_load_obj_mem("n.obj", a, strlen(a), &m, &d));
    CHECK_EQ(m.nverts, 3);
    CHECK_NEAR(m.verts[0], 0.5, 0);
    CHECK_NEAR(m.verts[1], -125.0, 0);
    CHECK(m.verts[2] == (float)0.3);
    CHECK_NEAR(m.verts[3], 7.0, 0);
    CHECK_NEAR(m.verts[4], 0.25, 0);
    CHECK(m.verts[6] == (float)0.1);
    CHECK(m.verts[7] == 0.0f);
    CHECK(m.verts[8] == (float)123456789012345678.0);
    lz_mesh_arrays_free(&m);
    lz_diag_free(&d);
}

TEST(meshio_ply_ascii_normals_extra_properties)
{
    lz_mesh m;
    lz_diag_list d;
    CHECK(load(FIX "quad_normals.ply", &m, &d));
    CHECK_EQ(d.errors, 0);
    CHECK_EQ(m.nverts, 4);
    CHECK_EQ(m.ntris, 2);
    CHECK(tri_is(&m, 0, 0, 1, 2));
    CHECK(tri_is(&m, 1, 0, 2, 3));
    CHECK_NEAR(m.verts[3 * 2 + 0], 1.0, 0);
    CHECK_NEAR(m.verts[3 * 2 + 1], 1.0, 0);
    CHECK_EQ(m.nnormals, 4);
    CHECK_NEAR(m.normals[2], 1.0, 0); /* (0,0,2) normalised */
    CHECK(m.ntris_idx != NULL && m.ntris_idx[5] == 3);
    CHECK_EQ(m.flat[0], 1);
    lz_mesh_arrays_free(&m);
    lz_diag_free(&d);
}

TEST(meshio_ply_binary_le_file)
{
    lz_mesh m;
    lz_diag_list d;
    CHECK(load(FIX "tri_le.ply", &m, &d));
    CHECK_EQ(m.nverts, 3);
    CHECK_EQ(m.ntris, 1);
    CHECK(tri_is(&m, 0, 0, 1, 2));
    CHECK_NEAR(m.verts[3], 2.0, 0);
    CHECK_NEAR(m.verts[7], 4.0, 0);
    CHECK_NEAR(m.verts[8], 0.5, 0);
    CHECK(m.normals == NULL);
    lz_mesh_arrays_free(&m);
    lz_diag_free(&d);
}

static size_t put_be(unsigned char *p, uint64_t v, int n)
{
    for (int i = 0; i < n; i++)
        p[i] = (unsigned char)(v >> (8 * (n - 1 - i)));
    return (size_t)n;
}

static size_t put_be_double(unsigned char *p, double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return put_be(p, u, 8);
}

/* A big-endian PLY: double x y z, a skipped int, a ushort/short index list. */
static size_t make_be(unsigned char *buf, int nverts_claimed, int cut)
{
    char hdr[512];
    int hl = snprintf(hdr, sizeof hdr,
                      "ply\nformat binary_big_endian 1.0\nelement vertex %d\nproperty double x\n"
                      "property double y\nproperty double z\nelement face 2\nproperty int flags\n"
                      "property list ushort short vertex_indices\nend_header\n",
                      nverts_claimed);
    memcpy(buf, hdr, (size_t)hl);
    size_t n = (size_t)hl;
    const double v[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 2, 0 }, { 0, 2, -3 } };
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++)
            n += put_be_double(buf + n, v[i][k]);
    n += put_be(buf + n, 0xDEADBEEF, 4);
    n += put_be(buf + n, 4, 2); /* a quad */
    for (int k = 0; k < 4; k++)
        n += put_be(buf + n, (uint64_t)k, 2);
    n += put_be(buf + n, 7, 4);
    n += put_be(buf + n, 3, 2);
    n += put_be(buf + n, 3, 2);
    n += put_be(buf + n, 2, 2);
    n += put_be(buf + n, 1, 2);
    return n - (size_t)cut;
}

TEST(meshio_ply_binary_be_any_types)
{
    unsigned char buf[1024];
    size_t n = make_be(buf, 4, 0);
    lz_mesh m;
    memset(&m, 0, sizeof m);
    lz_diag_list d;
    lz_diag_init(&d);
    CHECK(lz_mesh_load_ply_mem("be.ply", (const char *)buf, n, &m, &d));
    CHECK_EQ(m.nverts, 4);
    CHECK_EQ(m.ntris, 3);
    CHECK(tri_is(&m, 0, 0, 1, 2));
    CHECK(tri_is(&m, 1, 0, 2, 3));
    CHECK(tri_is(&m, 2, 3, 2, 1));
    CHECK_NEAR(m.verts[3 * 3 + 2], -3.0, 0);
    CHECK_NEAR(m.verts[3 * 2 + 1], 2.0, 0);
    lz_mesh_arrays_free(&m);
    lz_diag_free(&d);
}

TEST(meshio_ply_binary_errors)
{
    unsigned char buf[1024];
    char msg[512];
    lz_mesh m;
    memset(&m, 0, sizeof m);
    lz_diag_list d;
    /* Cut inside the last face's list: an end of file with a byte offset and the face. */
    size_t n = make_be(buf, 4, 3);
    lz_diag_init(&d);
    CHECK(!lz_mesh_load_ply_mem("cut.ply", (const char *)buf, n, &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, msg, sizeof msg), "cut.ply: error: unexpected end of file");
    CHECK_CONTAINS(msg, "byte offset");
    CHECK_CONTAINS(msg, "face 1)");
    CHECK(m.verts == NULL);
    lz_diag_free(&d);
    /* The header claims a million vertices of 24 bytes: refused before any allocation. */
    n = make_be(buf, 1000000, 0);
    lz_diag_init(&d);
    CHECK(!lz_mesh_load_ply_mem("claims.ply", (const char *)buf, n, &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, msg, sizeof msg), "claims.ply:3:1: error: the header claims 1000000 'vertex' elements");
    lz_diag_free(&d);
    /* A NaN coordinate in a float file, found by the fast path. */
    const char hdr[] = "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    memcpy(buf, hdr, sizeof hdr - 1);
    n = sizeof hdr - 1;
    float f[6] = { 0, 1, 2, 3, NAN, 5 };
    memcpy(buf + n, f, sizeof f);
    n += sizeof f;
    lz_diag_init(&d);
    CHECK(!lz_mesh_load_ply_mem("nanb.ply", (const char *)buf, n, &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, msg, sizeof msg), "NaN");
    CHECK_CONTAINS(msg, "vertex 1)");
    lz_diag_free(&d);
}

TEST(meshio_ply_ascii_errors)
{
    lz_mesh m;
    lz_diag_list d;
    char buf[512];
    CHECK(!load(FIX "claims_too_many.ply", &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, buf, sizeof buf),
                   "claims_too_many.ply:3:1: error: the header claims 100000000 'vertex' elements");
    lz_diag_free(&d);
    CHECK(!load(FIX "truncated.ply", &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, buf, sizeof buf), "truncated.ply:");
    CHECK_CONTAINS(buf, "unexpected end of file");
    CHECK_CONTAINS(buf, "(face 1)");
    lz_diag_free(&d);
    CHECK(!load(FIX "nan.ply", &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, buf, sizeof buf), "nan.ply:11:");
    CHECK_CONTAINS(buf, "NaN");
    lz_diag_free(&d);
    CHECK(!load(FIX "bad_index.ply", &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, buf, sizeof buf), "bad_index.ply:13:");
    CHECK_CONTAINS(buf, "vertex index out of range: 3 (the file has 3 vertices)");
    lz_diag_free(&d);
    /* Header problems. */
    const char *h1 = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n";
    lz_diag_init(&d);
    CHECK(!lz_mesh_load_ply_mem("noz.ply", h1, strlen(h1), &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, buf, sizeof buf), "noz.ply:3:1: error: the vertex element has no x, y and z");
    lz_diag_free(&d);
    const char *h2 = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n";
    lz_diag_init(&d);
    CHECK(!lz_mesh_load_ply_mem("eof.ply", h2, strlen(h2), &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, buf, sizeof buf), "unexpected end of file in the PLY header");
    lz_diag_free(&d);
    CHECK(!load(FIX "does_not_exist.ply", &m, &d));
    CHECK_CONTAINS(first_msg(&d, LUZ_SEVERITY_ERROR, buf, sizeof buf), "does_not_exist.ply: error: cannot open");
    lz_diag_free(&d);
}

/* ---- the real models, when ../shared/models is there ---- */

typedef struct model {
    const char *file;
    uint32_t nverts, ntris;
    float lo[3], hi[3]; /* README.md, rounded there to 6 digits */
} model;

TEST(meshio_shared_models)
{
    static const model models[] = {
        { "bun_zipper.ply", 35947, 69451, { -0.0946899f, 0.0329874f, -0.0618736f }, { 0.0610091f, 0.187321f, 0.0587997f } },
        { "stanford-bunny.obj", 35947, 69451, { -0.09469f, 0.032987f, -0.061874f }, { 0.061009f, 0.187321f, 0.0588f } },
        { "dragon_vrip_res2.ply", 100250, 202520, { -0.108188f, 0.0527392f, -0.0503454f }, { 0.0964062f, 0.197139f, 0.0411367f } },
        { "san-miguel-architecture.ply", 529840, 1012685, { -37.9736f, -36.9363f, -0.381559f }, { 46.7744f, 36.9507f, 53.5196f } },
        { "sponza.obj", 39999, 66454, { -17.4028f, -0.906689f, -7.79851f }, { 17.4172f, 15.6533f, 7.80149f } },
        { "teapot.obj", 3644, 6320, { -3, 0, -2 }, { 3.434f, 3.15f, 2 } },
        { "spot_triangulated.obj", 2930, 5856, { -0.471552f, -0.736784f, -0.668909f }, { 0.471552f, 0.953646f, 1.049f } },
        { "suzanne.obj", 507, 968, { -3.86125f, 0.267311f, 3.25233f }, { -1.12688f, 2.23606f, 4.95545f } },
    };
    const char *dir = getenv("LUZ_MODELS");
    if (!dir)
        dir = "../shared/models";
    int found = 0;
    for (size_t i = 0; i < sizeof models / sizeof models[0]; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", dir, models[i].file);
        FILE *f = fopen(path, "rb");
        if (!f) {
            printf("    skipped: %s not found\n", path);
            continue;
        }
        fclose(f);
        found++;
        lz_mesh m;
        lz_diag_list d;
        CHECK(load(path, &m, &d));
        CHECK_EQ(d.errors, 0);
        CHECK_EQ(m.nverts, models[i].nverts);
        CHECK_EQ(m.ntris, models[i].ntris);
        float lo[3] = { HUGE_VALF, HUGE_VALF, HUGE_VALF }, hi[3] = { -HUGE_VALF, -HUGE_VALF, -HUGE_VALF };
        for (uint32_t v = 0; v < m.nverts; v++)
            for (int k = 0; k < 3; k++) {
                float x = m.verts[3 * v + k];
                lo[k] = x < lo[k] ? x : lo[k];
                hi[k] = x > hi[k] ? x : hi[k];
            }
        for (int k = 0; k < 3; k++) {
            CHECK_NEAR(lo[k], models[i].lo[k], 1e-5 * (1 + fabs(models[i].lo[k])));
            CHECK_NEAR(hi[k], models[i].hi[k], 1e-5 * (1 + fabs(models[i].hi[k])));
        }
        if (strcmp(models[i].file, "sponza.obj") == 0)
            CHECK_EQ(m.nnormals, 39999);
        lz_mesh_arrays_free(&m);
        lz_diag_free(&d);
    }
    if (!found)
        printf("    skipped: no models in %s (set LUZ_MODELS)\n", dir);
}

TEST(meshio_frame_unit_cube)
{
    /* The unit cube: centre 0.5, radius sqrt(3)/2; vertical half-angle atan(tan 22.5 deg * 3/4);
     * distance r / sin(that) * 1.05 = 3.06507143 along (0.4, 0.5, -1) / |(0.4, 0.5, -1)|. */
    float v[24];
    for (int i = 0; i < 8; i++) {
        v[3 * i] = (float)(i & 1);
        v[3 * i + 1] = (float)((i >> 1) & 1);
        v[3 * i + 2] = (float)((i >> 2) & 1);
    }
    lz_mesh m;
    memset(&m, 0, sizeof m);
    m.nverts = 8;
    m.verts = v;
    lz_mesh_frame f;
    CHECK(lz_mesh_frame_compute(&m, 4.0 / 3.0, &f));
    CHECK_NEAR(f.location.x, 1.532502317322732, 1e-12);
    CHECK_NEAR(f.location.y, 1.7906278966534146, 1e-12);
    CHECK_NEAR(f.location.z, -2.081255793306829, 1e-12);
    CHECK_NEAR(f.look_at.x, 0.5, 0);
    CHECK_NEAR(f.look_at.z, 0.5, 0);
    CHECK_NEAR(f.floor_y, 0.0, 0);
    CHECK_NEAR(f.angle_deg, 45.0, 0);
    CHECK(f.light.y > f.location.y);
    m.nverts = 0;
    CHECK(!lz_mesh_frame_compute(&m, 4.0 / 3.0, &f));
}
