#include "golden.h"

#include "io/image_io.h"
#include "metrics/metrics.h"
#include "report/heatmap.h"
#include "vk/context.h"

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
    std::string text = "{\n  \"mesa\": \"" + json_escape(driver_info()) + "\",\n  \"cpu\": \"" + json_escape(cpu_model()) +
                       "\",\n  \"lp_native_vector_width\": \"" + (width ? width : "default") + "\"\n}\n";
    return write_file_atomic(sidecar, text.data(), text.size());
}

} // namespace

::testing::AssertionResult image_matches(const Image8& actual, const std::string& name, const DiffPolicy& policy) {
    fs::path golden = fs::path(GLINT_SOURCE_DIR) / "tests" / "golden" / (name + ".png");
    fs::path sidecar = fs::path(GLINT_SOURCE_DIR) / "tests" / "golden" / (name + ".json");
    fs::path out_dir = fs::path(GLINT_BINARY_DIR) / "test-output" / "golden";
    fs::create_directories(out_dir);
    fs::path actual_path = out_dir / (name + ".actual.png");
    (void)write_png(actual_path, actual);

    bool update = env_on("GLINT_UPDATE_GOLDENS") && !env_on("CI");
    if (!fs::exists(golden)) {
        if (!update)
            return ::testing::AssertionFailure()
                   << "no golden " << golden << "; look at " << actual_path
                   << " and, if it is right, run the test with GLINT_UPDATE_GOLDENS=1";
        Status s = promote(actual, golden, sidecar);
        if (!s) return ::testing::AssertionFailure() << s.error().message;
        return ::testing::AssertionSuccess() << "wrote new golden " << golden;
    }
    auto expected = read_image(golden);
    if (!expected) return ::testing::AssertionFailure() << expected.error().message;
    ImageF got = to_imagef(actual);
    if (expected->width != got.width || expected->height != got.height)
        return ::testing::AssertionFailure() << name << ": size " << got.width << "x" << got.height << " but the golden is "
                                             << expected->width << "x" << expected->height;
    MetricOptions mo;
    mo.count_thresholds = policy.count_thresholds();
    mo.ssim = false;
    Metrics m = compute_metrics(*expected, got, mo);
    DiffVerdict v = evaluate(policy, m);
    if (update && v.code != DiffCode::pass) {
        Status s = promote(actual, golden, sidecar);
        if (!s) return ::testing::AssertionFailure() << s.error().message;
        return ::testing::AssertionSuccess() << "updated golden " << golden;
    }
    if (v.code == DiffCode::pass || v.code == DiffCode::warn) return ::testing::AssertionSuccess();
    fs::path diff_path = out_dir / (name + ".diff.png");
    std::vector<float> err = pixel_error(*expected, got, 3);
    float scale = auto_scale(err);
    (void)write_png(diff_path, with_scale_bar(error_heatmap(err, got.width, got.height, scale), scale));
    std::ostringstream msg;
    msg << name << ": " << v.reason << " (max " << m.overall.max_abs * 255 << "/255 at " << m.overall.x << ","
        << m.overall.y << "); actual " << actual_path << ", diff " << diff_path << ", golden " << golden;
    return ::testing::AssertionFailure() << msg.str();
}

} // namespace glint::test
