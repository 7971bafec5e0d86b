// Fuzz target: any bytes as a PLY file, through parsePly, the reader the CLI uses (loadPly is
// readInputFile and then this), ASCII and binary alike.
// In: bytes. Out: a mesh that keeps the renderers' invariants, or an InputError; else a crash.
#include "fuzz_support.h"
#include "scene/ply_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace illum;
    static const std::string path = fuzz::workFolder() + "/fuzz.ply";
    fuzz::expectOnlyInputErrors(
        [&] { fuzz::checkModel(parsePly(fuzz::text(data, size), path, fuzz::smallLimits())); });
    return 0;
}
