#include "image/compare.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "image/picture.h"

namespace illum {

ImageDifference compareImages(const Image& a, const Image& b, float threshold) {
    ILLUM_CHECK(a.width == b.width && a.height == b.height);
    ImageDifference d;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        Colour e = glm::abs(a.pixels[i] - b.pixels[i]);
        float largest = std::max({e.r, e.g, e.b});
        d.largestError = std::max(d.largestError, largest);
        d.differingPixels += largest > threshold;
    }
    return d;
}

CodeDifference compareCodes(const Image& a, const Image& b, Display display) {
    ILLUM_CHECK(a.width == b.width && a.height == b.height);
    CodeDifference d;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const Rgb8 p = encoded(a.pixels[i], display), q = encoded(b.pixels[i], display);
        const int largest =
            std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
        d.largestCodes = std::max(d.largestCodes, largest);
        d.differingPixels += largest > 0;
    }
    return d;
}

double psnr(const Image& a, const Image& b) {
    ILLUM_CHECK(a.width == b.width && a.height == b.height);
    double squares = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const glm::dvec3 e = glm::dvec3(glm::clamp(a.pixels[i], Colour(0), Colour(1))) -
                             glm::dvec3(glm::clamp(b.pixels[i], Colour(0), Colour(1)));
        squares += glm::dot(e, e);
    }
    const double mse = squares / (3.0 * double(std::max<std::size_t>(1, a.pixels.size())));
    return mse > 0 ? 10 * std::log10(1 / mse) : std::numeric_limits<double>::infinity();
}

Image differenceImage(const Image& a, const Image& b, float gain) {
    ILLUM_CHECK(a.width == b.width && a.height == b.height);
    Image out(a.width, a.height);
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        out.pixels[i] = glm::min(gain * glm::abs(a.pixels[i] - b.pixels[i]), Colour(1));
    return out;
}

} // namespace illum
