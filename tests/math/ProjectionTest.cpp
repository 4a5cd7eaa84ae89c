#include "math/Projection.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace nacre::math {
namespace {

constexpr float FOV_Y = 0.9f;
constexpr float ASPECT = 16.0f / 9.0f;
constexpr float NEAR = 0.1f;
constexpr float FAR = 250.0f;

// Depth (z / w) of a point at distance d in front of the camera.
float depthAt(const glm::mat4& projection, float d) {
    const glm::vec4 clip = projection * glm::vec4(0.3f, -0.2f, -d, 1.0f);
    return clip.z / clip.w;
}

TEST(ProjectionTest, PerspectiveCourseMatchesTheSlideEntryByEntry) {
    const glm::mat4 m = perspectiveCourse(FOV_Y, ASPECT, NEAR, FAR);
    const float t = std::tan(FOV_Y / 2.0f);
    // Expected, written row by row as on the slide (with the -1 / -2fn/(f-n) typo corrected).
    const float expected[4][4] = {
        {1.0f / (ASPECT * t), 0.0f, 0.0f, 0.0f},
        {0.0f, 1.0f / t, 0.0f, 0.0f},
        {0.0f, 0.0f, -(FAR + NEAR) / (FAR - NEAR), -2.0f * FAR * NEAR / (FAR - NEAR)},
        {0.0f, 0.0f, -1.0f, 0.0f},
    };
    for (int row = 0; row < 4; ++row) {
        for (int column = 0; column < 4; ++column) {
            EXPECT_FLOAT_EQ(m[column][row], expected[row][column]) << "row " << row << " column " << column;
        }
    }
}

TEST(ProjectionTest, PerspectiveCourseMapsNearAndFarToMinusOneAndOne) {
    const glm::mat4 m = perspectiveCourse(FOV_Y, ASPECT, NEAR, FAR);
    EXPECT_NEAR(depthAt(m, NEAR), -1.0f, 1e-5f);
    EXPECT_NEAR(depthAt(m, FAR), 1.0f, 1e-5f);
    // The top edge of the view volume at distance d is at y = d tan(fov/2): it maps to y_ndc = 1.
    const float d = 3.0f;
    const glm::vec4 clip = m * glm::vec4(0.0f, d * std::tan(FOV_Y / 2.0f), -d, 1.0f);
    EXPECT_NEAR(clip.y / clip.w, 1.0f, 1e-6f);
    EXPECT_FLOAT_EQ(clip.w, d);
}

TEST(ProjectionTest, OrthographicCourseMatchesGlOrtho) {
    const float l = -2.0f, r = 3.0f, b = -1.0f, t = 4.0f;
    const glm::mat4 m = orthographicCourse(l, r, b, t, NEAR, FAR);
    const float expected[4][4] = {
        {2.0f / (r - l), 0.0f, 0.0f, -(r + l) / (r - l)},
        {0.0f, 2.0f / (t - b), 0.0f, -(t + b) / (t - b)},
        {0.0f, 0.0f, -2.0f / (FAR - NEAR), -(FAR + NEAR) / (FAR - NEAR)},
        {0.0f, 0.0f, 0.0f, 1.0f},
    };
    for (int row = 0; row < 4; ++row) {
        for (int column = 0; column < 4; ++column) {
            EXPECT_FLOAT_EQ(m[column][row], expected[row][column]) << "row " << row << " column " << column;
        }
    }
    const glm::vec4 corner = m * glm::vec4(r, b, -NEAR, 1.0f);
    EXPECT_NEAR(corner.x, 1.0f, 1e-6f);
    EXPECT_NEAR(corner.y, -1.0f, 1e-6f);
    EXPECT_NEAR(corner.z, -1.0f, 1e-6f);
}

TEST(ProjectionTest, ReversedZPerspectiveMapsNearToOneAndFarToZero) {
    const glm::mat4 m = perspectiveReversedZ(FOV_Y, ASPECT, NEAR, FAR);
    EXPECT_NEAR(depthAt(m, NEAR), 1.0f, 1e-6f);
    EXPECT_NEAR(depthAt(m, FAR), 0.0f, 1e-6f);
    // Depth decreases strictly with distance.
    float previous = 2.0f;
    for (float d = NEAR; d <= FAR; d *= 1.5f) {
        const float depth = depthAt(m, d);
        EXPECT_LT(depth, previous) << "d = " << d;
        previous = depth;
    }
    // x and y are the same as the course's matrix (only depth differs).
    const glm::mat4 course = perspectiveCourse(FOV_Y, ASPECT, NEAR, FAR);
    EXPECT_FLOAT_EQ(m[0][0], course[0][0]);
    EXPECT_FLOAT_EQ(m[1][1], course[1][1]);
    EXPECT_FLOAT_EQ(m[2][3], -1.0f);
}

TEST(ProjectionTest, InfiniteReversedZPerspectiveReachesZeroOnlyAtInfinity) {
    const glm::mat4 m = perspectiveReversedZ(FOV_Y, ASPECT, NEAR, std::nullopt);
    EXPECT_NEAR(depthAt(m, NEAR), 1.0f, 1e-6f);
    for (float d : {1.0f, 1e3f, 1e6f, 1e9f}) {
        const float depth = depthAt(m, d);
        EXPECT_GT(depth, 0.0f) << "d = " << d; // never clipped by a far plane
        EXPECT_NEAR(depth, NEAR / d, 1e-6f * NEAR / d + 1e-12f) << "d = " << d;
    }
    // A direction (w = 0 point at infinity) lands exactly on depth 0.
    const glm::vec4 atInfinity = m * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f);
    EXPECT_EQ(atInfinity.z, 0.0f);
    EXPECT_GT(atInfinity.w, 0.0f);
}

