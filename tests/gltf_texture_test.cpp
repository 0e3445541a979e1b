// glTF textures, doubleSided and alphaMode MASK (issue 12, part 3): the CPU sampling rules
// (model/texturing.h), mip levels, the GPU against hand-computed texel positions, the CPU twin
// against the GPU, the loader's reading of BoxTextured / TextureTransformTest, and their goldens.
// The expectations come from the glTF and Vulkan specifications (wrap formulas, sRGB curve,
// KHR_texture_transform's matrix), worked out here by hand, not from the code under test.
#include "io/model.h"
#include "io/model_scene.h"
#include "model/texturing.h"
#include "render/resource_budget.h"
#include "render/texture_mips.h"
#include "scene/world.h"
#include "truth/ground_truth.h"
#include "truth/pipeline_reference.h"

#include "test_util.h"

#include <glint/image_io.h>
#include <glint/scene_file.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <set>

namespace glint {
namespace {

namespace fs = std::filesystem;
constexpr double pi = 3.14159265358979323846;
constexpr int kSize = 32;

// RGBA8 texture from rows of 0xRRGGBBAA values, top row first.
TextureImage image_of(int w, int h, std::initializer_list<uint32_t> texels, bool srgb = false) {
    TextureImage im;
    im.width = w;
    im.height = h;
    im.srgb = srgb;
    for (uint32_t t : texels)
        for (int shift : {24, 16, 8, 0}) im.rgba.push_back(uint8_t(t >> shift));
    return im;
}

constexpr uint32_t red = 0xFF0000FF, green = 0x00FF00FF, blue = 0x0000FFFF, white = 0xFFFFFFFF, black = 0x000000FF;

// A 2x2 checker: red green / blue white.
TextureImage checker() { return image_of(2, 2, {red, green, blue, white}); }

// A quad that fills a kSize x kSize image exactly (camera at z = 1, fov 90, quad [-1,1]^2 at z = 0),
// with uv (0,0) at the image's top-left corner, so pixel (x, y) sees uv ((x+.5)/kSize, (y+.5)/kSize).
// `facing_camera` false winds it the other way round (its back faces the camera). The material
// emits its emissive texel only (no lights, no ambient): the image is the texture as sampled.
Scene quad_scene(TextureImage image, Sampler sampler = {}, bool facing_camera = true) {
    Scene s;
    s.render.width = s.render.height = kSize;
    s.render.background = dvec3(0, 0, 0);
    s.camera.eye = {0, 0, 1};
    s.camera.fov_y_deg = 90;
    s.global_ambient = dvec3(0.0);
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    mesh->normals.assign(4, dvec3(0, 0, facing_camera ? 1 : -1));
    mesh->uv0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    if (facing_camera)
        mesh->add_face({0, 1, 2, 3});
    else
        mesh->add_face({0, 3, 2, 1});
    Object o;
    o.shape = MeshShape{mesh, "quad"};
    s.objects.push_back(o);
    Material m;
    m.ka = m.kd = m.ks = dvec3(0.0);
    m.ke = dvec3(1.0);
    m.emissive_texture = TextureRef{};
    s.materials.push_back(m);
    s.images.push_back(std::move(image));
    s.textures.push_back({0, sampler});
    return s;
}

Sampler nearest(TextureWrap wrap = TextureWrap::repeat) {
    Sampler s;
    s.mag = s.min = TextureFilter::nearest;
    s.mipmaps = false;
    s.wrap_s = s.wrap_t = wrap;
    return s;
}

Image8 render8(Renderer& r, const Scene& s) {
    auto img = r.render(s);
    if (!img) {
        ADD_FAILURE() << img.error().message;
        return Image8(s.render.width, s.render.height);
    }
    return std::move(img).value();
}

uint32_t pixel(const Image8& im, int x, int y) {
    const uint8_t* p = im.at(x, y);
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}

// Expects every pixel to be the checker texel (column, row) that `texel_of(u, v)` names.
template <class F>
void expect_checker(const Image8& im, F texel_of, const char* what) {
    const uint32_t tex[2][2] = {{red, green}, {blue, white}}; // [row][column]
    int wrong = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const double u = (x + 0.5) / kSize, v = (y + 0.5) / kSize;
            auto [col, row] = texel_of(u, v);
            if (pixel(im, x, y) != tex[row][col] && wrong++ < 5)
                ADD_FAILURE() << what << ": pixel " << x << "," << y << " is " << std::hex << pixel(im, x, y)
                              << ", expected " << tex[row][col];
        }
    EXPECT_EQ(wrong, 0) << what;
}

int mod2(double t) { return ((int(std::floor(t)) % 2) + 2) % 2; }

// ---- CPU rules -------------------------------------------------------------------------------

TEST(TextureSampling, WrapModesFollowVulkansFormulas) {
    Scene s = quad_scene(image_of(2, 1, {black, white}), nearest());
    // u = 1.25: texel coordinate 2.5 -> i = 2. Repeat: 2 mod 2 = 0 (black). Clamp: 1 (white).
    // Mirrored repeat: (size-1) - mirror((i mod 2size) - size) = 1 - mirror(0) = 1 (white);
    // at u = 1.75 (i = 3): 1 - mirror(1) = 0 (black). At u = -0.25 (i = -1): repeat 1, clamp 0,
    // mirrored: (-1 mod 4) = 3 -> 1 - mirror(1) = 0.
    auto at = [&](TextureWrap w, double u) {
        s.textures[0].sampler.wrap_s = w;
        return sample_texture(s, 0, {u, 0.5}).r;
    };
    EXPECT_EQ(at(TextureWrap::repeat, 1.25), 0.0);
    EXPECT_EQ(at(TextureWrap::clamp_to_edge, 1.25), 1.0);
    EXPECT_EQ(at(TextureWrap::mirrored_repeat, 1.25), 1.0);
    EXPECT_EQ(at(TextureWrap::mirrored_repeat, 1.75), 0.0);
    EXPECT_EQ(at(TextureWrap::repeat, -0.25), 1.0);
    EXPECT_EQ(at(TextureWrap::clamp_to_edge, -0.25), 0.0);
    EXPECT_EQ(at(TextureWrap::mirrored_repeat, -0.25), 0.0);
}

TEST(TextureSampling, BilinearIsExactAtTexelCentresAndLinearBetween) {
    Sampler linear = nearest(TextureWrap::clamp_to_edge);
    linear.mag = TextureFilter::linear;
    Scene s = quad_scene(image_of(2, 1, {black, white}), linear);
    EXPECT_DOUBLE_EQ(sample_texture(s, 0, {0.25, 0.5}).r, 0.0); // texel 0's centre
    EXPECT_DOUBLE_EQ(sample_texture(s, 0, {0.75, 0.5}).r, 1.0); // texel 1's centre
    EXPECT_DOUBLE_EQ(sample_texture(s, 0, {0.5, 0.5}).r, 0.5);
    EXPECT_DOUBLE_EQ(sample_texture(s, 0, {0.375, 0.5}).r, 0.25);
    EXPECT_DOUBLE_EQ(sample_texture(s, 0, {0.1, 0.5}).r, 0.0); // clamped before texel 0's centre
}

TEST(TextureSampling, SrgbImagesAreDecodedWithTheSrgbCurve) {
    Scene s = quad_scene(image_of(1, 1, {0xBC8040FF}, true), nearest()); // 188, 128, 64
    const glm::dvec4 t = sample_texture(s, 0, {0.5, 0.5});
    // IEC 61966-2-1: ((c + 0.055) / 1.055)^2.4 above 0.04045.
    EXPECT_NEAR(t.r, std::pow((188 / 255.0 + 0.055) / 1.055, 2.4), 1e-12);
    EXPECT_NEAR(t.g, 0.2158605, 1e-6);
    EXPECT_NEAR(t.b, 0.0512695, 1e-6);
    EXPECT_DOUBLE_EQ(t.a, 1.0); // alpha is linear
    s.images[0].srgb = false;
    EXPECT_DOUBLE_EQ(sample_texture(s, 0, {0.5, 0.5}).r, 188 / 255.0);
}

TEST(TextureSampling, TextureTransformIsTranslationTimesRotationTimesScale) {
    TextureRef ref;
    ref.offset = {0.5, 0.25};
    ref.rotation = pi / 2;
    ref.scale = {2, 3};
    // KHR_texture_transform: T * R * S with R = [cos sin; -sin cos]. (1, 1) -> S (2, 3) ->
    // R (cos*2 + sin*3, -sin*2 + cos*3) = (3, -2) -> T (3.5, -1.75).
    const dvec2 uv = apply(uv_transform(ref), {1, 1});
    EXPECT_NEAR(uv.x, 3.5, 1e-12);
    EXPECT_NEAR(uv.y, -1.75, 1e-12);
}

TEST(TextureMips, LevelsHalveDownToOnePixelAndAverageSrgbInLinearLight) {
    TextureImage im = image_of(4, 2, {white, black, white, white, black, white, white, white}, true);
    std::vector<MipLevel> levels = build_mips(im);
    ASSERT_EQ(levels.size(), 3u); // 4x2, 2x1, 1x1
    EXPECT_EQ(levels[1].width, 2);
    EXPECT_EQ(levels[1].height, 1);
    EXPECT_EQ(levels[2].width, 1);
    // Left 2x2 block: two white, two black: linear mean 0.5 -> sRGB 0.7354 -> 187.5 -> 188 (a
    // byte average would give 128). Right block: all white.
    EXPECT_EQ(levels[1].rgba[0], 188);
    EXPECT_EQ(levels[1].rgba[3], 255); // alpha averaged linearly: all opaque
    EXPECT_EQ(levels[1].rgba[4], 255);
    im.srgb = false;
    EXPECT_EQ(build_mips(im)[1].rgba[0], 128); // (255 + 255 + 0 + 0) / 4 = 127.5 -> 128
}

TEST(TextureBudget, FrameEstimateCountsTexturesWithTheirMipLevels) {
    TextureImage big;
    big.width = big.height = 1024;
    big.rgba.assign(size_t(1024) * 1024 * 4, 255);
    Scene s = quad_scene(big, nearest());
    WorldMesh w = build_world(s);
    Result<FrameData> d = build_frame_data(s, w);
    ASSERT_TRUE(d.ok());
    const FrameFootprint f = estimate_frame(s, *d, false);
    // Level 0 is 4 MiB; the chain 1024 + 512 + ... + 1 squared is under 4/3 of it.
    EXPECT_GE(f.textures, uint64_t(4) << 20);
    EXPECT_LE(f.textures, (uint64_t(4) << 20) * 4 / 3 + 1024);
    EXPECT_EQ(f.largest_texture, f.textures);
    EXPECT_GE(f.device_bytes(), f.color + f.depth + f.textures);
}

// ---- GPU: where the texels land --------------------------------------------------------------

TEST(GltfTextureGpu, NearestCheckerLandsOnItsTexels) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Image8 im = render8(*r, quad_scene(checker(), nearest()));
    expect_checker(
        im,
        [](double u, double v) {
            return std::pair{u < 0.5 ? 0 : 1, v < 0.5 ? 0 : 1};
        },
        "identity");
}

