// The GPU held to the CPU: a sphere under each light type, every covered pixel's radiance compared
// with the CPU twin of the same BRDF and attenuation (shading::brdfTimesCosine and friends), fed with
// the G-buffer's own normal, position and material (so the comparison isolates the lighting math),
// and once more against the ideal sphere (analytic normal, unquantized material) with a tolerance
// for tessellation. AOVs are checked against the analytic sphere: position on the unit sphere,
// normal = position, coverage = the disc.
#include "render/Renderer.h"
#include "shading/Shading.h"
#include "support/GlContext.h"
#include "support/Shapes.h"

#include <cmath>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

constexpr int SIZE = 128;
constexpr float YMAG = 1.25f;
constexpr int SEGMENTS = 192, RINGS = 96;
// Largest distance between the tessellated and the ideal unit sphere: 1 - cos(pi / RINGS) ~ 5.4e-4.
constexpr float TESSELLATION_SAG = 6e-4f;

struct Frame {
    std::vector<float> radiance, position, normal, albedo, roughness, metallic;
};

struct Rendered {
    scene::Scene scene;
    scene::FlatScene flat;
    render::CameraView view;
    render::LightSet lights;
    Frame frame;
};

Rendered renderSphere(const scene::Material& material, const scene::Light& light,
                      const glm::dmat4& lightWorld) {
    Rendered r;
    r.scene = singleObjectScene(uvSphere(1.0f, SEGMENTS, RINGS), material, YMAG);
    addLight(r.scene, light, lightWorld);
    r.flat = scene::flatten(r.scene, 0);
    render::GpuScene gpu(r.scene, r.flat);
    r.view = render::cameraFromScene(r.scene, r.flat, 0, 1.0f);
    r.lights = render::lightsFromScene(r.scene, r.flat, r.view);
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = settings.height = SIZE;
    settings.output = render::Output::Radiance;
    renderer.render(gpu, r.view, r.lights, settings);
    r.frame.radiance = renderer.readLinear();
    settings.output = render::Output::AovImage;
    const std::pair<render::Aov, std::vector<float>*> aovs[] = {{render::Aov::Position, &r.frame.position},
                                                                {render::Aov::Normal, &r.frame.normal},
                                                                {render::Aov::Albedo, &r.frame.albedo},
                                                                {render::Aov::Roughness, &r.frame.roughness},
                                                                {render::Aov::Metallic, &r.frame.metallic}};
    for (const auto& [aov, out] : aovs) {
        settings.aov = aov;
        renderer.render(gpu, r.view, r.lights, settings);
        *out = renderer.readLinear();
    }
    return r;
}

glm::vec3 pixel(const std::vector<float>& image, int x, int y) {
    const std::size_t i = (static_cast<std::size_t>(y) * SIZE + static_cast<std::size_t>(x)) * 4;
    return {image[i], image[i + 1], image[i + 2]};
}
float coverage(const std::vector<float>& image, int x, int y) {
    return image[(static_cast<std::size_t>(y) * SIZE + static_cast<std::size_t>(x)) * 4 + 3];
}

// The point of the camera plane a pixel center sees (orthographic, camera on +Z looking down -Z).
glm::vec2 planePoint(int x, int y) {
    return {(2.0f * (static_cast<float>(x) + 0.5f) / SIZE - 1.0f) * YMAG,
            (1.0f - 2.0f * (static_cast<float>(y) + 0.5f) / SIZE) * YMAG};
}

// The CPU twin of lighting.frag's loop for the one light of the scene.
glm::vec3 cpuRadiance(const shading::MaterialInputs& material, const glm::vec3& worldPosition,
                      const glm::vec3& n, const scene::Light& light, const glm::dmat4& lightWorld) {
    const glm::vec3 v(0.0f, 0.0f, 1.0f);
    const glm::vec3 lightPosition = glm::vec3(lightWorld[3]);
    const glm::vec3 spotDirection = -glm::normalize(glm::vec3(lightWorld[2]));
    glm::vec3 l;
    float attenuation = 1.0f;
    if (light.type == scene::Light::Type::Directional) {
        l = -spotDirection;
    } else {
        const glm::vec3 toLight = lightPosition - worldPosition;
        const float distance = glm::length(toLight);
        l = toLight / distance;
        attenuation = light.classicAttenuation
                          ? shading::classicAttenuation(distance, *light.classicAttenuation) *
                                shading::rangeWindow(distance, light.range.value_or(0.0f))
                          : shading::inverseSquareAttenuation(distance, light.range.value_or(0.0f));
        if (light.type == scene::Light::Type::Spot)
            attenuation *= shading::spotAttenuation(toLight, spotDirection, std::cos(light.outerConeAngle),
                                                    std::cos(light.innerConeAngle));
    }
    return shading::brdfTimesCosine(material, n, v, l) * light.color * light.intensity * attenuation;
}

struct Errors {
    int covered = 0;
    double maxRelativeToCpu = 0.0; // GPU vs CPU on the G-buffer's inputs
    double meanRelativeToIdeal = 0.0;
    double maxValue = 0.0;
};

