#include "report/chart.h"

#include "report/canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace glint {

namespace {

// Okabe & Ito (2008), "Color Universal Design": distinguishable with the common colour-vision
// deficiencies.
const canvas::Rgb kPalette[] = {{230, 159, 0}, {86, 180, 233}, {0, 158, 115}, {204, 121, 167},
                                {213, 94, 0},  {0, 114, 178},  {240, 228, 66}};

std::string hex(canvas::Rgb c) {
    char b[8];
    std::snprintf(b, sizeof b, "#%02x%02x%02x", c[0], c[1], c[2]);
    return b;
}

std::string escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '<')
            o += "&lt;";
        else if (c == '>')
            o += "&gt;";
        else if (c == '&')
            o += "&amp;";
        else if (c == '"')
            o += "&quot;";
        else
            o += c;
    }
    return o;
}

std::string tick_text(double v) {
    char b[32];
    if (std::abs(v) < 1e-12) v = 0; // a tick computed as -0 or 1e-17
    if (v != 0 && (std::abs(v) < 0.01 || std::abs(v) >= 10000))
        std::snprintf(b, sizeof b, "%.0e", v);
    else
        std::snprintf(b, sizeof b, "%g", v);
    return b;
}

// Plot geometry shared by both outputs.
struct Layout {
    double left = 80, right = 170, top = 50, bottom = 60;
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1; // data range (log10 when log)
    const Chart* c = nullptr;
    double tx(double x) const { return c->log_x ? std::log10(std::max(x, 1e-12)) : x; }
    double ty(double y) const { return c->log_y ? std::log10(std::max(y, 1e-12)) : y; }
    double px(double x) const { return left + (tx(x) - x0) / (x1 - x0) * (c->width - left - right); }
    double py(double y) const { return c->height - bottom - (ty(y) - y0) / (y1 - y0) * (c->height - top - bottom); }
    std::vector<double> ticks(bool x_axis) const {
        double lo = x_axis ? x0 : y0, hi = x_axis ? x1 : y1;
        bool log = x_axis ? c->log_x : c->log_y;
        std::vector<double> t;
        if (log) {
            for (int e = int(std::floor(lo)); e <= int(std::ceil(hi)); ++e)
                for (int m : {1, 2, 5}) {
                    double v = m * std::pow(10.0, e);
                    if (std::log10(v) >= lo - 1e-9 && std::log10(v) <= hi + 1e-9) t.push_back(v);
                }
        } else {
            double step = std::pow(10.0, std::floor(std::log10((hi - lo) / 5)));
            for (double v = std::ceil(lo / step) * step; v <= hi + 1e-12; v += step) t.push_back(v);
        }
        return t;
    }
};

Layout layout(const Chart& c) {
    Layout l;
    l.c = &c;
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const ChartPoint& p : c.points) {
        xmin = std::min(xmin, l.tx(p.x)), xmax = std::max(xmax, l.tx(p.x));
        ymin = std::min(ymin, l.ty(p.y)), ymax = std::max(ymax, l.ty(p.y));
    }
    if (c.points.empty()) xmin = ymin = 0, xmax = ymax = 1;
    double padx = std::max((xmax - xmin) * 0.06, 0.05), pady = std::max((ymax - ymin) * 0.06, 0.05);
    l.x0 = xmin - padx, l.x1 = xmax + padx, l.y0 = ymin - pady, l.y1 = ymax + pady;
    return l;
}

// One series' points in x order (join_series).
std::vector<const ChartPoint*> series_points(const Chart& c, int series) {
    std::vector<const ChartPoint*> f;
    for (const ChartPoint& p : c.points)
        if (p.series == series) f.push_back(&p);
    std::stable_sort(f.begin(), f.end(), [](const ChartPoint* a, const ChartPoint* b) { return a->x < b->x; });
    return f;
}

