// `glint diff`'s exit-code contract, case by case (docs/diff.md): 0 pass, 1 warn, 2 fail,
// 3 size/channel mismatch, 4 unreadable, 64 usage, 73 output not written (the table every
// command shares); and its outputs (--json,
// --junit, --out, --side-by-side, --html). Images are generated here and written under
// GLINT_BINARY_DIR/test-output/diff-<test>/.
#include "io/image_io.h"
#include "report/heatmap.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sys/wait.h>

namespace glint {
namespace {

namespace fs = std::filesystem;

using test::CliRun;
using test::run_cli;

// A 10x10 RGB gradient (alpha 1), values exact multiples of 1/255.
ImageF base_image(int w = 10, int h = 10) {
    ImageF image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = image.at(x, y);
            p[0] = float((x * 20) % 256) / 255.0f;
            p[1] = float((y * 20) % 256) / 255.0f;
            p[2] = 128.0f / 255.0f;
            p[3] = 1.0f;
        }
    return image;
}

// Moves the red channel of each listed pixel by `by` (clamped into [0, 1] by moving the other way).
ImageF shifted(ImageF image, std::initializer_list<std::pair<int, int>> pixels, float by) {
    for (auto [x, y] : pixels) {
        float& r = image.at(x, y)[0];
        r = r + by <= 1.0f ? r + by : r - by;
    }
    return image;
}

class DiffCli : public ::testing::Test {
protected:
    fs::path dir;
    void SetUp() override { dir = test::fresh_test_dir("diff-"); }
    std::string png(const std::string& name, const ImageF& image) {
        fs::path p = dir / name;
        fs::create_directories(p.parent_path());
        EXPECT_TRUE(write_png(p, to_image8(image)).ok());
        return p.string();
    }
    std::string pfm(const std::string& name, const ImageF& image) {
        fs::path p = dir / name;
        EXPECT_TRUE(write_pfm(p, image).ok());
        return p.string();
    }
    // Runs `glint diff A B flags` and returns the exit code, printing the output on mismatch.
    int diff(const std::string& a, const std::string& b, const std::string& flags = "") {
        CliRun r = run_cli("diff " + a + " " + b + " " + flags);
        last = r.out;
        return r.code;
    }
    std::string last;
};

TEST_F(DiffCli, IdenticalImagesPass) {
    const std::string a = png("a.png", base_image());
    EXPECT_EQ(diff(a, a), 0) << last;
    EXPECT_NE(last.find("PASS"), std::string::npos) << last;
}

TEST_F(DiffCli, AnyDifferenceFailsByDefault) {
    // Default --fail 1e-6: exact for 8-bit PNG. One LSB on one pixel fails.
    const std::string a = png("a.png", base_image()), b = png("b.png", shifted(base_image(), {{3, 3}}, 1 / 255.0f));
    EXPECT_EQ(diff(a, b), 2) << last;
    EXPECT_EQ(diff(a, b, "--fail 0.0039215686"), 0) << "1 LSB does not exceed 1/255: " << last;
    EXPECT_EQ(diff(a, b, "--fail 0"), 2) << last;
}

TEST_F(DiffCli, WarnTierSitsBetweenPassAndFail) {
    const std::string a = png("a.png", base_image()), b = png("b.png", shifted(base_image(), {{3, 3}}, 0.05f));
    EXPECT_EQ(diff(a, b, "--fail 0.1 --warn 0.01"), 1) << last;
    EXPECT_NE(last.find("WARN"), std::string::npos) << last;
    EXPECT_EQ(diff(a, b, "--fail 0.1 --warn 0.06"), 0) << last;
    EXPECT_EQ(diff(a, b, "--fail 0.01 --warn 0.001"), 2) << "fail wins over warn: " << last;
    EXPECT_EQ(diff(a, b, "--fail 0.1"), 0) << "no warn tier unless asked: " << last;
    EXPECT_EQ(diff(a, b, "--fail 0.1 --warn-percent 0"), 0) << "the warn threshold defaults to --fail's: " << last;
}

TEST_F(DiffCli, FailTierTripsOverThreshold) {
    const std::string a = png("a.png", base_image()), b = png("b.png", shifted(base_image(), {{1, 1}}, 0.2f));
    EXPECT_EQ(diff(a, b, "--fail 0.1"), 2) << last;
    EXPECT_NE(last.find("FAIL"), std::string::npos);
    EXPECT_EQ(diff(a, b, "--fail 0.25"), 0) << last;
}

TEST_F(DiffCli, FailPercentAllowsAShareOfPixels) {
    // 3 of 100 pixels over.
    const std::string a = png("a.png", base_image()),
                      b = png("b.png", shifted(base_image(), {{1, 1}, {2, 2}, {3, 3}}, 0.2f));
    EXPECT_EQ(diff(a, b, "--fail 0.1 --fail-percent 3"), 0) << last;
    EXPECT_EQ(diff(a, b, "--fail 0.1 --fail-percent 2.5"), 2) << last;
}

TEST_F(DiffCli, AllowFailuresAllowsACountOfPixels) {
    const std::string a = png("a.png", base_image()),
                      b = png("b.png", shifted(base_image(), {{1, 1}, {2, 2}, {3, 3}}, 0.2f));
    EXPECT_EQ(diff(a, b, "--fail 0.1 --allow-failures 3"), 0) << last;
    EXPECT_EQ(diff(a, b, "--fail 0.1 --allow-failures 2"), 2) << last;
}

TEST_F(DiffCli, APixelCountsOnceHoweverManyChannelsExceed) {
    ImageF b = base_image();
    for (int c = 0; c < 3; ++c) b.at(4, 4)[c] = b.at(4, 4)[c] > 0.5f ? 0.0f : 1.0f;
    const std::string pa = png("a.png", base_image()), pb = png("b.png", b);
    EXPECT_EQ(diff(pa, pb, "--fail 0.1 --allow-failures 1"), 0) << last;
}

TEST_F(DiffCli, HardFailIgnoresAllowances) {
    const std::string a = png("a.png", base_image()), b = png("b.png", shifted(base_image(), {{1, 1}}, 0.2f));
    EXPECT_EQ(diff(a, b, "--fail 0.1 --fail-percent 50 --hard-fail 0.15"), 2) << last;
    EXPECT_NE(last.find("--hard-fail"), std::string::npos) << last;
    EXPECT_EQ(diff(a, b, "--fail 0.1 --fail-percent 50 --hard-fail 0.5"), 0) << last;
    EXPECT_EQ(diff(a, b, "--fail 0.5 --warn 0.5 --hard-warn 0.1"), 1) << last;
}

TEST_F(DiffCli, NanOrInfThatDiffersAlwaysFails) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    ImageF a = base_image(), b = base_image();
    b.at(5, 5)[1] = nan;
    const std::string pa = pfm("a.pfm", a), pb = pfm("b.pfm", b);
    EXPECT_EQ(diff(pa, pb, "--fail 1e30 --fail-percent 100 --allow-failures 1000"), 2) << last;
    EXPECT_NE(last.find("NaN"), std::string::npos) << last;
    a.at(5, 5)[1] = nan; // the same NaN in both: not a difference
    EXPECT_EQ(diff(pfm("a2.pfm", a), pb), 0) << last;
    ImageF c = base_image(), d = base_image();
    c.at(0, 0)[0] = d.at(0, 0)[0] = inf;
    EXPECT_EQ(diff(pfm("c.pfm", c), pfm("d.pfm", d)), 0) << "equal Inf: " << last;
    d.at(0, 0)[0] = -inf;
    EXPECT_EQ(diff(pfm("c.pfm", c), pfm("d2.pfm", d), "--fail 1e30"), 2) << "+Inf vs -Inf: " << last;
}

