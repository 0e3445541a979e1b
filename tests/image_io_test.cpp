// Image conversions and image files: PNG/PFM round trips, layouts a PNG reader must expand,
// hostile input (truncated, garbage, absurd sizes) and the atomic write.
//
// Expected values are worked out by hand in the comments next to them, never taken from a run.

#include <glint/image.h>

#include "io/image_io.h"

#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace glint;

namespace {

std::vector<uint8_t> read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& path, const std::vector<uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

void write_text(const fs::path& path, const std::string& text) {
    write_bytes(path, std::vector<uint8_t>(text.begin(), text.end()));
}

// A PNG written with libpng directly, so the reader is tested against files it did not write.
struct RawPng {
    int width = 0;
    int height = 0;
    int bit_depth = 8;
    int color_type = PNG_COLOR_TYPE_RGBA;
    std::vector<uint8_t> rows; // packed as PNG stores them (16-bit big-endian), top row first
    std::vector<png_color> palette;
    std::vector<uint8_t> trns; // palette alpha
    bool header_only = false;  // stop after IHDR: a file that is cut short on purpose
};

bool write_raw_png(const fs::path& path, const RawPng& raw) {
    FILE* fp = std::fopen(path.c_str(), "wb");
    if (!fp) return false;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        std::fclose(fp);
        return false;
    }
    png_init_io(png, fp);
    png_set_IHDR(png, info, png_uint_32(raw.width), png_uint_32(raw.height), raw.bit_depth, raw.color_type,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (!raw.palette.empty()) png_set_PLTE(png, info, raw.palette.data(), int(raw.palette.size()));
    if (!raw.trns.empty()) png_set_tRNS(png, info, raw.trns.data(), int(raw.trns.size()), nullptr);
    png_write_info(png, info);
    if (!raw.header_only) {
        const size_t stride = raw.rows.size() / size_t(raw.height);
        for (int y = 0; y < raw.height; ++y) png_write_row(png, raw.rows.data() + size_t(y) * stride);
        png_write_end(png, nullptr);
    }
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    return true;
}

bool contains(const std::string& haystack, const std::string& needle) {
    return haystack.find(needle) != std::string::npos;
}

class ImageIo : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::path(::testing::TempDir()) / ("glint_image_io_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Names of everything in the test directory, to show that no temporary is left behind.
    std::vector<std::string> listing() const {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

    // read_image must fail with an input error that names the file.
    void expect_input_error(const fs::path& path, const std::string& also = {}) {
        Result<ImageF> r = read_image(path);
        ASSERT_FALSE(r.ok()) << path;
        EXPECT_EQ(r.error().kind, ErrorKind::input) << r.error().message;
        EXPECT_TRUE(contains(r.error().message, path.string())) << r.error().message;
        if (!also.empty()) {
            EXPECT_TRUE(contains(r.error().message, also)) << r.error().message;
        }
    }

    fs::path dir_;
};

ImageF single_pixel(float r, float g, float b, float a) {
    ImageF image(1, 1);
    float* px = image.at(0, 0);
    px[0] = r;
    px[1] = g;
    px[2] = b;
    px[3] = a;
    return image;
}

uint8_t to8(float v, bool srgb = false) { return to_image8(single_pixel(v, v, v, 1.0f), srgb).rgba[0]; }

} // namespace

// ---- conversions -------------------------------------------------------------------------------

TEST(ImageConvert, to_image8RoundsToNearestWithTiesUp) {
    EXPECT_EQ(to8(0.0f), 0);
    EXPECT_EQ(to8(1.0f), 255); // 255 + 0.5 = 255.5 -> 255
    EXPECT_EQ(to8(0.5f), 128); // 127.5 + 0.5 = 128 exactly: the tie goes up
    EXPECT_EQ(to8(0.25f), 64); // 63.75 + 0.5 = 64.25 -> 64
    EXPECT_EQ(to8(0.2f), 51);  // 0.2f = 0.2000000030, *255 = 51.0000008 -> 51
    EXPECT_EQ(to8(0.1f), 26);  // 0.1f = 0.1000000015, *255 = 25.5000004 -> above the tie -> 26
}

TEST(ImageConvert, to_image8HalfStepBoundaries) {
    // b is the float nearest k+0.5 over 255; its neighbours lie strictly on either side of the
    // exact boundary, so they must round to k and k+1.
    const float low = 0.5f / 255.0f;
    EXPECT_EQ(to8(std::nextafter(low, 0.0f)), 0);
    EXPECT_EQ(to8(std::nextafter(low, 1.0f)), 1);
    const float high = 254.5f / 255.0f;
    EXPECT_EQ(to8(std::nextafter(high, 0.0f)), 254);
    EXPECT_EQ(to8(std::nextafter(high, 1.0f)), 255);
    const float mid = 100.5f / 255.0f;
    EXPECT_EQ(to8(std::nextafter(mid, 0.0f)), 100);
    EXPECT_EQ(to8(std::nextafter(mid, 1.0f)), 101);
}

TEST(ImageConvert, to_image8ClampsAndMapsNanToZero) {
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(to8(-0.5f), 0);
    EXPECT_EQ(to8(-inf), 0);
    EXPECT_EQ(to8(1.5f), 255);
    EXPECT_EQ(to8(inf), 255);
    // Documented choice: NaN becomes 0 (what a GPU UNORM store gives), never undefined.
    EXPECT_EQ(to8(std::nanf("")), 0);
    EXPECT_EQ(to8(std::nanf(""), /*srgb=*/true), 0);
    // Alpha is clamped the same way.
    const Image8 a = to_image8(single_pixel(0, 0, 0, std::nanf("")));
    EXPECT_EQ(a.rgba[3], 0);
    EXPECT_EQ(to_image8(single_pixel(0, 0, 0, 7.0f)).rgba[3], 255);
    EXPECT_EQ(to_image8(single_pixel(0, 0, 0, -7.0f)).rgba[3], 0);
}

TEST(ImageConvert, to_image8SrgbEncodesColourButNotAlpha) {
    // linear 0.5 -> 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357; *255 = 187.516 -> 188.
    // alpha 0.5 stays linear: 128.
    const Image8 out = to_image8(single_pixel(0.5f, 0.2f, 0.001f, 0.5f), /*srgb=*/true);
    EXPECT_EQ(out.rgba[0], 188);
    // linear 0.2 -> 1.055 * 0.2^(1/2.4) - 0.055 = 0.484529; *255 = 123.555 -> 124.
    EXPECT_EQ(out.rgba[1], 124);
    // linear 0.001 is on the linear segment: 12.92 * 0.001 = 0.01292; *255 = 3.2946 -> 3.
    EXPECT_EQ(out.rgba[2], 3);
    EXPECT_EQ(out.rgba[3], 128);
    EXPECT_EQ(to8(1.0f, true), 255);
    EXPECT_EQ(to8(0.0f, true), 0);
    EXPECT_EQ(to8(3.0f, true), 255); // clamped before encoding
}

TEST(ImageConvert, to_image8KeepsLayoutAndSize) {
    ImageF image(3, 2);
    image.at(2, 1)[0] = 1.0f; // last pixel, red
    const Image8 out = to_image8(image);
    EXPECT_EQ(out.width, 3);
    EXPECT_EQ(out.height, 2);
    ASSERT_EQ(out.rgba.size(), 24u);
    EXPECT_EQ(out.rgba[20], 255);
    EXPECT_EQ(out.rgba[0], 0);
}

TEST(ImageConvert, to_imagefDividesBy255) {
    Image8 image(2, 1);
    const uint8_t values[8] = {0, 51, 128, 255, 102, 204, 1, 254};
    std::copy(values, values + 8, image.rgba.begin());
    const ImageF out = to_imagef(image);
    ASSERT_EQ(out.rgba.size(), 8u);
    EXPECT_EQ(out.rgba[0], 0.0f);
    EXPECT_NEAR(out.rgba[1], 0.2f, 1e-7f);       // 51/255 = 0.2
    EXPECT_NEAR(out.rgba[2], 0.5019608f, 1e-7f); // 128/255 = 0.50196078
    EXPECT_EQ(out.rgba[3], 1.0f);
    EXPECT_NEAR(out.rgba[4], 0.4f, 1e-7f); // 102/255 = 0.4
    EXPECT_NEAR(out.rgba[5], 0.8f, 1e-7f); // 204/255 = 0.8
    // And back: every 8-bit value survives to_imagef -> to_image8 unchanged.
    Image8 all(256, 1);
    for (int i = 0; i < 256; ++i) all.at(i, 0)[0] = all.at(i, 0)[1] = all.at(i, 0)[2] = all.at(i, 0)[3] = uint8_t(i);
    EXPECT_EQ(to_image8(to_imagef(all)).rgba, all.rgba);
}

TEST(ImageConvert, srgbCurveMatchesTheStandard) {
    EXPECT_NEAR(srgb_encode(0.5f), 0.735357f, 1e-6f);  // 1.055 * 0.5^(1/2.4) - 0.055
    EXPECT_NEAR(srgb_encode(0.18f), 0.461356f, 1e-6f); // 1.055 * 0.18^(1/2.4) - 0.055
    EXPECT_NEAR(srgb_decode(0.5f), 0.214041f, 1e-6f);  // ((0.5 + 0.055) / 1.055)^2.4
    EXPECT_EQ(srgb_encode(0.0f), 0.0f);
    EXPECT_NEAR(srgb_encode(1.0f), 1.0f, 1e-7f);
    EXPECT_NEAR(srgb_decode(1.0f), 1.0f, 1e-7f);
    // Linear segments.
    EXPECT_NEAR(srgb_encode(0.002f), 0.02584f, 1e-7f);   // 12.92 * 0.002
    EXPECT_NEAR(srgb_decode(0.02f), 0.00154799f, 1e-8f); // 0.02 / 12.92
    // The two pieces meet at the threshold: 12.92 * 0.0031308 = 0.0404499.
    EXPECT_NEAR(srgb_encode(0.0031308f), 0.0404499f, 1e-6f);
    EXPECT_NEAR(srgb_encode(0.0031309f), 0.0404512f, 1e-6f); // just into the power segment
    for (float x : {0.0f, 0.001f, 0.01f, 0.1f, 0.3f, 0.7f, 0.99f, 1.0f})
        EXPECT_NEAR(srgb_decode(srgb_encode(x)), x, 1e-6f) << x;
}

// ---- PNG ---------------------------------------------------------------------------------------

TEST_F(ImageIo, pngRoundTripIsExactAndTopRowFirst) {
    Image8 image(17, 5); // odd width: no accidental row alignment
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 4; ++c) image.at(x, y)[c] = uint8_t((x * 37 + y * 101 + c * 59) & 0xff);
    image.at(0, 0)[0] = 255; // top-left marker: must come back at (0, 0)
    image.at(0, 4)[0] = 0;
    const fs::path path = dir_ / "round.png";
    ASSERT_TRUE(write_png(path, image).ok());
    Result<ImageF> back = read_image(path);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->width, 17);
    EXPECT_EQ(back->height, 5);
    EXPECT_EQ(back->at(0, 0)[0], 1.0f);
    EXPECT_EQ(back->at(0, 4)[0], 0.0f);
    EXPECT_EQ(to_image8(*back).rgba, image.rgba);
    EXPECT_EQ(listing(), std::vector<std::string>{"round.png"});
}

