// The fuzz targets: one function per untrusted input, each taking the bytes a fuzzer (or a
// regression file) gives it and feeding them to glint the way the CLI would. Every target must
// return 0 for any input: bad input is an Error value, never a crash, a leak, undefined behaviour,
// a hang or an unbounded allocation (the sanitizers and libFuzzer's -timeout / -malloc_limit_mb
// enforce that).
//
// The same functions run in two places: under libFuzzer (fuzz/fuzz_main.cpp, one executable per
// target, GLINT_FUZZ=ON) and in the normal test suite, which replays fuzz/corpus/<target>/ and
// fuzz/regressions/<target>/ through them (tests/fuzz_regression_test.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace glint::fuzz {

using Target = int (*)(const uint8_t* data, size_t size);

int scene_json(const uint8_t* data, size_t size); // parse_scene
int gltf(const uint8_t* data, size_t size);       // load_model on a .gltf
int glb(const uint8_t* data, size_t size);        // load_model on a .glb
int obj(const uint8_t* data, size_t size);        // load_model on a .obj; "\n#MTL\n" starts m.mtl
int png(const uint8_t* data, size_t size);        // read_image_header + read_image (as glint diff)
int pfm(const uint8_t* data, size_t size);        // the same for a .pfm
int exr(const uint8_t* data, size_t size);        // the same for a .exr (OpenEXRCore)
int gallery(const uint8_t* data, size_t size);    // load_gallery_spec + load_gallery_scene
int args(const uint8_t* data, size_t size);       // the CLI's parse_args; NUL separates arguments
int suite(const uint8_t* data, size_t size);      // glint check's load_suite + the cases' scenes

struct NamedTarget {
    const char* name; // the folder name under fuzz/corpus and fuzz/regressions
    Target run;
};
inline constexpr NamedTarget kTargets[] = {
    {"scene_json", scene_json}, {"gltf", gltf}, {"glb", glb},     {"obj", obj}, {"png", png}, {"pfm", pfm},
    {"gallery", gallery},       {"args", args}, {"suite", suite}, {"exr", exr},
};

} // namespace glint::fuzz
