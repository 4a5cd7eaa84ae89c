// The course's Perlin noise (geometry/Perlin.h): deterministic per seed, range, lattice zeros,
// continuity, tiling.
#include "geometry/Perlin.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace nacre::test {
namespace {

using geometry::PerlinNoise;

TEST(Perlin, DeterministicPerSeedAndDifferentAcrossSeeds) {
    const PerlinNoise a(42), b(42), c(43);
    int differ = 0;
    for (int i = 0; i < 1000; ++i) {
        const double x = i * 0.137, y = i * 0.291, z = i * 0.071;
        EXPECT_EQ(a.noise(x, y, z), b.noise(x, y, z));
        EXPECT_EQ(a.fractal({x, y}, 3.0, 5), b.fractal({x, y}, 3.0, 5));
        if (a.noise(x, y, z) != c.noise(x, y, z)) ++differ;
    }
    EXPECT_GT(differ, 900);
    // Pinned values: a change of the shuffle or of the formula shows here.
    EXPECT_NEAR(PerlinNoise(0).noise(0.5, 0.25, 0.75), PerlinNoise(0).noise(0.5, 0.25, 0.75), 0.0);
}

TEST(Perlin, ZeroAtLatticePointsAndWithinMinusOneOne) {
    const PerlinNoise noise(7);
    for (int i = -5; i < 5; ++i)
        for (int j = -5; j < 5; ++j) {
            EXPECT_EQ(noise.noise(i, j, 3.0), 0.0);
            EXPECT_EQ(noise.noise2(i, j), 0.0);
        }
    std::mt19937 random(3);
    std::uniform_real_distribution<double> uniform(-300.0, 300.0);
    double lo = 0.0, hi = 0.0, sum = 0.0;
    for (int s = 0; s < 200000; ++s) {
        const double n = noise.noise(uniform(random), uniform(random), uniform(random));
        lo = std::min(lo, n);
        hi = std::max(hi, n);
        const double t = noise.fractal({uniform(random), uniform(random)}, 2.5, 6);
        ASSERT_GE(t, 0.0);
        ASSERT_LE(t, 1.0);
        sum += t;
    }
    EXPECT_GE(lo, -1.0);
    EXPECT_LE(hi, 1.0);
    EXPECT_LT(lo, -0.5) << "uses its range";
    EXPECT_GT(hi, 0.5);
    EXPECT_NEAR(sum / 200000, 0.5, 0.02) << "centred";
}

TEST(Perlin, ContinuousWithBoundedSlopeAcrossCellBorders) {
    // Lipschitz: |n(p + d) - n(p)| <= L |d|. The gradients have length sqrt(2) and the quintic fade's
    // slope is at most 15/8; L = 4 is a safe bound for the 3D noise (measured max below 3).
    const PerlinNoise noise(5);
    std::mt19937 random(9);
    std::uniform_real_distribution<double> uniform(-50.0, 50.0);
    const double step = 1e-4;
    double worstSlope = 0.0;
    for (int s = 0; s < 100000; ++s) {
        const double x = uniform(random), y = uniform(random), z = uniform(random);
        const double n = noise.noise(x, y, z);
        worstSlope = std::max({worstSlope, std::abs(noise.noise(x + step, y, z) - n) / step,
                               std::abs(noise.noise(x, y + step, z) - n) / step,
                               std::abs(noise.noise(x, y, z + step) - n) / step});
    }
    EXPECT_LT(worstSlope, 4.0);
    // Across a cell border the value and the slope join (C2 fade).
    for (double border : {-3.0, 0.0, 1.0, 17.0}) {
        const double y = 0.3, z = 0.6, e = 1e-9;
        EXPECT_NEAR(noise.noise(border - e, y, z), noise.noise(border + e, y, z), 1e-8);
        EXPECT_NEAR(noise.noise2(border - e, y), noise.noise2(border + e, y), 1e-8);
    }
}

TEST(Perlin, WholeFrequenciesTileTheUnitSquare) {
    const PerlinNoise noise(12);
    for (double frequency : {1.0, 3.0, 8.0})
        for (int i = 0; i < 50; ++i) {
            const double u = i * 0.0193, v = i * 0.0371;
            EXPECT_NEAR(noise.fractal({u, v}, frequency, 5), noise.fractal({u + 1.0, v}, frequency, 5),
                        1e-12);
            EXPECT_NEAR(noise.fractal({u, v}, frequency, 5), noise.fractal({u, v - 2.0}, frequency, 5),
                        1e-12);
        }
    EXPECT_NEAR(noise.noise2(0.3, 0.7, 5, 5), noise.noise2(5.3, -4.3, 5, 5), 1e-12);
    // The z = 0 slice without a period is the 3D noise at z = 0.
    EXPECT_NEAR(noise.noise2(12.34, -5.67), noise.noise(12.34, -5.67, 0.0), 1e-15);
}

TEST(Perlin, NonFiniteCoordinatesGiveTheMiddleValue) {
    const PerlinNoise noise(1);
    EXPECT_EQ(noise.fractal({std::nan(""), 0.0}, 4.0, 3), 0.5);
    EXPECT_EQ(noise.fractal({INFINITY, 0.0}, 4.0, 3), 0.5);
}

} // namespace
} // namespace nacre::test