TEST_F(ImageIo, pngBytesAreReproducibleAndLevelIsHonoured) {
    Image8 image(32, 32);
    for (size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = uint8_t(i * 7 / 3);
    ASSERT_TRUE(write_png(dir_ / "a.png", image).ok());
    ASSERT_TRUE(write_png(dir_ / "b.png", image).ok());
    EXPECT_EQ(read_bytes(dir_ / "a.png"), read_bytes(dir_ / "b.png"));
    for (int level : {0, 9}) {
        const fs::path path = dir_ / ("level" + std::to_string(level) + ".png");
        ASSERT_TRUE(write_png(path, image, level).ok());
        Result<ImageF> back = read_image(path);
        ASSERT_TRUE(back.ok()) << back.error().message;
        EXPECT_EQ(to_image8(*back).rgba, image.rgba);
    }
    // Level 0 stores: at least the 4096 raw bytes; level 9 compresses this ramp well below it.
    EXPECT_GT(fs::file_size(dir_ / "level0.png"), 4096u);
    EXPECT_LT(fs::file_size(dir_ / "level9.png"), fs::file_size(dir_ / "level0.png"));
    Status bad = write_png(dir_ / "bad.png", image, 10);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().kind, ErrorKind::input);
}

TEST_F(ImageIo, pngWriteRejectsEmptyImage) {
    Status s = write_png(dir_ / "empty.png", Image8());
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::input);
    EXPECT_TRUE(contains(s.error().message, (dir_ / "empty.png").string()));
    EXPECT_TRUE(listing().empty());
}

