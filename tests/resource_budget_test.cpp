// The frame's footprint is estimated before anything is allocated, and a legal scene that asks
// for more than the limits is refused up front with a message that says what is too big.
#include "render/resource_budget.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

// ASan reserves its shadow memory up front, so `ulimit -v` cannot stand for a small device
// there; the ASan build caps allocations instead. GCC says __SANITIZE_ADDRESS__, clang
// __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define GLINT_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GLINT_TEST_ASAN 1
#endif
#endif
#ifndef GLINT_TEST_ASAN
#define GLINT_TEST_ASAN 0
#endif

namespace glint {
namespace {

constexpr uint64_t GiB = uint64_t(1) << 30;

Scene frame(int size, int msaa, Shading shading = Shading::phong) {
    Scene s;
    s.source = "big.json";
    s.render.width = size;
    s.render.height = size;
    s.render.msaa = msaa;
    s.render.shading = shading;
    return s;
}

TEST(ResourceBudget, AttachmentsAreCountedPerSample) {
    FrameData data;
    // 16384^2 = 2^28 pixels: RGBA8 colour 1 GiB, 4x colour 4 GiB, 4x D32 depth 4 GiB, readback 1 GiB.
    FrameFootprint f = estimate_frame(frame(16384, 4), data, /*float_target=*/false);
    EXPECT_EQ(f.color, 1 * GiB);
    EXPECT_EQ(f.msaa_color, 4 * GiB);
    EXPECT_EQ(f.depth, 4 * GiB);
    EXPECT_EQ(f.readback, 1 * GiB);
    EXPECT_EQ(f.device_bytes(), 10 * GiB);
    // Single-sample: no multisampled colour, depth 1 GiB: 3 GiB, under the 6 GiB limit.
    FrameFootprint one = estimate_frame(frame(16384, 1), data, false);
    EXPECT_EQ(one.msaa_color, 0u);
    EXPECT_EQ(one.device_bytes(), 3 * GiB);
    EXPECT_TRUE(check_frame_budget(frame(16384, 1), one, {}).ok());
    // A float target holds 16 bytes a pixel: colour and readback 4 GiB each.
    FrameFootprint fl = estimate_frame(frame(16384, 1), data, true);
    EXPECT_EQ(fl.device_bytes(), 9 * GiB);
}

TEST(ResourceBudget, MeshesCountTheirVertexAndIndexBuffers) {
    FrameData data;
    data.vertices.resize(1000);
    data.gouraud_indices.resize(1000);
    data.phong_indices.resize(2000);
    FrameFootprint f = estimate_frame(frame(16, 1), data, false);
    EXPECT_EQ(f.meshes, 1000 * sizeof(gpu::Vertex) + 3000 * 4);
}

TEST(ResourceBudget, TooLargeFrameIsAnInputErrorThatSaysWhat) {
    FrameData data;
    Status s = check_frame_budget(frame(16384, 4), estimate_frame(frame(16384, 4), data, false), {});
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::input);
    const std::string& m = s.error().message;
    EXPECT_EQ(m.rfind("big.json: the frame is too large: rendering 16384x16384 with msaa 4 needs 10.0 GiB", 0), 0u)
        << m;
    EXPECT_NE(m.find("multisampled colour 4.0 GiB"), std::string::npos) << m;
    EXPECT_NE(m.find("at most 6.0 GiB"), std::string::npos) << m;
}

// lavapipe (Mesa 22.3) reports a 2 GiB heap and maxMemoryAllocationSize: no one target may be
// larger, whatever the total.
TEST(ResourceBudget, TargetLargerThanOneAllocationIsRefused) {
    FrameData data;
    const DeviceMemoryLimits lavapipe{2 * GiB, 2 * GiB};
    EXPECT_EQ(lavapipe.single_allocation(), 2 * GiB);
    EXPECT_EQ((DeviceMemoryLimits{1 * GiB, 0}).single_allocation(), 1 * GiB);
    EXPECT_EQ((DeviceMemoryLimits{4 * GiB, 1 * GiB}).single_allocation(), 1 * GiB);
    // 16384^2 single-sample: three 1 GiB parts, each allocatable.
    EXPECT_TRUE(check_frame_budget(frame(16384, 1), estimate_frame(frame(16384, 1), data, false), lavapipe).ok());
    Status msaa = check_frame_budget(frame(16384, 4), estimate_frame(frame(16384, 4), data, false), lavapipe);
    ASSERT_FALSE(msaa.ok());
    EXPECT_EQ(
        msaa.error().message,
        "big.json: the frame is too large: rendering 16384x16384 with msaa 4 needs a 4.0 GiB multisampled colour "
        "target, more than the 2.0 GiB the device can allocate at once; reduce the image size, msaa or tessellation");
    Status fl = check_frame_budget(frame(16384, 1), estimate_frame(frame(16384, 1), data, true), lavapipe);
    ASSERT_FALSE(fl.ok());
    EXPECT_NE(fl.error().message.find("needs a 4.0 GiB colour target"), std::string::npos) << fl.error().message;
}

TEST(ResourceBudget, ShadingWorkIsBounded) {
    FrameData data;
    data.forms.counts.point = 60000;
    Scene s = frame(8192, 1);
    FrameFootprint f = estimate_frame(s, data, false);
    EXPECT_EQ(f.light_evaluations, uint64_t(8192) * 8192 * 60000);
    Status st = check_frame_budget(s, f, {});
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().message.find("the frame is too much work"), std::string::npos);
    // Gouraud lights the vertices only: the same lights on a small mesh are fine.
    data.vertices.resize(10000);
    Scene g = frame(8192, 1, Shading::gouraud);
    EXPECT_TRUE(check_frame_budget(g, estimate_frame(g, data, false), {}).ok());
}

