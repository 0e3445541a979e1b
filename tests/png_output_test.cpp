// PNG output beyond 8-bit RGBA: 16 bits per channel, text chunks, straight alpha from a
// premultiplied render. Files are checked with libpng directly, not only through glint's reader.
#include "io/image_io.h"

#include "test_util.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace glint {
namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> file_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// IHDR's bit depth and colour type, from the bytes (signature, length, "IHDR", w, h, depth, type).
std::pair<int, int> depth_and_type(const std::vector<uint8_t>& b) { return {b.at(24), b.at(25)}; }

// The text chunks as libpng reads them.
std::vector<std::pair<std::string, std::string>> libpng_text(const fs::path& path) {
    std::vector<std::pair<std::string, std::string>> out;
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return out;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        std::fclose(f);
        return {};
    }
    png_init_io(png, f);
    png_read_info(png, info);
    png_textp text = nullptr;
    int n = png_get_text(png, info, &text, nullptr);
    for (int i = 0; i < n; ++i) out.emplace_back(text[i].key, std::string(text[i].text)); // iTXt leaves text_length 0
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(f);
    return out;
}

class PngOutput : public ::testing::Test {
protected:
    void SetUp() override { dir_ = test::fresh_test_dir("png_output."); }
    fs::path dir_;
};

TEST_F(PngOutput, SixteenBitKeepsWhatEightBitRoundsAway) {
    // 1000 levels between 0 and 1: 8 bits keep 256 of them, 16 bits all.
    ImageF image(1000, 1);
    for (int x = 0; x < 1000; ++x) {
        float* p = image.at(x, 0);
        p[0] = p[1] = p[2] = float(x) / 999.0f;
        p[3] = 1.0f;
    }
    ImageWriteOptions o;
    o.png_depth = 16;
    ASSERT_TRUE(write_image(dir_ / "ramp16.png", image, o).ok());
    EXPECT_EQ(depth_and_type(file_bytes(dir_ / "ramp16.png")), std::make_pair(16, 6)); // 16-bit RGBA
    auto back = read_image(dir_ / "ramp16.png");
    ASSERT_TRUE(back.ok()) << back.error().message;
    for (int x = 0; x < 1000; ++x) {
        const float want = float(std::lround(double(image.at(x, 0)[0]) * 65535.0)) / 65535.0f;
        ASSERT_EQ(back->at(x, 0)[0], want) << x;
        ASSERT_LE(std::abs(back->at(x, 0)[0] - image.at(x, 0)[0]), 0.5f / 65535.0f + 1e-7f) << x;
    }
}

TEST_F(PngOutput, SixteenBitClampsAndEncodesSrgbWhenAsked) {
    ImageF image(3, 1);
    const float v[3] = {-1.0f, 0.5f, 7.0f};
    for (int x = 0; x < 3; ++x) {
        float* p = image.at(x, 0);
        p[0] = p[1] = p[2] = v[x];
        p[3] = 0.5f;
    }
    ImageWriteOptions o;
    o.png_depth = 16;
    o.srgb = true;
    ASSERT_TRUE(write_image(dir_ / "s.png", image, o).ok());
    auto back = read_image(dir_ / "s.png");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->at(0, 0)[0], 0.0f);
    EXPECT_EQ(back->at(2, 0)[0], 1.0f);
    // sRGB of 0.5 is 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357; alpha stays linear.
    EXPECT_NEAR(back->at(1, 0)[0], 0.735357f, 1.0f / 65535.0f);
    EXPECT_EQ(back->at(1, 0)[3], float(std::lround(0.5 * 65535.0)) / 65535.0f);
}

