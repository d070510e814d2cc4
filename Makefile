# luz - a C99 ray tracer for POV-Ray's scene language.

.DEFAULT_GOAL := all
# Non-recursive: each module lists its sources in src/<module>/module.mk.
# User variables (CC, CFLAGS, CPPFLAGS, LDFLAGS, PREFIX, DESTDIR) stay the user's;
# project flags are composed in front of them.

ifeq ($(origin CC),default)
CC = cc
endif
CFLAGS ?= -O2 -g
PREFIX ?= /usr/local
DESTDIR ?=
PKG_CONFIG ?= pkg-config
V ?= 0

LZ_WARN := -std=c99 -Wall -Wextra -pedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes
ifeq ($(WERROR),1)
LZ_WARN += -Werror
endif
LZ_CPPFLAGS := -Iinclude -Isrc -D_POSIX_C_SOURCE=200809L
LZ_CFLAGS := $(LZ_WARN) -fPIC -fvisibility=hidden -DLUZ_BUILDING_SHARED -pthread
LZ_LIBS := -lm -pthread

ALL_CFLAGS = $(LZ_CPPFLAGS) $(CPPFLAGS) $(LZ_CFLAGS) $(CFLAGS)

ifeq ($(V),1)
Q :=
else
Q := @
endif

# Optional libraries are tri-state: auto (default: use when pkg-config finds it),
# yes (stop if missing), no.  Only the files that use one see its flags.
WITH_OPENEXR ?= auto
ifeq ($(WITH_OPENEXR),auto)
WITH_OPENEXR := $(shell $(PKG_CONFIG) --exists OpenEXR 2>/dev/null && echo yes || echo no)
else ifeq ($(WITH_OPENEXR),yes)
ifneq ($(shell $(PKG_CONFIG) --exists OpenEXR 2>/dev/null && echo ok),ok)
$(error WITH_OPENEXR=yes but pkg-config cannot find OpenEXR: install libopenexr-dev)
endif
endif

# A changed setting rebuilds what depends on it.
SETTINGS := WITH_OPENEXR=$(WITH_OPENEXR)
SETTINGS_FILE := build/settings
$(shell mkdir -p build; [ "$$(cat $(SETTINGS_FILE) 2>/dev/null)" = "$(SETTINGS)" ] || echo "$(SETTINGS)" > $(SETTINGS_FILE))

LIB_SRC :=
TEST_SRC :=
include src/base/module.mk
include src/math/module.mk
include src/bvh/module.mk
include src/geom/module.mk
include src/scene/module.mk
include src/parser/module.mk
include src/shade/module.mk
include src/light/module.mk
include src/trace/module.mk
include src/image/module.mk
include src/meshio/module.mk
include src/api/module.mk
include tests/tests.mk

CLI_SRC := src/cli/main.c src/cli/progress.c

LIB_OBJ := $(LIB_SRC:%.c=build/obj/%.o)
CLI_OBJ := $(CLI_SRC:%.c=build/obj/%.o)

.PHONY: all clean install uninstall test unit crosscheck references run bench config tools fuzz
all: build/luz build/libluz.a build/libluz.so tools

build/obj/%.o: %.c
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(ALL_CFLAGS) -MMD -MP -c $< -o $@

build/libluz.a: $(LIB_OBJ)
	@$(if $(Q),echo "  AR      $@")
	$(Q)rm -f $@ && ar rcs $@ $^

build/libluz.so: $(LIB_OBJ) src/luz.map
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -shared -Wl,--version-script=src/luz.map -o $@ $(LIB_OBJ) $(LZ_LIBS)

build/luz: $(CLI_OBJ) build/libluz.a
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(CLI_OBJ) build/libluz.a $(LZ_LIBS)

# ---- tools ----
TOOLS := build/tools/imgdiff
tools: $(TOOLS)
build/tools/imgdiff: build/obj/tools/imgdiff.o build/libluz.a
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< build/libluz.a $(LZ_LIBS)

# ---- run the default scene ----
run: build/luz
	./build/luz -o luz.png

