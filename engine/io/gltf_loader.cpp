// glTF 2.0 -> Model. tinygltf parses the document and fetches buffers; everything it hands back is
// checked here before use (tinygltf 2.7 does not check accessor bounds, index values, node
// hierarchies or enum values).
//
// Layers of defence for file access, since a model file is untrusted:
// 1. before tinygltf runs, every buffers[i].uri and images[i].uri is checked lexically
//    (model_io::uri_problem), so a bad URI gets a message that names the field;
// 2. tinygltf's file system callbacks are ours: they open only the buffer and image files that
//    passed (1), resolved with symbolic links inside the model's folder, each at most
//    max_file_bytes, and nothing is ever written;
// 3. image bytes are kept undecoded by our image callback; only the images that a material's
//    baseColorTexture or emissiveTexture uses are decoded, by io/texture_decode (PNG, JPEG), after
//    the size in the header has passed the texture limits.
//
// Structure: a Loader holds the tinygltf model and the output; one method per glTF section.
// Failures throw GltfError and become an input Error naming the file at load_gltf's boundary.
#include "io/gltf_loader.h"

#include "io/file_extension.h"
#include "io/gltf_schema.h"
#include "io/json_reader.h"
#include "io/scene_defaults.h"
#include "io/texture_decode.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

// The implementation lives in Debian's shared libtinygltf (built with its default options: stb
// image on, file system on), so this only declares it. The declarations do not depend on those
// options except for default member initialisers, which we override anyway.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace glint {

namespace {

namespace fs = std::filesystem;

constexpr double pi = 3.14159265358979323846;

// How KHR_lights_punctual's intensity (candela for point and spot, lux for directional) becomes
// the model's light colour: Id = Is = color * intensity * this. A PBR viewer (the Khronos glTF
// Sample Viewer's punctual.glsl and brdf.glsl) lights a Lambert surface with
// albedo/pi * color * intensity * falloff * N.L, while the model here is Kd * Id * falloff * N.L
// with Kd = albedo, so Id = color * intensity / pi makes the diffuse term the viewer's.
// Documented in scene-format.md.
constexpr double light_intensity_scale = 1.0 / pi;
constexpr double max_light_value = 1e6; // = the scene file's limit on light colours
constexpr size_t max_nodes = 1 << 20;   // nodes instanced while walking the scene

struct GltfError {
    std::string what;
    std::string where = ""; // ":line:column" of a JSON syntax error, written right after the file name
};

[[noreturn]] void fail(std::string what) { throw GltfError{std::move(what)}; }

std::string idx(const char* array, size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

std::string num(double v) { return json_io::format_number(v); }

const char* mode_name(int mode) {
    switch (mode) {
    case TINYGLTF_MODE_POINTS:
        return "POINTS";
    case TINYGLTF_MODE_LINE:
        return "LINES";
    case TINYGLTF_MODE_LINE_LOOP:
        return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP:
        return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLES:
        return "TRIANGLES";
    case TINYGLTF_MODE_TRIANGLE_STRIP:
        return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN:
        return "TRIANGLE_FAN";
    }
    return nullptr;
}

// Same decoding as tinygltf's (dlib's urldecode, '+' included), so the check sees the path
// tinygltf will ask for.
std::string percent_decode(const std::string& s) {
    auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return 0;
    };
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '+')
            out += ' ';
        else if (s[i] == '%' && s.size() > i + 2) {
            out += char((hex(s[i + 1]) << 4) | hex(s[i + 2]));
            i += 2;
        } else
            out += s[i];
    }
    return out;
}

bool is_data_uri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

// ---------------------------------------------------------------------------------------------
// File access for tinygltf

// What tinygltf may open: exactly the buffer and image files that passed the URI check, by
// canonical path. An image file that cannot be opened is not an error until a material uses it:
// `image_problems` keeps the reason for the message.
struct FileGate {
    std::set<std::string> allowed;
    std::map<size_t, std::string> image_problems;
    uint64_t bytes_read = 0;
};

bool gate_file_exists(const std::string& path, void* user) {
    const auto* gate = static_cast<const FileGate*>(user);
    std::error_code ec;
    fs::path real = fs::canonical(fs::path(path), ec);
    return !ec && gate->allowed.count(real.string()) > 0;
}

std::string gate_expand_path(const std::string& path, void*) { return path; } // no ~ or $VAR expansion

bool gate_read_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    auto* gate = static_cast<FileGate*>(user);
    std::error_code ec;
    fs::path real = fs::canonical(fs::path(path), ec);
    if (ec || gate->allowed.count(real.string()) == 0) {
        if (err) *err += "refused to open " + path + ": not a buffer or image file inside the model's folder\n";
        return false;
    }
    Result<std::string> bytes = model_io::read_file(real, path);
    if (!bytes) {
        if (err) *err += bytes.error().message + "\n";
        return false;
    }
    gate->bytes_read += bytes->size();
    if (gate->bytes_read > model_io::max_total_bytes) {
        if (err) *err += "the model's files exceed " + std::to_string(model_io::max_total_bytes) + " bytes in all\n";
        return false;
    }
    out->assign(bytes->begin(), bytes->end());
    return true;
}

bool gate_write_file(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "writing files is not allowed\n";
    return false;
}

// Keeps an image's bytes undecoded (tinygltf's own loader would run stb_image on any size): the
// Loader decodes the images materials use, with limits. Images inside a bufferView are not copied
// here: tinygltf 2.7 hands them over without checking the view against its buffer, so the Loader
// reads them from the checked view itself.
bool keep_image_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
    if (image->bufferView < 0 && bytes && size > 0) image->image.assign(bytes, bytes + size);
    return true;
}

// ---------------------------------------------------------------------------------------------
// The JSON before tinygltf: syntax (with line and column), nesting depth, URIs.

// The JSON chunk of a .glb; checks the container's header and chunk sizes.
std::string glb_json(const std::string& bytes) {
    auto u32 = [&](size_t at) {
        uint32_t v;
        std::memcpy(&v, bytes.data() + at, 4);
        return v; // glTF is little-endian, as is every platform glint builds on
    };
    if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0) {
        fail("not a binary glTF file (no 'glTF' magic in the first 4 bytes)");
    }
    if (u32(4) != 2) fail("binary glTF version " + std::to_string(u32(4)) + " is not supported; only version 2");
    uint64_t length = u32(8);
    if (length > bytes.size()) {
        fail("the header's length " + std::to_string(length) + " is more than the file's " +
             std::to_string(bytes.size()) + " bytes");
    }
    uint64_t json_length = u32(12);
    if (u32(16) != 0x4E4F534Au) fail("the first chunk is not the JSON chunk");
    if (20 + json_length > length) {
        fail("the JSON chunk's length " + std::to_string(json_length) + " runs past the end of the file");
    }
    return bytes.substr(20, size_t(json_length));
}

// The extensions glint applies: the one list (docs/scene-format.md, "Model files", names what
// each one does). A file that uses any other gets a warning naming it.
const std::set<std::string>& applied_extensions() {
    static const std::set<std::string> names = {
        "KHR_lights_punctual",   "KHR_materials_specular", "KHR_materials_emissive_strength",
        "KHR_mesh_quantization", "KHR_texture_transform",
    };
    return names;
}

// A required extension that is neither applied nor listed here is an error (the glTF spec
// requires refusing such files). These name images glint cannot decode: such a texture is dropped
// with a warning, and the material keeps its factors.
bool supported_required_extension(const std::string& name) {
    static const std::set<std::string> harmless = {"KHR_texture_basisu", "EXT_texture_webp"};
    return applied_extensions().count(name) > 0 || harmless.count(name) > 0;
}

// Every extension name the document uses: its extensionsUsed, and the keys of every
// "extensions" object anywhere (extras are the application's own and are not searched).
void collect_extensions(const json_io::Json& j, std::set<std::string>& found) {
    if (j.is_array()) {
        for (const auto& item : j) collect_extensions(item, found);
        return;
    }
    if (!j.is_object()) return;
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (it.key() == "extras") continue;
        if (it.key() == "extensions" && it->is_object())
            for (auto e = it->begin(); e != it->end(); ++e) found.insert(e.key());
        collect_extensions(*it, found);
    }
}

