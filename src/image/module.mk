LIB_SRC += src/image/write.c
