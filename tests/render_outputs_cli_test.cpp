// glint render's outputs: EXR (round trip through glint diff), 16-bit PNG, the transparent
// background, -o - and a scene on stdin, --json for render and info, and unknown file types.
#include "io/image_io.h"

#include "model_test_files.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace glint {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::run_cli;

std::vector<uint8_t> file_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class RenderOutputs : public ::testing::Test {
protected:
    void SetUp() override { dir_ = test::fresh_test_dir("render_outputs."); }
    std::string render(const std::string& args) { return "render " + scene_ + " --size 64x48 " + args; }
    fs::path dir_;
    const std::string scene_ = test::source_path("scenes/lecture/sphere_shading.json");
};

TEST_F(RenderOutputs, FloatExrRoundTripsThroughDiffIdentically) {
    const fs::path exr = dir_ / "r.exr", pfm = dir_ / "r.pfm";
    CliRun r = run_cli(render("-o " + exr.string() + " --exr-type float --float " + pfm.string()));
    ASSERT_EQ(r.code, 0) << r.out;
    CliRun d = run_cli("diff " + pfm.string() + " " + exr.string() + " --metric --fail 0 --hard-fail 0");
    EXPECT_EQ(d.code, 0) << d.out;
    EXPECT_NE(d.out.find("max abs   R 0 "), std::string::npos) << d.out;
    // Pixel for pixel: the EXR's RGB is the float render's (PFM has no alpha to compare).
    auto a = read_image(exr), b = read_image(pfm);
    ASSERT_TRUE(a.ok() && b.ok());
    ASSERT_EQ(a->rgba.size(), b->rgba.size());
    for (size_t i = 0; i < a->rgba.size(); ++i)
        if (i % 4 != 3) {
            ASSERT_EQ(a->rgba[i], b->rgba[i]) << i;
        }
}

TEST_F(RenderOutputs, HalfExrIsTheDefaultAndWithinHalfPrecision) {
    const fs::path exr = dir_ / "h.exr", pfm = dir_ / "f.pfm";
    ASSERT_EQ(run_cli(render("-o " + exr.string() + " --float " + pfm.string())).code, 0);
    auto a = read_image(exr), b = read_image(pfm);
    ASSERT_TRUE(a.ok() && b.ok());
    double worst = 0;
    bool differs = false;
    for (size_t i = 0; i < a->rgba.size(); ++i)
        if (i % 4 != 3) {
            worst = std::max(worst, std::abs(double(a->rgba[i]) - b->rgba[i]));
            differs = differs || a->rgba[i] != b->rgba[i];
        }
    EXPECT_TRUE(differs);         // it is half, not float
    EXPECT_LE(worst, 1.0 / 2048); // half's spacing below 1 is at most 2^-11
}

TEST_F(RenderOutputs, SixteenBitPngMatchesTheFloatRender) {
    const fs::path png = dir_ / "r16.png", pfm = dir_ / "r.pfm";
    ASSERT_EQ(run_cli(render("-o " + png.string() + " --png-depth 16 --float " + pfm.string())).code, 0);
    const std::vector<uint8_t> b = file_bytes(png);
    ASSERT_GT(b.size(), 26u);
    EXPECT_EQ(b[24], 16); // IHDR bit depth
    auto p = read_image(png), f = read_image(pfm);
    ASSERT_TRUE(p.ok() && f.ok());
    for (size_t i = 0; i < p->rgba.size(); ++i)
        if (i % 4 != 3) {
            // The PFM is HDR; the PNG is display-referred, so clamped.
            ASSERT_NEAR(p->rgba[i], std::min(f->rgba[i], 1.0f), 0.5 / 65535 + 1e-7) << i;
        }
}

