#include "cli/args.h"
#include "cli/commands.h"
#include "cli/scene_flags.h"

#include "accuracy/motion_study.h"
#include "io/image_io.h"
#include "report/motion_report.h"

#include <glint/renderer.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace glint::cli {

namespace {

const std::vector<OptionSpec> kOwnSpecs = {
    {"--out", "-o", "DIR", "folder for motion.csv, motion.json, the charts and motion_strip.png (created)"},
    {"--move", "", "WHAT", "light:N (index) or object:N / object:NAME: what moves (required)"},
    {"--from", "", "X,Y,Z",
     "light: start position (directional: direction), default its own; object: start offset, default 0,0,0"},
    {"--to", "", "X,Y,Z", "light: end position (directional: direction), required; object: end offset, default --from"},
    {"--spin", "", "DEG", "object: total turn about --axis through its origin over the path, default 0"},
    {"--axis", "", "X,Y,Z", "object: turning axis, default 0,1,0"},
    {"--frames", "", "K", "frames along the path, first and last included, default 60"},
    {"--shadings", "", "LIST", "comma-separated, default flat,gouraud,phong"},
    {"--levels", "", "LIST", "tessellation levels (0: the scene's own), default 0; one row per shading x level"},
    {"--strip", "", "N", "frames in the image strip, evenly spaced, default 8"},
    {"--title", "", "TEXT", "chart and strip title (default: the scene file)"},
    {"--device", "", "NAME|INDEX", "Vulkan device (default: lavapipe)"},
    {"--quiet", "-q", "", "no progress or summary"},
};

const std::vector<OptionSpec> kSpecs = concat(kOwnSpecs, scene_flag_specs());

Result<dvec3> parse_vec3(const std::string& flag, const std::string& text) {
    std::stringstream ss(text);
    std::string item;
    std::vector<double> v;
    while (std::getline(ss, item, ',')) {
        auto d = parse_double(item, flag, -1e6, 1e6);
        if (!d) return d.error();
        v.push_back(*d);
    }
    if (v.size() != 3) return input_error(flag + ": expected X,Y,Z, got '" + text + "'");
    return dvec3(v[0], v[1], v[2]);
}

// --move, --from, --to, --spin, --axis, --frames against the loaded scene.
Result<MotionPath> motion_path(const Args& args, const Scene& scene) {
    MotionPath path;
    std::string move = args.get("--move").value_or("");
    auto colon = move.find(':');
    std::string kind = move.substr(0, colon), which = colon == std::string::npos ? "" : move.substr(colon + 1);
    if ((kind != "light" && kind != "object") || which.empty())
        return input_error("--move: expected light:N, object:N or object:NAME, got '" + move + "'");
    path.target = kind == "light" ? MotionPath::Target::light : MotionPath::Target::object;
    bool numeric = which.find_first_not_of("0123456789") == std::string::npos;
    if (path.target == MotionPath::Target::object && !numeric) {
        size_t i = 0;
        while (i < scene.objects.size() && scene.objects[i].name != which) ++i;
        if (i == scene.objects.size()) return input_error("--move: the scene has no object named '" + which + "'");
        path.index = i;
    } else {
        auto n = parse_int(which, "--move " + kind, 0, 1 << 20);
        if (!n) return n.error();
        path.index = size_t(*n);
    }
    if (auto v = args.get("--frames")) {
        auto n = parse_int(*v, "--frames", 2, 10000);
        if (!n) return n.error();
        path.frames = int(*n);
    }
    if (path.target == MotionPath::Target::light) {
        if (path.index < scene.lights.size()) {
            const Light& l = scene.lights[path.index];
            path.from = l.type == LightType::directional ? l.direction
                        : l.type == LightType::area      ? l.center
                                                         : l.position;
        }
        if (!args.get("--to")) return input_error("--to: a light path needs an end point");
    }
    if (auto v = args.get("--from")) {
        auto p = parse_vec3("--from", *v);
        if (!p) return p.error();
        path.from = *p;
    }
    path.to = path.from;
    if (auto v = args.get("--to")) {
        auto p = parse_vec3("--to", *v);
        if (!p) return p.error();
        path.to = *p;
    }
    if (auto v = args.get("--spin")) {
        auto d = parse_double(*v, "--spin", -36000, 36000);
        if (!d) return d.error();
        path.spin_deg = *d;
    }
    if (auto v = args.get("--axis")) {
        auto p = parse_vec3("--axis", *v);
        if (!p) return p.error();
        path.axis = *p;
    }
    if (Status s = check_motion(scene, path); !s) return s.error();
    return path;
}

} // namespace

