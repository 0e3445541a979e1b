// glint diff A B: compares two images (or two folders of images by name) and exits with the
// idiff-style code of the worst comparison. The exit-code contract, the threshold semantics and
// the output formats are documented in docs/diff.md; this file only orchestrates metrics/ and
// report/.
#include "cli/args.h"
#include "cli/commands.h"
#include "cli/diff_flags.h"

#include "io/image_io.h"
#include "metrics/diff_policy.h"
#include "metrics/metrics.h"
#include "report/heatmap.h"
#include "report/html_report.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace glint::cli {

namespace {

namespace fs = std::filesystem;

const std::vector<OptionSpec> kOwnSpecs = {
    {"--metric", "", "", "print mean/max/RMSE/PSNR/SSIM per channel and the worst pixel"},
    {"--json", "", "", "print the results as JSON on stdout (and nothing else there)"},
    {"--junit", "", "FILE", "write a JUnit XML report, one testcase per comparison"},
    {"--mask", "", "FILE", "image of the same size; pixels with max(R,G,B) >= 0.5 are left out"},
    {"--ignore", "", "x0,y0,x1,y1", "leave out the pixels x0 <= x < x1, y0 <= y < y1 (repeatable)"},
    {"--out", "-o", "DIFF.png", "write the error heat map with a scale bar (a folder for folder pairs)"},
    {"--side-by-side", "", "FILE.png", "write expected | actual | diff (a folder for folder pairs)"},
    {"--html", "", "REPORT.html", "write one self-contained HTML page with every comparison"},
    {"--threads", "", "N", "worker threads (default: all cores; results do not depend on it)"},
};

const std::vector<OptionSpec> kSpecs = [] {
    std::vector<OptionSpec> all = diff_policy_specs();
    all.insert(all.end(), kOwnSpecs.begin(), kOwnSpecs.end());
    return all;
}();

const char* kExitCodes =
    "exit codes (the highest of all comparisons wins):\n"
    "  0 pass   1 warning   2 failure (also: a file missing from one folder, a NaN/Inf that differs)\n"
    "  3 size or channel-layout mismatch   4 unreadable or missing input   5 bad usage   6 an output could not be written\n";

constexpr int kUsageCode = int(DiffCode::usage);

int usage_error(const std::string& message) {
    std::fprintf(stderr, "glint diff: %s (see glint diff --help)\n", message.c_str());
    return kUsageCode;
}

struct Rect {
    int x0, y0, x1, y1;
};

// Channel layout of an image file, from its header: what read_image's RGBA cannot tell.
struct Layout {
    bool colour = true;
    bool alpha = false;
};

// PNG: colour type in IHDR, and a tRNS chunk before IDAT means alpha (read_image expands it).
// PFM: "PF" is RGB, "Pf" grey. Reads only the first 64 KiB; unknown layouts read as RGB.
Layout probe_layout(const fs::path& path) {
    Layout l;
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
        const uint32_t len = uint32_t(b[pos]) << 24 | uint32_t(b[pos + 1]) << 16 | uint32_t(b[pos + 2]) << 8 | b[pos + 3];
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

std::string layout_name(const Layout& l) { return std::string(l.colour ? "RGB" : "grey") + (l.alpha ? "+alpha" : ""); }

struct Options {
    DiffPolicy policy;
    bool metric = false, json = false;
    std::optional<fs::path> junit, mask, out, side_by_side, html;
    std::vector<Rect> ignore;
    int threads = 0;
    bool need_ssim() const { return metric || json || junit || html; }
};

struct Comparison {
    std::string name;
    fs::path expected, actual;
    DiffCode code = DiffCode::pass;
    std::string reason;
    std::optional<Metrics> metrics;
    DiffVerdict verdict;
    double seconds = 0.0;
    ReportEntry report; // filled only for --html
};

// Output paths: the given file for a single pair; inside the given folder for folder pairs.
fs::path output_path(const fs::path& base, const std::string& name, bool folder_mode, const char* suffix) {
    if (!folder_mode) return base;
    fs::path rel(name);
    rel.replace_extension();
    return base / (rel.string() + suffix);
}

Status write_image8(const fs::path& path, const Image8& image) {
    std::error_code ec;
    if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
    return write_png(path, image);
}

// Compares one pair; never throws for bad input, the result says what happened.
Comparison compare(const std::string& name, const fs::path& a, const fs::path& b, const Options& o,
                   const std::optional<ImageF>& mask_image, bool folder_mode, bool& output_failed) {
    const auto start = std::chrono::steady_clock::now();
    Comparison c;
    c.name = name;
    c.expected = a;
    c.actual = b;
    auto done = [&](DiffCode code, std::string reason) {
        c.code = code;
        c.reason = std::move(reason);
        c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return c;
    };
    // Sizes from the headers first: two images that cannot match are told apart without decoding
    // either (a 1 MB PNG may declare 16384x16384).
    Result<ImageHeader> ha = read_image_header(a);
    if (!ha) return done(DiffCode::unreadable, ha.error().message);
    Result<ImageHeader> hb = read_image_header(b);
    if (!hb) return done(DiffCode::unreadable, hb.error().message);
    if (ha->width != hb->width || ha->height != hb->height)
        return done(DiffCode::mismatch, "sizes differ: " + a.string() + " is " + std::to_string(ha->width) + "x" +
                                            std::to_string(ha->height) + ", " + b.string() + " is " +
                                            std::to_string(hb->width) + "x" + std::to_string(hb->height));
    Result<ImageF> ea = read_image(a);
    if (!ea) return done(DiffCode::unreadable, ea.error().message);
    Result<ImageF> eb = read_image(b);
    if (!eb) return done(DiffCode::unreadable, eb.error().message);
    const ImageF& ia = *ea;
    const ImageF& ib = *eb;
    if (ia.width != ib.width || ia.height != ib.height)
        return done(DiffCode::mismatch, "sizes differ: " + a.string() + " is " + std::to_string(ia.width) + "x" +
                                            std::to_string(ia.height) + ", " + b.string() + " is " +
                                            std::to_string(ib.width) + "x" + std::to_string(ib.height));
    // An alpha channel that is 1 everywhere is the same picture as no alpha (glint's PNGs are
    // RGBA with opaque alpha; PFM has none), so only a real alpha makes a layout differ.
    Layout la = probe_layout(a), lb = probe_layout(b);
    if (la.alpha && alpha_is_opaque(ia)) la.alpha = false;
    if (lb.alpha && alpha_is_opaque(ib)) lb.alpha = false;
    if (la.colour != lb.colour || la.alpha != lb.alpha)
        return done(DiffCode::mismatch, "channel layouts differ: " + a.string() + " is " + layout_name(la) + ", " +
                                            b.string() + " is " + layout_name(lb));

    std::vector<uint8_t> mask;
    if (mask_image || !o.ignore.empty()) {
        mask.assign(size_t(ia.width) * size_t(ia.height), 0);
        if (mask_image) {
            if (mask_image->width != ia.width || mask_image->height != ia.height)
                return done(DiffCode::mismatch, "the --mask image is " + std::to_string(mask_image->width) + "x" +
                                                    std::to_string(mask_image->height) + ", the images are " +
                                                    std::to_string(ia.width) + "x" + std::to_string(ia.height));
            for (size_t i = 0; i < mask.size(); ++i) {
                const float* p = &mask_image->rgba[i * 4];
                mask[i] = std::max({p[0], p[1], p[2]}) >= 0.5f ? 1 : 0;
            }
        }
        for (const Rect& r : o.ignore)
            for (int y = std::max(r.y0, 0); y < std::min(r.y1, ia.height); ++y)
                for (int x = std::max(r.x0, 0); x < std::min(r.x1, ia.width); ++x) mask[size_t(y) * size_t(ia.width) + size_t(x)] = 1;
    }
    const std::vector<uint8_t>* maskp = mask.empty() ? nullptr : &mask;

    MetricOptions mo;
    mo.channels = la.alpha ? 4 : 3;
    mo.mask = maskp;
    mo.threads = o.threads;
    mo.ssim = o.need_ssim();
    mo.count_thresholds = o.policy.count_thresholds();
    c.metrics = compute_metrics(ia, ib, mo);
    c.verdict = evaluate(o.policy, *c.metrics);

    if (o.out || o.side_by_side || o.html) {
        const std::vector<float> err = pixel_error(ia, ib, mo.channels, maskp, o.threads);
        const float scale = auto_scale(err);
        const Image8 map = error_heatmap(err, ia.width, ia.height, scale, maskp);
        auto emit = [&](const fs::path& path, const Image8& image) {
            if (Status s = write_image8(path, image); !s) {
                std::fprintf(stderr, "glint diff: %s\n", s.error().message.c_str());
                output_failed = true;
            }
        };
        if (o.out) emit(output_path(*o.out, name, folder_mode, ".diff.png"), with_scale_bar(map, scale));
        if (o.side_by_side) emit(output_path(*o.side_by_side, name, folder_mode, ".sbs.png"), side_by_side(ia, ib, map, scale));
        if (o.html) {
            auto encode = [&](const Image8& image) {
                Result<std::vector<uint8_t>> bytes = png_bytes(image);
                if (!bytes) {
                    std::fprintf(stderr, "glint diff: %s\n", bytes.error().message.c_str());
                    output_failed = true;
                    return std::vector<uint8_t>{};
                }
                return std::move(*bytes);
            };
            c.report.expected_png = encode(to_display(ia));
            c.report.actual_png = encode(to_display(ib));
            c.report.diff_png = encode(map);
            c.report.scale_max = scale;
            c.report.width = ia.width;
            c.report.height = ia.height;
        }
    }
    return done(c.verdict.code, c.verdict.reason);
}

// Image files under `root`, as relative paths with '/' separators, sorted.
std::set<std::string> list_images(const fs::path& root) {
    std::set<std::string> names;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (!it->is_regular_file(ec)) continue;
        std::string ext = it->path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
        if (ext == ".png" || ext == ".pfm") names.insert(fs::relative(it->path(), root, ec).generic_string());
    }
    return names;
}

// ---- output formats --------------------------------------------------------------------------

std::string fmt(double v) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (std::isnan(v)) return "nan";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

void print_metrics(const Metrics& m) {
    const char* names[4] = {"R", "G", "B", "A"};
    std::printf("  size %dx%d, %d channels, %llu of %llu pixels compared\n", m.width, m.height, m.channels,
                (unsigned long long)m.compared_pixels, (unsigned long long)(uint64_t(m.width) * uint64_t(m.height)));
    auto line = [&](const char* label, double (*get)(const ChannelStats&)) {
        std::printf("  %-9s", label);
        for (int c = 0; c < m.channels; ++c) std::printf(" %s %-12s", names[c], fmt(get(m.channel[size_t(c)])).c_str());
        std::printf(" all %s\n", fmt(get(m.overall)).c_str());
    };
    line("mean abs", [](const ChannelStats& c) { return c.mean_abs; });
    line("max abs", [](const ChannelStats& c) { return c.max_abs; });
    line("RMSE", [](const ChannelStats& c) { return c.rmse; });
    line("PSNR dB", [](const ChannelStats& c) { return c.psnr; });
    std::printf("  SSIM      %s\n", fmt(m.ssim).c_str());
    std::printf("  over 1/255 %s%%, over 8/255 %s%%\n", fmt(100.0 * m.over_1_255).c_str(), fmt(100.0 * m.over_8_255).c_str());
    if (m.overall.x >= 0) {
        std::printf("  worst pixel (%d, %d) channel %s: expected (", m.overall.x, m.overall.y, names[m.overall.channel]);
        for (int c = 0; c < 4; ++c) std::printf("%s%s", c ? ", " : "", fmt(m.worst_expected[size_t(c)]).c_str());
        std::printf(") actual (");
        for (int c = 0; c < 4; ++c) std::printf("%s%s", c ? ", " : "", fmt(m.worst_actual[size_t(c)]).c_str());
        std::printf(")\n");
    }
    if (m.nonfinite_pixels)
        std::printf("  NaN/Inf mismatches %llu, first at (%d, %d)\n", (unsigned long long)m.nonfinite_pixels,
                    m.nonfinite_x, m.nonfinite_y);
}

// JSON numbers: nlohmann writes inf and NaN as null; the schema says so (docs/diff.md).
nlohmann::json channel_json(const ChannelStats& c) {
    return {{"mean_abs", c.mean_abs}, {"max_abs", c.max_abs}, {"rmse", c.rmse}, {"psnr", c.psnr},
            {"x", c.x}, {"y", c.y}, {"expected", c.expected}, {"actual", c.actual}};
}

nlohmann::json tier_json(const DiffTier& t) {
    return {{"threshold", t.threshold}, {"percent", t.percent}, {"allowed_pixels", t.allowed_pixels}, {"hard", t.hard}};
}

nlohmann::json comparison_json(const Comparison& c) {
    nlohmann::json j = {{"name", c.name}, {"expected", c.expected.string()}, {"actual", c.actual.string()},
                        {"verdict", diff_code_name(c.code)}, {"exit_code", int(c.code)}, {"reason", c.reason},
                        {"seconds", c.seconds}, {"metrics", nullptr}};
    if (c.metrics) {
        const Metrics& m = *c.metrics;
        nlohmann::json per = nlohmann::json::array();
        for (int k = 0; k < m.channels; ++k) per.push_back(channel_json(m.channel[size_t(k)]));
        j["metrics"] = {{"width", m.width}, {"height", m.height}, {"channels", m.channels},
                        {"compared_pixels", m.compared_pixels}, {"mean_abs", m.overall.mean_abs},
                        {"max_abs", m.overall.max_abs}, {"rmse", m.overall.rmse}, {"psnr", m.overall.psnr},
                        {"ssim", m.ssim}, {"over_1_255", m.over_1_255}, {"over_8_255", m.over_8_255},
                        {"nonfinite_pixels", m.nonfinite_pixels},
                        {"pixels_over_fail", c.verdict.over_fail}, {"pixels_over_warn", c.verdict.over_warn},
                        {"worst", {{"x", m.overall.x}, {"y", m.overall.y}, {"channel", m.overall.channel},
                                   {"expected", m.worst_expected}, {"actual", m.worst_actual}}},
                        {"per_channel", per}};
    }
    return j;
}

std::string xml_escape(const std::string& s) {
    std::string out;
    for (char ch : s) {
        switch (ch) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default:
            // XML 1.0 forbids most control characters even escaped; drop them.
            if (static_cast<unsigned char>(ch) >= 0x20 || ch == '\n' || ch == '\t') out += ch;
        }
    }
    return out;
}