TEST(GltfTextureGpu, TextureTransformMovesTheCheckerWhereTheMathsSays) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    {
        Scene s = quad_scene(checker(), nearest());
        s.materials[0].emissive_texture->offset = {0.25, 0};
        // u' = u + 0.25: column floor(2u') mod 2, repeated.
        expect_checker(
            render8(*r, s),
            [](double u, double v) {
                return std::pair{mod2(2 * (u + 0.25)), mod2(2 * v)};
            },
            "offset");
    }
    {
        Scene s = quad_scene(checker(), nearest());
        s.materials[0].emissive_texture->rotation = pi / 2;
        // R = [0 1; -1 0]: (u, v) -> (v, -u).
        expect_checker(
            render8(*r, s),
            [](double u, double v) {
                return std::pair{mod2(2 * v), mod2(-2 * u)};
            },
            "rotation");
    }
    {
        Scene s = quad_scene(checker(), nearest(TextureWrap::clamp_to_edge));
        s.materials[0].emissive_texture->scale = {2, 1};
        // u' = 2u, clamped to the last column past 1.
        expect_checker(
            render8(*r, s),
            [](double u, double v) {
                return std::pair{u < 0.25 ? 0 : 1, v < 0.5 ? 0 : 1};
            },
            "scale, clamp to edge");
    }
    {
        Scene s = quad_scene(checker(), nearest(TextureWrap::mirrored_repeat));
        s.materials[0].emissive_texture->scale = {2, 1};
        // u' = 2u; in [1, 2) the image is mirrored: columns 0 1 | 1 0.
        expect_checker(
            render8(*r, s),
            [](double u, double v) {
                return std::pair{u < 0.25 || u >= 0.75 ? 0 : 1, v < 0.5 ? 0 : 1};
            },
            "scale, mirrored repeat");
    }
}