TEST_F(DiffCli, SizeMismatchExitsThree) {
    EXPECT_EQ(diff(png("a.png", base_image(10, 10)), png("b.png", base_image(10, 11)), "--fail 1"), 3) << last;
    EXPECT_NE(last.find("10x11"), std::string::npos) << last;
}

TEST_F(DiffCli, ChannelLayoutMismatchExitsThree) {
    ImageF translucent = base_image();
    translucent.at(0, 0)[3] = 0.5f;
    // PFM has no alpha; a PNG with a real alpha channel is another layout.
    EXPECT_EQ(diff(pfm("a.pfm", base_image()), png("b.png", translucent), "--fail 1"), 3) << last;
    // glint's PNGs are RGBA with opaque alpha: the same layout as RGB.
    EXPECT_EQ(diff(pfm("a.pfm", base_image()), png("c.png", base_image())), 0) << last;
}

TEST_F(DiffCli, UnreadableOrMissingInputExitsFour) {
    const std::string a = png("a.png", base_image());
    EXPECT_EQ(diff(a, (dir / "missing.png").string()), 4) << last;
    EXPECT_NE(last.find("missing.png"), std::string::npos) << last;
    std::ofstream(dir / "corrupt.png") << "\x89PNG not really";
    EXPECT_EQ(diff(a, (dir / "corrupt.png").string()), 4) << last;
    EXPECT_EQ(diff(a, a, "--mask " + (dir / "nomask.png").string()), 4) << last;
}

