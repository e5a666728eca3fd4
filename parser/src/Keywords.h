#pragma once
// Reserved words of the scene language that this parser understands. Any other POV-Ray
// reserved word is lexed as kw_unsupported (keeping its text), so that using it gives a
// precise "unsupported feature" error instead of "undeclared identifier".
#include <cstdint>
#include <string_view>

namespace pencil::sdl {

#define PENCIL_KEYWORDS(X)                                                                               \
    /* directives */                                                                                    \
    X(declare) X(local) X(undef) X(if) X(ifdef) X(ifndef) X(else) X(elseif) X(end) X(while) X(for)       \
    X(switch) X(case) X(range) X(break) X(macro) X(include) X(version) X(debug) X(warning) X(error)     \
    X(default)                                                                                          \
    X(fopen) X(fclose) X(read) X(write) X(append) /* file I/O; then #write's binary types: */          \
    X(sint8) X(sint16be) X(sint16le) X(sint32be) X(sint32le) X(uint8) X(uint16be) X(uint16le)         \
    /* language */                                                                                      \
    X(array) X(dimension_size) X(dimensions) X(defined) X(function) X(internal)             \
    X(deprecated) X(once)                                                                      \
    /* constants */                                                                                     \
    X(x) X(y) X(z) X(t) X(u) X(v) X(pi) X(true) X(false) X(on) X(off) X(yes) X(no) X(clock)         \
    X(clock_on) X(now)            \
                                                       \
    /* float functions */                                                                               \
    X(sin) X(cos) X(tan) X(asin) X(acos) X(atan) X(atan2) X(sinh) X(cosh) X(tanh) X(asinh) X(acosh)       \
    X(atanh) X(sqrt) X(sqr) X(pow) X(exp) X(log) X(ln) X(abs) X(min) X(max) X(mod) X(div) X(int) X(floor)        \
    X(ceil) X(radians) X(degrees) X(select) X(vlength) X(vnormalize) X(vdot) X(vcross) X(vrotate)        \
    X(vaxis_rotate) X(seed) X(rand) X(bitwise_and) X(bitwise_or) X(bitwise_xor) X(strcmp) X(strlen)      \
    X(substr) X(chr) X(val) X(concat) X(str) X(vstr) X(asc) X(strupr) X(strlwr) X(file_exists)          \
    X(min_extent) X(max_extent) X(prod) X(sum) X(vturbulence)                                            \
    /* colours */                                                                                       \
    X(color) X(colour) X(rgb) X(rgbf) X(rgbt) X(rgbft) X(srgb) X(srgbf) X(srgbt) X(srgbft) X(red)         \
    X(green) X(blue) X(filter) X(transmit) X(gray)                                              \
    /* scene */                                                                                         \
    X(camera) X(perspective) X(orthographic) X(fisheye) X(ultra_wide_angle) X(omnimax) X(panoramic) X(location) X(look_at) X(direction) X(up) X(right) X(sky) X(angle)          \
    X(light_source) X(spotlight) X(point_at) X(radius) X(falloff) X(tightness) X(parallel)              \
    X(shadowless) X(looks_like) X(fade_distance) X(fade_power) X(fade_color) X(fade_colour) X(background)              \
    X(global_settings) X(assumed_gamma) X(max_trace_level) X(adc_bailout) X(ambient_light)              \
    X(charset) X(ascii) X(utf8) X(sys) X(noise_generator) X(number_of_waves)                                             \
    X(fog) X(fog_type) X(fog_alt) X(fog_offset) X(turb_depth) X(distance)                               \
    /* objects */                                                                                       \
    X(sphere) X(plane) X(box) X(cylinder) X(cone) X(open) X(quadric) X(union) X(intersection)           \
    X(difference) X(merge) X(object) X(clipped_by) X(bounded_by) X(inverse) X(hollow) X(no_shadow)       \
    X(split_union) X(sturm) X(torus) X(text) X(ttf) X(disc) X(cubic) X(quartic) X(poly)                                                                             \
    /* transforms */                                                                                    \
    X(translate) X(rotate) X(scale) X(matrix) X(transform)                                              \
    /* materials */                                                                                     \
    X(texture) X(interior_texture) X(pigment) X(checker) X(finish) X(ambient) X(diffuse) X(brilliance) X(phong)              \
    X(phong_size) X(specular) X(roughness) X(metallic) X(reflection) X(fresnel) X(exponent)             \
    X(conserve_energy) X(emission) X(interior) X(ior) X(material) X(quick_color) X(quick_colour)        \
    X(reflection_exponent) X(normal)                                                                    \
    /* patterns (meaningful only in a pigment, normal or sky_sphere: kw_agate .. kw_sky_sphere) */             \
    X(agate) X(bozo) X(brick) X(crackle) X(gradient) X(granite) X(hexagon) X(leopard) X(marble)        \
    X(onion) X(radial) X(spotted) X(wood) X(color_map) X(colour_map) X(pigment_map) X(turbulence)      \
    X(octaves) X(omega) X(lambda) X(frequency) X(phase) X(ramp_wave) X(triangle_wave) X(sine_wave)     \
    X(scallop_wave) X(cubic_wave) X(poly_wave) X(agate_turb) X(brick_size) X(mortar) X(form)           \
    X(metric) X(offset) X(solid) X(wrinkles) X(dents) X(bumps) X(planar) X(spherical) X(cylindrical)    \
    X(boxed) X(average) X(ripples) X(waves) X(quilted) X(control0) X(control1) X(bump_size) X(accuracy) \
    X(slope_map) X(normal_map) X(no_bump_scale) X(sky_sphere)

enum Keyword : std::uint16_t {
#define PENCIL_KEYWORD_ENUM(name) kw_##name,
    PENCIL_KEYWORDS(PENCIL_KEYWORD_ENUM)
#undef PENCIL_KEYWORD_ENUM
        kw_unsupported, // a POV-Ray reserved word outside the supported set
    kw_count
};

// Returns kw_count when `word` is not a reserved word at all (an identifier).
Keyword lookupKeyword(std::string_view word);
// Pattern words: outside a pigment they are reported as unsupported features, as before.
inline bool isPatternKeyword(Keyword k) { return k >= kw_agate && k <= kw_sky_sphere; }
inline Keyword outsidePigment(Keyword k) { return isPatternKeyword(k) ? kw_unsupported : k; }
std::string_view keywordName(Keyword k);

} // namespace pencil::sdl