TEST_F(RenderOutputs, TransparentBackgroundHasAlphaZeroWhereNothingWasDrawn) {
    for (const char* msaa : {"1", "4"}) {
        const fs::path png = dir_ / (std::string("t") + msaa + ".png"), exr = dir_ / (std::string("t") + msaa + ".exr");
        CliRun r = run_cli(render("--background transparent --msaa " + std::string(msaa) + " -o " + png.string() +
                                  " --float " + exr.string() + " --exr-type float"));
        ASSERT_EQ(r.code, 0) << r.out;
        auto p = read_image(png), e = read_image(exr);
        ASSERT_TRUE(p.ok() && e.ok());
        EXPECT_EQ(p->at(0, 0)[3], 0.0f);   // corner: background
        EXPECT_EQ(p->at(32, 24)[3], 1.0f); // centre: the sphere
        EXPECT_EQ(e->at(0, 0)[3], 0.0f);
        EXPECT_EQ(e->at(0, 0)[0], 0.0f); // the scene's background colour is not used
        EXPECT_EQ(e->at(32, 24)[3], 1.0f);
        size_t partial = 0;
        for (size_t i = 3; i < e->rgba.size(); i += 4) partial += e->rgba[i] > 0.0f && e->rgba[i] < 1.0f;
        if (std::string(msaa) == "4") {
            EXPECT_GT(partial, 10u); // the silhouette's coverage
        } else {
            EXPECT_EQ(partial, 0u);
        }
    }
    // Without the flag, every pixel is opaque.
    ASSERT_EQ(run_cli(render("-o " + (dir_ / "o.png").string())).code, 0);
    auto o = read_image(dir_ / "o.png");
    ASSERT_TRUE(o.ok());
    EXPECT_EQ(o->at(0, 0)[3], 1.0f);
}

TEST_F(RenderOutputs, TransparentPngIsTheOpaqueRenderWhereTheSphereIs) {
    ASSERT_EQ(run_cli(render("-o " + (dir_ / "o.png").string())).code, 0);
    ASSERT_EQ(run_cli(render("-o " + (dir_ / "t.png").string() + " --background transparent")).code, 0);
    auto o = read_image(dir_ / "o.png"), t = read_image(dir_ / "t.png");
    ASSERT_TRUE(o.ok() && t.ok());
    size_t opaque = 0;
    for (int y = 0; y < o->height; ++y)
        for (int x = 0; x < o->width; ++x)
            if (t->at(x, y)[3] == 1.0f) {
                ++opaque;
                for (int c = 0; c < 3; ++c) ASSERT_EQ(t->at(x, y)[c], o->at(x, y)[c]) << x << "," << y;
            }
    EXPECT_GT(opaque, 500u);
}

