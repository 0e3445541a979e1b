// Report drawing: text must not lose glyphs at the end of a string (stb_easy_font truncates
// silently when its vertex buffer is short).
#include "report/canvas.h"

#include <gtest/gtest.h>

#include <cstring>

namespace glint {
namespace {

TEST(Canvas, LastGlyphOfALongStringIsDrawnLikeTheFirst) {
    const std::string s = "8888888888888888";
    Image8 img(400, 20);
    canvas::fill(img, {0, 0, 0});
    canvas::text(img, 0, 0, s, {255, 255, 255});
    int advance = canvas::text_width("88") - canvas::text_width("8");
    ASSERT_GT(advance, 0);
    int last = advance * int(s.size() - 1), lit = 0;
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < advance; ++x) {
            EXPECT_EQ(img.at(x, y)[0], img.at(last + x, y)[0]) << x << "," << y;
            lit += img.at(x, y)[0] != 0;
        }
    EXPECT_GT(lit, 10); // the glyph is there at all
}

} // namespace
} // namespace glint
