#pragma once
// Brings every primitive of a loaded scene to what the renderer needs: normals, sane vectors, and
// tangents where a normal map is sampled.

#include "scene/Scene.h"

#include <cstddef>
#include <string>
#include <vector>

namespace nacre::geometry {

struct PreparationReport {
    std::size_t flatNormalPrimitives = 0; // had no NORMAL: flat normals generated (de-indexed)
    std::size_t tangentPrimitives = 0;    // normal-mapped without TANGENT: tangents generated
    std::size_t vectorsRepaired = 0;      // broken normals, tangents or handedness, all primitives
    std::vector<std::string> warnings;    // also appended to Scene::warnings
};

// For every primitive: flat normals if it has none (glTF 2.0 §3.7.2.1 MUST), sanitizeVertexData, and
// generateTangents on the normal texture's UV set when its material has a normal texture and the
// primitive has no tangents (§3.7.2.1 SHOULD: MikkTSpace).
PreparationReport prepareForRendering(scene::Scene& scene);

} // namespace nacre::geometry
