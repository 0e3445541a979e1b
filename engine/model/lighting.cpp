#include "model/lighting.h"

#include "scene/camera.h"

#include <algorithm>
#include <cmath>

namespace glint {

double model_pow(double x, double n) { return n == 0.0 ? 1.0 : std::pow(std::max(x, 0.0), n); }

double spot_factor(const PunctualLight& light, double cd) {
    if (light.spot_form == SpotForm::smooth) {
        double t = std::clamp(cd * light.smooth_scale + light.smooth_offset, 0.0, 1.0);
        return t * t;
    }
    if (light.cos_cutoff < -1.5) return 1.0;
    return cd >= light.cos_cutoff ? model_pow(cd, light.exponent) : 0.0;
}

dvec3 light_vector(const PunctualLight& light, dvec3 P, dvec3 N) {
    if (light.kind == PunctualKind::directional) return -light.direction;
    dvec3 d = light.position - P;
    double D = glm::length(d);
    return D > kMinLightDistance ? d / D : N;
}

dvec3 light_contribution(const PunctualLight& light, const Material& m, dvec3 P, dvec3 N, dvec3 V, ShadeOptions options,
                         double visibility) {
    dvec3 L;
    double scale = 1.0;
    if (light.kind == PunctualKind::directional) {
        L = -light.direction;
    } else {
        dvec3 d = light.position - P;
        double D = glm::length(d);
        L = D > kMinLightDistance ? d / D : N;
        double Dc = std::max(D, kMinLightDistance);
        const dvec3& att = light.attenuation;
        scale = 1.0 / (att.x + att.y * Dc + att.z * Dc * Dc);
        if (light.range > 0) {
            double r = Dc / light.range;
            double w = std::clamp(1.0 - r * r * r * r, 0.0, 1.0);
            scale *= w * w;
        }
        if (light.kind == PunctualKind::spot) scale *= spot_factor(light, glm::dot(-L, light.direction));
    }
    double ndl = glm::dot(N, L);
    dvec3 c = m.ka * light.ambient + visibility * (m.kd * light.diffuse * std::max(ndl, 0.0));
    if (options.specular && ndl > 0.0) {
        double s;
        if (options.blinn) {
            dvec3 h = L + V;
            double hl = glm::length(h);
            s = hl > 0.0 ? glm::dot(N, h) / hl : 0.0;
        } else {
            s = glm::dot(glm::reflect(-L, N), V);
        }
        c += visibility * (m.ks * light.specular * model_pow(s, m.shininess));
    }
    return scale * c;
}

dvec3 base_term(const Material& m, dvec3 global_ambient) { return m.ke + m.ka * global_ambient; }

dvec3 view_vector(dvec3 P, dvec3 N, dvec3 eye, dvec3 view_dir, bool infinite_viewer) {
    if (infinite_viewer) return view_dir;
    dvec3 v = eye - P;
    double l = glm::length(v);
    return l > 0.0 ? v / l : N;
}

dvec3 shade(const ShadeContext& ctx, const Material& m, dvec3 P, dvec3 N) {
    dvec3 V = view_vector(P, N, ctx.eye, ctx.view_dir, ctx.infinite_viewer);
    dvec3 c = base_term(m, ctx.global_ambient);
    const std::vector<PunctualLight>& lights = *ctx.lights;
    for (size_t i = 0; i < lights.size(); ++i) {
        double visibility = 1.0;
        if (ctx.visibility) {
            dvec3 L = light_vector(lights[i], P, N);
            if (glm::dot(N, L) > 0.0) visibility = (*ctx.visibility)(i, P, N, L);
        }
        c += light_contribution(lights[i], m, P, N, V, ctx.options, visibility);
    }
    return c;
}

ShadeContext shade_context(const Scene& scene, const std::vector<PunctualLight>& lights) {
    const RenderSettings& r = scene.render;
    ShadeContext ctx;
    ctx.lights = &lights;
    ctx.global_ambient = scene.global_ambient;
    ctx.eye = scene.camera.eye;
    ctx.view_dir = infinite_view_dir(scene.camera);
    ctx.infinite_viewer = effective_viewer(scene.camera, r.viewer) == Viewer::infinite;
    ctx.options.blinn = r.specular == SpecularModel::blinn;
    ctx.options.specular = r.shading == Shading::gouraud ? r.gouraud_specular : true;
    return ctx;
}

Material tinted(const Material& m, dvec3 tint) {
    Material t = m;
    t.ka *= tint;
    t.kd *= tint;
    return t;
}

} // namespace glint