TEST_F(DiffCli, BadUsageExits64NotTwo) {
    const std::string a = png("a.png", base_image());
    EXPECT_EQ(diff(a, a, "--fial 0.1"), 64) << last;
    EXPECT_EQ(diff(a, "", ""), 64) << last;
    EXPECT_EQ(diff(a, a, "--fail -1"), 64) << last;
    EXPECT_EQ(diff(a, a, "--fail-percent 101"), 64) << last;
    EXPECT_EQ(diff(a, a, "--ignore 1,2,3"), 64) << last;
    EXPECT_EQ(diff(a, a, "--ignore 5,5,5,9"), 64) << "empty rectangle: " << last;
    EXPECT_EQ(diff(a, a, "--out diff.jpg"), 64) << last;
    EXPECT_EQ(diff(a, dir.string()), 64) << "file vs folder: " << last;
    CliRun help = run_cli("diff --help");
    EXPECT_EQ(help.code, 0);
    EXPECT_NE(help.out.find("exit codes"), std::string::npos);
}

TEST_F(DiffCli, MaskLeavesPixelsOut) {
    const std::string a = png("a.png", base_image()), b = png("b.png", shifted(base_image(), {{7, 2}}, 0.3f));
    ImageF mask(10, 10);
    for (int c = 0; c < 3; ++c) mask.at(7, 2)[c] = 1.0f;
    EXPECT_EQ(diff(a, b), 2) << last;
    EXPECT_EQ(diff(a, b, "--mask " + png("mask.png", mask)), 0) << last;
    EXPECT_EQ(diff(a, b, "--mask " + png("mask-small.png", ImageF(9, 10))), 3) << "mask of another size: " << last;
}

TEST_F(DiffCli, IgnoreRectanglesLeavePixelsOutAndRepeat) {
    const std::string a = png("a.png", base_image()), b = png("b.png", shifted(base_image(), {{7, 2}, {1, 8}}, 0.3f));
    EXPECT_EQ(diff(a, b, "--ignore 7,2,8,3"), 2) << "one of two covered: " << last;
    EXPECT_EQ(diff(a, b, "--ignore 7,2,8,3 --ignore=0,8,2,9"), 0) << last;
    EXPECT_EQ(diff(a, b, "--ignore 0,0,7,10 --ignore 8,0,10,10"), 2) << "x1 is exclusive: " << last;
    EXPECT_EQ(diff(a, b, "--ignore 0,0,100,100"), 0) << "clamped to the image: " << last;
}

TEST_F(DiffCli, FolderPairsCompareByNameAndListMissingFiles) {
    const ImageF img = base_image();
    png("A/same.png", img);
    png("B/same.png", img);
    png("A/sub/deep.png", img);
    png("B/sub/deep.png", img);
    EXPECT_EQ(diff((dir / "A").string(), (dir / "B").string()), 0) << last;
    png("A/changed.png", img);
    png("B/changed.png", shifted(img, {{0, 0}}, 0.5f));
    png("A/only-in-a.png", img);
    EXPECT_EQ(diff((dir / "A").string(), (dir / "B").string(), "--fail 0.1"), 2) << last;
    EXPECT_NE(last.find("only-in-a.png"), std::string::npos) << last;
    EXPECT_NE(last.find("missing in"), std::string::npos) << last;
    EXPECT_NE(last.find("sub/deep.png"), std::string::npos) << last;
    EXPECT_NE(last.find("4 comparison(s): 2 passed, 0 warned, 2 failed"), std::string::npos) << last;
    // Folder mode writes one heat map per compared pair under --out.
    EXPECT_EQ(diff((dir / "A").string(), (dir / "B").string(), "--out " + (dir / "maps").string()), 2);
    EXPECT_TRUE(fs::exists(dir / "maps" / "changed.diff.png"));
    EXPECT_TRUE(fs::exists(dir / "maps" / "sub" / "deep.diff.png"));
}