TEST(ProjectionTest, ReversedZOrthographicMapsNearToOneAndFarToZero) {
    const float xmag = 4.0f, ymag = 2.5f;
    const glm::mat4 m = orthographicReversedZ(xmag, ymag, NEAR, FAR);
    EXPECT_NEAR(depthAt(m, NEAR), 1.0f, 1e-6f);
    EXPECT_NEAR(depthAt(m, FAR), 0.0f, 1e-6f);
    EXPECT_NEAR(depthAt(m, 0.5f * (NEAR + FAR)), 0.5f, 1e-6f);        // linear depth
    const glm::vec4 corner = m * glm::vec4(xmag, -ymag, -1.0f, 1.0f); // half extents map to +-1
    EXPECT_FLOAT_EQ(corner.x, 1.0f);
    EXPECT_FLOAT_EQ(corner.y, -1.0f);
    EXPECT_FLOAT_EQ(corner.w, 1.0f);
}

// OpenCV's pinhole model, point by point: u = fx x / z + cx, v = fy y / z + cy with pixel (0, 0) the
// center of the top-left pixel, against the matrix's window coordinates (origin bottom-left, centers at
// +0.5) after the y flip; and the centered case equals the symmetric perspective of its yfov.
TEST(ProjectionTest, IntrinsicsProjectAsOpenCvPinhole) {
    constexpr int W = 640, H = 480;
    constexpr double FX = 525.0, FY = 530.0, CX = 319.5 + 17.25, CY = 239.5 - 9.5;
    const glm::dmat4 m = glm::dmat4(perspectiveFromIntrinsics(FX, FY, CX, CY, W, H, NEAR, FAR));
    for (const glm::dvec3 cv :
         {glm::dvec3(0.0, 0.0, 2.0), glm::dvec3(0.3, -0.2, 1.5), glm::dvec3(-1.0, 0.7, 4.0)}) {
        const double u = FX * cv.x / cv.z + CX, v = FY * cv.y / cv.z + CY;
        const glm::dvec4 clip = m * glm::dvec4(cv.x, -cv.y, -cv.z, 1.0); // OpenCV -> GL camera axes
        const double windowX = (clip.x / clip.w + 1.0) * 0.5 * W;
        const double windowYFromBottom = (clip.y / clip.w + 1.0) * 0.5 * H;
        EXPECT_NEAR(windowX, u + 0.5, 1e-4) << cv.x << "," << cv.y << "," << cv.z;
        EXPECT_NEAR(H - windowYFromBottom, v + 0.5, 1e-4) << cv.x << "," << cv.y << "," << cv.z;
        EXPECT_NEAR(clip.z / clip.w,
                    depthAt(perspectiveReversedZ(FOV_Y, ASPECT, NEAR, FAR), static_cast<float>(cv.z)), 1e-6);
    }
    const double f = 0.5 * H / std::tan(FOV_Y / 2.0);
    const glm::mat4 centered =
        perspectiveFromIntrinsics(f, f, (W - 1) / 2.0, (H - 1) / 2.0, W, H, NEAR, std::nullopt);
    const glm::mat4 symmetric = perspectiveReversedZ(FOV_Y, static_cast<float>(W) / H, NEAR, std::nullopt);
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row)
            EXPECT_NEAR(centered[column][row], symmetric[column][row], 1e-6f) << column << "," << row;
}

} // namespace
} // namespace nacre::math
