LIB_SRC += src/geom/geom.c
