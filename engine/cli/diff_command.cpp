// glint diff A B: compares two images (or two folders of images by name) and exits with the
// idiff-style code of the worst comparison. The exit-code contract, the threshold semantics and
// the output formats are documented in docs/diff.md; this file only orchestrates metrics/ and
// report/.
#include "cli/args.h"
#include "cli/commands.h"
#include "cli/diff_flags.h"

#include "io/file_extension.h"
#include "io/image_io.h"
#include "io/provenance.h"
#include "report/heatmap.h"

#include <glint/compare.h>
#include <glint/compare_report.h>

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

constexpr int kUsageCode = int(DiffCode::usage);

int usage_error(const std::string& message) {
    std::fprintf(stderr, "glint diff: %s (see glint diff --help)\n", message.c_str());
    return kUsageCode;
}

struct Options {
    DiffPolicy policy;
    bool metric = false, json = false;
    std::optional<fs::path> junit, mask, out, side_by_side, html;
    std::vector<IgnoreRect> ignore;
    int threads = 0;
    bool need_ssim() const { return metric || json || junit || html; }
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

// Compares one pair (compare.h) and writes its --out / --side-by-side pictures.
Comparison compare(const std::string& name, const fs::path& a, const fs::path& b, const Options& o,
                   const std::optional<ImageF>& mask_image, bool folder_mode, bool& output_failed) {
    CompareOptions co;
    co.policy = o.policy;
    co.mask = mask_image ? &*mask_image : nullptr;
    co.ignore = o.ignore;
    co.threads = o.threads;
    co.ssim = o.need_ssim();
    co.keep_images = o.out || o.side_by_side || o.html;
    Comparison c = compare_files(name, a, b, co);
    if (c.expected && c.actual && (o.out || o.side_by_side)) {
        const Image8 map =
            error_heatmap(c.error, c.actual->width, c.actual->height, c.scale_max, c.mask.empty() ? nullptr : &c.mask);
        auto emit = [&](const fs::path& path, const Image8& image) {
            if (Status s = write_image8(path, image); !s) {
                std::fprintf(stderr, "glint diff: %s\n", s.error().message.c_str());
                output_failed = true;
            }
        };
        if (o.out) emit(output_path(*o.out, name, folder_mode, ".diff.png"), with_scale_bar(map, c.scale_max));
        if (o.side_by_side)
            emit(output_path(*o.side_by_side, name, folder_mode, ".sbs.png"),
                 side_by_side(*c.expected, *c.actual, map, c.scale_max));
    }
    return c;
}

// Image files under `root`, as relative paths with '/' separators, sorted.
std::set<std::string> list_images(const fs::path& root) {
    std::set<std::string> names;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
        if (!it->is_regular_file(ec)) continue;
        const std::string ext = lower_extension(it->path());
        if (ext == ".png" || ext == ".exr" || ext == ".pfm")
            names.insert(fs::relative(it->path(), root, ec).generic_string());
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
    std::printf("  over 1/255 %s%%, over 8/255 %s%%\n", fmt(100.0 * m.over_1_255).c_str(),
                fmt(100.0 * m.over_8_255).c_str());
    if (m.overall.x >= 0) {
        std::printf("  worst pixel (%d, %d) channel %s: expected (", m.overall.x, m.overall.y,
                    names[m.overall.channel]);
        for (int c = 0; c < 4; ++c) std::printf("%s%s", c ? ", " : "", fmt(m.worst_expected[size_t(c)]).c_str());
        std::printf(") actual (");
        for (int c = 0; c < 4; ++c) std::printf("%s%s", c ? ", " : "", fmt(m.worst_actual[size_t(c)]).c_str());
        std::printf(")\n");
    }
    if (m.nonfinite_pixels)
        std::printf("  NaN/Inf mismatches %llu, first at (%d, %d)\n", (unsigned long long)m.nonfinite_pixels,
                    m.nonfinite_x, m.nonfinite_y);
}

// On a mismatch: what made each image, from the text glint writes into PNG and EXR files
// (io/provenance.h), so a failing golden says which commit, device and options produced it.
void print_provenance(const fs::path& expected, const fs::path& actual) {
    for (const auto& [label, path] : {std::pair{"expected", expected}, std::pair{"actual", actual}}) {
        Result<std::vector<ImageText>> text = read_image_text(path);
        bool any = false;
        if (text)
            for (const ImageText& t : *text)
                if (is_provenance_key(t.key)) {
                    std::printf("  %s %s: %s\n", label, t.key.c_str(), t.value.c_str());
                    any = true;
                }
        if (!any) std::printf("  %s: no provenance recorded in %s\n", label, path.string().c_str());
    }
}

Status write_text(const fs::path& path, const std::string& text) {
    std::error_code ec;
    if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
    return write_file_atomic(path, text.data(), text.size());
}

// ---- flags -----------------------------------------------------------------------------------

// --ignore may repeat, which the shared parser refuses for valued options, so it is taken out of
// argv first. Accepts "--ignore V" and "--ignore=V".
Result<std::vector<IgnoreRect>> take_ignores(std::vector<std::string>& argv) {
    std::vector<IgnoreRect> rects;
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
        IgnoreRect r{};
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
            return input_error("--ignore: x1 must exceed x0 and y1 must exceed y0 (x1,y1 are exclusive), got '" + v +
                               "'");
        rects.push_back(r);
    }
    argv = std::move(rest);
    return rects;
}

