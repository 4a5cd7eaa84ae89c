// KHR_materials_sheen on the GPU held to its CPU twin (shading/Sheen.h, SheenAlbedo.h): a sheened,
// emissive sphere under a point light, every covered pixel's radiance against sheenedBrdfTimesCosineAt
// fed with the G-buffer's own position, normal, material and sheen (AOVs) plus the emission under the
// sheen, on the deferred path (the sheen target), the light volumes and the forward path; the same
// sphere without its sheen must be told apart. Deferred and forward also agree with an environment
// (the sheen's share of it included). The sphere seen head on shows every N.V, the rim's grazing views
// where the sheen is strongest included. With a clearcoat as well, the layering's order is held: the
// coat (clearcoat.glsl) over the sheen over the base.
#include "MaterialTwinFrame.h"
#include "shading/Clearcoat.h"
#include "shading/Sheen.h"
#include "shading/SheenAlbedo.h"
#include "support/GlContext.h"
#include "support/Shapes.h"

#include <algorithm>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

const glm::vec3 EMISSION(0.05f, 0.02f, 0.01f);
const glm::vec3 SHEEN_COLOR(0.9f, 0.8f, 0.3f);
constexpr float SHEEN_ROUGHNESS = 0.35f;
constexpr float COAT = 0.8f, COAT_ROUGHNESS = 0.2f;
// GPU against CPU on the G-buffer's inputs, relative to the pixel's value (floor 1e-3): measured at
// most 2.4e-4 deferred (tiled and volumes) and 5.6e-3 forward, which shades the unquantized material
// and sheen the AOVs round (8-bit sheen color and roughness).
constexpr double MAX_RELATIVE_TO_TWIN = 1e-2;

scene::Material sheened(bool sheen, bool coat) {
    scene::Material m;
    m.baseColorFactor = glm::vec4(0.1f, 0.2f, 0.7f, 1.0f);
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 0.6f;
    m.emissiveFactor = EMISSION;
    if (sheen) {
        m.sheenColorFactor = SHEEN_COLOR;
        m.sheenRoughnessFactor = SHEEN_ROUGHNESS;
    }
    if (coat) {
        m.clearcoatFactor = COAT;
        m.clearcoatRoughnessFactor = COAT_ROUGHNESS;
    }
    return m;
}

twin::Frame render(bool sheen, render::RenderPath path, const render::GpuEnvironment* environment = nullptr,
                   render::LightCulling culling = render::LightCulling::Auto, bool coat = false) {
    std::vector<render::Aov> extra = {render::Aov::Sheen, render::Aov::SheenRoughness};
    if (coat) extra.insert(extra.end(), {render::Aov::Clearcoat, render::Aov::ClearcoatNormal});
    return twin::renderFrame(uvSphere(1.0f, 192, 96), sheened(sheen, coat), path, environment, culling,
                             extra);
}

// The CPU twin of the lighting pass for the scene's one light, with or without the sheen (and the coat
// over it where the frame has one).
glm::vec3 shade(const twin::Frame& f, std::size_t pixel, bool sheen, bool coat) {
    const twin::PixelInputs in = twin::pixelInputs(f, pixel);
    const shading::BrdfPoint p = shading::prepareBrdfPoint(in.material, in.n, in.v);
    const glm::vec3 color = sheen ? f.at(render::Aov::Sheen, pixel) : glm::vec3(0.0f);
    const float stored = f.at(render::Aov::SheenRoughness, pixel).x;
    const float roughness = std::clamp(stored, shading::MIN_SHEEN_ROUGHNESS, 1.0f);
    const shading::SheenPoint s =
        shading::prepareSheenPoint(color, stored, p, shading::sheenAlbedo(p.NdotV, roughness));
    const float albedoL = shading::sheenAlbedo(std::clamp(glm::dot(in.n, in.l), 0.0f, 1.0f), roughness);
    glm::vec3 response = shading::sheenedBrdfTimesCosineAt(p, s, in.l, albedoL);
    float underLayers = s.baseWeight;
    if (coat) { // the coat over the sheened base (light_loop.glsl's order)
        const glm::vec3 factorRoughness = f.at(render::Aov::Clearcoat, pixel);
        const shading::CoatPoint c = shading::prepareCoatPoint(
            factorRoughness.x, factorRoughness.y, f.at(render::Aov::ClearcoatNormal, pixel), in.v);
        response = response * c.baseWeight + glm::vec3(shading::coatTimesCosineAt(c, in.l));
        underLayers *= c.baseWeight;
    }
    return EMISSION * underLayers + response * in.irradiance;
}

struct PathCase {
    const char* name;
    render::RenderPath path;
    render::LightCulling culling;
    bool coat;
};

class SheenGLTest : public GlTest, public ::testing::WithParamInterface<PathCase> {};

TEST_P(SheenGLTest, GpuMatchesTheCpuTwin) {
    const PathCase& row = GetParam();
    const twin::Frame frame = render(true, row.path, nullptr, row.culling, row.coat);
    const twin::Comparison c =
        twin::compareToTwin(frame, [&](std::size_t p) { return shade(frame, p, true, row.coat); });
    EXPECT_GT(c.covered, 8000); // the disc: pi (SIZE / 2.5)^2 = 8235
    EXPECT_LT(c.maxRelative, MAX_RELATIVE_TO_TWIN) << row.name;
    std::printf("[ sheen %s ] %d pixels, GPU vs CPU twin: max %.3g relative\n", row.name, c.covered,
                c.maxRelative);
    // The twin without the sheen is far from the sheened image: the comparison can fail.
    EXPECT_GT(twin::compareToTwin(frame, [&](std::size_t p) { return shade(frame, p, false, row.coat); })
                  .maxRelative,
              10 * MAX_RELATIVE_TO_TWIN);
}

INSTANTIATE_TEST_SUITE_P(
    Paths, SheenGLTest,
    ::testing::Values(
        PathCase{"Deferred", render::RenderPath::Deferred, render::LightCulling::Auto, false},
        PathCase{"Volumes", render::RenderPath::Deferred, render::LightCulling::Volumes, false},
        PathCase{"Forward", render::RenderPath::Forward, render::LightCulling::Auto, false},
        PathCase{"DeferredCoated", render::RenderPath::Deferred, render::LightCulling::Auto, true},
        PathCase{"ForwardCoated", render::RenderPath::Forward, render::LightCulling::Auto, true}),
    [](const testing::TestParamInfo<PathCase>& row) { return std::string(row.param.name); });

class SheenEnvironmentGLTest : public GlTest {};

// With an environment the sheen's share (its prefiltered reflection) is added on both paths alike.
TEST_F(SheenEnvironmentGLTest, DeferredMatchesForward) {
    const auto environment = twin::skyBandEnvironment();
    const twin::EnvironmentAgreement r =
        twin::compareUnderEnvironment(render(true, render::RenderPath::Deferred, environment.get()),
                                      render(true, render::RenderPath::Forward, environment.get()),
                                      render(false, render::RenderPath::Deferred, environment.get()));
    std::printf("[ sheen environment ] deferred vs forward: max %.3g of the peak; the sheen changes %.3g\n",
                r.deferredVsForward, r.layerEffect);
    EXPECT_LT(r.deferredVsForward, 1e-2);
    EXPECT_GT(r.layerEffect, 0.05);
}

} // namespace
} // namespace nacre::test
