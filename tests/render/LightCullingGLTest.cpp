// Tiled light culling (light_cull.comp, docs/lights.md) held to the unculled loop: a sphere under 64
// point, spot and classic lights scattered around it. With ranges, or with no cut-off, the culled image
// is the unculled one exactly (same lights in the same order wherever a light reaches); with the
// default cut-off, each pixel differs by at most (lights dropped) x cut-off x the BRDF's peak.
// Stenciled light volumes (LightCulling::Volumes) are held to the same loop: they add the lights in
// another order (global lights first, then one blended draw per light), so to float rounding.
#include "math/Projection.h"
#include "render/Renderer.h"
#include "shading/Constants.h"
#include "support/GlContext.h"
#include "support/Shapes.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

constexpr int SIZE = 160;
constexpr int LIGHTS = 64;

class LightCullingGLTest : public GlTest {};

struct Culled {
    std::vector<float> unculled, tiled, volumes, tiledAfterVolumes;
    render::FrameStats tiledStats, volumeStats;
};

// perspective: a perspective camera close to the sphere instead of the scene's orthographic one, so
// that lights straddle the screen's edges, plus lights the CPU binning must treat specially: one
// wholly behind the camera, one containing the eye (it reaches the sphere), one crossing the eye plane.
Culled renderBoth(bool withRange, float cutoff, bool perspective = false) {
    scene::Material material;
    material.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
    material.roughnessFactor = 0.5f;
    material.metallicFactor = 0.0f;
    scene::Scene scene = singleObjectScene(uvSphere(1.0f, 96, 48), material, 1.25f);
    std::uint32_t state = 7;
    const auto next = [&state] {
        state = state * 1664525u + 1013904223u;
        return static_cast<float>(state >> 8) / 16777216.0f;
    };
    for (int i = 0; i < LIGHTS; ++i) {
        scene::Light light;
        light.type = i % 5 == 4 ? scene::Light::Type::Spot : scene::Light::Type::Point;
        light.color = glm::vec3(0.5f + 0.5f * next(), 0.5f + 0.5f * next(), 0.5f + 0.5f * next());
        light.intensity = 0.002f + 0.02f * next();
        if (withRange) light.range = 0.3f + 0.5f * next();
        if (i % 7 == 3) light.classicAttenuation = glm::vec3(0.2f, 0.5f, 1.0f);
        const glm::vec3 direction = glm::normalize(glm::vec3(next() - 0.5f, next() - 0.5f, next()));
        const float distance = 1.05f + 0.4f * next();
        glm::dmat4 world(1.0);
        world[3] = glm::dvec4(glm::dvec3(direction * distance), 1.0);
        addLight(scene, light, world); // spots point down -Z of their node: toward the camera's far side
    }
    if (perspective) {
        const glm::dvec3 positions[] = {{0.0, 0.0, 3.6}, {0.0, 0.2, 2.8}, {1.2, 0.0, 3.05}};
        const float ranges[] = {0.5f, 4.5f, 1.5f};
        for (int i = 0; i < 3; ++i) {
            scene::Light light;
            light.type = scene::Light::Type::Point;
            light.intensity = 0.01f;
            if (withRange || i == 0) light.range = ranges[i];
            glm::dmat4 world(1.0);
            world[3] = glm::dvec4(positions[i], 1.0);
            addLight(scene, light, world);
        }
    }
    const scene::FlatScene flat = scene::flatten(scene, 0);
    render::GpuScene gpu(scene, flat);
    render::CameraView view = render::cameraFromScene(scene, flat, 0, 1.0f);
    if (perspective) {
        view.eye = glm::dvec3(0.0, 0.0, 3.0);
        view.orthographic = false;
        view.znear = 0.05f;
        view.zfar.reset();
        view.projection = math::perspectiveReversedZ(0.9f, 1.0f, 0.05f, std::nullopt);
    }
    const render::LightSet lights = render::lightsFromScene(scene, flat, view);
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = settings.height = SIZE;
    settings.output = render::Output::Radiance;
    settings.lightCutoff = cutoff;
    Culled out;
    settings.lightCulling = render::LightCulling::None;
    renderer.render(gpu, view, lights, settings);
    out.unculled = renderer.readLinear();
    settings.lightCulling = render::LightCulling::Tiled;
    out.tiledStats = renderer.render(gpu, view, lights, settings);
    out.tiled = renderer.readLinear();
    settings.lightCulling = render::LightCulling::Volumes;
    out.volumeStats = renderer.render(gpu, view, lights, settings);
    out.volumes = renderer.readLinear();
    settings.lightCulling = render::LightCulling::Tiled; // the volumes leave no GL state behind
    renderer.render(gpu, view, lights, settings);
    out.tiledAfterVolumes = renderer.readLinear();
    return out;
}

double maxDifference(const Culled& c) {
    double worst = 0.0;
    for (std::size_t i = 0; i < c.unculled.size(); ++i)
        worst = std::max(worst, static_cast<double>(std::abs(c.unculled[i] - c.tiled[i])));
    return worst;
}

