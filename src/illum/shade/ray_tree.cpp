#include "shade/ray_tree.h"

#include <algorithm>
#include <array>

#include "core/colour.h"

namespace illum {

namespace {

// The rays of length 1 .. maxDepth whose lobes' weights multiply to at least the least weight:
// the multinomial count d! / (a! b! c!) of each (a, b, c) that does. A lobe of weight 0 is never
// taken; a weight falls as a path grows only where its lobes are below 1, so each loop ends
// where its weight has fallen below the least, or at maxDepth.
double sequencesAbove(const std::array<double, 3>& lobe, int maxDepth) {
    const double least = kLeastRayWeight;
    // n! / (k! (n - k)!), in double: exact below 2^53, no factorial formed.
    auto binomial = [](int n, int k) {
        double r = 1;
        for (int i = 1; i <= k; ++i)
            r = r * (n - k + i) / i;
        return r;
    };
    // d! / (a! b! c!) = C(a + b, a) C(a + b + c, c).
    auto multinomial = [&](int a, int b, int c) {
        return binomial(a + b, a) * binomial(a + b + c, c);
    };
    double count = 0;
    double wa = 1;
    for (int a = 0; a <= maxDepth && wa >= least; ++a, wa *= lobe[0]) {
        double wb = wa;
        for (int b = 0; a + b <= maxDepth && wb >= least; ++b, wb *= lobe[1]) {
            double wc = wb;
            for (int c = 0; a + b + c <= maxDepth && wc >= least; ++c, wc *= lobe[2]) {
                if (a + b + c > 0)
                    count += multinomial(a, b, c);
                if (lobe[2] == 0)
                    break;
            }
            if (lobe[1] == 0)
                break;
        }
        if (lobe[0] == 0)
            break;
    }
    return count;
}

} // namespace

double rayTreeSize(const Material& material, int maxDepth) {
    if (!material.tracesRays() || maxDepth < 1)
        return 0;
    const double kr = largestChannel(material.reflectivity),
                 kt = largestChannel(material.transparency),
                 ktl = largestChannel(material.translucency);
    double most = sequencesAbove({kr + kt, 0, ktl}, maxDepth); // total internal reflection
    if (material.fresnel) {
        for (int eighths = 0; eighths <= 8; ++eighths) {
            const double f = eighths / 8.0;
            most = std::max(most, sequencesAbove({f, kt * (1 - f), ktl}, maxDepth));
        }
    } else {
        most = std::max(most, sequencesAbove({kr, kt, ktl}, maxDepth));
    }
    return most;
}

} // namespace illum
