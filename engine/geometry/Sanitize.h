#pragma once
// Repairs the vertex vectors a file got wrong: zero-length or NaN normals and tangents.

#include "scene/Scene.h"

#include <cstddef>

namespace nacre::geometry {

struct SanitizeCounts {
    std::size_t normalsReplaced = 0;    // zero, NaN or infinite: replaced by the face normal
    std::size_t tangentsReplaced = 0;   // zero, NaN, infinite or parallel to the normal
    std::size_t handednessReplaced = 0; // w neither +1 nor -1 (0, NaN): set to +1 (or its sign)
    std::size_t total() const { return normalsReplaced + tangentsReplaced + handednessReplaced; }
};

// Normalizes normals and tangents; a broken normal becomes the (area-weighted) normal of the faces
// around the vertex, a broken tangent a unit vector perpendicular to the normal. Tangents are also made
// orthogonal to their normal (Gram-Schmidt), as the shader's TBN basis assumes. Returns what was fixed
// so that the caller can warn.
SanitizeCounts sanitizeVertexData(scene::Primitive& primitive);

} // namespace nacre::geometry
