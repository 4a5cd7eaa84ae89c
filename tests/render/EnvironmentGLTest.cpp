// The environment light on the GPU held to its references:
//  - white furnace: a white Lambertian sphere (KHR_materials_specular factor 0) under a uniform
//    environment of radiance 1 renders 1 within 0.5 %;
//  - the diffuse term equals the CPU twin (shading::shIrradianceOverPi) on the G-buffer's normals;
//  - the prefiltered cube map is within a measured bound of the CPU reference integral;
//  - the background shows the map in the documented direction convention, rotated by --env-rotation;
//  - a frame without an environment has no environment variant.
#include "environment/Prefilter.h"
#include "environment/ShProjection.h"
#include "environment/SpecularSh.h"
#include "render/Renderer.h"
#include "shading/Shading.h"
#include "support/GlContext.h"
#include "support/Shapes.h"

#include <cmath>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

constexpr int SIZE = 96;

environment::EnvironmentMap mapOf(int width, glm::vec3 (*radiance)(glm::vec3)) {
    std::vector<glm::vec3> texels;
    const int height = width / 2;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            texels.push_back(radiance(environment::texelDirection(x, y, width, height)));
    return environment::environmentFromTexels(width, height, std::move(texels), "generated");
}

render::EnvironmentSettings settingsWithoutCache() {
    render::EnvironmentSettings settings;
    settings.useCache = false; // tests measure the computation, not the cache
    settings.background = render::EnvironmentBackground::None;
    return settings;
}

struct Frame {
    std::vector<float> radiance, normal;
    std::vector<std::string> variants;
};

Frame renderSphere(const scene::Material& material, const render::GpuEnvironment* environment) {
    scene::Scene scene = singleObjectScene(uvSphere(1.0f, 96, 48), material, 1.2f);
    const scene::FlatScene flat = scene::flatten(scene, 0);
    render::GpuScene gpu(scene, flat);
    const render::CameraView view = render::cameraFromScene(scene, flat, 0, 1.0f);
    const render::LightSet lights; // the environment alone
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = settings.height = SIZE;
    settings.output = render::Output::Radiance;
    Frame frame;
    frame.variants = renderer.render(gpu, view, lights, settings, environment).variants;
    frame.radiance = renderer.readLinear();
    settings.output = render::Output::AovImage;
    settings.aov = render::Aov::Normal;
    renderer.render(gpu, view, lights, settings, environment);
    frame.normal = renderer.readLinear();
    return frame;
}

scene::Material lambertian(glm::vec3 color) {
    scene::Material m;
    m.baseColorFactor = glm::vec4(color, 1.0f);
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 1.0f;
    m.usesSpecularExtension = true;
    m.specularFactor = 0.0f; // KHR_materials_specular: no specular lobe at all
    return m;
}

class EnvironmentGLTest : public GlTest {};

TEST_F(EnvironmentGLTest, WhiteFurnace) {
    const auto map = mapOf(64, [](glm::vec3) { return glm::vec3(1.0f); });
    render::GpuEnvironment environment(map, settingsWithoutCache(), gl::defaultShaderRoot());
    const Frame frame = renderSphere(lambertian(glm::vec3(1.0f)), &environment);
    int covered = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(SIZE * SIZE); ++i) {
        if (frame.radiance[4 * i + 3] == 0.0f) continue;
        ++covered;
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(frame.radiance[4 * i + static_cast<std::size_t>(c)] - 1.0));
    }
    EXPECT_GT(covered, 4000);
    EXPECT_LT(worst, 0.005) << "a white Lambertian sphere under radiance 1 must render 1";
    RecordProperty("white_furnace_max_error", std::to_string(worst));
}

