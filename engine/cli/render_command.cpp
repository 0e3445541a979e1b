#include "cli/args.h"
#include "cli/commands.h"
#include "cli/diff_flags.h"
#include "cli/scene_flags.h"

#include "accuracy/auto_quality.h"
#include "accuracy/sweep.h"
#include "io/file_extension.h"
#include "io/image_io.h"
#include "io/output_file.h"
#include "io/provenance.h"
#include "metrics/diff_policy.h"
#include "model/shadow_maps.h"
#include "model/tone_map.h"

#include <glint/compare.h>
#include "truth/ground_truth.h"

#include <glint/renderer.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>

#include <unistd.h>

namespace glint::cli {

namespace {

const std::vector<OptionSpec> kOwnSpecs = {
    {"--output", "-o", "OUT",
     "image to write, by extension: .png (RGBA, 8-bit, linear unless --srgb), .exr (RGBA "
     "half, or --exr-type float; HDR), .pfm (RGB float; HDR); '-' writes the PNG to stdout"},
    {"--out-dir", "", "DIR", "batch: render every SCENE given, in one process, to DIR/<scene name>.png"},
    {"--float", "", "OUT", "also write a float image: .pfm or .exr (linear, HDR: not clamped)"},
    {"--png-depth", "", "8|16",
     "PNG bits per channel (16: from the float render, clamped, round(v*65535); "
     "default 8)"},
    {"--exr-type", "", "half|float", "EXR channel type (default half: 11 significant bits, at most 65504)"},
    {"--background", "", "scene|transparent",
     "transparent: alpha 0 where nothing was drawn (PNG straight "
     "alpha, EXR premultiplied; PFM has no alpha); default scene"},
    {"--json", "", "", "print one JSON object describing the render on stdout (and nothing else there)"},
    {"--quality", "", "MODE",
     "auto: per object the cheapest shading and tessellation, per area light the fewest samples, and msaa, under "
     "--tolerance"},
    {"--tolerance", "", "E", "with --quality auto: mean abs error vs the ground truth, 1/255 units (default 1)"},
    {"--tolerance-scope", "", "S",
     "image (every pixel, edges against pixel coverage; default) | interior (silhouettes excluded)"},
    {"--error", "", "", "also report the error against the ground truth (renders it on the CPU)"},
    {"--reference", "", "GOLDEN.png", "compare the PNG with a golden image; exit codes as glint diff"},
    {"--update-reference", "", "", "write the golden when it is missing or differs (never when CI is set)"},
    {"--device", "", "NAME|INDEX", "Vulkan device (default: lavapipe, the CPU device; see glint info)"},
    {"--no-pipeline-cache", "", "", "do not read or write the on-disk VkPipelineCache"},
    {"--quiet", "-q", "", "print nothing on success"},
    {"--benchmark", "", "N",
     "after the image, render N warm frames and print one JSON object with their median "
     "and min ms, the start-up breakdown, device, triangles and lights (stdout)"},
};

const std::vector<OptionSpec> kSpecs = concat(concat(kOwnSpecs, scene_flag_specs()), diff_policy_specs());

bool env_on(const char* name) {
    const char* v = std::getenv(name);
    return v && *v && std::string(v) != "0" && std::string(v) != "false";
}

// The arguments that shape the image, for provenance: the command line without the flags that only
// say where outputs go or what is printed, so the same render to another file name (or with -q)
// gives the same bytes. Arguments with characters a shell treats specially are single-quoted.
std::string image_options(const std::vector<std::string>& argv) {
    static const std::set<std::string> with_value = {"-o",        "--output",    "--float",
                                                     "--out-dir", "--reference", "--benchmark"};
    static const std::set<std::string> boolean = {"--update-reference",  "--quiet", "-q", "--json",
                                                  "--no-pipeline-cache", "--error"};
    std::string out = "render";
    for (size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        const std::string name = a.substr(0, a.find('='));
        if (with_value.count(name) || boolean.count(name)) {
            if (with_value.count(a) && i + 1 < argv.size()) ++i; // "--flag value"
            continue;
        }
        const bool plain = !a.empty() && std::all_of(a.begin(), a.end(), [](unsigned char c) {
            return std::isalnum(c) || std::strchr("_./:=,+-@%", c);
        });
        std::string quoted = "'";
        for (char c : a) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
        out += " " + (plain ? a : quoted + "'");
    }
    return out;
}

// The shadow settings as the scene file spells them (render.shadows), plus the lights that cast,
// for --json and --benchmark; only called when a light casts, so a render without shadows prints
// what it printed before.
nlohmann::ordered_json shadow_summary(const Scene& scene) {
    const ShadowSettings& s = scene.render.shadows;
    nlohmann::ordered_json casting = nlohmann::ordered_json::array();
    for (size_t i = 0; i < scene.lights.size(); ++i)
        if (casts_shadows(scene, scene.lights[i])) casting.push_back(i);
    return {{"all", s.all},
            {"lights", casting},
            {"resolution", s.resolution},
            {"bias", s.bias},
            {"slope_bias", s.slope_bias},
            {"filter", shadow_filter_name(s.filter)},
            {"area", s.area == AreaShadows::shared ? "shared" : "per_sample"}};
}

// Writes bytes to standard output (`-o -`), whole; a terminal is refused before any work.
Status write_stdout(const std::vector<uint8_t>& bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(STDOUT_FILENO, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
            return runtime_error(std::string("cannot write the image to standard output: ") + std::strerror(errno));
        done += size_t(n);
    }
    return Ok{};
}

// One image file to write.
struct Output {
    std::string flag; // "-o" or "--float", for messages
    std::filesystem::path path;
    ImageFormat format = ImageFormat::png;
    bool to_stdout = false;
    const char* format_name() const {
        return format == ImageFormat::png ? "png" : format == ImageFormat::exr ? "exr" : "pfm";
    }
};

// The --reference step, through compare.h: 0 pass, 1 warn, 2 fail, 3 mismatch, 4 missing or
// unreadable golden (as glint diff); 73 when an updated golden cannot be written. Messages go to
// `out` (stdout, or stderr when stdout carries the image or JSON); `summary` receives the verdict.
int compare_with_reference(const Image8& image, const std::filesystem::path& golden, const DiffPolicy& policy,
                           bool update, bool quiet, const std::vector<ImageText>& provenance, FILE* out,
                           nlohmann::ordered_json& summary) {
    summary["path"] = golden.string();
    auto write_golden = [&](const char* what) {
        if (Status s = write_png(golden, image, 9, provenance); !s) return report_output(s.error());
        if (!quiet) std::fprintf(out, "%s reference %s\n", what, golden.string().c_str());
        summary["written"] = what;
        summary["verdict"] = diff_code_name(DiffCode::pass);
        return 0;
    };
    CompareOptions options;
    options.policy = policy;
    options.ssim = false;
    Comparison c = compare_with_golden("render", golden, image, options);
    std::error_code ec;
    if (update && !std::filesystem::exists(golden, ec)) return write_golden("wrote new");
    if (update && c.code != DiffCode::pass) return write_golden("updated");
    summary["verdict"] = diff_code_name(c.code);
    if (!c.reason.empty()) summary["reason"] = c.reason;
    if (!c.metrics) {
        std::fprintf(stderr, "glint: %s: %s%s\n", golden.string().c_str(), c.reason.c_str(),
                     c.code == DiffCode::unreadable && !std::filesystem::exists(golden, ec)
                         ? " (look at the render, then add --update-reference to write it)"
                         : "");
        return int(c.code);
    }
    summary["max_abs"] = c.metrics->overall.max_abs;
    summary["max_at"] = {c.metrics->overall.x, c.metrics->overall.y};
    if (!quiet || c.code != DiffCode::pass)
        std::fprintf(c.code == DiffCode::pass ? out : stderr, "%s: %s against %s: max %.2f/255 at %d,%d%s%s\n",
                     diff_code_name(c.code), "render", golden.string().c_str(), c.metrics->overall.max_abs * 255,
                     c.metrics->overall.x, c.metrics->overall.y, c.reason.empty() ? "" : "; ", c.reason.c_str());
    if (c.code != DiffCode::pass && c.code != DiffCode::warn) {
        // Where the golden came from, when it says (images glint wrote carry it).
        if (auto text = read_image_text(golden))
            for (const ImageText& t : *text)
                if (is_provenance_key(t.key)) std::fprintf(stderr, "  golden %s: %s\n", t.key.c_str(), t.value.c_str());
    }
    return int(c.code);
}

} // namespace

int run_render(const std::vector<std::string>& argv) {
    auto parsed = parse_args(argv, kSpecs, "glint render");
    if (!parsed) return report_usage(parsed.error());
    const Args& args = *parsed;
    if (args.help) {
        std::fputs(format_help(
                       "glint render SCENE -o OUT.png|OUT.exr|OUT.pfm|- [options]",
                       "Renders SCENE (a glint scene .json, '-' for a .json scene on stdin, or a model file: "
                       ".gltf, .glb, .obj) offscreen with Vulkan and writes a PNG, EXR and/or PFM. A model "
                       "file gets a camera framing it (unless it has one; --camera auto frames it anyway) "
                       "and, if it has no lights, a default light rig, as does a scene that places a model "
                       "and has no lights (docs/scene-format.md). Options override the scene file; the "
                       "camera flags are applied before the rig is set in the camera's frame. Output files are written "
                       "whole or not at all. PNG and EXR files record what made them (glint version and "
                       "commit, device, driver, these options, the scene's SHA-256) as text; glint diff "
                       "prints it on a mismatch.\n\n"
                       "Output transform, per pixel: colour x 2^--exposure, then --tone-map, then the "
                       "clamp to [0,1], then the sRGB encode with --srgb. EXR and PFM files (-o or "
                       "--float) are HDR: the clamp is left out, so with --tone-map none a surface lit "
                       "above 1 keeps its value (EXR half holds up to 65504). PNG, 16-bit included, is "
                       "display-referred and clamped. --error measures against a ground truth put "
                       "through the same exposure, tone map and clamp, i.e. what a viewer sees.\n\n"
                       "With --out-dir, renders every SCENE given (glint render a.json b.json ... --out-dir "
                       "DIR) in one process, sharing the device and pipelines. With --reference, the exit "
                       "code is the comparison's, as glint diff's.",
                       kSpecs)
                       .c_str(),
                   stdout);
        std::fputs(exit_code_help(), stdout);
        return 0;
    }
    if (args.has("--out-dir")) return run_render_batch(args);
    if (args.positional.size() != 1)
        return report_usage(input_error("glint render: expected exactly one scene file (see glint render --help; "
                                        "several scenes need --out-dir DIR)"));
    auto reference = args.get("--reference");
    const bool json = args.has("--json");
    std::vector<Output> outputs;
    for (const char* flag : {"--output", "--float"}) {
        auto v = args.get(flag);
        if (!v) continue;
        Output o;
        o.flag = std::string(flag) == "--output" ? "-o" : flag;
        o.path = *v;
        if (*v == "-" && o.flag == "-o") {
            o.to_stdout = true;
        } else {
            auto format = image_format_for(o.path);
            if (!format) return report_usage(input_error(o.flag + " " + format.error().message));
            o.format = *format;
            if (o.flag == "--float" && o.format == ImageFormat::png)
                return report_usage(input_error("--float " + *v + ": expected a .pfm or .exr file name"));
        }
        outputs.push_back(o);
    }
    if (outputs.empty() && !reference)
        return report_usage(input_error("glint render: nothing to write: give -o OUT.png (or .exr, .pfm, -) and/or "
                                        "--float OUT.pfm"));
    if (reference) {
        if (lower_extension(*reference) != ".png")
            return report_usage(input_error("--reference " + *reference + ": expected a .png file name"));
    }
    const bool to_stdout = std::any_of(outputs.begin(), outputs.end(), [](const Output& o) { return o.to_stdout; });
    if (to_stdout && json)
        return report_usage(input_error("glint render: -o - and --json both want stdout; write the image to a file"));
    if (to_stdout && ::isatty(STDOUT_FILENO))
        return report_usage(input_error("glint render: -o -: stdout is a terminal; redirect it to a file or a pipe"));
    // Outputs that may not be replaced (a device, a FIFO, ...) are refused before any work, so
    // nothing is written when one of two outputs is refused.
    for (const Output& o : outputs)
        if (!o.to_stdout)
            if (auto c = check_output_target(o.path); !c) return report(c.error());
    if (args.has("--update-reference") && !reference)
        return report_usage(input_error("glint render: --update-reference needs --reference GOLDEN.png"));
    ImageWriteOptions write;
    if (auto v = args.get("--png-depth")) {
        if (*v != "8" && *v != "16")
            return report_usage(input_error("--png-depth: expected 8 or 16, got '" + *v + "'"));
        write.png_depth = *v == "8" ? 8 : 16;
    }
    if (auto v = args.get("--exr-type")) {
        if (*v != "half" && *v != "float")
            return report_usage(input_error("--exr-type: expected half or float, got '" + *v + "'"));
        write.exr_type = *v == "half" ? ExrType::half : ExrType::float32;
    }
    bool transparent = false;
    if (auto v = args.get("--background")) {
        if (*v != "transparent" && *v != "scene")
            return report_usage(input_error("--background: expected scene or transparent, got '" + *v + "'"));
        transparent = *v == "transparent";
    }
    auto policy = parse_diff_policy(args);
    if (!policy) return report_usage(policy.error());
    bool quiet = args.has("--quiet");
    // Human-readable lines go to stdout unless stdout carries the image or the JSON.
    FILE* const info = to_stdout || json ? stderr : stdout;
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
    if (auto v = args.get("--tolerance-scope")) {
        if (!auto_quality) return report_usage(input_error("--tolerance-scope goes with --quality auto"));
        if (*v != "image" && *v != "interior")
            return report_usage(input_error("--tolerance-scope: expected image | interior, got '" + *v + "'"));
        aq.image_scope = *v == "image";
    }

    long benchmark_frames = 0;
    if (auto v = args.get("--benchmark")) {
        auto n = parse_int(*v, "--benchmark", 1, 100000);
        if (!n) return report_usage(n.error());
        benchmark_frames = *n;
        if (json) return report_usage(input_error("--benchmark prints its own JSON object; leave out --json"));
        if (to_stdout) return report_usage(input_error("--benchmark prints to stdout; write the image to a file"));
    }
    if (args.has("--update-reference") && env_on("CI"))
        return report_usage(input_error("glint render: --update-reference refused: CI is set, and a CI run must never "
                                        "write goldens"));
    if (Status s = check_scene_flags(args); !s) return report_usage(s.error());

    std::string scene_sha256;
    auto scene = load_scene_with_flags(args.positional[0], args, quiet, &scene_sha256);
    if (!scene) return report(scene.error());
    scene->render.transparent_background = transparent;
    write.srgb = scene->render.srgb;
    write.premultiplied = transparent;

    RendererOptions options;
    options.device.device = args.get("--device").value_or("");
    options.device.only_default_driver = true;
    options.pipeline_cache = !args.has("--no-pipeline-cache");
    using Clock = std::chrono::steady_clock;
    auto ms_since = [](Clock::time_point t) {
        return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
    };
    auto t_create = Clock::now();
    auto renderer = Renderer::create(options);
    if (!renderer) return report(renderer.error());
    Renderer& r = **renderer;
    double create_ms = ms_since(t_create);
    auto finish = [&](int code) { return check_validation(r.validation_messages(), code); };

    nlohmann::ordered_json summary;
    if (auto_quality) {
        auto choice = choose_quality(r, *scene, aq);
        if (!choice) return finish(report(choice.error()));
        if (!quiet) std::fprintf(info, "quality auto: %s\n", choice->reason.c_str());
        nlohmann::ordered_json q;
        q["met"] = choice->met;
        q["tolerance"] = aq.tolerance;
        q["scope"] = aq.image_scope ? "image" : "interior";
        q["predicted"] = choice->predicted;
        q["measured_sampled"] = choice->measured;
        q["msaa"] = choice->msaa;
        q["work"] = choice->work;
        q["uniform_work"] = choice->uniform_work;
        q["most_accurate_work"] = choice->most_accurate_work;
        q["repairs"] = choice->repairs;
        q["choose_ms"] = choice->choose_ms;
        for (size_t i = 0; i < choice->objects.size(); ++i) {
            const ObjectChoice& c = choice->objects[i];
            nlohmann::ordered_json predicted = nlohmann::ordered_json::array();
            for (const ObjectOption& o : choice->model.objects[i].options)
                predicted.push_back({{"shading", shading_name(o.shading)},
                                     {"level", o.level},
                                     {"predicted", o.error},
                                     {"points", o.points},
                                     {"triangles", o.triangles}});
            q["objects"].push_back({{"name", c.name},
                                    {"shading", shading_name(c.shading)},
                                    {"level", c.level},
                                    {"predicted", c.predicted},
                                    {"measured", c.measured},
                                    {"why", c.why},
                                    {"pixels", choice->model.objects[i].pixels},
                                    {"options", predicted}});
        }
        for (const LightChoice& l : choice->lights)
            q["lights"].push_back({{"light", l.light}, {"samples", l.samples}, {"predicted", l.predicted}});
        summary["quality"] = q;
        *scene = apply_choice(*scene, *choice);
    }

    // Which images the outputs need: the GPU's 8-bit target for an 8-bit PNG (and --reference,
    // --benchmark), the clamped float target for a 16-bit PNG and --error, the unclamped (HDR)
    // float target for EXR and PFM. A transparent background makes the 8-bit PNG from the clamped
    // float image too, since PNG wants straight alpha (image_io.h).
    bool need8 = reference.has_value() || benchmark_frames > 0, needf = args.has("--error"), needh = false;
    for (const Output& o : outputs) {
        const bool png = o.format == ImageFormat::png, png8 = png && write.png_depth == 8;
        need8 = need8 || (png8 && !transparent);
        needf = needf || (png && (!png8 || transparent));
        needh = needh || !png;
    }
    if (transparent && reference) needf = true;

    // Render everything first, then write: a failure leaves no output at all. The float image
    // first, so that --benchmark's 8-bit frames find the 8-bit target prepared.
    std::optional<Image8> image8;
    std::optional<ImageF> imagef, imageh;
    FrameStats stats;
    if (needh) {
        auto image = r.render_hdr(*scene);
        if (!image) return finish(report(image.error()));
        imageh = std::move(image.value());
        stats = r.stats();
    }
    if (needf) {
        auto image = r.render_float(*scene);
        if (!image) return finish(report(image.error()));
        imagef = std::move(image.value());
        stats = r.stats();
    }
    if (need8) {
        auto image = r.render(*scene);
        if (!image) return finish(report(image.error()));
        image8 = std::move(image.value());
        stats = r.stats();
    }
    // The 8-bit image the PNG and the reference see: the GPU's, or with a transparent background
    // the float one in straight alpha, rounded as the GPU's UNORM store rounds.
    if (transparent && imagef) image8 = to_image8(unpremultiply(*imagef), scene->render.srgb);
    // --benchmark: N more frames of the prepared scene (the first one, which paid the JIT, made
    // the image). Timed like glint_frames: draw, submit, wait, readback into an image.
    std::vector<double> frame_ms;
    for (long i = 0; i < benchmark_frames; ++i) {
        auto t0 = Clock::now();
        auto frame = r.draw8();
        frame_ms.push_back(ms_since(t0));
        if (!frame) return finish(report(frame.error()));
    }

    Provenance provenance;
    provenance.device = r.device().name;
    provenance.driver = r.device().driver_info;
    provenance.options = image_options(argv);
    provenance.scene = args.positional[0];
    provenance.scene_sha256 = scene_sha256;
    write.text = provenance_text(provenance);

    auto t_write = Clock::now();
    for (const Output& o : outputs) {
        Status s = Ok{};
        if (o.format == ImageFormat::png && write.png_depth == 8) {
            Result<std::vector<uint8_t>> bytes = encode_png(*image8, 6, write.text);
            if (!bytes)
                s = bytes.error();
            else if (o.to_stdout)
                s = write_stdout(*bytes);
            else
                s = write_file_atomic(o.path, bytes->data(), bytes->size());
        } else if (o.to_stdout) {
            Result<std::vector<uint8_t>> bytes = encode_image(ImageFormat::png, *imagef, write);
            s = bytes ? write_stdout(*bytes) : Status(bytes.error());
        } else {
            s = write_image(o.path, o.format == ImageFormat::png ? *imagef : *imageh, write);
        }
        if (!s) return finish(report_output(s.error()));
    }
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
        if (scene_has_shadows(*scene)) j["shadows"] = shadow_summary(*scene);
        j["triangles"] = stats.triangles;
        j["lights"] = stats.lights;
        j["lights_per_pixel"] = stats.lights_per_pixel;
        j["light_rects"] = stats.light_rects;
        j["tiles"] = stats.tiles;
        j["shadow_layers"] = stats.shadow_layers;
        j["pipelines"] = stats.pipelines_used;
        j["frames"] = benchmark_frames;
        j["median_ms"] = median;
        j["min_ms"] = sorted.front();
        StartupStats st = r.startup();
        // first_frame_ms includes lavapipe's JIT of the pipelines on their first draw; the warm
        // frames' median is the rest of it.
        j["startup"] = {{"device_ms", create_ms},
                        {"instance_ms", st.instance_ms},
                        {"enumerate_ms", st.enumerate_ms},
                        {"vk_device_ms", st.device_ms},
                        {"prepare_ms", stats.prepare_ms},
                        {"first_frame_ms", stats.draw_ms},
                        {"jit_estimate_ms", std::max(0.0, stats.draw_ms - median)},
                        {"write_ms", write_ms}};
        std::printf("%s\n", j.dump().c_str());
    }
    if (!quiet && !json && benchmark_frames == 0) {
        // Where a process's time goes: device creation, scene upload + pipeline, the frame
        // (including lavapipe's shader JIT on a pipeline's first draw), encoding and writing.
        std::string written;
        for (const Output& o : outputs)
            written += (written.empty() ? " -> " : ", ") + (o.to_stdout ? std::string("stdout") : o.path.string());
        const std::string tiled = stats.tiles > 1 ? " in " + std::to_string(stats.tiles) + " tiles" : "";
        std::fprintf(info,
                     "%s: %dx%d %s on %s, %u triangles, %u lights; device %.1f ms, prepare %.1f ms, draw%s %.1f ms, "
                     "write %.1f ms%s\n",
                     args.positional[0].c_str(), scene->render.width, scene->render.height,
                     shading_summary(*scene).c_str(), r.device().name.c_str(), stats.triangles, stats.lights, create_ms,
                     stats.prepare_ms, tiled.c_str(), stats.draw_ms, write_ms, written.c_str());
    }
    if (args.has("--error")) {
        // Both scopes: interior (silhouette pixels excluded) and image (every pixel, against a
        // truth that supersamples silhouette pixels 4x4 for their coverage).
        Scene truth_scene = *scene;
        truth_scene.render.msaa = 1;
        TruthOptions to;
        to.coverage_samples = 4;
        GroundTruth truth = render_ground_truth(truth_scene, to);
        ErrorSummary e = error_against_truth(*imagef, truth);
        ErrorSummary all = error_against_truth(*imagef, truth, false, false);
        summary["error"] = {
            {"mean", e.mean},         {"max", e.max},         {"psnr_db", e.psnr},         {"ssim", e.ssim},
            {"image_mean", all.mean}, {"image_max", all.max}, {"truth_ms", truth.stats.ms}};
        if (!json)
            std::fprintf(info,
                         "error vs ground truth (%.0f ms on the CPU): interior mean %.3f/255, max %.1f/255, "
                         "PSNR %.1f dB, SSIM %.5f; image (silhouettes against 4x4 coverage) mean %.3f/255, max "
                         "%.1f/255\n",
                         truth.stats.ms, e.mean, e.max, e.psnr, e.ssim, all.mean, all.max);
    }
    int code = 0;
    nlohmann::ordered_json ref;
    if (reference)
        code = compare_with_reference(*image8, *reference, *policy, args.has("--update-reference"), quiet || json,
                                      write.text, info, ref);
    if (json) {
        nlohmann::ordered_json j;
        j["scene"] = args.positional[0];
        j["scene_sha256"] = scene_sha256;
        nlohmann::ordered_json files = nlohmann::ordered_json::array();
        for (const Output& o : outputs) {
            nlohmann::ordered_json f;
            f["path"] = o.to_stdout ? "-" : o.path.string();
            f["format"] = o.format_name();
            if (o.format == ImageFormat::png) f["depth"] = write.png_depth;
            if (o.format == ImageFormat::exr) f["type"] = write.exr_type == ExrType::half ? "half" : "float";
            files.push_back(f);
        }
        j["outputs"] = files;
        j["glint"] = GLINT_VERSION;
        j["commit"] = git_commit();
        j["device"] = r.device().name;
        j["driver"] = r.device().driver_info;
        j["width"] = scene->render.width;
        j["height"] = scene->render.height;
        j["shading"] = shading_name(scene->render.shading);
        j["msaa"] = scene->render.msaa;
        j["srgb"] = scene->render.srgb;
        j["exposure"] = scene->render.exposure;
        j["tone_map"] = tone_map_name(scene->render.tone_map);
        if (scene_has_shadows(*scene)) j["shadows"] = shadow_summary(*scene);
        j["background"] = transparent ? "transparent" : "scene";
        j["triangles"] = stats.triangles;
        j["lights"] = stats.lights;
        j["ms"] = {{"device", create_ms}, {"prepare", stats.prepare_ms}, {"draw", stats.draw_ms}, {"write", write_ms}};
        for (auto& [k, v] : summary.items()) j[k] = v;
        if (reference) j["reference"] = ref;
        j["exit_code"] = code;
        std::printf("%s\n", j.dump(2).c_str());
    }
    return finish(code);
}

} // namespace glint::cli
