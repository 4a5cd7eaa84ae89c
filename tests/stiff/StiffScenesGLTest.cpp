// The stiff scenes of assets/stiff/, rendered as nacre-shot renders them (400x300), held to physics:
//  - every covered pixel's radiance equals lighting.frag's formula evaluated on the CPU
//    (shading::brdfTimesCosine and the attenuation twins) on the pixel's own G-buffer inputs: no
//    pixel that should be lit is 0, negative, NaN, infinite or clipped;
//  - the brightest pixels reach at least the radiance the light and the material give by hand
//    (Lambert: L = (1 - F) albedo E / pi, with E = lux cos for the sun and I cos / d^2 for a point);
//  - the tone-mapped display image is white where the radiance is huge (saturates, never wraps).
#include "StiffFrames.h"
#include "shading/Shading.h"
#include "support/GlContext.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace nacre::test {
namespace {

constexpr int WIDTH = 400, HEIGHT = 300; // nacre-shot's test size (tests/golden)

std::filesystem::path stiff(const char* name) {
    return std::filesystem::path(NACRE_SOURCE_DIR) / "assets" / "stiff" / name;
}

struct SceneCase {
    const char* name;
    const char* file;
    std::optional<int> camera;
    bool expectEmpty = false;
};

void PrintTo(const SceneCase& c, std::ostream* out) {
    *out << c.name;
}

class StiffSceneGLTest : public GlTest, public ::testing::WithParamInterface<SceneCase> {};

TEST_P(StiffSceneGLTest, RadianceIsTheCpuTwinOfTheGBufferEverywhere) {
    const SceneCase& c = GetParam();
    const Frame frame = renderFile(stiff(c.file), WIDTH, HEIGHT, c.camera);
    // 1e-2: GPU and CPU evaluate the same fp32 formula on the same inputs; the largest difference
    // measured on llvmpipe is 6.5e-3 (sun-100000-lux, a smooth sphere's far tail, where D's
    // denominator is ill-conditioned), all others below 2.1e-3. A wrapped, clipped or black pixel is
    // off by orders of magnitude.
    const TwinComparison t = compareWithCpuTwin(frame, 1e-2);
    std::cout << c.name << ": covered " << t.covered << ", lit " << t.lit << ", largest relative difference "
              << t.maxRelative << " at " << t.worst << "; brightest expected " << t.maxExpected
              << ", measured " << t.maxMeasured << "\n";
    RecordProperty("max_relative_difference", std::to_string(t.maxRelative));
    EXPECT_EQ(t.nonFinite, 0);
    EXPECT_EQ(t.negative, 0);
    EXPECT_EQ(t.blackHoles, 0) << "pixels the lights reach but the GPU left black";
    EXPECT_EQ(t.outliers, 0) << "worst " << t.worst;
    EXPECT_EQ(t.wild, 0);
    if (c.expectEmpty) {
        // The camera in the floor's plane sees it edge-on: zero area, no fragment, a black frame.
        EXPECT_EQ(t.covered, 0);
        EXPECT_EQ(brightest(frame).value, 0.0f);
    } else {
        EXPECT_GT(t.covered, 10000);
        EXPECT_GT(t.lit, t.covered / 2)
            << "the lights must reach most of the scene, or the test proves little";
    }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, StiffSceneGLTest,
    ::testing::Values(SceneCase{"MaterialExtremes", "material-extremes.gltf", {}},
                      SceneCase{"GrazingPlane", "grazing-plane.gltf", {}},
                      SceneCase{"GrazingPlaneInPlane", "grazing-plane.gltf", 1, true},
                      SceneCase{"LightOnSurface", "light-on-surface.gltf", {}},
                      SceneCase{"Sun100000Lux", "sun-100000-lux.gltf", {}},
                      SceneCase{"Point1e6Cd", "point-1e6-cd.gltf", {}},
                      SceneCase{"DegenerateTriangles", "degenerate-triangles.gltf", {}},
                      SceneCase{"ZeroNormalsTangents", "zero-normals-tangents.gltf", {}}),
    [](const ::testing::TestParamInfo<SceneCase>& p) { return std::string(p.param.name); });

} // namespace
} // namespace nacre::test

