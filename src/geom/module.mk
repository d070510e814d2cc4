LIB_SRC += src/geom/geom.c src/geom/sphere.c src/geom/plane.c src/geom/box.c \
           src/geom/cone.c src/geom/disc.c src/geom/triangle.c src/geom/mesh.c
TEST_SRC += tests/unit/test_geom.c
LIB_SRC += src/geom/chapter.c # chapter branch (issue 5)
LIB_SRC += src/geom/torus.c src/geom/iso.c # chapter branch (issue 5)