int run_motion(const std::vector<std::string>& argv) {
    auto parsed = parse_args(argv, kSpecs, "glint motion");
    if (!parsed) return report_usage(parsed.error());
    const Args& args = *parsed;
    if (args.help) {
        std::fputs(
            format_help("glint motion SCENE --out DIR --move light:N|object:N [--from X,Y,Z] --to X,Y,Z [options]",
                        "Moves one light or one object in small steps (linear in the frame number) and renders "
                        "every frame in each shading x tessellation level and as the ground truth, then "
                        "measures each method's frame-to-frame stability against the truth's: peak highlight "
                        "flicker, highlight position jitter, spot edge offset and crawl, flat facet flashing "
                        "(definitions: docs/motion.md). Writes motion.csv (per frame), motion.json (summary), "
                        "per-frame charts motion_{peak,position,flash,edge}.{svg,png} and motion_strip.png "
                        "(frames side by side, the truth above each method).",
                        kSpecs)
                .c_str(),
            stdout);
        return 0;
    }
    if (args.positional.size() != 1) return report_usage(input_error("glint motion: expected exactly one scene file"));
    auto out = args.get("--out");
    if (!out) return report_usage(input_error("glint motion: --out DIR is required"));
    if (!args.get("--move")) return report_usage(input_error("glint motion: --move light:N or object:N is required"));
    std::vector<Shading> shadings = {Shading::flat, Shading::gouraud, Shading::phong};
    if (auto v = args.get("--shadings")) {
        auto list = parse_shading_list("--shadings", *v);
        if (!list) return report_usage(list.error());
        shadings = *list;
    }
    std::vector<int> levels = {0};
    if (auto v = args.get("--levels")) {
        auto l = int_list("--levels", *v, 0, 512);
        if (!l) return report_usage(l.error());
        levels = *l;
    }
    MotionOptions options;
    options.configs.clear();
    for (int level : levels)
        for (Shading s : shadings) options.configs.push_back({s, level, 0});
    if (options.configs.size() > 6)
        return report_usage(input_error("--shadings x --levels: at most 6 configurations (chart colours)"));
    if (auto v = args.get("--strip")) {
        auto n = parse_int(*v, "--strip", 0, 64);
        if (!n) return report_usage(n.error());
        options.strip_frames = int(*n);
    }
    if (Status s = check_scene_flags(args); !s) return report_usage(s.error());
    bool quiet = args.has("--quiet");
    auto scene = load_scene_with_flags(args.positional[0], args, quiet);
    if (!scene) return report(scene.error());
    auto path = motion_path(args, *scene);
    if (!path) return report_usage(path.error());
    RendererOptions ro;
    ro.device.device = args.get("--device").value_or("");
    ro.device.only_default_driver = true;
    auto renderer = Renderer::create(ro);
    if (!renderer) return report(renderer.error());
    auto progress = [](int done, int total) {
        if (done == total || done % 10 == 0) std::fprintf(stderr, "  %d/%d frames\n", done, total);
    };
    auto study = run_motion_study(**renderer, *scene, *path, options,
                                  quiet ? std::function<void(int, int)>{} : std::function<void(int, int)>(progress));
    if (!study) return check_validation((*renderer)->validation_messages(), report(study.error()));

    std::string title = args.get("--title").value_or(std::filesystem::path(args.positional[0]).filename().string());
    std::string description = describe_motion(*scene, *path);
    std::filesystem::path dir(*out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return report_output(runtime_error("cannot create " + dir.string() + ": " + ec.message()));
    std::vector<std::pair<std::string, std::string>> texts = {
        {"motion.csv", motion_csv(*study)},
        {"motion.json", motion_json(*study, description, scene->render.width, scene->render.height)}};
    std::vector<Chart> charts = motion_charts(*study, title);
    for (size_t i = 0; i < charts.size(); ++i)
        texts.push_back({std::string(motion_chart_names[i]) + ".svg", chart_svg(charts[i])});
    for (const auto& [name, text] : texts)
        if (Status s = write_file_atomic(dir / name, text.data(), text.size()); !s) return report_output(s.error());
    for (size_t i = 0; i < charts.size(); ++i)
        if (Status s = write_png(dir / (std::string(motion_chart_names[i]) + ".png"), chart_png(charts[i])); !s)
            return report_output(s.error());
    if (options.strip_frames > 0)
        if (Status s = write_png(dir / "motion_strip.png", motion_strip(*study, title + ": " + description)); !s)
            return report_output(s.error());
    if (!quiet) {
        std::printf("%s: %s, %dx%d; truth %.0f ms, renders %.0f ms -> %s/\n", args.positional[0].c_str(),
                    description.c_str(), scene->render.width, scene->render.height, study->truth_ms, study->render_ms,
                    dir.string().c_str());
        std::fputs(motion_table(*study).c_str(), stdout);
    }
    return check_validation((*renderer)->validation_messages(), 0);
}

} // namespace glint::cli
