// Measures of a colour that the renderers weigh by: its largest channel, the mean and the sum of
// its channels.
// In: a colour. Out: one number.
#pragma once

#include <algorithm>

#include "core/types.h"

namespace illum {

/// A colour's largest channel (what Russian roulette and a ray's weight go by).
inline float largestChannel(Colour c) {
    return std::max({c.r, c.g, c.b});
}
/// The mean of a colour's channels (a lobe's or an emitter's share).
inline float meanChannel(Colour c) {
    return (c.r + c.g + c.b) / 3;
}
/// The sum of a colour's channels (radiosity's energy of a patch, per unit area).
inline float channelSum(Colour c) {
    return c.r + c.g + c.b;
}

} // namespace illum
