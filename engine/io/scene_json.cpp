// Scene files: JSON -> Scene, with every value checked. The format, its defaults and its ranges
// are documented in docs/scene-format.md; the defaults live in scene_defaults.h.
//
// Structure: one parse_* function per section of the file, each reading its fields through an
// ObjectReader (io/json_reader.h) that rejects unknown keys. Failures throw FieldError (or
// PassedError for a model loader's own Error) and become an input Error at parse_scene's boundary.
#include "io/scene_json.h"

#include "io/json_reader.h"
#include "io/model_scene.h"
#include "io/scene_defaults.h"
#include "model/tone_map.h"
#include "scene/light_type_names.h"
#include "scene/shading_names.h"
#include "scene/tessellation_level.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace glint {

namespace {

using json_io::describe;
using json_io::fail;
using json_io::format_number;
using json_io::index_path;
using json_io::Json;
using json_io::ObjectReader;
using json_io::Range;

// Limits that keep a hostile or mistyped file from exhausting memory or producing values that
// cannot mean anything. Each is far above what a sensible scene uses.
constexpr int max_nesting = 64; // JSON depth (the format needs 4)
constexpr size_t max_file_bytes = size_t(64) << 20;
constexpr double max_coordinate = 1e6;  // positions, offsets, edge vectors, lengths
constexpr double max_light_color = 1e6; // light colours, intensities, ambient, ke
constexpr double max_coefficient = 1e3; // ka, kd, ks (GL allows any value >= 0)
constexpr double max_exponent = 1e4;    // shininess, spot exponent
constexpr double max_attenuation = 1e6;
constexpr double max_angle = 1e6; // rotate_deg (any angle, but finite)
constexpr int max_image_size = 16384;
constexpr int max_segments = 65536;                     // any single tessellation count
constexpr int max_tessellation_level = 1024;            // an object's "tessellation" (sphere: 2048 x 1024)
constexpr uint64_t max_shape_faces = uint64_t(1) << 22; // ~4M faces per primitive
constexpr uint64_t max_scene_faces = uint64_t(1) << 23; // ~8M faces in all
constexpr size_t max_objects = 100000;
constexpr size_t max_materials = 65536;
constexpr size_t max_lights = 1024;
constexpr int max_samples_per_light = 4096;
constexpr uint64_t max_light_samples = 65536; // point lights after expanding area lights

constexpr Range positive_length{0, max_coordinate, /*lo_open=*/true};

// A model loader's Error, passed on unchanged through the FieldError machinery.
struct PassedError {
    Error error;
    std::string path; // the JSON path of the field that named the model file
};

// A model file loaded for a `mesh` object; objects naming the same file (and camera) share it,
// and its materials are appended to the scene once.
struct LoadedModel {
    Model model;
    uint32_t material_offset = 0;
    bool materials_added = false;
};

struct Context {
    const LoadOptions& options;
    SceneDefaults defaults;
    std::filesystem::path base_dir;
    std::map<std::string, uint32_t> material_index;
    uint64_t faces = 0;                        // running total over all objects
    bool file_has_camera = false;              // the scene file has a "camera" section
    std::string camera_from;                   // JSON path of the mesh object whose model camera is used
    bool camera_chosen = false;                // ... because that object asked for it by name or index
    bool camera_auto = false;                  // the file's "camera" is "auto"
    bool cli_camera_used = false;              // --camera INDEX|NAME went to the first placed model
    std::map<std::string, LoadedModel> models; // by resolved path + camera choice
    std::set<std::string> warned;              // model files whose warnings were passed on
};

dvec3 nonzero_vec3(ObjectReader& r, std::string_view key, std::string_view why) {
    const Json& j = r.require(key, why);
    dvec3 v = json_io::read_vec3(j, r.path_of(key), max_coordinate);
    if (glm::length(v) < 1e-12) fail(r.path_of(key), "must not be the zero vector, got " + describe(j));
    return v;
}

std::string list_names(const std::map<std::string, uint32_t>& names) {
    std::string s;
    for (const auto& [name, index] : names) s += (s.empty() ? "" : ", ") + name;
    return s;
}

// ---------------------------------------------------------------------------------------------
// camera, image, render, ambient

void parse_camera(const Json& j, Camera& camera) {
    ObjectReader r(j, "camera", "a camera");
    if (auto v = r.vec3("eye", max_coordinate)) camera.eye = *v;
    if (auto v = r.vec3("target", max_coordinate)) camera.target = *v;
    if (auto v = r.vec3("up", max_coordinate)) camera.up = *v;
    if (auto v = r.enumeration<Projection>(
            "projection", {{"perspective", Projection::perspective}, {"orthographic", Projection::orthographic}}))
        camera.projection = *v;
    const bool ortho = camera.projection == Projection::orthographic;
    if (ortho) {
        // The view's size in world units: "height" (full height), or glTF's half-extents.
        r.forbid("fov_y_deg", "belongs to a perspective camera; an orthographic one takes height or xmag/ymag");
        if (r.has("height")) r.forbid("ymag", "cannot be combined with height (height = 2 ymag); give one");
        if (auto v = r.number("height", positive_length)) camera.ymag = 0.5 * *v;
        if (auto v = r.number("ymag", positive_length)) camera.ymag = *v;
        if (auto v = r.number("xmag", positive_length)) camera.xmag = *v;
        // The eye is a plane, not a point: near may be 0 (not behind it).
        if (auto v = r.number("near", {0, max_coordinate})) camera.near_plane = *v;
    } else {
        for (const char* key : {"height", "xmag", "ymag"})
            r.forbid(key, "belongs to an orthographic camera; add \"projection\": \"orthographic\"");
        if (auto v = r.number("fov_y_deg", {0, 180, true, true})) camera.fov_y_deg = *v;
        if (auto v = r.number("near", positive_length)) camera.near_plane = *v;
    }
    if (auto v = r.number("far", {0, 1e7, true})) camera.far_plane = *v;
    r.finish();

    if (camera.far_plane <= camera.near_plane) {
        fail(r.path_of(r.has("far") ? "far" : "near"), "camera.far must be > camera.near, got near " +
                                                           format_number(camera.near_plane) + " and far " +
                                                           format_number(camera.far_plane));
    }
    dvec3 view = camera.target - camera.eye;
    if (glm::length(view) < 1e-9) {
        fail(r.path_of(r.has("target") ? "target" : "eye"),
             "camera.eye and camera.target must differ, both are [" + format_number(camera.eye.x) + ", " +
                 format_number(camera.eye.y) + ", " + format_number(camera.eye.z) + "]");
    }
    double up_length = glm::length(camera.up);
    if (up_length < 1e-12) fail(r.path_of("up"), "must not be the zero vector");
    double sine = glm::length(glm::cross(view / glm::length(view), camera.up / up_length));
    if (sine < 1e-6) {
        fail(r.path_of("up"), std::string("must not be parallel to the view direction (target - eye)") +
                                  (r.has("up") ? "" : "; the default up is [0, 1, 0], give another"));
    }
}

void parse_image(const Json& j, RenderSettings& render) {
    ObjectReader r(j, "image", "an image description");
    if (auto v = r.integer("width", 1, max_image_size)) render.width = *v;
    if (auto v = r.integer("height", 1, max_image_size)) render.height = *v;
    if (auto v = r.color("background", max_light_color)) render.background = *v;
    r.finish();
}

// render.shadows: true or false (every light casts, or only those that say so), or the settings.
void parse_shadows(const Json& j, const std::string& path, ShadowSettings& s) {
    if (j.is_boolean()) {
        s.all = json_io::read_bool(j, path);
        return;
    }
    if (!j.is_object()) fail(path, "expected true, false or an object of shadow settings, got " + describe(j));
    ObjectReader r(j, path, "shadow settings");
    s.all = r.boolean("all").value_or(true);
    if (auto v = r.integer("resolution", kMinShadowResolution, kMaxShadowResolution)) s.resolution = *v;
    if (auto v = r.number("bias", {0, kMaxShadowBias})) s.bias = *v;
    if (auto v = r.number("slope_bias", {0, kMaxShadowBias})) s.slope_bias = *v;
    if (auto v = r.enumeration<ShadowFilter>(
            "filter", {{"none", ShadowFilter::none}, {"pcf", ShadowFilter::pcf}, {"smooth", ShadowFilter::smooth}}))
        s.filter = *v;
    if (auto v = r.enumeration<AreaShadows>("area",
                                            {{"per_sample", AreaShadows::per_sample}, {"shared", AreaShadows::shared}}))
        s.area = *v;
    r.finish();
}

// Fills `render` from the file and the mode's defaults; `j` may be null (no "render" section).
void parse_render(const Json* j, RenderSettings& render, const SceneDefaults& defaults) {
    render.viewer = defaults.viewer;
    render.specular = defaults.specular;
    render.flat_convention = defaults.flat_convention;
    render.clamp_vertex_colors = defaults.clamp_vertex_colors;
    if (!j) return;

    ObjectReader r(*j, "render", "render settings");
    if (auto v = r.enumeration<Shading>("shading", shading_names)) {
        render.shading = *v;
    }
    auto specular =
        r.enumeration<SpecularModel>("specular", {{"phong", SpecularModel::phong}, {"blinn", SpecularModel::blinn}});
    if (specular && !defaults.specular_forced) render.specular = *specular;
    if (auto v = r.enumeration<Viewer>("viewer", {{"local", Viewer::local}, {"infinite", Viewer::infinite}})) {
        render.viewer = *v;
    }
    if (auto v = r.integer("msaa", 1, 4)) {
        if (*v != 1 && *v != 4) fail(r.path_of("msaa"), "must be 1 or 4, got " + std::to_string(*v));
        render.msaa = *v;
    }
    if (auto v = r.boolean("two_sided")) render.two_sided = *v;
    if (auto v = r.enumeration<FlatConvention>(
            "flat_convention", {{"centroid", FlatConvention::centroid}, {"provoking", FlatConvention::provoking}})) {
        render.flat_convention = *v;
    }
    if (auto v = r.boolean("gouraud_specular")) render.gouraud_specular = *v;
    if (auto v = r.boolean("clamp_vertex_colors")) render.clamp_vertex_colors = *v;
    if (auto v = r.integer("area_samples", 0, max_samples_per_light)) render.area_samples = *v;
    if (auto v = r.boolean("srgb")) render.srgb = *v;
    if (auto v = r.number("exposure", {-kMaxExposure, kMaxExposure})) render.exposure = *v;
    if (auto v = r.enumeration<ToneMap>("tone_map", tone_map_names)) render.tone_map = *v;
    if (auto v = r.boolean("light_culling")) render.light_culling = *v;
    if (auto v = r.number("light_cutoff", {0, 255})) render.light_cutoff = *v;
    if (const Json* v = r.get("shadows")) parse_shadows(*v, r.path_of("shadows"), render.shadows);
    r.finish();
}

// ---------------------------------------------------------------------------------------------
// materials

Material parse_material(const Json& j, const std::string& path, const std::string& name,
                        const SceneDefaults& defaults) {
    ObjectReader r(j, path, "a material");
    Material m;
    m.name = name;
    m.kd = r.color("kd", max_coefficient).value_or(defaults.material_kd);
    m.ka = r.color("ka", max_coefficient).value_or(defaults.material_ka.value_or(m.kd));
    m.ks = r.color("ks", max_coefficient).value_or(defaults.material_ks);
    m.ke = r.color("ke", max_light_color).value_or(defaults.material_ke);
    m.shininess = r.number("shininess", {0, max_exponent}).value_or(defaults.material_shininess);
    r.finish();
    return m;
}

void parse_materials(const Json* j, Scene& scene, Context& ctx) {
    if (j) {
        if (!j->is_object()) {
            fail("materials", "expected an object of named materials ({\"red\": {...}}), got " + describe(*j));
        }
        if (j->size() > max_materials) {
            fail("materials",
                 "at most " + std::to_string(max_materials) + " materials, got " + std::to_string(j->size()));
        }
        for (const auto& item : j->items()) {
            std::string path = json_io::key_path("materials", item.key());
            if (item.key().empty()) fail("materials", "a material name must not be empty");
            ctx.material_index[item.key()] = uint32_t(scene.materials.size());
            scene.materials.push_back(parse_material(item.value(), path, item.key(), ctx.defaults));
        }
    }
    if (scene.materials.empty()) {
        ctx.material_index[default_material_name] = 0;
        scene.materials.push_back(default_material(ctx.defaults));
    }
}

// ---------------------------------------------------------------------------------------------
// objects

// Checks a primitive's face count against the per-shape and per-scene limits.
void count_faces(uint64_t faces, const std::string& path, Context& ctx) {
    if (faces > max_shape_faces) {
        fail(path, "tessellation too fine: " + std::to_string(faces) + " faces, at most " +
                       std::to_string(max_shape_faces) + " per shape");
    }
    ctx.faces += faces;
    if (ctx.faces > max_scene_faces) {
        fail(path, "the scene's objects have " + std::to_string(ctx.faces) + " faces in all, at most " +
                       std::to_string(max_scene_faces));
    }
}

Shape parse_shape(const Json& j, const std::string& path) {
    ObjectReader r(j, path, "a shape");
    enum class Type { sphere, icosphere, plane, cube, cylinder, torus, teapot, zigzag, disk };
    Type type = json_io::read_enum<Type>(r.require("type", "a shape needs a type"), r.path_of("type"),
                                         {{"sphere", Type::sphere},
                                          {"icosphere", Type::icosphere},
                                          {"plane", Type::plane},
                                          {"cube", Type::cube},
                                          {"cylinder", Type::cylinder},
                                          {"torus", Type::torus},
                                          {"teapot", Type::teapot},
                                          {"zigzag", Type::zigzag},
                                          {"disk", Type::disk}});

    Shape shape;
    switch (type) {
    case Type::sphere: {
        SphereShape s;
        s.radius = r.number("radius", positive_length).value_or(s.radius);
        s.segments = r.integer("segments", 3, max_segments).value_or(s.segments);
        s.rings = r.integer("rings", 2, max_segments).value_or(s.rings);
        shape = s;
        break;
    }
    case Type::icosphere: {
        IcosphereShape s;
        s.radius = r.number("radius", positive_length).value_or(s.radius);
        s.subdivisions = r.integer("subdivisions", 0, 16).value_or(s.subdivisions);
        shape = s;
        break;
    }
    case Type::plane: {
        PlaneShape s;
        s.size = r.number("size", positive_length).value_or(s.size);
        s.subdivisions = r.integer("subdivisions", 1, 4096).value_or(s.subdivisions);
        shape = s;
        break;
    }
    case Type::cube: {
        CubeShape s;
        s.size = r.number("size", positive_length).value_or(s.size);
        s.subdivisions = r.integer("subdivisions", 1, 4096).value_or(s.subdivisions);
        shape = s;
        break;
    }
    case Type::cylinder: {
        CylinderShape s;
        s.radius = r.number("radius", positive_length).value_or(s.radius);
        s.height = r.number("height", positive_length).value_or(s.height);
        s.segments = r.integer("segments", 3, max_segments).value_or(s.segments);
        s.caps = r.boolean("caps").value_or(s.caps);
        shape = s;
        break;
    }
    case Type::torus: {
        TorusShape s;
        s.major_radius = r.number("major_radius", positive_length).value_or(s.major_radius);
        s.minor_radius = r.number("minor_radius", positive_length).value_or(s.minor_radius);
        s.segments = r.integer("segments", 3, max_segments).value_or(s.segments);
        s.rings = r.integer("rings", 3, max_segments).value_or(s.rings);
        if (s.minor_radius >= s.major_radius) {
            // A horn or spindle torus intersects itself; its normals are meaningless there.
            fail(r.path_of(r.has("minor_radius") ? "minor_radius" : "major_radius"),
                 "minor_radius must be < major_radius, got minor " + format_number(s.minor_radius) + " and major " +
                     format_number(s.major_radius));
        }
        shape = s;
        break;
    }
    case Type::teapot: {
        TeapotShape s;
        s.size = r.number("size", positive_length).value_or(s.size);
        s.tessellation = r.integer("tessellation", 1, 256).value_or(s.tessellation);
        shape = s;
        break;
    }
    case Type::zigzag: {
        ZigzagShape s;
        s.width = r.number("width", positive_length).value_or(s.width);
        s.depth = r.number("depth", positive_length).value_or(s.depth);
        s.amplitude = r.number("amplitude", {0, max_coordinate}).value_or(s.amplitude);
        s.folds = r.integer("folds", 1, max_segments).value_or(s.folds);
        shape = s;
        break;
    }
    case Type::disk: {
        DiskShape s;
        s.radius = r.number("radius", positive_length).value_or(s.radius);
        s.segments = r.integer("segments", 3, max_segments).value_or(s.segments);
        shape = s;
        break;
    }
    }
    r.finish();
    return shape;
}

// A model path from the file, checked to stay inside the scene's folder (model files are
// untrusted input, and so are scene files that name them). Checks are lexical, plus a
// canonical-path check when the file exists so that a symbolic link cannot lead out.
std::filesystem::path resolve_model_path(const Json& j, const std::string& path,
                                         const std::filesystem::path& base_dir) {
    namespace fs = std::filesystem;
    std::string text = json_io::read_string(j, path);
    const std::string got = ", got " + describe(j);
    if (text.empty()) fail(path, "expected a path to a model file" + got);
    if (text.find('\0') != std::string::npos) fail(path, "must not contain NUL characters" + got);

    // "scheme:" per RFC 3986 (a letter, then letters, digits, + - .), before any '/'.
    size_t colon = text.find(':');
    if (colon != std::string::npos && colon < text.find('/')) {
        bool scheme = colon > 0 && std::isalpha(static_cast<unsigned char>(text[0]));
        for (size_t i = 1; scheme && i < colon; ++i) {
            unsigned char c = static_cast<unsigned char>(text[i]);
            scheme = std::isalnum(c) || c == '+' || c == '-' || c == '.';
        }
        if (scheme) {
            fail(path, "must be a file path relative to the scene's folder; URIs such as http: "
                       "or file: are not allowed" +
                           got);
        }
    }
    if (text[0] == '/' || text[0] == '\\' || fs::path(text).is_absolute()) {
        fail(path, "must be relative to the scene's folder; absolute paths are not allowed" + got);
    }
    if (text.find('\\') != std::string::npos) fail(path, "must use / as the separator, not \\" + got);

    int depth = 0;
    for (const fs::path& part : fs::path(text)) {
        if (part == "..") {
            if (--depth < 0) fail(path, "must stay inside the scene's folder; this `..` leaves it" + got);
        } else if (part != "." && !part.empty()) {
            ++depth;
        }
    }
    if (depth == 0) fail(path, "names the scene's folder itself, not a model file" + got);

    fs::path base = base_dir.empty() ? fs::path(".") : base_dir;
    fs::path resolved = (base / fs::path(text)).lexically_normal();

    std::error_code ec;
    if (fs::exists(resolved, ec)) {
        fs::path real = fs::canonical(resolved, ec);
        fs::path real_base = ec ? fs::path() : fs::canonical(base, ec);
        if (ec) fail(path, "cannot resolve the path: " + ec.message() + got);
        auto [b, r] = std::mismatch(real_base.begin(), real_base.end(), real.begin(), real.end());
        if (b != real_base.end()) {
            fail(path, "resolves outside the scene's folder through a symbolic link" + got);
        }
    }
    return resolved;
}

// The object's `camera` field: which model camera to use (a name or an index).
ModelOptions parse_model_camera(ObjectReader& r) {
    ModelOptions options;
    const Json* j = r.get("camera");
    if (!j) return options;
    std::string path = r.path_of("camera");
    if (j->is_string()) {
        options.camera_name = j->get<std::string>();
    } else if (j->is_number_integer() || j->is_number_unsigned()) {
        options.camera_index = size_t(json_io::read_int(*j, path, 0, 1 << 20));
    } else {
        fail(path, "expected a camera name (string) or index (integer) of the model file, got " + describe(*j));
    }
    return options;
}

LoadedModel& load_mesh_model(const Json& j, const std::string& path, const ModelOptions& options, Context& ctx) {
    std::filesystem::path resolved = resolve_model_path(j, path, ctx.base_dir);
    if (!ctx.options.model_loader)
        fail(path, "cannot load model files here: this reader was given no model loader (LoadOptions::model_loader)");
    std::string key = resolved.generic_string() + "\n" + (options.camera_name ? "n" + *options.camera_name : "") +
                      (options.camera_index ? "i" + std::to_string(*options.camera_index) : "");
    auto it = ctx.models.find(key);
    if (it != ctx.models.end()) return it->second;
    Result<Model> model = ctx.options.model_loader(resolved, path, options);
    if (!model) throw PassedError{model.error(), path};
    if (ctx.options.warnings && ctx.warned.insert(resolved.generic_string()).second) {
        for (const std::string& w : model->warnings) ctx.options.warnings->push_back(j.get<std::string>() + ": " + w);
    }
    return ctx.models.emplace(key, LoadedModel{std::move(model).value(), 0, false}).first->second;
}

// translate * rotate Z * rotate Y * rotate X * scale: scale first, then rotate about X, Y, Z in
// that order (extrinsic, world axes), then translate; or a column-major 4x4 `matrix`.
dmat4 parse_transform(ObjectReader& r) {
    if (const Json* m = r.get("matrix")) {
        for (const char* key : {"translate", "rotate_deg", "scale"}) {
            r.forbid(key, "cannot be combined with matrix; give either matrix or translate/rotate_deg/scale");
        }
        std::string path = r.path_of("matrix");
        if (!m->is_array() || m->size() != 16) {
            fail(path, "expected an array of 16 numbers (column-major 4x4), got " + describe(*m));
        }
        dmat4 mat;
        for (size_t i = 0; i < 16; ++i) {
            mat[int(i / 4)][int(i % 4)] =
                json_io::read_number((*m)[i], index_path(path, i), {-max_coordinate, max_coordinate});
        }
        if (mat[0][3] != 0 || mat[1][3] != 0 || mat[2][3] != 0 || mat[3][3] != 1) {
            fail(path, "must be affine: its bottom row (elements 3, 7, 11, 15 in column-major order) "
                       "must be 0, 0, 0, 1, got " +
                           describe(*m));
        }
        if (std::fabs(glm::determinant(glm::dmat3(mat))) < 1e-12) {
            fail(path, "must be invertible (its 3x3 part is singular), got " + describe(*m));
        }
        return mat;
    }

    dmat4 mat(1.0);
    if (auto t = r.vec3("translate", max_coordinate)) mat = glm::translate(mat, *t);
    if (auto a = r.vec3("rotate_deg", max_angle)) {
        mat = glm::rotate(mat, glm::radians(a->z), dvec3(0, 0, 1));
        mat = glm::rotate(mat, glm::radians(a->y), dvec3(0, 1, 0));
        mat = glm::rotate(mat, glm::radians(a->x), dvec3(1, 0, 0));
    }
    if (const Json* s = r.get("scale")) {
        std::string path = r.path_of("scale");
        dvec3 scale;
        if (s->is_number())
            scale = dvec3(json_io::read_number(*s, path, {-max_coordinate, max_coordinate}));
        else if (s->is_array())
            scale = json_io::read_vec3(*s, path, max_coordinate);
        else
            fail(path, "expected a number or an array of 3 numbers, got " + describe(*s));
        for (int i = 0; i < 3; ++i) {
            if (std::fabs(scale[i]) < 1e-9) {
                fail(path, "must not be 0 (it would flatten the object), got " + describe(*s));
            }
        }
        mat = glm::scale(mat, scale);
    }
    return mat;
}

// Reads one entry of `objects` into the scene: one object for a shape, or one per model object
// for a mesh (with the model's materials, lights and maybe camera).
void parse_object(const Json& j, size_t index, Context& ctx, Scene& scene) {
    const std::string path = index_path("objects", index);
    ObjectReader r(j, path, "an object");
    Object object;
    object.name = r.string("name").value_or(path);

    const Json* shape = r.get("shape");
    const Json* mesh = r.get("mesh");
    if (shape && mesh) fail(r.path_of("mesh"), "an object has a shape or a mesh, not both");
    if (!shape && !mesh) r.require("shape", "an object needs a shape (or a mesh)");
    if (shape) object.shape = parse_shape(*shape, r.path_of("shape"));
    if (shape) r.forbid("camera", "only a mesh object can choose one of its model's cameras");
    if (auto level = r.integer("tessellation", 1, max_tessellation_level)) {
        if (!shape) fail(r.path_of("tessellation"), "only a shape has a tessellation level (a mesh is used as it is)");
        object.shape = retessellate(object.shape, *level);
    }
    if (shape) count_faces(shape_face_count(object.shape), r.path_of("shape"), ctx);
    object.shading = r.enumeration<Shading>("shading", shading_names);

    ModelOptions model_options;
    // --camera INDEX|NAME takes the first placed model's camera, whatever the file says.
    const bool cli_camera = mesh && ctx.options.camera.picks_model_camera() && !ctx.cli_camera_used;
    if (mesh) {
        model_options = parse_model_camera(r);
        if (r.has("camera") && ctx.file_has_camera) {
            fail(r.path_of("camera"), "the scene file has its own \"camera\"; remove one of the two");
        }
        if (cli_camera) {
            model_options = model_camera_options(ctx.options.camera);
            ctx.cli_camera_used = true;
        }
    }
    LoadedModel* loaded = mesh ? &load_mesh_model(*mesh, r.path_of("mesh"), model_options, ctx) : nullptr;

    object.transform = parse_transform(r);

    std::optional<uint32_t> material;
    if (const Json* m = r.get("material")) {
        std::string name = json_io::read_string(*m, r.path_of("material"));
        auto it = ctx.material_index.find(name);
        if (it == ctx.material_index.end()) {
            std::vector<std::string> names;
            for (const auto& [n, i] : ctx.material_index) names.push_back(n);
            std::string suggestion = json_io::closest_match(name, names);
            fail(r.path_of("material"), "unknown material " + describe(*m) +
                                            (suggestion.empty() ? "" : "; did you mean " + suggestion + "?") +
                                            " (defined: " + list_names(ctx.material_index) + ")");
        }
        material = it->second;
    }
    std::optional<NormalMode> normals = r.enumeration<NormalMode>(
        "normals", {{"auto", NormalMode::automatic}, {"average", NormalMode::average}, {"face", NormalMode::face}});
    std::optional<double> crease = r.number("crease_deg", {0, 180});
    r.finish();

    auto add = [&](Object o) {
        if (scene.objects.size() >= max_objects) {
            fail(path, "the scene has more than " + std::to_string(max_objects) +
                           " objects in all (model "
                           "files count each of their objects)");
        }
        scene.objects.push_back(std::move(o));
    };
    if (!loaded) {
        object.material = material.value_or(0);
        object.normals = normals.value_or(NormalMode::automatic);
        object.crease_deg = crease.value_or(0);
        add(std::move(object));
        return;
    }

    // A model: its objects placed by this object's transform; its materials unless this object
    // names one; its lights placed the same way; its camera if the scene file has none.
    Model& model = loaded->model;
    const std::string mesh_path = r.path_of("mesh");
    if (!material && !loaded->materials_added) {
        if (scene.materials.size() + model.materials.size() > max_materials) {
            fail(mesh_path, "the scene has more than " + std::to_string(max_materials) + " materials in all");
        }
        loaded->material_offset = uint32_t(scene.materials.size());
        // The model's textures and images join the scene's; its materials' references move with them.
        const uint32_t texture_offset = uint32_t(scene.textures.size()), image_offset = uint32_t(scene.images.size());
        scene.images.insert(scene.images.end(), model.images.begin(), model.images.end());
        for (Texture t : model.textures) {
            t.image += image_offset;
            scene.textures.push_back(t);
        }
        for (Material m : model.materials) {
            if (m.base_color_texture) m.base_color_texture->texture += texture_offset;
            if (m.emissive_texture) m.emissive_texture->texture += texture_offset;
            scene.materials.push_back(std::move(m));
        }
        loaded->materials_added = true;
    }
    for (const Object& mo : model.objects) {
        const auto& ms = std::get<MeshShape>(mo.shape);
        count_faces(ms.mesh ? ms.mesh->face_count() : 0, mesh_path, ctx);
        Object o = mo;
        o.name = object.name + "/" + mo.name;
        o.transform = object.transform * mo.transform;
        o.material = material ? *material : loaded->material_offset + mo.material;
        if (normals) o.normals = *normals;
        if (crease) o.crease_deg = *crease;
        o.shading = object.shading;
        add(std::move(o));
    }
    const glm::dmat3 linear(object.transform);
    for (Light light : model.lights) {
        if (scene.lights.size() >= max_lights) {
            fail(mesh_path, "the scene has more than " + std::to_string(max_lights) +
                                " lights in all (its model "
                                "files' lights count)");
        }
        light.position = dvec3(object.transform * glm::dvec4(light.position, 1.0));
        light.direction = glm::normalize(linear * light.direction);
        scene.lights.push_back(light);
    }
    // The first model camera wins, unless a later object chooses one explicitly (once); with
    // --camera INDEX|NAME, the flag's pick from the first model, and nothing the file says.
    auto place_camera = [&](const Camera& c) {
        scene.camera = c;
        scene.camera.eye = dvec3(object.transform * glm::dvec4(c.eye, 1.0));
        scene.camera.target = dvec3(object.transform * glm::dvec4(c.target, 1.0));
        scene.camera.up = linear * c.up;
        // An orthographic view keeps its size relative to the model under the object's scale.
        const double scale = glm::length(linear * glm::normalize(c.up));
        scene.camera.xmag = c.xmag * scale;
        scene.camera.ymag = c.ymag * scale;
    };
    if (ctx.options.camera.picks_model_camera()) {
        if (cli_camera && model.camera) {
            place_camera(*model.camera);
            ctx.camera_from = "--camera";
            ctx.camera_chosen = true;
        }
        return;
    }
    const bool explicit_choice = r.has("camera");
    if (explicit_choice && ctx.camera_chosen) {
        fail(r.path_of("camera"), ctx.camera_from + " already chose the scene's camera; only one object may");
    }
    if (model.camera && !ctx.file_has_camera && (explicit_choice || ctx.camera_from.empty())) {
        place_camera(*model.camera);
        ctx.camera_from = mesh_path;
        ctx.camera_chosen = explicit_choice;
    }
}

// ---------------------------------------------------------------------------------------------
// lights

// Fields that belong to some light types only; on another type they are an error that says so
// (rather than "unknown field"), since the user most likely picked the wrong type.
struct TypedField {
    const char* key;
    std::initializer_list<LightType> types;
};
const TypedField typed_light_fields[] = {
    {"position", {LightType::point, LightType::spot}},
    {"direction", {LightType::directional, LightType::spot}},
    {"attenuation", {LightType::point, LightType::spot, LightType::area}},
    {"range", {LightType::point, LightType::spot}},
    {"cutoff_deg", {LightType::spot}},
    {"exponent", {LightType::spot}},
    {"inner_cone_deg", {LightType::spot}},
    {"outer_cone_deg", {LightType::spot}},
    {"shape", {LightType::area}},
    {"center", {LightType::area}},
    {"u", {LightType::area}},
    {"v", {LightType::area}},
    {"samples", {LightType::area}},
    {"pattern", {LightType::area}},
};

void parse_light_colors(ObjectReader& r, Light& light) {
    bool single = r.has("color") || r.has("intensity");
    for (const char* key : {"ambient", "diffuse", "specular"}) {
        if (single) {
            r.forbid(key, "give either color + intensity or ambient/diffuse/specular, not both");
        }
    }
    if (single) {
        dvec3 color = r.color("color", max_light_color).value_or(dvec3(1.0));
        double intensity = r.number("intensity", {0, max_light_color}).value_or(1.0);
        light.ambient = dvec3(0.0);
        light.diffuse = light.specular = color * intensity;
        return;
    }
    if (auto v = r.color("ambient", max_light_color)) light.ambient = *v;
    if (auto v = r.color("diffuse", max_light_color)) light.diffuse = *v;
    if (auto v = r.color("specular", max_light_color)) light.specular = *v;
}

void parse_attenuation(ObjectReader& r, Light& light) {
    const Json* j = r.get("attenuation");
    if (!j) return;
    std::string path = r.path_of("attenuation");
    if (!j->is_array() || j->size() != 3) {
        fail(path, "expected [a, b, c] of 1/(a + b*D + c*D^2), got " + describe(*j));
    }
    for (size_t i = 0; i < 3; ++i) {
        light.attenuation[int(i)] = json_io::read_number((*j)[i], index_path(path, i), {0, max_attenuation});
    }
    if (light.attenuation.x + light.attenuation.y + light.attenuation.z <= 0) {
        fail(path, "a + b + c must be > 0, or 1/(a + b*D + c*D^2) divides by zero, got " + describe(*j));
    }
}

void parse_spot_cone(ObjectReader& r, Light& light) {
    bool gl = r.has("cutoff_deg") || r.has("exponent");
    bool smooth = r.has("inner_cone_deg") || r.has("outer_cone_deg");
    if (gl && smooth) {
        fail(r.path_of(r.has("inner_cone_deg") ? "inner_cone_deg" : "outer_cone_deg"),
             "a spot light has either the GL cone (cutoff_deg, exponent) or the smooth cone "
             "(inner_cone_deg, outer_cone_deg), not both");
    }
    if (!gl && !smooth) {
        r.require("cutoff_deg", "a spot light needs cutoff_deg (GL cone) or outer_cone_deg (smooth cone)");
    }
    if (gl) {
        light.spot_form = SpotForm::gl;
        if (const Json* j = r.get("cutoff_deg")) {
            std::string path = r.path_of("cutoff_deg");
            if (!j->is_number()) fail(path, "expected a number, got " + describe(*j));
            double c = j->get<double>();
            if (!((c >= 0 && c <= 90) || c == 180)) fail(path, "must be in [0, 90] or 180, got " + describe(*j));
            light.cutoff_deg = c;
        }
        light.exponent = r.number("exponent", {0, max_exponent}).value_or(0.0);
        return;
    }
    light.spot_form = SpotForm::smooth;
    light.inner_cone_deg = r.number("inner_cone_deg", {0, 90, false, true}).value_or(0.0);
    light.outer_cone_deg = r.number("outer_cone_deg", {0, 90, true, false}).value_or(45.0);
    if (light.inner_cone_deg >= light.outer_cone_deg) {
        fail(r.path_of(r.has("inner_cone_deg") ? "inner_cone_deg" : "outer_cone_deg"),
             "inner_cone_deg must be < outer_cone_deg, got inner " + format_number(light.inner_cone_deg) +
                 " and outer " + format_number(light.outer_cone_deg));
    }
}

// One count N split over a rect's or disk's two axes in proportion to their lengths, the rule
// area_light.h uses for the CLI override, so a count means the same from the file and the CLI.
void split_samples(int n, const Light& light, int& nu, int& nv) {
    double ratio = glm::length(light.u) / glm::length(light.v);
    nu = std::clamp(int(std::lround(std::sqrt(n * ratio))), 1, n);
    nv = std::max(1, int(std::lround(double(n) / nu)));
    while (nu * nv > max_samples_per_light) (nv > 1 ? nv : nu) -= 1;
}

void parse_area(ObjectReader& r, Light& light) {
    light.area_shape = r.enumeration<AreaShape>(
                            "shape", {{"rect", AreaShape::rect}, {"disk", AreaShape::disk}, {"line", AreaShape::line}})
                           .value_or(AreaShape::rect);
    light.center =
        json_io::read_vec3(r.require("center", "an area light needs a center"), r.path_of("center"), max_coordinate);
    bool line = light.area_shape == AreaShape::line;
    light.u = nonzero_vec3(r, "u",
                           line ? "a line light needs u, the segment's full vector"
                                : "an area light needs u (rect: edge vector; disk: radius vector)");
    if (line) {
        r.forbid("v", "a line light has only u (the segment); v is for rect and disk lights");
    } else {
        light.v = nonzero_vec3(r, "v", "a rect or disk light needs v (rect: edge vector; disk: radius vector)");
        if (glm::length(glm::cross(light.u, light.v)) < 1e-9 * glm::length(light.u) * glm::length(light.v)) {
            fail(r.path_of("v"), "must not be parallel to u (the light would have no area)");
        }
    }
    light.pattern = r.enumeration<SamplePattern>("pattern", {{"grid", SamplePattern::grid},
                                                             {"corners", SamplePattern::corners},
                                                             {"low-discrepancy", SamplePattern::low_discrepancy}})
                        .value_or(SamplePattern::grid);
    if (light.area_shape == AreaShape::disk && light.pattern == SamplePattern::corners) {
        fail(r.path_of("pattern"), "corners needs a rect or line light (a disk has no corners)");
    }

    if (const Json* j = r.get("samples")) {
        std::string path = r.path_of("samples");
        if (j->is_array()) {
            if (line) fail(path, "a line light takes one count, got " + describe(*j));
            if (j->size() != 2) fail(path, "expected a count or [nu, nv], got " + describe(*j));
            light.samples_u = json_io::read_int((*j)[0], index_path(path, 0), 1, max_samples_per_light);
            light.samples_v = json_io::read_int((*j)[1], index_path(path, 1), 1, max_samples_per_light);
            if (light.samples_u * light.samples_v > max_samples_per_light) {
                fail(path, "nu * nv must be <= " + std::to_string(max_samples_per_light) + ", got " +
                               std::to_string(light.samples_u * light.samples_v));
            }
        } else {
            if (!j->is_number()) fail(path, "expected a count or [nu, nv], got " + describe(*j));
            int n = json_io::read_int(*j, path, 1, max_samples_per_light);
            if (line || light.pattern == SamplePattern::low_discrepancy) {
                light.samples_u = n;
                light.samples_v = 1;
            } else {
                split_samples(n, light, light.samples_u, light.samples_v);
            }
        }
    } else if (line) {
        light.samples_u = default_line_samples;
        light.samples_v = 1;
    } else if (light.area_shape == AreaShape::disk) {
        split_samples(default_disk_samples, light, light.samples_u, light.samples_v);
        if (light.pattern == SamplePattern::low_discrepancy) {
            light.samples_u = default_disk_samples;
            light.samples_v = 1;
        }
    } else {
        light.samples_u = default_rect_samples_u;
        light.samples_v = default_rect_samples_v;
    }
}

Light parse_light(const Json& j, size_t index) {
    const std::string path = index_path("lights", index);
    ObjectReader r(j, path, "a light");
    Light light;
    light.type =
        json_io::read_enum<LightType>(r.require("type", "a light needs a type"), r.path_of("type"), light_type_names);

    for (const TypedField& field : typed_light_fields) {
        if (std::find(field.types.begin(), field.types.end(), light.type) != field.types.end()) continue;
        std::string owners;
        for (LightType t : field.types) owners += (owners.empty() ? "" : " and ") + std::string(light_type_name(t));
        r.forbid(field.key, std::string("not a field of a ") + light_type_name(light.type) + " light (only " + owners +
                                " lights have it)");
    }

    parse_light_colors(r, light);
    switch (light.type) {
    case LightType::directional:
        light.direction = glm::normalize(nonzero_vec3(r, "direction", "a directional light needs a direction"));
        break;
    case LightType::point:
        light.position = json_io::read_vec3(r.require("position", "a point light needs a position"),
                                            r.path_of("position"), max_coordinate);
        parse_attenuation(r, light);
        light.range = r.number("range", {0, max_coordinate}).value_or(0.0);
        break;
    case LightType::spot:
        light.position = json_io::read_vec3(r.require("position", "a spot light needs a position"),
                                            r.path_of("position"), max_coordinate);
        light.direction = glm::normalize(nonzero_vec3(r, "direction", "a spot light needs a direction"));
        parse_attenuation(r, light);
        light.range = r.number("range", {0, max_coordinate}).value_or(0.0);
        parse_spot_cone(r, light);
        break;
    case LightType::area:
        parse_area(r, light);
        parse_attenuation(r, light);
        break;
    }
    if (auto v = r.boolean("shadows")) light.shadows = *v;
    r.finish();
    return light;
}

// ---------------------------------------------------------------------------------------------

Scene parse_document(const Json& doc, Context& ctx) {
    Scene scene;
    ObjectReader root(doc, "", "a scene");

    // "camera": "auto" frames every object after they are placed (apply_camera_request).
    const Json* camera = root.get("camera");
    ctx.camera_auto = camera && camera->is_string() && camera->get<std::string>() == "auto";
    if (camera && camera->is_string() && !ctx.camera_auto)
        fail("camera", "expected a camera object or \"auto\", got " + describe(*camera));
    parse_camera(camera && !ctx.camera_auto ? *camera : Json::object(), scene.camera); // defaults pass the same checks
    ctx.file_has_camera = camera != nullptr;
    if (const Json* j = root.get("image")) parse_image(*j, scene.render);
    parse_render(root.get("render"), scene.render, ctx.defaults);
    scene.global_ambient = root.color("ambient", max_light_color).value_or(ctx.defaults.global_ambient);
    parse_materials(root.get("materials"), scene, ctx);

    const Json& objects = root.require("objects", "a scene needs at least one object");
    if (!objects.is_array()) fail("objects", "expected an array of objects, got " + describe(objects));
    if (objects.empty()) fail("objects", "a scene needs at least one object, got []");
    if (objects.size() > max_objects) {
        fail("objects", "at most " + std::to_string(max_objects) + " objects, got " + std::to_string(objects.size()));
    }
    for (size_t i = 0; i < objects.size(); ++i) parse_object(objects[i], i, ctx, scene);

    if (const Json* lights = root.get("lights")) {
        if (!lights->is_array()) fail("lights", "expected an array of lights, got " + describe(*lights));
        const size_t model_lights = scene.lights.size(); // punctual: one sample each
        if (lights->size() + model_lights > max_lights) {
            fail("lights", "at most " + std::to_string(max_lights) + " lights, got " + std::to_string(lights->size()) +
                               (model_lights ? " and " + std::to_string(model_lights) + " from model files" : ""));
        }
        uint64_t samples = model_lights;
        for (size_t i = 0; i < lights->size(); ++i) {
            Light light = parse_light((*lights)[i], i);
            bool area = light.type == LightType::area;
            int override_count = scene.render.area_samples;
            samples += !area                ? 1
                       : override_count > 0 ? uint64_t(override_count)
                                            : uint64_t(light.samples_u) * uint64_t(light.samples_v);
            if (samples > max_light_samples) {
                fail(index_path("lights", i), "the lights expand to " + std::to_string(samples) +
                                                  " point samples in all, at most " +
                                                  std::to_string(max_light_samples));
            }
            scene.lights.push_back(light);
        }
    }
    root.finish();

    const CameraRequest& request = ctx.options.camera;
    if (request.picks_model_camera() && !ctx.cli_camera_used)
        fail("", "--camera " +
                     (request.pick == CameraRequest::Pick::index ? std::to_string(request.index)
                                                                 : "\"" + request.name + "\"") +
                     ": the scene places no model file (a \"mesh\" object) to take a camera from");
    if (ctx.camera_auto || request.pick == CameraRequest::Pick::automatic || request.overrides()) {
        if (Status s = apply_camera_request(scene, request, ctx.camera_auto); !s) fail("", s.error().message);
    }
    // A scene that places a model and says nothing of lights gets the model file's default rig,
    // in the final camera's frame; "lights": [] keeps it dark on purpose.
    if (!ctx.models.empty() && scene.lights.empty() && !root.has("lights")) {
        scene.lights = default_light_rig(scene.camera);
        if (!root.has("ambient")) scene.global_ambient = dvec3(default_rig_ambient);
    }
    return scene;
}

} // namespace

