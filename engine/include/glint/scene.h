// Scene: plain data that every renderer (Vulkan, CPU reference, ground truth) and every report
// consumes. No Vulkan, no JSON, no tinygltf types here.
//
// Conventions: right-handed world, +Y up, camera looks down -Z in eye space (glTF's convention).
// Colours are linear RGB. Angles in the file are degrees; this struct keeps them in degrees too
// so that error messages and the file agree.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace glint {

using glm::dmat4;
using glm::dvec2;
using glm::dvec3;

enum class Shading : uint8_t { flat, gouraud, phong };
enum class SpecularModel : uint8_t { phong, blinn }; // (R.V)^n or (N.H)^n
enum class Viewer : uint8_t { local, infinite };     // true V per point, or V = +Z in eye space
enum class FlatConvention : uint8_t { centroid, provoking };
enum class Compat : uint8_t { none, gl };
// The operator between the shaded colour and the display (shaders/tone_map.glsl has the formulas).
enum class ToneMap : uint8_t { none, khr_pbr_neutral, aces }; // = GLINT_TONE_MAP_*
enum class Projection : uint8_t { perspective, orthographic };

// Perspective: rays leave `eye` through the pixels, fov_y_deg wide vertically.
// Orthographic (glTF's xmag/ymag, half-extents in world units): rays are parallel to
// target - eye and leave the plane through `eye`; ymag is half the view's height, xmag half its
// width, and xmag = 0 means ymag x the image's aspect (no stretch, as perspective ignores glTF's
// aspectRatio). The eye is at infinity, so an orthographic camera always lights with the infinite
// viewer (V = the constant direction toward the viewer), whatever RenderSettings::viewer says:
// effective_viewer() in scene/camera.h is the one place that decides. near_plane may be 0 (not
// negative) for an orthographic camera.
struct Camera {
    dvec3 eye{0, 0, 5};
    dvec3 target{0, 0, 0};
    dvec3 up{0, 1, 0};
    double fov_y_deg = 45;
    double near_plane = 0.1;
    double far_plane = 100;
    Projection projection = Projection::perspective;
    double xmag = 0; // orthographic only; 0: ymag x aspect
    double ymag = 1; // orthographic only; > 0
};

// Shadows, opt-in: without them a light reaches every point it faces (the pure local model, and
// every image as it was). A light casts when Light::shadows or ShadowSettings::all is set. The
// renderer uses shadow maps (engine/model/shadow_maps.h has the rule), the ground truth exact
// shadow rays. The visibility scales the light's diffuse and specular terms, not its ambient one.
enum class ShadowFilter : uint8_t {
    none,   // one texel: hard, aliased edges
    pcf,    // 3x3 texels averaged (percentage-closer filtering)
    smooth, // 4x4 texels under a tent (3x3 bilinear taps): continuous across texels
};
enum class AreaShadows : uint8_t {
    per_sample, // every sample of an area light casts from its own cube (N hard copies: banding)
    shared,     // one cube at the light's centre serves all its samples (cheap; one hard shadow)
};
inline constexpr int kMinShadowResolution = 16;
inline constexpr int kMaxShadowResolution = 8192;
inline constexpr double kMaxShadowBias = 100.0; // texels
struct ShadowSettings {
    bool all = false;        // every light casts (render.shadows: true, --shadows)
    int resolution = 1024;   // texels per side of each map (each face of a cube), 16 to 8192
    double bias = 1.0;       // constant depth bias, in map texels at the receiver, >= 0
    double slope_bias = 1.0; // in texels, times tan(angle(N, L)) (capped at 10), >= 0
    ShadowFilter filter = ShadowFilter::pcf;
    AreaShadows area = AreaShadows::per_sample;
};

struct RenderSettings {
    int width = 512;
    int height = 512;
    dvec3 background{0, 0, 0};
    bool transparent_background = false; // clear to (0,0,0,0) instead of (background, 1)
    Shading shading = Shading::phong;
    SpecularModel specular = SpecularModel::phong;
    Viewer viewer = Viewer::local;
    FlatConvention flat_convention = FlatConvention::centroid;
    bool two_sided = false;
    bool gouraud_specular = true;     // false: the lecture's textbook Gouraud (no specular term)
    bool clamp_vertex_colors = false; // GL: per-vertex colours clamped to [0,1] before interpolation
    int msaa = 1;                     // 1 or 4
    bool srgb = false;                // encode sRGB on output (colours are linear otherwise)
    // The output transform, per pixel: colour * 2^exposure, then tone_map, then the clamp to [0,1]
    // (not for HDR float images: Renderer::render_hdr), then the sRGB encode when srgb. 0 EV and
    // none leave every image as it was. A model file with KHR_lights_punctual lights gets
    // khr_pbr_neutral (io/model_scene.h); a scene file gets these defaults.
    double exposure = 0.0; // EV, in [-32, 32]
    ToneMap tone_map = ToneMap::none;
    int area_samples = 0; // > 0 overrides every area light's sample count
    // Phong only. Per screen tile, skip the lights whose contribution there is exactly zero (spot
    // cones, glTF ranges): the image stays byte-identical, frames get cheaper where lights are
    // local. light_cutoff > 0 (in 1/255 of linear colour) also skips, per tile, the weakest lights
    // whose bounded contributions add up to at most light_cutoff; no pixel then moves by more.
    bool light_culling = true;
    double light_cutoff = 0.0;
    ShadowSettings shadows;
};

