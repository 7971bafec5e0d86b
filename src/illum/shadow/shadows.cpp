#include "shadow/shadows.h"

#include "core/error.h"
#include "shadow/shadow_maps.h"
#include "shadow/shadow_rays.h"

namespace illum {

std::unique_ptr<LightVisibility> makeShadows(const Scene& scene, const RenderOptions& options,
                                             const Bvh* bvh) {
    switch (options.shadows) {
    case Shadows::Map: return std::make_unique<ShadowMaps>(scene, options);
    case Shadows::Ray: ILLUM_CHECK(bvh); return std::make_unique<ShadowRays>(scene, *bvh);
    default: return nullptr;
    }
}

} // namespace illum
