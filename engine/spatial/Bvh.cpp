#include "spatial/Bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace nacre::spatial {
namespace {

struct Builder {
    std::span<const math::Aabb> boxes;
    const BvhBuildSettings& settings;
    std::vector<glm::vec3> centroids;
    BuiltBvh result;

    struct Bin {
        math::Aabb box;
        std::uint32_t count = 0;
    };

    // Median split of order[begin, end) along the widest centroid axis; returns the middle.
    std::uint32_t medianSplit(std::uint32_t begin, std::uint32_t end, const math::Aabb& centroidBox) {
        const glm::vec3 extent = centroidBox.max - centroidBox.min;
        const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
        const std::uint32_t middle = begin + (end - begin) / 2;
        auto* order = result.order.data();
        std::nth_element(order + begin, order + middle, order + end, [&](std::uint32_t a, std::uint32_t b) {
            return centroids[a][axis] < centroids[b][axis];
        });
        return middle;
    }

    // Returns the split point of order[begin, end), or `end` for a leaf.
    std::uint32_t chooseSplit(std::uint32_t begin, std::uint32_t end, const math::Aabb& box,
                              const math::Aabb& centroidBox, int depth) {
        const std::uint32_t count = end - begin;
        if (count <= 1) return end;
        const auto maxLeaf = static_cast<std::uint32_t>(std::max(settings.maxLeafSize, 1));
        if (settings.method == SplitMethod::Median || depth > MAX_SAH_DEPTH) {
            if (count <= maxLeaf) return end;
            return medianSplit(begin, end, centroidBox);
        }
        const glm::vec3 extent = centroidBox.max - centroidBox.min;
        const float parentArea = surfaceArea(box.min, box.max);
        float bestCost = std::numeric_limits<float>::infinity();
        int bestAxis = -1, bestSplit = 0;
        for (int axis = 0; axis < 3; ++axis) {
            if (!(extent[axis] > 0.0f)) continue;
            std::array<Bin, BVH_BINS> bins{};
            const float scale = static_cast<float>(BVH_BINS) / extent[axis];
            for (std::uint32_t i = begin; i < end; ++i) {
                const std::uint32_t item = result.order[i];
                const int b = std::min(
                    BVH_BINS - 1, static_cast<int>((centroids[item][axis] - centroidBox.min[axis]) * scale));
                bins[static_cast<std::size_t>(b)].box.expand(boxes[item]);
                ++bins[static_cast<std::size_t>(b)].count;
            }
            // Sweep from the right, keeping the cost of every suffix, then from the left.
            std::array<float, BVH_BINS> rightAreaTimesCount{};
            math::Aabb rightBox;
            std::uint32_t rightCount = 0;
            for (int b = BVH_BINS - 1; b > 0; --b) {
                rightBox.expand(bins[static_cast<std::size_t>(b)].box);
                rightCount += bins[static_cast<std::size_t>(b)].count;
                rightAreaTimesCount[static_cast<std::size_t>(b)] =
                    rightCount ? surfaceArea(rightBox.min, rightBox.max) * static_cast<float>(rightCount)
                               : 0.0f;
            }
            math::Aabb leftBox;
            std::uint32_t leftCount = 0;
            for (int b = 0; b < BVH_BINS - 1; ++b) {
                leftBox.expand(bins[static_cast<std::size_t>(b)].box);
                leftCount += bins[static_cast<std::size_t>(b)].count;
                if (leftCount == 0 || leftCount == count) continue;
                const float leftTerm = surfaceArea(leftBox.min, leftBox.max) * static_cast<float>(leftCount);
                const float areas = leftTerm + rightAreaTimesCount[static_cast<std::size_t>(b + 1)];
                // A parent of zero area (zero-size items at one place along two axes): every child
                // is reached, the cost is the count.
                const float weighted = parentArea > 0.0f ? areas / parentArea : static_cast<float>(count);
                const float cost = settings.traversalCost + settings.intersectionCost * weighted;
                if (cost < bestCost) {
                    bestCost = cost;
                    bestAxis = axis;
                    bestSplit = b;
                }
            }
        }
        const float leafCost = settings.intersectionCost * static_cast<float>(count);
        if (count <= maxLeaf && (bestAxis < 0 || leafCost <= bestCost)) return end;
        // Every centroid at one point: no plane separates them, cut the run in two.
        if (bestAxis < 0) return begin + count / 2;
        const float scale = static_cast<float>(BVH_BINS) / extent[bestAxis];
        const float minimum = centroidBox.min[bestAxis];
        auto* order = result.order.data();
        auto* middle = std::partition(order + begin, order + end, [&](std::uint32_t item) {
            const int b =
                std::min(BVH_BINS - 1, static_cast<int>((centroids[item][bestAxis] - minimum) * scale));
            return b <= bestSplit;
        });
        const auto split = static_cast<std::uint32_t>(middle - order);
        if (split == begin || split == end) return medianSplit(begin, end, centroidBox);
        return split;
    }