std::vector<const ChartPoint*> front(const Chart& c) {
    std::vector<const ChartPoint*> f;
    for (const ChartPoint& p : c.points)
        if (p.highlight) f.push_back(&p);
    std::sort(f.begin(), f.end(), [](const ChartPoint* a, const ChartPoint* b) { return a->x < b->x; });
    return f;
}

} // namespace

std::string chart_svg(const Chart& c) {
    Layout l = layout(c);
    std::ostringstream s;
    double W = c.width, H = c.height;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
      << " " << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    s << "<text x=\"" << W / 2 << "\" y=\"28\" text-anchor=\"middle\" font-size=\"16\">" << escape(c.title)
      << "</text>\n";
    double px0 = l.left, px1 = W - l.right, py0 = l.top, py1 = H - l.bottom;
    for (double t : l.ticks(true)) {
        double x = l.px(t);
        s << "<line x1=\"" << x << "\" y1=\"" << py0 << "\" x2=\"" << x << "\" y2=\"" << py1
          << "\" stroke=\"#e4e4e4\"/>\n";
        s << "<text x=\"" << x << "\" y=\"" << py1 + 16 << "\" text-anchor=\"middle\">" << tick_text(t) << "</text>\n";
    }
    for (double t : l.ticks(false)) {
        double y = l.py(t);
        s << "<line x1=\"" << px0 << "\" y1=\"" << y << "\" x2=\"" << px1 << "\" y2=\"" << y
          << "\" stroke=\"#e4e4e4\"/>\n";
        s << "<text x=\"" << px0 - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">" << tick_text(t) << "</text>\n";
    }
    s << "<rect x=\"" << px0 << "\" y=\"" << py0 << "\" width=\"" << px1 - px0 << "\" height=\"" << py1 - py0
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
    s << "<text x=\"" << (px0 + px1) / 2 << "\" y=\"" << H - 18 << "\" text-anchor=\"middle\">" << escape(c.x_label)
      << "</text>\n";
    s << "<text transform=\"translate(20," << (py0 + py1) / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
      << escape(c.y_label) << "</text>\n";
    auto f = front(c);
    if (f.size() > 1) {
        s << "<polyline fill=\"none\" stroke=\"#222\" stroke-width=\"1.5\" stroke-dasharray=\"5,3\" points=\"";
        for (const ChartPoint* p : f) s << l.px(p->x) << "," << l.py(p->y) << " ";
        s << "\"/>\n";
    }
    if (c.join_series)
        for (size_t i = 0; i < c.series.size(); ++i) {
            auto pts = series_points(c, int(i));
            if (pts.size() < 2) continue;
            s << "<polyline fill=\"none\" stroke=\"" << hex(kPalette[i % 7]) << "\" stroke-width=\"1.5\" points=\"";
            for (const ChartPoint* p : pts) s << l.px(p->x) << "," << l.py(p->y) << " ";
            s << "\"/>\n";
        }
    for (const ChartPoint& p : c.points) {
        std::string col = hex(kPalette[p.series % 7]);
        double r = p.highlight ? 6 : c.join_series ? 2 : 4;
        s << "<circle cx=\"" << l.px(p.x) << "\" cy=\"" << l.py(p.y) << "\" r=\"" << r << "\" fill=\"" << col << "\""
          << (p.highlight ? " stroke=\"#222\" stroke-width=\"1.5\"" : "") << "><title>" << escape(p.label)
          << "</title></circle>\n";
        if (!p.label.empty())
            s << "<text x=\"" << l.px(p.x) + 7 << "\" y=\"" << l.py(p.y) - 5 << "\" font-size=\"9\" fill=\"#333\">"
              << escape(p.label) << "</text>\n";
    }
    double lx = W - l.right + 14, ly = l.top + 10;
    for (size_t i = 0; i < c.series.size(); ++i, ly += 20) {
        s << "<circle cx=\"" << lx << "\" cy=\"" << ly << "\" r=\"5\" fill=\"" << hex(kPalette[i % 7]) << "\"/>\n";
        s << "<text x=\"" << lx + 12 << "\" y=\"" << ly + 4 << "\">" << escape(c.series[i]) << "</text>\n";
    }
    if (!c.highlight_name.empty()) {
        s << "<line x1=\"" << lx - 8 << "\" y1=\"" << ly << "\" x2=\"" << lx + 8 << "\" y2=\"" << ly
          << "\" stroke=\"#222\" stroke-dasharray=\"5,3\"/>\n";
        s << "<text x=\"" << lx + 12 << "\" y=\"" << ly + 4 << "\">" << escape(c.highlight_name) << "</text>\n";
    }
    s << "</svg>\n";
    return s.str();
}

