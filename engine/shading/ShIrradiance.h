#pragma once
// Irradiance from spherical-harmonic radiance (Ramamoorthi & Hanrahan 2001, "An Efficient
// Representation for Irradiance Environment Maps"): E(n) = sum_lm A_l w_l L_lm Y_lm(n), where A_l are
// the clamped cosine's zonal coefficients and w_l an optional window against ringing.

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace nacre::shading {

// A_l = 2 pi / (l + 1) for l = 1's band value 2 pi / 3, A_0 = pi, A_l = 0 for odd l > 1, and for even l:
// A_l = 2 pi (-1)^(l/2 - 1) / ((l + 2)(l - 1)) * l! / (2^l ((l/2)!)^2) (Ramamoorthi & Hanrahan 2001, eq. 8).
double clampedCosineCoefficient(int l);

enum class ShWindowType { None, Hann, Lanczos };
const char* shWindowName(ShWindowType type);
ShWindowType
parseShWindow(const std::string& name); // "none", "hann", "lanczos"; throws std::invalid_argument

// A window against ringing (Sloan 2008, "Stupid Spherical Harmonics Tricks", §6): w_l = f(l / width),
// Hann f(t) = 0.5 (1 + cos(pi t)) for t < 1 (else 0), Lanczos f(t) = sinc(t) for t < 1 (else 0). The
// usual width is order + 1 (width 0 means that); a narrower window blurs more and rings less.
struct ShWindow {
    ShWindowType type = ShWindowType::None;
    double width = 0.0;
    double effectiveWidth(int order) const { return width > 0.0 ? width : order + 1.0; }
    bool operator==(const ShWindow&) const = default;
};
inline constexpr ShWindow NO_SH_WINDOW{};
double shWindowWeight(const ShWindow& window, int l, int order);

// E(n) from radiance coefficients L_lm (size (order + 1)^2), not clamped.
glm::vec3 shIrradiance(const std::vector<glm::vec3>& radiance, int order, const ShWindow& window,
                       const glm::vec3& n);

// The coefficients the lighting pass uses: c_lm = A_l w_l / pi * K'_lm * L_lm, with K'_lm the basis
// normalization (times sqrt 2 for m != 0). The shader then only runs the Legendre recurrence (sh.glsl),
// and its sum is E(n) / pi, which times the albedo is the diffuse radiance.
std::vector<glm::vec3> shaderIrradianceCoefficients(const std::vector<glm::vec3>& radiance, int order,
                                                    const ShWindow& window);

// The CPU twin of sh.glsl's shIrradianceOverPi, from the coefficients above.
glm::vec3 shIrradianceOverPi(const std::vector<glm::vec3>& shaderCoefficients, int order, const glm::vec3& n);

} // namespace nacre::shading
