// Small helpers shared by the tests.
#pragma once

#include <glint/renderer.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <sys/wait.h>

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

// Runs a shell command and returns its exit code (128 when it did not exit normally) and what it
// printed on stdout.
struct CliRun {
    int code = -1;
    std::string out;
};
inline CliRun run_command(const std::string& cmd) {
    CliRun r;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
    int status = pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    return r;
}

// Runs the glint CLI with `args` (a shell-quoted string): stdout with stderr, or stdout alone.
// The child inherits GLINT_VALIDATION=1 (validation_env.cpp).
inline CliRun run_cli(const std::string& args, bool with_stderr = true) {
    return run_command(std::string(GLINT_CLI_PATH) + " " + args + (with_stderr ? " 2>&1" : " 2>/dev/null"));
}

// The chromium command line for a headless, offline, throw-away profile run (the HTML report
// tests; chromium is a test dependency that scripts/test.sh installs).
inline std::string chromium_command(const std::filesystem::path& profile, const std::string& extra) {
    return "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
           "--disable-background-networking --disable-component-update --disable-sync --user-data-dir=" +
           profile.string() + " " + extra;
}

// An empty folder under <build>/test-output named after `prefix` and the running test.
inline std::filesystem::path fresh_test_dir(const std::string& prefix) {
    std::filesystem::path dir = std::filesystem::path(GLINT_BINARY_DIR) / "test-output" /
                                (prefix + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

} // namespace glint::test