TEST_F(ImageIo, png16BitScalesBy65535) {
    RawPng raw;
    raw.width = 2;
    raw.height = 1;
    raw.bit_depth = 16;
    raw.color_type = PNG_COLOR_TYPE_RGBA;
    // Pixel 0: 65535, 0, 32768, 0x1234; pixel 1: 1, 65534, 257, 65535 (big-endian in the file).
    raw.rows = {0xff, 0xff, 0x00, 0x00, 0x80, 0x00, 0x12, 0x34, 0x00, 0x01, 0xff, 0xfe, 0x01, 0x01, 0xff, 0xff};
    const fs::path path = dir_ / "deep.png";
    ASSERT_TRUE(write_raw_png(path, raw));
    Result<ImageF> img = read_image(path);
    ASSERT_TRUE(img.ok()) << img.error().message;
    const float* p0 = img->at(0, 0);
    const float* p1 = img->at(1, 0);
    EXPECT_EQ(p0[0], 1.0f);
    EXPECT_EQ(p0[1], 0.0f);
    EXPECT_NEAR(p0[2], 0.50000763f, 1e-7f);    // 32768 / 65535 = 0.500007630
    EXPECT_NEAR(p0[3], 0.07110704f, 1e-7f);    // 4660 / 65535 = 0.071107042
    EXPECT_NEAR(p1[0], 1.5259022e-5f, 1e-11f); // 1 / 65535: not truncated to 8 bits (would be 0)
    EXPECT_NEAR(p1[1], 0.99998474f, 1e-7f);    // 65534 / 65535
    EXPECT_NEAR(p1[2], 0.00392157f, 1e-8f);    // 257 / 65535 = 1/255
    EXPECT_EQ(p1[3], 1.0f);
}

