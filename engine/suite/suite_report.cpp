#include "suite/suite_report.h"

#include "compare/comparison_json.h"
#include "io/image_io.h"
#include "io/json_reader.h"
#include "suite/suite_run.h"

#include <glint/compare_report.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace glint {

namespace fs = std::filesystem;

namespace {

constexpr CaseStatus kStatuses[] = {CaseStatus::pass,          CaseStatus::warn,           CaseStatus::fail,
                                    CaseStatus::mismatch,      CaseStatus::missing_golden, CaseStatus::unreadable,
                                    CaseStatus::missing_output};

std::string num(double v) {
    if (std::isinf(v)) return "off";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string tier_text(const DiffTier& t) {
    std::string s = "d > " + num(t.threshold) + " on more than max(" + std::to_string(t.allowed_pixels) + " pixels, " +
                    num(t.percent) + "%)";
    if (!std::isinf(t.hard)) s += ", or any d > " + num(t.hard);
    return s;
}

// The thresholds in a line for a person (d: max over channels of |expected - actual|, 0-1 scale).
std::string policy_text(const DiffPolicy& p) {
    return "thresholds: fail when " + tier_text(p.fail) + "; warn " +
           (p.warn_enabled ? "when " + tier_text(p.warn) : "off");
}

std::string ms(double seconds) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f ms", seconds * 1000.0);
    return buf;
}

std::string upper(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::toupper(c)); });
    return s;
}

std::string title_of(const SuiteReport& r) {
    std::string t = "glint check " + r.suite;
    if (r.shard) t += " (shard " + std::to_string(r.shard->index) + "/" + std::to_string(r.shard->count) + ")";
    return t;
}

} // namespace

const char* case_status_name(CaseStatus s) {
    switch (s) {
    case CaseStatus::pass:
        return "pass";
    case CaseStatus::warn:
        return "warn";
    case CaseStatus::fail:
        return "fail";
    case CaseStatus::mismatch:
        return "mismatch";
    case CaseStatus::missing_golden:
        return "missing-golden";
    case CaseStatus::unreadable:
        return "unreadable";
    case CaseStatus::missing_output:
        return "missing-output";
    }
    return "?";
}

std::string actual_file(const std::string& case_name) { return "actual/" + case_name + ".png"; }

DiffCode suite_exit_code(const std::vector<CaseResult>& cases) {
    DiffCode worst = DiffCode::pass;
    for (const CaseResult& c : cases) worst = worst_code(worst, c.comparison.code);
    return worst;
}

Status encode_actuals(SuiteReport& report) {
    for (CaseResult& c : report.cases)
        if (c.actual && c.actual_png.empty()) {
            Result<std::vector<uint8_t>> png = png_bytes(*c.actual);
            if (!png) return png.error();
            c.actual_png = std::move(*png);
        }
    return Ok{};
}

std::string suite_json(const SuiteReport& r) {
    nlohmann::json j;
    j["suite"] = r.suite;
    j["manifest"] = r.manifest;
    j["suite_size"] = r.suite_size;
    j["shard"] =
        r.shard ? nlohmann::json{{"index", r.shard->index}, {"count", r.shard->count}} : nlohmann::json(nullptr);
    j["exit_code"] = int(r.exit_code);
    j["verdict"] = diff_code_name(r.exit_code);
    nlohmann::json counts = nlohmann::json::object();
    for (CaseStatus s : kStatuses) {
        size_t n = 0;
        for (const CaseResult& c : r.cases) n += c.status == s;
        counts[case_status_name(s)] = n;
    }
    j["counts"] = counts;
    j["orphan_goldens"] = r.orphans;
    j["cases"] = nlohmann::json::array();
    for (const CaseResult& c : r.cases) {
        nlohmann::json e = {{"index", c.index},
                            {"name", c.name},
                            {"scene", c.scene},
                            {"shading", c.shading},
                            {"width", c.width},
                            {"height", c.height},
                            {"golden", c.golden},
                            {"actual", c.actual ? nlohmann::json(actual_file(c.name)) : nlohmann::json(nullptr)},
                            {"status", case_status_name(c.status)},
                            {"verdict", diff_code_name(c.comparison.code)},
                            {"exit_code", int(c.comparison.code)},
                            {"reason", c.comparison.reason},
                            {"cost", c.cost},
                            {"policy", policy_json(c.policy)},
                            {"seconds", {{"render", c.render_seconds}, {"compare", c.compare_seconds}}},
                            {"metrics", c.comparison.metrics ? metrics_json(*c.comparison.metrics, c.comparison.verdict)
                                                             : nlohmann::json(nullptr)}};
        j["cases"].push_back(std::move(e));
    }
    return j.dump(2) + "\n";
}

