// Small helpers shared by the tests.
#pragma once

#include <glint/renderer.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

namespace glint::test {

// A deterministic generator whose values do not depend on the standard library's distributions
// (those are implementation-defined), so every platform draws the same cases.
struct Rng {
    uint64_t state;
    explicit Rng(uint64_t seed) : state(seed * 0x9E3779B97F4A7C15ull + 1) {}
    uint64_t next() { // splitmix64
        uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
};

// A renderer on the default device (lavapipe) with validation on.
inline std::unique_ptr<Renderer> make_renderer() {
    RendererOptions o;
    o.device.validation = true;
    o.pipeline_cache = false;
    auto r = Renderer::create(o);
    if (!r) {
        ADD_FAILURE() << "cannot create a renderer: " << r.error().message;
        return nullptr;
    }
    return std::move(r.value());
}

inline std::string source_path(const std::string& relative) { return std::string(GLINT_SOURCE_DIR) + "/" + relative; }

} // namespace glint::test
