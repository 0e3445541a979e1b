// "The same bytes on any machine": every lecture scene, in every shading mode, renders to the same
// bytes whatever lavapipe's thread count (LP_NUM_THREADS 1, 2, 8) and SIMD width
// (LP_NATIVE_VECTOR_WIDTH 128, 256). The README states what else the bytes depend on.
//
// One gallery of all 23 lecture scenes x 3 modes (69 cells) per configuration, so each
// configuration is one CLI process; the contact sheets must be byte-identical.
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace glint {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(DeterminismEnv, LectureScenesAreByteIdenticalForAnyThreadCountAndVectorWidth) {
    const fs::path dir = test::fresh_test_dir("determinism-");
    fs::create_directories(dir / "lecture");
    std::vector<std::string> scenes;
    for (const auto& e : fs::directory_iterator(test::source_path("scenes/lecture"))) {
        if (e.path().extension() != ".json") continue;
        fs::copy_file(e.path(), dir / "lecture" / e.path().filename());
        scenes.push_back(e.path().filename().string());
    }
    std::sort(scenes.begin(), scenes.end());
    ASSERT_GE(scenes.size(), 20u);
    std::string entries;
    for (const std::string& s : scenes)
        for (const char* mode : {"flat", "gouraud", "phong"})
            entries += std::string(entries.empty() ? "" : ", ") + R"({"scene": "lecture/)" + s + R"(", "shading": ")" +
                       mode + R"("})";
    std::ofstream(dir / "all.json") << R"({"columns": 12, "cell": [96, 96], "entries": [)" << entries << "]}";

    struct Config {
        const char* threads;
        const char* width;
    };
    // Every thread count and every width, each compared with the first: four processes, which
    // cover each value of both variables (the full 3 x 2 grid took half as long again in CI).
    const std::vector<Config> configs = {{"1", "256"}, {"2", "128"}, {"8", "256"}, {"8", "128"}};
    std::string reference;
    for (const Config& c : configs) {
        // Mesa's shader cache off: Mesa 22.3.6 can load code cached at the other vector width
        // and crash (seen here: a 256-bit run, then two 128-bit runs on one cache folder; the
        // second segfaults). The bytes must not depend on the cache anyway.
        const std::string env = std::string("MESA_SHADER_CACHE_DISABLE=true LP_NUM_THREADS=") + c.threads +
                                " LP_NATIVE_VECTOR_WIDTH=" + c.width + " ";
        // The variables are honoured: the device reports the width it was given.
        test::CliRun info = test::run_command("env " + env + GLINT_CLI_PATH + " info 2>&1");
        ASSERT_EQ(info.code, 0) << info.out;
        ASSERT_NE(info.out.find(std::string(c.width) + " bits"), std::string::npos) << info.out;
        const fs::path out = dir / (std::string("t") + c.threads + "_w" + c.width + ".png");
        test::CliRun r = test::run_command("env " + env + GLINT_CLI_PATH + " gallery " + (dir / "all.json").string() +
                                           " --out " + out.string() + " --quiet 2>&1");
        ASSERT_EQ(r.code, 0) << env << r.out;
        const std::string bytes = read_bytes(out);
        ASSERT_GT(bytes.size(), 1000u);
        if (reference.empty()) reference = bytes;
        EXPECT_TRUE(bytes == reference) << env << ": differs from LP_NUM_THREADS=1 LP_NATIVE_VECTOR_WIDTH=256";
    }
}

} // namespace
} // namespace glint
