LIB_SRC += src/shade/pigment.c src/shade/finish.c
TEST_SRC += tests/unit/test_shade.c