// The finding: 16384^2, msaa 4 and a 2048 x 2048 sphere aborted with VK_ERROR_OUT_OF_DEVICE_MEMORY
// after 16 s. That frame is now drawn in tiles (tests/tiled_render_test.cpp); what no tiling can
// make fit, a 16384^2 float image (4 GiB of host memory), is refused before anything is allocated.
TEST(ResourceBudget, RendererRefusesTheHugeFloatImageUpFront) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = frame(16384, 4);
    Object o;
    o.shape = SphereShape{1.0, 512, 512};
    s.objects.push_back(o);
    Material m;
    s.materials.push_back(m);
    auto image = r->render_float(s);
    ASSERT_FALSE(image.ok());
    EXPECT_EQ(image.error().kind, ErrorKind::input);
    EXPECT_NE(image.error().message.find("the image is too large"), std::string::npos) << image.error().message;
    // The renderer is still usable.
    auto small = r->render(frame(16, 1));
    EXPECT_TRUE(small.ok());
}

// A Vulkan allocation that fails anyway (here: a 1 GiB target under a memory limit) is an error
// value, exit 1 with a message, never an abort. The limit: `ulimit -v` in a plain build; ASan
// reserves terabytes of address space, so its build caps one allocation instead
// (max_allocation_size_mb, with allocator_may_return_null so the driver sees NULL).
TEST(ResourceBudget, VulkanOutOfMemoryIsExitOneWithAMessage) {
    const std::filesystem::path dir = test::fresh_test_dir("budget-");
    std::ofstream(dir / "big.json")
        << R"({"image": {"width": 16384, "height": 16384}, "objects": [{"shape": {"type": "sphere"}}],
                                          "lights": [{"type": "point", "position": [2, 2, 2]}]})";
    const std::string render =
        std::string(GLINT_CLI_PATH) + " render " + (dir / "big.json").string() + " -o " + (dir / "out.png").string();
#if GLINT_TEST_ASAN
    const std::string command =
        "env ASAN_OPTIONS=detect_leaks=0:max_allocation_size_mb=512:allocator_may_return_null=1 " + render;
#else
    const std::string command = "bash -c 'ulimit -v 2000000; exec " + render + "'";
#endif
    test::CliRun r = test::run_command(command + " 2>&1");
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("out of memory: vkAllocateMemory"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("VK_ERROR_OUT_OF_"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
}

} // namespace
} // namespace glint
