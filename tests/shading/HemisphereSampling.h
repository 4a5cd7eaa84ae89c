#pragma once
// What the BRDF tests share to walk the hemisphere around +z: a direction from its polar cosine and
// azimuth, and the base-2 radical inverse of a Hammersley point set (deterministic integrals).
#include "shading/GlslTypes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace nacre::shading::test {

// A unit vector at polar angle acos(cosTheta) from +z and azimuth phi.
inline vec3 direction(float cosTheta, float phi) {
    const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
    return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

// The bits of i reversed, as a fraction in [0, 1): a Hammersley set's second coordinate.
inline double radicalInverse2(std::uint32_t bits) {
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return static_cast<double>(bits) * 2.3283064365386963e-10; // / 2^32
}

} // namespace nacre::shading::test
