// Guards the SH projection and irradiance: known functions recover their coefficients, rotating the
// map keeps each band's energy, the irradiance of a constant map is pi L, truncated SH of a sun
// rings negative and the default window fixes it, and the stiff maps (one texel of 1e6, all black)
// give finite, non-negative irradiance.
#include "environment/ShProjection.h"

#include "math/SphericalHarmonics.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <gtest/gtest.h>

namespace nacre::environment {
namespace {

constexpr double PI = 3.14159265358979323846;

EnvironmentMap mapOf(const std::function<glm::vec3(glm::vec3)>& radiance, int width = 512) {
    const int height = width / 2;
    std::vector<glm::vec3> texels;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) texels.push_back(radiance(texelDirection(x, y, width, height)));
    return environmentFromTexels(width, height, std::move(texels), "function");
}

TEST(ShProjectionTest, ConstantRecoversL00) {
    const auto sh = projectSh(mapOf([](glm::vec3) { return glm::vec3(2.0f); }), 2);
    EXPECT_NEAR(sh[0].x, 2.0 * std::sqrt(4.0 * PI), 1e-4);
    for (std::size_t i = 1; i < sh.size(); ++i) EXPECT_NEAR(sh[i].x, 0.0, 1e-4) << i;
}

TEST(ShProjectionTest, LinearLobeRecoversBandOne) {
    // f(w) = 1 + w.y (radiance cannot be negative): L_00 = sqrt(4 pi), and w.y = Y_1-1 / 0.488603 gives
    // L_1-1 = sqrt(4 pi / 3); all others 0.
    const auto sh = projectSh(mapOf([](glm::vec3 d) { return glm::vec3(1.0f + d.y); }), 2);
    for (std::size_t i = 0; i < sh.size(); ++i) {
        const double expected = i == 0                                        ? std::sqrt(4.0 * PI)
                                : static_cast<int>(i) == math::shIndex(1, -1) ? std::sqrt(4.0 * PI / 3.0)
                                                                              : 0.0;
        EXPECT_NEAR(sh[i].x, expected, 2e-4) << i;
    }
}

TEST(ShProjectionTest, ClampedCosineRecoversItsZonalCoefficients) {
    // max(0, w.z): L_00 = sqrt(pi) / 2, L_10 = sqrt(pi / 3), L_20 = sqrt(5 pi) / 8 (Ramamoorthi &
    // Hanrahan 2001, with A_l = sqrt(4 pi / (2l + 1)) L_l0); the other m are 0.
    const auto sh = projectSh(mapOf([](glm::vec3 d) { return glm::vec3(std::max(0.0f, d.z)); }, 1024), 2);
    EXPECT_NEAR(sh[math::shIndex(0, 0)].x, std::sqrt(PI) / 2.0, 1e-3);
    EXPECT_NEAR(sh[math::shIndex(1, 0)].x, std::sqrt(PI / 3.0), 1e-3);
    EXPECT_NEAR(sh[math::shIndex(2, 0)].x, std::sqrt(5.0 * PI) / 8.0, 1e-3);
    for (int i : {math::shIndex(1, -1), math::shIndex(1, 1), math::shIndex(2, -2), math::shIndex(2, 2)})
        EXPECT_NEAR(sh[static_cast<std::size_t>(i)].x, 0.0, 1e-3) << i;
    // The clamped cosine's own coefficients are its convolution weights: A_l = sqrt(4 pi / (2l + 1)) L_l0.
    for (int l = 0; l <= 2; ++l)
        EXPECT_NEAR(std::sqrt(4.0 * PI / (2 * l + 1)) * sh[static_cast<std::size_t>(math::shIndex(l, 0))].x,
                    shading::clampedCosineCoefficient(l), 3e-3)
            << l;
}

double bandEnergy(const std::vector<glm::vec3>& sh, int l) {
    double energy = 0.0;
    for (int m = -l; m <= l; ++m)
        energy += static_cast<double>(sh[static_cast<std::size_t>(math::shIndex(l, m))].x) *
                  sh[static_cast<std::size_t>(math::shIndex(l, m))].x;
    return energy;
}

TEST(ShProjectionTest, RotatingTheMapKeepsBandEnergy) {
    const auto lobe = [](glm::vec3 axis) {
        return [axis](glm::vec3 d) {
            return glm::vec3(std::pow(std::max(0.0f, glm::dot(d, axis)), 4.0f) + 0.1f * d.x);
        };
    };
    const glm::vec3 axis = glm::normalize(glm::vec3(0.2f, 0.9f, 0.3f));
    const glm::mat3 rotation =
        environmentRotation(70.0f) *
        glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, 0.6f, 0.8f), glm::vec3(0, -0.8f, 0.6f));
    const auto original = projectSh(mapOf(lobe(axis)), 4);
    // The rotated map: f'(d) = f(R^T d).
    const auto f = lobe(axis);
    const auto rotated = projectSh(mapOf([&](glm::vec3 d) { return f(glm::transpose(rotation) * d); }), 4);
    bool changed = false;
    for (int l = 0; l <= 4; ++l) {
        EXPECT_NEAR(bandEnergy(rotated, l), bandEnergy(original, l), 2e-3 * (1.0 + bandEnergy(original, l)))
            << "band " << l;
        for (int m = -l; m <= l; ++m)
            changed |= std::abs(rotated[static_cast<std::size_t>(math::shIndex(l, m))].x -
                                original[static_cast<std::size_t>(math::shIndex(l, m))].x) > 1e-2f;
    }
    EXPECT_TRUE(changed) << "the rotation must change the coefficients, or the test proves nothing";
}

