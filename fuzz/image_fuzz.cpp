// Fuzz target: any bytes as an image texture (PNG or JPEG, by their signature), decoded as colour
// and as data under a small memory limit.
// In: bytes. Out: a texture of finite texels whose levels are the sizes they claim, or an
// InputError; else a crash.
#include <cmath>
#include <cstdlib>

#include "fuzz_support.h"
#include "texture/image_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace illum;
    const std::string bytes = fuzz::text(data, size);
    for (TextureValues values : {TextureValues::Srgb, TextureValues::AsStored})
        fuzz::expectOnlyInputErrors([&] {
            const Texture t = decodeTexture(bytes, "fuzz.png", values, 64 * kMiB);
            for (int i = 0; i < t.levels(); ++i) {
                const TextureLevel& level = t.level(i);
                if (level.width < 1 || level.height < 1 ||
                    level.texels.size() != std::size_t(level.width) * std::size_t(level.height))
                    std::abort();
                for (const glm::vec4& texel : level.texels)
                    for (int c = 0; c < 4; ++c)
                        if (!(texel[c] >= 0 && texel[c] <= 1))
                            std::abort();
            }
        });
    return 0;
}
