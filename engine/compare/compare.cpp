#include <glint/compare.h>

#include "io/image_io.h"
#include "report/heatmap.h"

#include <algorithm>
#include <chrono>
#include <fstream>

namespace glint {

namespace fs = std::filesystem;

namespace {

// PNG: colour type in IHDR, and a tRNS chunk before IDAT means alpha (read_image expands it).
// PFM: "PF" is RGB, "Pf" grey. Reads only the first 64 KiB; unknown layouts read as RGB.
ChannelLayout probe_layout(const fs::path& path) {
    ChannelLayout l;
    std::ifstream in(path, std::ios::binary);
    std::vector<uint8_t> b(65536);
    in.read(reinterpret_cast<char*>(b.data()), std::streamsize(b.size()));
    b.resize(size_t(in.gcount()));
    if (b.size() >= 2 && b[0] == 'P' && (b[1] == 'F' || b[1] == 'f')) {
        l.colour = b[1] == 'F';
        return l;
    }
    if (b.size() < 33 || b[1] != 'P' || b[2] != 'N' || b[3] != 'G') return l;
    const int type = b[25];
    l.colour = (type & 2) != 0;
    l.alpha = (type & 4) != 0;
    for (size_t pos = 8; pos + 8 <= b.size();) {
        const uint32_t len =
            uint32_t(b[pos]) << 24 | uint32_t(b[pos + 1]) << 16 | uint32_t(b[pos + 2]) << 8 | b[pos + 3];
        const std::string tag(reinterpret_cast<const char*>(&b[pos + 4]), 4);
        if (tag == "IDAT") break;
        if (tag == "tRNS") l.alpha = true;
        pos += 12 + size_t(len);
    }
    return l;
}

bool alpha_is_opaque(const ImageF& image) {
    for (size_t i = 3; i < image.rgba.size(); i += 4)
        if (image.rgba[i] != 1.0f) return false;
    return true;
}

std::string size_text(const ImageF& i) { return std::to_string(i.width) + "x" + std::to_string(i.height); }

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

} // namespace

Result<CompareImage> read_compare_image(const fs::path& path) {
    Result<ImageF> image = read_image(path);
    if (!image) return image.error();
    CompareImage c{std::move(*image), probe_layout(path)};
    // An alpha channel that is 1 everywhere is the same picture as no alpha (glint's PNGs are
    // RGBA with opaque alpha; PFM has none), so only a real alpha makes a layout differ.
    if (c.layout.alpha && alpha_is_opaque(c.image)) c.layout.alpha = false;
    return c;
}

CompareImage compare_image(const Image8& image) { return {to_imagef(image), ChannelLayout{true, false}}; }

std::string layout_name(const ChannelLayout& l) {
    return std::string(l.colour ? "RGB" : "grey") + (l.alpha ? "+alpha" : "");
}

Comparison no_comparison(const std::string& name, const std::string& expected_path, const std::string& actual_path,
                         DiffCode code, std::string reason) {
    Comparison c;
    c.name = name;
    c.expected_path = expected_path;
    c.actual_path = actual_path;
    c.code = code;
    c.reason = std::move(reason);
    c.verdict.code = code;
    return c;
}

Comparison compare_images(const std::string& name, const CompareImage& expected, const CompareImage& actual,
                          const CompareOptions& o) {
    const auto start = Clock::now();
    Comparison c = no_comparison(name, "", "", DiffCode::pass, "");
    auto done = [&](DiffCode code, std::string reason) {
        c.code = code;
        c.verdict.code = code;
        c.reason = std::move(reason);
        c.seconds = seconds_since(start);
        return c;
    };
    const ImageF& ia = expected.image;
    const ImageF& ib = actual.image;
    if (ia.width != ib.width || ia.height != ib.height)
        return done(DiffCode::mismatch, "sizes differ: expected " + size_text(ia) + ", actual " + size_text(ib));
    if (expected.layout.colour != actual.layout.colour || expected.layout.alpha != actual.layout.alpha)
        return done(DiffCode::mismatch, "channel layouts differ: expected " + layout_name(expected.layout) +
                                            ", actual " + layout_name(actual.layout));
    std::vector<uint8_t> mask;
    if (o.mask || !o.ignore.empty()) {
        mask.assign(size_t(ia.width) * size_t(ia.height), 0);
        if (o.mask) {
            if (o.mask->width != ia.width || o.mask->height != ia.height)
                return done(DiffCode::mismatch,
                            "the mask is " + size_text(*o.mask) + ", the images are " + size_text(ia));
            for (size_t i = 0; i < mask.size(); ++i) {
                const float* p = &o.mask->rgba[i * 4];
                mask[i] = std::max({p[0], p[1], p[2]}) >= 0.5f ? 1 : 0;
            }
        }
        for (const IgnoreRect& r : o.ignore)
            for (int y = std::max(r.y0, 0); y < std::min(r.y1, ia.height); ++y)
                for (int x = std::max(r.x0, 0); x < std::min(r.x1, ia.width); ++x)
                    mask[size_t(y) * size_t(ia.width) + size_t(x)] = 1;
    }
    const std::vector<uint8_t>* maskp = mask.empty() ? nullptr : &mask;
    MetricOptions mo;
    mo.channels = expected.layout.alpha ? 4 : 3;
    mo.mask = maskp;
    mo.threads = o.threads;
    mo.ssim = o.ssim;
    mo.count_thresholds = o.policy.count_thresholds();
    c.metrics = compute_metrics(ia, ib, mo);
    c.verdict = evaluate(o.policy, *c.metrics);
    if (o.keep_images) {
        c.error = pixel_error(ia, ib, mo.channels, maskp, o.threads);
        c.scale_max = auto_scale(c.error);
        c.expected = ia;
        c.actual = ib;
        c.mask = std::move(mask);
    }
    return done(c.verdict.code, c.verdict.reason);
}

Comparison compare_files(const std::string& name, const fs::path& expected, const fs::path& actual,
                         const CompareOptions& o) {
    const auto start = Clock::now();
    auto finish = [&](Comparison c) {
        c.expected_path = expected.string();
        c.actual_path = actual.string();
        c.seconds = seconds_since(start);
        return c;
    };
    // Sizes from the headers first: two images that cannot match are told apart without decoding
    // either (a 1 MB PNG may declare 16384x16384).
    Result<ImageHeader> ha = read_image_header(expected);
    if (!ha) return finish(no_comparison(name, "", "", DiffCode::unreadable, ha.error().message));
    Result<ImageHeader> hb = read_image_header(actual);
    if (!hb) return finish(no_comparison(name, "", "", DiffCode::unreadable, hb.error().message));
    if (ha->width != hb->width || ha->height != hb->height)
        return finish(no_comparison(name, "", "", DiffCode::mismatch,
                                    "sizes differ: " + expected.string() + " is " + std::to_string(ha->width) + "x" +
                                        std::to_string(ha->height) + ", " + actual.string() + " is " +
                                        std::to_string(hb->width) + "x" + std::to_string(hb->height)));
    Result<CompareImage> a = read_compare_image(expected);
    if (!a) return finish(no_comparison(name, "", "", DiffCode::unreadable, a.error().message));
    Result<CompareImage> b = read_compare_image(actual);
    if (!b) return finish(no_comparison(name, "", "", DiffCode::unreadable, b.error().message));
    return finish(compare_images(name, *a, *b, o));
}

Comparison compare_with_golden(const std::string& name, const fs::path& golden, const Image8& actual,
                               const CompareOptions& o) {
    const auto start = Clock::now();
    std::error_code ec;
    Comparison c;
    if (!fs::exists(golden, ec)) {
        c = no_comparison(name, "", "", DiffCode::unreadable, golden.string() + ": the golden does not exist");
    } else if (Result<CompareImage> a = read_compare_image(golden); !a) {
        c = no_comparison(name, "", "", DiffCode::unreadable, a.error().message);
    } else {
        c = compare_images(name, *a, compare_image(actual), o);
    }
    c.expected_path = golden.string();
    c.seconds = seconds_since(start);
    return c;
}

DiffCode worst_code(DiffCode a, DiffCode b) { return int(a) >= int(b) ? a : b; }

} // namespace glint
