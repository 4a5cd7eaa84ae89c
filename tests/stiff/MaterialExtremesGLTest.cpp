// Roughness 0 and 1 x metallic 0 and 1 under a 100 000 lux sun, on a sphere built in code (exact
// normals, 192 x 96) seen by an orthographic camera on +Z, against the CPU BRDF where it is simple:
// the center pixel of an odd-sized image sees the sphere's point (0, 0, 1) exactly, a mesh vertex
// whose normal is exactly the view direction v = (0, 0, 1). Its radiance is then
//     L = shading::brdfTimesCosine(material, n = v, v, l) * E
// for the sun's direction l and illuminance E, with the base color as the sRGB8 G-buffer stores it.
// With l = v (sun behind the camera) and roughness 0 this is GGX's clamped peak: the mirror highlight,
// D = 1 / (pi alpha^2) = 7.8e4 at alpha = 0.045^2, so L = F0 * V * D * E = 0.896 * 0.25 * 7.8e4 * 1e5
// = 1.7e9, which must come out finite, exact, and white on the display.
#include "StiffFrames.h"
#include "shading/Shading.h"
#include "support/GlContext.h"
#include "support/Shapes.h"

#include <cmath>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

constexpr int SIZE = 129; // odd: pixel 64 is centered on the sphere's axis
constexpr int CENTER = SIZE / 2;
constexpr float YMAG = 1.25f;
constexpr float SUN_LUX = 100000.0f;
constexpr float BASE_COLOR = 0.9f;

struct Case {
    const char* name;
    float roughness, metallic;
    float lightAngleDegrees; // between the direction to the sun and the view direction, in the xz plane
};
void PrintTo(const Case& c, std::ostream* out) {
    *out << c.name;
}

// The sun's frame: its -Z (the direction light travels) is -l, with l the direction to the sun.
glm::dmat4 sunFrame(double angleDegrees) {
    const double a = angleDegrees * 3.14159265358979323846 / 180.0;
    const glm::dvec3 toSun(std::sin(a), 0.0, std::cos(a));
    const glm::dvec3 up(0.0, 1.0, 0.0);
    const glm::dvec3 right = glm::normalize(glm::cross(up, toSun));
    glm::dmat4 world(1.0);
    world[0] = glm::dvec4(right, 0.0);
    world[1] = glm::dvec4(glm::cross(toSun, right), 0.0);
    world[2] = glm::dvec4(toSun, 0.0); // +Z towards the sun: the light travels along -Z
    return world;
}

// The base color as the SRGB8_ALPHA8 albedo target returns it.
float storedBaseColor() {
    const float code = std::round(shading::linearToSrgbChannel(BASE_COLOR) * 255.0f);
    return shading::srgbToLinearChannel(code / 255.0f);
}

class MaterialExtremesGLTest : public GlTest, public ::testing::WithParamInterface<Case> {};

