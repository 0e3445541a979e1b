// An embedder's program: only <glint/...> headers. Renders a scene file to a PNG, reads it back
// and checks that objects cover part of it; then checks that a scene built in code is
// validated like a loaded one, and that glint left this program's glm settings alone.
//   embed_render SCENE.json OUT.png
#include <glint/compare.h>
#include <glint/compare_report.h>
#include <glint/device.h>
#include <glint/heap.h>
#include <glint/image.h>
#include <glint/image_io.h>
#include <glint/renderer.h>
#include <glint/result.h>
#include <glint/scene.h>
#include <glint/scene_file.h>
#include <glint/scene_validation.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <string>

// The boundary, checked by the compiler: glint::glint's usage requirements put no glint-internal
// folder on this program's include path (engine/'s rooms, shaders/, the generated SPIR-V headers)
// and define no GLM_FORCE_* setting that would change this program's own glm.
#if __has_include(<io/scene_file.h>) || __has_include(<vk/context.h>) || __has_include(<render/frame_data.h>) || \
    __has_include(<glint_shared.h>) || __has_include(<glint_spirv/phong_frag.h>)
#error "glint::glint exposes an internal include folder"
#endif
#if defined(GLM_FORCE_DEPTH_ZERO_TO_ONE) || defined(GLM_FORCE_RADIANS) || defined(GLM_FORCE_LEFT_HANDED) ||            \
    defined(GLM_FORCE_INTRINSICS) || defined(GLM_FORCE_PRECISION_HIGHP_DOUBLE) || defined(GLM_FORCE_SWIZZLE)
#error "glint::glint defines a GLM_FORCE_* setting for its embedder"
#endif

namespace {

int fail(const char* what, const glint::Error& e) {
    std::fprintf(stderr, "embed: %s: [%s] %s\n", what, glint::to_string(e.domain), e.message.c_str());
    return 1;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: embed_render SCENE OUT.png\n");
        return 2;
    }
    // glint must not have changed this program's clip-space convention: OpenGL's [-1, 1] depth
    // (no GLM_FORCE_DEPTH_ZERO_TO_ONE reaches an embedder), so the near plane maps to -1.
    const glm::dmat4 p = glm::perspective(1.0, 1.0, 1.0, 10.0);
    const glm::dvec4 near_point = p * glm::dvec4(0, 0, -1, 1);
    if (std::abs(near_point.z / near_point.w + 1.0) > 1e-9) {
        std::fprintf(stderr, "embed: glm::perspective maps near to %g, not -1\n", near_point.z / near_point.w);
        return 1;
    }

    auto devices = glint::list_devices();
    if (!devices) return fail("list_devices", devices.error());
    int usable = 0;
    for (const glint::DeviceInfo& d : *devices) usable += d.rejected.empty();
    if (usable == 0) {
        std::fprintf(stderr, "embed: no usable device among %zu\n", devices->size());
        return 1;
    }

    auto scene = glint::load_scene_file(argv[1]);
    if (!scene) return fail("load_scene_file", scene.error());
    scene->render.width = 96;
    scene->render.height = 64;
    glint::RendererOptions options;
    options.device.validation = true; // as every glint test: a validation message fails this one
    auto renderer = glint::Renderer::create(options);
    if (!renderer) return fail("Renderer::create", renderer.error());
    auto image = renderer.value()->render(*scene);
    if (!image) return fail("render", image.error());
    if (glint::Status s = glint::write_image(argv[2], *image); !s) return fail("write_image", s.error());

    auto back = glint::read_image(argv[2]);
    if (!back) return fail("read_image", back.error());
    if (back->width != 96 || back->height != 64) {
        std::fprintf(stderr, "embed: %s is %dx%d, not 96x64\n", argv[2], back->width, back->height);
        return 1;
    }
    size_t lit = 0;
    for (int y = 0; y < back->height; ++y)
        for (int x = 0; x < back->width; ++x) {
            const float* px = back->at(x, y);
            const glint::dvec3& bg = scene->render.background; // drawn where no object is
            lit += std::abs(px[0] - bg.x) + std::abs(px[1] - bg.y) + std::abs(px[2] - bg.z) > 0.05;
        }
    if (lit < size_t(back->width * back->height) / 20) {
        std::fprintf(stderr, "embed: %s shows (nearly) only the background: %zu object pixels\n", argv[2], lit);
        return 1;
    }

    // A scene built in code: no materials is fine (the default material), material 7 is refused.
    glint::Scene built;
    built.render.width = 32;
    built.render.height = 32;
    glint::Object ball;
    ball.name = "ball";
    ball.shape = glint::SphereShape{};
    built.objects.push_back(ball);
    built.lights.push_back({});
    built.lights.back().position = {2, 2, 4};
    auto ok = renderer.value()->render(built);
    if (!ok) return fail("render of a scene built in code", ok.error());
    if (ok->at(16, 16)[0] == 0) {
        std::fprintf(stderr, "embed: the default material rendered black\n");
        return 1;
    }
    built.objects[0].material = 7;
    auto refused = renderer.value()->render(built);
    if (refused || refused.error().domain != glint::ErrorDomain::scene ||
        refused.error().message.find("objects[0].material") == std::string::npos) {
        std::fprintf(stderr, "embed: material 7 was not refused as a scene error\n");
        return 1;
    }
    if (const uint32_t n = renderer.value()->validation_messages(); n != 0) {
        std::fprintf(stderr, "embed: %u Vulkan validation messages\n", n);
        return 1;
    }
    std::printf("embed: %s: %zu of %d pixels show an object, written to %s\n", argv[1], lit, back->width * back->height,
                argv[2]);
    return 0;
}
