#include "report/html_report.h"

#include "io/image_io.h"
#include "report/heatmap.h"
#include "report/markup_escape.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <map>
#include <sstream>

namespace glint {

namespace {

std::string num(double v, int precision = 6) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (std::isnan(v)) return "n/a";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    return buf;
}

// Worst first; the order of a CI log: what needs looking at on top.
int severity(DiffCode c) {
    switch (c) {
    case DiffCode::runtime:
        return 6;
    case DiffCode::unreadable:
        return 5;
    case DiffCode::mismatch:
        return 4;
    case DiffCode::fail:
        return 3;
    case DiffCode::output:
        return 3;
    case DiffCode::usage:
        return 3;
    case DiffCode::bad_input:
        return 3;
    case DiffCode::warn:
        return 2;
    case DiffCode::pass:
        return 1;
    }
    return 0;
}

std::string status_of(const ReportEntry& e) { return e.status.empty() ? diff_code_name(e.code) : e.status; }

std::string css_class(DiffCode c) {
    std::string n = diff_code_name(c);
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    return n;
}

std::string data_uri(const std::vector<uint8_t>& png) {
    return "data:image/png;base64," + base64(png.data(), png.size());
}

void metrics_table(std::ostringstream& s, const Metrics& m) {
    const char* names[4] = {"R", "G", "B", "A"};
    s << "<table class=\"metrics\"><tr><th></th>";
    for (int c = 0; c < m.channels; ++c) s << "<th>" << names[c] << "</th>";
    s << "<th>all</th></tr>\n";
    auto row = [&](const char* label, auto get) {
        s << "<tr><th>" << label << "</th>";
        for (int c = 0; c < m.channels; ++c) s << "<td>" << num(get(m.channel[size_t(c)])) << "</td>";
        s << "<td>" << num(get(m.overall)) << "</td></tr>\n";
    };
    row("mean abs", [](const ChannelStats& c) { return c.mean_abs; });
    row("max abs", [](const ChannelStats& c) { return c.max_abs; });
    row("RMSE", [](const ChannelStats& c) { return c.rmse; });
    row("PSNR dB", [](const ChannelStats& c) { return c.psnr; });
    s << "</table>\n<ul class=\"facts\">";
    if (m.overall.x >= 0) {
        s << "<li>worst pixel (" << m.overall.x << ", " << m.overall.y << ") channel " << names[m.overall.channel]
          << ": expected (";
        for (int c = 0; c < 4; ++c) s << (c ? ", " : "") << num(m.worst_expected[size_t(c)]);
        s << ") actual (";
        for (int c = 0; c < 4; ++c) s << (c ? ", " : "") << num(m.worst_actual[size_t(c)]);
        s << ")</li>";
    }
    s << "<li>SSIM " << num(m.ssim) << "</li><li>pixels over 1/255: " << num(100.0 * m.over_1_255, 4)
      << "%, over 8/255: " << num(100.0 * m.over_8_255, 4) << "%</li><li>compared pixels " << m.compared_pixels
      << " of " << uint64_t(m.width) * uint64_t(m.height) << "</li>";
    if (m.nonfinite_pixels)
        s << "<li class=\"bad\">" << m.nonfinite_pixels << " NaN/Inf mismatch(es), first at (" << m.nonfinite_x << ", "
          << m.nonfinite_y << ")</li>";
    s << "</ul>\n";
}

const char* kStyle = R"(
body { font: 14px/1.4 system-ui, sans-serif; margin: 16px; background: #fafafa; color: #222; }
h1 { font-size: 20px; } h2 { font-size: 16px; margin: 0 0 6px; }
section.comparison { background: #fff; border: 1px solid #ddd; border-left: 6px solid #999; margin: 12px 0; padding: 10px; }
section.fail, section.mismatch, section.unreadable { border-left-color: #b2182b; }
section.warn { border-left-color: #e08214; } section.pass { border-left-color: #1b7837; }
.badge { display: inline-block; padding: 1px 6px; border-radius: 3px; color: #fff; font-size: 12px; background: #999; }
.fail .badge, .mismatch .badge, .unreadable .badge { background: #b2182b; }
.warn .badge { background: #e08214; } .pass .badge { background: #1b7837; }
.paths, .reason { color: #555; margin: 2px 0; }
table.metrics { border-collapse: collapse; margin: 6px 0; } table.metrics td, table.metrics th { border: 1px solid #ddd; padding: 2px 8px; text-align: right; }
.images { display: flex; flex-wrap: wrap; gap: 10px; align-items: flex-start; }
figure { margin: 0; } figcaption { font-size: 12px; color: #555; }
img { image-rendering: pixelated; max-width: 100%; height: auto; display: block; }
img.legend { image-rendering: auto; }
.slider-view { position: relative; display: inline-block; line-height: 0; }
.slider-view img.over { position: absolute; left: 0; top: 0; }
input.slider { display: block; }
#filters { margin: 8px 0; } #filters label { margin-right: 12px; }
img.thumb { width: 48px; height: auto; vertical-align: middle; }
.facts-extra { color: #555; margin: 2px 0; }
table.summary td { padding: 0 8px; }
)";

// Moves the slider and reads back which image is on top at 30% of the width. elementFromPoint
// honours clip-path, so this checks what a person would see, not just a style value.
const char* kScript = R"(
function glintSetSlider(section, value) {
  const slider = section.querySelector('input.slider');
  const over = section.querySelector('img.over');
  if (!slider || !over) return;
  slider.value = value;
  over.style.clipPath = 'inset(0 ' + (100 - Number(slider.value)) + '% 0 0)';
}
document.querySelectorAll('section.comparison').forEach(function (section) {
  const slider = section.querySelector('input.slider');
  if (slider) slider.addEventListener('input', function () { glintSetSlider(section, slider.value); });
});
document.querySelectorAll('img.thumb').forEach(function (thumb) {
  const section = document.getElementById(thumb.dataset.for);
  const source = section && (section.querySelector('img.actual') || section.querySelector('img.expected'));
  if (source) thumb.src = source.src; else thumb.remove();
});
function glintApplyFilters() {
  const shown = new Set();
  document.querySelectorAll('input.filter').forEach(function (box) { if (box.checked) shown.add(box.value); });
  const search = document.getElementById('search');
  const text = search ? search.value.toLowerCase() : '';
  document.querySelectorAll('section.comparison, tr.row').forEach(function (el) {
    const visible = shown.has(el.dataset.status) && el.dataset.name.toLowerCase().indexOf(text) >= 0;
    el.style.display = visible ? '' : 'none';
  });
}
document.querySelectorAll('input.filter').forEach(function (box) { box.addEventListener('change', glintApplyFilters); });
const glintSearch = document.getElementById('search');
if (glintSearch) glintSearch.addEventListener('input', glintApplyFilters);
function glintVisibleSections() {
  let n = 0;
  document.querySelectorAll('section.comparison').forEach(function (s) { if (s.style.display !== 'none' && s.getClientRects().length) ++n; });
  return n;
}
function glintVisibleAt(section, fraction) {
  const view = section.querySelector('.slider-view');
  view.scrollIntoView();
  const r = view.getBoundingClientRect();
  const el = document.elementFromPoint(r.left + fraction * r.width, r.top + r.height / 2);
  return el ? (el.classList.contains('over') ? 'over' : el.classList.contains('under') ? 'under' : el.tagName) : 'none';
}
function glintSelfTest() {
  const lines = [];
  document.querySelectorAll('section.comparison').forEach(function (section) {
    let line = 'section ' + section.dataset.name + ' ' + section.dataset.verdict;
    const slider = section.querySelector('input.slider');
    if (slider) {
      slider.value = 50; slider.dispatchEvent(new Event('input'));
      const at50 = glintVisibleAt(section, 0.3);
      slider.value = 10; slider.dispatchEvent(new Event('input'));
      const at10 = glintVisibleAt(section, 0.3);
      slider.value = 50; slider.dispatchEvent(new Event('input'));
      line += ' slider50=' + at50 + ' slider10=' + at10;
    } else {
      line += ' no-images';
    }
    lines.push(line);
  });
  const boxes = Array.from(document.querySelectorAll('input.filter'));
  boxes.forEach(function (only) {
    boxes.forEach(function (box) { box.checked = box === only; box.dispatchEvent(new Event('change')); });
    lines.push('filter ' + only.value + ' visible=' + glintVisibleSections());
  });
  boxes.forEach(function (box) { box.checked = true; box.dispatchEvent(new Event('change')); });
  const first = document.querySelector('section.comparison');
  const search = document.getElementById('search');
  if (first && search) {
    search.value = first.dataset.name; search.dispatchEvent(new Event('input'));
    lines.push('search ' + first.dataset.name + ' visible=' + glintVisibleSections());
    search.value = ''; search.dispatchEvent(new Event('input'));
  }
  const thumbs = Array.from(document.querySelectorAll('img.thumb'));
  lines.push('thumbs shown=' + thumbs.filter(function (t) { return t.complete && t.naturalWidth > 0; }).length + ' of ' + thumbs.length);
  const images = Array.from(document.querySelectorAll('img'));
  lines.push('images decoded=' + images.filter(function (t) { return t.complete && t.naturalWidth > 0; }).length + ' of ' + images.length);
  window.scrollTo(0, 0);
  document.getElementById('selftest').textContent = lines.join('\n') + '\nselftest done\n';
}
if (location.hash === '#selftest') window.addEventListener('load', glintSelfTest);
)";

} // namespace

std::string base64(const uint8_t* data, size_t size) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((size + 2) / 3 * 4);
    size_t i = 0;
    for (; i + 3 <= size; i += 3) {
        const uint32_t v = uint32_t(data[i]) << 16 | uint32_t(data[i + 1]) << 8 | data[i + 2];
        out += table[v >> 18];
        out += table[(v >> 12) & 63];
        out += table[(v >> 6) & 63];
        out += table[v & 63];
    }
    if (size - i == 1) {
        const uint32_t v = uint32_t(data[i]) << 16;
        out += table[v >> 18];
        out += table[(v >> 12) & 63];
        out += "==";
    } else if (size - i == 2) {
        const uint32_t v = uint32_t(data[i]) << 16 | uint32_t(data[i + 1]) << 8;
        out += table[v >> 18];
        out += table[(v >> 12) & 63];
        out += table[(v >> 6) & 63];
        out += '=';
    }
    return out;
}

Result<std::vector<uint8_t>> png_bytes(const Image8& image) {
    // In memory: no temporary file in /tmp to leave behind or to race on.
    return encode_png(image, 6);
}

std::string html_report(std::vector<ReportEntry> entries, const std::string& title) {
    std::stable_sort(entries.begin(), entries.end(), [](const ReportEntry& a, const ReportEntry& b) {
        if (severity(a.code) != severity(b.code)) return severity(a.code) > severity(b.code);
        return a.name < b.name;
    });
    std::map<DiffCode, size_t> counts;
    std::vector<std::string> statuses; // in page order
    for (const ReportEntry& e : entries) {
        ++counts[e.code];
        if (std::find(statuses.begin(), statuses.end(), status_of(e)) == statuses.end())
            statuses.push_back(status_of(e));
    }

    std::ostringstream s;
    s << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" << markup_escape(title)
      << "</title>\n<style>" << kStyle << "</style></head>\n<body>\n<h1>" << markup_escape(title) << "</h1>\n";
    s << "<p id=\"totals\">" << entries.size() << " comparison(s): " << counts[DiffCode::pass] << " passed, "
      << counts[DiffCode::warn] << " warned, " << entries.size() - counts[DiffCode::pass] - counts[DiffCode::warn]
      << " failed</p>\n<div id=\"filters\">show: ";
    for (const std::string& st : statuses) {
        size_t n = 0;
        for (const ReportEntry& e : entries) n += status_of(e) == st;
        s << "<label><input type=\"checkbox\" class=\"filter\" value=\"" << markup_escape(st) << "\" checked> "
          << markup_escape(st) << " (" << n << ")</label>";
    }
    s << "<label>name <input type=\"search\" id=\"search\" placeholder=\"filter by name\"></label></div>\n";
    s << "<table class=\"summary\">\n";
    for (size_t i = 0; i < entries.size(); ++i)
        s << "<tr class=\"row " << css_class(entries[i].code) << "\" data-name=\"" << markup_escape(entries[i].name)
          << "\" data-status=\"" << markup_escape(status_of(entries[i]))
          << "\"><td><img class=\"thumb\" alt=\"\" data-for=\"cmp-" << i << "\"></td><td><span class=\"badge\">"
          << markup_escape(status_of(entries[i])) << "</span></td><td><a href=\"#cmp-" << i << "\">"
          << markup_escape(entries[i].name) << "</a></td><td>"
          << (entries[i].timing.empty() ? "" : "<span class=\"t\">" + markup_escape(entries[i].timing) + "</span>")
          << "</td></tr>\n";
    s << "</table>\n";

    for (size_t i = 0; i < entries.size(); ++i) {
        const ReportEntry& e = entries[i];
        s << "<section class=\"comparison " << css_class(e.code) << "\" id=\"cmp-" << i << "\" data-name=\""
          << markup_escape(e.name) << "\" data-verdict=\"" << diff_code_name(e.code) << "\" data-status=\""
          << markup_escape(status_of(e)) << "\">\n<h2><span class=\"badge\">" << markup_escape(status_of(e))
          << "</span> " << markup_escape(e.name) << "</h2>\n<p class=\"paths\">expected "
          << markup_escape(e.expected_path) << " &middot; actual " << markup_escape(e.actual_path) << "</p>\n";
        if (!e.reason.empty()) s << "<p class=\"reason\">" << markup_escape(e.reason) << "</p>\n";
        for (const std::string& fact : e.facts) s << "<p class=\"facts-extra\">" << markup_escape(fact) << "</p>\n";
        if (!e.timing.empty())
            s << "<p class=\"facts-extra\">time <span class=\"t\">" << markup_escape(e.timing) << "</span></p>\n";
        if (e.metrics) metrics_table(s, *e.metrics);
        if (!e.expected_png.empty() && !e.actual_png.empty()) {
            // Small images are shown enlarged (whole multiples, pixelated) so a few pixels can be seen.
            const int zoom = e.width > 0 && e.width < 256 ? (256 + e.width - 1) / e.width : 1;
            const std::string size =
                "width=\"" + std::to_string(e.width * zoom) + "\" height=\"" + std::to_string(e.height * zoom) + "\"";
            const std::string expected = data_uri(e.expected_png), actual = data_uri(e.actual_png);
            s << "<div class=\"images\">\n<figure><figcaption>expected</figcaption><img class=\"expected\" "
                 "alt=\"expected\" "
              << size << " src=\"" << expected
              << "\"></figure>\n<figure><figcaption>actual</figcaption><img class=\"actual\" "
              << "alt=\"actual\" " << size << " src=\"" << actual << "\"></figure>\n";
            if (!e.diff_png.empty()) {
                s << "<figure><figcaption>diff (max over channels of |expected - actual|)</figcaption><img "
                     "class=\"diff\" "
                  << "alt=\"diff\" " << size << " src=\"" << data_uri(e.diff_png) << "\">";
                // The scale bar at 1:1 under the (possibly enlarged) map, as wide as the map is shown.
                Result<std::vector<uint8_t>> legend = png_bytes(with_scale_bar(Image8(e.width * zoom, 0), e.scale_max));
                if (legend) s << "<img class=\"legend\" alt=\"scale\" src=\"" << data_uri(*legend) << "\">";
                s << "</figure>\n";
            }
            s << "<figure><figcaption>slider: actual (left of the split) over expected</figcaption>\n"
              << "<div class=\"slider-view\"><img class=\"under\" alt=\"expected\" " << size << " src=\"" << expected
              << "\"><img class=\"over\" alt=\"actual\" " << size << " src=\"" << actual
              << "\" style=\"clip-path: inset(0 50% 0 0)\"></div>\n"
              << "<input type=\"range\" class=\"slider\" min=\"0\" max=\"100\" value=\"50\" style=\"width:"
              << e.width * zoom << "px; max-width:100%\" aria-label=\"share of actual shown\">"
              << "</figure>\n</div>\n";
        } else if (!e.actual_png.empty() || !e.expected_png.empty()) {
            // One side only (no golden yet, or sizes that differ): show what there is, as is.
            s << "<div class=\"images\">\n";
            for (auto [png, what] : {std::pair{&e.expected_png, "expected"}, std::pair{&e.actual_png, "actual"}})
                if (!png->empty())
                    s << "<figure><figcaption>" << what << "</figcaption><img class=\"" << what << "\" alt=\"" << what
                      << "\" src=\"" << data_uri(*png) << "\"></figure>\n";
            s << "</div>\n";
        }
        s << "</section>\n";
    }
    s << "<pre id=\"selftest\"></pre>\n<script>" << kScript << "</script>\n</body></html>\n";
    return s.str();
}

} // namespace glint