    void build(std::uint32_t nodeIndex, std::uint32_t begin, std::uint32_t end, int depth) {
        math::Aabb box, centroidBox;
        for (std::uint32_t i = begin; i < end; ++i) {
            const std::uint32_t item = result.order[i];
            box.expand(boxes[item]);
            centroidBox.expand(centroids[item]);
        }
        {
            BvhNode& node = result.nodes[nodeIndex];
            node.min = box.min;
            node.max = box.max;
            node.first = begin;
            node.count = end - begin;
            node.right = 0;
        }
        const std::uint32_t split = chooseSplit(begin, end, box, centroidBox, depth);
        if (split == end) return;
        const auto left = static_cast<std::uint32_t>(result.nodes.size());
        result.nodes.emplace_back();
        build(left, begin, split, depth + 1);
        const auto right = static_cast<std::uint32_t>(result.nodes.size());
        result.nodes.emplace_back();
        result.nodes[nodeIndex].right = right;
        build(right, split, end, depth + 1);
    }
};

} // namespace

float surfaceArea(const glm::vec3& min, const glm::vec3& max) {
    const glm::vec3 d = glm::max(max - min, glm::vec3(0.0f));
    return 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);
}

math::Aabb outwardFloatBox(const glm::dvec3& min, const glm::dvec3& max, const glm::dvec3& origin) {
    math::Aabb box;
    for (int axis = 0; axis < 3; ++axis) {
        const double lo = min[axis] - origin[axis];
        const double hi = max[axis] - origin[axis];
        float flo = static_cast<float>(lo);
        float fhi = static_cast<float>(hi);
        if (static_cast<double>(flo) > lo) flo = std::nextafter(flo, -std::numeric_limits<float>::infinity());
        if (static_cast<double>(fhi) < hi) fhi = std::nextafter(fhi, std::numeric_limits<float>::infinity());
        box.min[axis] = flo;
        box.max[axis] = fhi;
    }
    return box;
}

BuiltBvh buildBvh(std::span<const math::Aabb> boxes, const BvhBuildSettings& settings) {
    Builder builder{boxes, settings, {}, {}};
    if (boxes.empty()) return {};
    builder.centroids.resize(boxes.size());
    builder.result.order.resize(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        builder.centroids[i] = boxes[i].center();
        builder.result.order[i] = static_cast<std::uint32_t>(i);
    }
    // At most 2n - 1 nodes; reserving them keeps the recursion's node indices stable and cheap.
    builder.result.nodes.reserve(2 * boxes.size() - 1);
    builder.result.nodes.emplace_back();
    builder.build(0, 0, static_cast<std::uint32_t>(boxes.size()), 0);
    builder.result.nodes.shrink_to_fit();
    return std::move(builder.result);
}

double sahCost(std::span<const BvhNode> nodes, const BvhBuildSettings& settings) {
    if (nodes.empty()) return 0.0;
    const double rootArea = surfaceArea(nodes[0].min, nodes[0].max);
    double cost = 0.0;
    for (const BvhNode& node : nodes) {
        const double area = surfaceArea(node.min, node.max);
        const double reached = rootArea > 0.0 ? area / rootArea : 1.0;
        cost += reached * (node.isLeaf() ? settings.intersectionCost * node.count : settings.traversalCost);
    }
    return cost;
}

} // namespace nacre::spatial
