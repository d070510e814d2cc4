LIB_SRC += src/bvh/bvh.c
