// The display transform on the GPU (exposure, PBR Neutral / ACES / none, sRGB, 8-bit) held to its CPU
// twin (shading::applyExposure, tonemapPbrNeutral, tonemapAces, linearToSrgb): the same frame is
// rendered once as linear radiance and once for display, and every pixel of the 8-bit image must be
// the CPU transform of the radiance pixel, to within one 8-bit step (rounding at .5 may differ).
#include "render/Renderer.h"
#include "shading/Shading.h"
#include "support/GlContext.h"
#include "support/Shapes.h"

#include <cmath>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

constexpr int SIZE = 96;

struct DisplayCase {
    const char* name;
    render::Tonemap tonemap;
    float exposureEv;
};
void PrintTo(const DisplayCase& c, std::ostream* out) {
    *out << c.name;
}

class DisplayTransformGLTest : public GlTest, public ::testing::WithParamInterface<DisplayCase> {};

glm::vec3 cpuDisplay(glm::vec3 radiance, const DisplayCase& c) {
    glm::vec3 color = shading::applyExposure(radiance, c.exposureEv);
    if (c.tonemap == render::Tonemap::PbrNeutral)
        color = shading::tonemapPbrNeutral(color);
    else if (c.tonemap == render::Tonemap::Aces)
        color = shading::tonemapAces(color);
    return shading::linearToSrgb(glm::clamp(color, 0.0f, 1.0f));
}

TEST_P(DisplayTransformGLTest, GpuMatchesCpuTwin) {
    const DisplayCase& c = GetParam();
    scene::Material material;
    material.baseColorFactor = glm::vec4(0.9f, 0.5f, 0.2f, 1.0f);
    material.metallicFactor = 0.0f;
    material.roughnessFactor = 0.3f;
    scene::Scene scene = singleObjectScene(uvSphere(1.0f, 64, 32), material, 1.2f);
    scene::Light light;
    light.type = scene::Light::Type::Point;
    light.intensity = 40.0f; // bright enough that the highlight reaches the compressed part of the curves
    glm::dmat4 world(1.0);
    world[3] = glm::dvec4(1.0, 1.5, 2.0, 1.0);
    addLight(scene, light, world);
    const scene::FlatScene flat = scene::flatten(scene, 0);
    render::GpuScene gpu(scene, flat);
    const render::CameraView view = render::cameraFromScene(scene, flat, 0, 1.0f);
    const render::LightSet lights = render::lightsFromScene(scene, flat, view);
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = settings.height = SIZE;
    settings.tonemap = c.tonemap;
    settings.exposureEv = c.exposureEv;
    settings.output = render::Output::Radiance;
    renderer.render(gpu, view, lights, settings);
    const std::vector<float> radiance = renderer.readLinear();
    settings.output = render::Output::Display;
    renderer.render(gpu, view, lights, settings);
    const std::vector<std::uint8_t> display = renderer.readDisplay();

    int worst = 0, saturated = 0, midtones = 0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(SIZE * SIZE); ++i) {
        const glm::vec3 linear(radiance[4 * i], radiance[4 * i + 1], radiance[4 * i + 2]);
        const glm::vec3 expected = cpuDisplay(linear, c) * 255.0f;
        for (int channel = 0; channel < 3; ++channel) {
            const int got = display[4 * i + static_cast<std::size_t>(channel)];
            const int want = static_cast<int>(std::lround(expected[channel]));
            worst = std::max(worst, std::abs(got - want));
            saturated += got == 255 ? 1 : 0;
            midtones += got > 40 && got < 215 ? 1 : 0;
        }
        EXPECT_EQ(display[4 * i + 3], 255) << "display alpha must be opaque";
    }
    EXPECT_LE(worst, 1) << c.name << ": GPU display differs from the CPU twin by " << worst << "/255";
    EXPECT_GT(midtones, 1000) << "the frame must exercise the curve, not only black and white";
    RecordProperty("max_difference_8bit", worst);
    RecordProperty("saturated_channels", saturated);
}

INSTANTIATE_TEST_SUITE_P(Tonemaps, DisplayTransformGLTest,
                         ::testing::Values(DisplayCase{"Neutral", render::Tonemap::PbrNeutral, 0.0f},
                                           DisplayCase{"NeutralPlusTwoEv", render::Tonemap::PbrNeutral, 2.0f},
                                           DisplayCase{"Aces", render::Tonemap::Aces, 0.0f},
                                           DisplayCase{"NoneMinusOneEv", render::Tonemap::None, -1.0f}),
                         [](const auto& testParam) { return std::string(testParam.param.name); });

} // namespace
} // namespace nacre::test
