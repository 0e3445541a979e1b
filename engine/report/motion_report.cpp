#include "report/motion_report.h"

#include "report/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace glint {

namespace {

// Fixed precision so that the files are byte-identical across runs; NaN as `nan_text`.
std::string num(double v, const char* nan_text = "") {
    if (std::isnan(v)) return nan_text;
    char b[32];
    std::snprintf(b, sizeof b, "%.4f", v);
    return b;
}

Image8 shrink(const Image8& img, int cell) {
    int f = std::max(1, (std::max(img.width, img.height) + cell - 1) / cell);
    if (f == 1) return img;
    Image8 out(img.width / f, img.height / f);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < 4; ++c) {
                int sum = 0;
                for (int j = 0; j < f; ++j)
                    for (int i = 0; i < f; ++i) sum += img.at(x * f + i, y * f + j)[c];
                out.at(x, y)[c] = uint8_t((sum + f * f / 2) / (f * f));
            }
    return out;
}

} // namespace

const char* const motion_chart_names[4] = {"motion_peak", "motion_position", "motion_flash", "motion_edge"};

std::string motion_config_name(const Configuration& config) {
    std::string n = shading_name(config.shading);
    if (config.tessellation > 0) n += " L" + std::to_string(config.tessellation);
    return n;
}

std::string motion_csv(const MotionStudy& study) {
    std::ostringstream s;
    s << "config,shading,level,frame,peak_255,truth_peak_255,flicker_255,x,y,truth_x,truth_y,position_error_px,"
         "step_error_px,edge_offset_px,edge_crawl_px,flash_255,flash_area_pct,mean_error_255\n";
    for (size_t i = 0; i < study.configs.size(); ++i)
        for (const StabilityFrame& f : study.meters[i].frames())
            s << motion_config_name(study.configs[i]) << "," << shading_name(study.configs[i].shading) << ","
              << study.configs[i].tessellation << "," << f.frame << "," << num(f.peak) << "," << num(f.truth_peak)
              << "," << num(f.flicker) << "," << num(f.x) << "," << num(f.y) << "," << num(f.truth_x) << ","
              << num(f.truth_y) << "," << num(f.position_error) << "," << num(f.step_error) << "," << num(f.edge_offset)
              << "," << num(f.edge_crawl) << "," << num(f.flash) << "," << num(f.flash_area) << "," << num(f.mean_error)
              << "\n";
    return s.str();
}

std::string motion_json(const MotionStudy& study, const std::string& description, int width, int height) {
    std::ostringstream s;
    std::string d;
    for (char c : description) d += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    int frames = study.meters.empty() ? 0 : int(study.meters[0].frames().size());
    s << "{\n  \"motion\": \"" << d << "\",\n  \"width\": " << width << ",\n  \"height\": " << height
      << ",\n  \"frames\": " << frames << ",\n  \"truth_ms\": " << num(study.truth_ms)
      << ",\n  \"render_ms\": " << num(study.render_ms) << ",\n  \"configs\": [\n";
    for (size_t i = 0; i < study.configs.size(); ++i) {
        StabilitySummary m = study.meters[i].summary();
        s << "    {\"name\": \"" << motion_config_name(study.configs[i]) << "\", \"shading\": \""
          << shading_name(study.configs[i].shading) << "\", \"level\": " << study.configs[i].tessellation
          << ", \"summary\": {\"flicker_rms_255\": " << num(m.flicker_rms)
          << ", \"flicker_max_255\": " << num(m.flicker_max) << ", \"peak_swing_255\": " << num(m.peak_swing)
          << ", \"position_rms_px\": " << num(m.position_rms) << ", \"position_max_px\": " << num(m.position_max)
          << ", \"step_rms_px\": " << num(m.step_rms) << ", \"step_max_px\": " << num(m.step_max)
          << ", \"edge_offset_mean_px\": " << num(m.edge_offset_mean)
          << ", \"edge_offset_max_px\": " << num(m.edge_offset_max) << ", \"crawl_rms_px\": " << num(m.crawl_rms)
          << ", \"crawl_max_px\": " << num(m.crawl_max) << ", \"flash_rms_255\": " << num(m.flash_rms)
          << ", \"flash_max_255\": " << num(m.flash_max) << ", \"flash_area_pct\": " << num(m.flash_area)
          << ", \"mean_error_255\": " << num(m.mean_error) << ", \"highlight_frames\": " << m.highlight_frames
          << ", \"edge_frames\": " << m.edge_frames << "}}" << (i + 1 < study.configs.size() ? "," : "") << "\n";
    }
    s << "  ]\n}\n";
    return s.str();
}