TEST_F(DiffCli, JsonParsesAndCarriesTheMetrics) {
    ImageF b = base_image();
    b.at(2, 1)[1] = b.at(2, 1)[1] + 0.5f;
    const std::string pa = pfm("a.pfm", base_image()), pb = pfm("b.pfm", b);
    CliRun r = run_cli("diff " + pa + " " + pb + " --json --fail 0.1", false);
    EXPECT_EQ(r.code, 2);
    nlohmann::json j = nlohmann::json::parse(r.out); // throws (fails the test) if not JSON
    EXPECT_EQ(j["exit_code"], 2);
    EXPECT_EQ(j["verdict"], "FAIL");
    ASSERT_EQ(j["comparisons"].size(), 1u);
    const auto& m = j["comparisons"][0]["metrics"];
    EXPECT_NEAR(m["max_abs"].get<double>(), 0.5, 1e-6);
    EXPECT_EQ(m["worst"]["x"], 2);
    EXPECT_EQ(m["worst"]["y"], 1);
    EXPECT_EQ(m["worst"]["channel"], 1);
    EXPECT_EQ(m["pixels_over_fail"], 1);
    EXPECT_TRUE(m["ssim"].get<double>() < 1.0);
    EXPECT_TRUE(m["per_channel"][0]["psnr"].is_null()) << "infinite PSNR is null";
    EXPECT_TRUE(j["policy"]["warn"].is_null());
}

TEST_F(DiffCli, ThreadCountDoesNotChangeTheNumbers) {
    test::Rng rng(11);
    ImageF a(61, 37), b(61, 37);
    for (size_t i = 0; i < a.rgba.size(); ++i) {
        a.rgba[i] = float(rng.uniform());
        b.rgba[i] = float(rng.uniform());
    }
    const std::string pa = pfm("a.pfm", a), pb = pfm("b.pfm", b);
    auto metrics = [&](int t) {
        nlohmann::json j = nlohmann::json::parse(
            run_cli("diff " + pa + " " + pb + " --json --threads " + std::to_string(t), false).out);
        return j["comparisons"][0]["metrics"].dump();
    };
    EXPECT_EQ(metrics(1), metrics(3));
}

// A small well-formedness check (tags nest and close, attributes are quoted, entities known):
// enough to catch what a hand-written XML writer gets wrong, without an XML library.
bool well_formed_xml(const std::string& s, std::string& why) {
    std::vector<std::string> stack;
    size_t i = 0;
    if (s.rfind("<?xml", 0) == 0) i = s.find("?>") + 2;
    while ((i = s.find_first_of("<&", i)) != std::string::npos) {
        if (s[i] == '&') {
            const size_t e = s.find(';', i);
            const std::string ent = s.substr(i, e == std::string::npos ? 0 : e - i + 1);
            if (ent != "&amp;" && ent != "&lt;" && ent != "&gt;" && ent != "&quot;" && ent != "&apos;") {
                why = "bad entity at " + std::to_string(i);
                return false;
            }
            i = e;
            continue;
        }
        const size_t end = s.find('>', i);
        if (end == std::string::npos) {
            why = "unclosed tag";
            return false;
        }
        std::string tag = s.substr(i + 1, end - i - 1);
        i = end + 1;
        if (std::count(tag.begin(), tag.end(), '"') % 2) {
            why = "unbalanced quotes in <" + tag + ">";
            return false;
        }
        if (tag[0] == '/') {
            if (stack.empty() || stack.back() != tag.substr(1)) {
                why = "mismatched </" + tag.substr(1) + ">";
                return false;
            }
            stack.pop_back();
        } else if (tag.back() != '/') {
            stack.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
        }
    }
    if (!stack.empty()) {
        why = "unclosed <" + stack.back() + ">";
        return false;
    }
    return true;
}

