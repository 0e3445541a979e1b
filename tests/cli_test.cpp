// The CLI's contract: exit codes (docs/diff.md#exit-codes: render, truth, sweep, gallery and info
// exit 0 done, 2 bad usage or bad input, 1 other failures; render --reference exits with the
// comparison's 0-4 and 64 usage, 65 bad input, 70 runtime, 73 output), messages that name the file,
// the field and what was expected, and never a partial output file.
#include "test_util.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

namespace glint {
namespace {

namespace fs = std::filesystem;

using test::CliRun;
using test::run_cli;

class Cli : public ::testing::Test {
protected:
    fs::path dir;
    void SetUp() override { dir = test::fresh_test_dir("cli-"); }
    fs::path write(const std::string& name, const std::string& text) {
        fs::path p = dir / name;
        std::ofstream(p) << text;
        return p;
    }
    // Renders `scene_text`, expecting exit 2 (bad input), a message containing every needle, and no output.
    void expect_rejected(const std::string& scene_text, std::initializer_list<std::string> needles) {
        fs::path scene = write("scene.json", scene_text);
        fs::path out = dir / "out.png";
        CliRun r = run_cli("render " + scene.string() + " -o " + out.string());
        EXPECT_EQ(r.code, 2) << r.out;
        EXPECT_NE(r.out.find(scene.string()), std::string::npos) << "message should name the file: " << r.out;
        for (const std::string& n : needles)
            EXPECT_NE(r.out.find(n), std::string::npos) << "missing '" << n << "' in: " << r.out;
        EXPECT_FALSE(fs::exists(out)) << "no partial output";
    }
};

const char* kMinimal = R"({
  "image": {"width": 32, "height": 32},
  "objects": [{"shape": {"type": "sphere"}}],
  "lights": [LIGHT]
})";

std::string with_light(const std::string& light) {
    std::string s = kMinimal;
    s.replace(s.find("LIGHT"), 5, light);
    return s;
}

TEST_F(Cli, RendersShowcaseToPng) {
    fs::path out = dir / "showcase.png";
    CliRun r = run_cli("render " + test::source_path("scenes/showcase.json") + " -o " + out.string() + " --size 64x64");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(fs::exists(out));
    EXPECT_GT(fs::file_size(out), 100u);
}

TEST_F(Cli, WritesFloatImage) {
    fs::path out = dir / "a.pfm";
    CliRun r = run_cli("render " + write("s.json", with_light(R"({"type": "point", "position": [2,2,2]})")).string() +
                       " --float " + out.string());
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(fs::file_size(out), std::string("PF\n32 32\n-1.0\n").size() + 32 * 32 * 12);
}

TEST_F(Cli, HelpOnEveryCommandExitsZero) {
    for (const char* c : {"--help", "render --help", "info --help"}) {
        CliRun r = run_cli(c);
        EXPECT_EQ(r.code, 0) << c;
        EXPECT_NE(r.out.find("usage"), std::string::npos) << c;
    }
}

TEST_F(Cli, InfoListsTheChosenDevice) {
    CliRun r = run_cli("info");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("(chosen)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("llvmpipe"), std::string::npos) << r.out;
}

TEST_F(Cli, UnknownOptionIsUsageError) {
    CliRun r = run_cli("render x.json -o y.png --shadding flat");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.out.find("--shadding"), std::string::npos) << r.out;
}

TEST_F(Cli, UnknownCommandIsUsageError) { EXPECT_EQ(run_cli("rendr").code, 2); }

TEST_F(Cli, BadFlagValuesNameTheFlag) {
    fs::path scene = write("s.json", with_light(R"({"type": "point", "position": [2,2,2]})"));
    struct Case {
        const char* flags;
        const char* needle;
    };
    for (Case c : {Case{"--shading toon", "--shading"}, Case{"--msaa 2", "--msaa"}, Case{"--size 10", "--size"},
                   Case{"--size 0x10", "--size width"}, Case{"--area-samples 0", "--area-samples"},
                   Case{"--compat vulkan", "--compat"}, Case{"--specular cook", "--specular"},
                   Case{"--device no-such-gpu", "no-such-gpu"}}) {
        fs::path out = dir / "out.png";
        CliRun r = run_cli("render " + scene.string() + " -o " + out.string() + " " + c.flags);
        EXPECT_EQ(r.code, 2) << c.flags << ": " << r.out;
        EXPECT_NE(r.out.find(c.needle), std::string::npos) << c.flags << ": " << r.out;
        EXPECT_FALSE(fs::exists(out)) << c.flags;
    }
}

