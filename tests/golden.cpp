#include "golden.h"

#include "io/image_io.h"
#include "report/heatmap.h"
#include "vk/context.h"

#include <glint/compare.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace glint::test {

namespace {

namespace fs = std::filesystem;

bool env_on(const char* name) {
    const char* v = std::getenv(name);
    return v && *v && std::string(v) != "0" && std::string(v) != "false";
}

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown";
}

std::string json_escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '"' || c == '\\') o += '\\';
        o += c;
    }
    return o;
}

std::string driver_info() {
    auto ctx = vk::create_context({});
    return ctx ? (*ctx)->info.driver_info : "unknown";
}

Status promote(const Image8& actual, const fs::path& golden, const fs::path& sidecar) {
    if (Status s = write_png(golden, actual, 9); !s) return s;
    const char* width = std::getenv("LP_NATIVE_VECTOR_WIDTH");
    std::string text = "{\n  \"mesa\": \"" + json_escape(driver_info()) + "\",\n  \"cpu\": \"" +
                       json_escape(cpu_model()) + "\",\n  \"lp_native_vector_width\": \"" +
                       (width ? width : "default") + "\"\n}\n";
    return write_file_atomic(sidecar, text.data(), text.size());
}

} // namespace

::testing::AssertionResult image_matches(const Image8& actual, const std::string& name, const DiffPolicy& policy) {
    fs::path golden = fs::path(GLINT_SOURCE_DIR) / "tests" / "golden" / (name + ".png");
    fs::path sidecar = fs::path(GLINT_SOURCE_DIR) / "tests" / "golden" / (name + ".json");
    fs::path out_dir = fs::path(GLINT_BINARY_DIR) / "test-output" / "golden";
    fs::path actual_path = out_dir / (name + ".actual.png");
    // A name may hold a subfolder ("gltf_lights/golden.x.y"): goldens outside the lecture suite's folder.
    fs::create_directories(actual_path.parent_path());
    (void)write_png(actual_path, actual);

    bool update = env_on("GLINT_UPDATE_GOLDENS") && !env_on("CI");
    if (!fs::exists(golden)) {
        if (!update)
            return ::testing::AssertionFailure() << "no golden " << golden << "; look at " << actual_path
                                                 << " and, if it is right, run the test with GLINT_UPDATE_GOLDENS=1";
        Status s = promote(actual, golden, sidecar);
        if (!s) return ::testing::AssertionFailure() << s.error().message;
        return ::testing::AssertionSuccess() << "wrote new golden " << golden;
    }
    // The comparison is compare.h's, as glint diff, glint check and render --reference make it.
    CompareOptions options;
    options.policy = policy;
    options.ssim = false;
    options.keep_images = true;
    const Comparison c = compare_with_golden(name, golden, actual, options);
    if (update && c.code != DiffCode::pass) {
        Status s = promote(actual, golden, sidecar);
        if (!s) return ::testing::AssertionFailure() << s.error().message;
        return ::testing::AssertionSuccess() << "updated golden " << golden;
    }
    if (c.code == DiffCode::pass || c.code == DiffCode::warn) return ::testing::AssertionSuccess();
    if (!c.metrics) return ::testing::AssertionFailure() << name << ": " << diff_code_name(c.code) << ": " << c.reason;
    fs::path diff_path = out_dir / (name + ".diff.png");
    (void)write_png(
        diff_path, with_scale_bar(error_heatmap(c.error, c.actual->width, c.actual->height, c.scale_max), c.scale_max));
    std::ostringstream msg;
    msg << name << ": " << c.reason << " (max " << c.metrics->overall.max_abs * 255 << "/255 at "
        << c.metrics->overall.x << "," << c.metrics->overall.y << "); actual " << actual_path << ", diff " << diff_path
        << ", golden " << golden;
    return ::testing::AssertionFailure() << msg.str();
}

} // namespace glint::test
