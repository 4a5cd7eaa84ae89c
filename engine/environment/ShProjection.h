#pragma once
// Projection of an environment map on the real SH basis (math/SphericalHarmonics.h), and the
// brute-force irradiance it is measured against.

#include "environment/EnvironmentMap.h"
#include "shading/ShIrradiance.h"

#include <vector>

namespace nacre::environment {

// L_lm = sum over texels of L(w) Y_lm(w) dOmega, with each texel weighted by its exact solid angle.
std::vector<glm::vec3> projectSh(const EnvironmentMap& map, int order);

// E(n) = sum over texels of L(w) max(0, n . w) dOmega: the reference irradiance for a normal.
class BruteForceIrradiance {
  public:
    explicit BruteForceIrradiance(const EnvironmentMap& map);
    glm::vec3 operator()(const glm::vec3& n) const;

  private:
    std::vector<glm::vec3> directions_;
    std::vector<glm::vec3> weightedRadiance_; // L dOmega
};

// `count` directions spread evenly over the sphere (Fibonacci lattice): the fixed set of normals
// irradiance errors are measured on.
std::vector<glm::vec3> fibonacciDirections(int count);

// The error of clamped SH irradiance against brute force over `normals`, on luminance, relative to
// max(E_ref, IRRADIANCE_ERROR_FLOOR x mean E_ref): normals that face a nearly black part of the map
// (under a studio floor) would otherwise make any absolute error look infinite.
inline constexpr double IRRADIANCE_ERROR_FLOOR = 0.05;
struct IrradianceError {
    double meanPercent = 0.0, maxPercent = 0.0;
};
IrradianceError measureIrradianceError(const std::vector<glm::vec3>& radiance, int order,
                                       const shading::ShWindow& window, const std::vector<glm::vec3>& normals,
                                       const std::vector<float>& referenceLuminance);
std::vector<float> referenceLuminance(const BruteForceIrradiance& brute,
                                      const std::vector<glm::vec3>& normals);

// Smallest irradiance component over `normals` for these coefficients and window.
float minimumIrradiance(const std::vector<glm::vec3>& radiance, int order, const shading::ShWindow& window,
                        const std::vector<glm::vec3>& normals);

// The window used when none is asked for: none if the truncated SH irradiance is never negative
// over 1024 normals; else the widest Hann window (the least blur) that makes it non-negative there,
// searched from 8 (order + 1) down by factors of 0.9 (a Hann window of width 1 keeps only the
// constant band, which is never negative, so the search always ends). The lighting pass also clamps
// irradiance at 0, for the directions between the normals tested.
shading::ShWindow defaultShWindow(const std::vector<glm::vec3>& radiance, int order);

// Narrows a window of this type from the usual width until the irradiance is non-negative over the
// normals (as above); returns its width.
double nonNegativeWindowWidth(const std::vector<glm::vec3>& radiance, int order, shading::ShWindowType type,
                              const std::vector<glm::vec3>& normals);

} // namespace nacre::environment
