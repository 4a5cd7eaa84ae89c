#pragma once
// Specular environment light from SH alone, for rough materials: the GGX-prefiltered radiance
// P(R, r) (N = V = R) is the convolution of the radiance with a zonal lobe around R, so
// P(R, r) ~ sum_l g_l(r) sum_m L_lm Y_lm(R), with g_l(r) the lobe's normalized Legendre moments:
//   w(theta) = D(cos(theta / 2)) cos(theta) on theta < pi/2 (the prefilter's sample weight: pdf of l
//   times N.L, with N.H = cos(theta / 2)), g_l = int w P_l dOmega / int w dOmega.
// Truncated at order L, this is exact for smooth lobes and wrong for sharp ones: the error against the
// prefiltered reference is measured per map, and the prefiltered cube is left out only for scenes
// whose every material is at least as rough as the roughness where that error is within the bound.

#include "environment/EnvironmentMap.h"

#include <vector>

namespace nacre::environment {

inline constexpr int GGX_ZONAL_ROUGHNESS_STEPS = 16; // g_l tabulated at r = i / 15, linearly interpolated

// g_l(r) for l <= order.
std::vector<double> ggxZonalMoments(float perceptualRoughness, int order);

// The table the shader reads: [step][l] for l <= 8, steps at r = i / (STEPS - 1).
std::vector<float> ggxZonalTable();

// P(R, r) from SH radiance coefficients.
glm::vec3 specularFromSh(const std::vector<glm::vec3>& radiance, int order, const glm::vec3& reflected,
                         float perceptualRoughness);

// Mean relative error (luminance, over 64 directions; relative to max(P, 5 % of its mean)) of
// specularFromSh against the prefiltered radiance integrated by brute force over the map's texels.
double specularShErrorPercent(const EnvironmentMap& map, const std::vector<glm::vec3>& radiance, int order,
                              float perceptualRoughness);

// The error bound under which SH alone is used for the specular term (docs/environment.md).
inline constexpr double SPECULAR_SH_MAX_ERROR_PERCENT = 5.0;

// The map averaged down to at most 256 x 128 texels (2 x 2 boxes, repeatedly): the reference for
// rough lobes (r >= 0.5, several degrees wide) loses nothing measurable and costs 16 times less.
EnvironmentMap downsampledForReference(const EnvironmentMap& map);

// Smallest roughness among 0.5, 0.55, ..., 1 whose error (and that of every rougher step) is within
// the bound; > 1 when none is.
float specularShRoughnessThreshold(const EnvironmentMap& map, const std::vector<glm::vec3>& radiance,
                                   int order);

} // namespace nacre::environment
