// Deferred and forward give the same image: the forward path (gbuffer.frag with FORWARD) evaluates
// the same material code, light loop and display transform in one pass, so the two differ only by
// the G-buffer's quantization (sRGB8 albedo, 16-bit octahedral normal, 16-bit roughness/metallic).
// Checked on the analytic sphere under each light type (radiance, EXR path) and on
// assets/default/default.gltf (radiance and the 8-bit display image). The comparison can fail: forward
// with one light dropped must be told apart from deferred with all of them.
#include "environment/EnvironmentMap.h"
#include "geometry/PrepareForRendering.h"
#include "render/Renderer.h"
#include "scene/Gltf.h"
#include "support/GlContext.h"
#include "support/Shapes.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

constexpr int SIZE = 128;
// Radiance: the largest channel difference over the image's largest radiance, and the mean of the
// covered pixels' channel differences over the same. Measured on llvmpipe: at most 4.9e-3 and 1.1e-3
// on the spheres (the sRGB8 albedo's rounding dominates), 1.4e-3 and 3.8e-5 on default.gltf, whose
// display images are at most 1 code value apart; each of its 3 lights dropped gives 0.079 or more.
constexpr double MAX_RELATIVE_DIFFERENCE = 0.01;
constexpr double MEAN_RELATIVE_DIFFERENCE = 3e-3;
// Display (8-bit): at most this many code values apart.
constexpr int MAX_DISPLAY_DIFFERENCE = 2;

struct Difference {
    double maxRelative = 0.0, meanRelative = 0.0, maxValue = 0.0;
    int covered = 0;
    bool coverageAgrees = true;
};

Difference compareRadiance(const std::vector<float>& deferred, const std::vector<float>& forward) {
    Difference d;
    EXPECT_EQ(deferred.size(), forward.size());
    for (std::size_t i = 0; i < deferred.size(); i += 4)
        for (int c = 0; c < 3; ++c) d.maxValue = std::max(d.maxValue, static_cast<double>(deferred[i + c]));
    double sum = 0.0;
    for (std::size_t i = 0; i < deferred.size(); i += 4) {
        if (deferred[i + 3] != forward[i + 3]) d.coverageAgrees = false;
        if (deferred[i + 3] == 0.0f) continue;
        ++d.covered;
        for (int c = 0; c < 3; ++c) {
            const double diff =
                std::abs(static_cast<double>(forward[i + c]) - deferred[i + c]) / std::max(d.maxValue, 1e-30);
            d.maxRelative = std::max(d.maxRelative, diff);
            sum += diff;
        }
    }
    d.meanRelative = d.covered > 0 ? sum / (3.0 * d.covered) : 0.0;
    return d;
}

struct Prepared {
    scene::Scene scene;
    scene::FlatScene flat;
};

std::vector<float> renderRadiance(const render::GpuScene& gpu, const render::CameraView& view,
                                  const render::LightSet& lights, render::RenderPath path, int width,
                                  int height, std::string* pathName = nullptr,
                                  const render::GpuEnvironment* environment = nullptr) {
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = width;
    settings.height = height;
    settings.output = render::Output::Radiance;
    settings.path = path;
    const render::FrameStats stats = renderer.render(gpu, view, lights, settings, environment);
    if (pathName) *pathName = stats.path;
    return renderer.readLinear();
}

std::vector<std::uint8_t> renderDisplay(const render::GpuScene& gpu, const render::CameraView& view,
                                        const render::LightSet& lights, render::RenderPath path, int width,
                                        int height, const render::GpuEnvironment* environment = nullptr) {
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = width;
    settings.height = height;
    settings.path = path;
    renderer.render(gpu, view, lights, settings, environment);
    return renderer.readDisplay();
}

scene::Material material(glm::vec3 color, float metallic, float roughness) {
    scene::Material m;
    m.baseColorFactor = glm::vec4(color, 1.0f);
    m.metallicFactor = metallic;
    m.roughnessFactor = roughness;
    return m;
}

glm::dmat4 at(glm::dvec3 position) {
    glm::dmat4 world(1.0);
    world[3] = glm::dvec4(position, 1.0);
    return world;
}

struct SphereCase {
    const char* name;
    scene::Light light;
    glm::dmat4 world;
    scene::Material material;
};

