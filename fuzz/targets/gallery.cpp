// Gallery manifests as `glint gallery g.json` reads them; entries may name s.json, a small valid
// scene written beside it, so the per-entry overrides are exercised too.
#include "../scratch.h"
#include "../targets.h"

#include "io/gallery_spec.h"

namespace glint::fuzz {

int gallery(const uint8_t* data, size_t size) {
    static const bool scene_written = [] {
        write_scratch("s.json", R"({"image": {"width": 64, "height": 32}, "objects": [{"shape": {"type": "cube"}}],
                                    "lights": [{"type": "area", "center": [0, 2, 0], "u": [1, 0, 0], "v": [0, 0, 1]}]})");
        return true;
    }();
    (void)scene_written;
    Result<GallerySpec> spec = load_gallery_spec(write_scratch("g.json", data, size));
    if (!spec) return 0;
    for (const GalleryEntry& e : spec->entries) {
        Result<Scene> scene = load_gallery_scene(*spec, e);
        (void)scene;
    }
    return 0;
}

} // namespace glint::fuzz