TEST_F(DiffCli, JunitIsWellFormedWithOneTestcasePerComparison) {
    const ImageF img = base_image();
    png("A/ok.png", img);
    png("B/ok.png", img);
    png("A/bad <&>.png", img);
    png("B/bad <&>.png", shifted(img, {{0, 0}}, 0.5f));
    png("A/gone.png", img);
    std::ofstream(dir / "A" / "broken.png") << "nope";
    std::ofstream(dir / "B" / "broken.png") << "nope";
    const fs::path junit = dir / "report" / "junit.xml";
    EXPECT_EQ(diff("'" + (dir / "A").string() + "'", "'" + (dir / "B").string() + "'", "--junit " + junit.string()), 4)
        << last;
    std::ifstream in(junit);
    const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string why;
    EXPECT_TRUE(well_formed_xml(xml, why)) << why << "\n" << xml;
    size_t cases = 0;
    for (size_t p = 0; (p = xml.find("<testcase ", p)) != std::string::npos; ++p) ++cases;
    EXPECT_EQ(cases, 4u) << xml;
    EXPECT_NE(xml.find("tests=\"4\" failures=\"2\" errors=\"1\""), std::string::npos) << xml;
    EXPECT_NE(xml.find("bad &lt;&amp;&gt;.png"), std::string::npos) << xml;
}

TEST_F(DiffCli, OutWritesAHeatMapWithAScaleBar) {
    const std::string a = png("a.png", base_image(300, 20)),
                      b = png("b.png", shifted(base_image(300, 20), {{5, 5}}, 0.5f));
    const fs::path out = dir / "diff.png", sbs = dir / "sbs.png";
    EXPECT_EQ(diff(a, b, "--out " + out.string() + " --side-by-side " + sbs.string()), 2) << last;
    Result<ImageF> map = read_image(out);
    ASSERT_TRUE(map.ok()) << map.error().message;
    EXPECT_EQ(map->width, 300);
    EXPECT_EQ(map->height, 20 + scale_bar_height);
    // The worst pixel is the top of the scale: viridis yellow.
    const std::array<uint8_t, 3> top = viridis(1.0f);
    EXPECT_NEAR(map->at(5, 5)[0] * 255.0f, top[0], 0.5f);
    EXPECT_NEAR(map->at(5, 5)[2] * 255.0f, top[2], 0.5f);
    Result<ImageF> strip = read_image(sbs);
    ASSERT_TRUE(strip.ok()) << strip.error().message;
    EXPECT_EQ(strip->width, 3 * 300 + 2 * 4);
    EXPECT_EQ(strip->height, 20 + 20 + scale_bar_height);
    // A narrow image gets a legend of the minimum readable width.
    const std::string c = png("c.png", base_image(8, 8));
    EXPECT_EQ(diff(c, c, "--out " + (dir / "small.png").string()), 0) << last;
    Result<ImageF> small = read_image(dir / "small.png");
    ASSERT_TRUE(small.ok());
    EXPECT_EQ(small->width, scale_bar_min_width);
    EXPECT_EQ(small->height, 8 + scale_bar_height);
}

TEST_F(DiffCli, UnwritableOutputExits73) {
    const std::string a = png("a.png", base_image());
    std::ofstream(dir / "file") << "x";
    EXPECT_EQ(diff(a, a, "--junit " + (dir / "file" / "j.xml").string()), 73) << last;
}

TEST_F(DiffCli, HtmlReportIsSelfContained) {
    const std::string a = png("a.png", base_image()), b = png("b.png", shifted(base_image(), {{5, 5}}, 0.5f));
    const fs::path html = dir / "report.html";
    EXPECT_EQ(diff(a, b, "--html " + html.string()), 2) << last;
    std::ifstream in(html);
    const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(page.find("data:image/png;base64,"), std::string::npos);
    EXPECT_NE(page.find("type=\"range\""), std::string::npos);
    EXPECT_EQ(page.find("src=\"http"), std::string::npos) << "no external resources";
    EXPECT_EQ(page.find("href=\"http"), std::string::npos) << "no external resources";
}

} // namespace
} // namespace glint