TEST_F(ImageIo, png16BitGrayExpandsToOpaqueRgba) {
    RawPng raw;
    raw.width = 1;
    raw.height = 1;
    raw.bit_depth = 16;
    raw.color_type = PNG_COLOR_TYPE_GRAY;
    raw.rows = {0x80, 0x00}; // 32768
    const fs::path path = dir_ / "gray16.png";
    ASSERT_TRUE(write_raw_png(path, raw));
    Result<ImageF> img = read_image(path);
    ASSERT_TRUE(img.ok()) << img.error().message;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(img->at(0, 0)[c], 0.50000763f, 1e-7f);
    EXPECT_EQ(img->at(0, 0)[3], 1.0f); // alpha added as 65535
}

TEST_F(ImageIo, pngGrayAndGrayAlphaExpandToRgba) {
    RawPng gray;
    gray.width = 3;
    gray.height = 1;
    gray.color_type = PNG_COLOR_TYPE_GRAY;
    gray.rows = {0, 51, 255};
    ASSERT_TRUE(write_raw_png(dir_ / "gray.png", gray));
    Result<ImageF> g = read_image(dir_ / "gray.png");
    ASSERT_TRUE(g.ok()) << g.error().message;
    ASSERT_EQ(g->width, 3);
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(g->at(0, 0)[c], 0.0f);
        EXPECT_NEAR(g->at(1, 0)[c], 0.2f, 1e-7f); // 51/255
        EXPECT_EQ(g->at(2, 0)[c], 1.0f);
    }
    for (int x = 0; x < 3; ++x) EXPECT_EQ(g->at(x, 0)[3], 1.0f);

    RawPng ga;
    ga.width = 1;
    ga.height = 1;
    ga.color_type = PNG_COLOR_TYPE_GRAY_ALPHA;
    ga.rows = {102, 204};
    ASSERT_TRUE(write_raw_png(dir_ / "ga.png", ga));
    Result<ImageF> a = read_image(dir_ / "ga.png");
    ASSERT_TRUE(a.ok()) << a.error().message;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a->at(0, 0)[c], 0.4f, 1e-7f); // 102/255
    EXPECT_NEAR(a->at(0, 0)[3], 0.8f, 1e-7f);                             // 204/255

    // 1-bit gray: 0b10000000 -> white, black (expanded to 8 bits, 1 -> 255).
    RawPng bits;
    bits.width = 2;
    bits.height = 1;
    bits.bit_depth = 1;
    bits.color_type = PNG_COLOR_TYPE_GRAY;
    bits.rows = {0x80};
    ASSERT_TRUE(write_raw_png(dir_ / "bits.png", bits));
    Result<ImageF> b = read_image(dir_ / "bits.png");
    ASSERT_TRUE(b.ok()) << b.error().message;
    EXPECT_EQ(b->at(0, 0)[0], 1.0f);
    EXPECT_EQ(b->at(1, 0)[0], 0.0f);
    EXPECT_EQ(b->at(1, 0)[3], 1.0f);
}

