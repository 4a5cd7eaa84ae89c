// The binned-SAH tree costs less (SAH cost, same constants) than a median-split tree over the same
// items, on the scenes the other tests use.

#include "SpatialTestSupport.h"
#include "spatial/TriangleBvh.h"

#include <gtest/gtest.h>

namespace nacre::spatial {
namespace {

using namespace testing;

double objectCost(const std::vector<BoxD>& boxes, SplitMethod method) {
    const BvhBuildSettings settings{method, 4, 1.0f, 1.0f};
    return sahCost(ObjectBvh(boxes, settings).nodes(), settings);
}

TEST(SahTest, SahTreeCostsLessThanMedianTreeOnObjectScenes) {
    Rng rng(99);
    const std::pair<const char*, std::vector<BoxD>> scenes[] = {
        {"uniform", uniformBoxes(rng, 20000, 10.0, 0.5)},
        {"clustered", clusteredBoxes(rng, 20000, 30, 10.0, 0.2)},
        {"mixed sizes", uniformBoxes(rng, 5000, 10.0, 4.0)},
        {"zero-size", uniformBoxes(rng, 5000, 10.0, 0.0)},
        {"at 1e7", uniformBoxes(rng, 5000, 10.0, 0.5, glm::dvec3(1e7))},
    };
    for (const auto& [name, boxes] : scenes) {
        const double sah = objectCost(boxes, SplitMethod::BinnedSah);
        const double median = objectCost(boxes, SplitMethod::Median);
        EXPECT_LT(sah, median) << name;
        std::cout << "[          ] " << name << ": SAH cost " << sah << ", median split " << median << "\n";
    }
}

TEST(SahTest, SahTreeCostsLessThanMedianTreeOnMeshes) {
    // A sphere (uniform triangles) and a mesh with a dense patch: a few large triangles and many small.
    std::vector<glm::vec3> positions;
    for (int r = 0; r < 48; ++r)
        for (int s = 0; s < 96; ++s) {
            const auto p = [](int rr, int ss) {
                const double theta = M_PI * rr / 48, phi = 2.0 * M_PI * ss / 96;
                return glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                 std::sin(theta) * std::sin(phi));
            };
            positions.insert(positions.end(),
                             {p(r, s), p(r + 1, s), p(r, s + 1), p(r, s + 1), p(r + 1, s), p(r + 1, s + 1)});
        }
    Rng rng(5);
    std::vector<glm::vec3> patchy = {{-50, 0, -50}, {50, 0, -50}, {0, 0, 50},
                                     {-50, 1, -50}, {50, 1, -50}, {0, 1, 50}};
    for (int i = 0; i < 5000; ++i) {
        const glm::vec3 c(uniformPoint(rng, glm::dvec3(0.0), glm::dvec3(2.0)));
        for (int k = 0; k < 3; ++k)
            patchy.push_back(c + glm::vec3(uniformPoint(rng, glm::dvec3(-0.05), glm::dvec3(0.05))));
    }
    for (const auto& [name, mesh] :
         {std::pair<const char*, std::vector<glm::vec3>&>{"sphere", positions}, {"patchy", patchy}}) {
        BvhBuildSettings sah = TriangleBvh::defaultSettings();
        BvhBuildSettings median = sah;
        median.method = SplitMethod::Median;
        const double sahCostValue = sahCost(TriangleBvh(mesh, {}, sah).nodes(), sah);
        const double medianCost = sahCost(TriangleBvh(mesh, {}, median).nodes(), sah);
        EXPECT_LT(sahCostValue, medianCost) << name;
        std::cout << "[          ] " << name << ": SAH cost " << sahCostValue << ", median split "
                  << medianCost << "\n";
    }
}

TEST(SahTest, DegenerateInputsBuildValidTrees) {
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{1000}}) {
        std::vector<BoxD> samePoint(n, testing::boxAround(glm::dvec3(3.0), glm::dvec3(0.0)));
        const ObjectBvh bvh(samePoint);
        EXPECT_EQ(bvh.nodes().empty(), n == 0);
        if (n > 0) {
            EXPECT_EQ(bvh.nodes()[0].count, n);
            for (const BvhNode& node : bvh.nodes())
                if (node.isLeaf()) {
                    EXPECT_LE(node.count,
                              static_cast<std::uint32_t>(ObjectBvh::defaultSettings().maxLeafSize));
                }
        }
    }
}

} // namespace
} // namespace nacre::spatial
