#pragma once
// A tangent-space normal map's texels made unit vectors before its mip chain is built (GpuScene):
// the chain's box filter then averages unit normals, and the length of an averaged texel, 1 at the
// base level, is below 1 by as much as the normals it averages spread (Toksvig 2005) — what specular
// anti-aliasing reads (specular_aa.glsl, docs/antialiasing.md). Maps as files hold them are often not
// unit (JPEG or BC compression, hand-painted), which would read as spread where there is none; the
// shader normalizes the sampled normal anyway, so the base level's directions do not change.

#include <cstdint>
#include <vector>

namespace nacre::render {

// `rgba`: 8-bit RGBA texels; RGB encodes a vector as (v + 1) / 2 (glTF 2.0 §3.9.3). Each RGB becomes
// the nearest 8-bit encoding of its vector normalized; alpha is kept. A vector shorter than
// MIN_NORMAL_TEXEL_LENGTH (no direction to keep: a texel at 128, 128, 128) is left as it is.
void normalizeNormalTexels(std::vector<std::uint8_t>& rgba);

inline constexpr float MIN_NORMAL_TEXEL_LENGTH = 0.05f;

} // namespace nacre::render
