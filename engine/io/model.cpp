// load_model's dispatch and the checks both model loaders share.
#include "io/model.h"

#include "io/file_extension.h"
#include "io/gltf_loader.h"
#include "io/obj_loader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>

namespace glint {

namespace model_io {

std::string uri_problem(const std::string& uri) {
    namespace fs = std::filesystem;
    if (uri.empty()) return "is empty";
    if (uri.find('\0') != std::string::npos) return "contains a NUL character";

    // "scheme:" per RFC 3986 (a letter, then letters, digits, + - .), before any '/'. A Windows
    // drive ("C:") looks the same and is refused with it.
    size_t colon = uri.find(':');
    if (colon != std::string::npos && colon < uri.find('/')) {
        bool scheme = colon > 0 && std::isalpha(static_cast<unsigned char>(uri[0]));
        for (size_t i = 1; scheme && i < colon; ++i) {
            unsigned char c = static_cast<unsigned char>(uri[i]);
            scheme = std::isalnum(c) || c == '+' || c == '-' || c == '.';
        }
        if (scheme) return "has a URI scheme; only relative paths (and data: URIs where glTF allows them) are allowed";
    }
    if (uri[0] == '/' || uri[0] == '\\' || fs::path(uri).is_absolute()) {
        return "is an absolute path; only paths relative to the model's folder are allowed";
    }
    if (uri.find('\\') != std::string::npos) return "uses \\ as a separator; use /";

    int depth = 0;
    for (const fs::path& part : fs::path(uri)) {
        if (part == "..") {
            if (--depth < 0) return "leaves the model's folder (`..`); files must stay inside it";
        } else if (part != "." && !part.empty()) {
            ++depth;
        }
    }
    if (depth == 0) return "names the model's folder itself, not a file";
    return "";
}

Result<std::filesystem::path> resolve_inside(const std::filesystem::path& folder, const std::string& relative) {
    namespace fs = std::filesystem;
    fs::path base = folder.empty() ? fs::path(".") : folder;
    fs::path resolved = (base / fs::path(relative)).lexically_normal();
    std::error_code ec;
    fs::file_status status = fs::status(resolved, ec);
    if (ec || !fs::exists(status)) return input_error("no such file");
    if (!fs::is_regular_file(status)) return input_error("not a regular file");
    fs::path real = fs::canonical(resolved, ec);
    fs::path real_base = ec ? fs::path() : fs::canonical(base, ec);
    if (ec) return input_error("cannot resolve the path: " + ec.message());
    auto [b, r] = std::mismatch(real_base.begin(), real_base.end(), real.begin(), real.end());
    if (b != real_base.end()) return input_error("resolves outside the model's folder through a symbolic link");
    return real;
}

Result<std::string> read_file(const std::filesystem::path& path, const std::string& name) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) return input_error(name + ": cannot open the model file: no such file");
    if (!fs::is_regular_file(status)) return input_error(name + ": cannot open the model file: not a regular file");
    uintmax_t size = fs::file_size(path, ec);
    if (ec) return runtime_error(name + ": cannot read the model file: " + ec.message());
    if (size > max_file_bytes) {
        return input_error(name + ": the file is " + std::to_string(size) + " bytes, at most " +
                           std::to_string(max_file_bytes));
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) return runtime_error(name + ": cannot open the model file: " + std::strerror(errno));
    std::string bytes(size_t(size), '\0');
    in.read(bytes.data(), std::streamsize(size));
    // A file that changed size under us is read as far as it goes, never beyond the buffer.
    bytes.resize(size_t(in.gcount()));
    if (in.bad()) return runtime_error(name + ": cannot read the model file: " + std::strerror(errno));
    return bytes;
}

void compute_bounds(Model& model) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    dvec3 lo(inf), hi(-inf);
    for (const Object& o : model.objects) {
        const auto* shape = std::get_if<MeshShape>(&o.shape);
        if (!shape || !shape->mesh) continue;
        for (const dvec3& p : shape->mesh->positions) {
            dvec3 w = dvec3(o.transform * glm::dvec4(p, 1.0));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
    }
    if (lo.x > hi.x) lo = hi = dvec3(0.0);
    model.bounds_min = lo;
    model.bounds_max = hi;
}

} // namespace model_io

Result<Model> load_model(const std::filesystem::path& path, const ModelOptions& options) {
    const std::string ext = lower_extension(path);
    if (ext == ".gltf" || ext == ".glb") return load_gltf(path, options);
    if (ext == ".obj") {
        if (options.camera_index || options.camera_name) {
            return input_error(path.string() + ": an OBJ file has no cameras to choose from");
        }
        return load_obj(path);
    }
    return input_error(path.string() + ": unsupported model file type '" + ext +
                       "'; supported: .gltf, .glb (glTF 2.0), .obj (Wavefront OBJ)");
}

} // namespace glint