std::vector<SphereCase> sphereCases() {
    scene::Light directional;
    directional.type = scene::Light::Type::Directional;
    directional.intensity = 2.0f;
    directional.color = glm::vec3(1.0f, 0.9f, 0.8f);
    glm::dmat4 tilted = glm::dmat4(1.0); // -Z tilted towards -X, -Y: light from the upper right front
    tilted[2] = glm::dvec4(glm::normalize(glm::dvec3(0.5, 0.6, 1.0)), 0.0);
    tilted[0] = glm::dvec4(glm::normalize(glm::cross(glm::dvec3(0, 1, 0), glm::dvec3(tilted[2]))), 0.0);
    tilted[1] = glm::dvec4(glm::cross(glm::dvec3(tilted[2]), glm::dvec3(tilted[0])), 0.0);
    scene::Light point;
    point.type = scene::Light::Type::Point;
    point.intensity = 12.0f;
    scene::Light spot;
    spot.type = scene::Light::Type::Spot;
    spot.intensity = 40.0f;
    spot.innerConeAngle = 0.15f;
    spot.outerConeAngle = 0.3f;
    scene::Light classic = point;
    classic.classicAttenuation = glm::vec3(1.0f, 0.5f, 0.25f);
    return {
        {"Directional", directional, tilted, material({0.8f, 0.3f, 0.2f}, 0.0f, 0.7f)},
        {"DirectionalMetal", directional, tilted, material({0.9f, 0.7f, 0.3f}, 1.0f, 0.3f)},
        {"Point", point, at({1.5, 1.5, 2.5}), material({0.2f, 0.5f, 0.9f}, 0.0f, 0.5f)},
        {"PointSmoothMetal", point, at({-1.0, 0.5, 2.0}), material({0.95f, 0.95f, 0.95f}, 1.0f, 0.15f)},
        {"PointClassic", classic, at({1.0, 1.2, 2.2}), material({0.6f, 0.8f, 0.4f}, 0.0f, 0.5f)},
        {"Spot", spot, at({0.0, 0.0, 3.0}), material({0.6f, 0.6f, 0.6f}, 0.0f, 0.4f)},
    };
}

void PrintTo(const SphereCase& c, std::ostream* out) {
    *out << c.name;
}

class ForwardSphereGLTest : public GlTest, public ::testing::WithParamInterface<SphereCase> {};

TEST_P(ForwardSphereGLTest, ForwardMatchesDeferred) {
    const SphereCase& c = GetParam();
    scene::Scene scene = singleObjectScene(uvSphere(1.0f, 192, 96), c.material, 1.25f);
    addLight(scene, c.light, c.world);
    const scene::FlatScene flat = scene::flatten(scene, 0);
    render::GpuScene gpu(scene, flat);
    const render::CameraView view = render::cameraFromScene(scene, flat, 0, 1.0f);
    const render::LightSet lights = render::lightsFromScene(scene, flat, view);
    ASSERT_EQ(lights.lights.size(), 1u);
    std::string pathName;
    const auto deferred = renderRadiance(gpu, view, lights, render::RenderPath::Deferred, SIZE, SIZE);
    const auto forward =
        renderRadiance(gpu, view, lights, render::RenderPath::Forward, SIZE, SIZE, &pathName);
    EXPECT_EQ(pathName, "forward");
    const Difference d = compareRadiance(deferred, forward);
    EXPECT_TRUE(d.coverageAgrees) << "the two paths cover different pixels";
    EXPECT_GT(d.covered, 7800);
    EXPECT_GT(d.maxValue, 0.01) << "the light does not reach the sphere: the test would prove nothing";
    EXPECT_LT(d.maxRelative, MAX_RELATIVE_DIFFERENCE) << c.name;
    EXPECT_LT(d.meanRelative, MEAN_RELATIVE_DIFFERENCE) << c.name;
    RecordProperty("max_relative_difference", std::to_string(d.maxRelative));
    RecordProperty("mean_relative_difference", std::to_string(d.meanRelative));
    std::printf("[ sphere %s ] forward vs deferred: max %.3g, mean %.3g of the image's largest radiance\n",
                c.name, d.maxRelative, d.meanRelative);

    // Without its light, the forward image must be told apart.
    render::LightSet none = lights;
    none.lights.clear();
    const auto dark = renderRadiance(gpu, view, none, render::RenderPath::Forward, SIZE, SIZE);
    EXPECT_GT(compareRadiance(deferred, dark).maxRelative, MAX_RELATIVE_DIFFERENCE);
}

INSTANTIATE_TEST_SUITE_P(Lights, ForwardSphereGLTest, ::testing::ValuesIn(sphereCases()),
                         [](const auto& testParam) { return std::string(testParam.param.name); });

class ForwardDefaultSceneGLTest : public GlTest {};

