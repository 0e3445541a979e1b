// Frame time of the showcase scene per shading mode and resolution: warm frames (scene uploaded
// and pipeline built once), each iteration = record + submit + wait + readback into an Image8.
//   build/bench/glint_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "io/scene_json.h"
#include "scene/shading_names.h"

#include <glint/renderer.h>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

namespace {

glint::Renderer* renderer() {
    static std::unique_ptr<glint::Renderer> r = [] {
        auto created = glint::Renderer::create({});
        if (!created) {
            std::fprintf(stderr, "glint_bench: %s\n", created.error().message.c_str());
            std::exit(1);
        }
        return std::move(created.value());
    }();
    return r.get();
}

const glint::Scene& showcase() {
    static glint::Scene s = [] {
        auto loaded = glint::load_scene(std::string(GLINT_SOURCE_DIR) + "/scenes/showcase.json");
        if (!loaded) {
            std::fprintf(stderr, "glint_bench: %s\n", loaded.error().message.c_str());
            std::exit(1);
        }
        return loaded.value();
    }();
    return s;
}

void BM_ShowcaseFrame(benchmark::State& state) {
    glint::Scene s = showcase();
    s.render.shading = glint::Shading(state.range(0));
    s.render.width = s.render.height = int(state.range(1));
    s.render.msaa = int(state.range(2));
    glint::Renderer* r = renderer();
    if (auto st = r->prepare(s, glint::Renderer::Target::rgba8); !st) {
        state.SkipWithError(st.error().message.c_str());
        return;
    }
    (void)r->draw8(); // first draw pays lavapipe's shader JIT
    for (auto _ : state) {
        auto img = r->draw8();
        benchmark::DoNotOptimize(img);
    }
    state.SetLabel(glint::shading_name(s.render.shading));
}
BENCHMARK(BM_ShowcaseFrame)
    ->ArgNames({"shading", "size", "msaa"})
    ->ArgsProduct({{0, 1, 2}, {512, 1024}, {1, 4}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace

BENCHMARK_MAIN();
