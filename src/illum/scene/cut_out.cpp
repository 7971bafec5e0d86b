#include "scene/cut_out.h"

namespace illum {

CutOuts::CutOuts(const Scene& scene) : m_scene(&scene) {
    m_meshes.reserve(scene.meshes.size());
    for (const Mesh& mesh : scene.meshes) {
        const Material& material = scene.materials[std::size_t(mesh.material)];
        MeshCut& cut = m_meshes.emplace_back();
        cut.map = material.maps.alpha ? &material.maps.alpha : nullptr;
        cut.rule = &material.cutOut;
        // A mask without a map or vertex colours holds one alpha everywhere: all hole or none.
        cut.cuts =
            cut.map || (material.cutOut.mask &&
                        (!mesh.colours.empty() || material.cutOut.factor < material.cutOut.cutoff));
        m_any = m_any || cut.cuts;
    }
}

bool CutOuts::hole(std::int32_t mesh, std::uint32_t triangle, glm::vec3 bary) const {
    const MeshCut& cut = m_meshes[std::size_t(mesh)];
    if (!cut.cuts)
        return false;
    const Mesh& m = m_scene->meshes[std::size_t(mesh)];
    float alpha = 1;
    if (cut.map) {
        const Texture& texture = *cut.map->texture;
        TextureSampling sampling = cut.map->sampling;
        if (sampling.filter != TextureFilter::Nearest)
            sampling.filter = TextureFilter::Bilinear;
        const glm::vec4 texel =
            sampleTexture(texture, sampling, cut.map->place(uvAt(m, triangle, bary)), {});
        alpha = texture.hasAlpha() ? texel.a : texel.r;
    }
    if (cut.rule->mask)
        alpha *= cut.rule->factor * vertexColourAt(m, triangle, bary).a;
    return alpha < cut.rule->cutoff;
}

} // namespace illum
