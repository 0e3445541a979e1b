#include "cli/args.h"
#include "cli/commands.h"
#include "cli/scene_flags.h"

#include "accuracy/auto_quality.h"
#include "accuracy/sweep.h"
#include "io/image_io.h"
#include "model/shadow_maps.h"
#include "report/chart.h"
#include "scene/shading_names.h"

#include <glint/renderer.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <unistd.h>

namespace glint::cli {

namespace {

const std::vector<OptionSpec> kOwnSpecs = {
    {"--out", "-o", "DIR", "folder for sweep.csv, sweep.svg and sweep.png (created)"},
    {"--shadings", "", "LIST", "comma-separated, default flat,gouraud,phong"},
    {"--levels", "", "LIST", "tessellation levels, default 4,8,16,32,64 (sphere: 2L x L)"},
    {"--samples", "", "LIST", "area-light samples, default 1,2,4,8,16,32"},
    {"--shadow-resolutions", "", "LIST",
     "shadow-map resolutions (texels per side, 16..8192), e.g. 256,512,1024,2048; default the scene's own (only "
     "when some light casts shadows)"},
    {"--shadow-filters", "", "LIST", "shadow filters, e.g. none,pcf,smooth; default the scene's own"},
    {"--shadow-biases", "", "LIST",
     "constant shadow biases in texels (0..100), e.g. 0,0.5,1,4; default the scene's own"},
    {"--frames", "", "K", "timed warm frames per configuration (median), default 5"},
    {"--title", "", "TEXT", "chart title (default: the scene file)"},
    {"--auto", "", "LIST", "also chart --quality auto's per-object choice at these tolerances (1/255), e.g. 1,2"},
    {"--error-scope", "", "S",
     "the chart's error: interior (silhouettes excluded; default) | image (every pixel, silhouettes against coverage)"},
    {"--device", "", "NAME|INDEX", "Vulkan device (default: lavapipe)"},
    {"--quiet", "-q", "", "no progress bar or summary"},
};

const std::vector<OptionSpec> kSpecs = concat(kOwnSpecs, scene_flag_specs());

void progress_bar(size_t done, size_t total) {
    static const bool tty = isatty(2);
    int width = 40, filled = int(width * done / std::max<size_t>(total, 1));
    if (tty) {
        std::fprintf(stderr, "\r  [%s%s] %zu/%zu", std::string(filled, '#').c_str(),
                     std::string(width - filled, '.').c_str(), done, total);
        if (done == total) std::fputc('\n', stderr);
    } else if (done == total || done % 10 == 0) {
        std::fprintf(stderr, "  %zu/%zu configurations\n", done, total);
    }
}

} // namespace

int run_sweep(const std::vector<std::string>& argv) {
    auto parsed = parse_args(argv, kSpecs, "glint sweep");
    if (!parsed) return report_usage(parsed.error());
    const Args& args = *parsed;
    if (args.help) {
        std::fputs(format_help("glint sweep SCENE --out DIR [options]",
                               "Renders SCENE in every shading mode x tessellation level x area-light sample count "
                               "(x shadow-map resolution x filter x bias, when its lights cast shadows), "
                               "times each configuration (median of warm frames; render + readback of RGBA8), "
                               "measures its error against the ground truth (mean abs in 1/255 units, RGB, "
                               "silhouette pixels excluded), and writes sweep.csv and an error-vs-time chart with "
                               "the Pareto front (sweep.svg, sweep.png).",
                               kSpecs)
                       .c_str(),
                   stdout);
        return 0;
    }
    if (args.positional.size() != 1) return report_usage(input_error("glint sweep: expected exactly one scene file"));
    auto out = args.get("--out");
    if (!out) return report_usage(input_error("glint sweep: --out DIR is required"));
    SweepOptions options;
    if (auto v = args.get("--shadings")) {
        auto list = parse_shading_list("--shadings", *v);
        if (!list) return report_usage(list.error());
        options.shadings = *list;
    }
    if (auto v = args.get("--levels")) {
        auto l = int_list("--levels", *v, 1, 512);
        if (!l) return report_usage(l.error());
        options.levels = *l;
    }
    if (auto v = args.get("--samples")) {
        auto l = int_list("--samples", *v, 1, 4096);
        if (!l) return report_usage(l.error());
        options.samples = *l;
    }
    if (auto v = args.get("--shadow-resolutions")) {
        auto l = int_list("--shadow-resolutions", *v, kMinShadowResolution, kMaxShadowResolution);
        if (!l) return report_usage(l.error());
        options.shadow_resolutions = *l;
    }
    if (auto v = args.get("--shadow-filters")) {
        std::stringstream ss(*v);
        std::string item;
        while (std::getline(ss, item, ',')) {
            ShadowFilter f = ShadowFilter::none;
            bool known = false;
            for (ShadowFilter c : {ShadowFilter::none, ShadowFilter::pcf, ShadowFilter::smooth})
                if (item == shadow_filter_name(c)) {
                    f = c;
                    known = true;
                }
            if (!known)
                return report_usage(
                    input_error("--shadow-filters: expected a list of none | pcf | smooth, got '" + item + "'"));
            options.shadow_filters.push_back(f);
        }
    }
    if (auto v = args.get("--shadow-biases")) {
        std::stringstream ss(*v);
        std::string item;
        while (std::getline(ss, item, ',')) {
            auto b = parse_double(item, "--shadow-biases", 0.0, kMaxShadowBias);
            if (!b) return report_usage(b.error());
            options.shadow_biases.push_back(*b);
        }
    }
    if (auto v = args.get("--frames")) {
        auto n = parse_int(*v, "--frames", 1, 1000);
        if (!n) return report_usage(n.error());
        options.frames = int(*n);
    }
    std::vector<double> autos;
    if (auto v = args.get("--auto")) {
        std::stringstream ss(*v);
        std::string item;
        while (std::getline(ss, item, ',')) {
            auto e = parse_double(item, "--auto", 1e-3, 255.0);
            if (!e) return report_usage(e.error());
            autos.push_back(*e);
        }
    }
    bool image_scope = false;
    if (auto v = args.get("--error-scope")) {
        if (*v != "image" && *v != "interior")
            return report_usage(input_error("--error-scope: expected image | interior, got '" + *v + "'"));
        image_scope = *v == "image";
    }
    if (Status s = check_scene_flags(args); !s) return report_usage(s.error());
    auto scene = load_scene_with_flags(args.positional[0], args, args.has("--quiet"));
    if (!scene) return report(scene.error());
    RendererOptions ro;
    ro.device.device = args.get("--device").value_or("");
    ro.device.only_default_driver = true;
    auto renderer = Renderer::create(ro);
    if (!renderer) return report(renderer.error());
    bool quiet = args.has("--quiet");
    auto result =
        glint::run_sweep(**renderer, *scene, options, quiet ? std::function<void(size_t, size_t)>{} : progress_bar);
    if (!result) return check_validation((*renderer)->validation_messages(), report(result.error()));

    std::ostringstream csv;
    // The shadow columns hold the setting each row rendered with (the scene's own where the axis
    // was not swept) and are empty when no light casts.
    csv << "shading,level,area_samples,median_ms,mean_error_255,max_error_255,psnr_db,ssim,work,pareto,image_error_"
           "255,shadow_resolution,shadow_filter,shadow_bias,shadow_work\n";
    for (const SweepPoint& p : result->points) {
        csv << shading_name(p.config.shading) << "," << p.config.tessellation << "," << p.config.area_samples << ","
            << p.median_ms << "," << p.mean_error << "," << p.max_error << "," << p.psnr << "," << p.ssim << ","
            << p.work << "," << (p.pareto ? 1 : 0) << "," << p.image_error << ",";
        if (result->has_shadows) {
            const ShadowSettings& own = scene->render.shadows;
            csv << (p.config.shadow_resolution > 0 ? p.config.shadow_resolution : own.resolution) << ","
                << shadow_filter_name(p.config.shadow_filter >= 0 ? ShadowFilter(p.config.shadow_filter) : own.filter)
                << "," << (p.config.shadow_bias >= 0 ? p.config.shadow_bias : own.bias) << "," << p.shadow_work;
        } else {
            csv << ",,,";
        }
        csv << "\n";
    }
    Chart chart;
    chart.title = args.get("--title").value_or(std::filesystem::path(args.positional[0]).filename().string()) +
                  ": error vs frame time (" + std::to_string(scene->render.width) + "x" +
                  std::to_string(scene->render.height) + ", lavapipe)";
    chart.x_label = "median warm frame time, ms (render + readback)";
    chart.y_label = image_scope ? "mean abs error vs ground truth, every pixel (1/255)"
                                : "mean abs error vs ground truth, silhouettes excluded (1/255)";
    chart.series = {"flat", "gouraud", "phong"};
    if (image_scope) {
        // The front by the chart's own error.
        std::vector<SweepPoint> by_image = result->points;
        for (SweepPoint& p : by_image) p.mean_error = p.image_error;
        mark_pareto(by_image);
        for (size_t i = 0; i < by_image.size(); ++i) result->points[i].pareto = by_image[i].pareto;
    }
    for (const SweepPoint& p : result->points)
        chart.points.push_back({p.median_ms, std::max(image_scope ? p.image_error : p.mean_error, 1e-3),
                                int(p.config.shading), configuration_label(p.config), p.pareto});
    // --auto: the per-object choice at each tolerance, timed and measured as the grid is.
    if (!autos.empty()) chart.series.push_back("auto, per object");
    for (double e : autos) {
        AutoQualityOptions aq;
        aq.tolerance = e;
        aq.image_scope = image_scope;
        auto c = choose_quality(**renderer, *scene, aq);
        if (!c) return check_validation((*renderer)->validation_messages(), report(c.error()));
        Scene chosen = apply_choice(*scene, *c);
        if (Status st = (*renderer)->prepare(chosen, Renderer::Target::rgba8); !st) return report(st.error());
        std::vector<double> times;
        for (int f = 0; f <= std::max(1, options.frames); ++f) {
            if (auto img = (*renderer)->draw8(); !img) return report(img.error());
            if (f > 0) times.push_back((*renderer)->stats().draw_ms); // the first paid the JIT
        }
        std::sort(times.begin(), times.end());
        double ms = times[times.size() / 2];
        ErrorSummary err = error_against_truth(c->image, result->truth, !image_scope, false);
        char label[32];
        std::snprintf(label, sizeof label, "auto %g", e);
        chart.points.push_back({ms, std::max(err.mean, 1e-3), 3, label, false});
        csv << "auto " << e << ",per-object,," << ms << ","
            << error_against_truth(c->image, result->truth, true, false).mean << ",,,," << c->work << ",,"
            << error_against_truth(c->image, result->truth, false, false).mean << ",";
        if (c->shadows)
            csv << c->shadow_resolution << "," << shadow_filter_name(c->shadow_filter) << ","
                << scene->render.shadows.bias << "," << c->shadow_work << "\n";
        else
            csv << ",,,\n";
        if (!quiet) std::printf("auto %g: %.2f ms, error %.3f/255 (%s)\n", e, ms, err.mean, c->reason.c_str());
    }
    std::filesystem::path dir(*out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return report_output(runtime_error("cannot create " + dir.string() + ": " + ec.message()));
    std::string csv_text = csv.str(), svg = chart_svg(chart);
    if (Status s = write_file_atomic(dir / "sweep.csv", csv_text.data(), csv_text.size()); !s)
        return report_output(s.error());
    if (Status s = write_file_atomic(dir / "sweep.svg", svg.data(), svg.size()); !s) return report_output(s.error());
    if (Status s = write_png(dir / "sweep.png", chart_png(chart)); !s) return report_output(s.error());
    if (!quiet) {
        std::printf("%s: %zu configurations, truth %.0f ms -> %s/sweep.{csv,svg,png}\nPareto front:\n",
                    args.positional[0].c_str(), result->points.size(), result->truth_ms, dir.string().c_str());
        for (const SweepPoint& p : result->points)
            if (p.pareto)
                std::printf("  %-12s %8.2f ms  mean %.3f/255  max %.1f/255\n", configuration_label(p.config).c_str(),
                            p.median_ms, p.mean_error, p.max_error);
    }
    return check_validation((*renderer)->validation_messages(), 0);
}

} // namespace glint::cli