// The warning for the extensions the file uses that glint does not apply (empty: none), with
// those found on objects but missing from extensionsUsed marked so.
std::string unapplied_extensions_warning(const json_io::Json& doc) {
    std::set<std::string> used, found;
    if (auto it = doc.find("extensionsUsed"); it != doc.end() && it->is_array())
        for (const auto& e : *it)
            if (e.is_string()) used.insert(e.get<std::string>());
    collect_extensions(doc, found);
    used.insert(found.begin(), found.end());
    std::string list;
    for (const std::string& name : used) {
        if (applied_extensions().count(name)) continue;
        list += (list.empty() ? "" : ", ") + name;
        if (!found.count(name)) continue;
        if (auto it = doc.find("extensionsUsed");
            it == doc.end() || !it->is_array() || std::find(it->begin(), it->end(), name) == it->end())
            list += " (not listed in extensionsUsed)";
    }
    return list.empty() ? "" : "extensions not applied: " + list;
}

// Checks what tinygltf would take on trust and returns the buffer files it may open.
// `warning` receives the unapplied-extensions warning (empty when there is none).
FileGate check_document(const std::string& json_text, const fs::path& folder, std::string& warning) {
    json_io::Json doc;
    try {
        doc = json_io::parse_json(json_text, 64);
        check_gltf_types(doc); // a field of the wrong type would be skipped by tinygltf, silently
    } catch (const json_io::FieldError& e) {
        std::string where = e.line > 0 ? ":" + std::to_string(e.line) + ":" + std::to_string(e.column) : "";
        throw GltfError{(e.path.empty() ? "" : e.path + ": ") + e.what, where};
    }
    if (!doc.is_object()) fail("expected a glTF JSON object at the top level, got " + json_io::describe(doc));
    // tinygltf reads a 1.0 file's fields as 2.0's (its 2.0 check is only that "asset" exists).
    if (auto a = doc.find("asset"); a != doc.end()) {
        auto v = a->find("version");
        if (v == a->end() || !v->is_string() || v->get<std::string>().rfind("2.", 0) != 0)
            fail("asset.version: only glTF 2.0 is supported, got " +
                 (v == a->end() ? std::string("none") : json_io::describe(*v)));
    }

    if (auto it = doc.find("extensionsRequired"); it != doc.end() && it->is_array()) {
        for (size_t i = 0; i < it->size(); ++i) {
            const auto& e = (*it)[i];
            if (e.is_string() && !supported_required_extension(e.get<std::string>())) {
                fail(idx("extensionsRequired", i) + ": the file requires extension " + e.get<std::string>() +
                     ", which glint does not support");
            }
        }
    }

    warning = unapplied_extensions_warning(doc);
    // tinygltf 2.7 hands an image in a bufferView to the image callback as a pointer at the view's
    // byteOffset into the loaded buffer, unchecked: refuse a view that starts past its buffer's
    // declared byteLength (tinygltf checks loaded buffers against byteLength) before it runs.
    auto images = doc.find("images"), views = doc.find("bufferViews"), buffers = doc.find("buffers");
    if (images != doc.end() && images->is_array()) {
        for (size_t i = 0; i < images->size(); ++i) {
            const auto& im = (*images)[i];
            if (!im.is_object() || !im.contains("bufferView") || !im["bufferView"].is_number_unsigned()) continue;
            const uint64_t v = im["bufferView"].get<uint64_t>();
            if (views == doc.end() || !views->is_array() || v >= views->size() || !(*views)[v].is_object()) {
                fail(idx("images", i) + ".bufferView: bufferView " + std::to_string(v) + " does not exist");
            }
            const auto& view = (*views)[v];
            const uint64_t offset = view.value("byteOffset", uint64_t(0)), b = view.value("buffer", uint64_t(0));
            uint64_t buffer_length = 0;
            if (buffers != doc.end() && buffers->is_array() && b < buffers->size() && (*buffers)[b].is_object())
                buffer_length = (*buffers)[b].value("byteLength", uint64_t(0));
            if (offset >= buffer_length) {
                fail(idx("images", i) + ": " + idx("bufferViews", v) + " starts at byte " + std::to_string(offset) +
                     ", past the end of " + idx("buffers", b) + " (" + std::to_string(buffer_length) + " bytes)");
            }
        }
    }

    FileGate gate;
    for (const char* array : {"buffers", "images"}) {
        auto it = doc.find(array);
        if (it == doc.end() || !it->is_array()) continue;
        for (size_t i = 0; i < it->size(); ++i) {
            const auto& item = (*it)[i];
            if (!item.is_object()) continue;
            auto u = item.find("uri");
            if (u == item.end() || !u->is_string()) continue;
            std::string uri = u->get<std::string>();
            if (is_data_uri(uri)) continue;
            std::string path = idx(array, i) + ".uri";
            std::string decoded = percent_decode(uri);
            std::string problem = model_io::uri_problem(decoded);
            if (!problem.empty()) fail(path + ": " + problem + ", got " + json_io::describe(*u));
            Result<fs::path> real = model_io::resolve_inside(folder, decoded);
            if (std::strcmp(array, "images") == 0) {
                if (real)
                    gate.allowed.insert(real->string());
                else
                    gate.image_problems[i] = "cannot open " + json_io::describe(*u) + ": " + real.error().message;
                continue;
            }
            if (!real) fail(path + ": cannot open " + json_io::describe(*u) + ": " + real.error().message);
            gate.allowed.insert(real->string());
        }
    }
    return gate;
}

// ---------------------------------------------------------------------------------------------
// Accessors

int component_bytes(int type) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    }
    return 0;
}

const char* component_name(int type) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return "FLOAT";
    }
    return "?";
}

int type_components(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return 1;
    case TINYGLTF_TYPE_VEC2:
        return 2;
    case TINYGLTF_TYPE_VEC3:
        return 3;
    case TINYGLTF_TYPE_VEC4:
        return 4;
    }
    return 0; // matrices: no attribute glint reads uses them
}

// A checked window onto an accessor's elements: element i starts at data + i * stride and holds
// `components` values of `component_type`, all inside the buffer. A sparse accessor is read once
// into `dense` (count x components values, normalization applied), which get() and index() then
// read instead. data == nullptr and no dense: all zeros (never made by view()).
struct AccessorView {
    const unsigned char* data = nullptr;
    size_t count = 0;
    size_t stride = 0;
    int component_type = 0;
    int components = 0;
    bool normalized = false;
    std::shared_ptr<const std::vector<double>> dense;

    double get(size_t i, int c) const {
        if (dense) return (*dense)[i * size_t(components) + size_t(c)];
        if (!data) return 0.0;
        const unsigned char* p = data + i * stride + size_t(c) * size_t(component_bytes(component_type));
        auto load = [p](auto v) {
            std::memcpy(&v, p, sizeof v);
            return v;
        };
        switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return double(load(float()));
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            double v = load(uint8_t());
            return normalized ? v / 255.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            double v = load(uint16_t());
            return normalized ? v / 65535.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            double v = load(int8_t());
            return normalized ? std::max(v / 127.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            double v = load(int16_t());
            return normalized ? std::max(v / 32767.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return double(load(uint32_t()));
        }
        return 0.0;
    }
    uint32_t index(size_t i) const {
        if (dense) return uint32_t((*dense)[i * size_t(components)]);
        if (!data) return 0;
        const unsigned char* p = data + i * stride;
        switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return *p;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        default: {
            uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
        }
    }
};

struct AccessorRule {
    std::initializer_list<int> types;           // TINYGLTF_TYPE_*
    std::initializer_list<int> component_types; // TINYGLTF_COMPONENT_TYPE_*
};

// ---------------------------------------------------------------------------------------------

class Loader {
public:
    Loader(const tinygltf::Model& gltf, const ModelOptions& options, std::string source, const FileGate& gate)
        : g_(gltf), options_(options), source_(std::move(source)), gate_(gate) {}

    Model run() {
        check_lights();
        materials();
        walk_scene();
        model_io::compute_bounds(model_);
        choose_camera();
        warnings();
        return std::move(model_);
    }

private:
    const tinygltf::Model& g_;
    const ModelOptions& options_;
    std::string source_;
    const FileGate& gate_;
    Model model_;
    std::map<int, uint32_t> textures_used_; // glTF texture index -> Model::textures index
    std::map<int, uint32_t> images_used_;   // glTF image index -> Model::images index
    uint64_t texels_ = 0;

    struct Primitive {
        std::shared_ptr<const Mesh> mesh;
        uint32_t material;
        bool has_normals;
    };
    std::map<int, std::vector<Primitive>> meshes_; // by glTF mesh index, built on first use
    std::vector<Light> gltf_lights_;               // KHR_lights_punctual lights, before placement
    uint64_t vertices_ = 0, faces_ = 0;
    int default_material_ = -1;
    bool morph_targets_ = false, skins_ = false;