TEST(ShProjectionTest, UniformMapIrradianceIsPiTimesRadiance) {
    const auto sh = projectSh(mapOf([](glm::vec3) { return glm::vec3(1.0f); }), 2);
    for (const auto& n : fibonacciDirections(64)) {
        EXPECT_NEAR(shading::shIrradiance(sh, 2, shading::NO_SH_WINDOW, n).x, PI, 1e-4);
        const auto c = shading::shaderIrradianceCoefficients(sh, 2, shading::NO_SH_WINDOW);
        EXPECT_NEAR(shading::shIrradianceOverPi(c, 2, n).x, 1.0, 1e-5);
    }
}

TEST(ShProjectionTest, ShaderCoefficientsAgreeWithTheBasisAtEveryOrder) {
    const auto f = [](glm::vec3 d) {
        return glm::vec3(std::pow(std::max(0.0f, d.y), 8.0f) * 5.0f + 0.2f, d.x * d.x, 1.0f);
    };
    const auto map = mapOf(f, 256);
    for (int order = 0; order <= math::MAX_SH_ORDER; ++order) {
        const auto sh = projectSh(map, order);
        const auto c =
            shading::shaderIrradianceCoefficients(sh, order, shading::ShWindow{shading::ShWindowType::Hann});
        for (const auto& n : fibonacciDirections(32)) {
            const glm::vec3 direct =
                shading::shIrradiance(sh, order, shading::ShWindow{shading::ShWindowType::Hann}, n) /
                static_cast<float>(PI);
            const glm::vec3 folded = shading::shIrradianceOverPi(c, order, n);
            EXPECT_NEAR(folded.x, direct.x, 1e-4 * (1.0 + std::abs(direct.x))) << "order " << order;
            EXPECT_NEAR(folded.y, direct.y, 1e-4 * (1.0 + std::abs(direct.y))) << "order " << order;
        }
    }
}

TEST(ShProjectionTest, OneBrightTexelRingsAndStaysFiniteAndClampedAtZero) {
    std::vector<glm::vec3> texels(256 * 128, glm::vec3(0.0f));
    texels[40 * 256 + 100] = glm::vec3(1e6f);
    const auto map = environmentFromTexels(256, 128, texels, "sun");
    const auto normals = fibonacciDirections(1024);
    for (int order : {2, 4, 8}) {
        const auto sh = projectSh(map, order);
        EXPECT_LT(minimumIrradiance(sh, order, shading::NO_SH_WINDOW, normals), 0.0f)
            << "order " << order << ": truncated SH of a point source rings negative";
        // The default window is narrowed until the irradiance is non-negative on the test normals, and
        // the irradiance the lighting pass uses is clamped at zero between them.
        const auto window = defaultShWindow(sh, order);
        EXPECT_NE(window, shading::NO_SH_WINDOW);
        EXPECT_GE(minimumIrradiance(sh, order, window, normals), 0.0f);
        const auto c = shading::shaderIrradianceCoefficients(sh, order, window);
        for (const auto& n : normals) {
            const glm::vec3 e = glm::max(shading::shIrradianceOverPi(c, order, n), glm::vec3(0.0f));
            EXPECT_TRUE(std::isfinite(e.x) && std::isfinite(e.y) && std::isfinite(e.z));
            EXPECT_GE(std::min({e.x, e.y, e.z}), 0.0f);
        }
    }
}