TEST_F(Cli, MissingSceneFileIsInputError) {
    CliRun r = run_cli("render " + (dir / "nope.json").string() + " -o " + (dir / "o.png").string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("nope.json"), std::string::npos);
}

TEST_F(Cli, UnwritableOutputFailsWithoutPartialFile) {
    fs::path scene = write("s.json", with_light(R"({"type": "point", "position": [2,2,2]})"));
    CliRun r = run_cli("render " + scene.string() + " -o " + (dir / "no-such-dir" / "o.png").string());
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.out.find("o.png"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir / "no-such-dir"));
}

TEST_F(Cli, RejectsSpotCutoffOutOfRange) {
    expect_rejected(with_light(R"({"type": "spot", "position": [0,3,0], "direction": [0,-1,0], "cutoff_deg": 95})"),
                    {"lights[0].cutoff_deg", "[0, 90] or 180", "95"});
}

TEST_F(Cli, RejectsNegativeAttenuation) {
    expect_rejected(with_light(R"({"type": "point", "position": [0,3,0], "attenuation": [1, -0.5, 0]})"),
                    {"lights[0].attenuation"});
}

TEST_F(Cli, RejectsZeroAttenuation) {
    expect_rejected(with_light(R"({"type": "point", "position": [0,3,0], "attenuation": [0, 0, 0]})"),
                    {"lights[0].attenuation"});
}

TEST_F(Cli, RejectsUnknownLightType) {
    expect_rejected(with_light(R"({"type": "laser", "position": [0,3,0]})"), {"lights[0].type", "laser", "spot"});
}

TEST_F(Cli, RejectsMissingRequiredField) {
    expect_rejected(with_light(R"({"type": "point"})"), {"lights[0].position"});
}

TEST_F(Cli, RejectsWrongType) {
    expect_rejected(with_light(R"({"type": "point", "position": "up"})"), {"lights[0].position", "array of 3 numbers"});
}

TEST_F(Cli, RejectsNegativeSpotExponent) {
    expect_rejected(
        with_light(R"({"type": "spot", "position": [0,3,0], "direction": [0,-1,0], "cutoff_deg": 30, "exponent": -1})"),
        {"lights[0].exponent"});
}

TEST_F(Cli, RejectsBadJsonWithLineNumber) {
    expect_rejected("{\n  \"objects\": [\n  }\n", {"scene.json:3:3", "invalid JSON"});
}

TEST_F(Cli, RejectsBadImageSize) {
    expect_rejected(R"({"image": {"width": 0, "height": 32}, "objects": [{"shape": {"type": "sphere"}}]})",
                    {"image.width"});
}

TEST_F(Cli, RejectsUnknownShape) {
    expect_rejected(R"({"objects": [{"shape": {"type": "blob"}}]})", {"objects[0].shape.type", "blob"});
}

