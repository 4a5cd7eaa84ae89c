// KHR_materials_anisotropy on the GPU held to its CPU twin (shading/Anisotropy.h): a shiny metal
// sphere with tangents around its axis, its lobe stretched along them, under a point light; every
// covered pixel's radiance against anisotropicBrdfTimesCosineAt fed with the G-buffer's own position,
// normal, material and anisotropy (AOVs), on the deferred path (the anisotropy target), the light
// volumes and the forward path; the same sphere without anisotropy must be told apart. With a sheen
// over it, the base's stretched lobe under the sheen. Deferred and forward also agree with an
// environment (the reflection about the bent normal).
#include "environment/EnvironmentMap.h"
#include "render/Renderer.h"
#include "shading/Anisotropy.h"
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
constexpr float STRENGTH = 0.8f, ROTATION = 0.5f, ROUGHNESS = 0.35f;
const glm::vec3 SHEEN_COLOR(0.6f, 0.6f, 0.6f);
constexpr float SHEEN_ROUGHNESS = 0.5f;
const glm::vec3 EMISSION(0.05f, 0.02f, 0.01f);
// GPU against CPU on the G-buffer's inputs, relative to the pixel's value (floor 1e-3); the forward
// path shades the unquantized material and direction the AOVs round.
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

// The UV sphere with tangents around its axis (+Y), w = 1.
scene::Primitive tangentSphere() {
    scene::Primitive sphere = uvSphere(1.0f, 192, 96);
    for (const glm::vec3& n : sphere.normals) {
        const glm::vec3 around(-n.z, 0.0f, n.x);
        const float length = glm::length(around);
        sphere.tangents.push_back(length > 1e-6f ? glm::vec4(around / length, 1.0f) : glm::vec4(1, 0, 0, 1));
    }
    return sphere;
}

struct Frame {
    std::vector<float> radiance, position, normal, albedo, roughness, metallic, sheen, sheenRoughness,
        anisotropy, direction;
    bool sheened = false;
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

Frame render(bool anisotropy, render::RenderPath path, const render::GpuEnvironment* environment = nullptr,
             render::LightCulling culling = render::LightCulling::Auto, bool sheen = false) {
    scene::Scene scene = singleObjectScene(tangentSphere(), brushed(anisotropy, sheen), 1.25f);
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
    frame.sheened = sheen;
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
        {render::Aov::Anisotropy, &frame.anisotropy},
        {render::Aov::AnisotropyDirection, &frame.direction}};
    if (sheen) {
        settings.aov = render::Aov::Sheen;
        renderer.render(gpu, view, lights, settings, environment);
        frame.sheen = renderer.readLinear();
        settings.aov = render::Aov::SheenRoughness;
        renderer.render(gpu, view, lights, settings, environment);
        frame.sheenRoughness = renderer.readLinear();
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

// The CPU twin of the lighting pass for the scene's one light, with or without the anisotropy.
glm::vec3 twin(const Frame& f, std::size_t pixel, bool anisotropy) {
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
    const shading::AnisotropyPoint a = shading::prepareAnisotropyPoint(
        at(f.direction, pixel), anisotropy ? at(f.anisotropy, pixel).x : 0.0f, m.perceptualRoughness, p);
    glm::vec3 response = shading::anisotropicBrdfTimesCosineAt(p, a, l);
    float underLayers = 1.0f;
    if (f.sheened) { // the sheen over the stretched base (light_loop.glsl's order)
        const float stored = at(f.sheenRoughness, pixel).x;
        const float roughness = std::clamp(stored, shading::MIN_SHEEN_ROUGHNESS, 1.0f);
        const shading::SheenPoint s = shading::prepareSheenPoint(at(f.sheen, pixel), stored, p,
                                                                 shading::sheenAlbedo(p.NdotV, roughness));
        const float albedoL = shading::sheenAlbedo(std::clamp(glm::dot(n, l), 0.0f, 1.0f), roughness);
        response = response * shading::sheenBaseWeightAt(s, albedoL) + shading::sheenTimesCosineAt(s, p, l);
        underLayers = s.baseWeight;
    }
    return EMISSION * underLayers + response * pointLight().intensity * attenuation;
}

struct Comparison {
    int covered = 0;
    double maxRelative = 0.0;
};

Comparison compare(const Frame& f, bool anisotropyInTwin) {
    Comparison r;
    for (std::size_t p = 0; p < std::size_t(SIZE) * SIZE; ++p) {
        if (f.position[p * 4 + 3] == 0.0f) continue;
        ++r.covered;
        const glm::vec3 gpu = at(f.radiance, p), cpu = twin(f, p, anisotropyInTwin);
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
    bool sheen;
};

class AnisotropyGLTest : public GlTest, public ::testing::WithParamInterface<PathCase> {};

TEST_P(AnisotropyGLTest, GpuMatchesTheCpuTwin) {
    const Frame frame = render(true, GetParam().path, nullptr, GetParam().culling, GetParam().sheen);
    const Comparison c = compare(frame, true);
    EXPECT_GT(c.covered, 8000); // the disc: pi (SIZE / 2.5)^2 = 8235
    EXPECT_LT(c.maxRelative, MAX_RELATIVE_TO_TWIN) << GetParam().name;
    std::printf("[ anisotropy %s ] %d pixels, GPU vs CPU twin: max %.3g relative\n", GetParam().name,
                c.covered, c.maxRelative);
    // The twin without anisotropy is far from the stretched image: the comparison can fail.
    EXPECT_GT(compare(frame, false).maxRelative, 10 * MAX_RELATIVE_TO_TWIN);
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
    double peak = 0.0, largest = 0.0, effect = 0.0;
    for (std::size_t i = 0; i < deferred.radiance.size(); ++i)
        if (i % 4 != 3) peak = std::max(peak, double(deferred.radiance[i]));
    for (std::size_t i = 0; i < deferred.radiance.size(); ++i) {
        if (i % 4 == 3) continue;
        largest = std::max(largest, std::abs(double(deferred.radiance[i]) - forward.radiance[i]) / peak);
        effect = std::max(effect, std::abs(double(deferred.radiance[i]) - bare.radiance[i]) / peak);
    }
    std::printf(
        "[ anisotropy environment ] deferred vs forward: max %.3g of the peak; the anisotropy changes %.3g\n",
        largest, effect);
    EXPECT_LT(largest, 1e-2);
    EXPECT_GT(effect, 0.05);
}

} // namespace
} // namespace nacre::test
