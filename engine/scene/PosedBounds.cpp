#include "scene/Scene.h"

#include <cmath>

namespace nacre::scene {
namespace {

void growByBox(glm::dvec3& lo, glm::dvec3& hi, const glm::dmat4& transform, const glm::dvec3& boxMin,
               const glm::dvec3& boxMax, double widen) {
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 c((corner & 1) ? boxMax.x : boxMin.x, (corner & 2) ? boxMax.y : boxMin.y,
                           (corner & 4) ? boxMax.z : boxMin.z);
        const glm::dvec3 p = glm::dvec3(transform * glm::dvec4(c, 1.0));
        lo = glm::min(lo, p - widen);
        hi = glm::max(hi, p + widen);
    }
}

// |M|_F of the 3x3 part: an upper bound of |M d| / |d| (the spectral norm), cheap and safe.
double frobenius3(const glm::dmat4& m) {
    double sum = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) sum += m[c][r] * m[c][r];
    return std::sqrt(sum);
}

} // namespace

void MorphTarget::measure() {
    positionMin = positionMax = glm::vec3(0.0f);
    maxDisplacement = 0.0f;
    for (const glm::vec3& d : positions) {
        positionMin = glm::min(positionMin, d);
        positionMax = glm::max(positionMax, d);
        maxDisplacement = std::max(maxDisplacement, glm::length(d));
    }
}

std::vector<JointBox> jointBindBoxes(const Primitive& primitive, const Skin& skin) {
    std::vector<JointBox> boxes(skin.joints.size());
    // The box's space: the joint's bind space, or mesh space (bindToMesh = identity) where the inverse
    // bind matrix cannot be inverted; skin matrix * bindToMesh maps either to world space.
    std::vector<glm::dmat4> toBox(boxes.size(), glm::dmat4(1.0));
    for (std::size_t j = 0; j < boxes.size() && j < skin.inverseBindMatrices.size(); ++j) {
        const glm::dmat4& inverseBind = skin.inverseBindMatrices[j];
        const double det = glm::determinant(glm::dmat3(inverseBind));
        if (!(std::abs(det) > 1e-300) || !std::isfinite(det)) continue;
        toBox[j] = inverseBind;
        boxes[j].bindToMesh = glm::inverse(inverseBind);
    }
    for (const SkinInfluences& set : primitive.influences)
        for (std::size_t v = 0; v < set.joints.size(); ++v)
            for (int i = 0; i < 4; ++i) {
                const std::size_t joint = set.joints[v][i];
                if (set.weights[v][i] <= 0.0f || joint >= boxes.size()) continue;
                const glm::dvec3 p =
                    glm::dvec3(toBox[joint] * glm::dvec4(glm::dvec3(primitive.positions[v]), 1.0));
                boxes[joint].min = glm::min(boxes[joint].min, p);
                boxes[joint].max = glm::max(boxes[joint].max, p);
            }
    return boxes;
}

void posedBounds(const Primitive& primitive, const MeshInstance& instance,
                 std::span<const JointBox> jointBoxes, glm::dvec3& boundsMin, glm::dvec3& boundsMax) {
    boundsMin = glm::dvec3(std::numeric_limits<double>::max());
    boundsMax = glm::dvec3(-std::numeric_limits<double>::max());
    const std::size_t targets = std::min(primitive.targets.size(), instance.morphWeights.size());
    if (!instance.skinMatrices.empty() && !primitive.influences.empty()) {
        // Skinned: the morph displacement d (|d| <= reach) moves a joint's point M p by M d.
        double reach = 0.0;
        for (std::size_t t = 0; t < targets; ++t)
            reach += std::abs(instance.morphWeights[t]) * primitive.targets[t].maxDisplacement;
        for (std::size_t j = 0; j < jointBoxes.size() && j < instance.skinMatrices.size(); ++j) {
            const JointBox& box = jointBoxes[j];
            if (box.min.x > box.max.x) continue; // the joint moves no vertex of this primitive
            const glm::dmat4& m = instance.skinMatrices[j];
            // m * bindToMesh is the joint's world transform: the bind-space box turns with its bone.
            growByBox(boundsMin, boundsMax, m * box.bindToMesh, box.min, box.max, reach * frobenius3(m));
        }
        return;
    }
    // The base box plus, per axis, each target's least and greatest displacement times its weight.
    glm::dvec3 lo(primitive.boundsMin), hi(primitive.boundsMax);
    for (std::size_t t = 0; t < targets; ++t) {
        const double w = instance.morphWeights[t];
        const glm::dvec3 a = w * glm::dvec3(primitive.targets[t].positionMin);
        const glm::dvec3 b = w * glm::dvec3(primitive.targets[t].positionMax);
        lo += glm::min(a, b);
        hi += glm::max(a, b);
    }
    growByBox(boundsMin, boundsMax, instance.world, lo, hi, 0.0);
}

} // namespace nacre::scene
