#include "geometry/Sanitize.h"

#include "VertexMath.h"

#include <cmath>

namespace nacre::geometry {
namespace {

// The area-weighted normal of the faces around each vertex, computed only when some normal needs it.
std::vector<glm::dvec3> faceNormalsAroundVertices(const scene::Primitive& primitive) {
    std::vector<glm::dvec3> sums(primitive.vertexCount(), glm::dvec3(0.0));
    for (std::size_t t = 0; t < primitive.triangleCount(); ++t) {
        const std::uint32_t v[3] = {cornerVertex(primitive, t, 0), cornerVertex(primitive, t, 1),
                                    cornerVertex(primitive, t, 2)};
        const glm::dvec3 p0 = position(primitive, v[0]), p1 = position(primitive, v[1]),
                         p2 = position(primitive, v[2]);
        const glm::dvec3 weighted =
            isZeroArea(p0, p1, p2) ? faceNormal(p0, p1, p2) * 1e-30 : glm::cross(p1 - p0, p2 - p0);
        for (const std::uint32_t vertex : v) sums[vertex] += weighted;
    }
    return sums;
}

bool isUsable(const glm::dvec3& v) {
    const double length = glm::length(v);
    return std::isfinite(length) && length > 1e-30;
}

} // namespace

SanitizeCounts sanitizeVertexData(scene::Primitive& primitive) {
    SanitizeCounts counts;
    std::vector<glm::dvec3> around;
    for (std::size_t vertex = 0; vertex < primitive.normals.size(); ++vertex) {
        const glm::dvec3 n(primitive.normals[vertex]);
        if (isUsable(n) && isFiniteVector(n)) {
            primitive.normals[vertex] = glm::vec3(glm::normalize(n));
            continue;
        }
        if (around.empty()) around = faceNormalsAroundVertices(primitive);
        const glm::dvec3 replacement =
            isUsable(around[vertex]) ? glm::normalize(around[vertex]) : glm::dvec3(0, 0, 1);
        primitive.normals[vertex] = glm::vec3(replacement);
        ++counts.normalsReplaced;
    }

    for (std::size_t vertex = 0; vertex < primitive.tangents.size(); ++vertex) {
        glm::vec4& tangent = primitive.tangents[vertex];
        const glm::dvec3 n =
            vertex < primitive.normals.size() ? glm::dvec3(primitive.normals[vertex]) : glm::dvec3(0, 0, 1);
        glm::dvec3 t(tangent);
        if (isFiniteVector(t) && isUsable(t)) {
            t = glm::normalize(t);
            t -= n * glm::dot(n, t);
        }
        // A tangent (almost) along the normal spans no tangent plane: as broken as a zero one.
        if (isFiniteVector(t) && glm::length(t) > 1e-6) {
            t = glm::normalize(t);
        } else {
            t = anyPerpendicular(n);
            ++counts.tangentsReplaced;
        }
        float w = tangent.w;
        if (!std::isfinite(w) || w == 0.0f) {
            w = 1.0f;
            ++counts.handednessReplaced;
        } else if (w != 1.0f && w != -1.0f) {
            w = w < 0.0f ? -1.0f : 1.0f; // quantized exports round 1 to 0.99998: only the sign matters
        }
        tangent = glm::vec4(glm::vec3(t), w);
    }
    return counts;
}

} // namespace nacre::geometry
