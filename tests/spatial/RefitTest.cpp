// Moving objects: a refit keeps culling exact; a refit that made the tree much worse (SAH cost over
// REBUILD_COST_RATIO times the built tree's) triggers a rebuild.

#include "SpatialTestSupport.h"

#include <gtest/gtest.h>

namespace nacre::spatial {
namespace {

using namespace testing;

void expectSameAsBruteForce(const ObjectBvh& bvh, const std::vector<BoxD>& boxes, Rng& rng) {
    for (int c = 0; c < 100; ++c) {
        const TestCamera camera =
            randomCamera(rng, uniformPoint(rng, glm::dvec3(-20.0), glm::dvec3(20.0)), 20.0);
        std::vector<std::uint32_t> expected, actual;
        cullBruteForce(boxes, camera.frustum(), camera.eye, expected);
        bvh.cull(camera.frustum(), camera.eye, actual);
        ASSERT_EQ(sorted(actual), expected) << "camera " << c;
    }
}

TEST(RefitTest, SmallMotionsRefitAndStayExact) {
    Rng rng(11);
    std::vector<BoxD> boxes = uniformBoxes(rng, 5000, 10.0, 0.5);
    ObjectBvh bvh(boxes);
    for (int step = 0; step < 5; ++step) {
        for (std::uint32_t i = 0; i < boxes.size(); i += 3) {
            const glm::dvec3 move = uniformPoint(rng, glm::dvec3(-0.2), glm::dvec3(0.2));
            boxes[i] = {boxes[i].min + move, boxes[i].max + move};
            bvh.setBox(i, boxes[i]);
        }
        EXPECT_FALSE(bvh.refitOrRebuild()) << "step " << step;
        EXPECT_LT(bvh.costRatio(), 1.2);
        expectSameAsBruteForce(bvh, boxes, rng);
    }
}

TEST(RefitTest, ScatteredObjectsTriggerARebuild) {
    Rng rng(12);
    std::vector<BoxD> boxes = uniformBoxes(rng, 5000, 10.0, 0.3);
    ObjectBvh bvh(boxes);
    // Every object jumps to a random place: the tree's shape no longer fits, its boxes all overlap.
    for (std::uint32_t i = 0; i < boxes.size(); ++i) {
        const glm::dvec3 c = uniformPoint(rng, glm::dvec3(-10.0), glm::dvec3(10.0));
        boxes[i] = boxAround(c, 0.5 * (boxes[i].max - boxes[i].min));
        bvh.setBox(i, boxes[i]);
    }
    const double refitted = bvh.refit();
    EXPECT_GT(refitted, ObjectBvh::REBUILD_COST_RATIO);
    expectSameAsBruteForce(bvh, boxes, rng); // worse, but still exact
    EXPECT_TRUE(bvh.refitOrRebuild());
    EXPECT_NEAR(bvh.costRatio(), 1.0, 1e-9);
    expectSameAsBruteForce(bvh, boxes, rng);
}

TEST(RefitTest, ObjectLeavingTheTreeForcesARebuild) {
    Rng rng(13);
    std::vector<BoxD> boxes = uniformBoxes(rng, 100, 10.0, 0.5);
    ObjectBvh bvh(boxes);
    boxes[5] = BoxD{}; // now empty: never visible
    bvh.setBox(5, boxes[5]);
    EXPECT_TRUE(bvh.box(5).isEmpty());
    EXPECT_EQ(bvh.box(6).min, boxes[6].min);
    EXPECT_TRUE(bvh.refitOrRebuild());
    EXPECT_TRUE(bvh.box(5).isEmpty());
    EXPECT_EQ(bvh.box(7).max, boxes[7].max);
    expectSameAsBruteForce(bvh, boxes, rng);
}

} // namespace
} // namespace nacre::spatial
