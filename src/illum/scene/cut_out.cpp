#include "scene/cut_out.h"

namespace illum {

CutOuts::CutOuts(const Scene& scene) : m_scene(&scene) {
    m_maps.reserve(scene.meshes.size());
    for (const Mesh& mesh : scene.meshes) {
        const TextureMap& alpha = scene.materials[std::size_t(mesh.material)].maps.alpha;
        m_maps.push_back(alpha ? &alpha : nullptr);
        m_any = m_any || alpha;
    }
}

bool CutOuts::hole(std::int32_t mesh, std::uint32_t triangle, glm::vec3 bary) const {
    const TextureMap* map = m_maps[std::size_t(mesh)];
    if (!map)
        return false;
    const Texture& texture = *map->texture;
    TextureSampling sampling = map->sampling;
    if (sampling.filter != TextureFilter::Nearest)
        sampling.filter = TextureFilter::Bilinear;
    const glm::vec4 texel = sampleTexture(
        texture, sampling,
        uvAt(m_scene->meshes[std::size_t(mesh)], triangle, bary) * map->scale + map->offset, {});
    return (texture.hasAlpha() ? texel.a : texel.r) < kCutOutAlpha;
}

} // namespace illum
