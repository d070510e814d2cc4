LIB_SRC += src/light/light.c src/light/shadow.c
TEST_SRC += tests/unit/test_light.c
LIB_SRC += src/light/chapter.c # chapter branch (issue 5)