// JUnit XML as Jenkins, GitLab and GitHub reporters read it: fail, mismatch and missing files are
// <failure>; unreadable inputs are <error>; a warning passes with the reason in <system-out>.
std::string junit_xml(const std::vector<Comparison>& cs) {
    size_t failures = 0, errors = 0;
    double total = 0.0;
    for (const Comparison& c : cs) {
        if (c.code == DiffCode::unreadable) ++errors;
        else if (c.code != DiffCode::pass && c.code != DiffCode::warn) ++failures;
        total += c.seconds;
    }
    std::ostringstream s;
    s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"glint diff\" tests=\"" << cs.size()
      << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" time=\"" << total << "\">\n"
      << "  <testsuite name=\"glint diff\" tests=\"" << cs.size() << "\" failures=\"" << failures << "\" errors=\""
      << errors << "\" skipped=\"0\" time=\"" << total << "\">\n";
    for (const Comparison& c : cs) {
        s << "    <testcase classname=\"glint.diff\" name=\"" << xml_escape(c.name) << "\" time=\"" << c.seconds << "\"";
        std::string detail = "expected " + c.expected.string() + "\nactual " + c.actual.string() + "\n" + c.reason;
        if (c.code == DiffCode::pass) {
            s << "/>\n";
            continue;
        }
        s << ">\n";
        if (c.code == DiffCode::warn)
            s << "      <system-out>WARN: " << xml_escape(detail) << "</system-out>\n";
        else if (c.code == DiffCode::unreadable)
            s << "      <error type=\"UNREADABLE\" message=\"" << xml_escape(c.reason) << "\">" << xml_escape(detail) << "</error>\n";
        else
            s << "      <failure type=\"" << diff_code_name(c.code) << "\" message=\"" << xml_escape(c.reason) << "\">"
              << xml_escape(detail) << "</failure>\n";
        s << "    </testcase>\n";
    }
    s << "  </testsuite>\n</testsuites>\n";
    return s.str();
}

