// The ray under a pixel projects back onto that pixel's center, from the near plane to the far plane.

#include "spatial/PixelRay.h"

#include "SpatialTestSupport.h"

#include <gtest/gtest.h>

namespace nacre::spatial {
namespace {

using namespace testing;

TEST(PixelRayTest, RayProjectsOntoThePixelCenter) {
    Rng rng(4);
    constexpr int W = 640, H = 360;
    for (int c = 0; c < 60; ++c) {
        const TestCamera camera =
            randomCamera(rng, uniformPoint(rng, glm::dvec3(-1e6), glm::dvec3(1e6)), 10.0);
        const glm::dmat4 viewProjection(camera.viewProjection());
        for (const auto& [x, y] :
             {std::pair{0, 0}, std::pair{W - 1, H - 1}, std::pair{123, 45}, std::pair{W / 2, H / 2}}) {
            const Ray ray = pixelRay(camera.eye, camera.worldFromCamera, camera.projection,
                                     camera.orthographic, W, H, x, y);
            EXPECT_NEAR(glm::length(ray.direction), 1.0, 1e-12);
            const double tEnd = std::isfinite(ray.tMax) ? ray.tMax : ray.tMin * 1e3;
            for (double f : {0.0, 0.3, 1.0}) {
                const double t = ray.tMin + f * (tEnd - ray.tMin);
                const glm::dvec3 relative = ray.origin - camera.eye + t * ray.direction;
                const glm::dvec4 clip = viewProjection * glm::dvec4(relative, 1.0);
                const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
                EXPECT_NEAR((ndc.x * 0.5 + 0.5) * W, x + 0.5, 1e-3) << "camera " << c;
                EXPECT_NEAR((0.5 - ndc.y * 0.5) * H, y + 0.5, 1e-3) << "camera " << c;
                if (f == 0.0) {
                    EXPECT_NEAR(ndc.z, 1.0, 1e-4) << "the ray starts on the near plane";
                }
                if (f == 1.0 && std::isfinite(ray.tMax)) {
                    EXPECT_NEAR(ndc.z, 0.0, 1e-4) << "and ends on the far plane";
                }
            }
        }
    }
}

TEST(PixelRayTest, CenterPixelLooksForward) {
    TestCamera camera;
    camera.projection = math::perspectiveReversedZ(0.8f, 2.0f, 0.1f, std::nullopt);
    const Ray ray = pixelRay(camera.eye, camera.worldFromCamera, camera.projection, false, 2, 2, 0.5, 0.5);
    EXPECT_NEAR(ray.direction.z, -1.0, 1e-12);
    EXPECT_TRUE(std::isinf(ray.tMax));
    EXPECT_NEAR(ray.tMin, 0.1, 1e-7);
    // Top-left pixel: up (+Y) and left (-X).
    const Ray corner = pixelRay(camera.eye, camera.worldFromCamera, camera.projection, false, 2, 2, 0, 0);
    EXPECT_LT(corner.direction.x, 0.0);
    EXPECT_GT(corner.direction.y, 0.0);
}

} // namespace
} // namespace nacre::spatial
