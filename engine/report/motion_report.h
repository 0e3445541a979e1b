// What `glint motion` writes: the per-frame table (CSV), the summary (JSON), one per-frame chart per
// metric (report/chart.h) and the image strip (report/contact_sheet.h: one row per configuration
// under the truth's row, one column per kept frame).
#pragma once

#include "accuracy/motion_study.h"
#include "report/chart.h"

#include <glint/image.h>

#include <string>
#include <vector>

namespace glint {

// "flat", "gouraud L8" (the level is named when it is not 0).
std::string motion_config_name(const Configuration& config);

// One row per configuration and frame; NaN metrics are written as empty fields.
std::string motion_csv(const MotionStudy& study);
// {"motion": description, "width", "height", "frames", "truth_ms", "render_ms",
//  "configs": [{"name", "shading", "level", "summary": {...StabilitySummary...}}]}
std::string motion_json(const MotionStudy& study, const std::string& description, int width, int height);

// The per-frame charts, in this order (file stems in motion_chart_names): peak luminance, highlight
// position error, flash, edge offset. Series 0 is the truth (0 in all but the first), then the
// configurations in order.
std::vector<Chart> motion_charts(const MotionStudy& study, const std::string& title);
extern const char* const motion_chart_names[4];

// Frames shrunk by a whole factor to at most `cell` pixels on a side.
Image8 motion_strip(const MotionStudy& study, const std::string& title, int cell = 160);

// The summary as a fixed-width text table (the CLI prints it; README quotes it).
std::string motion_table(const MotionStudy& study);

} // namespace glint
