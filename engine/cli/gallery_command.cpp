#include "cli/args.h"
#include "cli/commands.h"

#include "io/gallery_spec.h"
#include "io/image_io.h"
#include "io/output_file.h"
#include "report/contact_sheet.h"

#include <glint/renderer.h>

#include <algorithm>
#include <filesystem>
#include <cstdio>

namespace glint::cli {

namespace {

const std::vector<OptionSpec> kSpecs = {
    {"--out", "-o", "OUT.png", "contact sheet to write (default gallery.png)"},
    {"--out-dir", "", "DIR", "also write each cell's image, at the cell's size, as DIR/NN-<scene>.png"},
    {"--device", "", "NAME|INDEX", "Vulkan device (default: lavapipe)"},
    {"--quiet", "-q", "", "print nothing on success"},
};

} // namespace

int run_gallery(const std::vector<std::string>& argv) {
    auto parsed = parse_args(argv, kSpecs, "glint gallery");
    if (!parsed) return report_usage(parsed.error());
    const Args& args = *parsed;
    if (args.help) {
        std::fputs(format_help("glint gallery [GALLERY.json] [--out gallery.png]",
                               "Renders the scenes a gallery file lists (default scenes/gallery.json: the lecture's "
                               "figures) in one process and writes a labelled contact sheet.",
                               kSpecs)
                       .c_str(),
                   stdout);
        return 0;
    }
    if (args.positional.size() > 1)
        return report_usage(input_error("glint gallery: expected at most one gallery file"));
    std::string spec_path = args.positional.empty() ? "scenes/gallery.json" : args.positional[0];
    std::string out = args.get("--out").value_or("gallery.png");
    if (auto c = check_output_target(out); !c) return report(c.error()); // before rendering anything
    auto spec = load_gallery_spec(spec_path);
    if (!spec) return report(spec.error());
    // Load every scene first: a bad entry fails before any rendering, and nothing is written.
    std::vector<Scene> scenes;
    for (const GalleryEntry& e : spec->entries) {
        auto s = load_gallery_scene(*spec, e);
        if (!s) return report(s.error());
        scenes.push_back(std::move(s.value()));
    }
    RendererOptions options;
    options.device.device = args.get("--device").value_or("");
    options.device.only_default_driver = true;
    auto renderer = Renderer::create(options);
    if (!renderer) return report(renderer.error());
    std::vector<SheetCell> cells;
    double total_ms = 0;
    for (size_t i = 0; i < scenes.size(); ++i) {
        auto img = (*renderer)->render(scenes[i]);
        if (!img) return check_validation((*renderer)->validation_messages(), report(img.error()));
        total_ms += (*renderer)->stats().prepare_ms + (*renderer)->stats().draw_ms;
        cells.push_back({std::move(img.value()), spec->entries[i].label});
    }
    Image8 sheet = contact_sheet(spec->title, cells, spec->columns, spec->cell_width, spec->cell_height);
    if (auto dir = args.get("--out-dir")) {
        // NN is the entry's position (two digits at least), so two entries of one scene never
        // collide and a listing sorts like the sheet reads.
        std::error_code ec;
        std::filesystem::create_directories(*dir, ec);
        if (ec) return report_output(runtime_error("cannot create " + *dir + ": " + ec.message()));
        for (size_t i = 0; i < cells.size(); ++i) {
            char index[32];
            std::snprintf(index, sizeof index, "%02zu-", i + 1);
            const std::filesystem::path file =
                std::filesystem::path(*dir) / (index + spec->entries[i].scene.stem().string() + ".png");
            if (Status s = write_png(file, cells[i].image); !s) return report_output(s.error());
        }
    }
    if (Status s = write_png(out, sheet); !s) return report_output(s.error());
    if (!args.has("--quiet"))
        std::printf("%s: %zu scenes rendered in %.0f ms (%.1f frames/s) -> %s\n", spec_path.c_str(), scenes.size(),
                    total_ms, 1000.0 * scenes.size() / std::max(total_ms, 1e-9), out.c_str());
    return check_validation((*renderer)->validation_messages(), 0);
}

} // namespace glint::cli