TEST_F(RenderOutputs, StdoutGetsThePngBytesAndMessagesGoToStderr) {
    const fs::path file = dir_ / "f.png", piped = dir_ / "p.png";
    ASSERT_EQ(run_cli(render("-o " + file.string())).code, 0);
    CliRun r = test::run_command(std::string(GLINT_CLI_PATH) + " " + render("-o -") + " > " + piped.string() + " 2> " +
                                 (dir_ / "err.txt").string());
    ASSERT_EQ(r.code, 0);
    EXPECT_EQ(file_bytes(piped), file_bytes(file));
    std::ifstream err(dir_ / "err.txt");
    const std::string messages((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
    EXPECT_NE(messages.find("64x48"), std::string::npos) << messages; // the summary line, on stderr
}

TEST_F(RenderOutputs, SceneFromStdinRendersAsTheFile) {
    const fs::path file = dir_ / "f.png", in = dir_ / "s.png";
    ASSERT_EQ(run_cli(render("-o " + file.string())).code, 0);
    CliRun r = run_cli("render - --size 64x48 -o " + in.string() + " < " + scene_);
    ASSERT_EQ(r.code, 0) << r.out;
    auto a = read_image(file), b = read_image(in);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->rgba, b->rgba);
    auto text = read_image_text(in);
    ASSERT_TRUE(text.ok());
    bool named = false;
    for (const ImageText& t : *text) named = named || (t.key == "glint.scene" && t.value == "-");
    EXPECT_TRUE(named);
    CliRun bad = run_cli("render - -o " + (dir_ / "bad.png").string() + " < /dev/null");
    EXPECT_EQ(bad.code, 2) << bad.out;
    EXPECT_NE(bad.out.find("<stdin>"), std::string::npos) << bad.out;
    EXPECT_FALSE(fs::exists(dir_ / "bad.png"));
}

TEST_F(RenderOutputs, JsonSummaryIsTheOnlyThingOnStdout) {
    const fs::path png = dir_ / "j.png";
    CliRun r = run_cli(render("-o " + png.string() + " --json"), /*with_stderr=*/false);
    ASSERT_EQ(r.code, 0) << r.out;
    nlohmann::json j = nlohmann::json::parse(r.out); // throws (fails the test) on anything else
    EXPECT_EQ(j["scene"], scene_);
    EXPECT_EQ(j["width"], 64);
    EXPECT_EQ(j["height"], 48);
    EXPECT_EQ(j["outputs"][0]["path"], png.string());
    EXPECT_EQ(j["outputs"][0]["format"], "png");
    EXPECT_EQ(j["outputs"][0]["depth"], 8);
    EXPECT_NE(j["device"].get<std::string>().find("llvmpipe"), std::string::npos);
    EXPECT_EQ(j["scene_sha256"].get<std::string>().size(), 64u);
    EXPECT_GT(j["triangles"].get<int>(), 0);
    EXPECT_EQ(j["exit_code"], 0);
    EXPECT_TRUE(fs::exists(png));
    // With a reference, the verdict is in it.
    CliRun ref = run_cli(render("--reference " + png.string() + " --json"), false);
    ASSERT_EQ(ref.code, 0) << ref.out;
    EXPECT_EQ(nlohmann::json::parse(ref.out)["reference"]["verdict"], "PASS"); // as glint diff --json says it
}

TEST_F(RenderOutputs, InfoJsonListsTheChosenDevice) {
    CliRun r = run_cli("info --json", false);
    ASSERT_EQ(r.code, 0) << r.out;
    nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["glint"], GLINT_VERSION);
    ASSERT_TRUE(j["devices"].is_array());
    int chosen = 0;
    for (const auto& d : j["devices"]) chosen += d["chosen"].get<bool>();
    EXPECT_EQ(chosen, 1);
}

TEST_F(RenderOutputs, UnknownSceneFileTypeIsNamed) {
    std::ofstream(dir_ / "part.stl") << "solid x\nendsolid x\n";
    CliRun r = run_cli("render " + (dir_ / "part.stl").string() + " -o " + (dir_ / "x.png").string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("part.stl: unknown file type .stl (expected .json, .gltf, .glb, .obj)"), std::string::npos)
        << r.out;
    EXPECT_EQ(r.out.find("JSON"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

TEST_F(RenderOutputs, BadOutputOptionsAreUsageErrors) {
    for (const std::string& args :
         {std::string("-o a.tif"), std::string("-o a.png --png-depth 12"), std::string("-o a.exr --exr-type double"),
          std::string("-o a.png --background blue"), std::string("--float a.png"), std::string("-o - --json")}) {
        CliRun r = run_cli(render(args));
        EXPECT_EQ(r.code, 2) << args << ": " << r.out;
    }
}

// A white plane under a directional light of intensity 5: every lit pixel is 5 * N.L in linear
// colour, far above 1. EXR (half and float) and PFM keep it; PNG, 16-bit included, clamps it.
class HdrOutputs : public RenderOutputs {
protected:
    void SetUp() override {
        RenderOutputs::SetUp();
        test::write_file(dir_ / "bright.json", R"({
  "camera": {"eye": [0, 3, 0.5], "target": [0, 0, 0], "fov_y_deg": 30},
  "image": {"width": 32, "height": 32},
  "ambient": [0, 0, 0],
  "materials": {"white": {"ka": [0, 0, 0], "kd": [1, 1, 1], "ks": [0, 0, 0]}},
  "objects": [{"shape": {"type": "plane", "size": 4}, "material": "white"}],
  "lights": [{"type": "directional", "direction": [0, -1, 0], "intensity": 5}]
})");
    }
    std::string bright(const std::string& args) { return "render " + (dir_ / "bright.json").string() + " " + args; }
};

TEST_F(HdrOutputs, ExrAndPfmKeepALightOfFiveAndPngClampsIt) {
    const fs::path half = dir_ / "h.exr", full = dir_ / "f.exr", pfm = dir_ / "f.pfm", png = dir_ / "p16.png";
    ASSERT_EQ(run_cli(bright("-o " + half.string() + " --float " + pfm.string())).code, 0);
    ASSERT_EQ(run_cli(bright("-o " + full.string() + " --exr-type float")).code, 0);
    ASSERT_EQ(run_cli(bright("-o " + png.string() + " --png-depth 16")).code, 0);
    for (const fs::path& p : {half, full, pfm}) {
        auto img = read_image(p);
        ASSERT_TRUE(img.ok()) << p;
        // The image centre looks straight down at the plane: N.L = 1, colour 5.
        const float* c = img->at(16, 16);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], 5.0f, 1e-3) << p << " channel " << k;
    }
    auto p16 = read_image(png);
    ASSERT_TRUE(p16.ok());
    EXPECT_EQ(p16->at(16, 16)[0], 1.0f);
}

