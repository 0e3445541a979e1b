#include <glint/scene_validation.h>

#include "io/scene_defaults.h"
#include "model/tone_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>
#include <variant>

namespace glint {
namespace {

// The loader's limits (io/scene_json.cpp), for values a file and code can both give.
constexpr int max_image_size = 16384;
constexpr size_t max_materials = 65536;
constexpr size_t max_lights = 1024;
constexpr int max_samples_per_light = 4096;
constexpr int max_segments = 65536;
// Textures: as many as the model loader reads (io/model.h's max_textures).
constexpr size_t max_texture_count = 4096;
constexpr int max_texture_size = 16384;

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}
std::string vec(const dvec3& v) { return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]"; }
bool finite(const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool non_negative(const dvec3& v) { return finite(v) && v.x >= 0 && v.y >= 0 && v.z >= 0; }
Error bad(const std::string& field, const std::string& what) {
    return input_error(field + ": " + what, ErrorDomain::scene);
}
std::string at(const char* list, size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }

Status check_camera(const Camera& c) {
    if (!finite(c.eye)) return bad("camera.eye", "must be finite, got " + vec(c.eye));
    if (!finite(c.target)) return bad("camera.target", "must be finite, got " + vec(c.target));
    if (!finite(c.up) || glm::length(c.up) == 0) return bad("camera.up", "must be a non-zero vector, got " + vec(c.up));
    if (c.eye == c.target) return bad("camera.target", "must differ from camera.eye, both are " + vec(c.eye));
    if (glm::length(glm::cross(glm::normalize(c.target - c.eye), glm::normalize(c.up))) < 1e-9)
        return bad("camera.up", "must not be parallel to the view direction, got " + vec(c.up));
    if (c.projection == Projection::orthographic) {
        if (!(c.ymag > 0) || !std::isfinite(c.ymag))
            return bad("camera.ymag", "must be finite and > 0, got " + num(c.ymag));
        if (!(c.xmag >= 0) || !std::isfinite(c.xmag))
            return bad("camera.xmag", "must be finite and >= 0 (0: ymag x the image's aspect), got " + num(c.xmag));
        if (!(c.near_plane >= 0) || !std::isfinite(c.near_plane))
            return bad("camera.near", "must be >= 0 for an orthographic camera, got " + num(c.near_plane));
    } else if (c.projection == Projection::perspective) {
        if (!(c.fov_y_deg > 0 && c.fov_y_deg < 180))
            return bad("camera.fov_y_deg", "must be in (0, 180), got " + num(c.fov_y_deg));
        if (!(c.near_plane > 0) || !std::isfinite(c.near_plane))
            return bad("camera.near", "must be > 0, got " + num(c.near_plane));
    } else {
        return bad("camera.projection",
                   "must be perspective or orthographic, got " + std::to_string(int(c.projection)));
    }
    if (!(c.far_plane > c.near_plane) || !std::isfinite(c.far_plane))
        return bad("camera.far", "must be > camera.near (" + num(c.near_plane) + "), got " + num(c.far_plane));
    return Ok{};
}

// The scene file's ranges for render.shadows (io/scene_json.cpp's parse_shadows), checked even
// when no light casts, as the file's are.
Status check_shadows(const ShadowSettings& s) {
    if (s.resolution < kMinShadowResolution || s.resolution > kMaxShadowResolution)
        return bad("render.shadows.resolution", "must be in [" + std::to_string(kMinShadowResolution) + ", " +
                                                    std::to_string(kMaxShadowResolution) + "] (texels per side), got " +
                                                    std::to_string(s.resolution));
    for (auto [name, v] :
         {std::pair{"render.shadows.bias", s.bias}, std::pair{"render.shadows.slope_bias", s.slope_bias}})
        if (!(v >= 0 && v <= kMaxShadowBias))
            return bad(name, "must be in [0, " + num(kMaxShadowBias) + "] (texels), got " + num(v));
    if (uint32_t(s.filter) > uint32_t(ShadowFilter::smooth))
        return bad("render.shadows.filter", "must be none, pcf or smooth, got " + std::to_string(int(s.filter)));
    if (uint32_t(s.area) > uint32_t(AreaShadows::shared))
        return bad("render.shadows.area", "must be per_sample or shared, got " + std::to_string(int(s.area)));
    return Ok{};
}

Status check_render(const RenderSettings& r) {
    if (r.width < 1 || r.width > max_image_size || r.height < 1 || r.height > max_image_size)
        return bad("image", "width and height must be in [1, " + std::to_string(max_image_size) + "], got " +
                                std::to_string(r.width) + "x" + std::to_string(r.height));
    if (!non_negative(r.background))
        return bad("image.background", "must be finite and >= 0, got " + vec(r.background));
    if (r.msaa != 1 && r.msaa != 4) return bad("render.msaa", "must be 1 or 4, got " + std::to_string(r.msaa));
    if (r.area_samples < 0 || r.area_samples > max_samples_per_light)
        return bad("render.area_samples", "must be in [0, " + std::to_string(max_samples_per_light) + "], got " +
                                              std::to_string(r.area_samples));
    if (!(r.light_cutoff >= 0) || !std::isfinite(r.light_cutoff))
        return bad("render.light_cutoff", "must be finite and >= 0, got " + num(r.light_cutoff));
    if (!(std::abs(r.exposure) <= kMaxExposure))
        return bad("render.exposure", "must be in [-32, 32] (EV), got " + num(r.exposure));
    if (uint32_t(r.tone_map) > uint32_t(ToneMap::aces))
        return bad("render.tone_map", "must be none, khr-pbr-neutral or aces, got " + std::to_string(int(r.tone_map)));
    return check_shadows(r.shadows);
}

Status check_texture_ref(const std::optional<TextureRef>& ref, size_t textures, const std::string& p) {
    if (!ref) return Ok{};
    if (ref->texture >= textures)
        return bad(p + ".texture", std::to_string(ref->texture) + " is out of range (the scene has " +
                                       std::to_string(textures) + " textures)");
    if (ref->texcoord > 1) return bad(p + ".texcoord", "must be 0 or 1, got " + std::to_string(ref->texcoord));
    if (!std::isfinite(ref->offset.x) || !std::isfinite(ref->offset.y) || !std::isfinite(ref->rotation) ||
        !std::isfinite(ref->scale.x) || !std::isfinite(ref->scale.y))
        return bad(p, "offset, rotation and scale must be finite");
    return Ok{};
}

Status check_material(const Material& m, const std::string& p, size_t textures) {
    if (Status s = check_texture_ref(m.base_color_texture, textures, p + ".base_color_texture"); !s) return s;
    if (Status s = check_texture_ref(m.emissive_texture, textures, p + ".emissive_texture"); !s) return s;
    if (!(m.alpha >= 0 && m.alpha <= 1)) return bad(p + ".alpha", "must be in [0, 1], got " + num(m.alpha));
    if (!(m.alpha_cutoff >= 0) || !std::isfinite(m.alpha_cutoff))
        return bad(p + ".alpha_cutoff", "must be finite and >= 0, got " + num(m.alpha_cutoff));
    if (!non_negative(m.ka)) return bad(p + ".ka", "must be finite and >= 0, got " + vec(m.ka));
    if (!non_negative(m.kd)) return bad(p + ".kd", "must be finite and >= 0, got " + vec(m.kd));
    if (!non_negative(m.ks)) return bad(p + ".ks", "must be finite and >= 0, got " + vec(m.ks));
    if (!non_negative(m.ke)) return bad(p + ".ke", "must be finite and >= 0, got " + vec(m.ke));
    if (!(m.shininess >= 0) || !std::isfinite(m.shininess))
        return bad(p + ".shininess", "must be finite and >= 0, got " + num(m.shininess));
    return Ok{};
}

Status check_mesh(const MeshShape& s, const std::string& p) {
    if (!s.mesh) return bad(p, "a mesh shape needs a mesh (MeshShape::mesh is null)");
    const Mesh& m = *s.mesh;
    const size_t n = m.positions.size();
    for (size_t i = 0; i < n; ++i)
        if (!finite(m.positions[i])) return bad(p + ".positions[" + std::to_string(i) + "]", "must be finite");
    if (!m.normals.empty() && m.normals.size() != n)
        return bad(p + ".normals", "must be empty or one per position (" + std::to_string(n) + "), got " +
                                       std::to_string(m.normals.size()));
    if (!m.colors.empty() && m.colors.size() != n)
        return bad(p + ".colors", "must be empty or one per position (" + std::to_string(n) + "), got " +
                                      std::to_string(m.colors.size()));
    for (const auto& [uv, name] : {std::pair{&m.uv0, ".uv0"}, std::pair{&m.uv1, ".uv1"}}) {
        if (!uv->empty() && uv->size() != n)
            return bad(p + name, "must be empty or one per position (" + std::to_string(n) + "), got " +
                                     std::to_string(uv->size()));
        for (size_t i = 0; i < uv->size(); ++i)
            if (!std::isfinite((*uv)[i].x) || !std::isfinite((*uv)[i].y))
                return bad(p + name + "[" + std::to_string(i) + "]", "must be finite");
    }
    if (m.face_offsets.empty() || m.face_offsets.front() != 0 || m.face_offsets.back() != m.face_indices.size())
        return bad(p + ".face_offsets",
                   "must start at 0 and end at face_indices.size() (" + std::to_string(m.face_indices.size()) + ")");
    for (size_t f = 0; f + 1 < m.face_offsets.size(); ++f)
        if (m.face_offsets[f + 1] < m.face_offsets[f] + 3)
            return bad(p + ".faces[" + std::to_string(f) + "]", "a face needs at least 3 vertices");
    for (size_t i = 0; i < m.face_indices.size(); ++i)
        if (m.face_indices[i] >= n)
            return bad(p + ".face_indices[" + std::to_string(i) + "]", std::to_string(m.face_indices[i]) +
                                                                           " is out of range (the mesh has " +
                                                                           std::to_string(n) + " positions)");
    return Ok{};
}

// Sizes > 0 and counts in the loader's ranges, per primitive.
Status check_shape(const Shape& shape, const std::string& p) {
    auto positive = [&](double v, const char* name) -> Status {
        if (!(v > 0) || !std::isfinite(v)) return bad(p + "." + name, "must be > 0, got " + num(v));
        return Ok{};
    };
    auto count = [&](int v, int lo, int hi, const char* name) -> Status {
        if (v < lo || v > hi)
            return bad(p + "." + name,
                       "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
        return Ok{};
    };
    return std::visit(
        [&](const auto& s) -> Status {
            using T = std::decay_t<decltype(s)>;
            Status st = Ok{};
            auto all = [&](std::initializer_list<Status> checks) {
                for (const Status& c : checks)
                    if (!c) return c;
                return Status(Ok{});
            };
            if constexpr (std::is_same_v<T, SphereShape>)
                st = all({positive(s.radius, "radius"), count(s.segments, 3, max_segments, "segments"),
                          count(s.rings, 2, max_segments, "rings")});
            else if constexpr (std::is_same_v<T, IcosphereShape>)
                st = all({positive(s.radius, "radius"), count(s.subdivisions, 0, 16, "subdivisions")});
            else if constexpr (std::is_same_v<T, PlaneShape> || std::is_same_v<T, CubeShape>)
                st = all({positive(s.size, "size"), count(s.subdivisions, 1, 4096, "subdivisions")});
            else if constexpr (std::is_same_v<T, CylinderShape>)
                st = all({positive(s.radius, "radius"), positive(s.height, "height"),
                          count(s.segments, 3, max_segments, "segments")});
            else if constexpr (std::is_same_v<T, TorusShape>) {
                st = all({positive(s.major_radius, "major_radius"), positive(s.minor_radius, "minor_radius"),
                          count(s.segments, 3, max_segments, "segments"), count(s.rings, 3, max_segments, "rings")});
                if (st && s.minor_radius >= s.major_radius)
                    st = bad(p + ".minor_radius", "must be < major_radius, got " + num(s.minor_radius));
            } else if constexpr (std::is_same_v<T, TeapotShape>)
                st = all({positive(s.size, "size"), count(s.tessellation, 1, 256, "tessellation")});
            else if constexpr (std::is_same_v<T, ZigzagShape>)
                st = all(
                    {positive(s.width, "width"), positive(s.depth, "depth"), count(s.folds, 1, max_segments, "folds")});
            else if constexpr (std::is_same_v<T, DiskShape>)
                st = all({positive(s.radius, "radius"), count(s.segments, 3, max_segments, "segments")});
            else if constexpr (std::is_same_v<T, MeshShape>)
                st = check_mesh(s, p);
            return st;
        },
        shape);
}

Status check_light(const Light& l, const std::string& p) {
    if (!non_negative(l.ambient)) return bad(p + ".ambient", "must be finite and >= 0, got " + vec(l.ambient));
    if (!non_negative(l.diffuse)) return bad(p + ".diffuse", "must be finite and >= 0, got " + vec(l.diffuse));
    if (!non_negative(l.specular)) return bad(p + ".specular", "must be finite and >= 0, got " + vec(l.specular));
    if (!finite(l.position)) return bad(p + ".position", "must be finite, got " + vec(l.position));
    if ((l.type == LightType::directional || l.type == LightType::spot) &&
        (!finite(l.direction) || glm::length(l.direction) == 0))
        return bad(p + ".direction", "must be a non-zero vector, got " + vec(l.direction));
    // Attenuation and range shape point, spot and area lights; a directional light ignores them
    // (a scene file refuses them there, a glTF directional light keeps the struct's values).
    if (l.type != LightType::directional) {
        if (!non_negative(l.attenuation) || l.attenuation == dvec3(0))
            return bad(p + ".attenuation", "must be >= 0 and not all 0, got " + vec(l.attenuation));
        if (!(l.range >= 0) || !std::isfinite(l.range)) return bad(p + ".range", "must be >= 0, got " + num(l.range));
    }
    if (l.type == LightType::spot) {
        if (!((l.cutoff_deg >= 0 && l.cutoff_deg <= 90) || l.cutoff_deg == 180))
            return bad(p + ".cutoff_deg", "must be in [0, 90] or 180, got " + num(l.cutoff_deg));
        if (!(l.exponent >= 0) || !std::isfinite(l.exponent))
            return bad(p + ".exponent", "must be >= 0, got " + num(l.exponent));
        if (l.spot_form == SpotForm::smooth &&
            !(l.inner_cone_deg >= 0 && l.inner_cone_deg <= l.outer_cone_deg && l.outer_cone_deg <= 90))
            return bad(p + ".outer_cone_deg", "cones must satisfy 0 <= inner <= outer <= 90, got " +
                                                  num(l.inner_cone_deg) + " and " + num(l.outer_cone_deg));
    }
    if (l.type == LightType::area) {
        if (!finite(l.center) || !finite(l.u) || !finite(l.v)) return bad(p, "center, u and v must be finite");
        if (glm::length(l.u) == 0) return bad(p + ".u", "must be a non-zero vector");
        if (l.samples_u < 1 || l.samples_v < 1 || l.samples_u * int64_t(l.samples_v) > max_samples_per_light)
            return bad(p + ".samples", "must be >= 1 each and at most " + std::to_string(max_samples_per_light) +
                                           " in all, got " + std::to_string(l.samples_u) + "x" +
                                           std::to_string(l.samples_v));
    }
    return Ok{};
}

// Texture images: the renderer's limits, and pixels that match the size.
Status check_textures(const Scene& scene) {
    if (scene.images.size() > max_texture_count || scene.textures.size() > max_texture_count)
        return bad("textures", "at most " + std::to_string(max_texture_count) + " images and textures, got " +
                                   std::to_string(scene.images.size()) + " and " +
                                   std::to_string(scene.textures.size()));
    for (size_t i = 0; i < scene.images.size(); ++i) {
        const TextureImage& im = scene.images[i];
        if (im.width < 1 || im.height < 1 || im.width > max_texture_size || im.height > max_texture_size)
            return bad(at("images", i), "width and height must be in [1, " + std::to_string(max_texture_size) +
                                            "], got " + std::to_string(im.width) + "x" + std::to_string(im.height));
        if (im.rgba.size() != size_t(im.width) * size_t(im.height) * 4)
            return bad(at("images", i) + ".rgba", "must hold width * height * 4 bytes (" +
                                                      std::to_string(size_t(im.width) * size_t(im.height) * 4) +
                                                      "), got " + std::to_string(im.rgba.size()));
    }
    for (size_t i = 0; i < scene.textures.size(); ++i)
        if (scene.textures[i].image >= scene.images.size())
            return bad(at("textures", i) + ".image", std::to_string(scene.textures[i].image) +
                                                         " is out of range (the scene has " +
                                                         std::to_string(scene.images.size()) + " images)");
    return Ok{};
}

} // namespace

Material default_material() { return default_material(scene_defaults(Compat::none)); }

Status validate_scene(const Scene& scene) {
    if (Status s = check_camera(scene.camera); !s) return s;
    if (Status s = check_render(scene.render); !s) return s;
    if (!non_negative(scene.global_ambient))
        return bad("ambient", "must be finite and >= 0, got " + vec(scene.global_ambient));
    if (scene.materials.size() > max_materials)
        return bad("materials",
                   "at most " + std::to_string(max_materials) + ", got " + std::to_string(scene.materials.size()));
    for (size_t i = 0; i < scene.materials.size(); ++i)
        if (Status s = check_material(scene.materials[i], at("materials", i), scene.textures.size()); !s) return s;
    if (Status s = check_textures(scene); !s) return s;
    const size_t materials = std::max<size_t>(scene.materials.size(), 1); // empty: the default one
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        const std::string p = at("objects", i);
        if (o.material >= materials)
            return bad(p + ".material", std::to_string(o.material) + " is out of range (the scene has " +
                                            std::to_string(materials) +
                                            (materials == 1 ? " material)" : " materials)"));
        for (int c = 0; c < 4; ++c)
            if (!finite(dvec3(o.transform[c])) || !std::isfinite(o.transform[c][3]))
                return bad(p + ".transform", "must be finite");
        if (!(o.crease_deg >= 0 && o.crease_deg <= 180))
            return bad(p + ".crease_deg", "must be in [0, 180], got " + num(o.crease_deg));
        if (Status s = check_shape(o.shape, p + ".shape"); !s) return s;
    }
    if (scene.lights.size() > max_lights)
        return bad("lights", "at most " + std::to_string(max_lights) + ", got " + std::to_string(scene.lights.size()));
    for (size_t i = 0; i < scene.lights.size(); ++i)
        if (Status s = check_light(scene.lights[i], at("lights", i)); !s) return s;
    return Ok{};
}

} // namespace glint
