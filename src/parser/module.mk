LIB_SRC += src/parser/parser.c
