// Scatter charts (SVG and PNG from one layout): points in series, optional log axes, labelled
// points, and a highlighted subset joined by a line (the Pareto front of a sweep). With
// join_series, each series' points are joined in x order (a per-frame line chart: glint motion).
#pragma once

#include <glint/image.h>

#include <string>
#include <vector>

namespace glint {

struct ChartPoint {
    double x = 0, y = 0;
    int series = 0;
    std::string label;
    bool highlight = false; // drawn larger, outlined, and joined in x order
};

struct Chart {
    std::string title, x_label, y_label;
    bool log_x = true, log_y = true;
    std::vector<std::string> series; // legend names; colours from the Okabe-Ito palette
    std::vector<ChartPoint> points;
    std::string highlight_name = "Pareto front"; // legend entry for the highlight line; empty: none
    bool join_series = false;                    // join each series' points in x order, small dots
    int width = 900, height = 600;
};

std::string chart_svg(const Chart& chart);
Image8 chart_png(const Chart& chart);

} // namespace glint
