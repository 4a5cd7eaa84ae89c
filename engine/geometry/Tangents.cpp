#include "geometry/Tangents.h"

#include "VertexMath.h"

#include <array>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace nacre::geometry {
namespace {

// Below this |det| of the UV edge matrix a triangle has no usable UV parameterization.
constexpr double kUvAreaEpsilon = 1e-20;

struct TriangleFrame {
    glm::dvec3 tangent{0.0};   // dP/du
    glm::dvec3 bitangent{0.0}; // -dP/dv: "up" in the image (see below)
    bool valid = false;
};

TriangleFrame triangleFrame(const glm::dvec3 p[3], const glm::dvec2 uv[3]) {
    TriangleFrame frame;
    if (isZeroArea(p[0], p[1], p[2])) return frame;
    const glm::dvec3 e1 = p[1] - p[0];
    const glm::dvec3 e2 = p[2] - p[0];
    const glm::dvec2 d1 = uv[1] - uv[0];
    const glm::dvec2 d2 = uv[2] - uv[0];
    const double det = d1.x * d2.y - d2.x * d1.y; // twice the signed UV area
    // Relative test: UVs live in [0, 1] mostly, but atlases use tiny ranges.
    const double uvScale = std::max(glm::dot(d1, d1), glm::dot(d2, d2));
    if (!(std::abs(det) > kUvAreaEpsilon) || !(std::abs(det) > 1e-12 * uvScale)) return frame;
    frame.tangent = (e1 * d2.y - e2 * d1.y) / det;
    // glTF puts the UV origin at the image's top-left (§3.8.4.1 "Images"), so v grows downwards, while a
    // normal map's +Y (green) points up the image, as in the exporters' MikkTSpace (run in a v-up UV
    // space, then flipped). The bitangent the shader rebuilds is therefore -dP/dv. Checked against the
    // exported tangents of the NormalTangentMirrorTest sample: same directions, same signs.
    frame.bitangent = -(e2 * d1.x - e1 * d2.x) / det;
    frame.valid = isFiniteVector(frame.tangent) && isFiniteVector(frame.bitangent);
    return frame;
}

// Vertices that MikkTSpace would treat as one: same position, normal and uv bits.
std::vector<std::size_t> weldVertices(const scene::Primitive& primitive, const std::vector<glm::vec2>& uvs) {
    using Key = std::array<std::uint32_t, 8>;
    std::map<Key, std::size_t> ids;
    std::vector<std::size_t> weld(primitive.vertexCount());
    for (std::size_t v = 0; v < weld.size(); ++v) {
        Key key{};
        std::memcpy(&key[0], &primitive.positions[v], 12);
        std::memcpy(&key[3], &primitive.normals[v], 12);
        std::memcpy(&key[6], &uvs[v], 8);
        weld[v] = ids.emplace(key, ids.size()).first->second;
    }
    return weld;
}

glm::dvec3 unitNormal(const scene::Primitive& primitive, std::uint32_t vertex, const glm::dvec3& fallback) {
    const glm::dvec3 n(primitive.normals[vertex]);
    const double length = glm::length(n);
    return (length > 0.0 && std::isfinite(length)) ? n / length : fallback;
}

struct Accumulator {
    glm::dvec3 tangent{0.0};
    glm::dvec3 bitangent{0.0};
    bool used = false;
};

template <typename T> void appendCopy(std::vector<T>& values, std::uint32_t vertex) {
    if (!values.empty()) values.push_back(T(values[vertex]));
}

} // namespace