    struct CameraPlacement {
        int camera;
        dmat4 world;
    };
    std::vector<CameraPlacement> cameras_; // in traversal order

    // --- accessors ---------------------------------------------------------------------------

    // The bytes of `count` elements of `element` bytes from `byte_offset` into bufferView `view`,
    // all inside the view and its buffer; `stride` receives the step (the view's byteStride, or
    // the element size when it has none or `packed`, as sparse parts are). `name` is the accessor
    // (or sparse part) for messages.
    const unsigned char* window(int view_index, uint64_t byte_offset, uint64_t count, uint64_t element, bool packed,
                                const std::string& name, uint64_t& stride) const {
        if (view_index < 0 || size_t(view_index) >= g_.bufferViews.size()) {
            fail(name + ": bufferView " + std::to_string(view_index) + " does not exist (the file has " +
                 std::to_string(g_.bufferViews.size()) + ")");
        }
        const std::string view_name = idx("bufferViews", size_t(view_index));
        const tinygltf::BufferView& bv = g_.bufferViews[size_t(view_index)];
        if (bv.buffer < 0 || size_t(bv.buffer) >= g_.buffers.size()) {
            fail(view_name + ": buffer " + std::to_string(bv.buffer) + " does not exist (the file has " +
                 std::to_string(g_.buffers.size()) + ")");
        }
        const tinygltf::Buffer& buffer = g_.buffers[size_t(bv.buffer)];
        const uint64_t buffer_size = buffer.data.size();
        // Sizes come from JSON numbers: compare without overflowing (each is < 2^64, sums of two
        // are checked against a bound first).
        if (uint64_t(bv.byteOffset) > buffer_size || uint64_t(bv.byteLength) > buffer_size - bv.byteOffset) {
            fail(view_name + ": byteOffset " + std::to_string(bv.byteOffset) + " + byteLength " +
                 std::to_string(bv.byteLength) + " is past the end of " + idx("buffers", size_t(bv.buffer)) + " (" +
                 std::to_string(buffer_size) + " bytes)");
        }
        stride = bv.byteStride == 0 || packed ? element : uint64_t(bv.byteStride);
        if (stride < element || stride > 252) {
            fail(view_name + ": byteStride " + std::to_string(bv.byteStride) + " must be 0 or in [" +
                 std::to_string(element) + ", 252] for " + name);
        }
        // The last element ends at byteOffset + (count - 1) * stride + element; count and stride
        // are bounded above, so this cannot overflow.
        uint64_t end = uint64_t(count - 1) * stride + element;
        if (byte_offset > bv.byteLength || end > uint64_t(bv.byteLength) - byte_offset) {
            fail(name + ": reads past the end of its bufferView: byteOffset " + std::to_string(byte_offset) + " + " +
                 std::to_string(count) + " elements at stride " + std::to_string(stride) + " need " +
                 std::to_string(byte_offset + end) + " bytes, but " + view_name + " has " +
                 std::to_string(bv.byteLength));
        }
        return buffer.data.data() + bv.byteOffset + byte_offset;
    }

    AccessorView view(int index, const std::string& what, const AccessorRule& rule) const {
        if (index < 0 || size_t(index) >= g_.accessors.size()) {
            fail(what + ": accessor " + std::to_string(index) + " does not exist (the file has " +
                 std::to_string(g_.accessors.size()) + ")");
        }
        const tinygltf::Accessor& a = g_.accessors[size_t(index)];
        const std::string name = what + " (" + idx("accessors", size_t(index)) + ")";

        int components = type_components(a.type);
        if (std::find(rule.types.begin(), rule.types.end(), a.type) == rule.types.end() || components == 0) {
            std::string allowed;
            for (int t : rule.types)
                allowed +=
                    (allowed.empty() ? "" : " or ") +
                    std::string(t == TINYGLTF_TYPE_SCALAR ? "SCALAR" : "VEC" + std::to_string(type_components(t)));
            fail(name + ": type must be " + allowed);
        }
        if (std::find(rule.component_types.begin(), rule.component_types.end(), a.componentType) ==
            rule.component_types.end()) {
            std::string allowed;
            for (int t : rule.component_types)
                allowed += (allowed.empty() ? "" : ", ") + std::string(component_name(t));
            fail(name + ": componentType " + std::to_string(a.componentType) + " is not allowed here; expected " +
                 allowed);
        }
        if (a.count == 0) fail(name + ": count must be at least 1");
        if (a.count > model_io::max_vertices) {
            fail(name + ": count " + std::to_string(a.count) + " is more than glint's limit of " +
                 std::to_string(model_io::max_vertices));
        }

        AccessorView v;
        v.count = a.count;
        v.component_type = a.componentType;
        v.components = components;
        v.normalized = a.normalized;
        const uint64_t element = uint64_t(components) * uint64_t(component_bytes(a.componentType));
        // Without a bufferView the spec makes every element zero unless a sparse part overrides
        // them. Plain zeros draw nothing, and would let a 400-byte file claim 16 million vertices
        // of work (found by fuzzing: 16 s under ASan), so only a sparse accessor may omit it.
        if (a.bufferView < 0 && !a.sparse.isSparse) {
            fail(name + ": has no bufferView and no sparse part, so its " + std::to_string(a.count) +
                 " elements would all be zero");
        }
        if (a.bufferView >= 0) {
            uint64_t stride = 0;
            v.data = window(a.bufferView, a.byteOffset, a.count, element, false, name, stride);
            v.stride = size_t(stride);
        }
        if (a.sparse.isSparse) v.dense = sparse_values(a, v, index);
        return v;
    }

    // The accessor's elements with its sparse substitutions applied (docs/scene-format.md,
    // "Model files": sparse accessors). `base` is its bufferView's window, or all zeros.
    std::shared_ptr<const std::vector<double>> sparse_values(const tinygltf::Accessor& a, const AccessorView& base,
                                                             int index) const {
        const std::string p = idx("accessors", size_t(index)) + ".sparse";
        const auto& sp = a.sparse;
        if (sp.count < 1 || size_t(sp.count) > a.count) {
            fail(p + ".count: must be in [1, " + std::to_string(a.count) + "] (the accessor's count), got " +
                 std::to_string(sp.count));
        }
        // Work must need bytes in the file: zeros that no substitution backs are cheap to claim,
        // so an accessor without a bufferView may hold at most max(65536, 16 x sparse.count)
        // elements (each substitution costs at least 2 bytes of the file).
        const uint64_t zero_limit = std::max<uint64_t>(65536, 16 * uint64_t(sp.count));
        if (a.bufferView < 0 && a.count > zero_limit) {
            fail(idx("accessors", size_t(index)) + ".count: " + std::to_string(a.count) +
                 " elements without a bufferView, but only " + std::to_string(sp.count) + " substituted: at most " +
                 std::to_string(zero_limit) + " (max(65536, 16 x sparse.count))");
        }
        const int ict = sp.indices.componentType;
        if (ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
            fail(p + ".indices.componentType: must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, got " +
                 std::to_string(ict));
        }
        if (sp.indices.byteOffset < 0) fail(p + ".indices.byteOffset: must be >= 0");
        if (sp.values.byteOffset < 0) fail(p + ".values.byteOffset: must be >= 0");
        uint64_t stride = 0;
        AccessorView indices;
        indices.count = size_t(sp.count);
        indices.component_type = ict;
        indices.components = 1;
        indices.data = window(sp.indices.bufferView, uint64_t(sp.indices.byteOffset), indices.count,
                              uint64_t(component_bytes(ict)), true, p + ".indices", stride);
        indices.stride = size_t(stride);
        AccessorView values = base;
        values.count = size_t(sp.count);
        values.data = window(sp.values.bufferView, uint64_t(sp.values.byteOffset), values.count,
                             uint64_t(base.components) * uint64_t(component_bytes(base.component_type)), true,
                             p + ".values", stride);
        values.stride = size_t(stride);

        const size_t n = base.count, k = size_t(base.components);
        auto dense = std::make_shared<std::vector<double>>(n * k, 0.0);
        if (base.data) {
            for (size_t i = 0; i < n; ++i)
                for (size_t c = 0; c < k; ++c) (*dense)[i * k + c] = base.get(i, int(c));
        }
        for (size_t s = 0; s < indices.count; ++s) {
            uint32_t target = indices.index(s);
            if (target >= n) {
                fail(p + ".indices: index " + std::to_string(s) + " is " + std::to_string(target) +
                     ", past the accessor's count " + std::to_string(n));
            }
            if (s > 0 && target <= indices.index(s - 1)) {
                fail(p + ".indices: must be strictly ascending; index " + std::to_string(s) + " is " +
                     std::to_string(target) + " after " + std::to_string(indices.index(s - 1)));
            }
            for (size_t c = 0; c < k; ++c) (*dense)[size_t(target) * k + c] = values.get(s, int(c));
        }
        return dense;
    }

