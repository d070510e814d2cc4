LIB_SRC += src/trace/render.c