# ---- tests: own objects under build/test with sanitizers ----
SAN_FLAGS ?= -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
TEST_CFLAGS = $(LZ_CPPFLAGS) -Itests $(CPPFLAGS) $(LZ_WARN) -pthread $(SAN_FLAGS)
TEST_LIB_OBJ := $(LIB_SRC:%.c=build/test/%.o)
TEST_OBJ := $(TEST_SRC:%.c=build/test/%.o) build/test/tests/harness/runner.o build/test/registry.o

build/test/%.o: %.c
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC [t]  $<")
	$(Q)$(CC) $(TEST_CFLAGS) -MMD -MP -c $< -o $@

build/test/registry.c: $(TEST_SRC) tests/harness/registry.sh
	@mkdir -p $(dir $@)
	$(Q)sh tests/harness/registry.sh $(TEST_SRC) > $@.tmp && mv $@.tmp $@

build/test/registry.o: build/test/registry.c
	$(Q)$(CC) $(TEST_CFLAGS) -c $< -o $@

build/test/unit: $(TEST_OBJ) $(TEST_LIB_OBJ)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(TEST_CFLAGS) $(LDFLAGS) -o $@ $^ $(LZ_LIBS)

build/test/embed: tests/api/embed.c build/test/libluz-san.a
	@mkdir -p $(dir $@)
	$(Q)$(CC) -Iinclude $(LZ_WARN) $(SAN_FLAGS) -o $@ $< build/test/libluz-san.a $(LZ_LIBS)

build/test/libluz-san.a: $(TEST_LIB_OBJ)
	$(Q)rm -f $@ && ar rcs $@ $^

build/test/luz: $(CLI_SRC:%.c=build/test/%.o) build/test/libluz-san.a
	$(Q)$(CC) $(TEST_CFLAGS) -o $@ $^ $(LZ_LIBS)

T ?=
test: all build/test/unit build/test/embed build/test/luz
	@sh tests/run.sh "$(T)"

unit: build/test/unit
	@./build/test/unit $(T)

crosscheck: build/luz build/tools/imgdiff build/tools/mesh2pov
	@sh tools/crosscheck.sh

references: build/luz build/tools/imgdiff build/tools/mesh2pov
	@sh tools/crosscheck.sh --references

config:
	@echo "CC=$(CC) CFLAGS=$(CFLAGS) PREFIX=$(PREFIX)"
	@echo "$(SETTINGS)"

build/obj/src/image/exr.o build/test/src/image/exr.o: $(SETTINGS_FILE)

# ---- install ----
install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/lib $(DESTDIR)$(PREFIX)/include \
		$(DESTDIR)$(PREFIX)/lib/pkgconfig
	install -m 755 build/luz $(DESTDIR)$(PREFIX)/bin/luz
	install -m 644 build/libluz.a $(DESTDIR)$(PREFIX)/lib/libluz.a
	install -m 755 build/libluz.so $(DESTDIR)$(PREFIX)/lib/libluz.so
	install -m 644 include/luz.h $(DESTDIR)$(PREFIX)/include/luz.h
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@VERSION@|0.1.0|' -e 's|@LIBS_PRIVATE@|$(LZ_LIBS)|' src/luz.pc.in \
		> $(DESTDIR)$(PREFIX)/lib/pkgconfig/luz.pc

uninstall:
	rm -f $(DESTDIR)$(PREFIX)/bin/luz $(DESTDIR)$(PREFIX)/lib/libluz.a \
		$(DESTDIR)$(PREFIX)/lib/libluz.so $(DESTDIR)$(PREFIX)/include/luz.h \
		$(DESTDIR)$(PREFIX)/lib/pkgconfig/luz.pc

clean:
	rm -rf build

-include $(LIB_OBJ:.o=.d) $(CLI_OBJ:.o=.d) $(TEST_LIB_OBJ:.o=.d) $(TEST_OBJ:.o=.d)

