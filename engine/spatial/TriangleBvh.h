#pragma once
// Ray-triangle intersection (the course's slide "Intersection Rayon-Triangle", Moller & Trumbore
// 1997) and a triangle BVH per mesh primitive, in object space: every instance of the primitive
// shares it and brings the ray into object space (RayScene).

#include "spatial/Bvh.h"

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace nacre::spatial {

enum class FaceCulling {
    None,      // both sides hit (double-sided materials)
    BackFaces, // the course's test: n . w >= 0 is no hit, n = e0 x e1 (counter-clockwise front faces)
};

// |a| = |n . w| |e0 x e1| below this fraction of |e0| |e1| |w| is a ray parallel to the triangle's
// plane (within about 1e-6 rad), or a degenerate triangle: no hit. Relative, unlike the course's
// absolute epsilon, so that it means the same at every scale.
inline constexpr float PARALLEL_EPSILON = 1e-6f;

struct TriangleIntersection {
    float t = 0.0f;          // o + t w is the hit point
    glm::vec3 barycentric{}; // weights of p0, p1, p2 (they sum to 1)
    bool frontFace = true;   // n . w < 0
};

// The course's algorithm, step by step:
//   e0 = p1 - p0, e1 = p2 - p0, q = w x e1, a = e0 . q      (a = -(e0 x e1) . w)
//   reject when back faces are culled and a <= 0 (n . w >= 0), or when |a| is ~0 (parallel)
//   s = (o - p0) / a, r = s x e0, b0 = s . q, b1 = r . w, b2 = 1 - b0 - b1
//   reject when b0 < 0 or b1 < 0 or b2 < 0;  t = e1 . r;  hit when tMin <= t <= tMax
// b0 multiplies e0 and b1 multiplies e1: the hit is p0 + b0 e0 + b1 e1 = b2 p0 + b0 p1 + b1 p2.
// (The slide writes x = b0 p0 + b1 p1 + b2 p2, which mislabels the weights; `barycentric` here is
// (b2, b0, b1), the weights of p0, p1, p2.)
std::optional<TriangleIntersection> intersectTriangle(const glm::vec3& o, const glm::vec3& w,
                                                      const glm::vec3& p0, const glm::vec3& p1,
                                                      const glm::vec3& p2, float tMin, float tMax,
                                                      FaceCulling culling);

struct TriangleHit {
    static constexpr std::uint32_t NONE = 0xffffffffu;
    std::uint32_t triangle = NONE; // index in the primitive's triangle list
    TriangleIntersection intersection;
    explicit operator bool() const { return triangle != NONE; }
};

class TriangleBvh {
  public:
    TriangleBvh() = default;
    // Triangles (indices[3k], indices[3k+1], indices[3k+2]) of `positions`; with no indices, every
    // three positions. Degenerate triangles are kept (the test never hits them).
    TriangleBvh(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                const BvhBuildSettings& settings = defaultSettings());

    static BvhBuildSettings defaultSettings() { return {SplitMethod::BinnedSah, 8, 1.0f, 1.0f}; }

    std::size_t triangleCount() const { return triangles_.size(); }
    std::span<const BvhNode> nodes() const { return nodes_; }
    std::size_t memoryBytes() const;
    bool empty() const { return triangles_.empty(); }

    // Nearest hit with t in [tMin, tMax] of the object-space ray o + t w; equal t: the lower triangle
    // index. No hit: a TriangleHit whose triangle is NONE.
    TriangleHit intersect(const glm::vec3& o, const glm::vec3& w, float tMin, float tMax,
                          FaceCulling culling) const;
    // The same answer, testing every triangle in index order.
    TriangleHit intersectBruteForce(const glm::vec3& o, const glm::vec3& w, float tMin, float tMax,
                                    FaceCulling culling) const;

  private:
    struct Triangle {
        glm::vec3 p0, p1, p2;
        std::uint32_t index;
    };
    std::vector<BvhNode> nodes_;
    std::vector<Triangle> triangles_;       // in leaf order
    std::vector<std::uint32_t> positionOf_; // triangle index -> place in triangles_
};

} // namespace nacre::spatial