TEST(GltfTextureGpu, TexcoordOneIsReadWhenTheMaterialAsksForIt) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = quad_scene(checker(), nearest());
    auto mesh = std::make_shared<Mesh>(*std::get<MeshShape>(s.objects[0].shape).mesh);
    mesh->uv1 = mesh->uv0;
    mesh->uv0.assign(4, dvec2(0.1, 0.1)); // TEXCOORD_0 would give red everywhere
    s.objects[0].shape = MeshShape{mesh, "quad"};
    s.materials[0].emissive_texture->texcoord = 1;
    expect_checker(
        render8(*r, s),
        [](double u, double v) {
            return std::pair{u < 0.5 ? 0 : 1, v < 0.5 ? 0 : 1};
        },
        "TEXCOORD_1");
    s.materials[0].emissive_texture->texcoord = 0;
    expect_checker(
        render8(*r, s),
        [](double, double) {
            return std::pair{0, 0};
        },
        "TEXCOORD_0");
}

TEST(GltfTextureGpu, SrgbTexturesAreDecodedBeforeTheyAreUsed) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = quad_scene(image_of(1, 1, {0xBC8040FF}, true), nearest());
    Image8 im = render8(*r, s);
    // Linear output of the sRGB texel (188, 128, 64): 0.5029, 0.2159, 0.0513 -> 128, 55, 13.
    EXPECT_EQ(im.at(5, 5)[0], 128);
    EXPECT_EQ(im.at(5, 5)[1], 55);
    EXPECT_EQ(im.at(5, 5)[2], 13);
    s.images[0].srgb = false;
    EXPECT_EQ(render8(*r, s).at(5, 5)[0], 188);
}

