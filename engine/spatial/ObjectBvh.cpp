#include "spatial/ObjectBvh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nacre::spatial {
namespace {

// Inner-node classification against one plane with the CULL_MARGIN slack (see ObjectBvh.h).
// `slack` adds the double rounding of the shift (origin - eye), a constant per frame.
math::Containment classifyWithMargin(const math::Plane& plane, const math::Aabb& box, float slack) {
    const glm::vec3 center = 0.5f * (box.min + box.max);
    const glm::vec3 half = 0.5f * (box.max - box.min);
    const glm::vec3 absNormal = glm::abs(plane.normal);
    const float s = glm::dot(plane.normal, center) + plane.d;
    const float r = glm::dot(half, absNormal);
    const float magnitude = std::abs(plane.d) + glm::dot(absNormal, glm::abs(box.min) + glm::abs(box.max));
    const float margin = CULL_MARGIN * magnitude + slack;
    if (s + r < -margin) return math::Containment::Outside;
    if (s - r >= margin) return math::Containment::Inside;
    return math::Containment::Intersecting;
}

double maxAbs(const glm::dvec3& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

} // namespace

bool BoxD::isFinite() const {
    for (int axis = 0; axis < 3; ++axis)
        if (!std::isfinite(min[axis]) || !std::isfinite(max[axis])) return false;
    return true;
}

math::Aabb cameraRelativeBox(const BoxD& box, const glm::dvec3& eye) {
    return math::Aabb::fromMinMax(glm::vec3(box.min - eye), glm::vec3(box.max - eye));
}

void cullBruteForce(std::span<const BoxD> boxes, const math::Frustum& cameraRelative, const glm::dvec3& eye,
                    std::vector<std::uint32_t>& visible) {
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const BoxD& box = boxes[i];
        if (!box.isFinite()) {
            visible.push_back(static_cast<std::uint32_t>(i));
            continue;
        }
        if (box.isEmpty()) continue;
        if (cameraRelative.classify(cameraRelativeBox(box, eye)) != math::Containment::Outside)
            visible.push_back(static_cast<std::uint32_t>(i));
    }
}

void sortObjectIndices(std::vector<std::uint32_t>& indices, std::size_t objectCount) {
    if (indices.size() * 16 <= objectCount) {
        std::sort(indices.begin(), indices.end());
        return;
    }
    std::vector<std::uint8_t> flags(objectCount, 0);
    for (std::uint32_t i : indices) flags[i] = 1;
    indices.clear();
    for (std::size_t i = 0; i < objectCount; ++i)
        if (flags[i]) indices.push_back(static_cast<std::uint32_t>(i));
}

ObjectBvh::ObjectBvh(std::span<const BoxD> boxes, const BvhBuildSettings& settings) {
    build(boxes, settings);
}

void ObjectBvh::build(std::span<const BoxD> boxes, const BvhBuildSettings& settings) {
    settings_ = settings;
    nodes_.clear();
    unplaced_.clear();
    order_.clear();
    orderedBoxes_.clear();
    alwaysVisible_.clear();
    needsRebuild_ = false;

    // The origin: the center of every finite, non-empty box.
    std::vector<std::uint32_t> placed;
    placed.reserve(boxes.size());
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        if (!boxes[i].isFinite() || boxes[i].isEmpty()) {
            unplaced_.emplace_back(static_cast<std::uint32_t>(i), boxes[i]);
            if (!boxes[i].isFinite()) alwaysVisible_.push_back(static_cast<std::uint32_t>(i));
        } else {
            placed.push_back(static_cast<std::uint32_t>(i));
            lo = glm::min(lo, boxes[i].min);
            hi = glm::max(hi, boxes[i].max);
        }
    }
    origin_ = placed.empty() ? glm::dvec3(0.0) : 0.5 * lo + 0.5 * hi;

    std::vector<math::Aabb> floatBoxes(placed.size());
    for (std::size_t i = 0; i < placed.size(); ++i)
        floatBoxes[i] = outwardFloatBox(boxes[placed[i]].min, boxes[placed[i]].max, origin_);
    BuiltBvh built = buildBvh(floatBoxes, settings_);
    nodes_ = std::move(built.nodes);
    order_.resize(built.order.size());
    orderedBoxes_.resize(built.order.size());
    position_.assign(boxes.size(), NOT_PLACED);
    for (std::size_t i = 0; i < built.order.size(); ++i) {
        order_[i] = placed[built.order[i]];
        orderedBoxes_[i] = boxes[order_[i]];
        position_[order_[i]] = static_cast<std::uint32_t>(i);
    }
    builtCost_ = sahCost(nodes_, settings_);
}

std::size_t ObjectBvh::memoryBytes() const {
    return nodes_.capacity() * sizeof(BvhNode) + order_.capacity() * sizeof(std::uint32_t) +
           orderedBoxes_.capacity() * sizeof(BoxD) + position_.capacity() * sizeof(std::uint32_t) +
           alwaysVisible_.capacity() * sizeof(std::uint32_t) + unplaced_.capacity() * sizeof(unplaced_[0]);
}

const BoxD& ObjectBvh::box(std::uint32_t object) const {
    const std::uint32_t position = position_.at(object);
    for (auto entry = unplaced_.rbegin(); entry != unplaced_.rend(); ++entry) // newest first
        if (entry->first == object) return entry->second;
    if (position != NOT_PLACED) return orderedBoxes_[position];
    throw std::logic_error("ObjectBvh::box: object without a box");
}

