#include "image/image_writer.h"

#include <algorithm>
#include <cctype>
#include <string_view>

#include "image/exr_writer.h"
#include "image/png_writer.h"

namespace illum {

std::optional<ImageFormat> formatNamedBy(const std::string& path) {
    auto endsWith = [&](std::string_view suffix) {
        return path.size() >= suffix.size() &&
               std::equal(suffix.begin(), suffix.end(), path.end() - long(suffix.size()),
                          [](char a, char b) { return a == std::tolower((unsigned char)b); });
    };
    if (endsWith(".exr"))
        return ImageFormat::Exr;
    if (endsWith(".png"))
        return ImageFormat::Png;
    return std::nullopt;
}

ImageFormat formatOf(const std::string& path) {
    return formatNamedBy(path).value_or(ImageFormat::Png);
}

void writeImage(const Image& image, const std::string& path, Display display) {
    if (formatOf(path) == ImageFormat::Png) {
        writePng(image, path, display);
        return;
    }
    ExrWriter writer(path, image.width, image.height);
    for (int y = 0; y < image.height; ++y)
        writer.writeRow(&image.at(0, y));
    writer.commit();
}

} // namespace illum