TEST(GltfTextureGpu, LinearMagnificationInterpolatesBetweenTexelCentres) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Sampler linear = nearest(TextureWrap::clamp_to_edge);
    linear.mag = TextureFilter::linear;
    Image8 im = render8(*r, quad_scene(image_of(2, 1, {black, white}), linear));
    for (int x = 0; x < kSize; ++x) {
        // Texel space: s = 2u - 0.5 between the two centres, clamped outside them.
        const double expected = std::clamp(2 * (x + 0.5) / kSize - 0.5, 0.0, 1.0) * 255;
        EXPECT_NEAR(im.at(x, 7)[0], expected, 2.0) << "x = " << x; // llvmpipe filters with 8-bit weights
    }
}

Scene mask_scene(AlphaMode mode) {
    Scene s = quad_scene(image_of(2, 1, {0xFFFFFF00, white}), nearest()); // left texel alpha 0
    s.render.background = dvec3(0, 0, 1);
    Material& m = s.materials[0];
    m.ka = dvec3(0.0);
    m.kd = dvec3(0.5);
    m.base_color_texture = m.emissive_texture;
    m.alpha_mode = mode;
    s.lights.push_back(Light{}); // point light at the origin's default, white
    s.lights.back().position = {0, 0, 2};
    return s;
}

TEST(GltfTextureGpu, MaskedTexelsAreHolesInEveryShadingMode) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    for (Shading mode : {Shading::flat, Shading::gouraud, Shading::phong}) {
        Scene s = mask_scene(AlphaMode::mask);
        set_scene_shading(s, mode);
        Image8 masked = render8(*r, s);
        s.materials[0].alpha_mode = AlphaMode::opaque;
        Image8 opaque = render8(*r, s);
        for (int y = 0; y < kSize; y += 5)
            for (int x : {3, 12, 20, 28}) {
                const bool hole = x < kSize / 2;
                EXPECT_EQ(pixel(masked, x, y), hole ? blue : pixel(opaque, x, y))
                    << int(mode) << " at " << x << "," << y;
                EXPECT_NE(pixel(opaque, x, y), blue) << int(mode);
            }
    }
}

