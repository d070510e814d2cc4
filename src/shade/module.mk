LIB_SRC += src/shade/pigment.c src/shade/finish.c
TEST_SRC += tests/unit/test_shade.c
LIB_SRC += src/shade/chapter.c # chapter branch (issue 5)
TEST_SRC += tests/unit/test_chapter.c # chapter branch (issue 5)
