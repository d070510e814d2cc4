LIB_SRC += src/base/diag.c
