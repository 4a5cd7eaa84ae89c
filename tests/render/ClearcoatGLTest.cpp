// KHR_materials_clearcoat on the GPU held to its CPU twin (shading/Clearcoat.h): a coated, emissive
// sphere under a point light, every covered pixel's radiance against coatedBrdfTimesCosineAt fed with
// the G-buffer's own position, normal and material (AOVs) plus the emission under the coat, on the
// deferred path (the coat target) and the forward path; the same sphere without its coat must be told
// apart. Deferred and forward also agree with an environment (the coat's share of it included).
#include "MaterialTwinFrame.h"
#include "shading/Clearcoat.h"
#include "support/GlContext.h"
#include "support/Shapes.h"

#include <gtest/gtest.h>

namespace nacre::test {
namespace {

constexpr float COAT = 0.9f, COAT_ROUGHNESS = 0.15f;
const glm::vec3 EMISSION(0.05f, 0.02f, 0.01f);
// GPU against CPU on the G-buffer's inputs, relative to the pixel's value (floor 1e-3): measured at
// most 2.7e-4 deferred and 2.2e-3 forward (which shades the unquantized material the AOVs round).
constexpr double MAX_RELATIVE_TO_TWIN = 1e-2;

scene::Material coated(bool coat) {
    scene::Material m;
    m.baseColorFactor = glm::vec4(0.1f, 0.2f, 0.7f, 1.0f);
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 0.6f;
    m.emissiveFactor = EMISSION;
    if (coat) {
        m.clearcoatFactor = COAT;
        m.clearcoatRoughnessFactor = COAT_ROUGHNESS;
    }
    return m;
}

twin::Frame render(bool coat, render::RenderPath path, const render::GpuEnvironment* environment = nullptr) {
    return twin::renderFrame(uvSphere(1.0f, 192, 96), coated(coat), path, environment);
}

// The CPU twin of the lighting pass for the scene's one light, with or without the coat.
glm::vec3 shade(const twin::Frame& f, std::size_t pixel, bool coat) {
    const twin::PixelInputs in = twin::pixelInputs(f, pixel);
    const shading::CoatPoint c = shading::prepareCoatPoint(coat ? COAT : 0.0f, COAT_ROUGHNESS, in.n, in.v);
    const glm::vec3 light =
        shading::coatedBrdfTimesCosineAt(shading::prepareBrdfPoint(in.material, in.n, in.v), c, in.l) *
        in.irradiance;
    return EMISSION * c.baseWeight + light;
}

struct PathCase {
    const char* name;
    render::RenderPath path;
};

class ClearcoatGLTest : public GlTest, public ::testing::WithParamInterface<PathCase> {};

TEST_P(ClearcoatGLTest, GpuMatchesTheCpuTwin) {
    const twin::Frame frame = render(true, GetParam().path);
    const twin::Comparison c =
        twin::compareToTwin(frame, [&](std::size_t p) { return shade(frame, p, true); });
    EXPECT_GT(c.covered, 8000); // the disc: pi (SIZE / 2.5)^2 = 8235
    EXPECT_LT(c.maxRelative, MAX_RELATIVE_TO_TWIN) << GetParam().name;
    std::printf("[ clearcoat %s ] %d pixels, GPU vs CPU twin: max %.3g relative\n", GetParam().name,
                c.covered, c.maxRelative);
    // The twin without the coat is far from the coated image: the comparison can fail.
    EXPECT_GT(twin::compareToTwin(frame, [&](std::size_t p) { return shade(frame, p, false); }).maxRelative,
              10 * MAX_RELATIVE_TO_TWIN);
}

INSTANTIATE_TEST_SUITE_P(Paths, ClearcoatGLTest,
                         ::testing::Values(PathCase{"Deferred", render::RenderPath::Deferred},
                                           PathCase{"Forward", render::RenderPath::Forward}),
                         [](const testing::TestParamInfo<PathCase>& row) {
                             return std::string(row.param.name);
                         });

class ClearcoatEnvironmentGLTest : public GlTest {};

// With an environment the coat's share (its prefiltered reflection) is added on both paths alike.
TEST_F(ClearcoatEnvironmentGLTest, DeferredMatchesForward) {
    const auto environment = twin::skyBandEnvironment();
    const twin::EnvironmentAgreement r =
        twin::compareUnderEnvironment(render(true, render::RenderPath::Deferred, environment.get()),
                                      render(true, render::RenderPath::Forward, environment.get()),
                                      render(false, render::RenderPath::Deferred, environment.get()));
    std::printf(
        "[ clearcoat environment ] deferred vs forward: max %.3g of the peak; the coat changes %.3g\n",
        r.deferredVsForward, r.layerEffect);
    EXPECT_LT(r.deferredVsForward, 1e-2);
    EXPECT_GT(r.layerEffect, 0.05);
}

} // namespace
} // namespace nacre::test