Status write_text(const fs::path& path, const std::string& text) {
    std::error_code ec;
    if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
    return write_file_atomic(path, text.data(), text.size());
}

// ---- flags -----------------------------------------------------------------------------------

// --ignore may repeat, which the shared parser refuses for valued options, so it is taken out of
// argv first. Accepts "--ignore V" and "--ignore=V".
Result<std::vector<Rect>> take_ignores(std::vector<std::string>& argv) {
    std::vector<Rect> rects;
    std::vector<std::string> rest;
    for (size_t i = 0; i < argv.size(); ++i) {
        std::string v;
        if (argv[i] == "--") {
            rest.insert(rest.end(), argv.begin() + long(i), argv.end());
            break;
        }
        if (argv[i] == "--ignore") {
            if (i + 1 >= argv.size()) return input_error("--ignore needs a value (x0,y0,x1,y1)");
            v = argv[++i];
        } else if (argv[i].rfind("--ignore=", 0) == 0) {
            v = argv[i].substr(9);
        } else {
            rest.push_back(argv[i]);
            continue;
        }
        Rect r{};
        int* fields[4] = {&r.x0, &r.y0, &r.x1, &r.y1};
        std::stringstream ss(v);
        std::string part;
        int n = 0;
        while (std::getline(ss, part, ',')) {
            if (n == 4) return input_error("--ignore: expected x0,y0,x1,y1, got '" + v + "'");
            Result<long> p = parse_int(part, "--ignore", 0, 1 << 20);
            if (!p) return p.error();
            *fields[n++] = int(*p);
        }
        if (n != 4) return input_error("--ignore: expected x0,y0,x1,y1, got '" + v + "'");
        if (r.x1 <= r.x0 || r.y1 <= r.y0)
            return input_error("--ignore: x1 must exceed x0 and y1 must exceed y0 (x1,y1 are exclusive), got '" + v + "'");
        rects.push_back(r);
    }
    argv = std::move(rest);
    return rects;
}

