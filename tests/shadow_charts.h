// The shadow tests' numbers as charts: with GLINT_CHART_DIR set, a test writes its chart there as
// NAME.png (docs/charts/shadows/ holds the committed ones: see docs/shadows.md for the command).
// Without it nothing is written; the numbers are printed either way.
#pragma once

#include "report/chart.h"

#include <glint/image_io.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace glint::test {

inline void write_chart_if_asked(const std::string& name, const Chart& chart) {
    const char* dir = std::getenv("GLINT_CHART_DIR");
    if (!dir || !*dir) return;
    std::filesystem::create_directories(dir);
    (void)write_image(std::filesystem::path(dir) / (name + ".png"), chart_png(chart));
}

} // namespace glint::test
