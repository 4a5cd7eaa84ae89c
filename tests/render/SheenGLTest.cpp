// KHR_materials_sheen on the GPU held to its CPU twin (shading/Sheen.h, SheenAlbedo.h): a sheened,
// emissive sphere under a point light, every covered pixel's radiance against sheenedBrdfTimesCosineAt
// fed with the G-buffer's own position, normal, material and sheen (AOVs) plus the emission under the
// sheen, on the deferred path (the sheen target), the light volumes and the forward path; the same
// sphere without its sheen must be told apart. Deferred and forward also agree with an environment
// (the sheen's share of it included). The sphere seen head on shows every N.V, the rim's grazing views
// where the sheen is strongest included. With a clearcoat as well, the layering's order is held: the
// coat (clearcoat.glsl) over the sheen over the base.
#include "environment/EnvironmentMap.h"
#include "render/Renderer.h"
#include "shading/Clearcoat.h"
#include "shading/Lights.h"
#include "shading/Sheen.h"
#include "shading/SheenAlbedo.h"
#include "support/GlContext.h"
#include "support/Shapes.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

constexpr int SIZE = 128;
const glm::vec3 SHEEN_COLOR(0.9f, 0.8f, 0.3f);
constexpr float SHEEN_ROUGHNESS = 0.35f;
constexpr float COAT = 0.8f, COAT_ROUGHNESS = 0.2f;
const glm::vec3 EMISSION(0.05f, 0.02f, 0.01f);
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

struct Frame {
    std::vector<float> radiance, position, normal, albedo, roughness, metallic, sheen, sheenRoughness, coat,
        coatNormal;
    bool coated = false;
};

glm::dmat4 lightAt() {
    glm::dmat4 world(1.0);
    world[3] = glm::dvec4(1.2, 1.4, 2.6, 1.0);
    return world;
}

scene::Light pointLight() {
    scene::Light point;
    point.type = scene::Light::Type::Point;
    point.intensity = 30.0f;
    return point;
}

Frame render(bool sheen, render::RenderPath path, const render::GpuEnvironment* environment = nullptr,
             render::LightCulling culling = render::LightCulling::Auto, bool coat = false) {
    scene::Scene scene = singleObjectScene(uvSphere(1.0f, 192, 96), sheened(sheen, coat), 1.25f);
    addLight(scene, pointLight(), lightAt());
    const scene::FlatScene flat = scene::flatten(scene, 0);
    render::GpuScene gpu(scene, flat);
    const render::CameraView view = render::cameraFromScene(scene, flat, 0, 1.0f);
    const render::LightSet lights = render::lightsFromScene(scene, flat, view);
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = settings.height = SIZE;
    settings.output = render::Output::Radiance;
    settings.path = path;
    settings.lightCulling = culling;
    Frame frame;
    frame.coated = coat;
    renderer.render(gpu, view, lights, settings, environment);
    frame.radiance = renderer.readLinear();
    settings.path = render::RenderPath::Deferred;
    settings.output = render::Output::AovImage;
    const std::pair<render::Aov, std::vector<float>*> aovs[] = {
        {render::Aov::Position, &frame.position},
        {render::Aov::Normal, &frame.normal},
        {render::Aov::Albedo, &frame.albedo},
        {render::Aov::Roughness, &frame.roughness},
        {render::Aov::Metallic, &frame.metallic},
        {render::Aov::Sheen, &frame.sheen},
        {render::Aov::SheenRoughness, &frame.sheenRoughness}};
    if (coat) {
        settings.aov = render::Aov::Clearcoat;
        renderer.render(gpu, view, lights, settings, environment);
        frame.coat = renderer.readLinear();
        settings.aov = render::Aov::ClearcoatNormal;
        renderer.render(gpu, view, lights, settings, environment);
        frame.coatNormal = renderer.readLinear();
    }
    for (const auto& [aov, out] : aovs) {
        settings.aov = aov;
        renderer.render(gpu, view, lights, settings, environment);
        *out = renderer.readLinear();
    }
    return frame;
}

glm::vec3 at(const std::vector<float>& image, std::size_t pixel) {
    return {image[pixel * 4], image[pixel * 4 + 1], image[pixel * 4 + 2]};
}

