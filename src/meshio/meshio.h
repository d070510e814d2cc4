/* SPDX-License-Identifier: MIT */
/*
 * meshio.h - loading triangle meshes from Wavefront OBJ and PLY files into
 * the plain arrays of an lz_mesh (scene/scene.h).
 *
 * OBJ: v, vn and f in all four forms (v, v/vt, v//vn, v/vt/vn), polygons
 * fanned as (0,k,k+1), negative (relative) indices; vt, g, o, s, usemtl,
 * mtllib are accepted and ignored.  PLY: ascii, binary_little_endian and
 * binary_big_endian; the vertex element's x y z and optional nx ny nz; the
 * face element's vertex_indices (or vertex_index) list of any count and item
 * type; every other property and element skipped.
 *
 * All vertices of the file are kept, referenced or not, in file order, and
 * triangles come in file order (issue 4 and bench/RAYS.md depend on both).
 * Per-vertex normals give normals = one per vertex and ntris_idx = tris; a
 * file without normals gives normals = ntris_idx = NULL.  flat[] is filled.
 *
 * Errors (truncated file, an index out of range, a header that claims more
 * elements than the file can hold, NaN or infinite numbers, malformed
 * lines) are reported as "file:line:col: error: ..." in the diagnostics list;
 * for binary PLY the message gives the byte offset and the element index.
 * Counts from a file are checked against the file's size before anything
 * is allocated from them.  Nothing is printed.
 */
#ifndef LZ_MESHIO_MESHIO_H
#define LZ_MESHIO_MESHIO_H

#include <stddef.h>

#include "base/diag.h"
#include "scene/scene.h"

/*
 * Loads path (OBJ or PLY, told apart by the content: a PLY starts with
 * "ply\n"; anything else is read as OBJ) into *m, whose array fields are
 * overwritten (accel and refcount are not touched).  Returns 1, or 0 with
 * errors in *diag and *m's arrays left NULL.  The arrays are malloc'ed:
 * free them with lz_mesh_arrays_free, or hand them to a scene.
 */
int lz_mesh_load(const char *path, lz_mesh *m, lz_diag_list *diag);

/* The same from a buffer; name is used in messages. */
int lz_mesh_load_ply_mem(const char *name, const char *buf, size_t len, lz_mesh *m,
                         lz_diag_list *diag);
int lz_mesh_load_obj_mem(const char *name, const char *buf, size_t len, lz_mesh *m,
                         lz_diag_list *diag);

/* Frees the arrays of *m (not m->accel) and sets them to NULL. */
void lz_mesh_arrays_free(lz_mesh *m);

/* Bytes held by the mesh's arrays (vertices, normals, indices, flags). */
size_t lz_mesh_arrays_bytes(const lz_mesh *m);

/*
 * Automatic framing of a mesh, for `luz model.ply` and mesh2pov --scene:
 * the camera looks at the centre of the vertices' box from direction
 * (0.4, 0.5, -1) (above, in front, to the right; POV-Ray's left-handed
 * axes, y up), at the distance where the bounding sphere fits a horizontal
 * field of view of angle_deg = 45 with the given aspect (width/height);
 * one white point light above, right and behind the camera; a floor plane
 * y = the box's lowest y.  Returns 0 for a mesh without vertices.
 */
typedef struct lz_mesh_frame {
    lz_vec3 location, look_at, light;
    double angle_deg;
    double floor_y;
    lz_vec3 lo, hi; /* the box */
} lz_mesh_frame;

int lz_mesh_frame_compute(const lz_mesh *m, double aspect, lz_mesh_frame *f);

#endif
