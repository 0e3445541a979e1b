// Suite manifests as `glint check SUITE.json` reads them: load_suite (the shared JSON reader,
// globs, shading expansion, name and golden templates, overrides, policies), then every case's
// scene with its overrides. s.json, a small valid scene beside the manifest, lets globs and
// scene paths resolve, so the expansion and the overrides are exercised too.
#include "../scratch.h"
#include "../targets.h"

#include "suite/manifest.h"

namespace glint::fuzz {

int suite(const uint8_t* data, size_t size) {
    static const bool scene_written = [] {
        write_scratch("s.json", R"({"image": {"width": 64, "height": 32}, "objects": [{"shape": {"type": "cube"}}],
                                    "lights": [{"type": "point", "position": [0, 2, 2]}]})");
        return true;
    }();
    (void)scene_written;
    Result<Suite> s = load_suite(write_scratch("suite.json", data, size));
    if (!s) return 0;
    Result<std::vector<Scene>> scenes = load_case_scenes(*s);
    if (!scenes) return 0;
    for (size_t i = 0; i < scenes->size() && i < s->cases.size(); ++i)
        apply_overrides(s->cases[i].overrides, (*scenes)[i]);
    return 0;
}

} // namespace glint::fuzz