Result<Scene> parse_scene(const std::string& text, const std::string& name, const std::filesystem::path& base_dir,
                          const LoadOptions& options) {
    Context ctx{options, scene_defaults(options.compat), base_dir, {}, 0, false, {}, false, false, false, {}, {}};
    try {
        Scene scene = parse_document(json_io::parse_json(text, max_nesting), ctx);
        scene.source = name;
        return scene;
    } catch (const json_io::FieldError& e) {
        std::string where = name;
        if (e.line > 0) where += ":" + std::to_string(e.line) + ":" + std::to_string(e.column);
        return input_error(where + ": " + (e.path.empty() ? "" : e.path + ": ") + e.what);
    } catch (const PassedError& e) {
        // The model's own message names the model file; say which scene and field named it.
        return Error{e.error.kind, name + ": " + e.path + ": " + e.error.message};
    } catch (const std::bad_alloc&) {
        return input_error(name + ": the scene is too large to load");
    } catch (const nlohmann::json::exception& e) {
        // Not expected (every access is checked first), but a bad file must never crash a caller.
        return input_error(name + ": cannot read the scene: " + e.what());
    }
}

Result<Scene> load_scene(const std::filesystem::path& path, const LoadOptions& options) {
    namespace fs = std::filesystem;
    const std::string name = path.string();
    std::error_code ec;
    fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) return input_error(name + ": cannot open the scene file: no such file");
    if (!fs::is_regular_file(status)) return input_error(name + ": cannot open the scene file: not a regular file");
    uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > max_file_bytes) {
        return input_error(name + ": the scene file is " + std::to_string(size) + " bytes, at most " +
                           std::to_string(max_file_bytes));
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) return input_error(name + ": cannot open the scene file: " + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return input_error(name + ": cannot read the scene file: " + std::strerror(errno));

    LoadOptions with_models = options;
    if (!with_models.model_loader) {
        with_models.model_loader = [](const fs::path& resolved, const std::string&, const ModelOptions& o) {
            return load_model(resolved, o);
        };
    }
    Result<Scene> scene = parse_scene(text.str(), name, path.parent_path(), with_models);
    if (scene) scene->source = path;
    return scene;
}

} // namespace glint