TEST_P(MaterialExtremesGLTest, CenterPixelIsTheCpuBrdf) {
    const Case& c = GetParam();
    scene::Material material;
    material.baseColorFactor = glm::vec4(glm::vec3(BASE_COLOR), 1.0f);
    material.roughnessFactor = c.roughness;
    material.metallicFactor = c.metallic;
    scene::Scene scene = singleObjectScene(uvSphere(1.0f, 192, 96), material, YMAG);
    scene::Light sun;
    sun.type = scene::Light::Type::Directional;
    sun.intensity = SUN_LUX;
    addLight(scene, sun, sunFrame(c.lightAngleDegrees));
    const Frame frame = renderScene(scene, SIZE, SIZE);

    ASSERT_TRUE(frame.covered(CENTER, CENTER));
    const glm::vec3 n = frame.rgb(frame.normal, CENTER, CENTER);
    EXPECT_NEAR(n.z, 1.0f, 1e-8f) << "the center pixel must see the sphere's +Z vertex (normal = view)";

    shading::MaterialInputs inputs;
    inputs.baseColor = glm::vec3(storedBaseColor());
    inputs.perceptualRoughness = c.roughness;
    inputs.metallic = c.metallic;
    const glm::vec3 v(0.0f, 0.0f, 1.0f);
    const float a = glm::radians(c.lightAngleDegrees);
    const glm::vec3 l(std::sin(a), 0.0f, std::cos(a));
    // The ideal surface (n = v exactly) and the G-buffer's own normal: 0.5 is no UNORM16 code, so the
    // octahedral code of +Z decodes 1.5e-5 off in x and y, a 2.2e-5 rad tilt; it moves N.L by up to
    // 2.2e-5 sin(theta_l) (relative: 2.2e-5 tan(theta_l), 1.2 % at 89.9 degrees).
    const glm::vec3 expected = shading::brdfTimesCosine(inputs, v, v, l) * SUN_LUX;
    const glm::vec3 twin = shading::brdfTimesCosine(inputs, n, v, l) * SUN_LUX;
    const glm::vec3 measured = frame.rgb(frame.radiance, CENTER, CENTER);
    std::cout << c.name << ": center expected " << expected.x << " (ideal n), " << twin.x
              << " (G-buffer n), measured " << measured.x << "\n";
    ASSERT_GT(expected.x, 0.0f);
    // fp32 on both sides, same formula: 2e-3 for rounding. At the mirror peak (roughness 0, l = v) D's
    // denominator 1 + (alpha^2 - 1) keeps ~1.5 % of fp32 rounding (docs/shading.md,
    // MIN_PERCEPTUAL_ROUGHNESS), and GPU and CPU round it differently (fused multiply-add).
    const bool peak = c.roughness == 0.0f && c.lightAngleDegrees == 0.0f;
    const float twinTolerance = peak ? 0.02f : 2e-3f;
    const float idealTolerance = twinTolerance + 2.2e-5f * std::tan(a) * 1.1f;
    for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(std::isfinite(measured[i]));
        EXPECT_NEAR(measured[i], twin[i], twinTolerance * twin[i])
            << c.name << " channel " << i << " vs G-buffer n";
        EXPECT_NEAR(measured[i], expected[i], idealTolerance * expected[i])
            << c.name << " channel " << i << " vs ideal n";
    }
    RecordProperty("expected", std::to_string(expected.x));
    RecordProperty("measured", std::to_string(measured.x));

    // Bright enough to saturate (PBR Neutral maps 10 to 0.994): the display shows white.
    if (expected.x >= 10.0f) {
        const glm::vec3 shown = frame.displayRgb(CENTER, CENTER);
        EXPECT_GE(std::min({shown.x, shown.y, shown.z}), 254.0f / 255.0f) << "display at the center";
    }

    // And every other pixel of the sphere: the CPU twin on the G-buffer's inputs.
    const TwinComparison t = compareWithCpuTwin(frame, 1e-2);
    EXPECT_GT(t.covered, 8000); // a disc of radius 1 in 2.5 units over 129 pixels: pi (129 / 2.5)^2 = 8365
    EXPECT_LT(t.covered, 8700);
    EXPECT_EQ(t.nonFinite, 0);
    EXPECT_EQ(t.negative, 0);
    EXPECT_EQ(t.blackHoles, 0);
    EXPECT_EQ(t.outliers, 0) << "worst " << t.worst;
}

INSTANTIATE_TEST_SUITE_P(
    RoughnessMetallic, MaterialExtremesGLTest,
    ::testing::Values(
        Case{"R0M0SunBehindCamera", 0.0f, 0.0f, 0.0f}, Case{"R0M1SunBehindCamera", 0.0f, 1.0f, 0.0f},
        Case{"R1M0SunBehindCamera", 1.0f, 0.0f, 0.0f}, Case{"R1M1SunBehindCamera", 1.0f, 1.0f, 0.0f},
        Case{"R0M0Sun60Degrees", 0.0f, 0.0f, 60.0f}, Case{"R0M1Sun60Degrees", 0.0f, 1.0f, 60.0f},
        Case{"R1M0Sun60Degrees", 1.0f, 0.0f, 60.0f}, Case{"R1M1Sun60Degrees", 1.0f, 1.0f, 60.0f},
        Case{"R0M0GrazingSun", 0.0f, 0.0f, 89.9f}, Case{"R0M1GrazingSun", 0.0f, 1.0f, 89.9f},
        Case{"R1M0GrazingSun", 1.0f, 0.0f, 89.9f}, Case{"R1M1GrazingSun", 1.0f, 1.0f, 89.9f}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

} // namespace
} // namespace nacre::test

