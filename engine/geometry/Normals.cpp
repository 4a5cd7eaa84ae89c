#include "geometry/Normals.h"

#include "VertexMath.h"

#include <cstring>
#include <unordered_map>

namespace nacre::geometry {
namespace {

template <typename T>
std::vector<T> gatherCorners(const std::vector<T>& values, const scene::Primitive& primitive,
                             std::size_t triangles) {
    std::vector<T> gathered;
    gathered.reserve(triangles * 3);
    for (std::size_t t = 0; t < triangles; ++t)
        for (std::size_t k = 0; k < 3; ++k) gathered.push_back(values[cornerVertex(primitive, t, k)]);
    return gathered;
}

struct PositionHash {
    std::size_t operator()(const glm::vec3& p) const {
        std::uint32_t bits[3];
        std::memcpy(bits, &p, sizeof(bits));
        return (std::size_t{bits[0]} * 73856093u) ^ (std::size_t{bits[1]} * 19349663u) ^
               (std::size_t{bits[2]} * 83492791u);
    }
};

// For each vertex, the id of the group of vertices sharing its exact position.
std::vector<std::size_t> weldByPosition(const std::vector<glm::vec3>& positions) {
    std::unordered_map<glm::vec3, std::size_t, PositionHash> groupOf;
    std::vector<std::size_t> groups(positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v)
        groups[v] = groupOf.emplace(positions[v], groupOf.size()).first->second;
    return groups;
}

} // namespace

void generateFlatNormals(scene::Primitive& primitive) {
    const std::size_t triangles = primitive.triangleCount();
    scene::Primitive flat;
    flat.positions = gatherCorners(primitive.positions, primitive, triangles);
    if (!primitive.tangents.empty()) flat.tangents = gatherCorners(primitive.tangents, primitive, triangles);
    if (!primitive.colors.empty()) flat.colors = gatherCorners(primitive.colors, primitive, triangles);
    for (const auto& set : primitive.texCoords)
        flat.texCoords.push_back(gatherCorners(set, primitive, triangles));
    for (const auto& set : primitive.influences)
        flat.influences.push_back({gatherCorners(set.joints, primitive, triangles),
                                   gatherCorners(set.weights, primitive, triangles)});
    // A target's NORMAL displacements would move normals the file did not give: only its positions and
    // tangents follow the corners (the flat normals stay those of the base shape).
    for (const auto& target : primitive.targets) {
        scene::MorphTarget& copy = flat.targets.emplace_back(target);
        copy.positions = target.positions.empty() ? target.positions
                                                  : gatherCorners(target.positions, primitive, triangles);
        copy.normals.clear();
        copy.tangents =
            target.tangents.empty() ? target.tangents : gatherCorners(target.tangents, primitive, triangles);
    }
    flat.normals.reserve(triangles * 3);
    for (std::size_t t = 0; t < triangles; ++t) {
        const glm::vec3 n(faceNormal(glm::dvec3(flat.positions[3 * t]), glm::dvec3(flat.positions[3 * t + 1]),
                                     glm::dvec3(flat.positions[3 * t + 2])));
        flat.normals.insert(flat.normals.end(), {n, n, n});
    }
    flat.material = primitive.material;
    flat.boundsMin = primitive.boundsMin;
    flat.boundsMax = primitive.boundsMax;
    primitive = std::move(flat); // indices stay empty: non-indexed, every 3 vertices a triangle
}

void computeSmoothNormals(scene::Primitive& primitive, NormalWeighting weighting) {
    const std::size_t vertexCount = primitive.vertexCount();
    const std::vector<std::size_t> group = weldByPosition(primitive.positions);
    std::vector<glm::dvec3> sums(vertexCount, glm::dvec3(0.0));
    std::vector<double> voteMagnitudes(vertexCount, 0.0);
    std::vector<glm::dvec3> firstFace(vertexCount, glm::dvec3(0.0));

    for (std::size_t t = 0; t < primitive.triangleCount(); ++t) {
        const std::uint32_t v[3] = {cornerVertex(primitive, t, 0), cornerVertex(primitive, t, 1),
                                    cornerVertex(primitive, t, 2)};
        const glm::dvec3 p[3] = {position(primitive, v[0]), position(primitive, v[1]),
                                 position(primitive, v[2])};
        if (isZeroArea(p[0], p[1], p[2])) continue;
        const glm::dvec3 areaVector = glm::cross(p[1] - p[0], p[2] - p[0]); // |.| = 2 * area
        const glm::dvec3 unit = glm::normalize(areaVector);
        for (int k = 0; k < 3; ++k) {
            double weight = 1.0;
            if (weighting == NormalWeighting::Angle)
                weight = cornerAngle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
            const glm::dvec3 vote = weighting == NormalWeighting::Area ? areaVector : unit * weight;
            const std::size_t g = group[v[k]];
            if (glm::dot(firstFace[g], firstFace[g]) == 0.0) firstFace[g] = unit;
            sums[g] += vote;
            voteMagnitudes[g] += glm::length(vote);
        }
    }

    primitive.normals.assign(vertexCount, glm::vec3(0.0f, 0.0f, 1.0f));
    for (std::size_t vertex = 0; vertex < vertexCount; ++vertex) {
        const std::size_t g = group[vertex];
        const double length = glm::length(sums[g]);
        // Relative to the votes' scale, a near-zero sum means opposite faces cancelled (a sheet seen
        // from both sides): the first face's normal is then the honest choice.
        if (length > 1e-9 * voteMagnitudes[g] && std::isfinite(length))
            primitive.normals[vertex] = glm::vec3(sums[g] / length);
        else if (glm::dot(firstFace[g], firstFace[g]) > 0.0)
            primitive.normals[vertex] = glm::vec3(firstFace[g]);
    }
}

} // namespace nacre::geometry
