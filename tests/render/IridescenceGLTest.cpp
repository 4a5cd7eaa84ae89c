// KHR_materials_iridescence on the GPU held to its CPU twin (shading/Iridescence.h): a sphere under a
// thin film (factor 0.9, index 1.3, 420 nm) under a point light; every covered pixel's radiance against
// brdfTimesCosineAt of iridescentBrdfPoint fed with the G-buffer's own position, normal, material and
// film (AOVs), on the deferred path (the iridescence target), the light volumes and the forward path;
// the same sphere without its film must be told apart. With anisotropy as well, the film's Fresnel
// ends under the stretched lobe. Deferred and forward also agree with an environment (the film's split
// sum).
#include "MaterialTwinFrame.h"
#include "shading/Anisotropy.h"
#include "shading/Iridescence.h"
#include "support/GlContext.h"

#include <gtest/gtest.h>

namespace nacre::test {
namespace {

const glm::vec3 EMISSION(0.05f, 0.02f, 0.01f);
constexpr float FILM = 0.9f, FILM_IOR = 1.3f, FILM_NM = 420.0f, ROUGHNESS = 0.3f;
constexpr float STRENGTH = 0.6f;
// GPU against CPU on the G-buffer's inputs, relative to the pixel's value (floor 1e-3): measured at
// most 2.4e-4 deferred (tiled and volumes), 5.1e-3 forward and 5.8e-3 forward with anisotropy (the
// forward path shades the unquantized material and film the AOVs round).
constexpr double MAX_RELATIVE_TO_TWIN = 1e-2;

scene::Material filmed(bool film, bool anisotropy) {
    scene::Material m;
    m.baseColorFactor = glm::vec4(0.2f, 0.25f, 0.3f, 1.0f);
    m.metallicFactor = 0.5f; // both bases' films
    m.roughnessFactor = ROUGHNESS;
    m.emissiveFactor = EMISSION;
    if (film) {
        m.iridescenceFactor = FILM;
        m.iridescenceIor = FILM_IOR;
        m.iridescenceThicknessMaximum = FILM_NM;
    }
    if (anisotropy) m.anisotropyStrength = STRENGTH;
    return m;
}

twin::Frame render(bool film, render::RenderPath path, const render::GpuEnvironment* environment = nullptr,
                   render::LightCulling culling = render::LightCulling::Auto, bool anisotropy = false) {
    std::vector<render::Aov> extra = {render::Aov::Iridescence};
    if (anisotropy) extra.insert(extra.end(), {render::Aov::Anisotropy, render::Aov::AnisotropyDirection});
    return twin::renderFrame(twin::tangentSphere(), filmed(film, anisotropy), path, environment, culling,
                             extra);
}

// The CPU twin of the lighting pass for the scene's one light, with or without the film (and the
// stretched lobe where the frame has anisotropy).
glm::vec3 shade(const twin::Frame& f, std::size_t pixel, bool film, bool anisotropy) {
    const twin::PixelInputs in = twin::pixelInputs(f, pixel);
    const glm::vec3 stored = f.at(render::Aov::Iridescence, pixel); // factor, index, thickness
    const shading::BrdfPoint p =
        shading::iridescentBrdfPoint(shading::prepareBrdfPoint(in.material, in.n, in.v), in.material,
                                     film ? stored.x : 0.0f, stored.y, stored.z);
    glm::vec3 response = shading::brdfTimesCosineAt(p, in.l);
    if (anisotropy) { // the stretched lobe reads the film's Fresnel ends
        const shading::AnisotropyPoint a = shading::prepareAnisotropyPoint(
            f.at(render::Aov::AnisotropyDirection, pixel), f.at(render::Aov::Anisotropy, pixel).x,
            in.material.perceptualRoughness, p);
        response = shading::anisotropicBrdfTimesCosineAt(p, a, in.l);
    }
    return EMISSION + response * in.irradiance;
}

struct PathCase {
    const char* name;
    render::RenderPath path;
    render::LightCulling culling;
    bool anisotropy;
};

class IridescenceGLTest : public GlTest, public ::testing::WithParamInterface<PathCase> {};

TEST_P(IridescenceGLTest, GpuMatchesTheCpuTwin) {
    const PathCase& row = GetParam();
    const twin::Frame frame = render(true, row.path, nullptr, row.culling, row.anisotropy);
    const twin::Comparison c =
        twin::compareToTwin(frame, [&](std::size_t p) { return shade(frame, p, true, row.anisotropy); });
    EXPECT_GT(c.covered, 8000); // the disc: pi (SIZE / 2.5)^2 = 8235
    EXPECT_LT(c.maxRelative, MAX_RELATIVE_TO_TWIN) << row.name;
    std::printf("[ iridescence %s ] %d pixels, GPU vs CPU twin: max %.3g relative\n", row.name, c.covered,
                c.maxRelative);
    // The twin without the film is far from the iridescent image: the comparison can fail.
    EXPECT_GT(
        twin::compareToTwin(frame, [&](std::size_t p) { return shade(frame, p, false, row.anisotropy); })
            .maxRelative,
        10 * MAX_RELATIVE_TO_TWIN);
}

INSTANTIATE_TEST_SUITE_P(
    Paths, IridescenceGLTest,
    ::testing::Values(
        PathCase{"Deferred", render::RenderPath::Deferred, render::LightCulling::Auto, false},
        PathCase{"Volumes", render::RenderPath::Deferred, render::LightCulling::Volumes, false},
        PathCase{"Forward", render::RenderPath::Forward, render::LightCulling::Auto, false},
        PathCase{"DeferredAnisotropic", render::RenderPath::Deferred, render::LightCulling::Auto, true},
        PathCase{"ForwardAnisotropic", render::RenderPath::Forward, render::LightCulling::Auto, true}),
    [](const testing::TestParamInfo<PathCase>& row) { return std::string(row.param.name); });

class IridescenceEnvironmentGLTest : public GlTest {};

// With an environment the film's split sum is taken on both paths alike.
TEST_F(IridescenceEnvironmentGLTest, DeferredMatchesForward) {
    const auto environment = twin::skyBandEnvironment();
    const twin::EnvironmentAgreement r =
        twin::compareUnderEnvironment(render(true, render::RenderPath::Deferred, environment.get()),
                                      render(true, render::RenderPath::Forward, environment.get()),
                                      render(false, render::RenderPath::Deferred, environment.get()));
    std::printf(
        "[ iridescence environment ] deferred vs forward: max %.3g of the peak; the film changes %.3g\n",
        r.deferredVsForward, r.layerEffect);
    EXPECT_LT(r.deferredVsForward, 1e-2);
    EXPECT_GT(r.layerEffect, 0.05);
}

} // namespace
} // namespace nacre::test