std::string suite_junit(const SuiteReport& r) {
    std::vector<Comparison> cs;
    std::vector<std::string> details;
    for (const CaseResult& c : r.cases) {
        cs.push_back(c.comparison);
        cs.back().expected.reset();
        cs.back().actual.reset();
        details.push_back("status " + std::string(case_status_name(c.status)) + "\nscene " + c.scene + " (" +
                          c.shading + ", " + std::to_string(c.width) + "x" + std::to_string(c.height) + ")\n" +
                          policy_text(c.policy));
    }
    return junit_xml(cs, title_of(r), "glint.check." + r.suite, details);
}

Result<std::string> suite_html(const SuiteReport& r) {
    std::vector<ReportEntry> entries;
    for (const CaseResult& c : r.cases) {
        Result<ReportEntry> e = report_entry(c.comparison);
        if (!e) return e.error();
        if (e->actual_png.empty() && c.actual) {
            // No comparison images (a pass, no golden, another size): the render alone, so that
            // a person can look at it, before blessing too.
            if (!c.actual_png.empty()) {
                e->actual_png = c.actual_png;
            } else {
                Result<std::vector<uint8_t>> png = png_bytes(*c.actual);
                if (!png) return png.error();
                e->actual_png = std::move(*png);
            }
        }
        e->status = upper(case_status_name(c.status));
        e->facts = {"scene " + c.scene + ", " + c.shading + ", " + std::to_string(c.width) + "x" +
                        std::to_string(c.height),
                    policy_text(c.policy)};
        e->timing = "render " + ms(c.render_seconds) + ", compare " + ms(c.compare_seconds);
        entries.push_back(std::move(*e));
    }
    return html_report(std::move(entries), title_of(r));
}

// ---- reading back (merge) --------------------------------------------------------------------

