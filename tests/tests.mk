TEST_SRC += tests/unit/test_api.c tests/unit/test_regress.c tests/unit/test_layers.c

# libFuzzer target for the parser (clang only): make fuzz
FUZZ_CC ?= clang
FUZZ_FLAGS := -g -O1 -fsanitize=fuzzer,address,undefined
build/fuzz/fuzz_parser: tests/fuzz/fuzz_parser.c $(LIB_SRC)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(LZ_CPPFLAGS) -DLUZ_HAVE_OSMESA=0 -DLUZ_HAVE_GLFW=0 -std=c99 $(FUZZ_FLAGS) -o $@ \
		$(filter-out src/preview/% src/image/exr.c,$(LIB_SRC)) src/image/exr.c src/preview/none.c \
		src/preview/support.c src/preview/orbit.c $< -lm -pthread
.PHONY: fuzz
fuzz: build/fuzz/fuzz_parser
	@echo "run: build/fuzz/fuzz_parser -max_total_time=60 reference_scenes"
