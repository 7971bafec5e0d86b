#include "image/contact_sheet.h"

#include <algorithm>

namespace illum {

CaptionLine fitCaption(const Font& font, const std::string& text, int height, int width) {
    for (int h = height; h >= kSmallestCaption; --h)
        if (font.width(text, h) <= width)
            return {text, h};
    std::string cut = text;
    while (!cut.empty() && font.width(cut + "...", kSmallestCaption) > width) {
        cut.pop_back();
        while (!cut.empty() && (static_cast<unsigned char>(cut.back()) & 0xC0) == 0x80)
            cut.pop_back(); // a whole UTF-8 character at a time
        if (!cut.empty() && static_cast<unsigned char>(cut.back()) >= 0xC0)
            cut.pop_back();
    }
    return {cut.empty() ? "" : cut + "...", kSmallestCaption};
}

Image contactSheet(const std::vector<Captioned>& cells, int columns, const Font& font) {
    constexpr int kMargin = 12, kTitle = 18, kLine = 14;
    int cellWidth = kCaptionWidth, cellHeight = 0;
    std::size_t lines = 0;
    for (const Captioned& c : cells) {
        cellWidth = std::max(cellWidth, c.image.width);
        cellHeight = std::max(cellHeight, c.image.height);
        lines = std::max(lines, c.lines.size());
    }
    const int captionHeight = kTitle + 8 + int(lines > 0 ? lines - 1 : 0) * (kLine + 6) + 6;
    const int rows = (int(cells.size()) + columns - 1) / columns;
    const int across = std::min(columns, int(cells.size()));
    Image sheet(kMargin + across * (cellWidth + kMargin),
                kMargin + rows * (cellHeight + captionHeight + kMargin), Colour(0.12f));
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const int x0 = kMargin + int(i % columns) * (cellWidth + kMargin);
        const int y0 = kMargin + int(i / columns) * (cellHeight + captionHeight + kMargin);
        const Image& image = cells[i].image;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                sheet.at(x0 + x, y0 + y) = image.at(x, y);
        int baseline = y0 + cellHeight + kTitle + 4;
        for (std::size_t l = 0; l < cells[i].lines.size(); ++l) {
            // Only ever smaller than the line's height, so lines cannot overlap either.
            const CaptionLine line =
                fitCaption(font, cells[i].lines[l], l == 0 ? kTitle : kLine, cellWidth);
            font.draw(sheet, x0, baseline, line.text, line.height,
                      l == 0 ? Colour(1) : Colour(0.75f));
            baseline += kLine + 6;
        }
    }
    return sheet;
}

} // namespace illum