namespace {

using json_io::Json;

const Json& field(const Json& j, const std::string& parent, const char* key) {
    if (!j.is_object() || !j.contains(key)) json_io::fail(json_io::key_path(parent, key), "missing");
    return j[key];
}

double number_or_inf(const Json& j, const std::string& path) {
    if (j.is_null()) return std::numeric_limits<double>::infinity();
    return json_io::read_number(j, path, json_io::Range{0, 1e300});
}

DiffTier read_tier(const Json& j, const std::string& path) {
    DiffTier t;
    t.threshold = json_io::read_number(field(j, path, "threshold"), path + ".threshold", json_io::Range{0, 1e300});
    t.percent = json_io::read_number(field(j, path, "percent"), path + ".percent", json_io::Range{0, 100});
    t.allowed_pixels = uint64_t(
        json_io::read_number(field(j, path, "allowed_pixels"), path + ".allowed_pixels", json_io::Range{0, 1e18}));
    t.hard = number_or_inf(field(j, path, "hard"), path + ".hard");
    return t;
}

CaseStatus read_status(const Json& j, const std::string& path) {
    const std::string s = json_io::read_string(j, path);
    for (CaseStatus c : kStatuses)
        if (s == case_status_name(c)) return c;
    json_io::fail(path, "unknown status " + json_io::describe(j));
}

SuiteReport parse_report(const Json& root, const fs::path& folder) {
    SuiteReport r;
    r.suite = json_io::read_string(field(root, "", "suite"), "suite");
    r.manifest = json_io::read_string(field(root, "", "manifest"), "manifest");
    r.suite_size = size_t(json_io::read_int(field(root, "", "suite_size"), "suite_size", 0, 1 << 30));
    const Json& shard = field(root, "", "shard");
    if (!shard.is_null())
        r.shard = ShardSpec{size_t(json_io::read_int(field(shard, "shard", "index"), "shard.index", 1, 4096)),
                            size_t(json_io::read_int(field(shard, "shard", "count"), "shard.count", 1, 4096))};
    const Json& orphans = field(root, "", "orphan_goldens");
    if (!orphans.is_array()) json_io::fail("orphan_goldens", "expected an array");
    for (size_t i = 0; i < orphans.size(); ++i)
        r.orphans.push_back(json_io::read_string(orphans[i], json_io::index_path("orphan_goldens", i)));
    const Json& cases = field(root, "", "cases");
    if (!cases.is_array()) json_io::fail("cases", "expected an array");
    for (size_t i = 0; i < cases.size(); ++i) {
        const Json& e = cases[i];
        const std::string p = json_io::index_path("cases", i);
        CaseResult c;
        c.index = size_t(json_io::read_int(field(e, p, "index"), p + ".index", 0, 1 << 30));
        c.name = json_io::read_string(field(e, p, "name"), p + ".name");
        if (c.name.empty() || c.name.find_first_of("/\\") != std::string::npos || c.name[0] == '.')
            json_io::fail(p + ".name", "not a case name: " + json_io::describe(field(e, p, "name")));
        c.scene = json_io::read_string(field(e, p, "scene"), p + ".scene");
        c.golden = json_io::read_string(field(e, p, "golden"), p + ".golden");
        c.shading = json_io::read_string(field(e, p, "shading"), p + ".shading");
        c.width = json_io::read_int(field(e, p, "width"), p + ".width", 1, 16384);
        c.height = json_io::read_int(field(e, p, "height"), p + ".height", 1, 16384);
        c.cost = json_io::read_number(field(e, p, "cost"), p + ".cost", json_io::Range{0, 1e300});
        const Json& policy = field(e, p, "policy");
        c.policy.fail = read_tier(field(policy, p + ".policy", "fail"), p + ".policy.fail");
        const Json& warn = field(policy, p + ".policy", "warn");
        c.policy.warn_enabled = !warn.is_null();
        if (c.policy.warn_enabled) c.policy.warn = read_tier(warn, p + ".policy.warn");
        const CaseStatus status = read_status(field(e, p, "status"), p + ".status");
        const int code = json_io::read_int(field(e, p, "exit_code"), p + ".exit_code", 0, 255);
        const std::string reason = json_io::read_string(field(e, p, "reason"), p + ".reason");
        const Json& seconds = field(e, p, "seconds");
        c.render_seconds = json_io::read_number(field(seconds, p + ".seconds", "render"), p + ".seconds.render",
                                                json_io::Range{0, 1e9});
        const double compare_seconds = json_io::read_number(field(seconds, p + ".seconds", "compare"),
                                                            p + ".seconds.compare", json_io::Range{0, 1e9});
        std::string render_error;
        if (status == CaseStatus::missing_output) {
            const std::string prefix = "no output: ";
            render_error = reason.rfind(prefix, 0) == 0 ? reason.substr(prefix.size()) : reason;
        } else {
            const fs::path image_path = folder / actual_file(c.name);
            Result<ImageF> image = read_image(image_path);
            if (!image) json_io::fail(p + ".actual", image.error().message);
            c.actual = to_image8(*image);
        }
        // The same comparison again, from the files: a golden that changed since the shard ran
        // would make the merged report disagree with the shard's, so that is an error, not a
        // silent new verdict.
        judge_case(c, render_error);
        if (int(c.comparison.code) != code || c.status != status)
            json_io::fail(p, "the shard reported " + std::string(case_status_name(status)) + " for " + c.name +
                                 ", comparing again gives " + case_status_name(c.status) + " (did " + c.golden +
                                 " change since the shard ran?)");
        c.compare_seconds = compare_seconds;
        c.comparison.seconds = c.render_seconds + c.compare_seconds;
        r.cases.push_back(std::move(c));
    }
    r.exit_code = suite_exit_code(r.cases);
    return r;
}

} // namespace

