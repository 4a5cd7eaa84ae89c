#pragma once
// The reference the GPU's prefiltered cube map is measured against: the same GGX-weighted radiance
// integral (N = V = R, Karis 2013), estimated by importance sampling the equirectangular map itself
// (bilinear), with many samples and no mip-level shortcut.

#include "environment/EnvironmentMap.h"

namespace nacre::environment {

// Bilinear radiance of the map in a direction (wrapping in u, clamped in v).
glm::vec3 sampleEnvironment(const EnvironmentMap& map, const glm::vec3& direction);

glm::vec3 prefilteredRadianceReference(const EnvironmentMap& map, const glm::vec3& reflected,
                                       float perceptualRoughness, int samples);

} // namespace nacre::environment