TEST(ShProjectionTest, TheDefaultWindowIsUsedWhereItRemovesNegativeIrradiance) {
    // A broad bright lobe (a sky near the horizon) rings slightly at order 2; Lanczos or Hann fixes it.
    const auto map = mapOf([](glm::vec3 d) { return glm::vec3(std::pow(std::max(0.0f, d.x), 8.0f)); }, 256);
    const auto sh = projectSh(map, 2);
    const auto normals = fibonacciDirections(1024);
    ASSERT_LT(minimumIrradiance(sh, 2, shading::NO_SH_WINDOW, normals), 0.0f);
    const auto window = defaultShWindow(sh, 2);
    EXPECT_NE(window, shading::NO_SH_WINDOW);
    EXPECT_GE(minimumIrradiance(sh, 2, window, normals), 0.0f) << shading::shWindowName(window.type);
    // The standard-width windows do not fix this one (they attenuate band 2 more than band 1, and band 1
    // is what pushes the back side negative): the search must narrow the window.
    EXPECT_LT(window.width, 3.0);
    // A map that does not ring keeps its unwindowed coefficients.
    const auto soft = projectSh(mapOf([](glm::vec3 d) { return glm::vec3(1.0f + 0.5f * d.y); }, 128), 2);
    EXPECT_EQ(defaultShWindow(soft, 2), shading::NO_SH_WINDOW);
}

TEST(ShProjectionTest, AllBlackMapGivesZeroNotNan) {
    const auto map = environmentFromTexels(64, 32, std::vector<glm::vec3>(64 * 32, glm::vec3(0.0f)), "black");
    const auto sh = projectSh(map, 8);
    const auto c = shading::shaderIrradianceCoefficients(sh, 8, defaultShWindow(sh, 8));
    for (const auto& n : fibonacciDirections(64))
        EXPECT_EQ(shading::shIrradianceOverPi(c, 8, n), glm::vec3(0.0f));
    BruteForceIrradiance brute(map);
    EXPECT_EQ(brute(glm::vec3(0, 1, 0)), glm::vec3(0.0f));
}

TEST(ShProjectionTest, Order2IsCloseToBruteForceOnASmoothMap) {
    const auto map = mapOf([](glm::vec3 d) { return glm::vec3(1.0f + 0.5f * d.y + 0.25f * d.x * d.z); }, 256);
    const auto sh = projectSh(map, 2);
    BruteForceIrradiance brute(map);
    for (const auto& n : fibonacciDirections(64)) {
        const float reference = brute(n).x;
        // A function of bands 0-2 only: order 2 is exact up to quadrature error.
        EXPECT_NEAR(shading::shIrradiance(sh, 2, shading::NO_SH_WINDOW, n).x, reference, 2e-3f * reference);
    }
}

} // namespace
} // namespace nacre::environment

namespace nacre::environment {
namespace {

// The bound measured on the four Poly Haven maps of ../shared/assets/hdr (docs/environment.md has the
// table): order 2 without a window, 256 normals, error relative to max(E, 5 % of mean E).
struct MapBound {
    const char* file;
    double meanPercent, maxPercent;
};

TEST(ShProjectionTest, SharedMapsAgainstBruteForceWithinTheStatedBound) {
    const std::filesystem::path folder = std::filesystem::path(NACRE_SHARED_ASSETS) / "hdr";
    if (!std::filesystem::exists(folder)) GTEST_SKIP() << folder << " not found (set NACRE_SHARED_ASSETS)";
    const MapBound bounds[] = {
        {"empty_warehouse_01_1k.hdr", 3.0, 16.0},
        {"potsdamer_platz_1k.hdr", 2.5, 16.0},
        // A studio: small, strong softboxes over a dark floor, the hardest case for order 2.
        {"studio_small_03_1k.hdr", 30.0, 500.0},
        {"venice_sunset_1k.hdr", 2.5, 16.0}};
    const auto normals = fibonacciDirections(256);
    for (const auto& bound : bounds) {
        const auto map = loadEnvironmentMap(folder / bound.file);
        const auto reference = referenceLuminance(BruteForceIrradiance(map), normals);
        const auto error =
            measureIrradianceError(projectSh(map, 2), 2, shading::NO_SH_WINDOW, normals, reference);
        EXPECT_LT(error.meanPercent, bound.meanPercent) << bound.file;
        EXPECT_LT(error.maxPercent, bound.maxPercent) << bound.file;
        // Order 8 is better still: the bound is for the default order.
        const auto fine =
            measureIrradianceError(projectSh(map, 8), 8, shading::NO_SH_WINDOW, normals, reference);
        EXPECT_LT(fine.meanPercent, error.meanPercent) << bound.file;
        RecordProperty(std::string(bound.file) + "_order2_mean_percent", std::to_string(error.meanPercent));
        RecordProperty(std::string(bound.file) + "_order2_max_percent", std::to_string(error.maxPercent));
    }
}

} // namespace
} // namespace nacre::environment