TEST_F(ImageIo, pngPaletteExpandsToRgbaWithTransparency) {
    RawPng raw;
    raw.width = 3;
    raw.height = 1;
    raw.color_type = PNG_COLOR_TYPE_PALETTE;
    raw.palette = {{255, 0, 0}, {0, 51, 255}, {10, 20, 30}};
    raw.trns = {128}; // entry 0 is half transparent; the others are opaque
    raw.rows = {1, 0, 2};
    ASSERT_TRUE(write_raw_png(dir_ / "pal.png", raw));
    Result<ImageF> img = read_image(dir_ / "pal.png");
    ASSERT_TRUE(img.ok()) << img.error().message;
    const Image8 px = to_image8(*img);
    const std::vector<uint8_t> expected = {0, 51, 255, 255, 255, 0, 0, 128, 10, 20, 30, 255};
    EXPECT_EQ(px.rgba, expected);

    // Without tRNS every entry is opaque.
    raw.trns.clear();
    ASSERT_TRUE(write_raw_png(dir_ / "pal_opaque.png", raw));
    Result<ImageF> opaque = read_image(dir_ / "pal_opaque.png");
    ASSERT_TRUE(opaque.ok()) << opaque.error().message;
    EXPECT_EQ(opaque->at(1, 0)[0], 1.0f);
    EXPECT_EQ(opaque->at(1, 0)[3], 1.0f);
}

TEST_F(ImageIo, pngTruncatedOrCorruptGivesErrorNamingFile) {
    Image8 image(64, 64);
    uint32_t state = 12345; // xorshift32: incompressible noise, so IDAT is long
    for (uint8_t& v : image.rgba) {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        v = uint8_t(state >> 24);
    }
    ASSERT_TRUE(write_png(dir_ / "whole.png", image).ok());
    const std::vector<uint8_t> whole = read_bytes(dir_ / "whole.png");
    ASSERT_GT(whole.size(), 16000u); // 64*64*4 random bytes do not compress

    // Cut at several points: inside the signature's follow-up, inside IHDR, inside IDAT, and
    // just before IEND's end.
    for (size_t cut : {size_t(8), size_t(20), size_t(40), whole.size() / 2, whole.size() - 4}) {
        const fs::path path = dir_ / ("cut" + std::to_string(cut) + ".png");
        write_bytes(path, std::vector<uint8_t>(whole.begin(), whole.begin() + long(cut)));
        expect_input_error(path);
    }
    // A flipped byte inside the image data fails the chunk CRC.
    std::vector<uint8_t> flipped = whole;
    flipped[whole.size() / 2] ^= 0x55;
    write_bytes(dir_ / "flipped.png", flipped);
    expect_input_error(dir_ / "flipped.png");
}

TEST_F(ImageIo, pngHugeDimensionsRejectedBeforeAllocating) {
    // Only the header: a reader that allocated first would try for gigabytes; it must stop at
    // the size check and say so.
    RawPng wide;
    wide.width = 40000; // over 32768 per side
    wide.height = 1;
    wide.header_only = true;
    ASSERT_TRUE(write_raw_png(dir_ / "wide.png", wide));
    expect_input_error(dir_ / "wide.png", "too large");

    RawPng many;
    many.width = 20000; // each side allowed, but 4e8 pixels > 2^28
    many.height = 20000;
    many.header_only = true;
    ASSERT_TRUE(write_raw_png(dir_ / "many.png", many));
    expect_input_error(dir_ / "many.png", "too large");
}

