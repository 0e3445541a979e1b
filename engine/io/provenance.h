// What made an image, stored in it as text (PNG tEXt chunks, EXR string attributes) so that a
// golden says where it came from and `glint diff` can say it on a mismatch. Deterministic: no
// time, host or user name, so the same render gives the same bytes.
#pragma once

#include "io/image_io.h"

#include <string>
#include <vector>

namespace glint {

// The commit glint was configured at (cmake/GlintGitCommit.cmake), "unknown" outside git.
const char* git_commit();

struct Provenance {
    std::string device;       // "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string driver;       // "Mesa 22.3.6 (LLVM 15.0.6)"
    std::string options;      // the arguments that shape the image, e.g. "render a.json --size 64x64"
    std::string scene;        // the scene file as named ("-" for standard input)
    std::string scene_sha256; // of the scene file's bytes, as sha256sum prints it
};

// The text entries, in this order (empty fields are left out):
//   Software            glint <version>
//   glint.commit        <git commit>
//   glint.device, glint.driver, glint.options, glint.scene, glint.scene-sha256
std::vector<ImageText> provenance_text(const Provenance& p);

// Whether a text key is one provenance_text writes.
bool is_provenance_key(const std::string& key);

} // namespace glint
