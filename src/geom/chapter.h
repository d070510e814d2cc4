/* SPDX-License-Identifier: MIT */
/*
 * chapter.h - the illumination chapter's tonalization of meshes (issue 5),
 * luz-only, chosen per mesh:
 *
 *  - flat     one colour per triangle: the local model evaluated once, at the
 *             triangle's centroid with its face normal (shadows too: a triangle
 *             is lit or shadowed as a whole, from its centroid).
 *  - gouraud  the local model evaluated at the three vertices with their
 *             normals, the colours interpolated across the triangle with the
 *             hit's barycentric weights; shadows are tested from the vertices
 *             and interpolated with the colours, so a shadow edge or a
 *             highlight inside a large triangle is lost or smeared, as the
 *             chapter shows.
 *  - phong    normals interpolated and the model evaluated per pixel, with
 *             per-pixel shadows: POV-Ray's smooth mesh.
 * Reflection and refraction always use the per-pixel normal: tonalization
 * only concerns the local model.
 *
 * A gouraud or phong mesh without normals gets computed vertex normals:
 * vertices at the same position are welded, and each corner's normal is the
 * sum of the face normals of the triangles around that vertex weighted by
 * their angles at it, taking only faces whose normal lies within the crease
 * angle of the corner's own face (default 60 degrees), so box edges and a
 * cylinder's rim stay sharp.
 */
#ifndef LZ_GEOM_CHAPTER_H
#define LZ_GEOM_CHAPTER_H

#include "scene/scene.h"

enum { LZ_TONAL_POV = 0, LZ_TONAL_FLAT, LZ_TONAL_GOURAUD, LZ_TONAL_PHONG };

#define LZ_CHAPTER_CREASE_DEFAULT 60.0

/*
 * Replaces the mesh's normals by computed per-corner ones (3 per triangle,
 * ntris_idx pointing at them) and recomputes flat[].  crease_deg: the
 * crease angle in degrees.  Returns 0 on out of memory (mesh unchanged).
 */
int lz_chapter_mesh_normals(lz_mesh *m, double crease_deg);

/* 1 if the object is a mesh whose local model is tonalized (flat or gouraud). */
static inline int lz_chapter_tonal(const lz_object *o)
{
    return o->shape == LZ_SHAPE_MESH && o->u.mesh.mesh &&
           (o->u.mesh.mesh->tonal == LZ_TONAL_FLAT || o->u.mesh.mesh->tonal == LZ_TONAL_GOURAUD);
}

#endif