Errors compare(const Rendered& r, const scene::Material& material, const scene::Light& light,
               const glm::dmat4& lightWorld) {
    Errors e;
    double idealSum = 0.0;
    int idealCount = 0;
    for (int y = 0; y < SIZE; ++y) {
        for (int x = 0; x < SIZE; ++x) {
            if (coverage(r.frame.position, x, y) == 0.0f) continue;
            ++e.covered;
            const glm::vec3 gpu = pixel(r.frame.radiance, x, y);
            shading::MaterialInputs quantized;
            quantized.baseColor = pixel(r.frame.albedo, x, y);
            quantized.perceptualRoughness = pixel(r.frame.roughness, x, y).x;
            quantized.metallic = pixel(r.frame.metallic, x, y).x;
            const glm::vec3 cpu = cpuRadiance(quantized, pixel(r.frame.position, x, y),
                                              pixel(r.frame.normal, x, y), light, lightWorld);
            // Relative error with a floor: a pixel near black differs by float noise alone.
            const float scale = std::max({cpu.x, cpu.y, cpu.z, 1e-3f});
            const glm::vec3 difference = glm::abs(gpu - cpu) / scale;
            e.maxRelativeToCpu =
                std::max(e.maxRelativeToCpu,
                         static_cast<double>(std::max({difference.x, difference.y, difference.z})));
            e.maxValue = std::max(e.maxValue, static_cast<double>(std::max({gpu.x, gpu.y, gpu.z})));

            // The ideal sphere, where the pixel center is well inside the disc.
            const glm::vec2 p = planePoint(x, y);
            const float r2 = glm::dot(p, p);
            if (r2 < 0.9f) {
                const glm::vec3 ideal(p, std::sqrt(1.0f - r2));
                shading::MaterialInputs exact;
                exact.baseColor = glm::vec3(material.baseColorFactor);
                exact.metallic = material.metallicFactor;
                exact.perceptualRoughness = material.roughnessFactor;
                const glm::vec3 expected = cpuRadiance(exact, ideal, ideal, light, lightWorld);
                const float expectedScale = std::max({expected.x, expected.y, expected.z, 1e-2f});
                idealSum += std::max({std::abs(gpu.x - expected.x), std::abs(gpu.y - expected.y),
                                      std::abs(gpu.z - expected.z)}) /
                            expectedScale;
                ++idealCount;
            }
        }
    }
    e.meanRelativeToIdeal = idealCount ? idealSum / idealCount : 1.0;
    return e;
}

scene::Material material(glm::vec3 color, float metallic, float roughness) {
    scene::Material m;
    m.baseColorFactor = glm::vec4(color, 1.0f);
    m.metallicFactor = metallic;
    m.roughnessFactor = roughness;
    return m;
}

glm::dmat4 pointingFrom(glm::dvec3 position, glm::dvec3 target) {
    // A light frame whose -Z points from position to target.
    const glm::dvec3 back = glm::normalize(position - target);
    glm::dvec3 up(0.0, 1.0, 0.0);
    if (std::abs(glm::dot(up, back)) > 0.99) up = glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 right = glm::normalize(glm::cross(up, back));
    up = glm::cross(back, right);
    glm::dmat4 world(1.0);
    world[0] = glm::dvec4(right, 0.0);
    world[1] = glm::dvec4(up, 0.0);
    world[2] = glm::dvec4(back, 0.0);
    world[3] = glm::dvec4(position, 1.0);
    return world;
}

struct Case {
    const char* name;
    scene::Light light;
    glm::dmat4 world;
    scene::Material material;
};

std::vector<Case> cases() {
    scene::Light directional;
    directional.type = scene::Light::Type::Directional;
    directional.intensity = 2.0f;
    directional.color = glm::vec3(1.0f, 0.9f, 0.8f);
    scene::Light point;
    point.type = scene::Light::Type::Point;
    point.intensity = 12.0f;
    scene::Light spot;
    spot.type = scene::Light::Type::Spot;
    spot.intensity = 40.0f;
    spot.innerConeAngle = 0.15f;
    spot.outerConeAngle = 0.3f;
    scene::Light ranged = point;
    ranged.range = 2.5f;
    // The course's 1 / (kc + kl d + kq d^2), from the light's extras.
    scene::Light classic = point;
    classic.classicAttenuation = glm::vec3(1.0f, 0.5f, 0.25f);
    return {
        {"DirectionalDielectric", directional, pointingFrom({2, 3, 4}, {0, 0, 0}),
         material({0.8f, 0.3f, 0.2f}, 0.0f, 0.7f)},
        {"DirectionalMetal", directional, pointingFrom({-2, 1, 4}, {0, 0, 0}),
         material({0.9f, 0.7f, 0.3f}, 1.0f, 0.3f)},
        {"PointDielectric", point, pointingFrom({1.5, 1.5, 2.5}, {0, 0, 0}),
         material({0.2f, 0.5f, 0.9f}, 0.0f, 0.5f)},
        {"PointMetalSmooth", point, pointingFrom({-1.0, 0.5, 2.0}, {0, 0, 0}),
         material({0.95f, 0.95f, 0.95f}, 1.0f, 0.15f)},
        {"PointClassicAttenuation", classic, pointingFrom({1.0, 1.2, 2.2}, {0, 0, 0}),
         material({0.6f, 0.8f, 0.4f}, 0.0f, 0.5f)},
        {"PointWithRange", ranged, pointingFrom({0.5, 1.0, 2.0}, {0, 0, 0}),
         material({0.7f, 0.7f, 0.7f}, 0.0f, 0.6f)},
        {"Spot", spot, pointingFrom({0.0, 0.0, 3.0}, {0.2, 0.1, 0.0}),
         material({0.6f, 0.6f, 0.6f}, 0.0f, 0.4f)},
    };
}

