LIB_SRC += src/image/write.c src/image/checksum.c src/image/deflate.c src/image/inflate.c \
	src/image/png.c src/image/pnm.c src/image/diff.c src/image/exr.c
TEST_SRC += tests/unit/test_image.c

# OpenEXR (issue 6): only exr.c sees OpenEXRCore's headers and the define;
# every other file asks lz_image_have_exr() at run time.  The top-level
# Makefile decides WITH_OPENEXR (pkg-config detection) and must also link
# LZ_EXR_LIBS into build/test/unit, build/test/embed and build/test/luz.
ifeq ($(WITH_OPENEXR),yes)
LZ_EXR_CPPFLAGS := -DLUZ_HAVE_OPENEXR $(shell $(PKG_CONFIG) --cflags OpenEXR)
LZ_EXR_LIBS := -lOpenEXRCore-3_1
build/obj/src/image/exr.o build/test/src/image/exr.o: LZ_CPPFLAGS += $(LZ_EXR_CPPFLAGS)
LZ_LIBS += $(LZ_EXR_LIBS)
endif
