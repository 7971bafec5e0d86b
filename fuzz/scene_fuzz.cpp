// Fuzz target: any bytes as a scene file, through parseScene, as the CLI loads one; relative
// meshes resolve in a private folder holding tri.obj and tri.mtl.
// In: bytes. Out: a Scene that keeps the renderers' invariants, or an InputError; else a crash.
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace illum;
    const Limits limits = fuzz::smallLimits();
    fuzz::expectOnlyInputErrors([&] {
        fuzz::checkScene(
            parseScene(fuzz::text(data, size), "fuzz.json", fuzz::workFolder(), limits), limits);
    });
    return 0;
}
