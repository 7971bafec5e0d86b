// Where Gouraud and flat shading lose a spot light: they evaluate the lighting equation only at
// a mesh's vertices (Gouraud) or at its triangles' centroids (flat), so a cone that falls on the
// mesh between those points lights none of them, and the light vanishes from the picture.
// In: the scene and the options. Out: a warning for each spot light and object where it does.
#pragma once

#include <string>
#include <vector>

#include "render_options.h"
#include "scene/scene.h"

namespace illum {

/// One message per (spot light, object) whose cone falls on the object, the spot's axis meeting
/// one of its triangles or a vertex inside the cone, while Gouraud shading finds no vertex of it,
/// or flat shading no triangle's centroid, inside the cone (shadows not considered). A cone that
/// only crosses an edge, with neither its axis nor a vertex on the mesh, is not found.
std::vector<std::string> missedSpotWarnings(const Scene& scene, const RenderOptions& options);

} // namespace illum