// The largest difference between the volumes' image and the unculled one, relative to the image's
// largest value (the order of the sums differs: float rounding, about 1e-7 per light added).
double volumeDifference(const Culled& c) {
    double worst = 0.0, peak = 0.0;
    for (std::size_t i = 0; i < c.unculled.size(); ++i) {
        worst = std::max(worst, static_cast<double>(std::abs(c.unculled[i] - c.volumes[i])));
        peak = std::max(peak, static_cast<double>(std::abs(c.unculled[i])));
    }
    return peak > 0.0 ? worst / peak : worst;
}
constexpr double VOLUME_ROUNDING = 1e-5;

TEST_F(LightCullingGLTest, VolumesWithRangesMatchTheUnculledLoop) {
    const Culled c = renderBoth(true, shading::LIGHT_CUTOFF_RADIANCE);
    EXPECT_EQ(c.volumeStats.lightCulling, "volumes");
    EXPECT_EQ(c.volumeStats.lightsShaded, static_cast<std::size_t>(LIGHTS));
    const double relative = volumeDifference(c);
    EXPECT_LE(relative, VOLUME_ROUNDING);
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", relative);
    RecordProperty("volumes_relative_difference", text);
    EXPECT_EQ(c.tiledAfterVolumes, c.tiled);
}

TEST_F(LightCullingGLTest, VolumesWithTheEyeInsideAndBehindMatch) {
    // One light's sphere contains the eye (its front faces are clipped: the back faces still light),
    // one lies wholly behind the camera, others straddle the screen's edges.
    const Culled c = renderBoth(true, shading::LIGHT_CUTOFF_RADIANCE, true);
    EXPECT_LE(volumeDifference(c), VOLUME_ROUNDING);
    EXPECT_EQ(c.tiledAfterVolumes, c.tiled);
}

TEST_F(LightCullingGLTest, VolumesCutoffErrorIsWithinItsBound) {
    const Culled c = renderBoth(false, shading::LIGHT_CUTOFF_RADIANCE, true);
    const double bound = (LIGHTS + 3) * shading::PI * shading::LIGHT_CUTOFF_RADIANCE * 3.0;
    double worst = 0.0;
    for (std::size_t i = 0; i < c.unculled.size(); ++i)
        worst = std::max(worst, static_cast<double>(std::abs(c.unculled[i] - c.volumes[i])));
    EXPECT_LE(worst, bound);
}

TEST_F(LightCullingGLTest, WithRangesTheCulledImageIsTheUnculledOne) {
    const Culled c = renderBoth(true, shading::LIGHT_CUTOFF_RADIANCE);
    EXPECT_EQ(c.tiledStats.lightCulling, "tiled");
    EXPECT_LT(c.tiledStats.lightsPerPixelMean, 0.5 * LIGHTS); // it culls
    EXPECT_GT(c.tiledStats.lightsPerPixelMax, 0u);
    EXPECT_EQ(maxDifference(c), 0.0);
}

TEST_F(LightCullingGLTest, WithoutCutoffNothingIsDropped) {
    const Culled c = renderBoth(false, 0.0f);
    EXPECT_EQ(c.tiledStats.lightsPerPixelMax, static_cast<std::size_t>(LIGHTS));
    EXPECT_EQ(maxDifference(c), 0.0);
}

TEST_F(LightCullingGLTest, CutoffErrorIsWithinItsBound) {
    const Culled c = renderBoth(false, shading::LIGHT_CUTOFF_RADIANCE);
    EXPECT_LT(c.tiledStats.lightsPerPixelMean, static_cast<double>(LIGHTS)); // the cut-off drops lights
    // Each dropped light's illuminance is below pi * cutoff; the BRDF times cosine of this material
    // (white, roughness 0.5, F0 0.04) is below 1 / pi + D_max V F90 ~ 0.32 + 5.1 x 0.5 x 1 < 3.
    const double bound = LIGHTS * shading::PI * shading::LIGHT_CUTOFF_RADIANCE * 3.0;
    const double worst = maxDifference(c);
    EXPECT_LE(worst, bound);
    RecordProperty("max_difference", std::to_string(worst));
}

TEST_F(LightCullingGLTest, PerspectiveEdgesEyeAndBehindStayExact) {
    const Culled c = renderBoth(true, shading::LIGHT_CUTOFF_RADIANCE, true);
    EXPECT_EQ(c.tiledStats.lightCulling, "tiled");
    EXPECT_LT(c.tiledStats.lightsPerPixelMean, 0.5 * (LIGHTS + 3));
    EXPECT_EQ(maxDifference(c), 0.0);
}

TEST_F(LightCullingGLTest, PerspectiveWithoutCutoffNothingIsDropped) {
    const Culled c = renderBoth(false, 0.0f, true);
    EXPECT_EQ(maxDifference(c), 0.0);
}

TEST_F(LightCullingGLTest, PerspectiveCutoffErrorIsWithinItsBound) {
    const Culled c = renderBoth(false, shading::LIGHT_CUTOFF_RADIANCE, true);
    const double bound = (LIGHTS + 3) * shading::PI * shading::LIGHT_CUTOFF_RADIANCE * 3.0;
    EXPECT_LE(maxDifference(c), bound);
}

} // namespace
} // namespace nacre::test