    // --- meshes ------------------------------------------------------------------------------

    const std::vector<Primitive>& mesh(int index, const std::string& node_name) {
        if (index < 0 || size_t(index) >= g_.meshes.size()) {
            fail(node_name + ".mesh: mesh " + std::to_string(index) + " does not exist (the file has " +
                 std::to_string(g_.meshes.size()) + ")");
        }
        auto it = meshes_.find(index);
        if (it != meshes_.end()) return it->second;
        std::vector<Primitive> prims;
        const tinygltf::Mesh& m = g_.meshes[size_t(index)];
        for (size_t p = 0; p < m.primitives.size(); ++p) {
            prims.push_back(primitive(m.primitives[p], idx("meshes", size_t(index)) + "." + idx("primitives", p)));
        }
        return meshes_.emplace(index, std::move(prims)).first->second;
    }

    Primitive primitive(const tinygltf::Primitive& prim, const std::string& path) {
        int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
        const char* mode_text = mode_name(mode);
        if (!mode_text) fail(path + ": mode " + std::to_string(prim.mode) + " is not a glTF primitive mode");
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            fail(path + ": mode " + std::string(mode_text) + " is not supported; only triangles, strips and fans");
        }
        if (!prim.targets.empty()) morph_targets_ = true;

        auto attr = prim.attributes.find("POSITION");
        if (attr == prim.attributes.end()) fail(path + ": has no POSITION attribute");
        using C = std::initializer_list<int>;
        const C float_or_quantized = {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
                                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
        const std::string pos_name = path + ".attributes.POSITION";
        AccessorView pos = view(attr->second, pos_name, {{TINYGLTF_TYPE_VEC3}, float_or_quantized});
        const size_t n = pos.count;
        vertices_ += n;
        if (vertices_ > model_io::max_vertices) {
            fail(pos_name + ": the model has more than " + std::to_string(model_io::max_vertices) + " vertices in all");
        }

        auto mesh = std::make_shared<Mesh>();
        mesh->positions.resize(n);
        for (size_t i = 0; i < n; ++i) {
            dvec3 p(pos.get(i, 0), pos.get(i, 1), pos.get(i, 2));
            for (int c = 0; c < 3; ++c) {
                if (!std::isfinite(p[c]) || std::fabs(p[c]) > model_io::max_coordinate) {
                    fail(pos_name + " (" + idx("accessors", size_t(attr->second)) + "): vertex " + std::to_string(i) +
                         " has a non-finite or huge coordinate (" + num(p[c]) + ")");
                }
            }
            mesh->positions[i] = p;
        }

        bool has_normals = false;
        if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
            const std::string name = path + ".attributes.NORMAL";
            AccessorView nv =
                view(it->second, name,
                     {{TINYGLTF_TYPE_VEC3},
                      {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT}});
            if (nv.count != n) {
                fail(name + ": has " + std::to_string(nv.count) + " elements, POSITION has " + std::to_string(n));
            }
            mesh->normals.resize(n);
            for (size_t i = 0; i < n; ++i) {
                dvec3 v(nv.get(i, 0), nv.get(i, 1), nv.get(i, 2));
                if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
                    fail(name + ": normal " + std::to_string(i) + " is not finite");
                }
                double len = glm::length(v);
                // Zero-length normals stay zero: with_normals replaces them by the averaged one.
                mesh->normals[i] = len > 1e-30 ? v / len : dvec3(0.0);
            }
            has_normals = true;
        }

        if (auto it = prim.attributes.find("COLOR_0"); it != prim.attributes.end()) {
            const std::string name = path + ".attributes.COLOR_0";
            AccessorView cv = view(it->second, name,
                                   {{TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                                    {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}});
            if (cv.count != n) {
                fail(name + ": has " + std::to_string(cv.count) + " elements, POSITION has " + std::to_string(n));
            }
            cv.normalized = true; // integer colours are normalized by definition
            mesh->colors.resize(n);
            for (size_t i = 0; i < n; ++i) {
                dvec3 c(cv.get(i, 0), cv.get(i, 1), cv.get(i, 2)); // alpha ignored
                for (int k = 0; k < 3; ++k) {
                    if (!std::isfinite(c[k]) || c[k] < 0 || c[k] > max_light_value) {
                        fail(name + ": colour " + std::to_string(i) + " has a component outside [0, 1e6] (" +
                             num(c[k]) + ")");
                    }
                }
                mesh->colors[i] = c;
            }
        }

        for (int set = 0; set < 2; ++set) {
            const std::string key = "TEXCOORD_" + std::to_string(set);
            auto it = prim.attributes.find(key);
            if (it == prim.attributes.end()) continue;
            const std::string name = path + ".attributes." + key;
            AccessorView tv = view(it->second, name,
                                   {{TINYGLTF_TYPE_VEC2},
                                    {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}});
            if (tv.count != n) {
                fail(name + ": has " + std::to_string(tv.count) + " elements, POSITION has " + std::to_string(n));
            }
            if (tv.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT && !tv.normalized) {
                fail(name + ": integer texture coordinates must be normalized");
            }
            std::vector<dvec2>& uv = set == 0 ? mesh->uv0 : mesh->uv1;
            uv.resize(n);
            for (size_t i = 0; i < n; ++i) {
                dvec2 t(tv.get(i, 0), tv.get(i, 1));
                if (!std::isfinite(t.x) || !std::isfinite(t.y) || std::fabs(t.x) > model_io::max_coordinate ||
                    std::fabs(t.y) > model_io::max_coordinate) {
                    fail(name + ": texture coordinate " + std::to_string(i) + " is not finite or huge");
                }
                uv[i] = t;
            }
        }

        // Indices, or 0..n-1 for a non-indexed primitive.
        std::vector<uint32_t> indices;
        if (prim.indices >= 0) {
            const std::string name = path + ".indices";
            AccessorView iv = view(prim.indices, name,
                                   {{TINYGLTF_TYPE_SCALAR},
                                    {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT}});
            indices.resize(iv.count);
            for (size_t i = 0; i < iv.count; ++i) {
                uint32_t k = iv.index(i);
                if (k >= n) {
                    fail(name + " (" + idx("accessors", size_t(prim.indices)) + "): index " + std::to_string(k) +
                         " at position " + std::to_string(i) + " is out of range; POSITION has " + std::to_string(n) +
                         " vertices");
                }
                indices[i] = k;
            }
        } else {
            indices.resize(n);
            for (size_t i = 0; i < n; ++i) indices[i] = uint32_t(i);
        }

        // Triangles per the spec's rules for each mode; triangles that repeat a vertex (strip
        // restarts, degenerate joins) are dropped.
        const size_t m = indices.size();
        if (mode == TINYGLTF_MODE_TRIANGLES && m % 3 != 0) {
            fail(path + ": TRIANGLES needs a multiple of 3 indices, got " + std::to_string(m));
        }
        if (m < 3) fail(path + ": needs at least 3 vertices for a triangle, got " + std::to_string(m));
        size_t triangles = mode == TINYGLTF_MODE_TRIANGLES ? m / 3 : m - 2;
        faces_ += triangles;
        if (faces_ > model_io::max_faces) {
            fail(path + ": the model has more than " + std::to_string(model_io::max_faces) + " triangles in all");
        }
        mesh->face_indices.reserve(triangles * 3);
        mesh->face_offsets.reserve(triangles + 1);
        for (size_t t = 0; t < triangles; ++t) {
            uint32_t a, b, c;
            if (mode == TINYGLTF_MODE_TRIANGLES) {
                a = indices[3 * t], b = indices[3 * t + 1], c = indices[3 * t + 2];
            } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                // Odd triangles swap their first two vertices to keep the winding.
                a = indices[t + (t % 2)], b = indices[t + 1 - (t % 2)], c = indices[t + 2];
            } else {
                a = indices[t + 1], b = indices[t + 2], c = indices[0];
            }
            if (a == b || b == c || a == c) continue;
            mesh->add_face({a, b, c});
        }

