// Fuzz target: any bytes as a glTF file (JSON or GLB), through parseGltf, the reader the CLI uses
// (loadGltf is readInputFile and then this); the buffers and images it names resolve in a
// private folder. tinygltf is compiled into this build, so its parsing is fuzzed too.
// In: bytes. Out: meshes that keep the renderers' invariants, or an InputError; else a crash.
#include "fuzz_support.h"
#include "scene/gltf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace illum;
    static const std::string path = fuzz::workFolder() + "/fuzz.gltf";
    fuzz::expectOnlyInputErrors(
        [&] { fuzz::checkModel(parseGltf(fuzz::text(data, size), path, fuzz::smallLimits())); });
    return 0;
}
