// The object BVH's culling against brute force over the same box-plane test: the accepted sets must
// be equal, for random frusta (perspective with finite and infinite far planes, orthographic) over
// random and degenerate scenes.

#include "SpatialTestSupport.h"

#include <gtest/gtest.h>

namespace nacre::spatial {
namespace {

using namespace testing;

struct Scenario {
    const char* name;
    std::vector<BoxD> boxes;
    glm::dvec3 center{0.0};
    double scale = 1.0;
};

// Random cameras around the scene (inside it and outside it); returns how many frusta accepted
// something, so that a test can check it did not only compare empty sets.
int compareWithBruteForce(const Scenario& scenario, const BvhBuildSettings& settings, int cameras,
                          std::uint64_t seed) {
    Rng rng(seed);
    const ObjectBvh bvh(scenario.boxes, settings);
    int nonEmpty = 0;
    for (int c = 0; c < cameras; ++c) {
        const glm::dvec3 eye = scenario.center + uniformPoint(rng, glm::dvec3(-2.0 * scenario.scale),
                                                              glm::dvec3(2.0 * scenario.scale));
        const TestCamera camera = randomCamera(rng, eye, 2.0 * scenario.scale);
        const math::Frustum frustum = camera.frustum();
        std::vector<std::uint32_t> expected, actual;
        cullBruteForce(scenario.boxes, frustum, camera.eye, expected);
        CullStats stats;
        bvh.cull(frustum, camera.eye, actual, &stats);
        EXPECT_EQ(actual.size(), expected.size()) << scenario.name << ": camera " << c;
        EXPECT_EQ(sorted(actual), expected) << scenario.name << ": camera " << c;
        if (!expected.empty()) ++nonEmpty;
        if (::testing::Test::HasFailure()) return nonEmpty;
    }
    return nonEmpty;
}

std::vector<Scenario> scenarios(Rng& rng) {
    std::vector<Scenario> list;
    list.push_back({"uniform", uniformBoxes(rng, 3000, 10.0, 0.5), {}, 10.0});
    list.push_back({"clustered", clusteredBoxes(rng, 3000, 12, 10.0, 0.3), {}, 10.0});
    list.push_back({"mixed sizes", uniformBoxes(rng, 500, 10.0, 8.0), {}, 10.0});
    list.push_back({"zero-size boxes", uniformBoxes(rng, 2000, 10.0, 0.0), {}, 10.0});
    {
        Scenario one_point{"all at one point", {}, glm::dvec3(1.5, -2.0, 3.0), 1.0};
        for (int i = 0; i < 500; ++i) one_point.boxes.push_back(boxAround(one_point.center, glm::dvec3(0.0)));
        list.push_back(one_point);
    }
    {
        Scenario same_box{"one box repeated", {}, glm::dvec3(0.0), 1.0};
        for (int i = 0; i < 300; ++i) same_box.boxes.push_back(boxAround(glm::dvec3(0.25), glm::dvec3(0.5)));
        list.push_back(same_box);
    }
    const glm::dvec3 far(1e7, -1e7, 1e7);
    list.push_back({"at 1e7", uniformBoxes(rng, 2000, 10.0, 0.5, far), far, 10.0});
    list.push_back({"at 1e7, zero-size", uniformBoxes(rng, 1000, 10.0, 0.0, far), far, 10.0});
    list.push_back({"spread to 1e7", uniformBoxes(rng, 1000, 1e7, 1e5), {}, 1e7});
    list.push_back({"one object", {boxAround(glm::dvec3(0.1, 0.2, -0.3), glm::dvec3(0.5))}, {}, 1.0});
    list.push_back({"no object", {}, {}, 1.0});
    return list;
}

TEST(CullTest, BvhAcceptsWhatBruteForceAccepts) {
    Rng rng(20240611);
    for (const Scenario& scenario : scenarios(rng)) {
        const int nonEmpty = compareWithBruteForce(scenario, {}, 300, rng());
        if (HasFailure()) return;
        if (!scenario.boxes.empty()) {
            EXPECT_GT(nonEmpty, 10) << scenario.name << ": too few frusta saw anything";
        }
    }
}

TEST(CullTest, MedianTreeAndLargeLeavesAgreeToo) {
    Rng rng(7);
    for (const Scenario& scenario : scenarios(rng)) {
        compareWithBruteForce(scenario, {SplitMethod::Median, 4, 1.0f, 1.0f}, 60, rng());
        compareWithBruteForce(scenario, {SplitMethod::BinnedSah, 16, 1.0f, 1.0f}, 60, rng());
        if (HasFailure()) return;
    }
}

// Frusta whose planes pass through box faces, corners and zero-size boxes exactly: a grid of boxes
// with integer coordinates and an orthographic camera whose side planes fall on the grid lines.
TEST(CullTest, PlanesThroughBoxFacesAgree) {
    std::vector<BoxD> boxes;
    for (int x = -10; x <= 10; ++x)
        for (int y = -10; y <= 10; ++y)
            for (int z = -3; z <= 3; ++z) {
                const double half = (x + y + z) % 3 == 0 ? 0.0 : 0.5;
                boxes.push_back(boxAround(glm::dvec3(x, y, z), glm::dvec3(half)));
            }
    const ObjectBvh bvh(boxes);
    for (float ymag : {1.0f, 2.5f, 3.0f, 4.5f}) {
        for (double eyeX : {0.0, 0.5, 1.0, -3.5}) {
            TestCamera camera;
            camera.eye = glm::dvec3(eyeX, 0.0, 20.0);
            camera.orthographic = true;
            camera.projection = math::orthographicReversedZ(ymag * 1.5f, ymag, 16.5f, 23.0f);
            std::vector<std::uint32_t> expected, actual;
            cullBruteForce(boxes, camera.frustum(), camera.eye, expected);
            bvh.cull(camera.frustum(), camera.eye, actual);
            EXPECT_EQ(sorted(actual), expected) << "ymag " << ymag << ", eye x " << eyeX;
            EXPECT_FALSE(expected.empty());
        }
    }
}

// The traversal drops and accepts whole subtrees: a frustum that sees a few objects of many visits
// few nodes, and one that sees everything accepts the root without testing any object.
TEST(CullTest, WholeSubtreesAreDroppedAndAccepted) {
    Rng rng(3);
    const std::vector<BoxD> boxes = uniformBoxes(rng, 100000, 100.0, 0.5);
    const ObjectBvh bvh(boxes);

    TestCamera narrow;
    narrow.eye = glm::dvec3(0.0, 0.0, 150.0);
    narrow.projection = math::perspectiveReversedZ(0.05f, 1.0f, 0.1f, std::nullopt);
    std::vector<std::uint32_t> visible;
    CullStats stats;
    bvh.cull(narrow.frustum(), narrow.eye, visible, &stats);
    EXPECT_GT(visible.size(), 0u);
    EXPECT_LT(visible.size(), boxes.size() / 100);
    EXPECT_LT(stats.nodesVisited, boxes.size() / 20) << "the traversal should skip most of the tree";

    TestCamera wide;
    wide.eye = glm::dvec3(0.0, 0.0, 1000.0);
    wide.projection = math::perspectiveReversedZ(1.0f, 1.0f, 0.1f, std::nullopt);
    visible.clear();
    bvh.cull(wide.frustum(), wide.eye, visible, &stats);
    EXPECT_EQ(visible.size(), boxes.size());
    EXPECT_EQ(stats.nodesVisited, 1u);
    EXPECT_EQ(stats.acceptedWhole, 1u);
    EXPECT_EQ(stats.objectsTested, 0u);
}

// Empty boxes are never visible; non-finite ones always are (as the brute-force test reads them).
TEST(CullTest, EmptyAndNonFiniteBoxes) {
    std::vector<BoxD> boxes = {boxAround(glm::dvec3(0.0, 0.0, -5.0), glm::dvec3(1.0)), BoxD{},
                               BoxD{glm::dvec3(std::nan("")), glm::dvec3(1.0)},
                               boxAround(glm::dvec3(0.0, 0.0, 50.0), glm::dvec3(1.0))};
    TestCamera camera;
    camera.projection = math::perspectiveReversedZ(1.0f, 1.0f, 0.1f, 100.0f);
    const ObjectBvh bvh(boxes);
    std::vector<std::uint32_t> expected, actual;
    cullBruteForce(boxes, camera.frustum(), camera.eye, expected);
    bvh.cull(camera.frustum(), camera.eye, actual);
    EXPECT_EQ(expected, (std::vector<std::uint32_t>{0, 2}));
    EXPECT_EQ(sorted(actual), expected);
}

// The reversed-Z infinite far plane (normal 0, d = 1) never drops anything, however far.
TEST(CullTest, InfiniteFarPlaneKeepsDistantObjects) {
    const std::vector<BoxD> boxes = {boxAround(glm::dvec3(0.0, 0.0, -1e12), glm::dvec3(1.0))};
    TestCamera camera;
    camera.projection = math::perspectiveReversedZ(1.0f, 1.0f, 0.1f, std::nullopt);
    std::vector<std::uint32_t> visible;
    ObjectBvh(boxes).cull(camera.frustum(), camera.eye, visible);
    EXPECT_EQ(visible.size(), 1u);
}

} // namespace
} // namespace nacre::spatial