Result<Options> parse_options(const Args& args, std::vector<Rect> ignores) {
    Options o;
    o.ignore = std::move(ignores);
    auto policy = parse_diff_policy(args);
    if (!policy) return policy.error();
    o.policy = *policy;
    o.metric = args.has("--metric");
    o.json = args.has("--json");
    auto path = [&](const char* flag) -> std::optional<fs::path> {
        if (auto v = args.get(flag)) return fs::path(*v);
        return std::nullopt;
    };
    o.junit = path("--junit");
    o.mask = path("--mask");
    o.out = path("--out");
    o.side_by_side = path("--side-by-side");
    o.html = path("--html");
    if (auto v = args.get("--threads")) {
        auto n = parse_int(*v, "--threads", 1, 1024);
        if (!n) return n.error();
        o.threads = int(*n);
    }
    return o;
}

} // namespace

int run_diff(const std::vector<std::string>& argv_in) {
    std::vector<std::string> argv = argv_in;
    Result<std::vector<Rect>> ignores = take_ignores(argv);
    if (!ignores) return usage_error(ignores.error().message);
    Result<Args> parsed = parse_args(argv, kSpecs, "glint diff");
    if (!parsed) return usage_error(parsed.error().message);
    const Args& args = *parsed;
    if (args.help) {
        std::fputs(format_help("glint diff EXPECTED ACTUAL [options]",
                               "Compares ACTUAL against EXPECTED (PNG 8/16-bit grey/RGB/RGBA, or PFM) on the 0-1 scale,\n"
                               "or every image in two folders by relative name. A pixel fails when any channel differs\n"
                               "by more than --fail; the comparison fails when more pixels fail than --fail-percent and\n"
                               "--allow-failures allow, or any exceeds --hard-fail. A NaN/Inf that differs always fails.\n"
                               "See docs/diff.md.",
                               kSpecs)
                       .c_str(),
                   stdout);
        std::fputs(kExitCodes, stdout);
        return 0;
    }
    if (args.positional.size() != 2) return usage_error("expected two inputs: EXPECTED ACTUAL");
    Result<Options> opts = parse_options(args, std::move(*ignores));
    if (!opts) return usage_error(opts.error().message);
    const Options& o = *opts;

    const fs::path a = args.positional[0], b = args.positional[1];
    std::error_code ec;
    const bool dir_a = fs::is_directory(a, ec), dir_b = fs::is_directory(b, ec);
    const bool folder_mode = dir_a && dir_b;
    if (dir_a != dir_b && fs::exists(dir_a ? b : a, ec))
        return usage_error("cannot compare a folder with a file: " + a.string() + ", " + b.string());
    if (!folder_mode) {
        for (const auto& [flag, p] : {std::pair{"--out", o.out}, std::pair{"--side-by-side", o.side_by_side}})
            if (p && p->extension() != ".png") return usage_error(std::string(flag) + ": expected a .png file name, got " + p->string());
    }

    std::optional<ImageF> mask_image;
    if (o.mask) {
        Result<ImageF> m = read_image(*o.mask);
        if (!m) {
            std::fprintf(stderr, "glint diff: --mask: %s\n", m.error().message.c_str());
            return int(DiffCode::unreadable);
        }
        mask_image = std::move(*m);
    }

    bool output_failed = false;
    std::vector<Comparison> results;
    if (folder_mode) {
        const std::set<std::string> na = list_images(a), nb = list_images(b);
        std::set<std::string> all = na;
        all.insert(nb.begin(), nb.end());
        for (const std::string& name : all) {
            if (!na.count(name) || !nb.count(name)) {
                Comparison c;
                c.name = name;
                c.expected = a / name;
                c.actual = b / name;
                c.code = DiffCode::fail;
                c.reason = "missing in " + (na.count(name) ? b : a).string();
                results.push_back(std::move(c));
                continue;
            }
            results.push_back(compare(name, a / name, b / name, o, mask_image, true, output_failed));
        }
    } else {
        results.push_back(compare(b.filename().string(), a, b, o, mask_image, false, output_failed));
    }

    int worst = 0;
    size_t passed = 0, warned = 0;
    for (const Comparison& c : results) {
        worst = std::max(worst, int(c.code));
        passed += c.code == DiffCode::pass;
        warned += c.code == DiffCode::warn;
    }

    if (!o.json) {
        for (const Comparison& c : results) {
            FILE* f = stdout; // verdicts are results, not diagnostics: one stream keeps them in order
            std::fprintf(f, "%-5s %s", diff_code_name(c.code), c.name.c_str());
            if (c.metrics)
                std::fprintf(f, ": max %s, mean %s, PSNR %s dB", fmt(c.metrics->overall.max_abs).c_str(),
                             fmt(c.metrics->overall.mean_abs).c_str(), fmt(c.metrics->overall.psnr).c_str());
            if (!c.reason.empty()) std::fprintf(f, "%s %s", c.metrics ? ";" : ":", c.reason.c_str());
            std::fprintf(f, "\n");
            if (o.metric && c.metrics) print_metrics(*c.metrics);
        }
        if (folder_mode)
            std::printf("%zu comparison(s): %zu passed, %zu warned, %zu failed\n", results.size(), passed, warned,
                        results.size() - passed - warned);
    }

    if (o.junit)
        if (Status s = write_text(*o.junit, junit_xml(results)); !s) {
            std::fprintf(stderr, "glint diff: %s\n", s.error().message.c_str());
            output_failed = true;
        }
    if (o.html) {
        std::vector<ReportEntry> entries;
        for (Comparison& c : results) {
            ReportEntry e = std::move(c.report);
            e.name = c.name;
            e.expected_path = c.expected.string();
            e.actual_path = c.actual.string();
            e.code = c.code;
            e.reason = c.reason;
            e.metrics = c.metrics;
            entries.push_back(std::move(e));
        }
        if (Status s = write_text(*o.html, html_report(std::move(entries), "glint diff " + a.string() + " " + b.string())); !s) {
            std::fprintf(stderr, "glint diff: %s\n", s.error().message.c_str());
            output_failed = true;
        }
    }
    if (output_failed) worst = int(DiffCode::output);

    if (o.json) {
        nlohmann::json j;
        j["exit_code"] = worst;
        j["verdict"] = diff_code_name(DiffCode(worst));
        j["policy"] = {{"fail", tier_json(o.policy.fail)},
                       {"warn", o.policy.warn_enabled ? tier_json(o.policy.warn) : nlohmann::json(nullptr)}};
        j["comparisons"] = nlohmann::json::array();
        for (const Comparison& c : results) j["comparisons"].push_back(comparison_json(c));
        std::printf("%s\n", j.dump(2).c_str());
    }
    return worst;
}

} // namespace glint::cli
