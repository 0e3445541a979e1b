// glint render A.json B.json ... --out-dir DIR: many scenes in one process. The device, the
// pipeline cache and lavapipe's compiled shaders are shared, so each scene after the first costs
// its frame, not a process start-up and a JIT (docs/benchmarks.md, "Suites").
#include "cli/args.h"
#include "cli/commands.h"
#include "cli/scene_flags.h"

#include "io/image_io.h"
#include "io/provenance.h"

#include <glint/renderer.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

namespace glint::cli {

namespace fs = std::filesystem;

namespace {

// The batch's flags that shape every image (the scene flags and --device), in a fixed order, as
// they would appear on a single render's command line.
std::string batch_options(const Args& args) {
    std::string out;
    for (const auto& [name, value] : args.values)
        if (name != "--out-dir") out += " " + name + " " + value;
    for (const auto& [name, on] : args.flags)
        if (on && name != "--quiet" && name != "--no-pipeline-cache") out += " " + name;
    return out;
}

} // namespace

int run_render_batch(const Args& args) {
    // What a single render does besides writing one PNG has no meaning for a batch.
    for (const char* flag :
         {"--output", "--float", "--reference", "--update-reference", "--quality", "--tolerance", "--tolerance-scope",
          "--error", "--fail", "--fail-percent", "--hard-fail", "--allow-failures", "--warn", "--warn-percent",
          "--hard-warn", "--png-depth", "--exr-type", "--background", "--json"})
        if (args.has(flag))
            return report_usage(input_error(std::string("glint render: ") + flag + " does not go with --out-dir"));
    if (args.positional.empty())
        return report_usage(input_error("glint render: --out-dir needs at least one scene file"));
    const fs::path out_dir = *args.get("--out-dir");
    if (Status s = check_scene_flags(args); !s) return report_usage(s.error());
    const bool quiet = args.has("--quiet");

    // Every scene is loaded and every output name checked before anything is rendered or
    // written: a bad entry fails the batch with nothing written.
    std::map<std::string, std::string> names; // output file -> scene
    std::vector<Scene> scenes;
    std::vector<fs::path> outputs;
    std::vector<std::string> digests;
    for (const std::string& path : args.positional) {
        const std::string file = fs::path(path).stem().string() + ".png";
        if (auto [it, fresh] = names.emplace(file, path); !fresh)
            return report_usage(input_error("glint render: " + path + " and " + it->second + " would both write " +
                                            (out_dir / file).string()));
        if (path == "-") return report_usage(input_error("glint render: --out-dir reads scene files, not stdin"));
        std::string digest;
        auto scene = load_scene_with_flags(path, args, quiet, &digest);
        if (!scene) return report(scene.error());
        digests.push_back(digest);
        scenes.push_back(std::move(*scene));
        outputs.push_back(out_dir / file);
    }

    RendererOptions options;
    options.device.device = args.get("--device").value_or("");
    options.device.only_default_driver = true;
    options.pipeline_cache = !args.has("--no-pipeline-cache");
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto renderer = Renderer::create(options);
    if (!renderer) return report(renderer.error());
    Renderer& r = **renderer;
    auto finish = [&](int code) { return check_validation(r.validation_messages(), code); };
    std::vector<Image8> images;
    for (const Scene& scene : scenes) {
        auto image = r.render(scene);
        if (!image) return finish(report(image.error()));
        images.push_back(std::move(*image));
    }
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec) return finish(report_output(runtime_error("cannot create " + out_dir.string() + ": " + ec.message())));
    for (size_t i = 0; i < images.size(); ++i) {
        // Each PNG records what made it as a single render would: its own scene and options.
        Provenance p;
        p.device = r.device().name;
        p.driver = r.device().driver_info;
        p.options = "render " + args.positional[i] + batch_options(args);
        p.scene = args.positional[i];
        p.scene_sha256 = digests[i];
        if (Status s = write_png(outputs[i], images[i], 6, provenance_text(p)); !s)
            return finish(report_output(s.error()));
    }
    if (!quiet)
        std::printf("%zu scene(s) rendered in one process in %.0f ms on %s -> %s\n", scenes.size(),
                    std::chrono::duration<double, std::milli>(Clock::now() - start).count(), r.device().name.c_str(),
                    out_dir.string().c_str());
    return finish(0);
}

} // namespace glint::cli