// Textures (glTF's baseColorTexture and emissiveTexture). They only change the material's inputs:
// at a surface point ka and kd are multiplied by the base-colour texel, ke by the emissive texel;
// the lighting equation is the same. Texels are decoded to linear (sRGB images) before use.
enum class TextureFilter : uint8_t { nearest, linear };
enum class TextureWrap : uint8_t { repeat, clamp_to_edge, mirrored_repeat };

// glTF's sampler. Defaults (a glTF sampler without filters): linear magnification, trilinear
// minification, repeat.
struct Sampler {
    TextureFilter mag = TextureFilter::linear;
    TextureFilter min = TextureFilter::linear;
    bool mipmaps = true;                       // the min filter reads mip levels
    TextureFilter mip = TextureFilter::linear; // between levels (with mipmaps)
    TextureWrap wrap_s = TextureWrap::repeat;
    TextureWrap wrap_t = TextureWrap::repeat;
};

// Decoded pixels: RGBA8, tightly packed, top row first (glTF's UV (0,0) is the top-left corner).
struct TextureImage {
    std::string name;
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba; // width * height * 4
    bool srgb = true;          // colour data: sRGB-encoded RGB, linear alpha
};

struct Texture {
    uint32_t image = 0; // index into Scene::images
    Sampler sampler;
};

// A material's use of a texture, with KHR_texture_transform: uv' = T * R * S * uv, with
// R = [cos r, sin r; -sin r, cos r] (the extension's matrix; rotation in radians).
struct TextureRef {
    uint32_t texture = 0;  // index into Scene::textures
    uint32_t texcoord = 0; // 0: Mesh::uv0, 1: Mesh::uv1
    dvec2 offset{0.0};
    double rotation = 0;
    dvec2 scale{1.0};
};

enum class AlphaMode : uint8_t {
    opaque, // alpha ignored
    mask,   // fragments with alpha < alpha_cutoff are discarded (holes)
    blend,  // drawn opaque (glint does not blend; the loader warns)
};

// Defaults are a scene file's (io/scene_defaults.h, glint's own mode): ka = kd, shininess 32.
struct Material {
    std::string name;
    dvec3 ka{0.8};
    dvec3 kd{0.8};
    dvec3 ks{0.0};
    dvec3 ke{0.0}; // emission, added as is
    double shininess = 32;
    std::optional<TextureRef> base_color_texture; // multiplies ka and kd (rgb), alpha (a)
    std::optional<TextureRef> emissive_texture;   // multiplies ke
    double alpha = 1.0;                           // glTF baseColorFactor.a
    AlphaMode alpha_mode = AlphaMode::opaque;
    double alpha_cutoff = 0.5; // mask only
    // Unset: the scene's rule (no culling; render.two_sided flips back-face normals). false: back
    // faces are culled (glTF's default); true: drawn, lit with the normal flipped (two-sided).
    // render.two_sided = true makes every material two-sided.
    std::optional<bool> double_sided;
};

enum class LightType : uint8_t { directional, point, spot, area };
enum class SpotForm : uint8_t {
    gl,     // max(dot(-L,S),0)^exponent inside cutoff_deg, 0 outside
    smooth, // KHR_lights_punctual: smoothstep-like ramp from outer_cone_deg to inner_cone_deg
};
enum class AreaShape : uint8_t { rect, disk, line };
enum class SamplePattern : uint8_t { grid, corners, low_discrepancy };

struct Light {
    LightType type = LightType::point;
    dvec3 ambient{0.0};
    dvec3 diffuse{1.0};
    dvec3 specular{1.0};

    dvec3 position{0, 0, 0};    // point, spot
    dvec3 direction{0, -1, 0};  // directional: the way the light travels; spot: cone axis
    dvec3 attenuation{1, 0, 0}; // a, b, c of 1/(a + bD + cD^2); point, spot, area samples
    double range = 0;           // > 0: glTF range window clamp(1-(D/range)^4,0,1)^2; 0: none

    SpotForm spot_form = SpotForm::gl;
    double cutoff_deg = 180; // [0,90] or 180 (no cone)
    double exponent = 0;     // >= 0
    double inner_cone_deg = 0;
    double outer_cone_deg = 45;

    // Area lights: N point samples that share the light's colours equally.
    AreaShape area_shape = AreaShape::rect;
    dvec3 center{0, 0, 0};
    dvec3 u{1, 0, 0};  // rect: full edge vector; disk: radius vector; line: full segment vector
    dvec3 v{0, 0, 1};  // rect: full edge vector; disk: second radius vector; line: unused
    int samples_u = 4; // line: the sample count; disk and low-discrepancy: samples_u*samples_v
    int samples_v = 4; // (4x4: a scene file's default for a rect)
    SamplePattern pattern = SamplePattern::grid;

    bool shadows = false; // casts shadows (also when RenderSettings::shadows.all)
};

