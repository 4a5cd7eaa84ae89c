// The exact-coverage reference of the anti-aliasing measurements: known areas, area conservation, and
// an independent estimate (a dense grid of point-in-polygon tests).
#include "math/PolygonCoverage.h"

#include <cmath>
#include <gtest/gtest.h>

namespace nacre::math {
namespace {

TEST(PolygonCoverageTest, AxisAlignedSquareCoversWholePixels) {
    const std::vector<glm::dvec2> square{{1, 1}, {3, 1}, {3, 3}, {1, 3}};
    const std::vector<double> c = convexPolygonCoverage(square, 4, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            EXPECT_DOUBLE_EQ(c[static_cast<std::size_t>(y * 4 + x)],
                             (x >= 1 && x <= 2 && y >= 1 && y <= 2) ? 1.0 : 0.0)
                << x << "," << y;
}

TEST(PolygonCoverageTest, DiagonalHalvesThePixelsItCrosses) {
    const std::vector<glm::dvec2> triangle{{0, 0}, {2, 0}, {0, 2}}; // clockwise in y-down coordinates
    const std::vector<double> c = convexPolygonCoverage(triangle, 2, 2);
    EXPECT_DOUBLE_EQ(c[0], 1.0);
    EXPECT_DOUBLE_EQ(c[1], 0.5);
    EXPECT_DOUBLE_EQ(c[2], 0.5);
    EXPECT_DOUBLE_EQ(c[3], 0.0);
}

std::vector<glm::dvec2> rotatedSquare(glm::dvec2 center, double half, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    std::vector<glm::dvec2> corners;
    for (const glm::dvec2 corner :
         {glm::dvec2(-1, -1), glm::dvec2(1, -1), glm::dvec2(1, 1), glm::dvec2(-1, 1)})
        corners.push_back(center +
                          half * glm::dvec2(c * corner.x - s * corner.y, s * corner.x + c * corner.y));
    return corners;
}

TEST(PolygonCoverageTest, CoverageSumsToTheArea) {
    const auto square = rotatedSquare({20.3, 17.9}, 9.1, 0.6180339887);
    const std::vector<double> c = convexPolygonCoverage(square, 40, 36);
    double sum = 0.0;
    for (const double value : c) {
        EXPECT_GE(value, 0.0);
        EXPECT_LE(value, 1.0);
        sum += value;
    }
    EXPECT_NEAR(sum, (2.0 * 9.1) * (2.0 * 9.1), 1e-9);
    EXPECT_NEAR(std::abs(signedArea(square)), (2.0 * 9.1) * (2.0 * 9.1), 1e-9);
}

TEST(PolygonCoverageTest, EdgePixelsMatchADenseGridOfPointTests) {
    const auto square = rotatedSquare({8.2, 7.7}, 5.3, 0.6180339887);
    const std::vector<double> c = convexPolygonCoverage(square, 16, 16);
    const auto inside = [&](glm::dvec2 p) {
        for (std::size_t i = 0; i < square.size(); ++i) {
            const glm::dvec2 a = square[i], b = square[(i + 1) % square.size()];
            if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) < 0.0) return false;
        }
        return true;
    };
    constexpr int GRID = 400; // 160000 points a pixel: the estimate is within about 1/400 of the area
    int edgePixels = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const double exact = c[static_cast<std::size_t>(y * 16 + x)];
            if (exact == 0.0 || exact == 1.0) continue;
            ++edgePixels;
            int hits = 0;
            for (int j = 0; j < GRID; ++j)
                for (int i = 0; i < GRID; ++i)
                    hits += inside({x + (i + 0.5) / GRID, y + (j + 0.5) / GRID}) ? 1 : 0;
            EXPECT_NEAR(exact, static_cast<double>(hits) / (GRID * GRID), 2.0 / GRID) << x << "," << y;
        }
    EXPECT_GT(edgePixels, 20);
}

TEST(PolygonCoverageTest, ClipSpaceCornersMapToImageCorners) {
    EXPECT_EQ(clipToImage({-1, 1, 0, 1}, 640, 480), glm::dvec2(0, 0));      // top left
    EXPECT_EQ(clipToImage({2, -2, 0, 2}, 640, 480), glm::dvec2(640, 480));  // bottom right, w = 2
    EXPECT_EQ(clipToImage({0, 0, 0.5, 1}, 640, 480), glm::dvec2(320, 240)); // the center
}

} // namespace
} // namespace nacre::math
