#pragma once
// The object BVH: one item per drawable (a mesh-primitive instance), over its world-space box in
// double. It answers the frame's frustum culling and leads rays to the objects' triangle trees.
//
// Precision far from the origin: node boxes are float, relative to the tree's origin (the center of
// every object's box) and rounded outward, so they always contain their objects; objects keep their
// double boxes. A frustum test shifts a box by (origin - eye) in double before the cast to float:
// the planes are camera-relative, as the renderer's are (docs/pipeline.md).

#include "math/Frustum.h"
#include "spatial/Bvh.h"
#include "spatial/Slab.h"

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace nacre::spatial {

// A world-space box in double. min > max on some axis: empty.
struct BoxD {
    glm::dvec3 min{std::numeric_limits<double>::max()};
    glm::dvec3 max{-std::numeric_limits<double>::max()};
    bool isEmpty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    bool isFinite() const;
};

// The frame's box-plane test of one object, exactly as brute force does it: the box shifted by the
// eye in double, cast to float, classified against the camera-relative planes (math::classify).
math::Aabb cameraRelativeBox(const BoxD& box, const glm::dvec3& eye);

// Brute force: every object through the test above, in index order. An empty box is never visible;
// a non-finite one always is (the float test gives NaN there, which never reads as Outside).
void cullBruteForce(std::span<const BoxD> boxes, const math::Frustum& cameraRelative, const glm::dvec3& eye,
                    std::vector<std::uint32_t>& visible);

// Puts distinct object indices (each below objectCount), as cull leaves them, in increasing order:
// std::sort for a few, one pass over a flag per object when they are many (more than objectCount / 16).
void sortObjectIndices(std::vector<std::uint32_t>& indices, std::size_t objectCount);

// A ray in world space: origin + t * direction, t in [tMin, tMax]; direction has unit length, so t
// is a distance.
struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};
    double tMin = 0.0;
    double tMax = std::numeric_limits<double>::infinity();
};

struct CullStats {
    std::size_t nodesVisited = 0;
    std::size_t objectsTested = 0; // leaf objects tested one by one
    std::size_t acceptedWhole = 0; // subtrees accepted inside every plane
};

// Relative margin of the inner-node tests: an inner node is Outside (or Inside) a plane only when it
// is so by more than this fraction of the magnitudes in the test (|d| + sum |n_i| (|min_i| + |max_i|)),
// about 100 float ulps, far above the rounding of the float test. So a node dropped or accepted
// whole is one whose every object the exact per-object test drops or keeps: the BVH's accepted set
// is brute force's, bit for bit, and the margin only costs a few more partial nodes at the planes.
inline constexpr float CULL_MARGIN = 1e-5f;

class ObjectBvh {
  public:
    // A refitted tree whose SAH cost grew past this factor of its cost right after its last build is
    // rebuilt by refitOrRebuild (Kopta et al. 2012 and Lauterbach et al. 2006 use the same measure:
    // the refitted tree's SAH cost against the built one's, both normalized by the root's area, so
    // that a scene that only grows or shrinks as a whole does not count as worse).
    static constexpr double REBUILD_COST_RATIO = 1.5;

    // Leaves of up to 8 objects, a node visit costing two object tests: a box-plane test costs the same
    // for both, but a node adds the stack and its children's loads; fewer, fuller leaves also halve the
    // tree's memory against leaves of one (docs/spatial.md has the measurements).
    static BvhBuildSettings defaultSettings() { return {SplitMethod::BinnedSah, 8, 2.0f, 1.0f}; }

    ObjectBvh() = default;
    explicit ObjectBvh(std::span<const BoxD> boxes, const BvhBuildSettings& settings = defaultSettings());

    void build(std::span<const BoxD> boxes, const BvhBuildSettings& settings = defaultSettings());

    std::size_t objectCount() const { return position_.size(); }
    const BoxD& box(std::uint32_t object) const;
    std::span<const BvhNode> nodes() const { return nodes_; }
    const glm::dvec3& origin() const { return origin_; }
    std::size_t memoryBytes() const;