TEST(GltfTextureGpu, DoubleSidedDecidesCullingAndTwoSidedLightingPerMaterial) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    for (Shading mode : {Shading::flat, Shading::gouraud, Shading::phong}) {
        // The quad's back faces the camera; a light on the camera's side lights only a flipped normal.
        Scene s = quad_scene(image_of(1, 1, {white}), nearest(), false);
        set_scene_shading(s, mode);
        s.render.background = dvec3(0, 0, 1);
        Material& m = s.materials[0];
        m.emissive_texture.reset();
        m.ke = dvec3(0.0);
        m.kd = dvec3(0.8);
        s.lights.push_back(Light{});
        s.lights.back().position = {0, 0, 3};
        s.images.clear();
        s.textures.clear();
        m.double_sided = false;
        EXPECT_EQ(pixel(render8(*r, s), 16, 16), blue) << "single-sided: the back face is culled, mode " << int(mode);
        m.double_sided = true;
        const Image8 two = render8(*r, s);
        EXPECT_GT(two.at(16, 16)[0], 150) << "two-sided: lit through the flipped normal, mode " << int(mode);
        m.double_sided.reset();
        const Image8 scene_rule = render8(*r, s);
        EXPECT_EQ(pixel(scene_rule, 16, 16), black) << "the scene's rule: drawn, unlit from behind, mode " << int(mode);
        s.render.two_sided = true; // the global flag makes every material two-sided
        m.double_sided = false;
        EXPECT_EQ(render8(*r, s).rgba, two.rgba) << int(mode);
    }
}

TEST(GltfTextureGpu, MaterialsWithDifferentSidesInOneSceneEachKeepTheirOwn) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    for (Shading mode : {Shading::flat, Shading::gouraud, Shading::phong}) {
        // Two back-facing half quads: the left one single-sided (culled), the right two-sided (lit
        // through its flipped normal). A mix cannot be one pipeline state: the per-fragment rule.
        Scene s = quad_scene(image_of(1, 1, {white}), nearest(), false);
        set_scene_shading(s, mode);
        s.render.background = dvec3(0, 0, 1);
        s.images.clear();
        s.textures.clear();
        Material m = s.materials[0];
        m.emissive_texture.reset();
        m.ke = dvec3(0.0);
        m.kd = dvec3(0.8);
        m.double_sided = false;
        s.materials = {m, m};
        s.materials[1].double_sided = true;
        auto half = [](double x0, double x1) {
            auto mesh = std::make_shared<Mesh>();
            mesh->positions = {{x0, -1, 0}, {x1, -1, 0}, {x1, 1, 0}, {x0, 1, 0}};
            mesh->normals.assign(4, dvec3(0, 0, -1));
            mesh->add_face({0, 3, 2, 1});
            return MeshShape{mesh, "half"};
        };
        s.objects.resize(2);
        s.objects[0].shape = half(-1, 0);
        s.objects[1].shape = half(0, 1);
        s.objects[1].material = 1;
        s.lights.push_back(Light{});
        s.lights.back().position = {0, 0, 3};
        const Image8 im = render8(*r, s);
        EXPECT_EQ(pixel(im, 8, 16), blue) << "single-sided half, mode " << int(mode);
        EXPECT_GT(im.at(24, 16)[0], 150) << "two-sided half, mode " << int(mode);
        EXPECT_EQ(r->stats().pipelines_used, 1u);
    }
}

// ---- GPU against its CPU twin ----------------------------------------------------------------

