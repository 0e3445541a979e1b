#include "model/texturing.h"

#include <algorithm>
#include <cmath>

namespace glint {

namespace {

// Vulkan's wrap of an integer texel coordinate (spec, "Wrapping Operation").
int wrap(int i, int size, TextureWrap mode) {
    switch (mode) {
    case TextureWrap::repeat: {
        int r = i % size;
        return r < 0 ? r + size : r;
    }
    case TextureWrap::clamp_to_edge:
        return std::clamp(i, 0, size - 1);
    case TextureWrap::mirrored_repeat: {
        int m = i % (2 * size);
        if (m < 0) m += 2 * size;
        int a = m - size;
        int mirror = a >= 0 ? a : -(1 + a);
        return size - 1 - mirror;
    }
    }
    return 0;
}

glm::dvec4 texel(const TextureImage& im, int x, int y) {
    const uint8_t* p = &im.rgba[(size_t(y) * size_t(im.width) + size_t(x)) * 4];
    glm::dvec4 c(p[0] / 255.0, p[1] / 255.0, p[2] / 255.0, p[3] / 255.0);
    if (im.srgb)
        for (int k = 0; k < 3; ++k) c[k] = srgb_to_linear(c[k]);
    return c;
}

} // namespace

UvTransform uv_transform(const TextureRef& ref) {
    const double c = std::cos(ref.rotation), s = std::sin(ref.rotation);
    UvTransform t;
    t.row_u = dvec3(c * ref.scale.x, s * ref.scale.y, ref.offset.x);
    t.row_v = dvec3(-s * ref.scale.x, c * ref.scale.y, ref.offset.y);
    return t;
}

dvec2 apply(const UvTransform& t, dvec2 uv) {
    const dvec3 h(uv, 1.0);
    return {glm::dot(t.row_u, h), glm::dot(t.row_v, h)};
}

double srgb_to_linear(double e) { return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4); }

glm::dvec4 sample_texture(const Scene& scene, uint32_t texture, dvec2 uv) {
    const Texture& t = scene.textures.at(texture);
    const TextureImage& im = scene.images.at(t.image);
    const double u = uv.x * im.width, v = uv.y * im.height;
    if (t.sampler.mag == TextureFilter::nearest) {
        const int x = wrap(int(std::floor(u)), im.width, t.sampler.wrap_s);
        const int y = wrap(int(std::floor(v)), im.height, t.sampler.wrap_t);
        return texel(im, x, y);
    }
    const double fu = std::floor(u - 0.5), fv = std::floor(v - 0.5);
    const double a = u - 0.5 - fu, b = v - 0.5 - fv;
    const int x0 = int(fu), y0 = int(fv);
    const int xs[2] = {wrap(x0, im.width, t.sampler.wrap_s), wrap(x0 + 1, im.width, t.sampler.wrap_s)};
    const int ys[2] = {wrap(y0, im.height, t.sampler.wrap_t), wrap(y0 + 1, im.height, t.sampler.wrap_t)};
    return (1 - a) * (1 - b) * texel(im, xs[0], ys[0]) + a * (1 - b) * texel(im, xs[1], ys[0]) +
           (1 - a) * b * texel(im, xs[0], ys[1]) + a * b * texel(im, xs[1], ys[1]);
}

SurfaceTexels surface_texels(const Scene& scene, const Material& m, dvec2 uv0, dvec2 uv1) {
    SurfaceTexels out;
    out.alpha = m.alpha;
    auto at = [&](const TextureRef& ref) {
        return sample_texture(scene, ref.texture, apply(uv_transform(ref), ref.texcoord == 1 ? uv1 : uv0));
    };
    if (m.base_color_texture) {
        const glm::dvec4 t = at(*m.base_color_texture);
        out.base = dvec3(t);
        out.alpha *= t.a;
    }
    if (m.emissive_texture) out.emissive = dvec3(at(*m.emissive_texture));
    return out;
}

Material textured(const Scene& scene, const Material& m, dvec2 uv0, dvec2 uv1, double* alpha) {
    const SurfaceTexels t = surface_texels(scene, m, uv0, uv1);
    Material out = m;
    out.ka *= t.base;
    out.kd *= t.base;
    out.ke *= t.emissive;
    if (alpha) *alpha = t.alpha;
    return out;
}

BackFace back_face(const RenderSettings& r, const Material& m) {
    if (r.two_sided || m.double_sided == true) return BackFace::flipped;
    if (m.double_sided == false) return BackFace::culled;
    return BackFace::as_front;
}

} // namespace glint
