#pragma once
// The bounding volume hierarchy both trees share (objects for culling and rays, triangles for rays):
// a binary tree of float boxes in depth-first order, built top-down with a binned surface area
// heuristic (Wald 2007, "On fast Construction of SAH-based Bounding Volume Hierarchies"; the course's
// "biais géométrique ... Surface Area Heuristic"), or with a median split for comparison.
//
// Layout: node 0 is the root; an inner node's first child is the next node, its second child is
// `right`. Every subtree covers a contiguous run [first, first + count) of the tree's item order, so a
// subtree accepted whole is one copy.

#include "math/Aabb.h"

#include <cstdint>
#include <span>
#include <vector>

namespace nacre::spatial {

struct BvhNode {
    glm::vec3 min{0.0f};
    std::uint32_t first = 0; // first item of the subtree, in BuiltBvh::order
    glm::vec3 max{0.0f};
    std::uint32_t count = 0; // items in the subtree
    std::uint32_t right = 0; // index of the second child; 0 (the root, never a child) marks a leaf
    bool isLeaf() const { return right == 0; }
};

enum class SplitMethod {
    BinnedSah, // the split of least SAH cost among BVH_BINS - 1 planes per axis, on all three axes
    Median,    // half the items on each side, along the widest axis of their centroids
};

struct BvhBuildSettings {
    SplitMethod method = SplitMethod::BinnedSah;
    int maxLeafSize = 4;           // a node with more items is always split
    float traversalCost = 1.0f;    // SAH cost of visiting a node, relative to testing one item
    float intersectionCost = 1.0f; // SAH cost of testing one item (a box against planes, a triangle)
};

// Bins per axis of the binned SAH: Wald (2007) finds 16 about as good as a full sweep.
inline constexpr int BVH_BINS = 16;
// Past this depth a node is split at the median: an SAH that keeps cutting off one item at a time
// (exponentially spaced items) would otherwise make a degenerate, very deep tree.
inline constexpr int MAX_SAH_DEPTH = 48;

struct BuiltBvh {
    std::vector<BvhNode> nodes;
    std::vector<std::uint32_t> order; // item indices in leaf order
};

// Builds over `boxes` (items with an empty box are still placed: the caller leaves them out first if
// it wants). An empty input gives no node.
BuiltBvh buildBvh(std::span<const math::Aabb> boxes, const BvhBuildSettings& settings);

// The tree's SAH cost, normalized by the root's area (MacDonald & Booth 1990): the expected cost of a
// query that reaches the root, with the settings' traversal and intersection costs. A root of zero
// area (all items at one point) counts every node as reached.
double sahCost(std::span<const BvhNode> nodes, const BvhBuildSettings& settings);

float surfaceArea(const glm::vec3& min, const glm::vec3& max);

// Float boxes that contain the double ones: each bound rounded outward (toward -inf for min, +inf for
// max) after subtracting `origin`.
math::Aabb outwardFloatBox(const glm::dvec3& min, const glm::dvec3& max, const glm::dvec3& origin);

} // namespace nacre::spatial
