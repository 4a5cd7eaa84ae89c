// An image's statistics from its frames' (render::addStats, the supersampled image's): times summed,
// passes summed by name in the order they first ran, counts one frame's.
#include "render/FrameStats.h"

#include <gtest/gtest.h>

namespace nacre::render {
namespace {

FrameStats frame(double gbufferMs, double lightingMs, std::size_t triangles) {
    FrameStats f;
    f.frameMs = gbufferMs + lightingMs + 1.0;
    f.cullMs = 0.5;
    f.passes = {{"gbuffer", gbufferMs, 0.1}, {"lighting", lightingMs, 0.2}};
    f.drawCalls = 7;
    f.triangles = triangles;
    f.lightsTotal = 3;
    f.variants = {"gbuffer", "lighting"};
    return f;
}

TEST(FrameStatsTest, TimesSumAndCountsAreOneFrames) {
    FrameStats image;
    addStats(image, frame(10.0, 4.0, 100));
    addStats(image, frame(12.0, 5.0, 100));
    FrameStats accumulate;
    accumulate.passes = {{"sample_accumulate", 0.25, 0.05}};
    accumulate.variants = {"sample_accumulate"};
    addPasses(image, accumulate);
    addPasses(image, accumulate);

    EXPECT_DOUBLE_EQ(image.frameMs, 15.0 + 18.0);
    EXPECT_DOUBLE_EQ(image.cullMs, 1.0);
    ASSERT_EQ(image.passes.size(), 3u);
    EXPECT_EQ(image.passes[0].name, "gbuffer");
    EXPECT_DOUBLE_EQ(image.passes[0].gpuMs, 22.0);
    EXPECT_DOUBLE_EQ(image.passes[1].gpuMs, 9.0);
    EXPECT_DOUBLE_EQ(image.passes[1].cpuMs, 0.4);
    EXPECT_EQ(image.passes[2].name, "sample_accumulate");
    EXPECT_DOUBLE_EQ(image.passes[2].gpuMs, 0.5);
    EXPECT_EQ(image.drawCalls, 7u);
    EXPECT_EQ(image.triangles, 100u);
    EXPECT_EQ(image.lightsTotal, 3u);
    EXPECT_EQ(image.variants, (std::vector<std::string>{"gbuffer", "lighting", "sample_accumulate"}));
}

} // namespace
} // namespace nacre::render
