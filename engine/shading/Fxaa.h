#pragma once
// The CPU twin of FXAA's passes (shaders/fxaa_luma.frag, fxaa_edges.frag, fxaa.frag: Lottes 2009,
// FXAA 3.11's quality path with preset 39's search; docs/antialiasing.md), step for step, on a
// display-linear RGBA image: tests hold the GPU's passes to it. The luma is stored in 16 bits, as the
// GPU's R16 image holds it; reads outside the image clamp to its edge; bilinear reads interpolate in
// the image's (linear) values, as the GPU's filtering of an sRGB texture does after decoding.

#include <glm/glm.hpp>
#include <vector>

namespace nacre::shading {

// Perceptual luma: sqrt of the Rec. 601 luminance of display-linear values (FXAA wants gamma-space
// luma; sqrt is the white paper's approximation).
float fxaaLuma(const glm::vec3& displayLinear);

// The search step `i` of preset 39, in texels.
float fxaaSearchStep(int i);

// `image`: width * height display-linear RGBA values, rows bottom to top as GL stores them. Returns
// the filtered image in the same layout (alpha kept).
std::vector<glm::vec4> fxaa(const std::vector<glm::vec4>& image, int width, int height);

} // namespace nacre::shading