TEST_F(ForwardDefaultSceneGLTest, ForwardMatchesDeferredAndCanFail) {
    const std::filesystem::path file =
        std::filesystem::path(NACRE_SOURCE_DIR) / "assets/default/default.gltf";
    scene::Scene scene = scene::loadGltf(file);
    geometry::prepareForRendering(scene, {});
    const scene::FlatScene flat = scene::flatten(scene, scene.defaultScene);
    render::GpuScene gpu(scene, flat);
    constexpr int W = 320, H = 180;
    const float aspect = static_cast<float>(W) / static_cast<float>(H);
    const render::CameraView view = flat.cameras.empty() ? render::defaultCamera(scene, flat, aspect)
                                                         : render::cameraFromScene(scene, flat, 0, aspect);
    render::LightSet lights = render::lightsFromScene(scene, flat, view);
    if (lights.lights.empty()) lights.lights.push_back(render::defaultDirectionalLight(view));

    const auto deferred = renderRadiance(gpu, view, lights, render::RenderPath::Deferred, W, H);
    const auto forward = renderRadiance(gpu, view, lights, render::RenderPath::Forward, W, H);
    const Difference d = compareRadiance(deferred, forward);
    EXPECT_TRUE(d.coverageAgrees);
    EXPECT_GT(d.covered, W * H / 10);
    EXPECT_LT(d.maxRelative, MAX_RELATIVE_DIFFERENCE);
    EXPECT_LT(d.meanRelative, MEAN_RELATIVE_DIFFERENCE);
    std::printf("[ default.gltf ] %zu lights, forward vs deferred: max %.3g, mean %.3g of the image's "
                "largest radiance\n",
                lights.lights.size(), d.maxRelative, d.meanRelative);

    const auto deferredDisplay = renderDisplay(gpu, view, lights, render::RenderPath::Deferred, W, H);
    const auto forwardDisplay = renderDisplay(gpu, view, lights, render::RenderPath::Forward, W, H);
    ASSERT_EQ(deferredDisplay.size(), forwardDisplay.size());
    int worst = 0;
    for (std::size_t i = 0; i < deferredDisplay.size(); ++i)
        worst = std::max(
            worst, std::abs(static_cast<int>(deferredDisplay[i]) - static_cast<int>(forwardDisplay[i])));
    EXPECT_LE(worst, MAX_DISPLAY_DIFFERENCE);
    std::printf("[ default.gltf ] display: at most %d code values apart\n", worst);

    // The comparison can fail: each light dropped from the forward frame in turn is told apart.
    for (std::size_t drop = 0; drop < lights.lights.size(); ++drop) {
        render::LightSet fewer = lights;
        fewer.lights.erase(fewer.lights.begin() + static_cast<std::ptrdiff_t>(drop));
        const auto missing = renderRadiance(gpu, view, fewer, render::RenderPath::Forward, W, H);
        const Difference m = compareRadiance(deferred, missing);
        EXPECT_GT(m.maxRelative, MAX_RELATIVE_DIFFERENCE) << "light " << drop << " dropped goes unnoticed";
        std::printf("[ default.gltf ] light %zu dropped: max %.3g\n", drop, m.maxRelative);
    }
}

} // namespace
} // namespace nacre::test

namespace nacre::test {
namespace {

class ForwardMemoryGLTest : public GlTest {};

// The forward path writes no G-buffer target: its frame holds the depth buffer and its output only
// (4 + 4 bytes a pixel for PNG output), the deferred one surface, albedo, depth and output (no position
// target: positions come from the depth).
TEST_F(ForwardMemoryGLTest, ForwardAllocatesOnlyDepthAndItsOutput) {
    scene::Material material;
    const scene::Scene scene = singleObjectScene(uvSphere(1.0f, 16, 8), material, 1.25f);
    const scene::FlatScene flat = scene::flatten(scene, 0);
    render::GpuScene gpu(scene, flat);
    const render::CameraView view = render::cameraFromScene(scene, flat, 0, 1.0f);
    render::LightSet lights;
    lights.lights.push_back(render::defaultDirectionalLight(view));
    constexpr int SIDE = 64;
    const std::size_t pixels = SIDE * SIDE;
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = settings.height = SIDE;
    settings.path = render::RenderPath::Forward;
    renderer.render(gpu, view, lights, settings);
    EXPECT_EQ(renderer.gbufferBytes(), pixels * (4 + 4));
    settings.path = render::RenderPath::Deferred;
    renderer.render(gpu, view, lights, settings);
    EXPECT_EQ(renderer.gbufferBytes(), pixels * (16 + 4 + 4)); // RGBA32UI surface, depth, display
}

} // namespace
} // namespace nacre::test