// gtest prints parameters; a case is its name.
void PrintTo(const Case& c, std::ostream* out) {
    *out << c.name;
}

class AnalyticSphereGLTest : public GlTest, public ::testing::WithParamInterface<Case> {};

TEST_P(AnalyticSphereGLTest, GpuMatchesCpuTwin) {
    const Case& c = GetParam();
    const Rendered r = renderSphere(c.material, c.light, c.world);
    const Errors e = compare(r, c.material, c.light, c.world);
    // Disc of radius 1 in a 2.5-unit-wide 128-pixel image: pi (128 / 2.5)^2 ~ 8235 pixels.
    EXPECT_GT(e.covered, 7800);
    EXPECT_LT(e.covered, 8700);
    EXPECT_GT(e.maxValue, 0.01) << "the light does not reach the sphere: the test would prove nothing";
    // Same formula, same inputs, float on both sides: only rounding differs.
    EXPECT_LT(e.maxRelativeToCpu, 2e-3) << c.name;
    // The tessellated, quantized sphere against the ideal one.
    EXPECT_LT(e.meanRelativeToIdeal, 0.02) << c.name;
    RecordProperty("max_relative_error_vs_cpu", std::to_string(e.maxRelativeToCpu));
    RecordProperty("mean_relative_error_vs_ideal", std::to_string(e.meanRelativeToIdeal));
}

INSTANTIATE_TEST_SUITE_P(Lights, AnalyticSphereGLTest, ::testing::ValuesIn(cases()),
                         [](const auto& testParam) { return std::string(testParam.param.name); });

class SphereAovGLTest : public GlTest {};

TEST_F(SphereAovGLTest, PositionAndNormalMatchTheAnalyticSphere) {
    scene::Light light;
    light.type = scene::Light::Type::Directional;
    const Rendered r = renderSphere(material({0.5f, 0.5f, 0.5f}, 0.0f, 0.5f), light, glm::dmat4(1.0));
    int checked = 0;
    double maxPositionError = 0.0, maxNormalAngle = 0.0;
    for (int y = 0; y < SIZE; ++y) {
        for (int x = 0; x < SIZE; ++x) {
            const glm::vec2 p = planePoint(x, y);
            const float radius = std::sqrt(glm::dot(p, p));
            const float pixelSize = 2.0f * YMAG / SIZE;
            if (radius > 1.0f + pixelSize) {
                EXPECT_EQ(coverage(r.frame.position, x, y), 0.0f)
                    << "pixel " << x << "," << y << " outside the disc";
                EXPECT_EQ(pixel(r.frame.position, x, y), glm::vec3(0.0f)) << "background must be 0";
                continue;
            }
            if (radius > 0.98f) continue; // the silhouette, where tessellation moves the edge
            ASSERT_EQ(coverage(r.frame.position, x, y), 1.0f)
                << "pixel " << x << "," << y << " inside the disc";
            const glm::vec3 position = pixel(r.frame.position, x, y);
            const glm::vec3 normal = pixel(r.frame.normal, x, y);
            // The pixel's ray hits the ideal sphere at (p, sqrt(1 - |p|^2)); the facets lie within the sag.
            const glm::vec3 ideal(p, std::sqrt(1.0f - radius * radius));
            EXPECT_NEAR(position.x, ideal.x, 1e-4f);
            EXPECT_NEAR(position.y, ideal.y, 1e-4f);
            const double positionError = std::abs(glm::length(position) - 1.0f);
            maxPositionError = std::max(maxPositionError, positionError);
            const double angle = std::acos(std::min(1.0f, glm::dot(glm::normalize(normal), ideal)));
            maxNormalAngle = std::max(maxNormalAngle, angle);
            EXPECT_NEAR(glm::length(normal), 1.0f, 1e-3f);
            ++checked;
        }
    }
    EXPECT_GT(checked, 7000);
    EXPECT_LT(maxPositionError, TESSELLATION_SAG) << "position off the sphere";
    // Interpolated vertex normals of a 192x96 sphere are within a fraction of a degree; octahedral
    // 16-bit encoding adds ~1e-4 rad.
    EXPECT_LT(maxNormalAngle, 0.01) << "normal off the analytic normal (radians)";
}

} // namespace
} // namespace nacre::test