TEST_F(PngOutput, SixteenBitIsDeterministic) {
    ImageF image(32, 32);
    for (size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = float(i % 97) / 96.0f;
    ImageWriteOptions o;
    o.png_depth = 16;
    ASSERT_TRUE(write_image(dir_ / "a.png", image, o).ok());
    ASSERT_TRUE(write_image(dir_ / "b.png", image, o).ok());
    EXPECT_EQ(file_bytes(dir_ / "a.png"), file_bytes(dir_ / "b.png"));
}

TEST_F(PngOutput, TextChunksAreWrittenAndReadBack) {
    ImageWriteOptions o;
    o.text = {{"Software", "glint 1.2.3"},
              {"glint.options", "render 'a b.json' --size 8x8"},
              {"glint.device", "Caf\xc3\xa9 GPU"}}; // UTF-8: an iTXt chunk
    ASSERT_TRUE(write_image(dir_ / "t.png", ImageF(4, 4), o).ok());
    const auto by_libpng = libpng_text(dir_ / "t.png");
    ASSERT_EQ(by_libpng.size(), 3u);
    EXPECT_EQ(by_libpng[0], std::make_pair(std::string("Software"), std::string("glint 1.2.3")));
    EXPECT_EQ(by_libpng[1].second, "render 'a b.json' --size 8x8");
    EXPECT_EQ(by_libpng[2].second, "Caf\xc3\xa9 GPU");
    auto ours = read_image_text(dir_ / "t.png");
    ASSERT_TRUE(ours.ok()) << ours.error().message;
    ASSERT_EQ(ours->size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_EQ((*ours)[i].key, by_libpng[i].first);
        EXPECT_EQ((*ours)[i].value, by_libpng[i].second);
    }
}

TEST_F(PngOutput, TextKeysMustBePngKeywords) {
    for (const std::string& key : {std::string(""), std::string(" lead"), std::string("a  b"), std::string(80, 'k')}) {
        ImageWriteOptions o;
        o.text = {{key, "v"}};
        Status s = write_image(dir_ / "k.png", ImageF(2, 2), o);
        EXPECT_FALSE(s.ok()) << "'" << key << "'";
    }
    EXPECT_FALSE(fs::exists(dir_ / "k.png"));
}

TEST_F(PngOutput, PremultipliedColourIsStoredAsStraightAlpha) {
    ImageF image(3, 1);
    const float px[3][4] = {{0.4f, 0.2f, 0.1f, 0.5f}, {0.0f, 0.0f, 0.0f, 0.0f}, {0.3f, 0.6f, 0.9f, 1.0f}};
    for (int x = 0; x < 3; ++x)
        for (int c = 0; c < 4; ++c) image.at(x, 0)[c] = px[x][c];
    ImageWriteOptions o;
    o.premultiplied = true;
    ASSERT_TRUE(write_image(dir_ / "p.png", image, o).ok());
    auto back = read_image(dir_ / "p.png");
    ASSERT_TRUE(back.ok()) << back.error().message;
    // (0.4, 0.2, 0.1) at alpha 0.5 is (0.8, 0.4, 0.2) unpremultiplied: 204, 102, 51 of 255.
    EXPECT_EQ(back->at(0, 0)[0], 204.0f / 255.0f);
    EXPECT_EQ(back->at(0, 0)[1], 102.0f / 255.0f);
    EXPECT_EQ(back->at(0, 0)[2], 51.0f / 255.0f);
    EXPECT_EQ(back->at(0, 0)[3], 128.0f / 255.0f);
    EXPECT_EQ(back->at(1, 0)[3], 0.0f);
    EXPECT_EQ(back->at(2, 0)[1], 153.0f / 255.0f); // opaque: unchanged
    // EXR keeps premultiplied colour, as EXR expects.
    o.exr_type = ExrType::float32;
    ASSERT_TRUE(write_image(dir_ / "p.exr", image, o).ok());
    auto exr = read_image(dir_ / "p.exr");
    ASSERT_TRUE(exr.ok()) << exr.error().message;
    EXPECT_EQ(exr->rgba, image.rgba);
}

} // namespace
} // namespace glint
