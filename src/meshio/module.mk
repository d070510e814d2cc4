LIB_SRC += src/meshio/meshio.c src/meshio/ply.c src/meshio/obj.c
TEST_SRC += tests/unit/test_meshio.c
