/* SPDX-License-Identifier: MIT */
/*
 * gldraw.h - the fixed-function GL rasteriser shared by the OSMesa and GLFW
 * previews (private to src/preview/).
 *
 * Every GL entry point is called through a table loaded from the current
 * context's loader (OSMesaGetProcAddress or glfwGetProcAddress) instead of
 * being linked: libOSMesa and the system libGL (glvnd) both export the gl*
 * symbols with different dispatch, so a process holding both (the window
 * test, or `luz --window` drawing a preview) would otherwise send calls to
 * the wrong context.  luz therefore never links -lGL; GLFW opens it itself.
 */
#ifndef LZ_PREVIEW_GLDRAW_H
#define LZ_PREVIEW_GLDRAW_H

#include <GL/gl.h>
#include <stddef.h>

#include "scene/scene.h"

#ifndef APIENTRY
#define APIENTRY
#endif

/* X(return, name, parameters) for each GL 1.1 entry point luz uses. */
#define LZ_GL_FUNCS(X)                                                                 \
    X(void, Begin, (GLenum))                                                           \
    X(void, End, (void))                                                               \
    X(void, Vertex3d, (GLdouble, GLdouble, GLdouble))                                  \
    X(void, Normal3d, (GLdouble, GLdouble, GLdouble))                                  \
    X(void, Vertex2f, (GLfloat, GLfloat))                                              \
    X(void, TexCoord2f, (GLfloat, GLfloat))                                            \
    X(void, Color3f, (GLfloat, GLfloat, GLfloat))                                      \
    X(void, Clear, (GLbitfield))                                                       \
    X(void, ClearColor, (GLfloat, GLfloat, GLfloat, GLfloat))                          \
    X(void, ClearDepth, (GLdouble))                                                    \
    X(void, Enable, (GLenum))                                                          \
    X(void, Disable, (GLenum))                                                         \
    X(void, DepthFunc, (GLenum))                                                       \
    X(void, DepthMask, (GLboolean))                                                    \
    X(void, ShadeModel, (GLenum))                                                      \
    X(void, MatrixMode, (GLenum))                                                      \
    X(void, LoadMatrixd, (const GLdouble *))                                           \
    X(void, LoadIdentity, (void))                                                      \
    X(void, Lightfv, (GLenum, GLenum, const GLfloat *))                                \
    X(void, Lightf, (GLenum, GLenum, GLfloat))                                         \
    X(void, LightModelfv, (GLenum, const GLfloat *))                                   \
    X(void, LightModeli, (GLenum, GLint))                                              \
    X(void, Materialfv, (GLenum, GLenum, const GLfloat *))                             \
    X(void, Materialf, (GLenum, GLenum, GLfloat))                                      \
    X(void, Viewport, (GLint, GLint, GLsizei, GLsizei))                                \
    X(void, Finish, (void))                                                            \
    X(void, ReadPixels, (GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, GLvoid *))    \
    X(void, PixelStorei, (GLenum, GLint))                                              \
    X(GLenum, GetError, (void))                                                        \
    X(void, GenTextures, (GLsizei, GLuint *))                                          \
    X(void, DeleteTextures, (GLsizei, const GLuint *))                                 \
    X(void, BindTexture, (GLenum, GLuint))                                             \
    X(void, TexImage2D, (GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, \
                         const GLvoid *))                                              \
    X(void, TexSubImage2D, (GLenum, GLint, GLint, GLint, GLsizei, GLsizei, GLenum,      \
                            GLenum, const GLvoid *))                                   \
    X(void, TexParameteri, (GLenum, GLenum, GLint))                                    \
    X(void, TexEnvi, (GLenum, GLenum, GLint))                                          \
    X(void, TexCoord3d, (GLdouble, GLdouble, GLdouble))                                \
    X(void, BlendFunc, (GLenum, GLenum))

typedef struct lz_gl {
#define LZ_GL_FIELD(ret, name, args) ret(APIENTRY *name) args;
    LZ_GL_FUNCS(LZ_GL_FIELD)
#undef LZ_GL_FIELD
    /* GL 1.2, optional: checker pigments as a 2x2x2 3D texture (else per-triangle colours). */
    void(APIENTRY *TexImage3D)(GLenum, GLint, GLint, GLsizei, GLsizei, GLsizei, GLint, GLenum,
                               GLenum, const GLvoid *);
} lz_gl;

typedef void (*lz_gl_proc)(void);

/* Fills gl from getproc("glBegin") ...; returns 0 and names the missing entry point in err. */
int lz_gl_load(lz_gl *gl, lz_gl_proc (*getproc)(const char *name), char *err, size_t errsize);

/*
 * Draws s as seen by cam into the current context's w x h viewport
 * (bottom-up, as GL is): clears to the background, sets the projection, the
 * lights and the materials, and draws every object.  note receives a remark
 * about what could not be mapped (or "").  Returns 0 on out of memory.
 */
int lz_gl_draw_scene(const lz_gl *gl, const lz_scene *s, const lz_camera *cam, int w, int h,
                     char *note, size_t notesize);

/*
 * The camera as GL matrices (column-major, for glLoadMatrixd): a rigid
 * modelview (world -> eye, possibly mirrored) and a projection taking the
 * rest of POV-Ray's camera (section 1).  near is the near plane; the far
 * plane is at infinity.  Exposed for tests.
 */
void lz_gl_camera_matrices(const lz_camera *cam, double near, double modelview[16],
                           double projection[16]);

#endif
