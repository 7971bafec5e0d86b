#include "shade/ray_tree.h"

#include <algorithm>
#include <array>
#include <cstdio>

#include "core/colour.h"
#include "core/error.h"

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
    if (!material.fresnel) // refracted, or totally reflected: all of k_r + k_t reflects
        return std::max(sequencesAbove({kr, kt, ktl}, maxDepth),
                        sequencesAbove({kr + kt, 0, ktl}, maxDepth));
    // k_r is F, whatever the material's reflectivity; total internal reflection is F = 1.
    double most = 0;
    for (int eighths = 0; eighths <= 8; ++eighths) {
        const double f = eighths / 8.0;
        most = std::max(most, sequencesAbove({f, kt * (1 - f), ktl}, maxDepth));
    }
    return most;
}

std::vector<std::string> rayTreeWarnings(const Scene& scene, const RenderOptions& options) {
    constexpr double kManyRays = 1e6;
    std::vector<std::string> warnings;
    if (options.gi == Gi::Path) // the path tracer follows one ray a bounce
        return warnings;
    std::vector<bool> used(scene.materials.size());
    for (const Mesh& mesh : scene.meshes)
        used[std::size_t(mesh.material)] = true;
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const Material& material = scene.materials[i];
        const double rays = used[i] ? rayTreeSize(material, options.maxDepth) : 0;
        if (!(rays > kManyRays))
            continue;
        char numbers[256];
        if (material.fresnel)
            std::snprintf(numbers, sizeof numbers,
                          "fresnel, transparency %g, translucency %g, max_depth %d",
                          double(largestChannel(material.transparency)),
                          double(largestChannel(material.translucency)), options.maxDepth);
        else
            std::snprintf(numbers, sizeof numbers,
                          "reflectivity %g, transparency %g, translucency %g, max_depth %d",
                          double(largestChannel(material.reflectivity)),
                          double(largestChannel(material.transparency)),
                          double(largestChannel(material.translucency)), options.maxDepth);
        char count[32];
        std::snprintf(count, sizeof count, "%.3g", rays);
        warnings.push_back("material \"" + excerpt(material.name) +
                           "\": a camera sample could spawn up to " + count +
                           " reflected and refracted rays where they meet it again (" + numbers +
                           "; rays fainter than 1/256 are not traced); if the render does not "
                           "finish, lower render.max_depth, make its reflectivity + transparency "
                           "+ translucency at most 1 (in an MTL file: Ks under illum 3, 4 "
                           "and 6, and (1 - d) Tf), or bound it with --timeout");
    }
    return warnings;
}

} // namespace illum
