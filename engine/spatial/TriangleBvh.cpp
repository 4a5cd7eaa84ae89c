#include "spatial/TriangleBvh.h"

#include "spatial/Slab.h"

#include <cmath>

namespace nacre::spatial {

std::optional<TriangleIntersection> intersectTriangle(const glm::vec3& o, const glm::vec3& w,
                                                      const glm::vec3& p0, const glm::vec3& p1,
                                                      const glm::vec3& p2, float tMin, float tMax,
                                                      FaceCulling culling) {
    const glm::vec3 e0 = p1 - p0;
    const glm::vec3 e1 = p2 - p0;
    const glm::vec3 q = glm::cross(w, e1);
    const float a = glm::dot(e0, q);
    if (culling == FaceCulling::BackFaces && a <= 0.0f) return std::nullopt;
    const float scale =
        PARALLEL_EPSILON * PARALLEL_EPSILON * glm::dot(e0, e0) * glm::dot(e1, e1) * glm::dot(w, w);
    if (!(a * a > scale)) return std::nullopt; // parallel, degenerate, or NaN
    const glm::vec3 s = (o - p0) / a;
    const glm::vec3 r = glm::cross(s, e0);
    const float b0 = glm::dot(s, q);
    const float b1 = glm::dot(r, w);
    const float b2 = 1.0f - b0 - b1;
    if (b0 < 0.0f || b1 < 0.0f || b2 < 0.0f) return std::nullopt;
    const float t = glm::dot(e1, r);
    if (!(t >= tMin && t <= tMax)) return std::nullopt;
    return TriangleIntersection{t, glm::vec3(b2, b0, b1), a > 0.0f};
}

TriangleBvh::TriangleBvh(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                         const BvhBuildSettings& settings) {
    const std::size_t count = (indices.empty() ? positions.size() : indices.size()) / 3;
    std::vector<Triangle> triangles(count);
    std::vector<math::Aabb> boxes(count);
    for (std::size_t k = 0; k < count; ++k) {
        const auto vertex = [&](std::size_t corner) -> glm::vec3 {
            const std::size_t i = indices.empty() ? 3 * k + corner : indices[3 * k + corner];
            return i < positions.size() ? positions[i] : glm::vec3(std::nanf(""));
        };
        Triangle& triangle = triangles[k];
        triangle = {vertex(0), vertex(1), vertex(2), static_cast<std::uint32_t>(k)};
        math::Aabb box;
        box.expand(triangle.p0);
        box.expand(triangle.p1);
        box.expand(triangle.p2);
        // A triangle with a non-finite vertex can never be hit: give it a point box at the origin so
        // that it does not spoil the tree.
        bool finite = true;
        for (int axis = 0; axis < 3; ++axis)
            finite = finite && std::isfinite(box.min[axis]) && std::isfinite(box.max[axis]);
        if (!finite) box = math::Aabb::fromMinMax(glm::vec3(0.0f), glm::vec3(0.0f));
        boxes[k] = box;
    }
    BuiltBvh built = buildBvh(boxes, settings);
    nodes_ = std::move(built.nodes);
    triangles_.resize(count);
    positionOf_.resize(count);
    for (std::size_t i = 0; i < built.order.size(); ++i) {
        triangles_[i] = triangles[built.order[i]];
        positionOf_[built.order[i]] = static_cast<std::uint32_t>(i);
    }
}

std::size_t TriangleBvh::memoryBytes() const {
    return nodes_.capacity() * sizeof(BvhNode) + triangles_.capacity() * sizeof(Triangle) +
           positionOf_.capacity() * sizeof(std::uint32_t);
}

namespace {

// Keeps the lexicographic minimum of (t, triangle index).
void consider(TriangleHit& best, std::uint32_t index, const std::optional<TriangleIntersection>& candidate) {
    if (!candidate) return;
    if (!best || candidate->t < best.intersection.t ||
        (candidate->t == best.intersection.t && index < best.triangle)) {
        best.triangle = index;
        best.intersection = *candidate;
    }
}

} // namespace

TriangleHit TriangleBvh::intersect(const glm::vec3& o, const glm::vec3& w, float tMin, float tMax,
                                   FaceCulling culling) const {
    TriangleHit best;
    if (nodes_.empty()) return best;
    const SlabRay ray = makeSlabRay(o, w);
    float entry = 0.0f;
    const auto limit = [&] { return best ? best.intersection.t : tMax; };
    if (!slab(ray, nodes_[0].min, nodes_[0].max, tMin, tMax, entry)) return best;
    struct Entry {
        std::uint32_t node;
        float entry;
    };
    Entry stack[BVH_STACK_SIZE];
    int top = 0;
    stack[top++] = {0, entry};
    while (top > 0) {
        const Entry current = stack[--top];
        if (current.entry > limit()) continue; // a nearer hit was found since it was pushed
        const BvhNode& node = nodes_[current.node];
        if (node.isLeaf()) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                const Triangle& tri = triangles_[i];
                consider(best, tri.index,
                         intersectTriangle(o, w, tri.p0, tri.p1, tri.p2, tMin, limit(), culling));
            }
            continue;
        }
        const std::uint32_t children[2] = {current.node + 1, node.right};
        float t[2] = {0.0f, 0.0f};
        bool hit[2];
        for (int c = 0; c < 2; ++c)
            hit[c] = slab(ray, nodes_[children[c]].min, nodes_[children[c]].max, tMin, limit(), t[c]);
        const int nearer = (hit[0] && hit[1]) ? (t[1] < t[0] ? 1 : 0) : (hit[0] ? 0 : 1);
        if (hit[1 - nearer]) stack[top++] = {children[1 - nearer], t[1 - nearer]};
        if (hit[nearer]) stack[top++] = {children[nearer], t[nearer]};
    }
    return best;
}

TriangleHit TriangleBvh::intersectBruteForce(const glm::vec3& o, const glm::vec3& w, float tMin, float tMax,
                                             FaceCulling culling) const {
    TriangleHit best;
    for (std::uint32_t k = 0; k < positionOf_.size(); ++k) {
        const Triangle& tri = triangles_[positionOf_[k]];
        consider(best, k,
                 intersectTriangle(o, w, tri.p0, tri.p1, tri.p2, tMin, best ? best.intersection.t : tMax,
                                   culling));
    }
    return best;
}

} // namespace nacre::spatial