namespace nacre::test {
namespace {

// A light whose intensity does not fit a float: KHR_lights_punctual allows any number >= 0, and the
// loader turns 1e39 into +Inf (static_cast<float>, engine/scene/gltf/NodeConverter.cpp). Where the
// light cannot reach (N.L <= 0: the sphere's far half) the radiance must stay exactly 0, and where it
// does it must saturate at MAX_RADIANCE: never NaN (0 * Inf), never 1e30 on the unlit side.
class OverflowingLightGLTest : public GlTest {};

TEST_F(OverflowingLightGLTest, InfiniteIntensityLeavesTheUnlitSideBlack) {
    scene::Material material;
    material.baseColorFactor = glm::vec4(glm::vec3(BASE_COLOR), 1.0f);
    material.roughnessFactor = 0.5f;
    scene::Scene scene = singleObjectScene(uvSphere(1.0f, 96, 48), material, YMAG);
    scene::Light sun;
    sun.type = scene::Light::Type::Directional;
    sun.intensity = static_cast<float>(1e39); // what the loader makes of "intensity": 1e39
    addLight(scene, sun, sunFrame(90.0));     // from +X: the left half of the disc is unlit
    const Frame frame = renderScene(scene, SIZE, SIZE);

    int unlit = 0, unlitWrong = 0, lit = 0, litWrong = 0;
    std::string example;
    for (int y = 0; y < SIZE; ++y)
        for (int x = 0; x < SIZE; ++x) {
            if (!frame.covered(x, y)) continue;
            const glm::vec3 unit =
                shading::brdfTimesCosine(gbufferMaterial(frame, x, y), frame.rgb(frame.normal, x, y),
                                         glm::vec3(0, 0, 1), glm::vec3(1, 0, 0));
            const glm::vec3 measured = frame.rgb(frame.radiance, x, y);
            if (unit.x == 0.0f) {
                ++unlit;
                if (measured != glm::vec3(0.0f)) {
                    if (unlitWrong++ == 0)
                        example = "pixel (" + std::to_string(x) + "," + std::to_string(y) + ") shows " +
                                  std::to_string(measured.x);
                }
            } else {
                ++lit;
                if (!(measured.x == shading::MAX_RADIANCE)) ++litWrong;
            }
        }
    EXPECT_GT(unlit, 3000);
    EXPECT_GT(lit, 3000);
    EXPECT_EQ(unlitWrong, 0) << "of " << unlit << " pixels the light cannot reach; e.g. " << example;
    EXPECT_EQ(litWrong, 0) << "of " << lit << " lit pixels, not saturated at MAX_RADIANCE";
}

// The same overflow in an emitter: KHR_materials_emissive_strength 1e39 becomes +Inf, and
// emissiveFactor (1, 0, 0) * Inf = (Inf, NaN, NaN). A red emitter must stay red, saturated at
// MAX_EMISSION_GBUFFER in red and exactly 0 in green and blue.
TEST_F(OverflowingLightGLTest, InfiniteEmissiveStrengthKeepsTheEmitterRed) {
    scene::Material material;
    material.baseColorFactor = glm::vec4(glm::vec3(BASE_COLOR), 1.0f);
    material.emissiveFactor = glm::vec3(1.0f, 0.0f, 0.0f);
    material.emissiveStrength = static_cast<float>(1e39); // what the loader makes of 1e39
    scene::Scene scene = singleObjectScene(uvSphere(1.0f, 96, 48), material, YMAG);
    const Frame frame = renderScene(scene, SIZE, SIZE);
    ASSERT_TRUE(frame.covered(CENTER, CENTER));
    const glm::vec3 measured = frame.rgb(frame.radiance, CENTER, CENTER);
    EXPECT_EQ(measured.x, shading::MAX_EMISSION_GBUFFER);
    EXPECT_EQ(measured.y, 0.0f);
    EXPECT_EQ(measured.z, 0.0f);
}

} // namespace
} // namespace nacre::test
