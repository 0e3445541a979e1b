#include "io/model_scene.h"

#include "io/scene_defaults.h"

#include <algorithm>
#include <cmath>

namespace glint {

namespace {

constexpr double default_fov_y_deg = 40;
constexpr double rig_ambient = 0.1;

// Framing camera: the bounding sphere fills the smaller image side with a 10% margin.
Camera framing_camera(const Model& model) {
    dvec3 center = 0.5 * (model.bounds_min + model.bounds_max);
    double radius = 0.5 * glm::length(model.bounds_max - model.bounds_min);
    if (!(radius > 1e-9)) radius = 1; // a point or an empty model: a unit sphere around it
    double half_fov = 0.5 * glm::radians(default_fov_y_deg);
    double distance = 1.1 * radius / std::sin(half_fov);
    Camera c;
    c.fov_y_deg = default_fov_y_deg;
    c.target = center;
    c.eye = center + glm::normalize(dvec3(1, 0.8, 2)) * distance;
    c.up = dvec3(0, 1, 0);
    c.near_plane = std::max(distance - 2 * radius, distance * 1e-3);
    c.far_plane = distance + 2 * radius;
    return c;
}

Light directional(dvec3 travel, double diffuse, double specular) {
    Light l;
    l.type = LightType::directional;
    l.direction = glm::normalize(travel);
    l.ambient = dvec3(0.0);
    l.diffuse = dvec3(diffuse);
    l.specular = dvec3(specular);
    return l;
}

// Key, fill and back light in the camera's frame (right r, up u, toward the viewer b), so the rig
// lights what the camera sees whichever way it looks. Each vector is where the light comes from.
std::vector<Light> light_rig(const Camera& c) {
    dvec3 b = glm::normalize(c.eye - c.target);
    dvec3 r = glm::normalize(glm::cross(c.up, b));
    dvec3 u = glm::cross(b, r);
    return {
        directional(-(-0.6 * r + 0.8 * u + 1.0 * b), 0.75, 0.6), // key: upper left, in front
        directional(-(1.0 * r + 0.1 * u + 0.6 * b), 0.3, 0.0),   // fill: right, soft, no highlight
        directional(-(0.2 * r + 0.9 * u - 1.0 * b), 0.4, 0.3),   // back: behind and above, a rim
    };
}

} // namespace

Result<Scene> scene_from_model(const Model& model, const std::filesystem::path& source) {
    if (model.objects.empty()) return input_error(source.string() + ": the model has no triangles to draw");
    SceneDefaults defaults = scene_defaults(Compat::none);
    Scene scene;
    scene.source = source;
    scene.camera = model.camera ? *model.camera : framing_camera(model);
    scene.render.width = 512;
    scene.render.height = 512;
    scene.render.shading = Shading::phong;
    scene.render.viewer = defaults.viewer;
    scene.render.specular = defaults.specular;
    scene.render.flat_convention = defaults.flat_convention;
    scene.render.clamp_vertex_colors = defaults.clamp_vertex_colors;
    scene.materials = model.materials;
    scene.images = model.images;
    scene.textures = model.textures;
    if (scene.materials.empty()) scene.materials.push_back(default_material(defaults));
    scene.objects = model.objects;
    for (Object& o : scene.objects) {
        if (o.material >= scene.materials.size()) o.material = 0; // loaders never do this; stay safe
    }
    if (model.lights.empty()) {
        scene.lights = light_rig(scene.camera);
        scene.global_ambient = dvec3(rig_ambient);
    } else {
        scene.lights = model.lights;
        scene.global_ambient = defaults.global_ambient;
    }
    return scene;
}

} // namespace glint
