// KHR_materials_unlit (gbuffer.frag, UNLIT_MATERIAL): the surface's radiance is its color, whatever the
// lights and the environment. The CPU twin is the extension's own definition (color = base color
// factor x vertex color x texture), here the factor: every covered pixel of an unlit sphere under a
// strong point light, a directional light and a bright environment holds it, on the deferred path
// (through the emission target's half floats: within 2^-11 relative) and on the forward path, and the
// same sphere lit (the extension off) is told apart.
#include "environment/EnvironmentMap.h"
#include "render/Renderer.h"
#include "support/GlContext.h"
#include "support/Shapes.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

constexpr int SIZE = 96;
// The emission target's half float keeps 11 significant bits: 2^-11 of the value, and a little over.
constexpr double HALF_FLOAT_RELATIVE = 1.0 / 2048.0;

struct Coverage {
    int covered = 0;
    double maxError = 0.0; // the largest |radiance - expected| / expected over covered pixels and channels
};

Coverage against(const std::vector<float>& radiance, glm::vec3 expected) {
    Coverage c;
    for (std::size_t i = 0; i < radiance.size(); i += 4) {
        if (radiance[i + 3] == 0.0f) continue;
        ++c.covered;
        for (int k = 0; k < 3; ++k)
            c.maxError = std::max(c.maxError, std::abs(double(radiance[i + k]) - expected[k]) / expected[k]);
    }
    return c;
}

std::vector<float> render(bool unlit, render::RenderPath path, const render::GpuEnvironment* environment) {
    scene::Material material;
    material.baseColorFactor = glm::vec4(0.8f, 0.3f, 0.15f, 1.0f);
    material.metallicFactor = 0.2f;
    material.roughnessFactor = 0.3f;
    material.unlit = unlit;
    scene::Scene scene = singleObjectScene(uvSphere(1.0f, 96, 48), material, 1.25f);
    scene::Light point;
    point.type = scene::Light::Type::Point;
    point.intensity = 40.0f;
    glm::dmat4 at(1.0);
    at[3] = glm::dvec4(1.0, 1.5, 2.5, 1.0);
    addLight(scene, point, at);
    scene::Light sun;
    sun.type = scene::Light::Type::Directional;
    sun.intensity = 5.0f;
    addLight(scene, sun, glm::dmat4(1.0));
    const scene::FlatScene flat = scene::flatten(scene, 0);
    render::GpuScene gpu(scene, flat);
    const render::CameraView view = render::cameraFromScene(scene, flat, 0, 1.0f);
    const render::LightSet lights = render::lightsFromScene(scene, flat, view);
    EXPECT_EQ(lights.lights.size(), 2u);
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = settings.height = SIZE;
    settings.output = render::Output::Radiance;
    settings.path = path;
    renderer.render(gpu, view, lights, settings, environment);
    return renderer.readLinear();
}

struct UnlitCase {
    const char* name;
    render::RenderPath path;
    bool environment;
};

class UnlitGLTest : public GlTest, public ::testing::WithParamInterface<UnlitCase> {};

TEST_P(UnlitGLTest, RadianceIsTheBaseColorWhateverTheLights) {
    const UnlitCase& c = GetParam();
    std::vector<glm::vec3> texels(64 * 32, glm::vec3(3.0f, 2.0f, 1.0f));
    const auto map = environment::environmentFromTexels(64, 32, std::move(texels), "bright");
    render::EnvironmentSettings settings;
    settings.useCache = false;
    settings.background = render::EnvironmentBackground::None;
    std::optional<render::GpuEnvironment> environment;
    if (c.environment) environment.emplace(map, settings, gl::defaultShaderRoot());
    const render::GpuEnvironment* env = environment ? &*environment : nullptr;

    const glm::vec3 color(0.8f, 0.3f, 0.15f);
    const Coverage unlit = against(render(true, c.path, env), color);
    EXPECT_GT(unlit.covered, 4000);
    EXPECT_LE(unlit.maxError, c.path == render::RenderPath::Deferred ? HALF_FLOAT_RELATIVE : 1e-6) << c.name;
    std::printf("[ unlit %s ] %d pixels, largest relative error %.3g\n", c.name, unlit.covered,
                unlit.maxError);

    // Lit, the same sphere is far from its base color: the comparison above can fail.
    EXPECT_GT(against(render(false, c.path, env), color).maxError, 0.1) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Paths, UnlitGLTest,
    ::testing::Values(UnlitCase{"Deferred", render::RenderPath::Deferred, false},
                      UnlitCase{"DeferredEnvironment", render::RenderPath::Deferred, true},
                      UnlitCase{"Forward", render::RenderPath::Forward, false},
                      UnlitCase{"ForwardEnvironment", render::RenderPath::Forward, true}),
    [](const testing::TestParamInfo<UnlitCase>& row) { return std::string(row.param.name); });

} // namespace
} // namespace nacre::test
