LIB_SRC += src/trace/render.c src/trace/raytree.c src/trace/explain.c src/trace/containers.c \
           src/trace/aov.c
TEST_SRC += tests/unit/test_trace.c
LIB_SRC += src/trace/chapter.c # chapter branch (issue 5)
