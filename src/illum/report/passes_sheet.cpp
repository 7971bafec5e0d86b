#include "report/passes_sheet.h"

#include "image/contact_sheet.h"
#include "image/eye.h"
#include "image/tone.h"

namespace illum {

std::vector<std::string> passCaption(const Pass& pass) {
    return {passName(pass), passFormula(pass)};
}

Image passesSheet(const PassRender& render, const RenderOptions& options) {
    const float scale =
        options.tone == Tone::Normalize ? normalizeScale(largestChannel(render.beauty)) : 1.0f;
    Captioned beauty{render.beauty, {"beauty", "the sum of the linear passes"}};
    scaleAndClamp(beauty.image.pixels.data(), beauty.image.pixels.size(), scale);
    applyVision(beauty.image.pixels.data(), beauty.image.pixels.size(),
                VisionSimulation(options.eye));
    std::vector<Captioned> cells = {std::move(beauty)};
    for (const PassImage& pass : render.passes)
        cells.push_back({passPicture(pass, options, scale), passCaption(pass.pass)});
    Font font;
    return contactSheet(cells, 4, font);
}

} // namespace illum
