#include "io/model_scene.h"

#include "io/scene_defaults.h"
#include "scene/framing.h"

#include <algorithm>
#include <cmath>

namespace glint {

namespace {

Light directional(dvec3 travel, double diffuse, double specular) {
    Light l;
    l.type = LightType::directional;
    l.direction = glm::normalize(travel);
    l.ambient = dvec3(0.0);
    l.diffuse = dvec3(diffuse);
    l.specular = dvec3(specular);
    return l;
}

} // namespace

// Key, fill and back light in the camera's frame (right r, up u, toward the viewer b), so the rig
// lights what the camera sees whichever way it looks. Each vector is where the light comes from.
std::vector<Light> default_light_rig(const Camera& c) {
    dvec3 b = glm::normalize(c.eye - c.target);
    dvec3 r = glm::normalize(glm::cross(c.up, b));
    dvec3 u = glm::cross(b, r);
    return {
        directional(-(-0.6 * r + 0.8 * u + 1.0 * b), 0.75, 0.6), // key: upper left, in front
        directional(-(1.0 * r + 0.1 * u + 0.6 * b), 0.3, 0.0),   // fill: right, soft, no highlight
        directional(-(0.2 * r + 0.9 * u - 1.0 * b), 0.4, 0.3),   // back: behind and above, a rim
    };
}

Result<Scene> scene_from_model(const Model& model, const std::filesystem::path& source, const CameraRequest& camera) {
    if (model.objects.empty()) return input_error(source.string() + ": the model has no triangles to draw");
    SceneDefaults defaults = scene_defaults(Compat::none);
    Scene scene;
    scene.source = source;
    // --camera auto starts from the default framing's direction, not the file's camera.
    const bool own = model.camera && camera.pick != CameraRequest::Pick::automatic;
    scene.camera = own ? *model.camera : default_framing(model.bounds_min, model.bounds_max);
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
    // Without overrides, the automatic framing is the default framing made above.
    if (camera.overrides()) {
        if (Status s = apply_camera_request(scene, camera); !s) return s.error();
    }
    if (model.lights.empty()) {
        scene.lights = default_light_rig(scene.camera);
        scene.global_ambient = dvec3(default_rig_ambient);
    } else {
        scene.lights = model.lights;
        scene.global_ambient = defaults.global_ambient;
        // KHR_lights_punctual lights are physical (candela, lux): a PBR viewer's output transform,
        // display-encoded as the viewer shows it.
        scene.render.tone_map = kModelLightsToneMap;
        scene.render.exposure = kModelLightsExposure;
        scene.render.srgb = true;
    }
    return scene;
}

} // namespace glint
