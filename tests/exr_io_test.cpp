// EXR output and input (io/exr_io.h through image_io.h): half and float, unclamped, text
// attributes, tiled and grey files from OpenEXR's own writers, and hostile headers.
#include "io/image_io.h"

#include "test_util.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfTiledRgbaFile.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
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

void put_bytes(const fs::path& p, const std::vector<uint8_t>& b) {
    std::ofstream out(p, std::ios::binary);
    out.write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

// A 5x3 image with values a PNG cannot hold: above 1, negative, large, and a gradient.
ImageF hdr_image() {
    ImageF image(5, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) {
            float* p = image.at(x, y);
            p[0] = 0.1f * float(x) + 0.01f * float(y);
            p[1] = float(x) * 2.5f; // up to 10
            p[2] = y == 1 ? -0.5f : 1000.0f;
            p[3] = float(x) / 4.0f;
        }
    return image;
}

// The float nearest to `v` in half precision, computed here from the format (1 sign, 5 exponent,
// 10 mantissa bits; round to nearest even), independently of OpenEXR.
float to_half_precision(float v) {
    if (v == 0.0f) return v;
    int e = 0;
    std::frexp(v, &e);                    // v = m * 2^e, 0.5 <= |m| < 1
    const int exp = std::max(e - 1, -14); // normal range, or the subnormal step
    const float step = std::ldexp(1.0f, exp - 10);
    return std::nearbyint(v / step) * step;
}

class ExrIo : public ::testing::Test {
protected:
    void SetUp() override { dir_ = test::fresh_test_dir("exr_io."); }
    fs::path dir_;
};

TEST_F(ExrIo, FloatRoundTripIsExactAndUnclamped) {
    const ImageF image = hdr_image();
    ImageWriteOptions o;
    o.exr_type = ExrType::float32;
    ASSERT_TRUE(write_image(dir_ / "f.exr", image, o).ok());
    auto back = read_image(dir_ / "f.exr");
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_EQ(back->width, 5);
    ASSERT_EQ(back->height, 3);
    EXPECT_EQ(back->rgba, image.rgba); // bit for bit, 1000 and -0.5 included
}

TEST_F(ExrIo, HalfRoundsToNearestHalfAndKeepsValuesAboveOne) {
    const ImageF image = hdr_image();
    ASSERT_TRUE(write_image(dir_ / "h.exr", image, ImageWriteOptions{}).ok()); // half by default
    auto back = read_image(dir_ / "h.exr");
    ASSERT_TRUE(back.ok()) << back.error().message;
    for (size_t i = 0; i < image.rgba.size(); ++i)
        EXPECT_EQ(back->rgba[i], to_half_precision(image.rgba[i])) << "value " << i << " = " << image.rgba[i];
    EXPECT_EQ(back->at(4, 0)[1], 10.0f);
    EXPECT_EQ(back->at(0, 0)[2], 1000.0f);
    EXPECT_EQ(back->at(0, 1)[2], -0.5f);
}

TEST_F(ExrIo, HalfFileIsAboutHalfTheFloatFile) {
    ImageF image(64, 64);
    for (size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = float((i * 2654435761u) % 1000) / 997.0f;
    ImageWriteOptions f;
    f.exr_type = ExrType::float32;
    ASSERT_TRUE(write_image(dir_ / "h.exr", image, ImageWriteOptions{}).ok());
    ASSERT_TRUE(write_image(dir_ / "f.exr", image, f).ok());
    EXPECT_LT(fs::file_size(dir_ / "h.exr") * 10, fs::file_size(dir_ / "f.exr") * 7);
}

TEST_F(ExrIo, SameImageGivesSameBytes) {
    ImageWriteOptions o;
    o.text = {{"glint.commit", "abc"}};
    ASSERT_TRUE(write_image(dir_ / "a.exr", hdr_image(), o).ok());
    ASSERT_TRUE(write_image(dir_ / "b.exr", hdr_image(), o).ok());
    EXPECT_EQ(file_bytes(dir_ / "a.exr"), file_bytes(dir_ / "b.exr"));
}

TEST_F(ExrIo, TextIsStoredAsStringAttributes) {
    ImageWriteOptions o;
    o.text = {
        {"Software", "glint test"}, {"glint.options", "render a.json --size 64x64"}, {"glint.device", "caf\xc3\xa9"}};
    ASSERT_TRUE(write_image(dir_ / "t.exr", hdr_image(), o).ok());
    auto text = read_image_text(dir_ / "t.exr");
    ASSERT_TRUE(text.ok()) << text.error().message;
    auto find = [&](const std::string& key) {
        for (const ImageText& t : *text)
            if (t.key == key) return t.value;
        return std::string("<missing>");
    };
    EXPECT_EQ(find("Software"), "glint test");
    EXPECT_EQ(find("glint.options"), "render a.json --size 64x64");
    EXPECT_EQ(find("glint.device"), "caf\xc3\xa9");
}

TEST_F(ExrIo, HeaderGivesTheDataWindowSize) {
    ASSERT_TRUE(write_image(dir_ / "s.exr", hdr_image(), ImageWriteOptions{}).ok());
    auto h = read_image_header(dir_ / "s.exr");
    ASSERT_TRUE(h.ok()) << h.error().message;
    EXPECT_EQ(h->width, 5);
    EXPECT_EQ(h->height, 3);
}

TEST_F(ExrIo, ReadsTiledFilesFromOpenExr) {
    // 37x21 in 16x8 tiles: partial tiles on the right and bottom edges.
    const int w = 37, h = 21;
    std::vector<Imf::Rgba> pixels(size_t(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) pixels[size_t(y) * w + size_t(x)] = Imf::Rgba(float(x), float(y), 0.5f, 1.0f);
    {
        Imf::TiledRgbaOutputFile out((dir_ / "tiled.exr").c_str(), w, h, 16, 8, Imf::ONE_LEVEL);
        out.setFrameBuffer(pixels.data(), 1, size_t(w));
        out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
    }
    auto back = read_image(dir_ / "tiled.exr");
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_EQ(back->width, w);
    ASSERT_EQ(back->height, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float* p = back->at(x, y);
            ASSERT_EQ(p[0], float(x)) << x << "," << y;
            ASSERT_EQ(p[1], float(y)) << x << "," << y;
            ASSERT_EQ(p[2], 0.5f);
            ASSERT_EQ(p[3], 1.0f);
        }
}

TEST_F(ExrIo, GreyFileWithoutAlphaReadsAsOpaqueGrey) {
    const int w = 4, h = 2;
    std::vector<float> y(size_t(w) * h);
    for (size_t i = 0; i < y.size(); ++i) y[i] = 0.25f * float(i);
    {
        Imf::Header header(w, h);
        header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
        Imf::OutputFile out((dir_ / "grey.exr").c_str(), header);
        Imf::FrameBuffer fb;
        fb.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(y.data()), sizeof(float), sizeof(float) * w));
        out.setFrameBuffer(fb);
        out.writePixels(h);
    }
    auto back = read_image(dir_ / "grey.exr");
    ASSERT_TRUE(back.ok()) << back.error().message;
    for (int i = 0; i < w * h; ++i) {
        const float* p = &back->rgba[size_t(i) * 4];
        EXPECT_EQ(p[0], y[size_t(i)]);
        EXPECT_EQ(p[1], y[size_t(i)]);
        EXPECT_EQ(p[2], y[size_t(i)]);
        EXPECT_EQ(p[3], 1.0f);
    }
}

TEST_F(ExrIo, TruncatedFileIsAnInputErrorNamingIt) {
    ASSERT_TRUE(write_image(dir_ / "whole.exr", hdr_image(), ImageWriteOptions{}).ok());
    std::vector<uint8_t> b = file_bytes(dir_ / "whole.exr");
    for (size_t keep : {size_t(3), size_t(20), b.size() / 2, b.size() - 1}) {
        const fs::path cut = dir_ / ("cut" + std::to_string(keep) + ".exr");
        put_bytes(cut, std::vector<uint8_t>(b.begin(), b.begin() + long(keep)));
        auto r = read_image(cut);
        ASSERT_FALSE(r.ok()) << keep;
        EXPECT_EQ(r.error().kind, ErrorKind::input) << keep;
        EXPECT_NE(r.error().message.find(cut.string()), std::string::npos) << r.error().message;
    }
}

TEST_F(ExrIo, HugeDataWindowIsRefusedFromTheHeader) {
    ASSERT_TRUE(write_image(dir_ / "ok.exr", hdr_image(), ImageWriteOptions{}).ok());
    std::vector<uint8_t> b = file_bytes(dir_ / "ok.exr");
    // The dataWindow attribute's value: name, "box2i", size 16, then xmin ymin xmax ymax.
    const std::string key = std::string("dataWindow") + '\0' + "box2i" + '\0';
    auto it = std::search(b.begin(), b.end(), key.begin(), key.end());
    ASSERT_NE(it, b.end());
    const size_t at = size_t(it - b.begin()) + key.size() + 4;
    const int32_t huge[4] = {0, 0, 99999, 99999};
    std::memcpy(&b[at], huge, sizeof huge);
    put_bytes(dir_ / "huge.exr", b);
    auto h = read_image_header(dir_ / "huge.exr");
    ASSERT_FALSE(h.ok());
    EXPECT_NE(h.error().message.find("too large"), std::string::npos) << h.error().message;
    auto r = read_image(dir_ / "huge.exr");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("huge.exr"), std::string::npos) << r.error().message;
}

TEST_F(ExrIo, UnknownExtensionIsRefused) {
    Status s = write_image(dir_ / "a.tiff", hdr_image(), ImageWriteOptions{});
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("supported: .png, .exr, .pfm"), std::string::npos) << s.error().message;
    EXPECT_FALSE(fs::exists(dir_ / "a.tiff"));
}

} // namespace
} // namespace glint