namespace nacre::test {
namespace {

class ForwardEnvironmentGLTest : public GlTest {};

// A sky: a blue gradient over a dim ground and a bright warm lobe, so that diffuse and specular
// environment light both vary with the normal.
glm::vec3 sky(glm::vec3 d) {
    const glm::vec3 base = d.y > 0.0f
                               ? glm::mix(glm::vec3(0.6f, 0.7f, 0.9f), glm::vec3(0.2f, 0.3f, 0.8f), d.y)
                               : glm::vec3(0.15f, 0.12f, 0.1f);
    const float lobe =
        std::pow(std::max(glm::dot(d, glm::normalize(glm::vec3(0.5f, 0.6f, 0.6f))), 0.0f), 64.0f);
    return base + glm::vec3(20.0f, 16.0f, 12.0f) * lobe;
}

render::GpuEnvironment makeEnvironment(render::EnvironmentBackground background, float intensity) {
    std::vector<glm::vec3> texels;
    constexpr int WIDTH = 128, HEIGHT = 64;
    for (int y = 0; y < HEIGHT; ++y)
        for (int x = 0; x < WIDTH; ++x)
            texels.push_back(sky(environment::texelDirection(x, y, WIDTH, HEIGHT)));
    const auto map = environment::environmentFromTexels(WIDTH, HEIGHT, std::move(texels), "generated sky");
    render::EnvironmentSettings settings;
    settings.useCache = false;
    settings.background = background;
    settings.intensity = intensity;
    return render::GpuEnvironment(map, settings, gl::defaultShaderRoot());
}

// The forward path shades with the same environment term (environment_light.glsl) and draws the same
// background: radiance within the spheres' bounds, display within 2 code values, background included.
TEST_F(ForwardEnvironmentGLTest, ForwardMatchesDeferredUnderAnEnvironment) {
    for (const float roughness : {0.3f, 0.8f}) {
        const scene::Scene scene = singleObjectScene(
            uvSphere(1.0f, 96, 48), material(glm::vec3(0.9f, 0.6f, 0.3f), 0.5f, roughness), 1.6f);
        const scene::FlatScene flat = scene::flatten(scene, 0);
        render::GpuScene gpu(scene, flat);
        const render::CameraView view = render::cameraFromScene(scene, flat, 0, 1.0f);
        const render::LightSet lights; // the environment alone
        const render::GpuEnvironment environment = makeEnvironment(render::EnvironmentBackground::Blur, 1.0f);
        const auto deferred = renderRadiance(gpu, view, lights, render::RenderPath::Deferred, SIZE, SIZE,
                                             nullptr, &environment);
        const auto forward =
            renderRadiance(gpu, view, lights, render::RenderPath::Forward, SIZE, SIZE, nullptr, &environment);
        const Difference d = compareRadiance(deferred, forward);
        EXPECT_GT(d.covered, SIZE * SIZE / 4);
        EXPECT_GT(d.maxValue, 0.1);
        EXPECT_LT(d.maxRelative, MAX_RELATIVE_DIFFERENCE) << "roughness " << roughness;
        EXPECT_LT(d.meanRelative, MEAN_RELATIVE_DIFFERENCE) << "roughness " << roughness;
        std::printf("[ environment, roughness %.1f ] forward vs deferred: max %.3g, mean %.3g\n", roughness,
                    d.maxRelative, d.meanRelative);

        const auto deferredDisplay =
            renderDisplay(gpu, view, lights, render::RenderPath::Deferred, SIZE, SIZE, &environment);
        const auto forwardDisplay =
            renderDisplay(gpu, view, lights, render::RenderPath::Forward, SIZE, SIZE, &environment);
        int worst = 0, backgroundWorst = 0;
        for (std::size_t i = 0; i < deferredDisplay.size(); ++i) {
            const int diff =
                std::abs(static_cast<int>(deferredDisplay[i]) - static_cast<int>(forwardDisplay[i]));
            worst = std::max(worst, diff);
            if (deferred[(i / 4) * 4 + 3] == 0.0f) backgroundWorst = std::max(backgroundWorst, diff);
        }
        EXPECT_LE(worst, MAX_DISPLAY_DIFFERENCE);
        EXPECT_EQ(backgroundWorst, 0) << "the background differs";
        // The corner is background: the environment shows there, not black.
        EXPECT_GT(forwardDisplay[0] + forwardDisplay[1] + forwardDisplay[2], 60);

        // The comparison can fail: twice the environment's intensity is told apart.
        const render::GpuEnvironment brighter = makeEnvironment(render::EnvironmentBackground::Blur, 2.0f);
        const auto bright =
            renderRadiance(gpu, view, lights, render::RenderPath::Forward, SIZE, SIZE, nullptr, &brighter);
        EXPECT_GT(compareRadiance(deferred, bright).maxRelative, MAX_RELATIVE_DIFFERENCE);
    }
}

} // namespace
} // namespace nacre::test