namespace nacre::test {
namespace {

// ---- By hand --------------------------------------------------------------------------------------

// Pixels of one material, told apart by the roughness and metallic AOVs (16-bit: exact to 1e-5).
bool isMaterial(const Frame& frame, int x, int y, float roughness, float metallic) {
    return frame.covered(x, y) && std::abs(frame.rgb(frame.roughness, x, y).x - roughness) < 1e-3f &&
           std::abs(frame.rgb(frame.metallic, x, y).x - metallic) < 1e-3f;
}

// The diffuse lobe alone, by hand: (1 - F) albedo E / pi with F = Schlick(0.04, 1, v.h) <= 0.05 for
// every view-light pair these scenes show (v.h >= 0.6), and albedo within 0.7 % of the file's after
// the sRGB8 G-buffer. The specular lobe only adds, so this is a lower bound for the radiance.
constexpr float DIFFUSE_WEIGHT_LOWER_BOUND = 0.95f * 0.993f;
float lambertLowerBound(float albedo, float illuminance) {
    return DIFFUSE_WEIGHT_LOWER_BOUND * albedo * illuminance / shading::PI;
}

struct Region {
    int pixels = 0;
    int belowBound = 0;
    float brightest = 0.0f, lowestRatio = INFINITY; // lowest radiance / lower bound
    int x = -1, y = -1;
    std::string worst;
};

// Every pixel of a material against its own lower bound (radiance = max channel; the scenes are grey).
template <typename Bound>
Region checkRegion(const Frame& frame, float roughness, float metallic, Bound lowerBound) {
    Region r;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            if (!isMaterial(frame, x, y, roughness, metallic)) continue;
            ++r.pixels;
            const glm::vec3 c = frame.rgb(frame.radiance, x, y);
            const float value = std::min({c.x, c.y, c.z});
            const float bound = lowerBound(frame.rgb(frame.position, x, y));
            if (value > r.brightest) r.brightest = value, r.x = x, r.y = y;
            if (!(value >= bound)) ++r.belowBound;
            if (value / bound < r.lowestRatio) {
                r.lowestRatio = value / bound;
                r.worst = "pixel (" + std::to_string(x) + "," + std::to_string(y) +
                          "): " + std::to_string(value) + " < " + std::to_string(bound);
            }
        }
    return r;
}

// PBR Neutral maps 10 to 0.994 (sRGB 0.997): every pixel at or above 10 must show at least 250/255
// in every channel, and the brightest pixel pure white. A wrap (an overflow that comes back small)
// or a NaN turned black by the 8-bit conversion would show dark.
struct Saturation {
    SaturationCheck check;
    float brightestShown = 0.0f; // lowest display channel at the brightest radiance pixel
};
Saturation saturation(const Frame& frame) {
    Saturation s;
    s.check = checkSaturation(frame, 10.0f, 250.0f / 255.0f);
    const Brightest b = brightest(frame);
    const glm::vec3 shown = frame.displayRgb(b.x, b.y);
    s.brightestShown = std::min({shown.x, shown.y, shown.z});
    return s;
}
void expectSaturatedWhereBright(const Frame& frame, int minimumBrightPixels) {
    const Saturation s = saturation(frame);
    EXPECT_GE(s.check.bright, minimumBrightPixels);
    EXPECT_EQ(s.check.dark, 0) << s.check.where;
    EXPECT_EQ(s.brightestShown, 1.0f) << "the brightest pixel must show white";
}

// The checks must be able to fail: `passes` (a test's hand checks as one verdict) holds for the
// frame and fails for the same frame doctored as a broken renderer would leave it:
//  - radiance through an RGBA16F target (clamped to 65504): the bright lower bounds fail (only for
//    scenes brighter than that: `aboveHalfFloat`);
//  - the brightest pixel black (an overflow scrubbed to 0), or NaN: the CPU-twin comparison fails;
//  - the display black where the radiance is brightest (a wrap): the saturation check fails.
template <typename Passes>
void expectDoctoredFramesFail(const Frame& frame, bool aboveHalfFloat, Passes passes) {
    EXPECT_TRUE(passes(frame));
    if (aboveHalfFloat) {
        Frame clamped = frame;
        for (float& value : clamped.radiance) value = std::min(value, 65504.0f);
        EXPECT_FALSE(passes(clamped)) << "an fp16 clamp must fail";
    }
    Frame black = frame;
    const Brightest b = brightest(frame);
    for (int i = 0; i < 3; ++i) black.radiance[black.at(b.x, b.y) + static_cast<std::size_t>(i)] = 0.0f;
    EXPECT_FALSE(passes(black)) << "a black brightest pixel must fail";
    Frame nan = frame;
    nan.radiance[nan.at(b.x, b.y)] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(passes(nan)) << "a NaN must fail";
    Frame wrapped = frame;
    for (int i = 0; i < 3; ++i) wrapped.display[wrapped.at(b.x, b.y) + static_cast<std::size_t>(i)] = 12;
    const Saturation w = saturation(wrapped);
    EXPECT_TRUE(w.check.dark > 0 && w.brightestShown < 1.0f)
        << "a dark display where the radiance is huge must fail";
}

bool twinHolds(const Frame& frame) {
    const TwinComparison t = compareWithCpuTwin(frame, 1e-2);
    return t.nonFinite == 0 && t.negative == 0 && t.blackHoles == 0 && t.outliers == 0;
}

class StiffPhysicsGLTest : public GlTest {};

// 100 000 lux along (-0.3, -0.8, -0.5)/0.990. Floor (y = -0.45, albedo 0.5, roughness 0.8):
// E = 1e5 * 0.8 / 0.990 = 80 812 lux, Lambert 12 862. A white-ish Lambertian sphere (albedo 0.9)
// shows 1e5 * 0.9 / pi = 28 648 where it faces the sun (a visible point: the sun is behind the camera's
// right shoulder).
TEST_F(StiffPhysicsGLTest, Sun100000LuxReachesLambertAndSaturates) {
    const Frame frame = renderFile(stiff("sun-100000-lux.gltf"), WIDTH, HEIGHT);
    const float sunLux = 100000.0f;
    const float floorLux = sunLux * 0.8f / std::sqrt(0.98f);
    const Region floor =
        checkRegion(frame, 0.8f, 0.0f, [&](glm::vec3) { return lambertLowerBound(0.5f, floorLux); });
    std::cout << "floor: " << floor.pixels << " pixels, each >= " << lambertLowerBound(0.5f, floorLux)
              << ", lowest ratio " << floor.lowestRatio << ", brightest " << floor.brightest << "\n";
    EXPECT_GT(floor.pixels, 20000);
    EXPECT_EQ(floor.belowBound, 0) << floor.worst;

    // The spheres' pixels facing the sun within 8 degrees (cos >= 0.99) reach the full Lambert value.
    const float sphereBound = 0.99f * lambertLowerBound(0.9f, sunLux);
    for (const auto& [name, roughness] :
         {std::pair{"rough dielectric", 0.5f}, std::pair{"smooth dielectric", 0.0f}}) {
        const Region sphere = checkRegion(frame, roughness, 0.0f, [](glm::vec3) { return 0.0f; });
        std::cout << name << " sphere: brightest " << sphere.brightest << " >= " << sphereBound << "\n";
        EXPECT_GT(sphere.pixels, 3000) << name;
        EXPECT_GE(sphere.brightest, sphereBound) << name;
    }
    // The mirror (metal, roughness 0): its highlight is the sun through GGX's clamped lobe, peak
    // F V D E = 1 * 0.25 * 7.8e4 * 1e5 ~ 2e9; the pixel grid samples the 0.002 rad lobe in ~0.02 rad
    // steps, so the brightest pixel is at least D(0.01 rad) = 1.3e2 / D(0) of the peak: > 1e6.
    const Region mirror = checkRegion(frame, 0.0f, 1.0f, [](glm::vec3) { return 0.0f; });
    std::cout << "mirror sphere: brightest " << mirror.brightest << "\n";
    EXPECT_GT(mirror.pixels, 3000);
    EXPECT_GE(mirror.brightest, 1e6f);
    EXPECT_GE(brightest(frame).value, 1e6f);
    expectSaturatedWhereBright(frame, 50000);
    expectDoctoredFramesFail(frame, true, [&](const Frame& f) {
        return twinHolds(f) &&
               checkRegion(f, 0.8f, 0.0f, [&](glm::vec3) { return lambertLowerBound(0.5f, floorLux); })
                       .belowBound == 0 &&
               checkRegion(f, 0.0f, 1.0f, [](glm::vec3) { return 0.0f; }).brightest >= 1e6f;
    });
}

// 1e6 cd at (0, 0.05, 0), 5 cm above the floor (albedo 0.5, roughness 0.7): E = I h / d^3 at each floor
// point (d the distance to the light), 4e8 lux right below it, Lambert 6.4e7 there.
TEST_F(StiffPhysicsGLTest, Point1e6CdFollowsTheInverseSquareLawAndSaturates) {
    const Frame frame = renderFile(stiff("point-1e6-cd.gltf"), WIDTH, HEIGHT);
    const glm::vec3 light(0.0f, 0.05f, 0.0f);
    const float candela = 1e6f;
    const auto illuminance = [&](glm::vec3 p) {
        const float d = glm::length(light - p);
        return candela * (light.y - p.y) / (d * d * d);
    };
    const Region floor =
        checkRegion(frame, 0.7f, 0.0f, [&](glm::vec3 p) { return lambertLowerBound(0.5f, illuminance(p)); });
    const glm::vec3 hottest = frame.rgb(frame.position, floor.x, floor.y);
    std::cout << "floor: " << floor.pixels << " pixels, lowest ratio to the bound " << floor.lowestRatio
              << "; brightest " << floor.brightest << " at (" << floor.x << "," << floor.y << "), world "
              << hottest.x << " " << hottest.y << " " << hottest.z << ", E there " << illuminance(hottest)
              << " lux\n";
    EXPECT_GT(floor.pixels, 40000);
    EXPECT_EQ(floor.belowBound, 0) << floor.worst;
    // The brightest floor pixel is the one nearest the light's foot (within 2 cm: a pixel covers about
    // 1 x 2 cm of floor there), where E >= 1e6 * 0.05 / 0.0539^3 = 3.2e8 lux: L >= 4.8e7.
    EXPECT_LT(glm::length(glm::vec2(hottest.x, hottest.z)), 0.02f);
    EXPECT_GE(floor.brightest, lambertLowerBound(0.5f, 3.2e8f));
    EXPECT_GE(brightest(frame).value, lambertLowerBound(0.5f, 3.2e8f));
    expectSaturatedWhereBright(frame, 40000);
    expectDoctoredFramesFail(frame, true, [&](const Frame& f) {
        return twinHolds(f) && checkRegion(f, 0.7f, 0.0f, [&](glm::vec3 p) {
                                   return lambertLowerBound(0.5f, illuminance(p));
                               }).belowBound == 0;
    });
}

// Point lights of 5 cd at distance 0: one on the floor at the origin (under the ball, which rests
// there), one on the ball's top vertex (0, 1, 0); fill sun 0.5 lux along (0.2, -1, -0.3)/1.063.
//  - The floor (albedo 0.6, roughness 0.6): the light in its plane adds exactly 0 (N.L = 0: grazing,
//    as physics says for a light in the plane); the top light gives E = 5 * 1 / d^3, the sun 0.47 lux.
//  - The ball next to its top light: the 1 cm clamp (MIN_LIGHT_DISTANCE) bounds 1/d^2 by 1e4, so the
//    pixels there are bright and finite, never black or infinite.
TEST_F(StiffPhysicsGLTest, LightOnSurfaceLightsItsNeighbourhoodAndTheFloor) {
    const Frame frame = renderFile(stiff("light-on-surface.gltf"), WIDTH, HEIGHT);
    const glm::vec3 top(0.0f, 1.0f, 0.0f);
    const float sunOnFloor = 0.5f / std::sqrt(0.04f + 1.0f + 0.09f);
    const auto illuminance = [&](glm::vec3 p) {
        const float d = glm::length(top - p);
        return 5.0f * (top.y - p.y) / (d * d * d) + sunOnFloor;
    };
    const Region floor =
        checkRegion(frame, 0.6f, 0.0f, [&](glm::vec3 p) { return lambertLowerBound(0.6f, illuminance(p)); });
    std::cout << "floor: " << floor.pixels << " pixels, lowest ratio to the bound " << floor.lowestRatio
              << ", brightest " << floor.brightest << "\n";
    EXPECT_GT(floor.pixels, 30000);
    EXPECT_EQ(floor.belowBound, 0) << floor.worst;
    // The visible floor comes within 0.6 m of the ball's foot: E >= 5 / 1.166^3 + 0.47 = 3.6 lux there.
    EXPECT_GE(floor.brightest, lambertLowerBound(0.6f, 5.0f / std::pow(1.166f, 3.0f) + sunOnFloor));

    const Brightest b = brightest(frame);
    const glm::vec3 where = frame.rgb(frame.position, b.x, b.y);
    std::cout << "brightest " << b.value << " at (" << b.x << "," << b.y << "), " << glm::length(where - top)
              << " m from the top light\n";
    EXPECT_LT(glm::length(where - top), 0.05f) << "the brightest pixel must be next to the light on the ball";
    EXPECT_GE(b.value, 10.0f * floor.brightest);
    // Bounded by the clamp: E <= 5 cd / 0.01^2 m^2 = 5e4 lux, times a BRDF that is at most
    // V D <= 0.25 / (pi 0.3^4) ~ 10 per steradian at roughness 0.3.
    EXPECT_LE(b.value, 5e4f * 10.0f);
    expectSaturatedWhereBright(frame, 10);
    expectDoctoredFramesFail(frame, false, [&](const Frame& f) {
        const Brightest fb = brightest(f);
        return twinHolds(f) && fb.value <= 5e5f && glm::length(f.rgb(f.position, fb.x, fb.y) - top) < 0.05f;
    });
}

} // namespace
} // namespace nacre::test