// The CPU twin of the lighting pass for the scene's one light, with or without the sheen.
glm::vec3 twin(const Frame& f, std::size_t pixel, bool sheen) {
    shading::MaterialInputs m;
    m.baseColor = at(f.albedo, pixel);
    m.perceptualRoughness = at(f.roughness, pixel).x;
    m.metallic = at(f.metallic, pixel).x;
    const glm::vec3 position = at(f.position, pixel), n = at(f.normal, pixel);
    const glm::vec3 v(0.0f, 0.0f, 1.0f); // the test scene's camera is orthographic, looking down -Z
    const glm::vec3 toLight = glm::vec3(lightAt()[3]) - position;
    const float distance = glm::length(toLight);
    const glm::vec3 l = toLight / distance;
    const float attenuation = shading::inverseSquareAttenuation(distance, 0.0f);
    const shading::BrdfPoint p = shading::prepareBrdfPoint(m, n, v);
    const glm::vec3 color = sheen ? at(f.sheen, pixel) : glm::vec3(0.0f);
    const float stored = at(f.sheenRoughness, pixel).x;
    const float roughness = std::clamp(stored, shading::MIN_SHEEN_ROUGHNESS, 1.0f);
    const shading::SheenPoint s =
        shading::prepareSheenPoint(color, stored, p, shading::sheenAlbedo(p.NdotV, roughness));
    const float albedoL = shading::sheenAlbedo(std::clamp(glm::dot(n, l), 0.0f, 1.0f), roughness);
    glm::vec3 response = shading::sheenedBrdfTimesCosineAt(p, s, l, albedoL);
    float underLayers = s.baseWeight;
    if (f.coated) { // the coat over the sheened base (light_loop.glsl's order)
        const glm::vec3 coat = at(f.coat, pixel);
        const shading::CoatPoint c = shading::prepareCoatPoint(coat.x, coat.y, at(f.coatNormal, pixel), v);
        response = response * c.baseWeight + glm::vec3(shading::coatTimesCosineAt(c, l));
        underLayers *= c.baseWeight;
    }
    return EMISSION * underLayers + response * pointLight().intensity * attenuation;
}

struct Comparison {
    int covered = 0;
    double maxRelative = 0.0;
};

Comparison compare(const Frame& f, bool sheenInTwin) {
    Comparison r;
    for (std::size_t p = 0; p < std::size_t(SIZE) * SIZE; ++p) {
        if (f.position[p * 4 + 3] == 0.0f) continue;
        ++r.covered;
        const glm::vec3 gpu = at(f.radiance, p), cpu = twin(f, p, sheenInTwin);
        const float scale = std::max({cpu.x, cpu.y, cpu.z, 1e-3f});
        const glm::vec3 d = glm::abs(gpu - cpu) / scale;
        r.maxRelative = std::max(r.maxRelative, double(std::max({d.x, d.y, d.z})));
    }
    return r;
}

struct PathCase {
    const char* name;
    render::RenderPath path;
    render::LightCulling culling;
    bool coat;
};

class SheenGLTest : public GlTest, public ::testing::WithParamInterface<PathCase> {};

TEST_P(SheenGLTest, GpuMatchesTheCpuTwin) {
    const Frame frame = render(true, GetParam().path, nullptr, GetParam().culling, GetParam().coat);
    const Comparison c = compare(frame, true);
    EXPECT_GT(c.covered, 8000); // the disc: pi (SIZE / 2.5)^2 = 8235
    EXPECT_LT(c.maxRelative, MAX_RELATIVE_TO_TWIN) << GetParam().name;
    std::printf("[ sheen %s ] %d pixels, GPU vs CPU twin: max %.3g relative\n", GetParam().name, c.covered,
                c.maxRelative);
    // The twin without the sheen is far from the sheened image: the comparison can fail.
    EXPECT_GT(compare(frame, false).maxRelative, 10 * MAX_RELATIVE_TO_TWIN);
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
    std::vector<glm::vec3> texels;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) texels.push_back(glm::vec3(0.2f) + glm::vec3(y < 8 ? 4.0f : 0.0f));
    const auto map = environment::environmentFromTexels(64, 32, std::move(texels), "sky band");
    render::EnvironmentSettings settings;
    settings.useCache = false;
    settings.background = render::EnvironmentBackground::None;
    const render::GpuEnvironment environment(map, settings, gl::defaultShaderRoot());
    const Frame deferred = render(true, render::RenderPath::Deferred, &environment);
    const Frame forward = render(true, render::RenderPath::Forward, &environment);
    const Frame bare = render(false, render::RenderPath::Deferred, &environment);
    double peak = 0.0, largest = 0.0, sheenEffect = 0.0;
    for (std::size_t i = 0; i < deferred.radiance.size(); ++i)
        if (i % 4 != 3) peak = std::max(peak, double(deferred.radiance[i]));
    for (std::size_t i = 0; i < deferred.radiance.size(); ++i) {
        if (i % 4 == 3) continue;
        largest = std::max(largest, std::abs(double(deferred.radiance[i]) - forward.radiance[i]) / peak);
        sheenEffect = std::max(sheenEffect, std::abs(double(deferred.radiance[i]) - bare.radiance[i]) / peak);
    }
    std::printf("[ sheen environment ] deferred vs forward: max %.3g of the peak; the sheen changes %.3g\n",
                largest, sheenEffect);
    EXPECT_LT(largest, 1e-2);
    EXPECT_GT(sheenEffect, 0.05);
}

} // namespace
} // namespace nacre::test
