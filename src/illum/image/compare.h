// Comparing two renders of the same scene (Embree's reference-image checks).
// In: two images of one size. Out: how many pixels differ and by how much; a difference image.
#pragma once

#include "image/image.h"
#include "image/tone.h"

namespace illum {

struct ImageDifference {
    long differingPixels = 0; // pixels with any channel differing by more than the threshold
    float largestError = 0;   // the largest channel difference anywhere
};

/// Counts pixels whose channels differ by more than `threshold`.
ImageDifference compareImages(const Image& a, const Image& b, float threshold);

/// How two pictures differ in the 8-bit codes their PNGs hold.
struct CodeDifference {
    long differingPixels = 0; // pixels with any channel's code different
    int largestCodes = 0;     // the largest difference between a channel's two codes
};

/// Compares the codes encode() gives each channel of two toned images for `display`.
CodeDifference compareCodes(const Image& a, const Image& b, Display display);

/// The peak signal-to-noise ratio 10 log10(1 / MSE) in dB, the mean squared error taken over
/// every channel of the linear values clamped to [0, 1] (peak 1); infinite where they are equal.
double psnr(const Image& a, const Image& b);

/// |a - b| per channel, scaled by `gain` so that small differences show.
Image differenceImage(const Image& a, const Image& b, float gain);

} // namespace illum
