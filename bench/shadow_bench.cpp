// What one shadow-casting light costs (issue 14): scenes/bench_shadows.json (a sphere over a
// floor, Phong, 1024^2) with one light of each type casting, against the same frame with the
// light's shadows off, measured in the same run. Every iteration draws both frames (the peer
// first on even iterations, second on odd ones), so machine load falls on both alike; the
// iteration's time is the shadowed frame's, and the counters give both medians and their ratio.
// Frames are warm (scene uploaded, pipelines built, JIT paid): record + submit + wait + readback.
//   build/bench/glint_shadow_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// Arguments: the light (0 directional, 1 spot, 2 point, 3 area 3x3 per sample, 4 area 3x3 shared),
// the shadow-map resolution, the image side, and the sphere's segments (rings: half; 64 is the
// file's 4 096-triangle sphere) and the filter (0 none, 1 pcf: the default, 2 smooth).
#include "accuracy/configuration.h"
#include "bench_common.h"
#include "io/scene_json.h"
#include "scene/world.h"

#include <glint/heap.h>
#include <glint/renderer.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace {

std::unique_ptr<glint::Renderer> make_renderer() {
    auto created = glint::Renderer::create({});
    if (!created) {
        std::fprintf(stderr, "glint_shadow_bench: %s\n", created.error().message.c_str());
        std::exit(1);
    }
    return std::move(created.value());
}

// Two renderers: the shadowed frame and its peer stay prepared side by side.
glint::Renderer& shadowed_renderer() {
    static std::unique_ptr<glint::Renderer> r = make_renderer();
    return *r;
}
glint::Renderer& peer_renderer() {
    static std::unique_ptr<glint::Renderer> r = make_renderer();
    return *r;
}

const glint::Scene& base_scene() {
    static glint::Scene s = [] {
        auto loaded = glint::load_scene(std::string(GLINT_SOURCE_DIR) + "/scenes/bench_shadows.json");
        if (!loaded) {
            std::fprintf(stderr, "glint_shadow_bench: %s\n", loaded.error().message.c_str());
            std::exit(1);
        }
        return loaded.value();
    }();
    return s;
}

const char* kLightNames[] = {"directional", "spot", "point", "area 3x3 per sample", "area 3x3 shared"};

// The scene's one light replaced by the case's (all of the spot's colour), casting.
glint::Scene scene_for(int light, int resolution, int side, int segments, int filter) {
    glint::Scene s = base_scene();
    if (auto* sphere = std::get_if<glint::SphereShape>(&s.objects.at(0).shape)) {
        sphere->segments = segments;
        sphere->rings = segments / 2;
    }
    glint::Light l = s.lights.at(0);
    switch (light) {
    case 0:
        l.type = glint::LightType::directional;
        l.direction = {-0.5, -0.9, -0.4};
        break;
    case 1:
        break; // the file's spot: a 30 degree cone, one perspective map
    case 2:
        l.type = glint::LightType::point;
        break;
    default:
        l.type = glint::LightType::area;
        l.area_shape = glint::AreaShape::rect;
        l.center = l.position;
        l.u = {1, 0, 0};
        l.v = {0, 0, 1};
        l.samples_u = l.samples_v = 3;
        s.render.shadows.area = light == 4 ? glint::AreaShadows::shared : glint::AreaShadows::per_sample;
        break;
    }
    l.shadows = true;
    s.lights = {l};
    s.render.shadows.resolution = resolution;
    s.render.shadows.filter = glint::ShadowFilter(filter);
    s.render.width = s.render.height = side;
    return s;
}

double draw_ms(glint::Renderer& r) {
    auto t0 = bench::Clock::now();
    auto img = r.draw8();
    benchmark::DoNotOptimize(img);
    return bench::ms_between(t0, bench::Clock::now());
}

void BM_ShadowCost(benchmark::State& state) {
    const int light = int(state.range(0));
    glint::Scene shadowed =
        scene_for(light, int(state.range(1)), int(state.range(2)), int(state.range(3)), int(state.range(4)));
    glint::Scene peer = shadowed;
    for (glint::Light& l : peer.lights) l.shadows = false;
    glint::Renderer &rs = shadowed_renderer(), &rp = peer_renderer();
    if (auto st = rs.prepare(shadowed, glint::Renderer::Target::rgba8); !st) {
        state.SkipWithError(st.error().message.c_str());
        return;
    }
    if (auto st = rp.prepare(peer, glint::Renderer::Target::rgba8); !st) {
        state.SkipWithError(st.error().message.c_str());
        return;
    }
    (void)rs.draw8(); // the first draws pay lavapipe's shader JIT
    // The peer's covered pixels (not the background colour), for bench/fit_shadow_work.py.
    double covered = 0;
    if (auto first = rp.draw8()) {
        const glint::dvec3 bg = glm::round(peer.render.background * 255.0);
        for (size_t i = 0; i + 3 < first->rgba.size(); i += 4)
            covered += first->rgba[i] != uint8_t(bg.x) || first->rgba[i + 1] != uint8_t(bg.y) ||
                       first->rgba[i + 2] != uint8_t(bg.z);
    }
    std::vector<double> with, without;
    for (auto _ : state) {
        double p = 0, s = 0;
        if (with.size() % 2 == 0) {
            p = draw_ms(rp);
            s = draw_ms(rs);
        } else {
            s = draw_ms(rs);
            p = draw_ms(rp);
        }
        with.push_back(s);
        without.push_back(p);
        state.SetIterationTime(s / 1e3);
    }
    const double ms = bench::median(with), peer_ms = bench::median(without);
    state.counters["shadow_ms"] = ms;
    state.counters["peer_ms"] = peer_ms;
    state.counters["ratio"] = peer_ms > 0 ? ms / peer_ms : 0;
    // What the frames draw, for the work model's fit: covered pixels, triangles, depth layers,
    // casting punctual lights.
    const glint::ShadowLayerCount layers = glint::count_shadow_layers(shadowed);
    state.counters["covered"] = covered;
    state.counters["triangles"] = double(glint::build_world(shadowed).triangle_count());
    state.counters["layers"] = layers.layers;
    state.counters["casting"] = layers.casting_lights;
    state.SetLabel(kLightNames[light]);
}
BENCHMARK(BM_ShadowCost)
    ->ArgNames({"light", "res", "size", "seg", "filter"})
    ->ArgsProduct({{0, 1, 2, 3, 4}, {1024}, {1024}, {64}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->MinTime(2.0);

// A shadow layer's cost against its resolution and the triangles drawn into it (the work model's
// kShadowTexel and kShadowTriangle): one point light's six layers.
BENCHMARK(BM_ShadowCost)
    ->ArgNames({"light", "res", "size", "seg", "filter"})
    ->ArgsProduct({{2}, {256, 512, 2048}, {1024}, {64}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->MinTime(2.0);
BENCHMARK(BM_ShadowCost)
    ->ArgNames({"light", "res", "size", "seg", "filter"})
    ->ArgsProduct({{2}, {256}, {1024}, {256}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->MinTime(2.0);
// The lookups' cost against the filter's taps (kShadowTap): one spot map, none and smooth.
BENCHMARK(BM_ShadowCost)
    ->ArgNames({"light", "res", "size", "seg", "filter"})
    ->ArgsProduct({{1}, {1024}, {1024}, {64}, {0, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->MinTime(2.0);

} // namespace

int main(int argc, char** argv) {
    glint::keep_heap_resident();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