TEST_F(EnvironmentGLTest, DiffuseMatchesTheCpuTwin) {
    const auto map = mapOf(256, [](glm::vec3 d) {
        return glm::vec3(0.2f) +
               glm::vec3(4.0f, 3.0f, 2.0f) *
                   std::pow(std::max(0.0f, glm::dot(d, glm::normalize(glm::vec3(1, 2, 1)))), 6.0f);
    });
    for (int order : {1, 2, 5, 8}) {
        render::EnvironmentSettings settings = settingsWithoutCache();
        settings.shOrder = order;
        settings.rotationDegrees = 30.0f;
        render::GpuEnvironment environment(map, settings, gl::defaultShaderRoot());
        const glm::vec3 albedo(0.8f, 0.6f, 0.4f);
        const Frame frame = renderSphere(lambertian(albedo), &environment);
        const auto coefficients = shading::shaderIrradianceCoefficients(environment.shRadiance(), order,
                                                                        environment.stats().window);
        double worst = 0.0;
        for (std::size_t i = 0; i < static_cast<std::size_t>(SIZE * SIZE); ++i) {
            if (frame.radiance[4 * i + 3] == 0.0f) continue;
            const glm::vec3 n(frame.normal[4 * i], frame.normal[4 * i + 1], frame.normal[4 * i + 2]);
            // The albedo went through the 8-bit sRGB G-buffer: compare with its stored value.
            const glm::vec3 stored =
                shading::srgbToLinear(glm::round(shading::linearToSrgb(albedo) * 255.0f) / 255.0f);
            const glm::vec3 expected =
                stored * glm::max(shading::shIrradianceOverPi(coefficients, order,
                                                              environment.environmentFromWorld() * n),
                                  glm::vec3(0.0f));
            for (int c = 0; c < 3; ++c)
                worst = std::max(
                    worst, static_cast<double>(
                               std::abs(frame.radiance[4 * i + static_cast<std::size_t>(c)] - expected[c]) /
                               std::max(expected[c], 1e-2f)));
        }
        EXPECT_LT(worst, 2e-3) << "order " << order;
    }
}

TEST_F(EnvironmentGLTest, PrefilteredCubeIsCloseToTheReferenceIntegral) {
    const auto map = mapOf(256, [](glm::vec3 d) {
        return glm::vec3(0.1f + 0.5f * (d.y * 0.5f + 0.5f)) +
               glm::vec3(8.0f) * std::pow(std::max(0.0f, d.x), 32.0f);
    });
    render::EnvironmentSettings settings = settingsWithoutCache();
    render::GpuEnvironment environment(map, settings, gl::defaultShaderRoot());
    const int levels = environment.stats().cubeLevels, size = environment.stats().cubeSize;
    // Texel centers of face +X (level l) and their directions, read back from the GPU.
    for (int level = 1; level < levels; ++level) {
        const int levelSize = size >> level;
        std::vector<float> texels(static_cast<std::size_t>(levelSize * levelSize * 4));
        glGetTextureSubImage(environment.specularCube(), level, 0, 0, 0, levelSize, levelSize, 1, GL_RGBA,
                             GL_FLOAT, static_cast<GLsizei>(texels.size() * sizeof(float)), texels.data());
        const float roughness = static_cast<float>(level) / static_cast<float>(levels - 1);
        double sum = 0.0;
        int count = 0;
        for (int y = 0; y < levelSize; y += std::max(1, levelSize / 4)) {
            for (int x = 0; x < levelSize; x += std::max(1, levelSize / 4)) {
                const float s = 2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(levelSize) - 1.0f;
                const float t = 2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(levelSize) - 1.0f;
                const glm::vec3 direction = glm::normalize(glm::vec3(1.0f, -t, -s)); // face +X
                const glm::vec3 reference =
                    environment::prefilteredRadianceReference(map, direction, roughness, 4096);
                const std::size_t i = static_cast<std::size_t>(y * levelSize + x) * 4;
                sum += std::abs(texels[i] - reference.x) / std::max(reference.x, 1e-3f);
                ++count;
            }
        }
        const double mean = sum / count;
        // Filtered importance sampling with 64 samples against 4096 plain samples: a few percent.
        EXPECT_LT(mean, 0.06) << "level " << level << " (roughness " << roughness << ")";
        RecordProperty("prefilter_mean_relative_error_level" + std::to_string(level), std::to_string(mean));
    }
}

