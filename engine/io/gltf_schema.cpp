#include "io/gltf_schema.h"

#include <initializer_list>

namespace glint {

namespace {

using json_io::describe;
using json_io::fail;
using json_io::index_path;
using json_io::Json;
using json_io::key_path;

enum class Kind { object, array, string, boolean, number, uint };

using Check = void (*)(const Json&, const std::string&);

struct Rule {
    const char* key;
    Kind kind;
    Check check = nullptr;       // objects: the object's own rules; arrays: each element's
    Kind element = Kind::object; // arrays: the elements' kind
};

const char* kind_text(Kind k) {
    switch (k) {
    case Kind::object:
        return "an object";
    case Kind::array:
        return "an array";
    case Kind::string:
        return "a string";
    case Kind::boolean:
        return "true or false";
    case Kind::number:
        return "a number";
    case Kind::uint:
        return "a non-negative integer";
    }
    return "?";
}

bool is(const Json& j, Kind k) {
    switch (k) {
    case Kind::object:
        return j.is_object();
    case Kind::array:
        return j.is_array();
    case Kind::string:
        return j.is_string();
    case Kind::boolean:
        return j.is_boolean();
    case Kind::number:
        return j.is_number();
    case Kind::uint:
        return j.is_number_unsigned() || (j.is_number_integer() && j.get<int64_t>() >= 0);
    }
    return false;
}

void expect(const Json& j, const std::string& path, Kind k) {
    if (!is(j, k)) fail(path, std::string("expected ") + kind_text(k) + ", got " + describe(j));
}

void extensions(const Json& j, const std::string& path) {
    for (const auto& item : j.items()) expect(item.value(), key_path(path, item.key()), Kind::object);
}

// Checks `j` (already known to be an object) against `rules`; every object may also carry
// `name`, `extensions` and `extras`.
void fields(const Json& j, const std::string& path, std::initializer_list<Rule> rules) {
    for (const Rule& r :
         std::initializer_list<Rule>{{"name", Kind::string}, {"extensions", Kind::object, extensions}}) {
        if (auto it = j.find(r.key); it != j.end()) {
            expect(*it, key_path(path, r.key), r.kind);
            if (r.check) r.check(*it, key_path(path, r.key));
        }
    }
    for (const Rule& r : rules) {
        auto it = j.find(r.key);
        if (it == j.end()) continue;
        const std::string p = key_path(path, r.key);
        expect(*it, p, r.kind);
        if (r.kind == Kind::object && r.check) r.check(*it, p);
        if (r.kind == Kind::array) {
            for (size_t i = 0; i < it->size(); ++i) {
                const Json& e = (*it)[i];
                expect(e, index_path(p, i), r.element);
                if (r.check) r.check(e, index_path(p, i));
            }
        }
    }
}

void texture_info(const Json& j, const std::string& p) {
    fields(j, p,
           {{"index", Kind::uint}, {"texCoord", Kind::uint}, {"scale", Kind::number}, {"strength", Kind::number}});
}
void pbr(const Json& j, const std::string& p) {
    fields(j, p,
           {{"baseColorFactor", Kind::array, nullptr, Kind::number},
            {"baseColorTexture", Kind::object, texture_info},
            {"metallicFactor", Kind::number},
            {"roughnessFactor", Kind::number},
            {"metallicRoughnessTexture", Kind::object, texture_info}});
}
void material(const Json& j, const std::string& p) {
    fields(j, p,
           {{"pbrMetallicRoughness", Kind::object, pbr},
            {"normalTexture", Kind::object, texture_info},
            {"occlusionTexture", Kind::object, texture_info},
            {"emissiveTexture", Kind::object, texture_info},
            {"emissiveFactor", Kind::array, nullptr, Kind::number},
            {"alphaMode", Kind::string},
            {"alphaCutoff", Kind::number},
            {"doubleSided", Kind::boolean}});
}
void attributes(const Json& j, const std::string& p) {
    for (const auto& item : j.items()) expect(item.value(), key_path(p, item.key()), Kind::uint);
}
void target(const Json& j, const std::string& p) { attributes(j, p); }
void primitive(const Json& j, const std::string& p) {
    fields(j, p,
           {{"attributes", Kind::object, attributes},
            {"indices", Kind::uint},
            {"material", Kind::uint},
            {"mode", Kind::uint},
            {"targets", Kind::array, target, Kind::object}});
}
void mesh(const Json& j, const std::string& p) {
    fields(j, p,
           {{"primitives", Kind::array, primitive, Kind::object}, {"weights", Kind::array, nullptr, Kind::number}});
}
void node(const Json& j, const std::string& p) {
    fields(j, p,
           {{"camera", Kind::uint},
            {"children", Kind::array, nullptr, Kind::uint},
            {"skin", Kind::uint},
            {"matrix", Kind::array, nullptr, Kind::number},
            {"mesh", Kind::uint},
            {"rotation", Kind::array, nullptr, Kind::number},
            {"scale", Kind::array, nullptr, Kind::number},
            {"translation", Kind::array, nullptr, Kind::number},
            {"weights", Kind::array, nullptr, Kind::number}});
}
void scene(const Json& j, const std::string& p) { fields(j, p, {{"nodes", Kind::array, nullptr, Kind::uint}}); }
void sparse_part(const Json& j, const std::string& p) {
    fields(j, p, {{"bufferView", Kind::uint}, {"byteOffset", Kind::uint}, {"componentType", Kind::uint}});
}
void sparse(const Json& j, const std::string& p) {
    fields(j, p,
           {{"count", Kind::uint}, {"indices", Kind::object, sparse_part}, {"values", Kind::object, sparse_part}});
}
void accessor(const Json& j, const std::string& p) {
    fields(j, p,
           {{"bufferView", Kind::uint},
            {"byteOffset", Kind::uint},
            {"componentType", Kind::uint},
            {"normalized", Kind::boolean},
            {"count", Kind::uint},
            {"type", Kind::string},
            {"max", Kind::array, nullptr, Kind::number},
            {"min", Kind::array, nullptr, Kind::number},
            {"sparse", Kind::object, sparse}});
}
void buffer_view(const Json& j, const std::string& p) {
    fields(j, p,
           {{"buffer", Kind::uint},
            {"byteOffset", Kind::uint},
            {"byteLength", Kind::uint},
            {"byteStride", Kind::uint},
            {"target", Kind::uint}});
}
void buffer(const Json& j, const std::string& p) { fields(j, p, {{"uri", Kind::string}, {"byteLength", Kind::uint}}); }
void perspective(const Json& j, const std::string& p) {
    fields(j, p,
           {{"aspectRatio", Kind::number}, {"yfov", Kind::number}, {"zfar", Kind::number}, {"znear", Kind::number}});
}
void orthographic(const Json& j, const std::string& p) {
    fields(j, p, {{"xmag", Kind::number}, {"ymag", Kind::number}, {"zfar", Kind::number}, {"znear", Kind::number}});
}
void camera(const Json& j, const std::string& p) {
    fields(j, p,
           {{"type", Kind::string},
            {"perspective", Kind::object, perspective},
            {"orthographic", Kind::object, orthographic}});
}
void image(const Json& j, const std::string& p) {
    fields(j, p, {{"uri", Kind::string}, {"mimeType", Kind::string}, {"bufferView", Kind::uint}});
}
void texture(const Json& j, const std::string& p) { fields(j, p, {{"sampler", Kind::uint}, {"source", Kind::uint}}); }
void sampler(const Json& j, const std::string& p) {
    fields(j, p, {{"magFilter", Kind::uint}, {"minFilter", Kind::uint}, {"wrapS", Kind::uint}, {"wrapT", Kind::uint}});
}
void skin(const Json& j, const std::string& p) {
    fields(
        j, p,
        {{"inverseBindMatrices", Kind::uint}, {"skeleton", Kind::uint}, {"joints", Kind::array, nullptr, Kind::uint}});
}
void animation(const Json& j, const std::string& p) {
    fields(j, p, {{"channels", Kind::array, nullptr, Kind::object}, {"samplers", Kind::array, nullptr, Kind::object}});
}
void asset(const Json& j, const std::string& p) {
    fields(j, p,
           {{"version", Kind::string},
            {"minVersion", Kind::string},
            {"generator", Kind::string},
            {"copyright", Kind::string}});
}

} // namespace

void check_gltf_types(const Json& doc) {
    expect(doc, "", Kind::object);
    fields(doc, "",
           {{"asset", Kind::object, asset},
            {"scene", Kind::uint},
            {"scenes", Kind::array, scene},
            {"nodes", Kind::array, node},
            {"meshes", Kind::array, mesh},
            {"accessors", Kind::array, accessor},
            {"bufferViews", Kind::array, buffer_view},
            {"buffers", Kind::array, buffer},
            {"materials", Kind::array, material},
            {"cameras", Kind::array, camera},
            {"images", Kind::array, image},
            {"textures", Kind::array, texture},
            {"samplers", Kind::array, sampler},
            {"skins", Kind::array, skin},
            {"animations", Kind::array, animation},
            {"extensionsUsed", Kind::array, nullptr, Kind::string},
            {"extensionsRequired", Kind::array, nullptr, Kind::string}});
}

} // namespace glint