        uint32_t material;
        if (prim.material >= 0) {
            if (size_t(prim.material) >= g_.materials.size()) {
                fail(path + ".material: material " + std::to_string(prim.material) + " does not exist (the file has " +
                     std::to_string(g_.materials.size()) + ")");
            }
            material = uint32_t(prim.material);
        } else {
            if (default_material_ < 0) {
                default_material_ = int(model_.materials.size());
                model_.materials.push_back(default_material(scene_defaults(Compat::none)));
                model_.materials.back().double_sided = false; // glTF's default material is single-sided
            }
            material = uint32_t(default_material_);
        }
        return {std::move(mesh), material, has_normals};
    }

    // --- materials ---------------------------------------------------------------------------

    static double factor(const tinygltf::Value& ext, const char* key, double fallback, const std::string& path) {
        if (!ext.IsObject() || !ext.Has(key)) return fallback;
        const tinygltf::Value& v = ext.Get(key);
        if (!v.IsNumber()) fail(path + "." + key + ": expected a number");
        return v.GetNumberAsDouble();
    }

    // --- textures ----------------------------------------------------------------------------

    static std::optional<TextureFilter> filter_of(int gl, bool* mipmaps, TextureFilter* mip) {
        switch (gl) {
        case TINYGLTF_TEXTURE_FILTER_NEAREST:
            *mipmaps = false;
            return TextureFilter::nearest;
        case TINYGLTF_TEXTURE_FILTER_LINEAR:
            *mipmaps = false;
            return TextureFilter::linear;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
            *mip = TextureFilter::nearest;
            return TextureFilter::nearest;
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
            *mip = TextureFilter::nearest;
            return TextureFilter::linear;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
            *mip = TextureFilter::linear;
            return TextureFilter::nearest;
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR:
            *mip = TextureFilter::linear;
            return TextureFilter::linear;
        }
        return std::nullopt;
    }

    static TextureWrap wrap_of(int gl, const std::string& path) {
        switch (gl) {
        case TINYGLTF_TEXTURE_WRAP_REPEAT:
            return TextureWrap::repeat;
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
            return TextureWrap::clamp_to_edge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
            return TextureWrap::mirrored_repeat;
        }
        fail(path + ": " + std::to_string(gl) + " is not a glTF wrap mode (10497, 33071 or 33648)");
    }

    // glTF's sampler, or its defaults (no sampler, or filters left out): see scene.h's Sampler.
    Sampler sampler(int index, const std::string& path) const {
        Sampler out;
        if (index < 0) return out;
        if (size_t(index) >= g_.samplers.size()) {
            fail(path + ".sampler: sampler " + std::to_string(index) + " does not exist (the file has " +
                 std::to_string(g_.samplers.size()) + ")");
        }
        const tinygltf::Sampler& gs = g_.samplers[size_t(index)];
        const std::string sp = idx("samplers", size_t(index));
        if (gs.magFilter >= 0) {
            if (gs.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST)
                out.mag = TextureFilter::nearest;
            else if (gs.magFilter == TINYGLTF_TEXTURE_FILTER_LINEAR)
                out.mag = TextureFilter::linear;
            else
                fail(sp + ".magFilter: must be 9728 (NEAREST) or 9729 (LINEAR), got " + std::to_string(gs.magFilter));
        }
        if (gs.minFilter >= 0) {
            std::optional<TextureFilter> f = filter_of(gs.minFilter, &out.mipmaps, &out.mip);
            if (!f) fail(sp + ".minFilter: " + std::to_string(gs.minFilter) + " is not a glTF filter");
            out.min = *f;
        }
        out.wrap_s = wrap_of(gs.wrapS, sp + ".wrapS");
        out.wrap_t = wrap_of(gs.wrapT, sp + ".wrapT");
        return out;
    }

    // The image's bytes: from its checked bufferView, or as our image callback kept them.
    std::vector<uint8_t> image_bytes(size_t index, const std::string& path) const {
        const tinygltf::Image& im = g_.images[index];
        if (im.bufferView >= 0) {
            if (size_t(im.bufferView) >= g_.bufferViews.size()) {
                fail(path + ".bufferView: bufferView " + std::to_string(im.bufferView) + " does not exist");
            }
            const tinygltf::BufferView& bv = g_.bufferViews[size_t(im.bufferView)];
            if (bv.buffer < 0 || size_t(bv.buffer) >= g_.buffers.size()) {
                fail(idx("bufferViews", size_t(im.bufferView)) + ": buffer " + std::to_string(bv.buffer) +
                     " does not exist");
            }
            const std::vector<unsigned char>& data = g_.buffers[size_t(bv.buffer)].data;
            if (uint64_t(bv.byteOffset) > data.size() || uint64_t(bv.byteLength) > data.size() - bv.byteOffset) {
                fail(path + ": " + idx("bufferViews", size_t(im.bufferView)) + " runs past the end of " +
                     idx("buffers", size_t(bv.buffer)) + " (" + std::to_string(data.size()) + " bytes)");
            }
            return {data.begin() + std::ptrdiff_t(bv.byteOffset),
                    data.begin() + std::ptrdiff_t(bv.byteOffset + bv.byteLength)};
        }
        if (im.image.empty()) {
            auto problem = gate_.image_problems.find(index);
            fail(path + ": " +
                 (problem != gate_.image_problems.end() ? problem->second
                  : im.uri.empty()                      ? std::string("has no image data")
                                   : "cannot read \"" + im.uri + "\" (missing, unreadable or empty)"));
        }
        return {im.image.begin(), im.image.end()};
    }

    uint32_t image(int index, const std::string& texture_path) {
        if (index < 0 || size_t(index) >= g_.images.size()) {
            fail(texture_path + ".source: image " + std::to_string(index) + " does not exist (the file has " +
                 std::to_string(g_.images.size()) + ")");
        }
        if (auto it = images_used_.find(index); it != images_used_.end()) return it->second;
        const tinygltf::Image& gi = g_.images[size_t(index)];
        const std::string path = idx("images", size_t(index));
        const std::string name = path + (gi.uri.empty() || is_data_uri(gi.uri) ? "" : " (" + gi.uri + ")");
        Result<TextureImage> decoded = decode_texture_image(name, image_bytes(size_t(index), path));
        if (!decoded) fail(decoded.error().message);
        texels_ += uint64_t(decoded->width) * uint64_t(decoded->height);
        if (texels_ > model_io::max_texels) {
            fail(path + ": the model's textures have more than " + std::to_string(model_io::max_texels) +
                 " pixels in all");
        }
        decoded->name = gi.name.empty() ? name : gi.name;
        decoded->srgb = true; // base colour and emissive are sRGB-encoded colour (glTF 3.9.2)
        model_.images.push_back(std::move(*decoded));
        return images_used_[index] = uint32_t(model_.images.size() - 1);
    }

    // A material's textureInfo as a TextureRef (with KHR_texture_transform), or none: absent, or
    // a texture glint cannot read (warned).
    std::optional<TextureRef> texture_ref(const tinygltf::TextureInfo& info, const std::string& path) {
        if (info.index < 0) return std::nullopt;
        if (size_t(info.index) >= g_.textures.size()) {
            fail(path + ".index: texture " + std::to_string(info.index) + " does not exist (the file has " +
                 std::to_string(g_.textures.size()) + ")");
        }
        TextureRef ref;
        int texcoord = info.texCoord;
        if (auto it = info.extensions.find("KHR_texture_transform"); it != info.extensions.end()) {
            const std::string ep = path + ".extensions.KHR_texture_transform";
            const tinygltf::Value& e = it->second;
            auto pair = [&](const char* key, dvec2 fallback) {
                if (!e.IsObject() || !e.Has(key)) return fallback;
                const tinygltf::Value& v = e.Get(key);
                if (!v.IsArray() || v.ArrayLen() != 2 || !v.Get(0).IsNumber() || !v.Get(1).IsNumber()) {
                    fail(ep + "." + key + ": expected 2 numbers");
                }
                dvec2 out(v.Get(0).GetNumberAsDouble(), v.Get(1).GetNumberAsDouble());
                if (!std::isfinite(out.x) || !std::isfinite(out.y) || std::fabs(out.x) > 1e9 ||
                    std::fabs(out.y) > 1e9) {
                    fail(ep + "." + key + ": must be finite");
                }
                return out;
            };
            ref.offset = pair("offset", dvec2(0.0));
            ref.scale = pair("scale", dvec2(1.0));
            ref.rotation = factor(e, "rotation", 0.0, ep);
            if (!std::isfinite(ref.rotation) || std::fabs(ref.rotation) > 1e9) fail(ep + ".rotation: must be finite");
            if (e.IsObject() && e.Has("texCoord")) {
                double t = factor(e, "texCoord", 0.0, ep);
                if (!(t >= 0) || t != std::floor(t) || t > 1e9) fail(ep + ".texCoord: must be an integer >= 0");
                texcoord = int(t);
            }
        }
        if (texcoord < 0) fail(path + ".texCoord: must be >= 0, got " + std::to_string(texcoord));
        if (texcoord > 1) {
            model_.warnings.push_back(path + ": uses TEXCOORD_" + std::to_string(texcoord) +
                                      "; glint reads TEXCOORD_0 and TEXCOORD_1, so this texture is ignored");
            return std::nullopt;
        }
        ref.texcoord = uint32_t(texcoord);
        const std::string tp = idx("textures", size_t(info.index));
        auto used = textures_used_.find(info.index);
        if (used == textures_used_.end()) {
            const tinygltf::Texture& gt = g_.textures[size_t(info.index)];
            if (gt.source < 0) {
                model_.warnings.push_back(tp + ": has no image glint can decode (only PNG and JPEG); it is ignored");
                return std::nullopt;
            }
            Texture t;
            t.sampler = sampler(gt.sampler, tp);
            t.image = image(gt.source, tp);
            model_.textures.push_back(t);
            used = textures_used_.emplace(info.index, uint32_t(model_.textures.size() - 1)).first;
        }
        ref.texture = used->second;
        return ref;
    }

    void materials() {
        bool textures = false; // textures glint does not apply
        for (size_t i = 0; i < g_.materials.size(); ++i) {
            const tinygltf::Material& gm = g_.materials[i];
            const std::string path = idx("materials", i);
            const auto& pbr = gm.pbrMetallicRoughness;
            auto check = [&](double v, const std::string& field, double lo, double hi) {
                if (!std::isfinite(v) || v < lo || v > hi) {
                    fail(path + "." + field + ": must be in [" + num(lo) + ", " + num(hi) + "], got " + num(v));
                }
                return v;
            };
            dvec3 base(1.0);
            double alpha = 1.0;
            if (!pbr.baseColorFactor.empty()) {
                if (pbr.baseColorFactor.size() != 4)
                    fail(path + ".pbrMetallicRoughness.baseColorFactor: expected 4 numbers");
                for (int c = 0; c < 3; ++c) {
                    base[c] = check(pbr.baseColorFactor[size_t(c)], "pbrMetallicRoughness.baseColorFactor", 0, 1);
                }
                alpha = check(pbr.baseColorFactor[3], "pbrMetallicRoughness.baseColorFactor", 0, 1);
            }
            double metallic = check(pbr.metallicFactor, "pbrMetallicRoughness.metallicFactor", 0, 1);
            double roughness = check(pbr.roughnessFactor, "pbrMetallicRoughness.roughnessFactor", 0, 1);

            // Dielectric reflectance at normal incidence: 0.04, or KHR_materials_specular's
            // specularColorFactor * 0.04 (clamped to 1), times specularFactor.
            dvec3 f0(0.04);
            if (auto it = gm.extensions.find("KHR_materials_specular"); it != gm.extensions.end()) {
                const std::string ext_path = path + ".extensions.KHR_materials_specular";
                double s = check(factor(it->second, "specularFactor", 1.0, ext_path),
                                 "extensions.KHR_materials_specular.specularFactor", 0, 1);
                dvec3 color(1.0);
                if (it->second.IsObject() && it->second.Has("specularColorFactor")) {
                    const tinygltf::Value& c = it->second.Get("specularColorFactor");
                    if (!c.IsArray() || c.ArrayLen() != 3) fail(ext_path + ".specularColorFactor: expected 3 numbers");
                    for (int k = 0; k < 3; ++k) {
                        if (!c.Get(k).IsNumber()) fail(ext_path + ".specularColorFactor: expected 3 numbers");
                        color[k] = check(c.Get(k).GetNumberAsDouble(),
                                         "extensions.KHR_materials_specular.specularColorFactor", 0, max_light_value);
                    }
                }
                f0 = glm::min(f0 * color, dvec3(1.0)) * s;
                if (it->second.IsObject() && it->second.Has("specularTexture")) textures = true;
            }

            Material m;
            m.name = gm.name.empty() ? path : gm.name;
            m.kd = base;
            m.ka = base;
            m.ks = glm::mix(f0, base, metallic);
            // Blinn-Phong exponent with the same highlight width as GGX of this roughness
            // (alpha = roughness^2, n = 2/alpha^2 - 2), kept in [1, 1000].
            double r4 = roughness * roughness * roughness * roughness;
            m.shininess = r4 > 0 ? std::clamp(2.0 / r4 - 2.0, 1.0, 1000.0) : 1000.0;

            dvec3 emissive(0.0);
            if (!gm.emissiveFactor.empty()) {
                if (gm.emissiveFactor.size() != 3) fail(path + ".emissiveFactor: expected 3 numbers");
                for (int c = 0; c < 3; ++c) emissive[c] = check(gm.emissiveFactor[size_t(c)], "emissiveFactor", 0, 1);
            }
            if (auto it = gm.extensions.find("KHR_materials_emissive_strength"); it != gm.extensions.end()) {
                emissive *= check(
                    factor(it->second, "emissiveStrength", 1.0, path + ".extensions.KHR_materials_emissive_strength"),
                    "extensions.KHR_materials_emissive_strength.emissiveStrength", 0, max_light_value);
            }
            m.ke = emissive;

            // Textures: base colour multiplies ka and kd, emissive multiplies ke (io docs:
            // docs/scene-format.md). The others have no input in the lecture's model.
            m.base_color_texture = texture_ref(pbr.baseColorTexture, path + ".pbrMetallicRoughness.baseColorTexture");
            m.emissive_texture = texture_ref(gm.emissiveTexture, path + ".emissiveTexture");
            if (pbr.metallicRoughnessTexture.index >= 0 || gm.normalTexture.index >= 0 ||
                gm.occlusionTexture.index >= 0) {
                textures = true;
            }
            m.alpha = alpha;
            if (gm.alphaMode == "MASK") {
                m.alpha_mode = AlphaMode::mask;
                m.alpha_cutoff = check(gm.alphaCutoff, "alphaCutoff", 0, 1e9);
            } else if (gm.alphaMode == "BLEND") {
                m.alpha_mode = AlphaMode::blend;
                model_.warnings.push_back(path + " (\"" + m.name +
                                          "\"): alphaMode BLEND is drawn opaque (glint does not blend)");
            } else if (gm.alphaMode != "OPAQUE") {
                fail(path + ".alphaMode: must be \"OPAQUE\", \"MASK\" or \"BLEND\", got \"" + gm.alphaMode + "\"");
            }
            m.double_sided = gm.doubleSided;
            model_.materials.push_back(m);
        }
        textures_ = textures;
    }
    bool textures_ = false;

    // --- lights ------------------------------------------------------------------------------

    void check_lights() {
        if (g_.lights.size() > model_io::max_lights) {
            fail("extensions.KHR_lights_punctual.lights: at most " + std::to_string(model_io::max_lights) +
                 " lights, got " + std::to_string(g_.lights.size()));
        }
        for (size_t i = 0; i < g_.lights.size(); ++i) {
            const tinygltf::Light& gl = g_.lights[i];
            const std::string path = "extensions.KHR_lights_punctual." + idx("lights", i);
            Light light;
            if (gl.type == "point")
                light.type = LightType::point;
            else if (gl.type == "spot")
                light.type = LightType::spot;
            else if (gl.type == "directional")
                light.type = LightType::directional;
            else
                fail(path + ".type: unknown light type \"" + gl.type + "\"; glTF defines directional, point and spot");

            dvec3 color(1.0);
            if (!gl.color.empty()) {
                if (gl.color.size() != 3)
                    fail(path + ".color: expected 3 numbers, got " + std::to_string(gl.color.size()));
                for (int c = 0; c < 3; ++c) {
                    double v = gl.color[size_t(c)];
                    if (!std::isfinite(v) || v < 0 || v > max_light_value) {
                        fail(path + ".color: components must be in [0, 1e6], got " + num(v));
                    }
                    color[c] = v;
                }
            }
            if (!std::isfinite(gl.intensity) || gl.intensity < 0 || gl.intensity > max_light_value) {
                fail(path + ".intensity: must be in [0, 1e6], got " + num(gl.intensity));
            }
            light.ambient = dvec3(0.0);
            light.diffuse = light.specular = color * gl.intensity * light_intensity_scale;

            if (light.type != LightType::directional) {
                // Inverse square, the spec's physical falloff; `range` adds its window.
                light.attenuation = dvec3(0, 0, 1);
                if (!std::isfinite(gl.range) || gl.range < 0 || gl.range > 1e6) {
                    fail(path + ".range: must be > 0 (or absent), got " + num(gl.range));
                }
                light.range = gl.range;
            }
            if (light.type == LightType::spot) {
                double inner = gl.spot.innerConeAngle, outer = gl.spot.outerConeAngle;
                if (!std::isfinite(outer) || outer <= 0 || outer > pi / 2) {
                    fail(path + ".spot.outerConeAngle: must be in (0, pi/2], got " + num(outer));
                }
                if (!std::isfinite(inner) || inner < 0 || inner >= outer) {
                    fail(path + ".spot.innerConeAngle: must be in [0, outerConeAngle), got " + num(inner) +
                         " with outerConeAngle " + num(outer));
                }
                light.spot_form = SpotForm::smooth;
                light.inner_cone_deg = inner * 180.0 / pi;
                light.outer_cone_deg = outer * 180.0 / pi;
            }
            gltf_lights_.push_back(light);
        }
    }

    void place_light(const tinygltf::Node& node, const std::string& path, const dmat4& world) {
        auto it = node.extensions.find("KHR_lights_punctual");
        if (it == node.extensions.end()) return;
        const std::string ext_path = path + ".extensions.KHR_lights_punctual";
        if (!it->second.IsObject() || !it->second.Has("light") || !it->second.Get("light").IsNumber()) {
            fail(ext_path + ": expected {\"light\": index}");
        }
        double index = it->second.Get("light").GetNumberAsDouble();
        if (!(index >= 0) || index != std::floor(index) || index >= double(gltf_lights_.size())) {
            fail(ext_path + ".light: light " + num(index) + " does not exist (the file defines " +
                 std::to_string(gltf_lights_.size()) + ")");
        }
        Light light = gltf_lights_[size_t(index)];
        light.position = dvec3(world * glm::dvec4(0, 0, 0, 1));
        dvec3 dir = glm::dmat3(world) * dvec3(0, 0, -1);
        double len = glm::length(dir);
        if (!(len > 1e-12) || !std::isfinite(len)) {
            model_.warnings.push_back(path + ": its transform is degenerate; its light is ignored");
            return;
        }
        light.direction = dir / len;
        if (model_.lights.size() >= model_io::max_lights) {
            fail(path + ": the scene places more than " + std::to_string(model_io::max_lights) + " lights");
        }
        model_.lights.push_back(light);
    }

    // --- nodes -------------------------------------------------------------------------------

    dmat4 local_matrix(const tinygltf::Node& node, const std::string& path) const {
        auto finite = [&](const std::vector<double>& v, const char* field, size_t size) {
            if (v.empty()) return false;
            if (v.size() != size) {
                fail(path + "." + field + ": expected " + std::to_string(size) + " numbers, got " +
                     std::to_string(v.size()));
            }
            for (double x : v) {
                if (!std::isfinite(x) || std::fabs(x) > model_io::max_coordinate) {
                    fail(path + "." + field + ": every number must be finite, got " + num(x));
                }
            }
            return true;
        };
        if (finite(node.matrix, "matrix", 16)) {
            dmat4 m;
            for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = node.matrix[size_t(i)];
            if (std::fabs(m[0][3]) > 1e-9 || std::fabs(m[1][3]) > 1e-9 || std::fabs(m[2][3]) > 1e-9 ||
                std::fabs(m[3][3] - 1) > 1e-9) {
                fail(path + ".matrix: must be affine (elements 3, 7, 11, 15 are 0, 0, 0, 1)");
            }
            m[0][3] = m[1][3] = m[2][3] = 0;
            m[3][3] = 1;
            return m;
        }
        dmat4 m(1.0);
        if (finite(node.translation, "translation", 3)) {
            m = glm::translate(m, dvec3(node.translation[0], node.translation[1], node.translation[2]));
        }
        if (finite(node.rotation, "rotation", 4)) {
            glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]); // w, x, y, z
            double len = glm::length(q);
            if (!(len > 1e-12)) fail(path + ".rotation: must be a unit quaternion, got length 0");
            m = m * glm::mat4_cast(q / len);
        }
        if (finite(node.scale, "scale", 3)) m = glm::scale(m, dvec3(node.scale[0], node.scale[1], node.scale[2]));
        return m;
    }

    // Depth first from the scene's roots, parents before children. A node reached twice means
    // the hierarchy is not a tree (a cycle or two parents): an error, never a loop.
    void walk_scene() {
        if (!g_.skins.empty()) skins_ = true;
        std::vector<int> roots;
        if (!g_.scenes.empty()) {
            size_t s = 0;
            if (g_.defaultScene >= 0) {
                if (size_t(g_.defaultScene) >= g_.scenes.size()) {
                    fail("scene: scene " + std::to_string(g_.defaultScene) + " does not exist (the file has " +
                         std::to_string(g_.scenes.size()) + ")");
                }
                s = size_t(g_.defaultScene);
            }
            roots = g_.scenes[s].nodes;
            for (size_t i = 0; i < roots.size(); ++i) {
                if (roots[i] < 0 || size_t(roots[i]) >= g_.nodes.size()) {
                    fail(idx("scenes", s) + "." + idx("nodes", i) + ": node " + std::to_string(roots[i]) +
                         " does not exist (the file has " + std::to_string(g_.nodes.size()) + ")");
                }
            }
        } else {
            // No scene: every node that is nobody's child.
            std::vector<bool> child(g_.nodes.size(), false);
            for (const auto& n : g_.nodes) {
                for (int c : n.children) {
                    if (c >= 0 && size_t(c) < child.size()) child[size_t(c)] = true;
                }
            }
            for (size_t i = 0; i < g_.nodes.size(); ++i) {
                if (!child[i]) roots.push_back(int(i));
            }
        }

        std::vector<bool> visited(g_.nodes.size(), false);
        struct Item {
            int node;
            dmat4 parent;
        };
        std::vector<Item> stack;
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, dmat4(1.0)});
        size_t count = 0;
        while (!stack.empty()) {
            Item item = stack.back();
            stack.pop_back();
            const std::string path = idx("nodes", size_t(item.node));
            if (visited[size_t(item.node)]) {
                fail(path + ": is reached twice; the node hierarchy must be a tree (a node has one parent and "
                            "is not its own ancestor)");
            }
            visited[size_t(item.node)] = true;
            if (++count > max_nodes) fail("nodes: more than " + std::to_string(max_nodes) + " nodes");
            const tinygltf::Node& node = g_.nodes[size_t(item.node)];
            dmat4 world = item.parent * local_matrix(node, path);

            if (node.mesh >= 0) add_mesh_objects(node, path, world);
            if (node.camera >= 0) {
                if (size_t(node.camera) >= g_.cameras.size()) {
                    fail(path + ".camera: camera " + std::to_string(node.camera) + " does not exist (the file has " +
                         std::to_string(g_.cameras.size()) + ")");
                }
                cameras_.push_back({node.camera, world});
            }
            place_light(node, path, world);

            for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) {
                if (*c < 0 || size_t(*c) >= g_.nodes.size()) {
                    fail(path + ".children: node " + std::to_string(*c) + " does not exist (the file has " +
                         std::to_string(g_.nodes.size()) + ")");
                }
                stack.push_back({*c, world});
            }
        }
    }

    void add_mesh_objects(const tinygltf::Node& node, const std::string& path, const dmat4& world) {
        const std::vector<Primitive>& prims = mesh(node.mesh, path);
        double det = glm::determinant(glm::dmat3(world));
        if (!std::isfinite(det) || std::fabs(det) < 1e-30) {
            model_.warnings.push_back(path + ": its transform is singular (a scale of 0); its mesh is not drawn");
            return;
        }
        const std::string base = node.name.empty() ? path : node.name;
        for (size_t p = 0; p < prims.size(); ++p) {
            if (prims[p].mesh->face_count() == 0) continue; // only degenerate triangles
            if (model_.objects.size() >= model_io::max_objects) {
                fail(path + ": the model has more than " + std::to_string(model_io::max_objects) + " objects");
            }
            Object o;
            o.name = prims.size() > 1 ? base + "#" + std::to_string(p) : base;
            o.shape =
                MeshShape{prims[p].mesh, source_ + "#" + idx("meshes", size_t(node.mesh)) + "." + idx("primitives", p)};
            o.transform = world;
            o.material = prims[p].material;
            // glTF: "When normals are not specified, client implementations MUST calculate flat
            // normals."
            o.normals = prims[p].has_normals ? NormalMode::automatic : NormalMode::face;
            model_.objects.push_back(std::move(o));
        }
    }

    // --- camera ------------------------------------------------------------------------------

    void choose_camera() {
        int wanted = -1;
        const bool asked = options_.camera_index || options_.camera_name;
        if (options_.camera_index) {
            if (*options_.camera_index >= g_.cameras.size()) {
                fail("cameras: camera " + std::to_string(*options_.camera_index) + " was asked for; the file has " +
                     std::to_string(g_.cameras.size()));
            }
            wanted = int(*options_.camera_index);
        } else if (options_.camera_name) {
            std::string names;
            for (size_t i = 0; i < g_.cameras.size(); ++i) {
                if (g_.cameras[i].name == *options_.camera_name) {
                    wanted = int(i);
                    break;
                }
                names += (names.empty() ? "" : ", ") + ("\"" + g_.cameras[i].name + "\"");
            }
            if (wanted < 0) {
                fail("cameras: no camera is named \"" + *options_.camera_name + "\"" +
                     (names.empty() ? " (the file has none)" : " (the file has " + names + ")"));
            }
        }
        for (const CameraPlacement& c : cameras_) {
            if (wanted >= 0 && c.camera != wanted) continue;
            model_.camera = camera(g_.cameras[size_t(c.camera)], idx("cameras", size_t(c.camera)), c.world);
            break;
        }
        if (asked && !model_.camera) fail(idx("cameras", size_t(wanted)) + ": no node of the scene places this camera");
    }

    // A perspective or orthographic camera placed by `world`. The file's aspectRatio (perspective)
    // and xmag (orthographic) give way to the image's aspect, which the scene decides: glint keeps
    // the vertical extent (yfov, ymag) and does not stretch the image.
    Camera camera(const tinygltf::Camera& cam, const std::string& path, const dmat4& world) const {
        const bool ortho = cam.type == "orthographic";
        if (!ortho && cam.type != "perspective") {
            fail(path + ".type: must be \"perspective\" or \"orthographic\", got \"" + cam.type + "\"");
        }
        double znear, zfar;
        Camera c;
        if (ortho) {
            const auto& o = cam.orthographic;
            if (!std::isfinite(o.xmag) || o.xmag == 0 || std::fabs(o.xmag) > model_io::max_coordinate)
                fail(path + ".orthographic.xmag: must be finite and not 0, got " + num(o.xmag));
            if (!std::isfinite(o.ymag) || o.ymag == 0 || std::fabs(o.ymag) > model_io::max_coordinate)
                fail(path + ".orthographic.ymag: must be finite and not 0, got " + num(o.ymag));
            if (!std::isfinite(o.znear) || o.znear < 0)
                fail(path + ".orthographic.znear: must be >= 0, got " + num(o.znear));
            if (!std::isfinite(o.zfar) || o.zfar <= o.znear || o.zfar > 1e15)
                fail(path + ".orthographic.zfar: must be finite and > znear (" + num(o.znear) + "), got " +
                     num(o.zfar));
            c.projection = Projection::orthographic;
            // The spec asks for non-zero magnifications; a negative one would mirror the image,
            // which no viewer does on purpose: glint takes the size.
            c.ymag = std::fabs(o.ymag);
            c.xmag = 0;
            znear = o.znear;
            zfar = o.zfar;
        } else {
            const auto& p = cam.perspective;
            if (!std::isfinite(p.yfov) || p.yfov <= 0 || p.yfov >= pi) {
                fail(path + ".perspective.yfov: must be in (0, pi), got " + num(p.yfov));
            }
            if (!std::isfinite(p.znear) || p.znear <= 0)
                fail(path + ".perspective.znear: must be > 0, got " + num(p.znear));
            if (!std::isfinite(p.zfar) || (p.zfar != 0 && p.zfar <= p.znear)) {
                fail(path + ".perspective.zfar: must be > znear (or absent), got " + num(p.zfar));
            }
            c.fov_y_deg = p.yfov * 180.0 / pi;
            znear = p.znear;
            zfar = p.zfar;
        }
        c.eye = dvec3(world * glm::dvec4(0, 0, 0, 1));
        dvec3 forward = glm::dmat3(world) * dvec3(0, 0, -1);
        dvec3 up = glm::dmat3(world) * dvec3(0, 1, 0);
        if (!(glm::length(forward) > 1e-12) || !(glm::length(glm::cross(forward, up)) > 1e-12)) {
            fail(path + ": the node that places it has a degenerate transform");
        }
        forward = glm::normalize(forward);
        dvec3 center = 0.5 * (model_.bounds_min + model_.bounds_max);
        double distance = std::max(glm::length(center - c.eye), 1.0);
        c.target = c.eye + forward * distance;
        c.up = glm::normalize(up);
        c.near_plane = znear;
        if (zfar > 0) {
            c.far_plane = zfar;
        } else {
            // Infinite projection: far enough to hold the whole model.
            double reach = glm::length(center - c.eye) + 0.5 * glm::length(model_.bounds_max - model_.bounds_min);
            c.far_plane = std::max(2.0 * reach, 1000.0 * c.near_plane);
        }
        return c;
    }

    void warnings() {
        if (textures_) {
            model_.warnings.push_back("metallic-roughness, normal, occlusion and specular textures are ignored (the "
                                      "lighting model has no input for them)");
        }
        if (morph_targets_) model_.warnings.push_back("morph targets are ignored (the base mesh is drawn)");
        if (skins_) model_.warnings.push_back("skins are ignored (meshes are drawn in their bind pose)");
        if (!g_.animations.empty()) model_.warnings.push_back("animations are ignored");
    }
};