TEST_F(EnvironmentGLTest, BackgroundFollowsTheDirectionConventionAndRotation) {
    // Radiance that names its direction: r = +X, g = +Y, b = +Z components (shifted to be positive).
    const auto map = mapOf(256, [](glm::vec3 d) { return d * 0.5f + 0.5f; });
    for (float rotation : {0.0f, 90.0f}) {
        render::EnvironmentSettings settings = settingsWithoutCache();
        settings.background = render::EnvironmentBackground::Sharp;
        settings.rotationDegrees = rotation;
        render::GpuEnvironment environment(map, settings, gl::defaultShaderRoot());
        // An empty scene with a perspective camera at the origin looking down -Z.
        scene::Scene scene;
        scene::Camera camera;
        camera.yfov = 0.5f;
        scene.cameras.push_back(camera);
        scene::Node node;
        node.camera = 0;
        scene.nodes.push_back(node);
        scene.scenes.push_back({"empty", {0}});
        const scene::FlatScene flat = scene::flatten(scene, 0);
        render::GpuScene gpu(scene, flat);
        const render::CameraView view = render::cameraFromScene(scene, flat, 0, 1.0f);
        render::Renderer renderer(gl::defaultShaderRoot());
        render::FrameSettings frame;
        frame.width = frame.height = 33;
        frame.output = render::Output::Radiance;
        renderer.render(gpu, view, {}, frame, &environment);
        const auto pixels = renderer.readLinear();
        const std::size_t center = (16 * 33 + 16) * 4;
        const glm::vec3 seen(pixels[center], pixels[center + 1], pixels[center + 2]);
        // The view direction -Z, seen through the environment's rotation.
        const glm::vec3 expected = environment.environmentFromWorld() * glm::vec3(0, 0, -1) * 0.5f + 0.5f;
        EXPECT_NEAR(seen.x, expected.x, 0.02f) << "rotation " << rotation;
        EXPECT_NEAR(seen.y, expected.y, 0.02f) << "rotation " << rotation;
        EXPECT_NEAR(seen.z, expected.z, 0.02f) << "rotation " << rotation;
    }
}

TEST_F(EnvironmentGLTest, NoEnvironmentMeansNoEnvironmentVariant) {
    const Frame frame = renderSphere(lambertian(glm::vec3(0.5f)), nullptr);
    for (const auto& variant : frame.variants)
        EXPECT_EQ(variant.find("ENVIRONMENT"), std::string::npos) << variant;
}

TEST_F(EnvironmentGLTest, StiffMapsStayFiniteAndNonNegative) {
    const auto black = mapOf(64, [](glm::vec3) { return glm::vec3(0.0f); });
    std::vector<glm::vec3> texels(128 * 64, glm::vec3(0.0f));
    texels[20 * 128 + 40] = glm::vec3(1e6f);
    const auto sun = environment::environmentFromTexels(128, 64, texels, "one texel of 1e6");
    for (const auto* map : {&black, &sun}) {
        for (int order : {2, 8}) {
            render::EnvironmentSettings settings = settingsWithoutCache();
            settings.shOrder = order;
            render::GpuEnvironment environment(*map, settings, gl::defaultShaderRoot());
            const Frame frame = renderSphere(lambertian(glm::vec3(1.0f)), &environment);
            for (float value : frame.radiance) {
                ASSERT_TRUE(std::isfinite(value)) << map->source << " order " << order;
                ASSERT_GE(value, 0.0f) << map->source << " order " << order;
            }
            if (map == &black) {
                for (std::size_t i = 0; i < frame.radiance.size(); i += 4) ASSERT_EQ(frame.radiance[i], 0.0f);
            }
        }
    }
}

} // namespace
} // namespace nacre::test

