#include "report/vision_sheet.h"

#include <cstdio>

#include "image/contact_sheet.h"
#include "render_options.h"

namespace illum {

std::vector<Eye> everyVision(const Eye& base) {
    auto eye = [&](Vision vision, VisionModel model, std::optional<float> severity) {
        Eye e = base;
        e.vision = vision;
        e.model = model;
        e.severity = severity;
        return e;
    };
    std::vector<Eye> eyes = {eye(Vision::Normal, VisionModel::Machado, {})};
    for (Vision v : {Vision::Protanopia, Vision::Deuteranopia, Vision::Tritanopia})
        eyes.push_back(eye(v, VisionModel::Machado, {}));
    eyes.push_back(eye(Vision::Achromatopsia, VisionModel::Machado, {}));
    for (Vision v : {Vision::Protanopia, Vision::Deuteranopia, Vision::Tritanopia})
        eyes.push_back(eye(v, VisionModel::Brettel, {}));
    for (Vision v : {Vision::Protanomaly, Vision::Deuteranomaly, Vision::Tritanomaly})
        eyes.push_back(eye(v, VisionModel::Machado, 0.5f));
    return eyes;
}

std::vector<std::string> visionCaption(const Eye& eye) {
    std::string name = nameOf(kVisionNames, eye.vision);
    if (eye.severity) {
        char severity[32];
        std::snprintf(severity, sizeof severity, " %g", double(*eye.severity));
        name += severity;
    }
    const char* how = eye.vision == Vision::Normal          ? "as rendered"
                      : eye.vision == Vision::Achromatopsia ? "Rec. 709 luminance"
                      : eye.model == VisionModel::Brettel   ? "Brettel et al. 1997"
                                                            : "Machado et al. 2009";
    std::vector<std::string> caption = {name, how};
    if (eye.filter != Colour(1)) {
        char filter[96];
        std::snprintf(filter, sizeof filter, "through the filter %g, %g, %g", double(eye.filter.r),
                      double(eye.filter.g), double(eye.filter.b));
        caption.push_back(filter);
    }
    return caption;
}

Image visionSheet(const Image& toned, const std::vector<Eye>& eyes) {
    std::vector<Captioned> cells;
    for (const Eye& eye : eyes) {
        Captioned cell{toned, visionCaption(eye)};
        applyVision(cell.image.pixels.data(), cell.image.pixels.size(), VisionSimulation(eye));
        cells.push_back(std::move(cell));
    }
    Font font;
    return contactSheet(cells, 4, font);
}

} // namespace illum
