// Gallery files: which scenes a contact sheet shows, with per-cell overrides.
//
//   {"title": "...", "columns": 4, "cell": [256, 256],
//    "entries": [{"scene": "lecture/x.json", "label": "text", "shading": "gouraud",
//                 "area_samples": 4, "pattern": "corners"}, ...]}
//
// Paths are relative to the gallery file's folder and must stay inside it.
#pragma once

#include <glint/result.h>
#include <glint/scene.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace glint {

struct GalleryEntry {
    std::filesystem::path scene;
    std::string label;
    std::optional<Shading> shading;
    std::optional<int> area_samples;
    std::optional<SamplePattern> pattern;
};

struct GallerySpec {
    std::string title;
    int columns = 4;
    int cell_width = 256, cell_height = 256;
    std::vector<GalleryEntry> entries;
};

Result<GallerySpec> load_gallery_spec(const std::filesystem::path& path);

// The scene of one entry, loaded and with the entry's overrides applied, sized to fit the cell
// (its aspect kept).
Result<Scene> load_gallery_scene(const GallerySpec& spec, const GalleryEntry& entry);

} // namespace glint
