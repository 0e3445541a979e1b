// A contact sheet: images in a grid, each with a text label under it, and a title.
#pragma once

#include <glint/image.h>

#include <string>
#include <vector>

namespace glint {

struct SheetCell {
    Image8 image; // at most cell_width x cell_height; centred in its cell
    std::string label;
};

// Labels wrap at the cell width (up to three lines). Background dark grey, text light grey.
Image8 contact_sheet(const std::string& title, const std::vector<SheetCell>& cells, int columns, int cell_width,
                     int cell_height);

} // namespace glint