TEST_F(ImageIo, garbageAndMissingFilesGiveErrors) {
    std::vector<uint8_t> garbage(1000);
    for (size_t i = 0; i < garbage.size(); ++i) garbage[i] = uint8_t(i * 131 + 7);
    write_bytes(dir_ / "garbage.png", garbage);
    expect_input_error(dir_ / "garbage.png", "unsupported image format");

    write_bytes(dir_ / "empty.pfm", {});
    expect_input_error(dir_ / "empty.pfm");

    // A PNG signature followed by junk.
    std::vector<uint8_t> sig = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    sig.insert(sig.end(), garbage.begin(), garbage.end());
    write_bytes(dir_ / "sig.png", sig);
    expect_input_error(dir_ / "sig.png");

    // A missing file is a bad path from the user: an input error with the OS reason.
    expect_input_error(dir_ / "missing.png", "No such file or directory");
}

// ---- PFM ---------------------------------------------------------------------------------------

TEST_F(ImageIo, pfmRoundTripIsExact) {
    ImageF image(3, 2);
    const float values[18] = {0.0f,
                              -1.5f,
                              1e30f,
                              -3.5e20f,
                              0.1f,
                              65504.0f,
                              1e-40f,
                              /* denormal */ 2.0f,
                              -0.0f,
                              123456.789f,
                              1.0f,
                              0.5f,
                              std::numeric_limits<float>::infinity(),
                              7.0f,
                              -7.0f,
                              3.25f,
                              std::numeric_limits<float>::max(),
                              std::numeric_limits<float>::lowest()};
    int k = 0;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) {
            for (int c = 0; c < 3; ++c) image.at(x, y)[c] = values[k++];
            image.at(x, y)[3] = 0.25f; // dropped by PFM
        }
    const fs::path path = dir_ / "round.pfm";
    ASSERT_TRUE(write_pfm(path, image).ok());
    Result<ImageF> back = read_image(path);
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_EQ(back->width, 3);
    ASSERT_EQ(back->height, 2);
    k = 0;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) {
            for (int c = 0; c < 3; ++c, ++k) {
                // Bitwise: -0.0 and the denormal must survive too.
                uint32_t want, got;
                std::memcpy(&want, &values[k], 4);
                std::memcpy(&got, &back->at(x, y)[c], 4);
                EXPECT_EQ(got, want) << x << "," << y << "," << c;
            }
            EXPECT_EQ(back->at(x, y)[3], 1.0f);
        }
    EXPECT_EQ(listing(), std::vector<std::string>{"round.pfm"});
}

TEST_F(ImageIo, pfmStoresBottomRowFirstLittleEndian) {
    ImageF image(1, 2);
    image.at(0, 0)[0] = 1.0f; // top row
    image.at(0, 1)[0] = 2.0f; // bottom row
    ASSERT_TRUE(write_pfm(dir_ / "rows.pfm", image).ok());
    const std::vector<uint8_t> bytes = read_bytes(dir_ / "rows.pfm");
    ASSERT_GE(bytes.size(), 24u);
    ASSERT_EQ(std::string(bytes.begin(), bytes.begin() + 3), "PF\n");
    // The payload is the last 2 pixels * 3 floats * 4 bytes = 24 bytes.
    const uint8_t* payload = bytes.data() + bytes.size() - 24;
    // 2.0f = 0x40000000, little-endian 00 00 00 40: the bottom row comes first.
    const uint8_t two[4] = {0x00, 0x00, 0x00, 0x40};
    EXPECT_EQ(std::memcmp(payload, two, 4), 0);
    // 1.0f = 0x3F800000, little-endian 00 00 80 3F: the top row follows, 12 bytes on.
    const uint8_t one[4] = {0x00, 0x00, 0x80, 0x3f};
    EXPECT_EQ(std::memcmp(payload + 12, one, 4), 0);
    // The header's scale is negative (little-endian).
    const std::string header(bytes.begin(), bytes.end() - 24);
    EXPECT_TRUE(contains(header, "\n-")) << header;
}

