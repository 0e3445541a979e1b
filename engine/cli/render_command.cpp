#include "cli/args.h"
#include "cli/commands.h"
#include "cli/diff_flags.h"
#include "cli/scene_flags.h"

#include "accuracy/auto_quality.h"
#include "accuracy/sweep.h"
#include "io/image_io.h"
#include "io/output_file.h"
#include "metrics/diff_policy.h"

#include <glint/compare.h>
#include "truth/ground_truth.h"

#include <glint/renderer.h>

#include <nlohmann/json.hpp>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <filesystem>

namespace glint::cli {

namespace {

const std::vector<OptionSpec> kOwnSpecs = {
    {"--output", "-o", "OUT.png", "PNG to write (8-bit RGBA, linear unless --srgb)"},
    {"--out-dir", "", "DIR", "batch: render every SCENE given, in one process, to DIR/<scene name>.png"},
    {"--float", "", "OUT.pfm", "also write a float image (PFM, linear, clamped to [0,1])"},
    {"--quality", "", "MODE", "auto: the cheapest shading/tessellation/area samples under --tolerance"},
    {"--tolerance", "", "E", "with --quality auto: mean abs error vs the ground truth, 1/255 units (default 1)"},
    {"--error", "", "", "also report the error against the ground truth (renders it on the CPU)"},
    {"--reference", "", "GOLDEN.png", "compare the PNG with a golden image; exit codes as glint diff"},
    {"--update-reference", "", "", "write the golden when it is missing or differs (never when CI is set)"},
    {"--device", "", "NAME|INDEX", "Vulkan device (default: lavapipe, the CPU device; see glint info)"},
    {"--no-pipeline-cache", "", "", "do not read or write the on-disk VkPipelineCache"},
    {"--quiet", "-q", "", "print nothing on success"},
    {"--benchmark", "", "N", "after the image, render N warm frames and print one JSON object with their median "
                             "and min ms, the start-up breakdown, device, triangles and lights (stdout)"},
};

const std::vector<OptionSpec> kSpecs = concat(concat(kOwnSpecs, scene_flag_specs()), diff_policy_specs());

Status check_extension(const std::string& flag, const std::filesystem::path& p, const char* ext) {
    std::string e = p.extension().string();
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (e != ext) return input_error(flag + " " + p.string() + ": expected a " + ext + " file name");
    return Ok{};
}

bool env_on(const char* name) {
    const char* v = std::getenv(name);
    return v && *v && std::string(v) != "0" && std::string(v) != "false";
}

// The --reference step, through compare.h: 0 pass, 1 warn, 2 fail, 3 mismatch, 4 missing or
// unreadable golden (as glint diff); 73 when an updated golden cannot be written.
int compare_with_reference(const Image8& image, const std::filesystem::path& golden, const DiffPolicy& policy,
                           bool update, bool quiet) {
    auto write_golden = [&](const char* what) {
        if (Status s = write_png(golden, image, 9); !s) return report_output(s.error());
        if (!quiet) std::printf("%s reference %s\n", what, golden.string().c_str());
        return 0;
    };
    CompareOptions options;
    options.policy = policy;
    options.ssim = false;
    Comparison c = compare_with_golden("render", golden, image, options);
    std::error_code ec;
    if (update && !std::filesystem::exists(golden, ec)) return write_golden("wrote new");
    if (update && c.code != DiffCode::pass) return write_golden("updated");
    if (!c.metrics) {
        std::fprintf(stderr, "glint: %s: %s%s\n", golden.string().c_str(), c.reason.c_str(),
                     c.code == DiffCode::unreadable && !std::filesystem::exists(golden, ec)
                         ? " (look at the render, then add --update-reference to write it)"
                         : "");
        return int(c.code);
    }
    if (!quiet || c.code != DiffCode::pass)
        std::fprintf(c.code == DiffCode::pass ? stdout : stderr, "%s: %s against %s: max %.2f/255 at %d,%d%s%s\n",
                     diff_code_name(c.code), "render", golden.string().c_str(), c.metrics->overall.max_abs * 255,
                     c.metrics->overall.x, c.metrics->overall.y, c.reason.empty() ? "" : "; ", c.reason.c_str());
    return int(c.code);
}

} // namespace

int run_render(const std::vector<std::string>& argv) {
    auto parsed = parse_args(argv, kSpecs, "glint render");
    if (!parsed) return report_usage(parsed.error());
    const Args& args = *parsed;
    if (args.help) {
        std::fputs(format_help("glint render SCENE -o OUT.png [options]",
                               "Renders SCENE (a glint scene .json, or a model file: .gltf, .glb, .obj) offscreen "
                               "with Vulkan and writes a PNG and/or a float image. A model file gets a camera framing "
                               "it and, if it has no lights, a default light rig (docs/scene-format.md). Options "
                               "override the scene file. Output files are written whole or not at all.\n\n"
                               "With --out-dir, renders every SCENE given (glint render a.json b.json ... --out-dir "
                               "DIR) in one process, sharing the device and pipelines. With --reference, the exit "
                               "code is the comparison's, as glint diff's.",
                               kSpecs).c_str(), stdout);
        std::fputs(exit_code_help(), stdout);
        return 0;
    }
    if (args.has("--out-dir")) return run_render_batch(args);
    if (args.positional.size() != 1)
        return report_usage(input_error("glint render: expected exactly one scene file (see glint render --help; "
                                        "several scenes need --out-dir DIR)"));
    auto png = args.get("--output");
    auto pfm = args.get("--float");
    auto reference = args.get("--reference");
    if (!png && !pfm && !reference)
        return report_usage(input_error("glint render: nothing to write: give -o OUT.png and/or --float OUT.pfm"));
    if (png) if (Status s = check_extension("-o", *png, ".png"); !s) return report_usage(s.error());
    if (pfm) if (Status s = check_extension("--float", *pfm, ".pfm"); !s) return report_usage(s.error());
    if (reference) if (Status s = check_extension("--reference", *reference, ".png"); !s) return report_usage(s.error());
    // Outputs that may not be replaced (a device, a FIFO, ...) are refused before any work, so
    // nothing is written when one of two outputs is refused.
    for (const auto& out : {png, pfm})
        if (out) if (auto c = check_output_target(*out); !c) return report(c.error());
    if (args.has("--update-reference") && !reference)
        return report_usage(input_error("glint render: --update-reference needs --reference GOLDEN.png"));
    auto policy = parse_diff_policy(args);
    if (!policy) return report_usage(policy.error());
    bool quiet = args.has("--quiet");
    bool auto_quality = false;
    AutoQualityOptions aq;
    if (auto v = args.get("--quality")) {
        if (*v != "auto" && *v != "scene")
            return report_usage(input_error("--quality: expected auto | scene, got '" + *v + "'"));
        auto_quality = *v == "auto";
    }
    if (auto v = args.get("--tolerance")) {
        if (!auto_quality) return report_usage(input_error("--tolerance goes with --quality auto"));
        auto e = parse_double(*v, "--tolerance", 1e-3, 255.0);
        if (!e) return report_usage(e.error());
        aq.tolerance = *e;
    }

    long benchmark_frames = 0;
    if (auto v = args.get("--benchmark")) {
        auto n = parse_int(*v, "--benchmark", 1, 100000);
        if (!n) return report_usage(n.error());
        benchmark_frames = *n;
        if (!png && !reference) return report_usage(input_error("--benchmark times the 8-bit image: give -o OUT.png"));
    }
    if (args.has("--update-reference") && env_on("CI"))
        return report_usage(input_error("glint render: --update-reference refused: CI is set, and a CI run must never "
                                        "write goldens"));
    if (Status s = check_scene_flags(args); !s) return report_usage(s.error());

    auto scene = load_scene_with_flags(args.positional[0], args, quiet);
    if (!scene) return report(scene.error());

    RendererOptions options;
    options.device.device = args.get("--device").value_or("");
    options.device.only_default_driver = true;
    options.pipeline_cache = !args.has("--no-pipeline-cache");
    using Clock = std::chrono::steady_clock;
    auto ms_since = [](Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); };
    auto t_create = Clock::now();
    auto renderer = Renderer::create(options);
    if (!renderer) return report(renderer.error());
    Renderer& r = **renderer;
    double create_ms = ms_since(t_create);
    auto finish = [&](int code) { return check_validation(r.validation_messages(), code); };

