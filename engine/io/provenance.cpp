#include "io/provenance.h"

#ifndef GLINT_GIT_COMMIT
#define GLINT_GIT_COMMIT "unknown"
#endif

namespace glint {

const char* git_commit() { return GLINT_GIT_COMMIT; }

std::vector<ImageText> provenance_text(const Provenance& p) {
    std::vector<ImageText> text = {{"Software", std::string("glint ") + GLINT_VERSION}, {"glint.commit", git_commit()}};
    auto add = [&](const char* key, const std::string& value) {
        if (!value.empty()) text.push_back({key, value});
    };
    add("glint.device", p.device);
    add("glint.driver", p.driver);
    add("glint.options", p.options);
    add("glint.scene", p.scene);
    add("glint.scene-sha256", p.scene_sha256);
    return text;
}

bool is_provenance_key(const std::string& key) { return key == "Software" || key.rfind("glint.", 0) == 0; }

} // namespace glint