    // Appends to `visible` (not cleared, not sorted: subtree order) every object whose box is not
    // Outside a plane of `cameraRelative` (planes from CameraView::viewProjection(), eye = the
    // camera's position in double). Equal, as a set, to cullBruteForce.
    void cull(const math::Frustum& cameraRelative, const glm::dvec3& eye, std::vector<std::uint32_t>& visible,
              CullStats* stats = nullptr) const;

    // Moving objects: set their new boxes, then refit (node boxes recomputed bottom-up, the tree's
    // shape kept). refit returns the quality ratio, SAH cost now / SAH cost at the last build
    // (infinity when a box became empty or non-finite, or stopped being so: then only a rebuild will do).
    void setBox(std::uint32_t object, const BoxD& box);
    double refit();
    // refit, then rebuild when the ratio exceeds REBUILD_COST_RATIO; returns true when it rebuilt.
    bool refitOrRebuild();
    double costRatio() const { return builtCost_ > 0.0 ? sahCost(nodes_, settings_) / builtCost_ : 1.0; }

    // Calls visit(object, tMax) for each object whose box the ray meets within [ray.tMin, tMax],
    // nearer subtrees first; visit returns the new tMax (the nearest hit so far, or tMax unchanged).
    // Subtrees entered only beyond tMax are skipped; equal distances are still visited, so ties can
    // be broken by the caller.
    template <typename Visit> void traverseRay(const Ray& ray, Visit&& visit) const;

  private:
    void cullInner(const math::Frustum& frustum, const glm::dvec3& shift, const glm::dvec3& eye, float slack,
                   std::vector<std::uint32_t>& visible, CullStats& stats) const;
    void acceptRange(std::uint32_t first, std::uint32_t count, std::vector<std::uint32_t>& visible) const;
    void writeNodeBoxes();

    BvhBuildSettings settings_;
    glm::dvec3 origin_{0.0};
    std::vector<BvhNode> nodes_;
    std::vector<std::uint32_t> order_;    // tree item -> object index
    std::vector<BoxD> orderedBoxes_;      // boxes in tree item order (the leaves' tests read them in a row)
    std::vector<std::uint32_t> position_; // object index -> tree item (NOT_PLACED: not in the tree)
    std::vector<std::uint32_t> alwaysVisible_; // non-finite boxes: no place in the tree, always drawn
    std::vector<std::pair<std::uint32_t, BoxD>> unplaced_; // boxes of the objects not in the tree
    double builtCost_ = 0.0;
    bool needsRebuild_ = false; // an object entered or left the tree (became empty, non-finite or valid)
    static constexpr std::uint32_t NOT_PLACED = 0xffffffffu;
};

// ---- template ------------------------------------------------------------------------------------

template <typename Visit> void ObjectBvh::traverseRay(const Ray& ray, Visit&& visit) const {
    double tMax = ray.tMax;
    for (std::uint32_t object : alwaysVisible_) tMax = visit(object, tMax);
    if (nodes_.empty()) return;
    const SlabRay relative = makeSlabRay(glm::vec3(ray.origin - origin_), glm::vec3(ray.direction));
    std::uint32_t stack[BVH_STACK_SIZE];
    int top = 0;
    float entry = 0.0f;
    if (!slab(relative, nodes_[0].min, nodes_[0].max, ray.tMin, tMax, entry)) return;
    stack[top++] = 0;
    while (top > 0) {
        const BvhNode& node = nodes_[stack[--top]];
        if (node.isLeaf()) {
            // The object's own test is its triangle tree's root box, in object space.
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
                tMax = visit(order_[i], tMax);
            continue;
        }
        const std::uint32_t children[2] = {static_cast<std::uint32_t>(&node - nodes_.data()) + 1, node.right};
        float t[2];
        bool hit[2];
        for (int c = 0; c < 2; ++c)
            hit[c] = slab(relative, nodes_[children[c]].min, nodes_[children[c]].max, ray.tMin, tMax, t[c]);
        // Push the farther child first so that the nearer one is visited next.
        const int nearer = (hit[0] && hit[1]) ? (t[1] < t[0] ? 1 : 0) : (hit[0] ? 0 : 1);
        if (hit[1 - nearer]) stack[top++] = children[1 - nearer];
        if (hit[nearer]) stack[top++] = children[nearer];
    }
}

} // namespace nacre::spatial
