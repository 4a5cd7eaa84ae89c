#pragma once
// NACRE_materials_displacement (docs/displacement.md): subdivide, then move every vertex along its
// smooth normal by h = factor * t + offset (t: the height texture's red channel, linear, or the
// course's Perlin noise), then recompute normals (the course's weighting) and tangents. On the CPU,
// once at load; the renderer only sees a denser primitive. NACRE_texture_procedural: the same noise
// baked into ordinary textures.

#include "geometry/Subdivision.h"
#include "scene/Scene.h"

#include <cstdint>
#include <iosfwd>
#include <string>

namespace nacre::geometry {

inline constexpr std::uint64_t kDefaultMaxTriangles = 20'000'000;
// Heights are clamped to this many object units, so that displaced positions stay finite in float
// and their cross products finite in double, whatever the factor.
inline constexpr double kMaxDisplacement = 1.0e30;

struct DisplacementOptions {
    std::uint64_t maxTriangles = kDefaultMaxTriangles; // over it: refused before any allocation
    std::ostream* progress = nullptr; // progress lines, only once a primitive has taken over a second
    std::string where = "primitive";  // names the primitive in messages
};

struct DisplacementReport {
    bool applied = false;             // false: the material is a no-op (0 levels, factor 0, offset 0)
    std::size_t droppedTriangles = 0; // corners coincided after welding
    std::size_t trianglesBefore = 0;
    std::size_t trianglesAfter = 0;
    std::vector<std::string> warnings;
};

// The displacement height at `uv` (TEXCOORD of the displacement's set; KHR_texture_transform applied).
// t is bilinear in the red channel with the sampler's wrap modes (glTF UV (0, 0) = the image's top-left
// corner; texel centres at (i + 0.5) / width), or the Perlin value. Not clamped to kMaxDisplacement.
double displacementHeight(const scene::Displacement& displacement, const scene::Scene& scene, glm::dvec2 uv);

// Bilinear red channel in [0, 1] (exposed for tests).
double sampleRed(const scene::Image& image, const scene::Sampler& sampler, glm::dvec2 uv);

// Displaces one primitive with `displacement`. `normalTexCoord` >= 0: the UV set of the material's
// normal texture, on which tangents are regenerated (else on set 0 when the primitive had tangents).
// Throws scene::LoadError when F * 4^n exceeds options.maxTriangles (nothing allocated).
DisplacementReport displacePrimitive(scene::Primitive& primitive, const scene::Displacement& displacement,
                                     const scene::Scene& scene, int normalTexCoord,
                                     const DisplacementOptions& options = {});

// The scene's triangle count once every displaced primitive is subdivided (saturating).
std::uint64_t triangleCountAfterDisplacement(const scene::Scene& scene);

// Throws scene::LoadError naming the largest contributor when the scene's triangle count after
// displacement would exceed `maxTriangles`. Only counts: allocates nothing.
void checkTriangleBudget(const scene::Scene& scene, std::uint64_t maxTriangles);

// Bakes every material's NACRE_texture_procedural inputs into new images, samplers (linear, mipmapped,
// REPEAT) and textures, and points baseColorTexture / metallicRoughnessTexture at them. Texel (i, j)
// holds the noise at uv = ((i + 0.5) / R, (j + 0.5) / R). Base color: mix(low, high, t) in linear,
// stored sRGB-encoded (baseColor textures are sRGB); roughness: G = mix(low, high, t), B = 1 (metallic
// = metallicFactor), R = A = 1. Returns the number of textures baked.
std::size_t bakeProceduralTextures(scene::Scene& scene);

} // namespace nacre::geometry
