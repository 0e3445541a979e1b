// What glint_frames and glint_osmesa_peer share, so that both sides of the peer comparison
// (issue 6) parse the same command line, load the scene the same way and time frames the same
// way:
//
//   PROGRAM SCENE.json --shading flat|gouraud|phong --size WxH --frames N [--out OUT.png]
//           [--once] [--compat-check]
//
// Both load the scene with LoadOptions{Compat::gl} (the defaults an OpenGL program would have)
// and force msaa = 1 (OSMesa has no multisampling), so both draw the same picture.
// Both print one line of JSON; the keys are listed at print_frame_json.
#pragma once

#include "io/scene_json.h"
#include "scene/shading_names.h"

#include <glint/scene.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <sys/resource.h>

namespace bench {

using Clock = std::chrono::steady_clock;

inline double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

// GLINT_BENCH_DEFAULT_HEAP=1 leaves glibc's allocator as it comes, to measure what
// glint::keep_heap_resident() is worth (docs/benchmarks.md).
inline bool default_heap() {
    const char* v = std::getenv("GLINT_BENCH_DEFAULT_HEAP");
    return v && *v && std::string(v) != "0";
}

// CPU time of the whole process (every thread: llvmpipe's raster threads included), in ms. On a
// shared machine a frame's CPU time is steadier than its wall time, which waits for the cores.
inline double process_cpu_ms() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    auto ms = [](timeval t) { return double(t.tv_sec) * 1e3 + double(t.tv_usec) * 1e-3; };
    return ms(u.ru_utime) + ms(u.ru_stime);
}

struct Args {
    std::string scene;
    glint::Shading shading = glint::Shading::gouraud;
    int width = 512;
    int height = 512;
    int frames = 20;   // warm frames timed after one untimed first frame
    std::string out;   // PNG of the last frame; empty: none
    bool once = false; // load, render one frame, write --out, exit (the harness times the process)
    bool compat_check = false;
};

[[noreturn]] inline void usage_error(const char* program, const std::string& message) {
    std::fprintf(stderr,
                 "%s: %s\nusage: %s SCENE.json --shading flat|gouraud|phong --size WxH --frames N "
                 "[--out OUT.png] [--once] [--compat-check]\n",
                 program, message.c_str(), program);
    std::exit(2);
}

// Exits with code 2 and a message on a usage error (these are benchmark tools, not a library).
inline Args parse_args(int argc, char** argv) {
    const char* program = argv[0];
    Args a;
    auto value = [&](int& i) -> std::string {
        if (i + 1 >= argc) usage_error(program, std::string(argv[i]) + ": missing value");
        return argv[++i];
    };
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg == "--shading") {
            std::string v = value(i);
            const auto* named = std::find_if(glint::shading_names.begin(), glint::shading_names.end(),
                                             [&](const auto& n) { return v == n.first; });
            if (named == glint::shading_names.end())
                usage_error(program, "--shading: expected flat | gouraud | phong, got '" + v + "'");
            a.shading = named->second;
        } else if (arg == "--size") {
            std::string v = value(i);
            if (std::sscanf(v.c_str(), "%dx%d", &a.width, &a.height) != 2 || a.width < 1 || a.height < 1 ||
                a.width > 16384 || a.height > 16384)
                usage_error(program, "--size: expected WxH such as 512x512, got '" + v + "'");
        } else if (arg == "--frames") {
            std::string v = value(i);
            a.frames = std::atoi(v.c_str());
            if (a.frames < 1 || a.frames > 100000)
                usage_error(program, "--frames: expected 1..100000, got '" + v + "'");
        } else if (arg == "--out") {
            a.out = value(i);
        } else if (arg == "--once") {
            a.once = true;
        } else if (arg == "--compat-check") {
            a.compat_check = true;
        } else if (!arg.empty() && arg[0] == '-') {
            usage_error(program, "unknown option '" + arg + "'");
        } else if (a.scene.empty()) {
            a.scene = arg;
        } else {
            usage_error(program, "expected one scene file, got a second: '" + arg + "'");
        }
    }
    if (a.scene.empty()) usage_error(program, "expected a scene file");
    if (a.once && a.out.empty()) usage_error(program, "--once needs --out OUT.png");
    return a;
}

// The scene as both programs draw it: GL defaults, the command line's shading and size, no MSAA.
inline glint::Scene load_scene_or_exit(const char* program, const Args& a) {
    auto loaded = glint::load_scene(a.scene, glint::LoadOptions{glint::Compat::gl, {}});
    if (!loaded) {
        std::fprintf(stderr, "%s: %s\n", program, loaded.error().message.c_str());
        std::exit(2);
    }
    glint::Scene s = std::move(loaded.value());
    s.render.shading = a.shading;
    s.render.width = a.width;
    s.render.height = a.height;
    s.render.msaa = 1;
    return s;
}

inline double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct FrameReport {
    const char* program = "";
    std::string device;           // GL_RENDERER or the Vulkan device name
    std::vector<double> frame_ms; // warm frames
    double cpu_ms_per_frame = 0;  // process CPU time over the warm frames / their count
    int passes = 1;
    unsigned lights = 0; // punctual lights (area lights expanded)
    unsigned triangles = 0;
    double load_ms = 0;        // scene file + world mesh
    double context_ms = 0;     // OSMesa context / Vulkan instance + device
    double prepare_ms = 0;     // upload (and glint's pipeline build)
    double first_frame_ms = 0; // first draw incl. readback (pays shader JIT on llvmpipe/lavapipe)
};

// One line: {"program", "device", "shading", "width", "height", "frames", "median_ms", "min_ms", "cpu_ms",
// "passes", "lights", "triangles", "startup": {"load_ms", "context_ms", "prepare_ms",
// "first_frame_ms"}}.
inline void print_frame_json(const Args& a, const FrameReport& r) {
    double mn = r.frame_ms.empty() ? 0 : *std::min_element(r.frame_ms.begin(), r.frame_ms.end());
    std::printf(
        "{\"program\": \"%s\", \"device\": \"%s\", \"scene\": \"%s\", \"shading\": \"%s\", \"width\": %d, "
        "\"height\": %d, \"frames\": %zu, \"median_ms\": %.4f, \"min_ms\": %.4f, \"cpu_ms\": %.4f, \"passes\": %d, "
        "\"lights\": %u, \"triangles\": %u, \"startup\": {\"load_ms\": %.3f, \"context_ms\": %.3f, "
        "\"prepare_ms\": %.3f, \"first_frame_ms\": %.3f}}\n",
        r.program, r.device.c_str(), a.scene.c_str(), shading_name(a.shading), a.width, a.height, r.frame_ms.size(),
        median(r.frame_ms), mn, r.cpu_ms_per_frame, r.passes, r.lights, r.triangles, r.load_ms, r.context_ms,
        r.prepare_ms, r.first_frame_ms);
    std::fflush(stdout);
}

} // namespace bench
