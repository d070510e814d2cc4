LIB_SRC += src/bvh/build.c src/bvh/bvh.c src/bvh/mesh_accel.c
TEST_SRC += tests/unit/test_bvh.c
