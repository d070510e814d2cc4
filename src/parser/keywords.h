/* SPDX-License-Identifier: MIT */
/*
 * keywords.h - the POV-Ray keywords luz knows.  Every keyword luz implements
 * has an id KW_<name>; every other POV-Ray 3.7 reserved word maps to
 * KW_UNSUPPORTED so it can be reported by name ("'media' is not supported by
 * luz") instead of as an unknown identifier.
 */
#ifndef LZ_PARSER_KEYWORDS_H
#define LZ_PARSER_KEYWORDS_H

#define LZ_POV_KEYWORDS(X) \
    X(abs) X(acos) X(acosh) X(adaptive) X(adc_bailout) X(albedo) X(ambient) X(ambient_light) \
    X(angle) X(area_light) X(array) X(asc) X(asin) X(asinh) X(assumed_gamma) X(atan) \
    X(atan2) X(atanh) X(background) X(bitwise_and) X(bitwise_or) X(bitwise_xor) X(blue) \
    X(box) X(brilliance) X(camera) X(case) X(ceil) X(charset) X(checker) X(chr) X(circular) \
    X(clock) X(clock_delta) X(clock_on) X(color) X(colour) X(concat) X(cone) \
    X(conserve_energy) X(cos) X(cosh) X(cylinder) X(debug) X(declare) X(defined) \
    X(degrees) X(diffuse) X(dimension_size) X(dimensions) X(direction) \
    X(disc) X(div) X(double_illuminate) X(else) X(elseif) X(emission) X(end) X(error) X(exp) \
    X(exponent) X(face_indices) X(fade_color) X(fade_colour) X(fade_distance) X(fade_power) \
    X(falloff) X(false) X(file_exists) X(filter) X(final_clock) X(final_frame) X(finish) \
    X(floor) X(for) X(frame_number) X(fresnel) X(global_settings) X(gray) X(green) X(grey) \
    X(hf_gray_16) X(hollow) X(if) X(ifdef) X(ifndef) X(image_height) X(image_width) \
    X(include) X(initial_clock) X(initial_frame) X(inside_vector) X(int) X(interior) \
    X(inverse) X(ior) X(irid_wavelength) X(jitter) X(light_source) X(ln) X(local) X(location) X(log) \
    X(look_at) X(macro) X(material) X(matrix) X(max) X(max_intersections) X(max_trace_level) \
    X(mesh) X(mesh2) X(metallic) X(min) X(mod) X(no) X(no_image) X(no_reflection) \
    X(no_shadow) X(noise_generator) X(normal_indices) X(normal_vectors) X(number_of_waves) \
    X(object) X(off) X(on) X(open) X(orient) X(parallel) X(perspective) X(phong) X(phong_size) \
    X(pi) X(pigment) X(plane) X(point_at) X(pow) X(quick_color) X(quick_colour) X(radians) \
    X(radius) X(range) X(red) X(reflection) X(reflection_exponent) X(rgb) X(rgbf) X(rgbft) \
    X(rgbt) X(right) X(rotate) X(roughness) X(scale) X(select) X(shadowless) X(sin) X(sinh) \
    X(sky) X(smooth_triangle) X(specular) X(sphere) X(spotlight) X(sqrt) X(str) X(strcmp) \
    X(strlen) X(strlwr) X(strupr) X(sturm) X(substr) X(switch) X(t) X(tan) X(tanh) X(texture) \
    X(tightness) X(transform) X(translate) X(transmit) X(triangle) X(true) X(u) X(undef) \
    X(union) X(up) X(uv_indices) X(uv_vectors) X(v) X(val) X(vaxis_rotate) X(vcross) X(vdot) \
    X(version) X(vertex_vectors) X(vlength) X(vnormalize) X(vrotate) X(vstr) X(warning) \
    X(while) X(x) X(y) X(yes) X(z) X(break) X(seed) X(rand) X(deprecated) X(once) \
    X(torus) X(isosurface) X(default)

#define LZ_POV_KW_ENUM(n) KW_##n,
enum { KW_NONE = 0, LZ_POV_KEYWORDS(LZ_POV_KW_ENUM) KW_UNSUPPORTED, KW_COUNT };
#undef LZ_POV_KW_ENUM

#define LZ_POV_KWT_SIZE 2048
typedef struct kw_table {
    const char *name[LZ_POV_KWT_SIZE];
    unsigned char len[LZ_POV_KWT_SIZE];
    short id[LZ_POV_KWT_SIZE];
} kw_table;

void lz_pov_kw_init(kw_table *t);
/* KW_NONE if s is not a keyword. */
int lz_pov_kw_lookup(const kw_table *t, const char *s, int len);
const char *lz_pov_kw_name(int kw);

#endif