// Polygon mesh. Faces are polygons (convex ones drawn as a fan, concave or non-planar ones
// ear-clipped; scene/triangulate.h) and stay polygons so that flat shading can light a quad once
// at its centroid.
struct Mesh {
    std::vector<dvec3> positions;
    std::vector<dvec3> normals;            // empty, or one per position
    std::vector<dvec3> colors;             // empty, or one per position (glTF COLOR_0): multiplies ka and kd
    std::vector<dvec2> uv0;                // empty, or one per position (glTF TEXCOORD_0)
    std::vector<dvec2> uv1;                // empty, or one per position (glTF TEXCOORD_1)
    std::vector<uint32_t> face_offsets{0}; // face f uses face_indices[face_offsets[f] .. face_offsets[f+1])
    std::vector<uint32_t> face_indices;

    size_t face_count() const { return face_offsets.size() - 1; }
    size_t face_size(size_t f) const { return face_offsets[f + 1] - face_offsets[f]; }
    void add_face(std::initializer_list<uint32_t> vertices);
    void add_face(const uint32_t* vertices, size_t count);
};

// Primitives. Tessellation parameters live in the shape so a sweep can vary them; the analytic
// description lets the ground-truth renderer intersect the exact surface.
struct SphereShape {
    double radius = 1;
    int segments = 32;
    int rings = 16;
};
struct IcosphereShape {
    double radius = 1;
    int subdivisions = 2;
};
struct PlaneShape {
    double size = 2;
    int subdivisions = 1;
}; // in XZ, normal +Y, centred
struct CubeShape {
    double size = 1;
    int subdivisions = 1;
}; // 6 quad faces per subdivision
struct CylinderShape {
    double radius = 0.5;
    double height = 1;
    int segments = 32;
    bool caps = true;
};
struct TorusShape {
    double major_radius = 1;
    double minor_radius = 0.25;
    int segments = 48;
    int rings = 24;
};
struct TeapotShape {
    double size = 1;
    int tessellation = 8;
}; // per Bezier patch edge
// A zig-zag strip in XY along +X: `folds` ridges; every averaged normal at a fold points +Z
// (the end vertices keep their one face's normal; see primitives.h).
struct ZigzagShape {
    double width = 4;
    double depth = 1;
    double amplitude = 0.5;
    int folds = 8;
};
struct DiskShape {
    double radius = 1;
    int segments = 32;
}; // in XZ, normal +Y
struct MeshShape {
    std::shared_ptr<const Mesh> mesh;
    std::string source;
};

using Shape = std::variant<SphereShape, IcosphereShape, PlaneShape, CubeShape, CylinderShape, TorusShape, TeapotShape,
                           ZigzagShape, DiskShape, MeshShape>;

enum class NormalMode : uint8_t {
    automatic, // the shape's own normals (analytic for primitives, file normals for meshes);
               // averaged when a mesh has none
    average,   // normalized sum of adjacent face normals (the lecture's n = sum/|sum|)
    face,      // each face its own normal (vertices split)
};

struct Object {
    std::string name;
    Shape shape;
    dmat4 transform{1.0};
    uint32_t material = 0;
    NormalMode normals = NormalMode::automatic;
    double crease_deg = 0; // with `average`: faces meeting at more than this do not share normals; 0 = off
    // Per-object shading ("model no more than a scene needs": a flat floor under a Phong
    // sphere). Unset: the scene's render.shading. One frame draws each mode's pipeline.
    std::optional<Shading> shading;
};

struct Scene {
    std::filesystem::path source; // file it came from (for messages); may be empty
    Camera camera;
    RenderSettings render;
    dvec3 global_ambient{0.05};      // a scene file's default (0.2 with --compat gl)
    std::vector<Material> materials; // never empty after loading (a default material is added)
    std::vector<Object> objects;
    std::vector<Light> lights;
    std::vector<TextureImage> images; // decoded texture images (glTF)
    std::vector<Texture> textures;    // image + sampler, referenced by materials
};

// Whether a material has per-fragment inputs: a texture or an alpha mask (a scene without any
// pays nothing for them). Sidedness is per material too, but when every drawn material agrees it
// is a pipeline state instead (render/frame_data.cpp).
inline bool material_has_surface_inputs(const Material& m) {
    return m.base_color_texture || m.emissive_texture || m.alpha_mode == AlphaMode::mask;
}

// One shading for the whole scene, overriding the objects' own (what CLI flags and overrides do).
inline void set_scene_shading(Scene& scene, Shading shading) {
    scene.render.shading = shading;
    for (Object& o : scene.objects) o.shading.reset();
}

// Whether a light casts shadows in this scene.
inline bool casts_shadows(const Scene& scene, const Light& light) { return light.shadows || scene.render.shadows.all; }
inline bool scene_has_shadows(const Scene& scene) {
    for (const Light& l : scene.lights)
        if (casts_shadows(scene, l)) return true;
    return false;
}

// The shading an object is drawn with: its own, or the scene's.
inline Shading shading_of(const Scene& scene, const Object& object) {
    return object.shading.value_or(scene.render.shading);
}

} // namespace glint