TEST_F(ImageIo, pfmReadsBigEndianAndGrayscale) {
    // Big-endian (positive scale) RGB 1x2: top row (0.5, 1, 2), bottom row (-1, 0, 4), stored
    // bottom row first. 0.5 = 3F000000, 1 = 3F800000, 2 = 40000000, -1 = BF800000, 4 = 40800000.
    std::string be = "PF\n1 2\n1.0\n";
    const uint8_t be_payload[24] = {0xbf, 0x80, 0, 0, 0,    0,    0, 0, 0x40, 0x80, 0, 0,
                                    0x3f, 0,    0, 0, 0x3f, 0x80, 0, 0, 0x40, 0,    0, 0};
    be.append(reinterpret_cast<const char*>(be_payload), 24);
    write_text(dir_ / "be.pfm", be);
    Result<ImageF> a = read_image(dir_ / "be.pfm");
    ASSERT_TRUE(a.ok()) << a.error().message;
    EXPECT_EQ(a->at(0, 0)[0], 0.5f);
    EXPECT_EQ(a->at(0, 0)[1], 1.0f);
    EXPECT_EQ(a->at(0, 0)[2], 2.0f);
    EXPECT_EQ(a->at(0, 1)[0], -1.0f);
    EXPECT_EQ(a->at(0, 1)[1], 0.0f);
    EXPECT_EQ(a->at(0, 1)[2], 4.0f);
    EXPECT_EQ(a->at(0, 1)[3], 1.0f);

    // Grayscale little-endian 2x1: 0.5 and 4 -> replicated into RGB, opaque.
    std::string gray = "Pf\n2 1\n-1\n";
    const uint8_t g_payload[8] = {0, 0, 0, 0x3f, 0, 0, 0x80, 0x40};
    gray.append(reinterpret_cast<const char*>(g_payload), 8);
    write_text(dir_ / "gray.pfm", gray);
    Result<ImageF> g = read_image(dir_ / "gray.pfm");
    ASSERT_TRUE(g.ok()) << g.error().message;
    ASSERT_EQ(g->width, 2);
    ASSERT_EQ(g->height, 1);
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(g->at(0, 0)[c], 0.5f);
        EXPECT_EQ(g->at(1, 0)[c], 4.0f);
    }
    EXPECT_EQ(g->at(1, 0)[3], 1.0f);
}

TEST_F(ImageIo, pfmRejectsBadHeaders) {
    const std::string pixel(12, '\0'); // one RGB pixel
    const std::vector<std::string> headers = {
        "PG\n1 1\n-1\n",          // unknown identifier
        "PF1 1\n-1\n",            // no whitespace after the identifier
        "PF\n-1 1\n-1\n",         // negative width
        "PF\n0 1\n-1\n",          // zero width
        "PF\n1x 1\n-1\n",         // junk in the width
        "PF\n1 1\n0\n",           // zero scale: no byte order
        "PF\n1 1\nabc\n",         // scale not a number
        "PF\n1 1\n-1.0x\n",       // junk after the scale
        "PF\n1 1\nnan\n",         // NaN scale
        "PF\n1 1\n-1",            // no whitespace after the scale
        "PF\n1234567890 1\n-1\n", // too many digits to be a sane width
    };
    int i = 0;
    for (const std::string& header : headers) {
        const fs::path path = dir_ / ("bad" + std::to_string(i++) + ".pfm");
        write_text(path, header + pixel);
        expect_input_error(path);
    }
}

TEST_F(ImageIo, pfmRejectsWrongPayloadSize) {
    const std::string header = "PF\n2 2\n-1\n"; // needs 2*2*3*4 = 48 bytes
    write_text(dir_ / "short.pfm", header + std::string(47, '\0'));
    expect_input_error(dir_ / "short.pfm", "expected 48");
    write_text(dir_ / "long.pfm", header + std::string(49, '\0'));
    expect_input_error(dir_ / "long.pfm", "expected 48");
    write_text(dir_ / "none.pfm", header);
    expect_input_error(dir_ / "none.pfm", "expected 48");
    // Exactly right is accepted.
    write_text(dir_ / "exact.pfm", header + std::string(48, '\0'));
    EXPECT_TRUE(read_image(dir_ / "exact.pfm").ok());
}

TEST_F(ImageIo, pfmAbsurdSizeRejectedBeforeAllocating) {
    write_text(dir_ / "huge.pfm", "PF\n100000 100000\n-1\n" + std::string(12, '\0'));
    expect_input_error(dir_ / "huge.pfm", "too large");
    write_text(dir_ / "many.pfm", "PF\n20000 20000\n-1\n" + std::string(12, '\0'));
    expect_input_error(dir_ / "many.pfm", "too large");
    write_text(dir_ / "max.pfm", "PF\n999999999 999999999\n-1\n" + std::string(12, '\0'));
    expect_input_error(dir_ / "max.pfm", "too large");
}

