#include <glint/compare_report.h>

#include "compare/comparison_json.h"
#include "report/heatmap.h"
#include "report/markup_escape.h"

#include <sstream>

namespace glint {

namespace {

bool is_error(DiffCode c) { return c == DiffCode::unreadable || int(c) >= int(DiffCode::usage); }

} // namespace

std::string diff_json(const std::vector<Comparison>& cs, const DiffPolicy& policy, DiffCode exit_code) {
    nlohmann::json j;
    j["exit_code"] = int(exit_code);
    j["verdict"] = diff_code_name(exit_code);
    j["policy"] = policy_json(policy);
    j["comparisons"] = nlohmann::json::array();
    for (const Comparison& c : cs) j["comparisons"].push_back(comparison_json(c));
    return j.dump(2) + "\n";
}

std::string junit_xml(const std::vector<Comparison>& cs, const std::string& suite, const std::string& classname,
                      const std::vector<std::string>& details) {
    size_t failures = 0, errors = 0;
    double total = 0.0;
    for (const Comparison& c : cs) {
        if (is_error(c.code))
            ++errors;
        else if (c.code != DiffCode::pass && c.code != DiffCode::warn)
            ++failures;
        total += c.seconds;
    }
    std::ostringstream s;
    s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"" << markup_escape(suite) << "\" tests=\""
      << cs.size() << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" time=\"" << total << "\">\n"
      << "  <testsuite name=\"" << markup_escape(suite) << "\" tests=\"" << cs.size() << "\" failures=\"" << failures
      << "\" errors=\"" << errors << "\" skipped=\"0\" time=\"" << total << "\">\n";
    for (size_t i = 0; i < cs.size(); ++i) {
        const Comparison& c = cs[i];
        s << "    <testcase classname=\"" << markup_escape(classname) << "\" name=\"" << markup_escape(c.name)
          << "\" time=\"" << c.seconds << "\"";
        if (c.code == DiffCode::pass) {
            s << "/>\n";
            continue;
        }
        std::string detail = "expected " + c.expected_path + "\nactual " + c.actual_path + "\n" + c.reason;
        if (i < details.size() && !details[i].empty()) detail += "\n" + details[i];
        s << ">\n";
        if (c.code == DiffCode::warn)
            s << "      <system-out>WARN: " << markup_escape(detail) << "</system-out>\n";
        else if (is_error(c.code))
            s << "      <error type=\"" << diff_code_name(c.code) << "\" message=\"" << markup_escape(c.reason) << "\">"
              << markup_escape(detail) << "</error>\n";
        else
            s << "      <failure type=\"" << diff_code_name(c.code) << "\" message=\"" << markup_escape(c.reason)
              << "\">" << markup_escape(detail) << "</failure>\n";
        s << "    </testcase>\n";
    }
    s << "  </testsuite>\n</testsuites>\n";
    return s.str();
}

Result<ReportEntry> report_entry(const Comparison& c) {
    ReportEntry e;
    e.name = c.name;
    e.expected_path = c.expected_path;
    e.actual_path = c.actual_path;
    e.code = c.code;
    e.reason = c.reason;
    e.metrics = c.metrics;
    if (c.expected && c.actual) {
        const Image8 map =
            error_heatmap(c.error, c.actual->width, c.actual->height, c.scale_max, c.mask.empty() ? nullptr : &c.mask);
        for (auto [image, out] : {std::pair{to_display(*c.expected), &e.expected_png},
                                  std::pair{to_display(*c.actual), &e.actual_png}, std::pair{map, &e.diff_png}}) {
            Result<std::vector<uint8_t>> bytes = png_bytes(image);
            if (!bytes) return bytes.error();
            *out = std::move(*bytes);
        }
        e.scale_max = c.scale_max;
        e.width = c.actual->width;
        e.height = c.actual->height;
    }
    return e;
}

} // namespace glint
