// KHR_materials_anisotropy on the GPU held to its CPU twin (shading/Anisotropy.h): a shiny metal
// sphere with tangents around its axis, its lobe stretched along them, under a point light; every
// covered pixel's radiance against anisotropicBrdfTimesCosineAt fed with the G-buffer's own position,
// normal, material and anisotropy (AOVs), on the deferred path (the anisotropy target), the light
// volumes and the forward path; the same sphere without anisotropy must be told apart. With a sheen
// over it, the base's stretched lobe under the sheen. Deferred and forward also agree with an
// environment (the reflection about the bent normal).
#include "MaterialTwinFrame.h"
#include "shading/Anisotropy.h"
#include "shading/Sheen.h"
#include "shading/SheenAlbedo.h"
#include "support/GlContext.h"

#include <algorithm>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

const glm::vec3 EMISSION(0.05f, 0.02f, 0.01f);
constexpr float STRENGTH = 0.8f, ROTATION = 0.5f, ROUGHNESS = 0.35f;
const glm::vec3 SHEEN_COLOR(0.6f, 0.6f, 0.6f);
constexpr float SHEEN_ROUGHNESS = 0.5f;
// GPU against CPU on the G-buffer's inputs, relative to the pixel's value (floor 1e-3): measured at
// most 2.4e-4 deferred (tiled and volumes), 4.6e-3 forward and 8.4e-3 forward under a sheen (the
// forward path shades the unquantized material and direction the AOVs round).
constexpr double MAX_RELATIVE_TO_TWIN = 1e-2;

scene::Material brushed(bool anisotropy, bool sheen) {
    scene::Material m;
    m.baseColorFactor = glm::vec4(0.9f, 0.6f, 0.3f, 1.0f);
    m.metallicFactor = 1.0f;
    m.roughnessFactor = ROUGHNESS;
    m.emissiveFactor = EMISSION;
    if (anisotropy) {
        m.anisotropyStrength = STRENGTH;
        m.anisotropyRotation = ROTATION;
    }
    if (sheen) {
        m.sheenColorFactor = SHEEN_COLOR;
        m.sheenRoughnessFactor = SHEEN_ROUGHNESS;
    }
    return m;
}

twin::Frame render(bool anisotropy, render::RenderPath path,
                   const render::GpuEnvironment* environment = nullptr,
                   render::LightCulling culling = render::LightCulling::Auto, bool sheen = false) {
    std::vector<render::Aov> extra = {render::Aov::Anisotropy, render::Aov::AnisotropyDirection};
    if (sheen) extra.insert(extra.end(), {render::Aov::Sheen, render::Aov::SheenRoughness});
    return twin::renderFrame(twin::tangentSphere(), brushed(anisotropy, sheen), path, environment, culling,
                             extra);
}

// The CPU twin of the lighting pass for the scene's one light, with or without the anisotropy (and the
// sheen over it where the frame has one).
glm::vec3 shade(const twin::Frame& f, std::size_t pixel, bool anisotropy, bool sheen) {
    const twin::PixelInputs in = twin::pixelInputs(f, pixel);
    const shading::BrdfPoint p = shading::prepareBrdfPoint(in.material, in.n, in.v);
    const shading::AnisotropyPoint a = shading::prepareAnisotropyPoint(
        f.at(render::Aov::AnisotropyDirection, pixel),
        anisotropy ? f.at(render::Aov::Anisotropy, pixel).x : 0.0f, in.material.perceptualRoughness, p);
    glm::vec3 response = shading::anisotropicBrdfTimesCosineAt(p, a, in.l);
    float underLayers = 1.0f;
    if (sheen) { // the sheen over the stretched base (light_loop.glsl's order)
        const float stored = f.at(render::Aov::SheenRoughness, pixel).x;
        const float roughness = std::clamp(stored, shading::MIN_SHEEN_ROUGHNESS, 1.0f);
        const shading::SheenPoint s = shading::prepareSheenPoint(f.at(render::Aov::Sheen, pixel), stored, p,
                                                                 shading::sheenAlbedo(p.NdotV, roughness));
        const float albedoL = shading::sheenAlbedo(std::clamp(glm::dot(in.n, in.l), 0.0f, 1.0f), roughness);
        response =
            response * shading::sheenBaseWeightAt(s, albedoL) + shading::sheenTimesCosineAt(s, p, in.l);
        underLayers = s.baseWeight;
    }
    return EMISSION * underLayers + response * in.irradiance;
}

struct PathCase {
    const char* name;
    render::RenderPath path;
    render::LightCulling culling;
    bool sheen;
};

class AnisotropyGLTest : public GlTest, public ::testing::WithParamInterface<PathCase> {};

TEST_P(AnisotropyGLTest, GpuMatchesTheCpuTwin) {
    const PathCase& row = GetParam();
    const twin::Frame frame = render(true, row.path, nullptr, row.culling, row.sheen);
    const twin::Comparison c =
        twin::compareToTwin(frame, [&](std::size_t p) { return shade(frame, p, true, row.sheen); });
    EXPECT_GT(c.covered, 8000); // the disc: pi (SIZE / 2.5)^2 = 8235
    EXPECT_LT(c.maxRelative, MAX_RELATIVE_TO_TWIN) << row.name;
    std::printf("[ anisotropy %s ] %d pixels, GPU vs CPU twin: max %.3g relative\n", row.name, c.covered,
                c.maxRelative);
    // The twin without anisotropy is far from the stretched image: the comparison can fail.
    EXPECT_GT(twin::compareToTwin(frame, [&](std::size_t p) { return shade(frame, p, false, row.sheen); })
                  .maxRelative,
              10 * MAX_RELATIVE_TO_TWIN);
}

INSTANTIATE_TEST_SUITE_P(
    Paths, AnisotropyGLTest,
    ::testing::Values(
        PathCase{"Deferred", render::RenderPath::Deferred, render::LightCulling::Auto, false},
        PathCase{"Volumes", render::RenderPath::Deferred, render::LightCulling::Volumes, false},
        PathCase{"Forward", render::RenderPath::Forward, render::LightCulling::Auto, false},
        PathCase{"DeferredSheened", render::RenderPath::Deferred, render::LightCulling::Auto, true},
        PathCase{"ForwardSheened", render::RenderPath::Forward, render::LightCulling::Auto, true}),
    [](const testing::TestParamInfo<PathCase>& row) { return std::string(row.param.name); });

class AnisotropyEnvironmentGLTest : public GlTest {};

// With an environment the reflection about the bent normal is taken on both paths alike.
TEST_F(AnisotropyEnvironmentGLTest, DeferredMatchesForward) {
    const auto environment = twin::skyBandEnvironment();
    const twin::EnvironmentAgreement r =
        twin::compareUnderEnvironment(render(true, render::RenderPath::Deferred, environment.get()),
                                      render(true, render::RenderPath::Forward, environment.get()),
                                      render(false, render::RenderPath::Deferred, environment.get()));
    std::printf(
        "[ anisotropy environment ] deferred vs forward: max %.3g of the peak; the anisotropy changes %.3g\n",
        r.deferredVsForward, r.layerEffect);
    EXPECT_LT(r.deferredVsForward, 1e-2);
    EXPECT_GT(r.layerEffect, 0.05);
}

} // namespace
} // namespace nacre::test
