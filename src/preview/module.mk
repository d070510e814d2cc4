# src/preview: the optional GL previews (OSMesa offscreen, GLFW window).
# Included by the "optional GL preview" block at the end of the Makefile,
# which detects the libraries, adds these files and gives ONLY them the
# GL/OSMesa/GLFW flags and LUZ_HAVE_OSMESA / LUZ_HAVE_GLFW.
LZ_PREVIEW_SRC := src/preview/gldraw.c src/preview/osmesa.c src/preview/glfw.c \
	src/preview/none.c src/preview/orbit.c src/preview/support.c
LZ_PREVIEW_TEST_SRC := tests/unit/test_preview.c
