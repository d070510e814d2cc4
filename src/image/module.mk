LIB_SRC += src/image/write.c src/image/checksum.c src/image/deflate.c src/image/inflate.c \
	src/image/png.c src/image/pnm.c src/image/diff.c
TEST_SRC += tests/unit/test_image.c
