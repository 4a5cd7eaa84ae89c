#pragma once
// Brings every primitive of a loaded scene to what the renderer needs: normals, sane vectors, and
// tangents where a normal map is sampled.

#include "geometry/Displacement.h"
#include "scene/Scene.h"

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace nacre::geometry {

struct PreparationReport {
    std::size_t flatNormalPrimitives = 0; // had no NORMAL: flat normals generated (de-indexed)
    std::size_t tangentPrimitives = 0;    // normal-mapped or anisotropic without TANGENT: tangents generated
    std::size_t vectorsRepaired = 0;      // broken normals, tangents or handedness, all primitives
    std::vector<std::string> warnings;    // also appended to Scene::warnings
    std::size_t displacedPrimitives = 0;  // NACRE_materials_displacement applied (subdivided, moved)
    std::size_t bakedTextures = 0;        // NACRE_texture_procedural inputs baked into images
};

struct PreparationOptions {
    // The scene's triangle count after displacement may not exceed this (checked before any
    // subdivision allocates): geometry::kDefaultMaxTriangles, nacre-shot --max-triangles.
    std::uint64_t maxTriangles = kDefaultMaxTriangles;
    std::ostream* progress = nullptr; // displacement progress lines (after a second), e.g. &std::cerr
};

// For every primitive: flat normals if it has none (glTF 2.0 §3.7.2.1 MUST), sanitizeVertexData, and
// generateTangents on the normal texture's UV set when its material has a normal texture and the
// primitive has no tangents (§3.7.2.1 SHOULD: MikkTSpace), and likewise for a material with
// KHR_materials_anisotropy (its texture's set, or TEXCOORD_0), whose direction is the tangent's.
// First, when materials ask for them (docs/displacement.md): NACRE_texture_procedural baked into
// textures, and NACRE_materials_displacement applied to their primitives (subdivided, displaced,
// normals recomputed, tangents regenerated; the material's displacement is then consumed). Throws
// scene::LoadError when displacement would exceed options.maxTriangles.
PreparationReport prepareForRendering(scene::Scene& scene, const PreparationOptions& options = {});

} // namespace nacre::geometry