// tinygltf's messages end in newlines and may hold several lines: one line for ours.
std::string one_line(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    std::replace(s.begin(), s.end(), '\n', ';');
    return s;
}

} // namespace

Result<Model> load_gltf(const std::filesystem::path& path, const ModelOptions& options) {
    const std::string name = path.string();
    Result<std::string> bytes = model_io::read_file(path, name);
    if (!bytes) return bytes.error();
    try {
        const bool binary = lower_extension(path) == ".glb";
        std::error_code ec;
        fs::path folder = fs::canonical(path.parent_path().empty() ? fs::path(".") : path.parent_path(), ec);
        if (ec) return input_error(name + ": cannot resolve the model's folder: " + ec.message());

        std::string extension_warning;
        FileGate gate = check_document(binary ? glb_json(*bytes) : *bytes, folder, extension_warning);
        gate.bytes_read = bytes->size();

        tinygltf::TinyGLTF loader;
        loader.SetFsCallbacks({&gate_file_exists, &gate_expand_path, &gate_read_file, &gate_write_file, &gate});
        loader.SetImageLoader(&keep_image_bytes, nullptr);
        tinygltf::Model gltf;
        std::string err, warn;
        bool ok = binary ? loader.LoadBinaryFromMemory(&gltf, &err, &warn,
                                                       reinterpret_cast<const unsigned char*>(bytes->data()),
                                                       unsigned(bytes->size()), folder.string())
                         : loader.LoadASCIIFromString(&gltf, &err, &warn, bytes->data(), unsigned(bytes->size()),
                                                      folder.string(), tinygltf::REQUIRE_VERSION);
        if (!ok) {
            return input_error(name +
                               ": tinygltf cannot load the file: " + one_line(err.empty() ? "(no reason given)" : err));
        }
        Model model = Loader(gltf, options, path.generic_string(), gate).run();
        if (!extension_warning.empty()) model.warnings.push_back(extension_warning);
        // tinygltf's warnings, except its notes about image files (an image a material uses and
        // that cannot be read is an error above; others are never decoded).
        std::istringstream lines(warn);
        for (std::string line; std::getline(lines, line);) {
            if (line.empty() || line.find("image") != std::string::npos ||
                line.find("File not found") != std::string::npos) {
                continue;
            }
            model.warnings.push_back("tinygltf: " + line);
        }
        return model;
    } catch (const GltfError& e) {
        return input_error(name + e.where + ": " + e.what);
    } catch (const std::bad_alloc&) {
        return input_error(name + ": the model is too large to load");
    } catch (const std::exception& e) {
        // Not expected (every value is checked first), but a bad file must never crash a caller.
        return input_error(name + ": cannot read the model: " + e.what());
    }
}

} // namespace glint
