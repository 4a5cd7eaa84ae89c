#pragma once
// A material's metallic-roughness map carried in the alpha channels of its base color map (the
// roughness, the map's green) and of its normal map (the metallic, its blue), so that the G-buffer and
// forward programs sample two textures where they sampled three (variant METALROUGH_IN_ALPHA).
//
// Why: on llvmpipe a trilinear sample of a 2048² map costs DamagedHelmet's G-buffer pass 4-6 ms at
// 1280x720; one sample fewer took its frame from 1 to 0.89 in alternating runs (docs/performance.md).
// Engines pack maps this way at authoring time (glTF itself packs occlusion, roughness and metallic
// into one image); Nacre packs at load, where the result is exact:
// - the channels keep their 8-bit codes, and are filtered by the same sampler at the same texture
//   coordinates, at the same image size (so the same mip chain): the alpha of an SRGB8_ALPHA8 texture
//   is linear (OpenGL 4.5 core §8.24), as the metallic-roughness map is;
// - only an OPAQUE material's base color alpha is free (glTF 2.0 §3.9.4: its alpha is ignored), and
//   the normal map's alpha is unused by glTF.
// A material that does not qualify samples its three maps as before.
#include "scene/Scene.h"

#include <cstdint>
#include <vector>

namespace nacre::render {

// Whether `material` qualifies: OPAQUE, with base color, metallic-roughness and normal maps that each
// have an image, all three of the same width and height, on the same TEXCOORD set, with the same
// sampler and the same KHR_texture_transform (or none). The caller checks that every primitive drawn
// with the material has that TEXCOORD set and tangents, so that both maps are sampled.
bool canCarryMetallicRoughnessInAlpha(const scene::Scene& scene, const scene::Material& material);

// The channel a map's alpha carries: roughness is the metallic-roughness map's green, metallic its blue
// (glTF 2.0 §3.9.2).
inline constexpr int ROUGHNESS_CHANNEL = 1;
inline constexpr int METALLIC_CHANNEL = 2;

// `color`'s red, green and blue with channel `channel` (0-3) of `source` as alpha, RGBA8 rows as
// Image::rgba. Throws std::invalid_argument where the two differ in size or the channel is out of range.
std::vector<std::uint8_t> withAlphaFrom(const scene::Image& color, const scene::Image& source, int channel);

} // namespace nacre::render
