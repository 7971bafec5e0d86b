// Fuzz target, end to end: any bytes as a scene, loaded and rendered at 16 x 16, 1 sample, one
// thread, with whatever algorithm, shading, shadows and tone the scene asks for.
// In: bytes. Out: an image whose every value is finite and toned into [0, 1], or an InputError
// or UsageError (a limit); anything else is a crash.
#include <cmath>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace illum;
    const Limits limits = fuzz::smallLimits();
    fuzz::expectOnlyInputErrors([&] {
        auto [scene, options] =
            parseScene(fuzz::text(data, size), "fuzz.json", fuzz::workFolder(), limits);
        options.width = 16;
        options.height = 16;
        options.samples = 1;
        options.threads = 1;
        Stats stats;
        Image image = render(scene, options, stats, limits);
        ILLUM_CHECK(image.width == 16 && image.height == 16);
        for (const Colour& c : image.pixels)
            for (int i = 0; i < 3; ++i)
                ILLUM_CHECK(std::isfinite(c[i]) && c[i] >= 0 && c[i] <= 1);
    });
    return 0;
}