// ---- write_image and the atomic write ----------------------------------------------------------

TEST_F(ImageIo, writeImageChoosesFormatByExtensionCaseInsensitive) {
    const ImageF image = single_pixel(0.5f, 0.0f, 1.0f, 1.0f);
    ASSERT_TRUE(write_image(dir_ / "a.PNG", image).ok());
    ASSERT_TRUE(write_image(dir_ / "b.Pfm", image).ok());
    const std::vector<uint8_t> png = read_bytes(dir_ / "a.PNG");
    ASSERT_GE(png.size(), 8u);
    EXPECT_EQ(png[1], 'P');
    EXPECT_EQ(png[2], 'N');
    EXPECT_EQ(png[3], 'G');
    Result<ImageF> a = read_image(dir_ / "a.PNG");
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(to_image8(*a).rgba, (std::vector<uint8_t>{128, 0, 255, 255}));
    Result<ImageF> b = read_image(dir_ / "b.Pfm");
    ASSERT_TRUE(b.ok());
    EXPECT_EQ(b->at(0, 0)[0], 0.5f);
    // srgb applies to PNG: linear 0.5 -> 188 (see to_image8SrgbEncodesColourButNotAlpha).
    ASSERT_TRUE(write_image(dir_ / "s.png", image, /*srgb=*/true).ok());
    Result<ImageF> s = read_image(dir_ / "s.png");
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(to_image8(*s).rgba[0], 188);
}

TEST_F(ImageIo, writeImageRejectsOtherExtensionsAndLeavesNoFile) {
    const ImageF image = single_pixel(1, 1, 1, 1);
    for (const char* name : {"out.jpg", "out", "out.png.bak"}) {
        const fs::path path = dir_ / name;
        Status s = write_image(path, image);
        ASSERT_FALSE(s.ok()) << name;
        EXPECT_EQ(s.error().kind, ErrorKind::input);
        EXPECT_TRUE(contains(s.error().message, path.string())) << s.error().message;
        EXPECT_TRUE(contains(s.error().message, ".png")) << s.error().message;
        EXPECT_TRUE(contains(s.error().message, ".pfm")) << s.error().message;
    }
    EXPECT_TRUE(listing().empty());
}

TEST_F(ImageIo, atomicWriteReplacesTargetAndLeavesNoTemporaries) {
    const fs::path path = dir_ / "data.bin";
    write_text(path, "old contents that are longer than the new ones");
    const std::string text = "new";
    ASSERT_TRUE(write_file_atomic(path, text.data(), text.size()).ok());
    const std::vector<uint8_t> bytes = read_bytes(path);
    EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "new");
    ASSERT_TRUE(write_file_atomic(path, nullptr, 0).ok()); // empty is a valid file
    EXPECT_EQ(fs::file_size(path), 0u);
    EXPECT_EQ(listing(), std::vector<std::string>{"data.bin"});
}

TEST_F(ImageIo, atomicWriteIntoMissingDirectoryFailsCleanly) {
    const fs::path path = dir_ / "no_such_dir" / "out.png";
    const std::string text = "x";
    Status s = write_file_atomic(path, text.data(), text.size());
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::runtime);
    EXPECT_EQ(s.error().message, "cannot write " + path.string() + ": No such file or directory");
    EXPECT_FALSE(fs::exists(path));
    EXPECT_TRUE(listing().empty());
    // The same through write_image.
    Status w = write_image(path, single_pixel(0, 0, 0, 1));
    ASSERT_FALSE(w.ok());
    EXPECT_TRUE(contains(w.error().message, path.string()));
    EXPECT_TRUE(listing().empty());
}

TEST_F(ImageIo, atomicWriteRefusesDirectoryAndLeavesNoTemporary) {
    // The target is a non-empty directory: refused before anything is written (only regular
    // files are replaced), and the directory stays as it was.
    const fs::path target = dir_ / "occupied";
    fs::create_directories(target / "inside");
    const std::string text = "payload";
    Status s = write_file_atomic(target, text.data(), text.size());
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::input);
    EXPECT_TRUE(contains(s.error().message, "cannot write " + target.string() + ": it is a directory"));
    EXPECT_EQ(listing(), std::vector<std::string>{"occupied"});
    EXPECT_TRUE(fs::is_directory(target / "inside"));
}
