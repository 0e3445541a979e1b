#include "cli/args.h"
#include "cli/commands.h"

#include "io/gallery_spec.h"
#include "io/image_io.h"
#include "io/output_file.h"
#include "report/contact_sheet.h"

#include <glint/renderer.h>

#include <algorithm>
#include <cstdio>

namespace glint::cli {

namespace {

const std::vector<OptionSpec> kSpecs = {
    {"--out", "-o", "OUT.png", "contact sheet to write (default gallery.png)"},
    {"--device", "", "NAME|INDEX", "Vulkan device (default: lavapipe)"},
    {"--quiet", "-q", "", "print nothing on success"},
};

} // namespace

int run_gallery(const std::vector<std::string>& argv) {
    auto parsed = parse_args(argv, kSpecs, "glint gallery");
    if (!parsed) return report(parsed.error());
    const Args& args = *parsed;
    if (args.help) {
        std::fputs(format_help("glint gallery [GALLERY.json] [--out gallery.png]",
                               "Renders the scenes a gallery file lists (default scenes/gallery.json: the lecture's "
                               "figures) in one process and writes a labelled contact sheet.",
                               kSpecs).c_str(), stdout);
        return 0;
    }
    if (args.positional.size() > 1) return report(input_error("glint gallery: expected at most one gallery file"));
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
    if (Status s = write_png(out, sheet); !s) return report(s.error());
    if (!args.has("--quiet"))
        std::printf("%s: %zu scenes rendered in %.0f ms (%.1f frames/s) -> %s\n", spec_path.c_str(), scenes.size(),
                    total_ms, 1000.0 * scenes.size() / std::max(total_ms, 1e-9), out.c_str());
    return check_validation((*renderer)->validation_messages(), 0);
}

} // namespace glint::cli
