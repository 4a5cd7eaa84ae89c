#pragma once
// Barycentric coordinates of a point in a triangle.

#include <glm/glm.hpp>
#include <optional>

namespace nacre::math {

// A triangle is degenerate when |(v1 - v0) x (v2 - v0)| <= this * |v1 - v0| |v2 - v0|, i.e. when the
// sine of its angle at v0 is below 1e-6: the float cross product of two vectors has a rounding error
// of a few 1e-7 of |a| |b|, so below this the computed normal is noise and the weights meaningless.
inline constexpr float MIN_TRIANGLE_SINE = 1e-6f;

// Barycentric coordinates (l0, l1, l2) of x in the triangle (v0, v1, v2), the course's formula
// (slide "Coordonnees barycentrique"), with n = (v1 - v0) x (v2 - v0) and a = n / |n|^2:
//     l0 = ((v2 - v1) x (x - v1)) . a
//     l1 = ((v0 - v2) x (x - v2)) . a
//     l2 = ((v1 - v0) x (x - v0)) . a
// (each is the signed area of the sub-triangle opposite v_i over the triangle's area). The slide also
// divides each line by (v1 - v0) x (v2 - v0); that division is already inside a (a vector cannot be a
// divisor), so it is not applied twice. For x off the plane, the result is that of x's orthogonal
// projection onto the plane. l0 + l1 + l2 = 1 up to rounding; all >= 0 iff x is inside.
// Returns nullopt for a degenerate (zero-area) triangle, where the weights are undefined.
std::optional<glm::vec3> barycentric(const glm::vec3& x, const glm::vec3& v0, const glm::vec3& v1,
                                     const glm::vec3& v2);

} // namespace nacre::math