std::vector<Chart> motion_charts(const MotionStudy& study, const std::string& title) {
    struct Spec {
        const char* what;
        const char* y_label;
        double StabilityFrame::*field;
    };
    const Spec specs[4] = {
        {"peak highlight luminance", "peak luminance (1/255)", &StabilityFrame::peak},
        {"highlight position error", "centroid distance from the truth's (px)", &StabilityFrame::position_error},
        {"flash", "largest pixel jump not in the truth (1/255)", &StabilityFrame::flash},
        {"spot edge offset", "lit-area edge distance from the truth's (px)", &StabilityFrame::edge_offset},
    };
    std::vector<Chart> charts;
    for (int c = 0; c < 4; ++c) {
        Chart ch;
        ch.title = title + ": " + specs[c].what + " per frame";
        ch.x_label = "frame";
        ch.y_label = specs[c].y_label;
        ch.log_x = ch.log_y = false;
        ch.join_series = true;
        ch.highlight_name.clear();
        // The truth is series 0, drawn first so that a method that tracks it stays visible on top;
        // its own position error, flash and edge offset are 0 by definition.
        ch.series.push_back("truth");
        if (!study.meters.empty())
            for (const StabilityFrame& f : study.meters[0].frames())
                ch.points.push_back({double(f.frame), c == 0 ? f.truth_peak : 0.0, 0, "", false});
        for (size_t i = 0; i < study.configs.size(); ++i) {
            ch.series.push_back(motion_config_name(study.configs[i]));
            for (const StabilityFrame& f : study.meters[i].frames())
                if (!std::isnan(f.*specs[c].field))
                    ch.points.push_back({double(f.frame), f.*specs[c].field, int(i) + 1, "", false});
        }
        charts.push_back(std::move(ch));
    }
    return charts;
}

Image8 motion_strip(const MotionStudy& study, const std::string& title, int cell) {
    std::vector<SheetCell> cells;
    int cell_w = 1, cell_h = 1;
    for (size_t row = 0; row < study.strip.size(); ++row) {
        std::string name = row == 0 ? "truth" : motion_config_name(study.configs[row - 1]);
        for (size_t j = 0; j < study.strip[row].size(); ++j) {
            Image8 small = shrink(study.strip[row][j], cell);
            cell_w = std::max(cell_w, small.width), cell_h = std::max(cell_h, small.height);
            cells.push_back({std::move(small), name + " f" + std::to_string(study.strip_frames[j])});
        }
    }
    return contact_sheet(title, cells, int(study.strip_frames.size()), cell_w, cell_h);
}

std::string motion_table(const MotionStudy& study) {
    std::ostringstream s;
    char b[256];
    std::snprintf(b, sizeof b, "%-12s %9s %9s %9s %9s %9s %9s %9s %9s %9s %9s\n", "config", "flick_rms", "flick_max",
                  "swing", "pos_rms", "step_rms", "edge_mean", "crawl_rms", "flash_max", "flash_pct", "mean_err");
    s << b;
    for (size_t i = 0; i < study.configs.size(); ++i) {
        StabilitySummary m = study.meters[i].summary();
        std::snprintf(b, sizeof b, "%-12s %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f\n",
                      motion_config_name(study.configs[i]).c_str(), m.flicker_rms, m.flicker_max, m.peak_swing,
                      m.position_rms, m.step_rms, m.edge_offset_mean, m.crawl_rms, m.flash_max, m.flash_area,
                      m.mean_error);
        s << b;
    }
    return s.str();
}

} // namespace glint
