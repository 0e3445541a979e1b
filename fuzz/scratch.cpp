#include "scratch.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <system_error>

#include <unistd.h>

namespace glint::fuzz {

namespace {

struct Scratch {
    std::filesystem::path dir;
    Scratch() {
        const char* tmp = std::getenv("TMPDIR");
        dir = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") / ("glint-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
    }
    ~Scratch() {
        std::error_code ec;
        std::filesystem::remove_all(dir, ec);
    }
};

} // namespace

const std::filesystem::path& scratch_dir() {
    static Scratch s;
    return s.dir;
}

std::filesystem::path write_scratch(const char* name, const void* data, size_t size) {
    std::filesystem::path p = scratch_dir() / name;
    FILE* f = std::fopen(p.c_str(), "wb");
    if (!f) std::abort(); // the harness itself is broken: say so loudly
    if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
    return p;
}

} // namespace glint::fuzz