TEST_F(Cli, ReferenceMissingExitsFourAndWritesNothing) {
    fs::path scene = write("s.json", with_light(R"({"type": "point", "position": [2,2,2]})"));
    fs::path golden = dir / "golden.png";
    CliRun r = run_cli("render " + scene.string() + " --reference " + golden.string());
    EXPECT_EQ(r.code, 4) << r.out;
    EXPECT_NE(r.out.find("--update-reference"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(golden));
}

TEST_F(Cli, UpdateReferenceWritesTheGoldenThenPasses) {
    fs::path scene = write("s.json", with_light(R"({"type": "point", "position": [2,2,2]})"));
    fs::path golden = dir / "golden.png";
    // CI runs this suite with CI=true, under which --update-reference is refused (tested below);
    // the child here stands for a developer's run.
    CliRun w = test::run_command("env -u CI " + std::string(GLINT_CLI_PATH) + " render " + scene.string() +
                                 " --reference " + golden.string() + " --update-reference 2>&1");
    ASSERT_EQ(w.code, 0) << w.out;
    ASSERT_TRUE(fs::exists(golden));
    CliRun again = run_cli("render " + scene.string() + " --reference " + golden.string());
    EXPECT_EQ(again.code, 0) << again.out;
    EXPECT_NE(again.out.find("PASS"), std::string::npos) << again.out;
    // A different shading mode differs from the golden: fail (2) beyond --fail, pass when the
    // tolerance covers it.
    CliRun differs = run_cli("render " + scene.string() + " --reference " + golden.string() + " --shading flat");
    EXPECT_EQ(differs.code, 2) << differs.out;
    CliRun tolerant = run_cli("render " + scene.string() + " --reference " + golden.string() +
                              " --shading flat --fail 1 --hard-fail 1");
    EXPECT_EQ(tolerant.code, 0) << tolerant.out;
    CliRun warned = run_cli("render " + scene.string() + " --reference " + golden.string() +
                            " --shading flat --fail 1 --warn 0.001");
    EXPECT_EQ(warned.code, 1) << warned.out;
}

TEST_F(Cli, UpdateReferenceIsRefusedWhenCiIsSet) {
    fs::path scene = write("s.json", with_light(R"({"type": "point", "position": [2,2,2]})"));
    fs::path golden = dir / "golden.png";
    CliRun r = test::run_command("CI=true " + std::string(GLINT_CLI_PATH) + " render " + scene.string() +
                                 " --reference " + golden.string() + " --update-reference 2>&1");
    EXPECT_EQ(r.code, 64) << r.out;
    EXPECT_NE(r.out.find("CI"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(golden));
}

TEST_F(Cli, QualityAutoSaysWhatItChoseAndWhy) {
    fs::path out = dir / "auto.png";
    CliRun r = run_cli("render " + test::source_path("scenes/lecture/specular_highlight.json") + " -o " + out.string() +
                       " --size 96x96 --quality auto --tolerance 2");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("quality auto: met:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("tolerance 2.000, image scope"), std::string::npos) << r.out;
    // Per object: what it chose, the predicted and measured error, and why.
    EXPECT_NE(r.out.find("objects[0]: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("predicted "), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(out));
    CliRun bad = run_cli("render " + test::source_path("scenes/lecture/specular_highlight.json") + " -o " +
                         (dir / "bad.png").string() + " --quality auto --tolerance-scope edges");
    EXPECT_EQ(bad.code, 2) << bad.out;
    EXPECT_NE(bad.out.find("--tolerance-scope: expected image | interior, got 'edges'"), std::string::npos) << bad.out;
    EXPECT_FALSE(fs::exists(dir / "bad.png"));
}

TEST_F(Cli, ErrorFlagReportsTheErrorAgainstTheTruth) {
    fs::path out = dir / "e.png";
    CliRun r = run_cli("render " + test::source_path("scenes/lecture/sphere_shading.json") + " -o " + out.string() +
                       " --size 64x64 --shading flat --error");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("error vs ground truth"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("PSNR"), std::string::npos) << r.out;
}

TEST_F(Cli, TruthWritesTheGroundTruth) {
    fs::path out = dir / "t.png";
    CliRun r = run_cli("truth " + test::source_path("scenes/lecture/tube_light.json") + " -o " + out.string() +
                       " --size 48x48");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(fs::exists(out));
    EXPECT_NE(r.out.find("not converged"), std::string::npos) << r.out;
}

TEST_F(Cli, SweepWritesCsvAndCharts) {
    CliRun r =
        run_cli("sweep " + test::source_path("scenes/lecture/tube_light.json") + " --out " + (dir / "sw").string() +
                " --size 48x48 --levels 4,8 --samples 1,4 --shadings gouraud,phong --frames 1 -q");
    ASSERT_EQ(r.code, 0) << r.out;
    for (const char* f : {"sweep.csv", "sweep.svg", "sweep.png"}) EXPECT_TRUE(fs::exists(dir / "sw" / f)) << f;
    std::ifstream csv(dir / "sw" / "sweep.csv");
    std::string line;
    int rows = -1;
    while (std::getline(csv, line)) ++rows;
    EXPECT_EQ(rows, 2 * 2 * 2); // shadings x levels x samples
}

TEST_F(Cli, GalleryRendersAContactSheet) {
    fs::path spec = write("g.json", R"({"columns": 2, "cell": [48, 48], "entries": [
        {"scene": "a.json", "label": "one"}, {"scene": "a.json", "label": "two", "shading": "flat"}]})");
    write("a.json", with_light(R"({"type": "point", "position": [2,2,2]})"));
    fs::path out = dir / "sheet.png";
    CliRun r = run_cli("gallery " + spec.string() + " --out " + out.string());
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(fs::exists(out));
    CliRun bad = run_cli("gallery " + write("bad.json", R"({"entries": [{"scene": "../x.json"}]})").string() +
                         " --out " + (dir / "no.png").string());
    EXPECT_EQ(bad.code, 2) << bad.out;
    EXPECT_NE(bad.out.find("entries[0].scene"), std::string::npos) << bad.out;
    EXPECT_FALSE(fs::exists(dir / "no.png"));
}

} // namespace
} // namespace glint
