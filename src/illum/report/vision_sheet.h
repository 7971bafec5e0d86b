// The contact sheet of `illum compare --vision`: one render as each kind of colour vision sees
// it, for a teacher to show why colour coding by red and green alone fails.
// In: the toned render (normal vision) and the eyes to show. Out: a labelled sheet.
#pragma once

#include <string>
#include <vector>

#include "image/eye.h"
#include "image/image.h"

namespace illum {

/// Every vision once (the anomalous trichromacies at severity 0.5), the dichromacies by both
/// models, each with `base`'s filter.
std::vector<Eye> everyVision(const Eye& base);

/// The caption of an eye: its vision (with the severity where it has one), how it is simulated,
/// and its filter where it has one.
std::vector<std::string> visionCaption(const Eye& eye);

/// `toned` as each of `eyes` sees it, in rows of four, labelled.
Image visionSheet(const Image& toned, const std::vector<Eye>& eyes);

} // namespace illum
