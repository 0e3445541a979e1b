// Provenance: the SHA-256 that names the scene, the text a render stores in its PNG/EXR, and
// glint diff printing it on a mismatch. Renders stay byte-identical with it.
#include "io/image_io.h"
#include "io/sha256.h"

#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

namespace glint {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::run_cli;

std::vector<uint8_t> file_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::map<std::string, std::string> text_of(const fs::path& p) {
    std::map<std::string, std::string> m;
    auto t = read_image_text(p);
    EXPECT_TRUE(t.ok()) << (t ? "" : t.error().message);
    if (t)
        for (const ImageText& e : *t) m[e.key] = e.value;
    return m;
}

// FIPS 180-2 appendix B's examples, and one message that needs a second padding block.
TEST(Sha256, MatchesThePublishedExamples) {
    EXPECT_EQ(sha256_hex("abc", 3), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256_hex("", 0), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    const std::string two = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"; // 56 bytes
    EXPECT_EQ(sha256_hex(two.data(), two.size()), "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    const std::string million(1000000, 'a');
    EXPECT_EQ(sha256_hex(million.data(), million.size()),
              "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, AgreesWithSha256sumOnEveryLengthAroundABlock) {
    const fs::path dir = test::fresh_test_dir("provenance.");
    for (size_t n :
         {size_t(54), size_t(55), size_t(56), size_t(63), size_t(64), size_t(65), size_t(119), size_t(128)}) {
        std::string s;
        for (size_t i = 0; i < n; ++i) s += char('a' + i % 26);
        const fs::path f = dir / ("m" + std::to_string(n));
        std::ofstream(f, std::ios::binary) << s;
        CliRun r = test::run_command("sha256sum " + f.string());
        ASSERT_EQ(r.code, 0);
        EXPECT_EQ(r.out.substr(0, 64), sha256_hex(s.data(), s.size())) << n;
    }
}

class ProvenanceCli : public ::testing::Test {
protected:
    void SetUp() override { dir_ = test::fresh_test_dir("provenance."); }
    fs::path dir_;
    const std::string scene_ = test::source_path("scenes/lecture/sphere_shading.json");
};

TEST_F(ProvenanceCli, RenderRecordsWhatMadeItAndStaysByteIdentical) {
    const fs::path a = dir_ / "a.png", b = dir_ / "b.png";
    ASSERT_EQ(run_cli("render " + scene_ + " -o " + a.string() + " --size 48x48 --shading gouraud -q").code, 0);
    ASSERT_EQ(run_cli("render " + scene_ + " --size 48x48 --shading gouraud -o " + b.string()).code, 0);
    EXPECT_EQ(file_bytes(a), file_bytes(b)); // output names and -q are not part of the record

    auto t = text_of(a);
    EXPECT_EQ(t["Software"], std::string("glint ") + GLINT_VERSION);
    ASSERT_TRUE(t.count("glint.commit"));
    const std::string commit = t["glint.commit"];
    EXPECT_TRUE(commit == "unknown" || (commit.size() >= 40 && commit.find_first_not_of("0123456789abcdef") >= 40))
        << commit;
    EXPECT_NE(t["glint.device"].find("llvmpipe"), std::string::npos) << t["glint.device"];
    EXPECT_NE(t["glint.driver"].find("Mesa"), std::string::npos) << t["glint.driver"];
    EXPECT_EQ(t["glint.options"], "render " + scene_ + " --size 48x48 --shading gouraud");
    EXPECT_EQ(t["glint.scene"], scene_);
    CliRun sum = test::run_command("sha256sum " + scene_);
    ASSERT_EQ(sum.code, 0);
    EXPECT_EQ(t["glint.scene-sha256"], sum.out.substr(0, 64));
}

TEST_F(ProvenanceCli, ExrCarriesTheSameRecord) {
    const fs::path png = dir_ / "a.png", exr = dir_ / "a.exr";
    ASSERT_EQ(run_cli("render " + scene_ + " -o " + png.string() + " --float " + exr.string() + " --size 32x32").code,
              0);
    auto p = text_of(png), e = text_of(exr);
    for (const char* key : {"Software", "glint.commit", "glint.device", "glint.driver", "glint.options", "glint.scene",
                            "glint.scene-sha256"})
        EXPECT_EQ(p[key], e[key]) << key;
}

TEST_F(ProvenanceCli, DiffPrintsBothRecordsOnAMismatch) {
    const fs::path a = dir_ / "flat.png", b = dir_ / "phong.png";
    ASSERT_EQ(run_cli("render " + scene_ + " -o " + a.string() + " --size 40x40 --shading flat").code, 0);
    ASSERT_EQ(run_cli("render " + scene_ + " -o " + b.string() + " --size 40x40 --shading phong").code, 0);
    CliRun r = run_cli("diff " + a.string() + " " + b.string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("expected glint.options: render " + scene_ + " --size 40x40 --shading flat"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("actual glint.options: render " + scene_ + " --size 40x40 --shading phong"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("expected glint.commit: "), std::string::npos) << r.out;
    // A pass prints no record.
    CliRun same = run_cli("diff " + a.string() + " " + a.string());
    EXPECT_EQ(same.code, 0);
    EXPECT_EQ(same.out.find("glint.options"), std::string::npos) << same.out;
}

TEST_F(ProvenanceCli, DiffSaysWhenAnImageHasNoRecord) {
    ImageF plain(40, 40);
    for (size_t i = 3; i < plain.rgba.size(); i += 4) plain.rgba[i] = 1.0f; // opaque black
    ASSERT_TRUE(write_image(dir_ / "plain.png", plain).ok());
    ASSERT_EQ(run_cli("render " + scene_ + " -o " + (dir_ / "r.png").string() + " --size 40x40").code, 0);
    CliRun r = run_cli("diff " + (dir_ / "plain.png").string() + " " + (dir_ / "r.png").string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("expected: no provenance recorded in " + (dir_ / "plain.png").string()), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("actual glint.scene: " + scene_), std::string::npos) << r.out;
}

} // namespace
} // namespace glint