namespace nacre::test {
namespace {

// Bilinear lookup of the DFG table at texel centers (i + 0.5) / size, clamped: what the GPU's linear
// sampler does with GpuEnvironment's table.
glm::vec2 dfgLookup(const std::vector<glm::vec2>& table, int size, float NdotV, float roughness) {
    const float x = std::clamp(NdotV * static_cast<float>(size) - 0.5f, 0.0f, static_cast<float>(size - 1));
    const float y =
        std::clamp(roughness * static_cast<float>(size) - 0.5f, 0.0f, static_cast<float>(size - 1));
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const int x1 = std::min(x0 + 1, size - 1), y1 = std::min(y0 + 1, size - 1);
    const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
    auto at = [&](int i, int j) { return table[static_cast<std::size_t>(j * size + i)]; };
    return glm::mix(glm::mix(at(x0, y0), at(x1, y0), fx), glm::mix(at(x0, y1), at(x1, y1), fx), fy);
}

TEST_F(EnvironmentGLTest, SpecularFromShMatchesTheCpuTwin) {
    const auto map = mapOf(
        128, [](glm::vec3 d) { return glm::vec3(0.6f + 0.3f * d.y, 0.5f + 0.2f * d.x, 0.4f + 0.1f * d.z); });
    render::EnvironmentSettings settings = settingsWithoutCache();
    settings.shOrder = 4;
    settings.sceneMinimumRoughness = 0.8f; // the sphere below; a smooth map passes the bound from 0.5
    render::GpuEnvironment environment(map, settings, gl::defaultShaderRoot());
    ASSERT_TRUE(environment.stats().specularFromSh)
        << "threshold " << environment.stats().specularShThreshold;

    scene::Material material;
    material.baseColorFactor = glm::vec4(0.9f, 0.7f, 0.5f, 1.0f);
    material.metallicFactor = 1.0f;
    material.roughnessFactor = 0.8f;
    const Frame frame = renderSphere(material, &environment);
    for (const auto& variant : frame.variants) {
        if (variant.rfind("lighting", 0) == 0) {
            EXPECT_NE(variant.find("ENV_SPECULAR_SH"), std::string::npos) << variant;
        }
    }

    const auto table =
        shading::computeDfgTable(render::GpuEnvironment::DFG_TABLE_SIZE, render::GpuEnvironment::DFG_SAMPLES);
    const auto irradiance =
        shading::shaderIrradianceCoefficients(environment.shRadiance(), 4, environment.stats().window);
    const glm::vec3 stored = shading::srgbToLinear(
        glm::round(shading::linearToSrgb(glm::vec3(material.baseColorFactor)) * 255.0f) / 255.0f);
    double worst = 0.0;
    int compared = 0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(SIZE * SIZE); ++i) {
        if (frame.radiance[4 * i + 3] == 0.0f) continue;
        const glm::vec3 n(frame.normal[4 * i], frame.normal[4 * i + 1], frame.normal[4 * i + 2]);
        const glm::vec3 v(0.0f, 0.0f, 1.0f); // orthographic camera on +Z
        const float NdotV = std::clamp(glm::dot(n, v), shading::MIN_N_DOT_V, 1.0f);
        if (NdotV < 0.2f) continue; // the silhouette, where the G-buffer's normal quantization dominates
        shading::MaterialInputs m;
        m.baseColor = stored;
        m.metallic = 1.0f;
        m.perceptualRoughness = 0.8f;
        const glm::mat3 envFromWorld = environment.environmentFromWorld();
        const glm::vec3 expected = shading::environmentTimesBrdf(
            m, glm::max(shading::shIrradianceOverPi(irradiance, 4, envFromWorld * n), glm::vec3(0.0f)),
            environment::specularFromSh(environment.shRadiance(), 4, envFromWorld * glm::reflect(-v, n),
                                        0.8f),
            dfgLookup(table, render::GpuEnvironment::DFG_TABLE_SIZE, NdotV, 0.8f));
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst,
                             static_cast<double>(
                                 std::abs(frame.radiance[4 * i + static_cast<std::size_t>(c)] - expected[c]) /
                                 std::max(expected[c], 1e-2f)));
        ++compared;
    }
    EXPECT_GT(compared, 3000);
    // Measured 1.3 %: the GPU filters the DFG table with 8-bit weights and reads half-precision-free but
    // quantized G-buffer normals (16-bit octahedral); 2 % leaves room for neither to hide a formula error.
    EXPECT_LT(worst, 0.02);
    RecordProperty("specular_sh_max_relative_error_vs_cpu", std::to_string(worst));
}

} // namespace
} // namespace nacre::test
