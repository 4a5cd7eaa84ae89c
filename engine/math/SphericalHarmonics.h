#pragma once
// Real orthonormal spherical harmonics Y_lm up to order 8, in Cartesian form (no Condon-Shortley
// phase; Ramamoorthi & Hanrahan 2001's convention): Y_00 = 0.282095, Y_1-1 = 0.488603 y,
// Y_10 = 0.488603 z, Y_11 = 0.488603 x, ... for a unit direction (x, y, z) of world space. Coefficients
// are ordered l = 0..L, m = -l..l: index l*l + l + m. The course's slide "Projection dans une base de
// fonction sphérique" is why: few coefficients capture the low frequencies of distant lighting.

#include <glm/glm.hpp>
#include <vector>

namespace nacre::math {

inline constexpr int MAX_SH_ORDER = 8;
inline constexpr int shCoefficientCount(int order) {
    return (order + 1) * (order + 1);
}
inline constexpr int shIndex(int l, int m) {
    return l * l + l + m;
}

// Every Y_lm(direction) for l <= order into `out` (size shCoefficientCount(order)). `direction` must
// be unit length. Evaluated with the associated Legendre recurrence on z and the real and imaginary
// parts of (x + i y)^m, so there is no trigonometry and no singularity at the poles.
void evaluateSh(const glm::vec3& direction, int order, float* out);
std::vector<float> evaluateSh(const glm::vec3& direction, int order);

// The normalization K_lm = sqrt((2l + 1) / (4 pi) * (l - |m|)! / (l + |m|)!).
double shNormalization(int l, int m);

} // namespace nacre::math
