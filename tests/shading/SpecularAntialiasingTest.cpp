// Specular anti-aliasing's roughness (shading/SpecularAntialiasing.h, the CPU twin of
// shaders/include/specular_aa.glsl; docs/antialiasing.md): the kernels from their definitions, and the
// widened roughness.
#include "shading/SpecularAntialiasing.h"

#include "shading/Constants.h"

#include <cmath>
#include <gtest/gtest.h>

namespace nacre::shading {
namespace {

TEST(SpecularAntialiasingTest, NoVarianceKeepsTheRoughness) {
    for (const float roughness : {0.0f, 0.05f, 0.3f, 0.7f, 1.0f})
        EXPECT_FLOAT_EQ(specularAntialiasedRoughness(roughness, 0.0f), roughness);
    EXPECT_EQ(geometricRoughnessKernel(glm::vec3(0.0f), glm::vec3(0.0f)), 0.0f);
    // A unit normal's 8-bit encoding is no spread, however it rounds.
    EXPECT_EQ(normalMapRoughnessKernel(1.0f, 1.0f), 0.0f);
    EXPECT_EQ(normalMapRoughnessKernel(1.0f - 0.99f * NORMAL_MAP_LENGTH_NOISE, 1.0f), 0.0f);
}

TEST(SpecularAntialiasingTest, KernelsAddToAlphaSquared) {
    // alpha^2 = roughness^4 plus the kernel: a mirror takes the kernel's alpha exactly.
    EXPECT_NEAR(std::pow(specularAntialiasedRoughness(0.0f, 0.04f), 4.0f), 0.04f, 1e-6f);
    EXPECT_NEAR(std::pow(specularAntialiasedRoughness(0.5f, 0.01f), 4.0f), 0.0625f + 0.01f, 1e-6f);
    // Never above 1, and never below the material's.
    EXPECT_FLOAT_EQ(specularAntialiasedRoughness(0.9f, 5.0f), 1.0f);
    for (const float kernel : {1e-6f, 1e-3f, 0.1f})
        EXPECT_GT(specularAntialiasedRoughness(0.2f, kernel), 0.2f);
}

TEST(SpecularAntialiasingTest, GeometricKernelFromTheDerivativesUpToItsThreshold) {
    const glm::vec3 dx(0.01f, 0.0f, 0.0f), dy(0.0f, 0.02f, 0.0f);
    EXPECT_NEAR(geometricRoughnessKernel(dx, dy), 2.0f * SPECULAR_AA_PIXEL_VARIANCE * (1e-4f + 4e-4f), 1e-9f);
    EXPECT_NEAR(SPECULAR_AA_PIXEL_VARIANCE, 1.0f / (2.0f * 3.14159265f), 1e-6f); // Tokuyoshi and Kaplanyan's
    // A normal turning by a radian a pixel (a silhouette) adds at most the threshold.
    EXPECT_EQ(geometricRoughnessKernel(glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f)),
              SPECULAR_AA_THRESHOLD);
}

TEST(SpecularAntialiasingTest, NormalMapKernelIsTheVonMisesFisherSpread) {
    // Normals spread with angular variance s^2 per axis average to a length r = 1 - s^2 (small s): the
    // vMF fit's kappa is then about 1 / s^2, and alpha^2 = 2 s^2.
    const float s2 = 0.01f;
    const float r = 1.0f - s2 - NORMAL_MAP_LENGTH_NOISE;
    EXPECT_NEAR(normalMapRoughnessKernel(r, 1.0f), 2.0f * s2, 0.1f * 2.0f * s2);
    // The kernel grows as the length falls, and with the square of the map's scale.
    EXPECT_LT(normalMapRoughnessKernel(0.98f, 1.0f), normalMapRoughnessKernel(0.9f, 1.0f));
    EXPECT_NEAR(normalMapRoughnessKernel(0.9f, 2.0f), 4.0f * normalMapRoughnessKernel(0.9f, 1.0f), 1e-6f);
    // kappa = (3r - r^3) / (1 - r^2) at r = 0.5: (1.5 - 0.125) / 0.75.
    const float rHalf = 0.5f - NORMAL_MAP_LENGTH_NOISE;
    EXPECT_NEAR(normalMapRoughnessKernel(rHalf, 1.0f), 2.0f / (1.375f / 0.75f), 1e-5f);
}

} // namespace
} // namespace nacre::shading
