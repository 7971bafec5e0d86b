// Shadows by the two-pass z-buffer (Williams 1978): pass 1 renders depth from each light (an
// orthographic frustum for a directional light, fitted to what the camera sees of the scene; a
// perspective one for a spot; a cube of six for a point light), each reaching along the light
// over the whole scene's bounds, so nothing that casts a visible shadow falls outside;
// pass 2 moves each shaded point into the light's view and compares depths, with a bias toward
// the light, an offset along the normal scaled by the texel's size, and percentage-closer
// filtering (Reeves, Salesin & Cook 1987).
// In: the scene and its lights. Out: visibility per light and point, 0 to 1.
#pragma once

#include <memory>
#include <vector>

#include "raster/clip.h"
#include "render_options.h"
#include "scene/scene.h"
#include "shade/light_visibility.h"
#include "shadow/soft_shadow_map.h"

namespace illum {

/// Where pass 1 draws one depth map from: a light's view of the scene.
struct ShadowView {
    Matrix4 cameraFromWorld, clipFromCamera;
    DepthPlanes depth;         // perspective (spot and point lights) or orthographic (directional)
    int resolution;            // texels a side
    float texelAtUnitDistance; // world size of a texel at distance 1 (perspective) or anywhere
    Point3 origin;             // the light's position (perspective), the scene's centre (ortho)
    Vector3 axis;              // the view direction
    Matrix4 clipFromWorld() const { return clipFromCamera * cameraFromWorld; }
};

/// The widest field of view, in degrees, of an area light's one map: what lies farther off the
/// light's normal is taken as lit (it gets little of the light: cos(theta') < cos 75 = 0.26).
inline constexpr float kAreaMapFov = 150;

/// The views of a light's maps: none for an ambient light or an empty scene (`bounds`), one for
/// a directional, spot or area light, six for a point light. A directional light's map covers
/// what the camera sees of the scene, at the image's `aspect`; an area light's is drawn from its
/// centre along its normal, as wide as the scene seen from there, up to kAreaMapFov.
std::vector<ShadowView> shadowViews(const Scene& scene, const Light& light, const Bounds& bounds,
                                    float aspect);

/// One depth map: a view of the scene from a light.
struct DepthMap {
    Matrix4 cameraFromWorld; // the light's view: the light at the origin, looking down -z
    Matrix4 clipFromWorld;
    bool perspective;
    int resolution;
    float texelAtUnitDistance; // world size of a texel at distance 1 (perspective) or anywhere
                               // (ortho)
    Point3 origin;             // the light's position (perspective)
    Vector3 axis;              // the view direction
    std::vector<float> depth;  // per texel, row 0 at the top: the depth key, larger is nearer
};

class ShadowMaps : public LightVisibility {
public:
    ShadowMaps(const Scene& scene, const RenderOptions& options);
    /// The share of the percentage-closer kernel's texels that pass, the same in every channel:
    /// a map stores the nearest surface only, so every surface is taken as opaque.
    Colour visible(std::size_t light, const SurfacePoint& point,
                   const Incidence& incidence) const override;
    /// An area light is looked up once, from its map at its centre, by percentage-closer soft
    /// shadows (SoftShadowMap).
    bool wholeLight(std::size_t light) const override;

    /// The maps of light i: none for ambient, one for directional, spot and area, six for point.
    const std::vector<DepthMap>& maps(std::size_t light) const { return m_maps[light]; }

private:
    const Scene& m_scene;
    std::vector<std::vector<DepthMap>> m_maps;
    std::vector<std::unique_ptr<SoftShadowMap>> m_soft; // per light: an area light's, else null
};

} // namespace illum