# ---- the benchmark and the mesh tools ----
# `make bench`: luz's BVH on the RAYS.md ray sets, side by side with Embree when
# libembree-dev is installed (Embree is linked into the benchmark only, never into
# luz), then the mesh scenes rendered by luz and by POV-Ray (tools/bench/render.sh).
MODELS ?= ../shared/models
BENCH_ARGS ?=
EMBREE_LIBS := $(shell $(PKG_CONFIG) --libs embree3 2>/dev/null)
EMBREE_CFLAGS := $(shell $(PKG_CONFIG) --cflags embree3 2>/dev/null)
ifeq ($(EMBREE_LIBS),)
ifneq ($(wildcard /usr/include/embree3/rtcore.h),)
EMBREE_LIBS := -lembree3
endif
endif
ifneq ($(EMBREE_LIBS),)
BENCH_DEFS := -DLZ_BENCH_EMBREE $(EMBREE_CFLAGS)
endif

build/obj/tools/bench/bench.o: tools/bench/bench.c
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(LZ_CPPFLAGS) $(CPPFLAGS) $(BENCH_DEFS) -std=gnu99 -Wall -Wextra -pthread $(CFLAGS) -MMD -MP -c $< -o $@

build/tools/bench: build/obj/tools/bench/bench.o build/libluz.a
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(EMBREE_LIBS) $(LZ_LIBS)

build/tools/mesh2pov: build/obj/tools/mesh2pov.o build/libluz.a
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LZ_LIBS)

tools: build/tools/mesh2pov

bench: build/tools/bench build/tools/mesh2pov build/luz build/tools/imgdiff
	./build/tools/bench --models $(MODELS) $(BENCH_ARGS)
	sh tools/bench/render.sh $(MODELS)

-include build/obj/tools/bench/bench.d

# ---- the optional GL preview (OSMesa) and window (GLFW) ----
# The OSMesa preview (--preview-gl) and the GLFW window (--window) are
# optional.  WITH_OSMESA / WITH_GLFW = auto (use the library if pkg-config
# finds it), yes (stop if it is missing) or no.  Only the preview objects
# get the libraries' compile flags and LUZ_HAVE_OSMESA / LUZ_HAVE_GLFW (0/1);
# the rest of luz never changes with these options.  luz never links -lGL:
# GL calls go through a table from the context's loader (src/preview/gldraw.h),
# and GLFW opens libGL itself.
WITH_OSMESA ?= auto
WITH_GLFW ?= auto
lz_pc_have = $(shell $(PKG_CONFIG) --exists $(1) 2>/dev/null && echo 1 || echo 0)

ifeq ($(WITH_OSMESA),no)
LZ_HAVE_OSMESA := 0
else ifeq ($(WITH_OSMESA),auto)
LZ_HAVE_OSMESA := $(call lz_pc_have,osmesa)
else ifeq ($(WITH_OSMESA),yes)
LZ_HAVE_OSMESA := $(call lz_pc_have,osmesa)
ifeq ($(LZ_HAVE_OSMESA),0)
$(error WITH_OSMESA=yes but $(PKG_CONFIG) finds no osmesa: install the Debian package libosmesa6-dev)
endif
else
$(error WITH_OSMESA must be auto, yes or no, not '$(WITH_OSMESA)')
endif

ifeq ($(WITH_GLFW),no)
LZ_HAVE_GLFW := 0
else ifeq ($(WITH_GLFW),auto)
LZ_HAVE_GLFW := $(call lz_pc_have,glfw3 gl)
else ifeq ($(WITH_GLFW),yes)
LZ_HAVE_GLFW := $(call lz_pc_have,glfw3 gl)
ifeq ($(LZ_HAVE_GLFW),0)
$(error WITH_GLFW=yes but $(PKG_CONFIG) finds no glfw3 or gl: install the Debian packages libglfw3-dev and libgl-dev)
endif
else
$(error WITH_GLFW must be auto, yes or no, not '$(WITH_GLFW)')
endif

