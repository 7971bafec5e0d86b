// The contact sheet of `illum compare --passes`: the beauty image beside each of its terms, each
// labelled with its formula -- the lecture's equation as a picture.
// In: a render with its passes (render_passes.h). Out: a labelled sheet.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"
#include "render_passes.h"

namespace illum {

/// The caption of a pass: its name and its formula.
std::vector<std::string> passCaption(const Pass& pass);

/// The beauty (toned as a PNG of it would be) and each pass as its PNG shows it (passPicture), in
/// rows of four, labelled.
Image passesSheet(const PassRender& render, const RenderOptions& options);

} // namespace illum