Result<SuiteReport> read_suite_report(const fs::path& folder) {
    const fs::path path = folder / "report.json";
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        return input_error(path.string() + ": no shard report here (glint check --out writes it)");
    const uintmax_t size = fs::file_size(path, ec);
    if (ec || size > (uintmax_t(1) << 30)) return input_error(path.string() + ": too large or unreadable");
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    try {
        return parse_report(json_io::parse_json(text.str(), 16), folder);
    } catch (const json_io::FieldError& e) {
        std::string where = path.string();
        if (e.line > 0) where += ":" + std::to_string(e.line) + ":" + std::to_string(e.column);
        return input_error(where + ": " + (e.path.empty() ? "" : e.path + ": ") + e.what);
    } catch (const nlohmann::json::exception& e) {
        return input_error(path.string() + ": cannot read the report: " + e.what());
    }
}

Result<SuiteReport> merge_reports(std::vector<SuiteReport> shards) {
    if (shards.empty()) return input_error("--merge: no shard reports");
    const SuiteReport& first = shards.front();
    SuiteReport merged;
    merged.suite = first.suite;
    merged.manifest = first.manifest;
    merged.suite_size = first.suite_size;
    merged.orphans = first.orphans;
    std::set<size_t> ks;
    for (const SuiteReport& s : shards) {
        if (!s.shard)
            return input_error("--merge: the report of suite " + s.suite + " is not a shard's (it has no \"shard\")");
        if (s.suite != first.suite || s.manifest != first.manifest || s.suite_size != first.suite_size)
            return input_error("--merge: shards of different suites: " + first.manifest + " (" +
                               std::to_string(first.suite_size) + " cases) and " + s.manifest + " (" +
                               std::to_string(s.suite_size) + " cases)");
        if (s.shard->count != first.shard->count)
            return input_error("--merge: shards of different counts: " + std::to_string(first.shard->count) + " and " +
                               std::to_string(s.shard->count));
        if (!ks.insert(s.shard->index).second)
            return input_error("--merge: shard " + std::to_string(s.shard->index) + "/" +
                               std::to_string(s.shard->count) + " is given twice");
    }
    if (ks.size() != first.shard->count) {
        std::string missing;
        for (size_t k = 1; k <= first.shard->count; ++k)
            if (!ks.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
        return input_error("--merge: shard(s) " + missing + " of " + std::to_string(first.shard->count) + " missing");
    }
    std::map<size_t, std::pair<size_t, CaseResult>> by_index; // index -> (shard K, case)
    for (SuiteReport& s : shards)
        for (CaseResult& c : s.cases) {
            if (c.index >= merged.suite_size)
                return input_error("--merge: shard " + std::to_string(s.shard->index) + " has case #" +
                                   std::to_string(c.index) + " of a " + std::to_string(merged.suite_size) +
                                   "-case suite");
            if (auto it = by_index.find(c.index); it != by_index.end())
                return input_error("--merge: case " + c.name + " is in shard " + std::to_string(it->second.first) +
                                   " and in shard " + std::to_string(s.shard->index));
            by_index.emplace(c.index, std::pair{s.shard->index, std::move(c)});
        }
    if (by_index.size() != merged.suite_size) {
        std::string missing;
        for (size_t i = 0, n = 0; i < merged.suite_size && n < 10; ++i)
            if (!by_index.count(i)) missing += (n++ ? ", #" : "#") + std::to_string(i);
        return input_error("--merge: " + std::to_string(merged.suite_size - by_index.size()) +
                           " case(s) in no shard (" + missing + ")");
    }
    for (auto& [index, entry] : by_index) merged.cases.push_back(std::move(entry.second));
    merged.exit_code = suite_exit_code(merged.cases);
    return merged;
}

} // namespace glint