LZ_PREVIEW_CPPFLAGS := -DLUZ_HAVE_OSMESA=$(LZ_HAVE_OSMESA) -DLUZ_HAVE_GLFW=$(LZ_HAVE_GLFW)
LZ_PREVIEW_LIBS :=
ifeq ($(LZ_HAVE_OSMESA),1)
LZ_PREVIEW_CPPFLAGS += $(shell $(PKG_CONFIG) --cflags osmesa)
LZ_PREVIEW_LIBS += -ldl # libOSMesa itself is opened at run time (osmesa.c)
endif
ifeq ($(LZ_HAVE_GLFW),1)
LZ_PREVIEW_CPPFLAGS += $(shell $(PKG_CONFIG) --cflags glfw3 gl)
LZ_PREVIEW_LIBS += $(shell $(PKG_CONFIG) --libs glfw3)
endif

include src/preview/module.mk
LZ_PREVIEW_OBJ := $(LZ_PREVIEW_SRC:%.c=build/obj/%.o)
LZ_PREVIEW_TOBJ := $(LZ_PREVIEW_SRC:%.c=build/test/%.o)
LZ_PREVIEW_TEST_OBJ := $(LZ_PREVIEW_TEST_SRC:%.c=build/test/%.o)
LIB_SRC += $(LZ_PREVIEW_SRC)
TEST_SRC += $(LZ_PREVIEW_TEST_SRC)
LIB_OBJ += $(LZ_PREVIEW_OBJ)
TEST_LIB_OBJ += $(LZ_PREVIEW_TOBJ)
TEST_OBJ += $(LZ_PREVIEW_TEST_OBJ)
LZ_LIBS += $(LZ_PREVIEW_LIBS)

# The rules above were read before this block: give them the preview files.
build/libluz.a build/libluz.so: $(LZ_PREVIEW_OBJ)
build/test/libluz-san.a: $(LZ_PREVIEW_TOBJ)
build/test/unit: $(LZ_PREVIEW_TOBJ) $(LZ_PREVIEW_TEST_OBJ)
build/test/registry.c: $(LZ_PREVIEW_TEST_SRC)
# (Their links end with $(LZ_LIBS), which now holds the preview's libraries.)

# Rebuild the preview objects when the detected configuration changes.
LZ_PREVIEW_CFG := osmesa=$(LZ_HAVE_OSMESA) glfw=$(LZ_HAVE_GLFW)
ifneq ($(LZ_PREVIEW_CFG),$(shell cat build/preview.cfg 2>/dev/null))
$(shell mkdir -p build && echo '$(LZ_PREVIEW_CFG)' > build/preview.cfg)
endif
$(LZ_PREVIEW_OBJ) $(LZ_PREVIEW_TOBJ) $(LZ_PREVIEW_TEST_OBJ): build/preview.cfg
$(LZ_PREVIEW_OBJ) $(LZ_PREVIEW_TOBJ) $(LZ_PREVIEW_TEST_OBJ): LZ_CPPFLAGS += $(LZ_PREVIEW_CPPFLAGS)

# The window test: a real window under Xvfb (tests/preview/run.sh), built
# without sanitizers (X11 and Mesa keep allocations to process exit).
build/test/preview_window: tests/preview/window_test.c build/libluz.a
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(ALL_CFLAGS) $(LZ_PREVIEW_CPPFLAGS) -Itests $(LDFLAGS) -o $@ $< build/libluz.a $(LZ_LIBS)
test: build/test/preview_window

-include $(LZ_PREVIEW_OBJ:.o=.d) $(LZ_PREVIEW_TOBJ:.o=.d) $(LZ_PREVIEW_TEST_OBJ:.o=.d)

# ---- the illumination chapter's gallery ----
# The illumination chapter's scenes (reference_scenes/chapter/) on one page.
.PHONY: gallery
gallery: build/luz
	@sh tools/gallery.sh
# The chapter scenes that have a POV-Ray equivalent, against a live POV-Ray.
.PHONY: gallery-xcheck
gallery-xcheck: build/luz build/tools/imgdiff
	@sh tools/gallery.sh --xcheck
