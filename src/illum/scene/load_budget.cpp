#include "scene/load_budget.h"

#include <filesystem>

#include "core/error.h"
#include "scene/input_file.h"

namespace illum {

void checkLoadMemory(const std::string& path, std::uint64_t bytes, std::uint64_t bytesBefore,
                     const Limits& limits, const char* estimate) {
    if (bytesBefore + bytes <= limits.maxMemoryBytes)
        return;
    throw InputError({path, 0, 0, ""},
                     "loading it would take " + std::string(estimate) +
                         std::to_string(bytes / kMiB + 1) + " MiB" +
                         (bytesBefore > 0
                              ? ", with the scene loaded before it " +
                                    std::to_string((bytesBefore + bytes) / kMiB + 1) + " MiB"
                              : std::string()) +
                         ", more than the limit of " + formatBytes(limits.maxMemoryBytes) +
                         "; raise it with --max-memory");
}

std::string readModelFile(const std::string& path, const Limits& limits, std::uint64_t bytesBefore,
                          std::uint64_t copies) {
    std::error_code error;
    if (const std::uintmax_t size = std::filesystem::file_size(path, error); !error)
        checkLoadMemory(path, copies * std::uint64_t(size), bytesBefore, limits, "at least ");
    return readInputFile(path, limits.maxFileBytes);
}

std::string triangleLimitMessage(const Limits& limits) {
    return "the scene has more than " + std::to_string(limits.maxTriangles) +
           " triangles; raise the limit with --max-triangles";
}

} // namespace illum
