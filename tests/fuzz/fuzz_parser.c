/* SPDX-License-Identifier: MIT */
/*
 * fuzz_parser.c - libFuzzer target for the scene parser: any bytes must give
 * LUZ_OK or a clean error, never a crash, a leak or undefined behaviour.
 * `make fuzz` builds build/fuzz/fuzz_parser (clang); run it with the
 * reference scenes as the seed corpus:
 *     build/fuzz/fuzz_parser -max_total_time=60 reference_scenes
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "luz.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = 0;
    luz_scene *s = luz_scene_create();
    luz_parse_options opt;
    luz_parse_options_init(&opt);
    opt.no_system_includes = 1; /* keep runs hermetic and fast */
    if (s && luz_scene_load_pov_string(s, text, "fuzz.pov", &opt) == LUZ_OK)
        luz_scene_commit(s);
    luz_scene_destroy(s);
    free(text);
    return 0;
}