    if (auto_quality) {
        auto choice = choose_quality(r, *scene, aq);
        if (!choice) return finish(report(choice.error()));
        if (!quiet) std::printf("quality auto: %s\n", choice->reason.c_str());
        *scene = apply_configuration(*scene, choice->config);
    }

    // Render everything first, then write: a failure leaves no output at all.
    std::optional<Image8> image8;
    std::optional<ImageF> imagef;
    FrameStats stats;
    if (png || reference) {
        auto image = r.render(*scene);
        if (!image) return finish(report(image.error()));
        image8 = std::move(image.value());
        stats = r.stats();
    }
    if (pfm || args.has("--error")) {
        auto image = r.render_float(*scene);
        if (!image) return finish(report(image.error()));
        imagef = std::move(image.value());
        if (!png && !reference) stats = r.stats();
    }
    // --benchmark: N more frames of the prepared scene (the first one, which paid the JIT, made
    // the image). Timed like glint_frames: draw, submit, wait, readback into an image.
    std::vector<double> frame_ms;
    for (long i = 0; i < benchmark_frames; ++i) {
        auto t0 = Clock::now();
        auto frame = r.draw8();
        frame_ms.push_back(ms_since(t0));
        if (!frame) return finish(report(frame.error()));
    }
    auto t_write = Clock::now();
    if (png) if (Status s = write_png(*png, *image8); !s) return finish(report_output(s.error()));
    if (pfm) if (Status s = write_pfm(*pfm, *imagef); !s) return finish(report_output(s.error()));
    double write_ms = ms_since(t_write);
    if (benchmark_frames > 0) {
        std::vector<double> sorted = frame_ms;
        std::sort(sorted.begin(), sorted.end());
        size_t n = sorted.size();
        double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
        nlohmann::ordered_json j;
        j["scene"] = args.positional[0];
        j["device"] = r.device().name;
        j["driver"] = r.device().driver_info;
        j["width"] = scene->render.width;
        j["height"] = scene->render.height;
        j["shading"] = shading_summary(*scene);
        j["msaa"] = scene->render.msaa;
        j["triangles"] = stats.triangles;
        j["lights"] = stats.lights;
        j["lights_per_pixel"] = stats.lights_per_pixel;
        j["light_rects"] = stats.light_rects;
        j["pipelines"] = stats.pipelines_used;
        j["frames"] = benchmark_frames;
        j["median_ms"] = median;
        j["min_ms"] = sorted.front();
        StartupStats st = r.startup();
        // first_frame_ms includes lavapipe's JIT of the pipelines on their first draw; the warm
        // frames' median is the rest of it.
        j["startup"] = {{"device_ms", create_ms},         {"instance_ms", st.instance_ms},
                        {"enumerate_ms", st.enumerate_ms}, {"vk_device_ms", st.device_ms},
                        {"prepare_ms", stats.prepare_ms},  {"first_frame_ms", stats.draw_ms},
                        {"jit_estimate_ms", std::max(0.0, stats.draw_ms - median)}, {"write_ms", write_ms}};
        std::printf("%s\n", j.dump().c_str());
    }
    if (!quiet && benchmark_frames == 0) {
        // Where a process's time goes: device creation, scene upload + pipeline, the frame
        // (including lavapipe's shader JIT on a pipeline's first draw), encoding and writing.
        std::printf("%s: %dx%d %s on %s, %u triangles, %u lights; device %.1f ms, prepare %.1f ms, draw %.1f ms, "
                    "write %.1f ms%s%s%s%s\n",
                    args.positional[0].c_str(), scene->render.width, scene->render.height,
                    shading_summary(*scene).c_str(), r.device().name.c_str(), stats.triangles, stats.lights,
                    create_ms, stats.prepare_ms, stats.draw_ms, write_ms, png || pfm ? " -> " : "",
                    png ? png->c_str() : "", png && pfm ? ", " : "", pfm ? pfm->c_str() : "");
    }
    if (args.has("--error")) {
        Scene truth_scene = *scene;
        truth_scene.render.msaa = 1;
        GroundTruth truth = render_ground_truth(truth_scene);
        ErrorSummary e = error_against_truth(*imagef, truth);
        std::printf("error vs ground truth (%.0f ms on the CPU): mean %.3f/255, max %.1f/255, PSNR %.1f dB, SSIM %.5f "
                    "(RGB, silhouette pixels excluded%s)\n",
                    truth.stats.ms, e.mean, e.max, e.psnr, e.ssim,
                    scene->render.msaa == 4 ? "; rendered with 4x MSAA, the truth samples pixel centres" : "");
    }
    int code = 0;
    if (reference) code = compare_with_reference(*image8, *reference, *policy, args.has("--update-reference"), quiet);
    return finish(code);
}

} // namespace glint::cli
