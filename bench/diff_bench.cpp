// Throughput of the diff metrics on large float images, in memory (no file I/O): the pass/fail
// statistics alone (what `glint diff` computes without --metric), with SSIM, and the heat map's
// per-pixel error. Arguments: image side, threads.
//   build/bench/glint_diff_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//   build/bench/glint_diff_bench --write-pair DIR SIDE   writes DIR/aSIDE.png, DIR/bSIDE.png for
//                                                         bench/diff_vs_peer.sh and exits
#include "io/image_io.h"
#include "metrics/metrics.h"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <map>
#include <utility>

namespace {

// Two images that differ a little everywhere (a cheap deterministic hash, not std::rand).
const std::pair<glint::ImageF, glint::ImageF>& pair_of(int side) {
    static std::map<int, std::pair<glint::ImageF, glint::ImageF>> cache;
    auto it = cache.find(side);
    if (it != cache.end()) return it->second;
    glint::ImageF a(side, side), b(side, side);
    uint32_t h = 12345;
    for (size_t i = 0; i < a.rgba.size(); ++i) {
        h = h * 1664525u + 1013904223u;
        a.rgba[i] = float(h >> 8) * (1.0f / 16777216.0f);
        b.rgba[i] = a.rgba[i] + float(int(h & 15) - 8) * (1.0f / 4096.0f);
    }
    return cache.emplace(side, std::make_pair(std::move(a), std::move(b))).first->second;
}

void set_counters(benchmark::State& state, int side) {
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(side) * side * 4 * 4 * 2);
    state.counters["Mpix/s"] =
        benchmark::Counter(double(side) * side * double(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
}

void BM_Metrics(benchmark::State& state) {
    const int side = int(state.range(0));
    const auto& [a, b] = pair_of(side);
    glint::MetricOptions o;
    o.threads = int(state.range(1));
    o.ssim = false;
    o.count_thresholds = {1e-6, 0.01};
    for (auto _ : state) benchmark::DoNotOptimize(glint::compute_metrics(a, b, o));
    set_counters(state, side);
}

void BM_MetricsWithSsim(benchmark::State& state) {
    const int side = int(state.range(0));
    const auto& [a, b] = pair_of(side);
    glint::MetricOptions o;
    o.threads = int(state.range(1));
    for (auto _ : state) benchmark::DoNotOptimize(glint::compute_metrics(a, b, o));
    set_counters(state, side);
}

void BM_PixelError(benchmark::State& state) {
    const int side = int(state.range(0));
    const auto& [a, b] = pair_of(side);
    for (auto _ : state) benchmark::DoNotOptimize(glint::pixel_error(a, b, 3, nullptr, int(state.range(1))));
    set_counters(state, side);
}

} // namespace

BENCHMARK(BM_Metrics)->ArgsProduct({{1024, 4096}, {1, 0}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MetricsWithSsim)->ArgsProduct({{1024, 4096}, {1, 0}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PixelError)->ArgsProduct({{4096}, {0}})->Unit(benchmark::kMillisecond)->UseRealTime();

// An 8-bit RGB pair: a smooth two-axis gradient with fine texture (so PNG compression is
// realistic, not trivial), and the same with a 500x300 white rectangle.
int write_pair(const std::string& dir, int side) {
    glint::Image8 a(side, side);
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            uint8_t* p = a.at(x, y);
            p[0] = uint8_t((x * 255) / side);
            p[1] = uint8_t((y * 255) / side);
            p[2] = uint8_t(((x ^ y) & 31) + 100);
            p[3] = 255;
        }
    glint::Image8 b = a;
    for (int y = 100; y < 400; ++y)
        for (int x = 100; x < 600; ++x)
            for (int c = 0; c < 3; ++c) b.at(x, y)[c] = 255;
    const std::string s = std::to_string(side);
    for (auto [name, image] : {std::pair{"a", &a}, std::pair{"b", &b}})
        if (glint::Status st = glint::write_png(dir + "/" + name + s + ".png", *image); !st) {
            std::fprintf(stderr, "glint_diff_bench: %s\n", st.error().message.c_str());
            return 1;
        }
    return 0;
}

int main(int argc, char** argv) {
    if (argc == 4 && std::string(argv[1]) == "--write-pair") return write_pair(argv[2], std::atoi(argv[3]));
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