TEST_F(HdrOutputs, DiffComparesTwoHdrExrsOnTheirValues) {
    const fs::path a = dir_ / "a.exr", b = dir_ / "b.exr", c = dir_ / "c.exr";
    ASSERT_EQ(run_cli(bright("-o " + a.string())).code, 0);
    ASSERT_EQ(run_cli(bright("-o " + b.string())).code, 0);
    // +0.1 EV: 5 becomes 5.36, a difference only an unclamped file can show.
    ASSERT_EQ(run_cli(bright("-o " + c.string() + " --exposure 0.1")).code, 0);
    CliRun same = run_cli("diff " + a.string() + " " + b.string() + " --fail 0 --hard-fail 0");
    EXPECT_EQ(same.code, 0) << same.out;
    CliRun brighter = run_cli("diff " + a.string() + " " + c.string() + " --metric");
    EXPECT_NE(brighter.code, 0) << brighter.out;
    EXPECT_NE(brighter.out.find("max abs"), std::string::npos) << brighter.out;
    auto ia = read_image(a), ic = read_image(c);
    ASSERT_TRUE(ia.ok() && ic.ok());
    EXPECT_NEAR(ic->at(16, 16)[0] / ia->at(16, 16)[0], std::exp2(0.1), 2e-3);
}

TEST_F(HdrOutputs, ToneMapBringsTheLightBackBelowOneInEveryFormat) {
    const fs::path exr = dir_ / "t.exr";
    ASSERT_EQ(run_cli(bright("-o " + exr.string() + " --exr-type float --tone-map khr-pbr-neutral")).code, 0);
    auto img = read_image(exr);
    ASSERT_TRUE(img.ok());
    EXPECT_LT(img->at(16, 16)[0], 1.0f);
    EXPECT_GT(img->at(16, 16)[0], 0.98f); // PBR Neutral at 5: 1 - 0.0576 / (5 + 0.24 - 0.76)
}

TEST_F(HdrOutputs, BadExposureAndToneMapAreUsageErrorsNamingTheFlag) {
    const fs::path out = dir_ / "x.png";
    CliRun e = run_cli(bright("-o " + out.string() + " --exposure 40"));
    EXPECT_EQ(e.code, 2) << e.out;
    EXPECT_NE(e.out.find("--exposure"), std::string::npos) << e.out;
    CliRun t = run_cli(bright("-o " + out.string() + " --tone-map filmic"));
    EXPECT_EQ(t.code, 2) << t.out;
    EXPECT_NE(t.out.find("--tone-map"), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("khr-pbr-neutral"), std::string::npos) << t.out;
    EXPECT_FALSE(fs::exists(out));
}

} // namespace
} // namespace glint
