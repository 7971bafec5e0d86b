#include "image/image_writer.h"

#include <algorithm>
#include <cctype>

#include "image/exr_writer.h"
#include "image/png_writer.h"

namespace illum {

ImageFormat formatOf(const std::string& path) {
    const std::string suffix = ".exr";
    if (path.size() < suffix.size())
        return ImageFormat::Png;
    const bool exr = std::equal(suffix.begin(), suffix.end(), path.end() - long(suffix.size()),
                                [](char a, char b) { return a == std::tolower((unsigned char)b); });
    return exr ? ImageFormat::Exr : ImageFormat::Png;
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