TEST(GltfTextureGpu, TexturedFrameMatchesItsCpuTwinInEveryMode) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    test::Rng rng(12);
    TextureImage im;
    im.width = im.height = 4;
    for (int i = 0; i < 16; ++i) {
        for (int c = 0; c < 3; ++c) im.rgba.push_back(uint8_t(rng.uniform(0, 255)));
        im.rgba.push_back(255);
    }
    Sampler linear;
    linear.mipmaps = false;
    Scene s = quad_scene(im, linear);
    s.render.width = s.render.height = 96;
    Material& m = s.materials[0];
    m.base_color_texture = m.emissive_texture;
    m.base_color_texture->rotation = 0.3;
    m.ka = dvec3(0.2);
    m.kd = dvec3(0.7);
    m.ks = dvec3(0.4);
    m.ke = dvec3(0.1);
    m.shininess = 20;
    s.global_ambient = dvec3(0.1);
    s.lights.push_back(Light{});
    s.lights.back().position = {0.3, 0.4, 1.5};
    for (Shading mode : {Shading::flat, Shading::gouraud, Shading::phong}) {
        set_scene_shading(s, mode);
        auto gpu = r->render_float(s);
        ASSERT_TRUE(gpu.ok()) << gpu.error().message;
        WorldMesh w = build_world(s);
        PipelineReference ref = render_pipeline_reference(s, w);
        std::vector<uint8_t> edges = face_edge_mask(ref, w);
        double max_error = 0;
        size_t pixels = 0;
        for (int y = 0; y < gpu->height; ++y)
            for (int x = 0; x < gpu->width; ++x) {
                if (edges[size_t(y) * gpu->width + x]) continue;
                ++pixels;
                for (int k = 0; k < 3; ++k)
                    max_error = std::max(max_error, std::abs(double(gpu->at(x, y)[k]) - double(ref.image.at(x, y)[k])));
            }
        EXPECT_GT(pixels, 8000u);
        // The twin filters in double; llvmpipe with 8-bit bilinear weights and 8-bit sRGB decode.
        EXPECT_LT(max_error, 3.0 / 255) << "mode " << int(mode);
    }
}

TEST(GltfTextureTruth, GroundTruthSeesHolesAndTexelsWhereTheRendererDoes) {
    // CPU only: the truth of the MASK quad is background where alpha is 0, and the lit texel
    // elsewhere; a single-sided quad seen from behind is background everywhere.
    Scene s = mask_scene(AlphaMode::mask);
    s.render.width = s.render.height = 16;
    TruthOptions o;
    o.threads = 1;
    GroundTruth t = render_ground_truth(s, o);
    for (int y = 0; y < 16; y += 3) {
        EXPECT_EQ(t.object[size_t(y) * 16 + 4], UINT32_MAX) << y;
        EXPECT_FLOAT_EQ(t.image.at(4, y)[2], 1.0f) << y; // the blue background
        EXPECT_EQ(t.object[size_t(y) * 16 + 12], 0u) << y;
        EXPECT_GT(t.image.at(12, y)[0], 0.1f) << y; // white texel x kd 0.5, lit
    }
    Scene back = quad_scene(image_of(1, 1, {white}), nearest(), false);
    back.render.width = back.render.height = 8;
    back.materials[0].double_sided = false;
    GroundTruth b = render_ground_truth(back, o);
    EXPECT_EQ(std::count(b.object.begin(), b.object.end(), UINT32_MAX), 64);
    back.materials[0].double_sided = true;
    b = render_ground_truth(back, o);
    EXPECT_EQ(std::count(b.object.begin(), b.object.end(), 0u), 64);
}

// ---- a scene without textures pays nothing ---------------------------------------------------

TEST(GltfTextureGpu, UntexturedSceneRendersTheSameBytesAsItsGolden) {
    // golden.specular_highlight.phong was made before textures existed (tests/golden).
    Result<Scene> loaded = load_scene_file(test::source_path("scenes/lecture/specular_highlight.json"));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    Scene s = *loaded;
    const double aspect = double(s.render.width) / s.render.height;
    s.render.width = 128;
    s.render.height = std::max(1, int(std::lround(128 / aspect)));
    set_scene_shading(s, Shading::phong);
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Image8 im = render8(*r, s);
    Result<ImageF> golden = read_image(test::source_path("tests/golden/golden.specular_highlight.phong.png"));
    ASSERT_TRUE(golden.ok()) << golden.error().message;
    EXPECT_EQ(im.rgba, to_image8(*golden).rgba);
}

// ---- the loader and the samples --------------------------------------------------------------

fs::path sample(const std::string& name) {
    return fs::path(test::source_path("tests/data/gltf")) / name / (name + ".gltf");
}

