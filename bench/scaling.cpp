// How frame time grows with lights, triangles and pixels, per shading mode: warm frames (median
// of --frames), render + readback, on the default device. Writes CSV and log-log charts, and
// prints the fitted log-log slope of each series (1 = linear growth).
//   build/bench/glint_scaling --out docs/charts/scaling [--frames 5]
#include "report/chart.h"
#include "io/image_io.h"

#include <glint/renderer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace glint;

Scene base_scene(int size, int segments, int lights) {
    Scene s;
    s.camera.eye = {0, 1.5, 4};
    s.camera.target = {0, 0, 0};
    s.render.width = s.render.height = size;
    Material m;
    m.ka = dvec3(0.1);
    m.kd = {0.7, 0.3, 0.2};
    m.ks = dvec3(0.5);
    m.shininess = 30;
    s.materials.push_back(m);
    Object o;
    o.shape = SphereShape{1.4, segments, std::max(2, segments / 2)};
    s.objects.push_back(o);
    for (int i = 0; i < lights; ++i) {
        Light l;
        l.type = LightType::point;
        double a = 2 * 3.14159265 * i / std::max(lights, 1);
        l.position = {3 * std::cos(a), 2.5, 3 * std::sin(a) + 1};
        l.diffuse = l.specular = dvec3(1.0 / lights);
        s.lights.push_back(l);
    }
    return s;
}

double median_frame(Renderer& r, const Scene& s, int frames) {
    if (!r.prepare(s, Renderer::Target::rgba8)) return NAN;
    (void)r.draw8();
    std::vector<double> t;
    for (int i = 0; i < frames; ++i) {
        (void)r.draw8();
        t.push_back(r.stats().draw_ms);
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

double slope(const std::vector<std::pair<double, double>>& xy) {
    double n = double(xy.size()), sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (auto [x, y] : xy) {
        double lx = std::log(x), ly = std::log(y);
        sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

struct Axis {
    const char* name;
    const char* label;
    std::vector<int> values;
    std::function<Scene(int)> scene;
    std::function<double(int)> x; // the quantity on the chart's x axis
};

} // namespace

int main(int argc, char** argv) {
    std::string out = "scaling";
    int frames = 5;
    for (int i = 1; i + 1 < argc; ++i) {
        if (!std::strcmp(argv[i], "--out"))
            out = argv[++i];
        else if (!std::strcmp(argv[i], "--frames"))
            frames = std::atoi(argv[++i]);
    }
    auto created = Renderer::create({});
    if (!created) {
        std::fprintf(stderr, "glint_scaling: %s\n", created.error().message.c_str());
        return 1;
    }
    Renderer& r = **created;
    std::filesystem::create_directories(out);
    std::vector<Axis> axes = {
        {"lights",
         "point lights",
         {1, 2, 4, 8, 16, 32, 64},
         [](int n) { return base_scene(512, 64, n); },
         [](int n) { return double(n); }},
        {"triangles",
         "triangles",
         {32, 64, 128, 256, 512, 1024},
         [](int seg) { return base_scene(512, seg, 4); },
         [](int seg) { return double(seg) * (seg / 2) * 2 - seg * 2.0; }},
        {"pixels",
         "pixels",
         {256, 512, 1024, 2048},
         [](int size) { return base_scene(size, 64, 4); },
         [](int size) { return double(size) * size; }},
    };
    const char* names[] = {"flat", "gouraud", "phong"};
    for (const Axis& axis : axes) {
        Chart chart;
        chart.title = std::string("frame time vs ") + axis.label + " (lavapipe, 2 cores)";
        chart.x_label = axis.label;
        chart.y_label = "median warm frame, ms";
        chart.series = {"flat", "gouraud", "phong"};
        chart.highlight_name = "";
        std::ofstream csv(std::filesystem::path(out) / (std::string(axis.name) + ".csv"));
        csv << axis.name << ",shading,median_ms\n";
        for (int sh = 0; sh < 3; ++sh) {
            std::vector<std::pair<double, double>> xy;
            for (int v : axis.values) {
                Scene s = axis.scene(v);
                s.render.shading = Shading(sh);
                double ms = median_frame(r, s, frames);
                xy.push_back({axis.x(v), ms});
                csv << axis.x(v) << "," << names[sh] << "," << ms << "\n";
                chart.points.push_back({axis.x(v), ms, sh, "", false});
            }
            // Growth over the upper half of the range, where fixed costs matter least.
            std::vector<std::pair<double, double>> upper(xy.begin() + xy.size() / 2, xy.end());
            std::printf("%-9s %-8s slope %.2f (whole range %.2f):", axis.name, names[sh], slope(upper), slope(xy));
            for (auto [x, y] : xy) std::printf(" %g:%.2f", x, y);
            std::printf("\n");
            chart.series[sh] += " (slope " + std::to_string(slope(upper)).substr(0, 4) + ")";
        }
        std::string svg = chart_svg(chart);
        std::ofstream(std::filesystem::path(out) / (std::string(axis.name) + ".svg")) << svg;
        (void)write_png(std::filesystem::path(out) / (std::string(axis.name) + ".png"), chart_png(chart));
    }
    return r.validation_messages() == 0 ? 0 : 1;
}
