// KHR_materials_iridescence on the GPU held to its CPU twin (shading/Iridescence.h): a sphere under a
// thin film (factor 0.9, index 1.3, 420 nm) under a point light; every covered pixel's radiance against
// brdfTimesCosineAt of iridescentBrdfPoint fed with the G-buffer's own position, normal, material and
// film (AOVs), on the deferred path (the iridescence target), the light volumes and the forward path;
// the same sphere without its film must be told apart. With anisotropy as well, the film's Fresnel
// ends under the stretched lobe. Deferred and forward also agree with an environment (the film's split
// sum).
#include "environment/EnvironmentMap.h"
#include "render/Renderer.h"
#include "shading/Anisotropy.h"
#include "shading/Iridescence.h"
#include "shading/Lights.h"
#include "support/GlContext.h"
#include "support/Shapes.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

constexpr int SIZE = 128;
constexpr float FILM = 0.9f, FILM_IOR = 1.3f, FILM_NM = 420.0f, ROUGHNESS = 0.3f;
constexpr float STRENGTH = 0.6f;
const glm::vec3 EMISSION(0.05f, 0.02f, 0.01f);
// GPU against CPU on the G-buffer's inputs, relative to the pixel's value (floor 1e-3); the forward
// path shades the unquantized material and direction the AOVs round.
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
    std::vector<float> radiance, position, normal, albedo, roughness, metallic, film, anisotropy, direction;
    bool anisotropic = false;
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

Frame render(bool film, render::RenderPath path, const render::GpuEnvironment* environment = nullptr,
             render::LightCulling culling = render::LightCulling::Auto, bool anisotropy = false) {
    scene::Scene scene = singleObjectScene(tangentSphere(), filmed(film, anisotropy), 1.25f);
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
    frame.anisotropic = anisotropy;
    renderer.render(gpu, view, lights, settings, environment);
    frame.radiance = renderer.readLinear();
    settings.path = render::RenderPath::Deferred;
    settings.output = render::Output::AovImage;
    const std::pair<render::Aov, std::vector<float>*> aovs[] = {
        {render::Aov::Position, &frame.position}, {render::Aov::Normal, &frame.normal},
        {render::Aov::Albedo, &frame.albedo},     {render::Aov::Roughness, &frame.roughness},
        {render::Aov::Metallic, &frame.metallic}, {render::Aov::Iridescence, &frame.film}};
    if (anisotropy) {
        settings.aov = render::Aov::Anisotropy;
        renderer.render(gpu, view, lights, settings, environment);
        frame.anisotropy = renderer.readLinear();
        settings.aov = render::Aov::AnisotropyDirection;
        renderer.render(gpu, view, lights, settings, environment);
        frame.direction = renderer.readLinear();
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

// The CPU twin of the lighting pass for the scene's one light, with or without the film.
glm::vec3 twin(const Frame& f, std::size_t pixel, bool film) {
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
    const glm::vec3 stored = at(f.film, pixel); // factor, index, thickness
    const shading::BrdfPoint p = shading::iridescentBrdfPoint(shading::prepareBrdfPoint(m, n, v), m,
                                                              film ? stored.x : 0.0f, stored.y, stored.z);
    glm::vec3 response = shading::brdfTimesCosineAt(p, l);
    if (f.anisotropic) { // the stretched lobe reads the film's Fresnel ends
        const shading::AnisotropyPoint a = shading::prepareAnisotropyPoint(
            at(f.direction, pixel), at(f.anisotropy, pixel).x, m.perceptualRoughness, p);
        response = shading::anisotropicBrdfTimesCosineAt(p, a, l);
    }
    return EMISSION + response * pointLight().intensity * attenuation;
}

struct Comparison {
    int covered = 0;
    double maxRelative = 0.0;
};

Comparison compare(const Frame& f, bool filmInTwin) {
    Comparison r;
    for (std::size_t p = 0; p < std::size_t(SIZE) * SIZE; ++p) {
        if (f.position[p * 4 + 3] == 0.0f) continue;
        ++r.covered;
        const glm::vec3 gpu = at(f.radiance, p), cpu = twin(f, p, filmInTwin);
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
    bool anisotropy;
};

class IridescenceGLTest : public GlTest, public ::testing::WithParamInterface<PathCase> {};

TEST_P(IridescenceGLTest, GpuMatchesTheCpuTwin) {
    const Frame frame = render(true, GetParam().path, nullptr, GetParam().culling, GetParam().anisotropy);
    const Comparison c = compare(frame, true);
    EXPECT_GT(c.covered, 8000); // the disc: pi (SIZE / 2.5)^2 = 8235
    EXPECT_LT(c.maxRelative, MAX_RELATIVE_TO_TWIN) << GetParam().name;
    std::printf("[ iridescence %s ] %d pixels, GPU vs CPU twin: max %.3g relative\n", GetParam().name,
                c.covered, c.maxRelative);
    // The twin without the film is far from the iridescent image: the comparison can fail.
    EXPECT_GT(compare(frame, false).maxRelative, 10 * MAX_RELATIVE_TO_TWIN);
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
        "[ iridescence environment ] deferred vs forward: max %.3g of the peak; the film changes %.3g\n",
        largest, effect);
    EXPECT_LT(largest, 1e-2);
    EXPECT_GT(effect, 0.05);
}

} // namespace
} // namespace nacre::test
