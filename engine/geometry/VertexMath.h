#pragma once
// Small vector helpers shared by the normal and tangent generators. All in double: the inputs are
// float, but cross products of nearly parallel edges lose most of their bits in float.

#include "scene/Scene.h"

#include <cstdint>
#include <glm/glm.hpp>

namespace nacre::geometry {

// A unit vector perpendicular to `v`, the same for the same input (crosses v with the world axis it
// is least aligned with). +X when v is zero or not finite.
glm::dvec3 anyPerpendicular(const glm::dvec3& v);

bool isFiniteVector(const glm::dvec3& v);

// The unit normal of triangle (a, b, c) by the right-hand rule. A zero-area triangle (collinear or
// coincident points) gets a stable fallback: perpendicular to its longest edge, or +Z when its
// points coincide. Never NaN.
glm::dvec3 faceNormal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// True when the triangle's area is negligible against its edge lengths (relative test, so that tiny
// and huge models behave alike).
bool isZeroArea(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// The interior angle at `corner` between the edges to `next` and `previous`; 0 when an edge is 0.
double cornerAngle(const glm::dvec3& corner, const glm::dvec3& next, const glm::dvec3& previous);

// Vertex index of corner k (0..2) of triangle t, for indexed and non-indexed primitives.
inline std::uint32_t cornerVertex(const scene::Primitive& primitive, std::size_t triangle, std::size_t k) {
    const std::size_t corner = triangle * 3 + k;
    return primitive.indices.empty() ? static_cast<std::uint32_t>(corner) : primitive.indices[corner];
}

inline glm::dvec3 position(const scene::Primitive& primitive, std::uint32_t vertex) {
    return glm::dvec3(primitive.positions[vertex]);
}

} // namespace nacre::geometry
