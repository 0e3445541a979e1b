// Every fuzz seed and every regression file (an input that once crashed, leaked, hung or
// over-allocated under a fuzzer) replayed through the same target functions the fuzzers run
// (fuzz/targets.h), in the normal suite and in its ASan+UBSan build.
#include "targets.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace glint {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_in(const fs::path& dir) {
    std::vector<fs::path> out;
    if (!fs::is_directory(dir)) return out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

class FuzzReplay : public ::testing::TestWithParam<fuzz::NamedTarget> {};

TEST_P(FuzzReplay, SeedsAndRegressionsRunCleanly) {
    const fuzz::NamedTarget& t = GetParam();
    const fs::path root = test::source_path("fuzz");
    std::vector<fs::path> seeds = files_in(root / "corpus" / t.name);
    EXPECT_GE(seeds.size(), 2u) << "no seed corpus for " << t.name;
    std::vector<fs::path> all = seeds;
    for (const fs::path& p : files_in(root / "regressions" / t.name)) all.push_back(p);
    for (const fs::path& p : all) {
        std::ifstream in(p, std::ios::binary);
        std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        SCOPED_TRACE(p.string());
        EXPECT_EQ(t.run(bytes.data(), bytes.size()), 0);
    }
}

std::string target_name(const ::testing::TestParamInfo<fuzz::NamedTarget>& param) { return param.param.name; }

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplay, ::testing::ValuesIn(fuzz::kTargets), target_name);

} // namespace
} // namespace glint
