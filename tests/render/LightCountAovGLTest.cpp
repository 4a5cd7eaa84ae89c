// --aov light-count: the lights the lighting pass evaluates per pixel, as a float. Without tiled
// culling every covered pixel evaluates every light; with it (assets/bench/lights-64.gltf), no pixel
// evaluates more than its tile's list (FrameStats::lightsPerPixelMax), the mean is at most the tiles'
// mean, and the background is 0.
#include "geometry/PrepareForRendering.h"
#include "render/Renderer.h"
#include "scene/Gltf.h"
#include "support/GlContext.h"

#include <algorithm>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

struct Counted {
    std::vector<float> counts;
    render::FrameStats stats;
};

Counted renderCounts(const char* asset, int width, int height) {
    scene::Scene scene = scene::loadGltf(std::filesystem::path(NACRE_SOURCE_DIR) / asset);
    geometry::prepareForRendering(scene, {});
    const scene::FlatScene flat = scene::flatten(scene, scene.defaultScene);
    render::GpuScene gpu(scene, flat);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const render::CameraView view = flat.cameras.empty() ? render::defaultCamera(scene, flat, aspect)
                                                         : render::cameraFromScene(scene, flat, 0, aspect);
    render::LightSet lights = render::lightsFromScene(scene, flat, view);
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = width;
    settings.height = height;
    settings.output = render::Output::AovImage;
    settings.aov = render::Aov::LightCount;
    Counted c;
    c.stats = renderer.render(gpu, view, lights, settings);
    c.counts = renderer.readLinear();
    return c;
}

class LightCountAovGLTest : public GlTest {};

TEST_F(LightCountAovGLTest, NamesParse) {
    EXPECT_EQ(render::parseAov("light-count"), render::Aov::LightCount);
}

TEST_F(LightCountAovGLTest, EveryLightWithoutCulling) {
    const Counted c = renderCounts("assets/default/default.gltf", 160, 90);
    ASSERT_EQ(c.stats.lightCulling, "none");
    int covered = 0;
    for (std::size_t i = 0; i < c.counts.size(); i += 4) {
        if (c.counts[i + 3] == 0.0f) {
            EXPECT_EQ(c.counts[i], 0.0f);
            continue;
        }
        ++covered;
        ASSERT_EQ(c.counts[i], static_cast<float>(c.stats.lightsTotal)) << "pixel " << i / 4;
    }
    EXPECT_GT(covered, 160 * 90 / 10);
}

TEST_F(LightCountAovGLTest, TiledCountsStayWithinTheTileLists) {
    const Counted c = renderCounts("assets/bench/lights-64.gltf", 320, 180);
    ASSERT_EQ(c.stats.lightCulling, "tiled");
    double sum = 0.0;
    float most = 0.0f;
    int covered = 0;
    for (std::size_t i = 0; i < c.counts.size(); i += 4) {
        if (c.counts[i + 3] == 0.0f) continue;
        ++covered;
        sum += c.counts[i];
        most = std::max(most, c.counts[i]);
        ASSERT_EQ(c.counts[i], std::floor(c.counts[i]));
        ASSERT_LE(c.counts[i], static_cast<float>(c.stats.lightsPerPixelMax));
    }
    ASSERT_GT(covered, 0);
    const double mean = sum / covered;
    EXPECT_GT(most, 0.0f);
    EXPECT_LE(mean, c.stats.lightsPerPixelMean + 1e-9);
    EXPECT_LT(mean, static_cast<double>(c.stats.lightsTotal)) << "culling should leave lights out";
    std::printf("[ lights-64 ] light-count AOV: mean %.2f, max %.0f per pixel; tiles: mean %.2f, max %zu\n",
                mean, most, c.stats.lightsPerPixelMean, c.stats.lightsPerPixelMax);
}

} // namespace
} // namespace nacre::test
