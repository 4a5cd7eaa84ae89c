#pragma once
// The CPU twin of shaders/include/specular_aa.glsl (docs/antialiasing.md): the roughness a pixel is
// shaded with, widened by the variance of the normals its footprint holds. Two sources add to GGX's
// alpha^2: the interpolated normal's screen-space variation (Tokuyoshi and Kaplanyan 2019, after
// Kaplanyan and Hoffman 2016), and the spread a normal map's mip level averages away, read from the
// averaged normal's length (Toksvig 2005; the von Mises-Fisher fit of Han et al. 2007).

#include <glm/glm.hpp>

namespace nacre::shading {

// 2 sigma^2 (|dn/dx|^2 + |dn/dy|^2), at most SPECULAR_AA_THRESHOLD; the derivatives per pixel.
float geometricRoughnessKernel(glm::vec3 dndx, glm::vec3 dndy);

// 2 / kappa x scale^2, kappa = (3r - r^3) / (1 - r^2) from the averaged normal's length r (less
// NORMAL_MAP_LENGTH_NOISE's 8-bit shortening); 0 for r at 1 or over.
float normalMapRoughnessKernel(float averagedLength, float scale);

// The perceptual roughness whose alpha^2 = roughness^4 is the material's plus `kernel`, alpha <= 1.
float specularAntialiasedRoughness(float perceptualRoughness, float kernel);

} // namespace nacre::shading