Image8 chart_png(const Chart& c) {
    Layout l = layout(c);
    Image8 img(c.width, c.height);
    canvas::fill(img, {255, 255, 255});
    const canvas::Rgb grid{228, 228, 228}, ink{60, 60, 60}, text{40, 40, 40};
    int px0 = int(l.left), px1 = int(c.width - l.right), py0 = int(l.top), py1 = int(c.height - l.bottom);
    canvas::text(img, (c.width - canvas::text_width(c.title, 2)) / 2, 14, c.title, text, 2);
    for (double t : l.ticks(true)) {
        double x = l.px(t);
        canvas::line(img, x, py0, x, py1, grid);
        std::string s = tick_text(t);
        canvas::text(img, int(x) - canvas::text_width(s) / 2, py1 + 6, s, text);
    }
    for (double t : l.ticks(false)) {
        double y = l.py(t);
        canvas::line(img, px0, y, px1, y, grid);
        std::string s = tick_text(t);
        canvas::text(img, px0 - 6 - canvas::text_width(s), int(y) - 3, s, text);
    }
    canvas::line(img, px0, py0, px1, py0, ink);
    canvas::line(img, px0, py1, px1, py1, ink);
    canvas::line(img, px0, py0, px0, py1, ink);
    canvas::line(img, px1, py0, px1, py1, ink);
    canvas::text(img, (px0 + px1 - canvas::text_width(c.x_label)) / 2, c.height - 24, c.x_label, text);
    canvas::text(img, 8, py0 - 16, c.y_label, text);
    auto f = front(c);
    for (size_t i = 1; i < f.size(); ++i)
        canvas::line(img, l.px(f[i - 1]->x), l.py(f[i - 1]->y), l.px(f[i]->x), l.py(f[i]->y), {34, 34, 34}, 2);
    if (c.join_series)
        for (size_t i = 0; i < c.series.size(); ++i) {
            auto pts = series_points(c, int(i));
            for (size_t j = 1; j < pts.size(); ++j)
                canvas::line(img, l.px(pts[j - 1]->x), l.py(pts[j - 1]->y), l.px(pts[j]->x), l.py(pts[j]->y),
                             kPalette[i % 7], 2);
        }
    for (const ChartPoint& p : c.points) {
        if (p.highlight) canvas::disc(img, l.px(p.x), l.py(p.y), 7, {34, 34, 34});
        canvas::disc(img, l.px(p.x), l.py(p.y), p.highlight ? 5 : c.join_series ? 2 : 4, kPalette[p.series % 7]);
        canvas::text(img, int(l.px(p.x)) + 7, int(l.py(p.y)) - 10, p.label, {90, 90, 90});
    }
    int lx = c.width - int(l.right) + 14, ly = int(l.top) + 10;
    for (size_t i = 0; i < c.series.size(); ++i, ly += 20) {
        canvas::disc(img, lx, ly, 5, kPalette[i % 7]);
        canvas::text(img, lx + 12, ly - 3, c.series[i], text);
    }
    if (!c.highlight_name.empty()) {
        canvas::line(img, lx - 8, ly, lx + 8, ly, {34, 34, 34}, 2);
        canvas::text(img, lx + 12, ly - 3, c.highlight_name, text);
    }
    return img;
}

} // namespace glint
