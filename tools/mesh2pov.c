/* SPDX-License-Identifier: MIT */
/*
 * mesh2pov.c - writes an OBJ or PLY mesh as a POV-Ray `mesh2` include, so
 * POV-Ray can render the same mesh as luz for the cross-check (issue 4).
 *
 *   mesh2pov [-n Name] [-o out.inc] [--z-up] [--scene scene.pov] model.{obj,ply}
 *
 * The include declares `#declare Name = mesh2 { ... }` (default name: Mesh)
 * and, after it, Name_Min and Name_Max, the mesh's bounding box, for
 * framing.  Coordinates are written with 9 significant digits, which gives
 * back exactly the float luz read (POV-Ray also stores mesh vertices as
 * float).  Per-vertex normals (PLY nx ny nz) are written as normal_vectors
 * of the same count, without normal_indices (POV-Ray then takes the face
 * indices; povray-semantics.md, mesh2); OBJ per-corner normals also get
 * normal_indices.  --z-up rotates (x,y,z) -> (x,z,-y), as for San Miguel.
 *
 * --scene also writes a scene that includes the mesh and frames it the way
 * `luz model.ply` should (suggested to the lead): the camera looks at the
 * box's centre from above and in front, direction (0.4, 0.5, -1), far enough
 * for the bounding sphere to fill a 45-degree horizontal field of view;
 * one white point light above, behind and to the right of the camera; a
 * grey plane under the box; AA off.  All numbers are written out, so
 * POV-Ray and luz read the same scene.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/diag.h"
#include "meshio/meshio.h"

static void usage(void)
{
    fprintf(stderr, "usage: mesh2pov [-n Name] [-o out.inc] [--z-up] [--scene scene.pov] model.obj|model.ply\n");
}

int main(int argc, char **argv)
{
    const char *in = NULL, *out = NULL, *name = "Mesh", *scene = NULL;
    int zup = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-n") == 0 && i + 1 < argc)
            name = argv[++i];
        else if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
            out = argv[++i];
        else if (strcmp(argv[i], "--z-up") == 0)
            zup = 1;
        else if (strcmp(argv[i], "--scene") == 0 && i + 1 < argc)
            scene = argv[++i];
        else if (argv[i][0] == '-' || in) {
            usage();
            return 2;
        } else
            in = argv[i];
    }
    if (!in) {
        usage();
        return 2;
    }
    lz_mesh m;
    memset(&m, 0, sizeof m);
    lz_diag_list d;
    lz_diag_init(&d);
    int ok = lz_mesh_load(in, &m, &d);
    for (size_t i = 0; i < d.count; i++) {
        char buf[1200];
        lz_diag_format(&d.items[i], buf, sizeof buf);
        fprintf(stderr, "%s\n", buf);
    }
    lz_diag_free(&d);
    if (!ok)
        return 1;
    if (zup)
        for (uint32_t i = 0; i < m.nverts; i++) {
            float y = m.verts[3 * i + 1];
            m.verts[3 * i + 1] = m.verts[3 * i + 2];
            m.verts[3 * i + 2] = -y;
            if (m.normals && i < m.nnormals) {
                float ny = m.normals[3 * i + 1];
                m.normals[3 * i + 1] = m.normals[3 * i + 2];
                m.normals[3 * i + 2] = -ny;
            }
        }
    FILE *f = out ? fopen(out, "w") : stdout;
    if (!f) {
        perror(out);
        lz_mesh_arrays_free(&m);
        return 1;
    }
    static char iobuf[1 << 16];
    setvbuf(f, iobuf, _IOFBF, sizeof iobuf);
    float lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
    fprintf(f, "// %s: %u vertices, %u triangles; written by luz's mesh2pov\n", in, m.nverts, m.ntris);
    fprintf(f, "#declare %s = mesh2 {\n  vertex_vectors { %u", name, m.nverts);
    for (uint32_t i = 0; i < m.nverts; i++) {
        const float *v = &m.verts[3 * i];
        fprintf(f, ",\n    <%.9g, %.9g, %.9g>", v[0], v[1], v[2]);
        for (int k = 0; k < 3; k++) {
            if (i == 0 || v[k] < lo[k])
                lo[k] = v[k];
            if (i == 0 || v[k] > hi[k])
                hi[k] = v[k];
        }
    }
    fprintf(f, "\n  }\n");
    int per_vertex = m.normals && m.nnormals == m.nverts && m.ntris_idx &&
                     memcmp(m.ntris_idx, m.tris, 3 * sizeof(uint32_t) * m.ntris) == 0;
    if (m.normals) {
        fprintf(f, "  normal_vectors { %u", m.nnormals);
        for (uint32_t i = 0; i < m.nnormals; i++)
            fprintf(f, ",\n    <%.9g, %.9g, %.9g>", m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2]);
        fprintf(f, "\n  }\n");
    }
    fprintf(f, "  face_indices { %u", m.ntris);
    for (uint32_t i = 0; i < m.ntris; i++)
        fprintf(f, ",\n    <%u, %u, %u>", m.tris[3 * i], m.tris[3 * i + 1], m.tris[3 * i + 2]);
    fprintf(f, "\n  }\n");
    if (m.normals && !per_vertex) {
        fprintf(f, "  normal_indices { %u", m.ntris);
        for (uint32_t i = 0; i < m.ntris; i++)
            fprintf(f, ",\n    <%u, %u, %u>", m.ntris_idx[3 * i], m.ntris_idx[3 * i + 1], m.ntris_idx[3 * i + 2]);
        fprintf(f, "\n  }\n");
    }
    fprintf(f, "}\n#declare %s_Min = <%.9g, %.9g, %.9g>;\n#declare %s_Max = <%.9g, %.9g, %.9g>;\n", name, lo[0],
            lo[1], lo[2], name, hi[0], hi[1], hi[2]);
    int err = ferror(f);
    if (out)
        err |= fclose(f) != 0;
    lz_mesh_frame fr;
    int framed = lz_mesh_frame_compute(&m, 4.0 / 3.0, &fr);
    lz_mesh_arrays_free(&m);
    if (scene && !err && framed) {
        FILE *g = fopen(scene, "w");
        if (!g) {
            perror(scene);
            return 1;
        }
        fprintf(g, "// framed by luz's mesh2pov for %s\n#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n",
                in);
        fprintf(g, "#include \"%s\"\n", out ? out : "mesh.inc");
        fprintf(g, "camera { location <%.9g, %.9g, %.9g> look_at <%.9g, %.9g, %.9g> angle %g }\n",
                fr.location.x, fr.location.y, fr.location.z, fr.look_at.x, fr.look_at.y, fr.look_at.z, fr.angle_deg);
        fprintf(g, "light_source { <%.9g, %.9g, %.9g> color rgb 1 }\n", fr.light.x, fr.light.y, fr.light.z);
        fprintf(g, "plane { y, %.9g pigment { rgb 0.6 } }\n", fr.floor_y);
        fprintf(g, "object { %s pigment { rgb <0.9, 0.8, 0.7> } finish { phong 0.3 } }\n", name);
        err |= ferror(g);
        err |= fclose(g) != 0;
    }
    if (err) {
        fprintf(stderr, "mesh2pov: write error\n");
        return 1;
    }
    return 0;
}
