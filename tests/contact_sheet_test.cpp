// Contact sheets: every caption stays inside its own cell, at any image size (at 64 x 64 the
// compare sheet's labels ran into each other).
#include <gtest/gtest.h>

#include "image/contact_sheet.h"

namespace illum {
namespace {

TEST(ContactSheet, ACaptionThatFitsIsKeptAtItsHeight) {
    Font font;
    const CaptionLine line = fitCaption(font, "zbuffer", 18, 400);
    EXPECT_EQ(line.text, "zbuffer");
    EXPECT_EQ(line.height, 18);
}

TEST(ContactSheet, ACaptionTooWideIsMadeSmallerThenCutShort) {
    Font font;
    const std::string text = "489 pixels differ from zbuffer";
    const int wide = font.width(text, 14);
    const CaptionLine smaller = fitCaption(font, text, 14, wide - 10);
    EXPECT_EQ(smaller.text, text);
    EXPECT_LT(smaller.height, 14);
    EXPECT_GE(smaller.height, kSmallestCaption);
    EXPECT_LE(font.width(smaller.text, smaller.height), wide - 10);

    const CaptionLine cut = fitCaption(font, text, 14, 40);
    EXPECT_EQ(cut.height, kSmallestCaption);
    ASSERT_GE(cut.text.size(), 3u);
    EXPECT_EQ(cut.text.substr(cut.text.size() - 3), "...");
    EXPECT_EQ(text.compare(0, cut.text.size() - 3, cut.text, 0, cut.text.size() - 3), 0);
    EXPECT_LE(font.width(cut.text, cut.height), 40);
}

// The compare sheet's captions under 64 x 64 images: the margin between two columns is
// background from top to bottom, so no caption reaches into its neighbour's cell.
TEST(ContactSheet, CaptionsOfSmallImagesStayInTheirCells) {
    Font font;
    std::vector<Captioned> cells;
    for (const char* name : {"zbuffer", "painter", "painter-naive", "scanline", "raycast"})
        cells.push_back({Image(64, 64, Colour(0.5f)),
                         {name, "1234 ms, 1234.5 MiB peak", "123456 pixels differ from zbuffer"}});
    const Image sheet = contactSheet(cells, 5, font);
    constexpr int kMargin = 12; // as contact_sheet.cpp lays it out
    const int cellWidth = std::max(64, kCaptionWidth);
    ASSERT_EQ(sheet.width, kMargin + 5 * (cellWidth + kMargin));
    int inked = 0;
    for (int column = 0; column < 5; ++column) {
        const int x0 = kMargin + column * (cellWidth + kMargin);
        for (int y = 0; y < sheet.height; ++y) {
            for (int x = x0 + cellWidth; x < x0 + cellWidth + kMargin; ++x)
                EXPECT_EQ(sheet.at(x, y), Colour(0.12f))
                    << "column " << column << " at " << x << ", " << y;
            for (int x = x0; x < x0 + cellWidth; ++x)
                inked += y >= kMargin + 64 && sheet.at(x, y) != Colour(0.12f);
        }
    }
    EXPECT_GT(inked, 0) << "the captions are drawn";
}

} // namespace
} // namespace illum
