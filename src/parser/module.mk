LIB_SRC += src/parser/parser.c src/parser/scan.c src/parser/keywords.c src/parser/symtab.c \
           src/parser/directive.c src/parser/expr.c src/parser/values.c src/parser/texture.c \
           src/parser/object.c src/parser/mesh.c src/parser/items.c
TEST_SRC += tests/unit/test_parser.c tests/unit/parser_directives.c tests/unit/parser_errors.c
LIB_SRC += src/parser/chapter.c # chapter branch (issue 5)