void generateTangents(scene::Primitive& primitive, int texCoordSet) {
    const std::size_t vertexCount = primitive.vertexCount();
    if (primitive.normals.size() != vertexCount)
        throw std::invalid_argument("generateTangents: the primitive needs normals first");
    if (texCoordSet < 0 || static_cast<std::size_t>(texCoordSet) >= primitive.texCoords.size() ||
        primitive.texCoords[static_cast<std::size_t>(texCoordSet)].size() != vertexCount)
        throw std::invalid_argument("generateTangents: the primitive has no TEXCOORD_" +
                                    std::to_string(texCoordSet));
    const std::vector<glm::vec2>& uvs = primitive.texCoords[static_cast<std::size_t>(texCoordSet)];
    const std::size_t triangles = primitive.triangleCount();
    std::vector<std::size_t> weld = weldVertices(primitive, uvs);

    // Groups are (welded vertex, handedness): index 2 * weld + (sign < 0).
    std::vector<Accumulator> groups(2 * vertexCount);
    std::vector<int> cornerSign(triangles * 3, 0); // 0: the triangle gives no direction
    for (std::size_t t = 0; t < triangles; ++t) {
        std::uint32_t v[3];
        glm::dvec3 p[3];
        glm::dvec2 uv[3];
        for (std::size_t k = 0; k < 3; ++k) {
            v[k] = cornerVertex(primitive, t, k);
            p[k] = position(primitive, v[k]);
            uv[k] = glm::dvec2(uvs[v[k]]);
        }
        const TriangleFrame frame = triangleFrame(p, uv);
        if (!frame.valid) continue;
        const glm::dvec3 geometric = faceNormal(p[0], p[1], p[2]);
        for (std::size_t k = 0; k < 3; ++k) {
            const glm::dvec3 n = unitNormal(primitive, v[k], geometric);
            // MikkTSpace projects the face's vectors into each corner's tangent plane before summing.
            const glm::dvec3 t0 = frame.tangent - n * glm::dot(n, frame.tangent);
            const glm::dvec3 b0 = frame.bitangent - n * glm::dot(n, frame.bitangent);
            const double tLength = glm::length(t0);
            const double bLength = glm::length(b0);
            if (!(tLength > 1e-12 * glm::length(frame.tangent)) || !(bLength > 0.0)) continue;
            const int sign = glm::dot(glm::cross(n, frame.tangent), frame.bitangent) < 0.0 ? -1 : 1;
            const double angle = cornerAngle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
            Accumulator& group = groups[2 * weld[v[k]] + (sign < 0 ? 1 : 0)];
            group.tangent += t0 / tLength * angle;
            group.bitangent += b0 / bLength * angle;
            group.used = true;
            cornerSign[t * 3 + k] = sign;
        }
    }

    // Corners without a direction join a group their vertex already has (positive first).
    for (std::size_t t = 0; t < triangles; ++t)
        for (std::size_t k = 0; k < 3; ++k) {
            int& sign = cornerSign[t * 3 + k];
            if (sign != 0) continue;
            const std::size_t w = weld[cornerVertex(primitive, t, k)];
            sign = (!groups[2 * w].used && groups[2 * w + 1].used) ? -1 : 1;
        }

    // Split: a vertex index used with both signs keeps the positive side, the negative side moves to a
    // copy appended at the end. Non-indexed primitives never share a vertex between triangles.
    if (!primitive.indices.empty()) {
        std::unordered_map<std::uint32_t, std::uint32_t> negativeCopy;
        std::vector<bool> hasPositive(vertexCount, false);
        for (std::size_t c = 0; c < primitive.indices.size(); ++c)
            if (cornerSign[c] > 0) hasPositive[primitive.indices[c]] = true;
        for (std::size_t c = 0; c < primitive.indices.size(); ++c) {
            const std::uint32_t vertex = primitive.indices[c];
            if (cornerSign[c] > 0 || !hasPositive[vertex]) continue;
            auto [it, inserted] =
                negativeCopy.emplace(vertex, static_cast<std::uint32_t>(primitive.positions.size()));
            if (inserted) {
                appendCopy(primitive.positions, vertex);
                appendCopy(primitive.normals, vertex);
                appendCopy(primitive.colors, vertex);
                for (auto& set : primitive.texCoords) appendCopy(set, vertex);
                for (auto& set : primitive.influences) {
                    appendCopy(set.joints, vertex);
                    appendCopy(set.weights, vertex);
                }
                for (auto& target : primitive.targets) {
                    appendCopy(target.positions, vertex);
                    appendCopy(target.normals, vertex);
                    appendCopy(target.tangents, vertex);
                }
            }
            primitive.indices[c] = it->second;
        }
        // A copy belongs to its original's weld, and reads that weld's negative group.
        weld.resize(primitive.positions.size());
        for (const auto& [original, copy] : negativeCopy) weld[copy] = weld[original];
    }

    // One sign per (possibly new) vertex, read from the corners that use it.
    std::vector<int> vertexSign(primitive.positions.size(), 1);
    for (std::size_t t = 0; t < triangles; ++t)
        for (std::size_t k = 0; k < 3; ++k) vertexSign[cornerVertex(primitive, t, k)] = cornerSign[t * 3 + k];

    primitive.tangents.assign(primitive.positions.size(), glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    for (std::size_t vertex = 0; vertex < primitive.positions.size(); ++vertex) {
        const int sign = vertexSign[vertex];
        const Accumulator& group = groups[2 * weld[vertex] + (sign < 0 ? 1 : 0)];
        const glm::dvec3 n = unitNormal(primitive, static_cast<std::uint32_t>(vertex), glm::dvec3(0, 0, 1));
        glm::dvec3 tangent = group.tangent - n * glm::dot(n, group.tangent); // Gram-Schmidt
        const double length = glm::length(tangent);
        double w = sign;
        if (group.used && length > 1e-12 && std::isfinite(length)) {
            tangent /= length;
            const double handedness = glm::dot(glm::cross(n, tangent), group.bitangent);
            if (handedness != 0.0) w = handedness < 0.0 ? -1.0 : 1.0;
        } else {
            tangent = anyPerpendicular(n); // degenerate UVs: any frame is as good as another
        }
        primitive.tangents[vertex] = glm::vec4(glm::vec3(tangent), static_cast<float>(w));
    }
}

} // namespace nacre::geometry