nlohmann::json json_of(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

TEST(GltfTextureLoading, BoxTexturedReadsItsBaseColourTextureAndSampler) {
    Result<Model> m = load_model(sample("BoxTextured"));
    ASSERT_TRUE(m.ok()) << m.error().message;
    const nlohmann::json doc = json_of(sample("BoxTextured"));
    ASSERT_EQ(m->textures.size(), 1u);
    ASSERT_EQ(m->images.size(), 1u);
    EXPECT_TRUE(m->images[0].srgb);
    EXPECT_EQ(m->images[0].rgba.size(), size_t(m->images[0].width) * m->images[0].height * 4);
    const nlohmann::json& gs = doc["samplers"][0];
    const Sampler& s = m->textures[0].sampler;
    EXPECT_EQ(s.mag, gs["magFilter"] == 9728 ? TextureFilter::nearest : TextureFilter::linear);
    EXPECT_EQ(s.wrap_s, gs["wrapS"] == 33071   ? TextureWrap::clamp_to_edge
                        : gs["wrapS"] == 33648 ? TextureWrap::mirrored_repeat
                                               : TextureWrap::repeat);
    ASSERT_FALSE(m->materials.empty());
    ASSERT_TRUE(m->materials[0].base_color_texture);
    EXPECT_EQ(m->materials[0].base_color_texture->texcoord, 0u);
    EXPECT_EQ(m->materials[0].double_sided, false);
    for (const Object& o : m->objects) {
        const Mesh& mesh = *std::get<MeshShape>(o.shape).mesh;
        EXPECT_EQ(mesh.uv0.size(), mesh.positions.size());
    }
    for (const std::string& w : m->warnings) EXPECT_EQ(w.find("textures are ignored"), std::string::npos) << w;
}

TEST(GltfTextureLoading, TextureTransformTestCarriesEachMaterialsTransform) {
    Result<Model> m = load_model(sample("TextureTransformTest"));
    ASSERT_TRUE(m.ok()) << m.error().message;
    const nlohmann::json doc = json_of(sample("TextureTransformTest"));
    ASSERT_EQ(m->materials.size(), doc["materials"].size());
    int transformed = 0;
    for (size_t i = 0; i < doc["materials"].size(); ++i) {
        const nlohmann::json& info = doc["materials"][i]["pbrMetallicRoughness"]["baseColorTexture"];
        ASSERT_TRUE(m->materials[i].base_color_texture) << i;
        const TextureRef& ref = *m->materials[i].base_color_texture;
        if (!info.contains("extensions")) continue;
        const nlohmann::json& t = info["extensions"]["KHR_texture_transform"];
        ++transformed;
        EXPECT_DOUBLE_EQ(ref.rotation, t.value("rotation", 0.0)) << i;
        const double offset_u = t.contains("offset") ? t["offset"][0].get<double>() : 0.0;
        const double scale_v = t.contains("scale") ? t["scale"][1].get<double>() : 1.0;
        EXPECT_DOUBLE_EQ(ref.offset.x, offset_u) << i;
        EXPECT_DOUBLE_EQ(ref.scale.y, scale_v) << i;
        EXPECT_EQ(ref.texcoord, uint32_t(t.value("texCoord", info.value("texCoord", 0)))) << i;
    }
    EXPECT_GE(transformed, 5);
}

// ---- goldens: tests/gltf_suite.json, one `glint check` run (bless with --update after looking)

TEST(GltfTextureGolden, TexturedSamplesMatchTheirGoldensInOneCheckRun) {
    const fs::path out = fs::path(GLINT_BINARY_DIR) / "gltf-suite";
    fs::remove_all(out);
    test::CliRun r = test::run_cli("check " + test::source_path("tests/gltf_suite.json") + " --out " + out.string());
    EXPECT_EQ(r.code, 0) << r.out << "\nreport: " << (out / "report.html");
    std::ifstream in(out / "report.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    std::set<std::string> got;
    for (const auto& c : j["cases"]) {
        got.insert(c["name"].get<std::string>());
        EXPECT_EQ(c["status"], "pass") << c["name"] << ": " << c["reason"];
    }
    const std::set<std::string> expected = {"BoxTextured.flat", "BoxTextured.gouraud", "BoxTextured.phong",
                                            "TextureTransformTest.phong", "boxTexcoords.phong"};
    EXPECT_EQ(got, expected);
    EXPECT_TRUE(j["orphan_goldens"].empty()) << "goldens no case uses: " << j["orphan_goldens"];
}

} // namespace
} // namespace glint
