// libFuzzer's entry point for one target, chosen at compile time (GLINT_FUZZ_TARGET, e.g.
// scene_json): see fuzz/CMakeLists.txt and docs/fuzzing.md.
#include "targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return glint::fuzz::GLINT_FUZZ_TARGET(data, size);
}
