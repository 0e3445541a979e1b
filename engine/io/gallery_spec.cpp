#include "io/gallery_spec.h"

#include "io/json_reader.h"
#include "io/scene_file.h"
#include "scene/shading_names.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace glint {

using namespace json_io;

Result<GallerySpec> load_gallery_spec(const std::filesystem::path& path) {
    // A gallery lists a few dozen scenes; 16 MiB is far beyond any real one and bounds what a
    // hostile file can make us read.
    constexpr uintmax_t max_file_bytes = uintmax_t(16) << 20;
    std::error_code ec;
    std::filesystem::file_status status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status))
        return input_error(path.string() + ": cannot open the gallery file: no such file");
    if (!std::filesystem::is_regular_file(status))
        return input_error(path.string() + ": cannot open the gallery file: not a regular file");
    if (uintmax_t size = std::filesystem::file_size(path, ec); !ec && size > max_file_bytes)
        return input_error(path.string() + ": the gallery file is " + std::to_string(size) + " bytes, at most " +
                           std::to_string(max_file_bytes));
    std::ifstream in(path, std::ios::binary);
    if (!in) return input_error(path.string() + ": cannot read the gallery file");
    std::stringstream text;
    text << in.rdbuf();
    GallerySpec spec;
    try {
        // The shared reader, with the scene file's limits: out-of-range numbers and deep nesting
        // are input errors, not exceptions that escape or recursion that overflows the stack.
        Json j = parse_json(text.str(), 64);
        ObjectReader r(j, "", "a gallery");
        spec.title = r.string("title").value_or("");
        spec.columns = r.integer("columns", 1, 64).value_or(4);
        if (const Json* cell = r.get("cell")) {
            if (!cell->is_array() || cell->size() != 2)
                fail("cell", "expected [width, height], got " + describe(*cell));
            spec.cell_width = read_int((*cell)[0], "cell[0]", 16, 4096);
            spec.cell_height = read_int((*cell)[1], "cell[1]", 16, 4096);
        }
        const Json& entries = r.require("entries", "a gallery lists its scenes");
        if (!entries.is_array() || entries.empty())
            fail("entries", "expected a non-empty array, got " + describe(entries));
        std::filesystem::path base = path.parent_path();
        for (size_t i = 0; i < entries.size(); ++i) {
            std::string p = index_path("entries", i);
            ObjectReader e(entries[i], p, "a gallery entry");
            GalleryEntry entry;
            std::string scene = read_string(e.require("scene", "each entry names a scene file"), e.path_of("scene"));
            std::filesystem::path rel(scene);
            if (rel.is_absolute() || scene.find("..") != std::string::npos || scene.find(':') != std::string::npos)
                fail(e.path_of("scene"),
                     "must be a relative path inside the gallery's folder, got " + describe(Json(scene)));
            entry.scene = base / rel;
            if (std::error_code exists_ec; !std::filesystem::is_regular_file(entry.scene, exists_ec))
                fail(e.path_of("scene"), "no such scene file " + entry.scene.string());
            entry.label = e.string("label").value_or(rel.stem().string());
            if (const Json* s = e.get("shading"))
                entry.shading = read_enum<Shading>(*s, e.path_of("shading"), shading_names);
            entry.area_samples = e.integer("area_samples", 1, 4096);
            if (const Json* s = e.get("pattern"))
                entry.pattern = read_enum<SamplePattern>(*s, e.path_of("pattern"),
                                                         {{"grid", SamplePattern::grid},
                                                          {"corners", SamplePattern::corners},
                                                          {"low-discrepancy", SamplePattern::low_discrepancy}});
            e.finish();
            spec.entries.push_back(entry);
        }
        r.finish();
    } catch (const FieldError& e) {
        std::string where = e.line > 0 ? ":" + std::to_string(e.line) + ":" + std::to_string(e.column) : "";
        return input_error(path.string() + where + ": " + (e.path.empty() ? "" : e.path + ": ") + e.what);
    }
    return spec;
}

Result<Scene> load_gallery_scene(const GallerySpec& spec, const GalleryEntry& entry) {
    auto scene = load_scene_file(entry.scene);
    if (!scene) return scene.error();
    Scene& s = *scene;
    if (entry.shading) set_scene_shading(s, *entry.shading);
    if (entry.area_samples) s.render.area_samples = *entry.area_samples;
    if (entry.pattern)
        for (Light& l : s.lights) l.pattern = *entry.pattern;
    double aspect = double(s.render.width) / double(s.render.height);
    int w = spec.cell_width, h = int(std::lround(w / aspect));
    if (h > spec.cell_height) {
        h = spec.cell_height;
        w = int(std::lround(h * aspect));
    }
    s.render.width = std::max(1, w);
    s.render.height = std::max(1, h);
    return scene;
}

} // namespace glint
