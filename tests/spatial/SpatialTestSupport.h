#pragma once
// Random scenes and cameras for the spatial tests.

#include "math/Frustum.h"
#include "math/Projection.h"
#include "spatial/ObjectBvh.h"

#include <algorithm>
#include <glm/gtc/quaternion.hpp>
#include <random>
#include <vector>

namespace nacre::spatial::testing {

using Rng = std::mt19937_64;

inline double uniform(Rng& rng, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline glm::dvec3 uniformPoint(Rng& rng, const glm::dvec3& lo, const glm::dvec3& hi) {
    return {uniform(rng, lo.x, hi.x), uniform(rng, lo.y, hi.y), uniform(rng, lo.z, hi.z)};
}

inline BoxD boxAround(const glm::dvec3& center, const glm::dvec3& half) {
    return {center - half, center + half};
}

// n boxes with centers uniform in [-extent, extent]^3 + offset, half sizes up to maxHalf.
inline std::vector<BoxD> uniformBoxes(Rng& rng, std::size_t n, double extent, double maxHalf,
                                      const glm::dvec3& offset = glm::dvec3(0.0)) {
    std::vector<BoxD> boxes;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 c = offset + uniformPoint(rng, glm::dvec3(-extent), glm::dvec3(extent));
        boxes.push_back(boxAround(c, uniformPoint(rng, glm::dvec3(0.0), glm::dvec3(maxHalf))));
    }
    return boxes;
}

// n boxes in `clusters` Gaussian clusters (sigma = extent / 20) around uniform centers.
inline std::vector<BoxD> clusteredBoxes(Rng& rng, std::size_t n, std::size_t clusters, double extent,
                                        double maxHalf, const glm::dvec3& offset = glm::dvec3(0.0)) {
    std::vector<glm::dvec3> centers;
    for (std::size_t c = 0; c < clusters; ++c)
        centers.push_back(offset + uniformPoint(rng, glm::dvec3(-extent), glm::dvec3(extent)));
    std::normal_distribution<double> normal(0.0, extent / 20.0);
    std::vector<BoxD> boxes;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 c = centers[i % clusters] + glm::dvec3(normal(rng), normal(rng), normal(rng));
        boxes.push_back(boxAround(c, uniformPoint(rng, glm::dvec3(0.0), glm::dvec3(maxHalf))));
    }
    return boxes;
}

inline glm::dmat3 randomRotation(Rng& rng) {
    std::normal_distribution<double> normal;
    glm::dquat q(normal(rng), normal(rng), normal(rng), normal(rng));
    return glm::mat3_cast(glm::normalize(q));
}

struct TestCamera {
    glm::dvec3 eye{0.0};
    glm::dmat3 worldFromCamera{1.0};
    glm::mat4 projection{1.0};
    bool orthographic = false;
    // Camera-relative view-projection, as render::CameraView::viewProjection builds it.
    glm::mat4 viewProjection() const {
        return projection * glm::mat4(glm::mat3(glm::transpose(worldFromCamera)));
    }
    math::Frustum frustum() const { return math::frustumFromViewProjection(viewProjection()); }
};

// A random perspective (finite or infinite far) or orthographic camera at `eye`, scaled by `scale`.
inline TestCamera randomCamera(Rng& rng, const glm::dvec3& eye, double scale) {
    TestCamera camera;
    camera.eye = eye;
    camera.worldFromCamera = randomRotation(rng);
    const float aspect = static_cast<float>(uniform(rng, 0.5, 2.5));
    const float znear = static_cast<float>(scale * uniform(rng, 1e-3, 0.3));
    const int kind = static_cast<int>(uniform(rng, 0.0, 3.0));
    if (kind == 2) {
        camera.orthographic = true;
        const float ymag = static_cast<float>(scale * uniform(rng, 0.05, 1.0));
        camera.projection = math::orthographicReversedZ(
            ymag * aspect, ymag, znear, znear + static_cast<float>(scale * uniform(rng, 0.1, 3.0)));
    } else {
        const float yfov = static_cast<float>(uniform(rng, 0.1, 2.5));
        std::optional<float> zfar;
        if (kind == 1) zfar = znear + static_cast<float>(scale * uniform(rng, 0.1, 3.0));
        camera.projection = math::perspectiveReversedZ(yfov, aspect, znear, zfar);
    }
    return camera;
}

inline std::vector<std::uint32_t> sorted(std::vector<std::uint32_t> v) {
    std::sort(v.begin(), v.end());
    return v;
}

} // namespace nacre::spatial::testing
