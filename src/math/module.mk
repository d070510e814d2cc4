LIB_SRC += src/math/xform.c
TEST_SRC += tests/unit/test_math.c