void ObjectBvh::acceptRange(std::uint32_t first, std::uint32_t count,
                            std::vector<std::uint32_t>& visible) const {
    visible.insert(visible.end(), order_.begin() + first, order_.begin() + first + count);
}

void ObjectBvh::cull(const math::Frustum& cameraRelative, const glm::dvec3& eye,
                     std::vector<std::uint32_t>& visible, CullStats* stats) const {
    CullStats local;
    visible.insert(visible.end(), alwaysVisible_.begin(), alwaysVisible_.end());
    if (!nodes_.empty()) {
        const glm::dvec3 shift = origin_ - eye;
        // The rounding of (node - origin) + (origin - eye) against (object - eye), in double: a few
        // double ulps of the largest coordinate involved.
        const float slack = static_cast<float>(8.0 * std::numeric_limits<double>::epsilon() *
                                               (maxAbs(origin_) + maxAbs(eye) + maxAbs(shift)) * 2.0);
        cullInner(cameraRelative, shift, eye, slack, visible, local);
    }
    if (stats) *stats = local;
}

void ObjectBvh::cullInner(const math::Frustum& frustum, const glm::dvec3& shift, const glm::dvec3& eye,
                          float slack, std::vector<std::uint32_t>& visible, CullStats& stats) const {
    struct Entry {
        std::uint32_t node;
        std::uint32_t planes; // bit i: the node's parent straddled plane i, so test it
    };
    constexpr std::uint32_t ALL_PLANES = (1u << math::Frustum::SideCount) - 1u;
    Entry stack[BVH_STACK_SIZE];
    int top = 0;
    stack[top++] = {0, ALL_PLANES};
    while (top > 0) {
        const Entry entry = stack[--top];
        const BvhNode& node = nodes_[entry.node];
        ++stats.nodesVisited;
        std::uint32_t planes = entry.planes;
        const math::Aabb box = math::Aabb::fromMinMax(glm::vec3(glm::dvec3(node.min) + shift),
                                                      glm::vec3(glm::dvec3(node.max) + shift));
        bool outside = false;
        for (std::uint32_t p = 0; p < math::Frustum::SideCount; ++p) {
            if (!(planes & (1u << p))) continue;
            const math::Containment c = classifyWithMargin(frustum.planes[p], box, slack);
            if (c == math::Containment::Outside) {
                outside = true;
                break;
            }
            if (c == math::Containment::Inside) planes &= ~(1u << p);
        }
        if (outside) continue;
        if (planes == 0) {
            ++stats.acceptedWhole;
            acceptRange(node.first, node.count, visible);
            continue;
        }
        if (node.isLeaf()) {
            // The exact per-object test, on the planes this node still straddles (the others hold
            // every object inside by the margin).
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                ++stats.objectsTested;
                const math::Aabb objectBox = cameraRelativeBox(orderedBoxes_[i], eye);
                bool drop = false;
                for (std::uint32_t p = 0; p < math::Frustum::SideCount && !drop; ++p)
                    if ((planes & (1u << p)) &&
                        math::classify(frustum.planes[p], objectBox) == math::Containment::Outside)
                        drop = true;
                if (!drop) visible.push_back(order_[i]);
            }
            continue;
        }
        stack[top++] = {node.right, planes};
        stack[top++] = {entry.node + 1, planes};
    }
}

void ObjectBvh::setBox(std::uint32_t object, const BoxD& box) {
    const std::uint32_t position = position_.at(object);
    if (position != NOT_PLACED && box.isFinite() && !box.isEmpty()) {
        orderedBoxes_[position] = box;
        return;
    }
    // An object that was or becomes empty or non-finite changes which objects the tree holds: kept
    // aside (the newest entry wins) until the rebuild.
    needsRebuild_ = true;
    unplaced_.emplace_back(object, box);
}

void ObjectBvh::writeNodeBoxes() {
    // Children come after their parent in depth-first order: one backward sweep is bottom-up.
    for (std::size_t n = nodes_.size(); n-- > 0;) {
        BvhNode& node = nodes_[n];
        math::Aabb box;
        if (node.isLeaf()) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
                box.expand(outwardFloatBox(orderedBoxes_[i].min, orderedBoxes_[i].max, origin_));
        } else {
            const BvhNode& left = nodes_[n + 1];
            const BvhNode& right = nodes_[node.right];
            box.expand(math::Aabb::fromMinMax(left.min, left.max));
            box.expand(math::Aabb::fromMinMax(right.min, right.max));
        }
        node.min = box.min;
        node.max = box.max;
    }
}

double ObjectBvh::refit() {
    if (needsRebuild_) return std::numeric_limits<double>::infinity();
    writeNodeBoxes();
    return costRatio();
}

bool ObjectBvh::refitOrRebuild() {
    if (refit() <= REBUILD_COST_RATIO) return false;
    std::vector<BoxD> boxes(objectCount());
    for (std::size_t i = 0; i < order_.size(); ++i) boxes[order_[i]] = orderedBoxes_[i];
    for (const auto& [index, box] : unplaced_) boxes[index] = box; // in order: the last setBox wins
    build(boxes, settings_);
    return true;
}

} // namespace nacre::spatial