Result<Options> parse_options(const Args& args, std::vector<IgnoreRect> ignores) {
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
    Result<std::vector<IgnoreRect>> ignores = take_ignores(argv);
    if (!ignores) return usage_error(ignores.error().message);
    Result<Args> parsed = parse_args(argv, kSpecs, "glint diff");
    if (!parsed) return usage_error(parsed.error().message);
    const Args& args = *parsed;
    if (args.help) {
        std::fputs(
            format_help("glint diff EXPECTED ACTUAL [options]",
                        "Compares ACTUAL against EXPECTED (PNG 8/16-bit grey/RGB/RGBA, EXR half/float, or PFM) on the\n"
                        "0-1 scale, "
                        "or every image in two folders by relative name. A pixel fails when any channel differs\n"
                        "by more than --fail; the comparison fails when more pixels fail than --fail-percent and\n"
                        "--allow-failures allow, or any exceeds --hard-fail. A NaN/Inf that differs always fails.\n"
                        "See docs/diff.md.",
                        kSpecs)
                .c_str(),
            stdout);
        std::fputs(exit_code_help(), stdout);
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
            if (p && p->extension() != ".png")
                return usage_error(std::string(flag) + ": expected a .png file name, got " + p->string());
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
                results.push_back(no_comparison(name, (a / name).string(), (b / name).string(), DiffCode::fail,
                                                "missing in " + (na.count(name) ? b : a).string()));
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
            if (c.code == DiffCode::fail || c.code == DiffCode::mismatch)
                print_provenance(folder_mode ? a / c.name : a, folder_mode ? b / c.name : b);
        }
        if (folder_mode)
            std::printf("%zu comparison(s): %zu passed, %zu warned, %zu failed\n", results.size(), passed, warned,
                        results.size() - passed - warned);
    }

    if (o.junit)
        if (Status s = write_text(*o.junit, junit_xml(results, "glint diff", "glint.diff")); !s) {
            std::fprintf(stderr, "glint diff: %s\n", s.error().message.c_str());
            output_failed = true;
        }
    if (o.html) {
        std::vector<ReportEntry> entries;
        for (const Comparison& c : results) {
            Result<ReportEntry> e = report_entry(c);
            if (!e) {
                std::fprintf(stderr, "glint diff: %s\n", e.error().message.c_str());
                output_failed = true;
                continue;
            }
            entries.push_back(std::move(*e));
        }
        if (Status s =
                write_text(*o.html, html_report(std::move(entries), "glint diff " + a.string() + " " + b.string()));
            !s) {
            std::fprintf(stderr, "glint diff: %s\n", s.error().message.c_str());
            output_failed = true;
        }
    }
    if (output_failed) worst = int(DiffCode::output);

    if (o.json) std::fputs(diff_json(results, o.policy, DiffCode(worst)).c_str(), stdout);
    return worst;
}

} // namespace glint::cli
