#include "report/contact_sheet.h"

#include "report/canvas.h"

#include <algorithm>
#include <sstream>

namespace glint {

namespace {

constexpr int kMargin = 12;
constexpr int kLineHeight = 12; // stb_easy_font glyphs are ~7 px tall at scale 1, plus leading
constexpr int kMaxLines = 3;
constexpr int kCharWidth = 6; // average advance at scale 1; used for wrapping only

std::vector<std::string> wrap(const std::string& text, int width_px) {
    int per_line = std::max(8, width_px / kCharWidth);
    std::vector<std::string> lines;
    std::istringstream words(text);
    std::string word, line;
    while (words >> word) {
        if (!line.empty() && int(line.size() + 1 + word.size()) > per_line) {
            lines.push_back(line);
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
    }
    if (!line.empty()) lines.push_back(line);
    if (int(lines.size()) > kMaxLines) {
        lines.resize(kMaxLines);
        lines.back() += "...";
    }
    return lines;
}

} // namespace

Image8 contact_sheet(const std::string& title, const std::vector<SheetCell>& cells, int columns, int cell_width,
                     int cell_height) {
    columns = std::max(1, std::min(columns, int(cells.size())));
    int rows = (int(cells.size()) + columns - 1) / columns;
    int title_height = title.empty() ? 0 : 2 * kLineHeight + kMargin;
    int label_height = kMaxLines * kLineHeight + 4;
    int pitch_x = cell_width + kMargin, pitch_y = cell_height + label_height + kMargin;
    Image8 sheet(kMargin + columns * pitch_x, kMargin + title_height + rows * pitch_y);
    canvas::fill(sheet, {24, 24, 24});
    if (!title.empty()) canvas::text(sheet, kMargin, kMargin, title, {235, 235, 235}, 2);
    for (size_t i = 0; i < cells.size(); ++i) {
        int cx = kMargin + int(i % columns) * pitch_x;
        int cy = kMargin + title_height + int(i / columns) * pitch_y;
        const Image8& img = cells[i].image;
        canvas::blit(sheet, img, cx + (cell_width - img.width) / 2, cy + (cell_height - img.height) / 2);
        int ly = cy + cell_height + 4;
        for (const std::string& line : wrap(cells[i].label, cell_width)) {
            canvas::text(sheet, cx, ly, line, {200, 200, 200}, 1);
            ly += kLineHeight;
        }
    }
    return sheet;
}

} // namespace glint
