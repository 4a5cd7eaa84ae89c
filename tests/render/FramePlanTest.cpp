// The frame plan without a GL context (engine/render/FramePlan.h): for each combination of output,
// path, culling, lights and environment, which passes run in which order, which targets exist, and
// which frame-level variant defines the programs get; and that every pass reads only what an earlier
// pass of the same plan wrote.
#include "render/FramePlan.h"

#include "support/TestNames.h"

#include <algorithm>
#include <cctype>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace nacre::render {
namespace {

using Passes = std::vector<PassKind>;
constexpr PassKind G = PassKind::Geometry, U = PassKind::LightUpload, C = PassKind::LightCull,
                   L = PassKind::Lighting, A = PassKind::Aov, V = PassKind::LightVolumes,
                   R = PassKind::Resolve, F = PassKind::Forward, B = PassKind::Background,
                   D = PassKind::DrawUpload, N = PassKind::Unlit, P = PassKind::PostAa;

SceneFeatures withDrawData() {
    SceneFeatures features;
    features.drawData = true; // skinned, morphed or instanced drawables
    return features;
}
SceneFeatures withUnlitLines() {
    SceneFeatures features;
    features.unlitPrimitives = true;
    return features;
}

LightSummary pointLights(std::size_t count) {
    LightSummary lights;
    lights.count = lights.local = count;
    lights.point = count > 0;
    return lights;
}
LightSummary oneDirectional() {
    LightSummary lights;
    lights.count = 1;
    lights.directional = true;
    return lights;
}

// As variantName writes them: a value of "1" is the bare name (FIXED_LIGHT_COUNT=1 reads FIXED_LIGHT_COUNT).
std::vector<std::string> names(const std::vector<gl::ShaderDefine>& defines) {
    std::vector<std::string> result;
    for (const auto& define : defines)
        result.push_back(define.value == "1" ? define.name : define.name + "=" + define.value);
    return result;
}

struct PlanCase {
    const char* name;
    Output output;
    RenderPath path;
    LightCulling culling;
    LightSummary lights;
    bool environment;
    Passes passes;
    std::uint32_t targets;
    LightingMode lighting;
    const char* culledName;
    Aov aov = Aov::Position;
    bool keepRadiance = false;
    SceneFeatures features = {};
    PostAa postAa = PostAa::None;
};

constexpr std::uint32_t GB = TARGET_DEPTH | TARGET_SURFACE;

// One row a case, read across (the table is left as written by clang-format).
// clang-format off
const PlanCase CASES[] = {
    // name                                      output             path                  culling                 lights             env    passes               targets                                                                      lighting                  culled
    {"display, one light",                       Output::Display,   RenderPath::Deferred, LightCulling::Auto,    oneDirectional(),  false, {G, U, L},           GB | TARGET_DISPLAY,                                                         LightingMode::Unculled,   "none"},
    {"display with a background",                Output::Display,   RenderPath::Deferred, LightCulling::Auto,    oneDirectional(),  true,  {G, U, L, B},        GB | TARGET_DISPLAY,                                                         LightingMode::Unculled,   "none"},
    {"radiance, one light",                      Output::Radiance,  RenderPath::Deferred, LightCulling::Auto,    oneDirectional(),  false, {G, U, L},           GB | TARGET_RADIANCE,                                                        LightingMode::Unculled,   "none"},
    {"auto culls from 8 local lights",           Output::Display,   RenderPath::Deferred, LightCulling::Auto,    pointLights(8),    false, {G, U, C, L},        GB | TARGET_DISPLAY,                                                         LightingMode::Tiled,      "tiled"},
    {"auto leaves 7 unculled",                   Output::Display,   RenderPath::Deferred, LightCulling::Auto,    pointLights(7),    false, {G, U, L},           GB | TARGET_DISPLAY,                                                         LightingMode::Unculled,   "none"},
    {"tiled needs a local light",                Output::Display,   RenderPath::Deferred, LightCulling::Tiled,   oneDirectional(),  false, {G, U, L},           GB | TARGET_DISPLAY,                                                         LightingMode::Unculled,   "none"},
    {"tiled asked for",                          Output::Display,   RenderPath::Deferred, LightCulling::Tiled,   pointLights(1),    false, {G, U, C, L},        GB | TARGET_DISPLAY,                                                         LightingMode::Tiled,      "tiled"},
    {"none asked for",                           Output::Display,   RenderPath::Deferred, LightCulling::None,    pointLights(64),   false, {G, U, L},           GB | TARGET_DISPLAY,                                                         LightingMode::Unculled,   "none"},
    {"volumes, display",                         Output::Display,   RenderPath::Deferred, LightCulling::Volumes, pointLights(4),    true,  {G, U, L, B, V, R}, GB | TARGET_STENCIL | TARGET_DISPLAY | TARGET_RADIANCE,                       LightingMode::Volumes,    "volumes"},
    {"volumes, radiance: no resolve",            Output::Radiance,  RenderPath::Deferred, LightCulling::Volumes, pointLights(4),    false, {G, U, L, V},        GB | TARGET_STENCIL | TARGET_RADIANCE,                                        LightingMode::Volumes,    "volumes"},
    {"aov: no lighting",                         Output::AovImage,  RenderPath::Deferred, LightCulling::Auto,    pointLights(64),   true,  {G, A},              GB | TARGET_AOV,                                                             LightingMode::None,       "none", Aov::Normal},
    {"aov through forward is deferred",          Output::AovImage,  RenderPath::Forward,  LightCulling::Auto,    oneDirectional(),  false, {G, A},              GB | TARGET_AOV,                                                             LightingMode::None,       "none", Aov::Depth},
    {"aov light-count, tiled",                   Output::AovImage,  RenderPath::Deferred, LightCulling::Auto,    pointLights(64),   true,  {G, U, C, L},        GB | TARGET_AOV,                                                             LightingMode::LightCount, "tiled", Aov::LightCount},
    {"aov light-count, volumes asked: unculled", Output::AovImage,  RenderPath::Deferred, LightCulling::Volumes, pointLights(4),    false, {G, U, L},           GB | TARGET_AOV,                                                             LightingMode::LightCount, "none", Aov::LightCount},
    {"forward, display",                         Output::Display,   RenderPath::Forward,  LightCulling::Auto,    pointLights(64),   false, {U, F},              TARGET_DEPTH | TARGET_DISPLAY,                                               LightingMode::Unculled,   "none"},
    {"forward with a background",                Output::Radiance,  RenderPath::Forward,  LightCulling::Auto,    oneDirectional(),  true,  {U, F, B},           TARGET_DEPTH | TARGET_RADIANCE,                                              LightingMode::Unculled,   "none"},
    {"display keeping radiance",                 Output::Display,   RenderPath::Deferred, LightCulling::Auto,    oneDirectional(),  false, {G, U, L},           GB | TARGET_DISPLAY | TARGET_RADIANCE,                                       LightingMode::Unculled,   "none", Aov::Position, true},
    {"forward display keeping radiance",         Output::Display,   RenderPath::Forward,  LightCulling::Auto,    oneDirectional(),  true,  {U, F, B},           TARGET_DEPTH | TARGET_DISPLAY | TARGET_RADIANCE,                             LightingMode::Unculled,   "none", Aov::Position, true},
    {"radiance ignores keepRadiance",            Output::Radiance,  RenderPath::Deferred, LightCulling::Auto,    oneDirectional(),  false, {G, U, L},           GB | TARGET_RADIANCE,                                                        LightingMode::Unculled,   "none", Aov::Position, true},
    {"skinned: draw data first",                 Output::Display,   RenderPath::Deferred, LightCulling::Auto,    oneDirectional(),  false, {D, G, U, L},        GB | TARGET_DISPLAY,                                                         LightingMode::Unculled,   "none", Aov::Position, false, withDrawData()},
    {"skinned, forward",                         Output::Display,   RenderPath::Forward,  LightCulling::Auto,    oneDirectional(),  false, {D, U, F},           TARGET_DEPTH | TARGET_DISPLAY,                                               LightingMode::Unculled,   "none", Aov::Position, false, withDrawData()},
    {"skinned aov",                              Output::AovImage,  RenderPath::Deferred, LightCulling::Auto,    oneDirectional(),  false, {D, G, A},           GB | TARGET_AOV,                                                             LightingMode::None,       "none", Aov::Position, false, withDrawData()},
    {"unlit lines last",                         Output::Display,   RenderPath::Deferred, LightCulling::Auto,    oneDirectional(),  true,  {G, U, L, B, N},     GB | TARGET_DISPLAY,                                                         LightingMode::Unculled,   "none", Aov::Position, false, withUnlitLines()},
    {"unlit lines keeping radiance",             Output::Display,   RenderPath::Deferred, LightCulling::Auto,    oneDirectional(),  false, {G, U, L, N},        GB | TARGET_DISPLAY | TARGET_RADIANCE,                                       LightingMode::Unculled,   "none", Aov::Position, true, withUnlitLines()},
    {"unlit lines before the resolve",           Output::Display,   RenderPath::Deferred, LightCulling::Volumes, pointLights(4),    false, {G, U, L, V, N, R},  GB | TARGET_STENCIL | TARGET_DISPLAY | TARGET_RADIANCE,                       LightingMode::Volumes,    "volumes", Aov::Position, false, withUnlitLines()},
    {"unlit lines, forward radiance",            Output::Radiance,  RenderPath::Forward,  LightCulling::Auto,    oneDirectional(),  false, {U, F, N},           TARGET_DEPTH | TARGET_RADIANCE,                                              LightingMode::Unculled,   "none", Aov::Position, false, withUnlitLines()},
    {"aov leaves unlit lines out",               Output::AovImage,  RenderPath::Deferred, LightCulling::Auto,    oneDirectional(),  false, {G, A},              GB | TARGET_AOV,                                                             LightingMode::None,       "none", Aov::Normal, false, withUnlitLines()},
    {"fxaa last",                                Output::Display,   RenderPath::Deferred, LightCulling::Auto,    oneDirectional(),  true,  {G, U, L, B, P},     GB | TARGET_DISPLAY | TARGET_POST_DISPLAY,                                   LightingMode::Unculled,   "none", Aov::Position, false, {}, PostAa::Fxaa},
    {"fxaa after the resolve",                   Output::Display,   RenderPath::Deferred, LightCulling::Volumes, pointLights(4),    false, {G, U, L, V, R, P},  GB | TARGET_STENCIL | TARGET_DISPLAY | TARGET_RADIANCE | TARGET_POST_DISPLAY, LightingMode::Volumes,    "volumes", Aov::Position, false, {}, PostAa::Fxaa},
    {"fxaa after unlit lines",                   Output::Display,   RenderPath::Deferred, LightCulling::Auto,    oneDirectional(),  false, {G, U, L, N, P},     GB | TARGET_DISPLAY | TARGET_POST_DISPLAY,                                   LightingMode::Unculled,   "none", Aov::Position, false, withUnlitLines(), PostAa::Fxaa},
    {"fxaa, forward",                            Output::Display,   RenderPath::Forward,  LightCulling::Auto,    pointLights(64),   false, {U, F, P},           TARGET_DEPTH | TARGET_DISPLAY | TARGET_POST_DISPLAY,                         LightingMode::Unculled,   "none", Aov::Position, false, {}, PostAa::Fxaa},
    {"radiance ignores fxaa",                    Output::Radiance,  RenderPath::Deferred, LightCulling::Auto,    oneDirectional(),  false, {G, U, L},           GB | TARGET_RADIANCE,                                                        LightingMode::Unculled,   "none", Aov::Position, false, {}, PostAa::Fxaa},
    {"aov ignores fxaa",                         Output::AovImage,  RenderPath::Deferred, LightCulling::Auto,    oneDirectional(),  false, {G, A},              GB | TARGET_AOV,                                                             LightingMode::None,       "none", Aov::Normal, false, {}, PostAa::Fxaa},
};
// clang-format on

FramePlanInputs inputsOf(const PlanCase& c) {
    FramePlanInputs in;
    in.settings.output = c.output;
    in.settings.path = c.path;
    in.settings.lightCulling = c.culling;
    in.settings.aov = c.aov;
    in.settings.keepRadiance = c.keepRadiance;
    in.lights = c.lights;
    in.fullScreenLights = LightSummary{};
    in.volumeLights = c.lights;
    in.features = c.features;
    in.settings.postAa = c.postAa;
    if (c.environment) in.environment = EnvironmentSummary{true, false, 2};
    return in;
}

class FramePlanTable : public testing::TestWithParam<PlanCase> {};

TEST_P(FramePlanTable, PassesTargetsAndMode) {
    const PlanCase& c = GetParam();
    const FramePlan plan = planFrame(inputsOf(c));
    EXPECT_EQ(plan.passes, c.passes);
    EXPECT_EQ(plan.targets, c.targets);
    EXPECT_EQ(plan.lighting, c.lighting);
    EXPECT_STREQ(plan.lightCullingName(), c.culledName);
    EXPECT_EQ(plan.keepRadiance, c.keepRadiance && c.output == Output::Display);
}

TEST_P(FramePlanTable, EveryPassReadsWhatAnEarlierPassWrote) {
    const FramePlan plan = planFrame(inputsOf(GetParam()));
    std::uint32_t written = 0;
    for (const PassKind kind : plan.passes) {
        const PassIo io = passIo(kind, plan);
        EXPECT_EQ(io.reads & ~written, 0u) << passKindName(kind) << " reads what no earlier pass wrote";
        EXPECT_EQ(io.writes & ~plan.targets & ~(RESOURCE_LIGHTS | RESOURCE_TILE_LISTS | RESOURCE_DRAW_DATA),
                  0u)
            << passKindName(kind) << " writes a target the plan does not allocate";
        written |= io.writes;
    }
    // The output the frame is read back from was written.
    const std::uint32_t output = plan.output == Output::Display    ? TARGET_DISPLAY
                                 : plan.output == Output::AovImage ? TARGET_AOV
                                                                   : TARGET_RADIANCE;
    EXPECT_NE(written & output, 0u);
    if (plan.keepRadiance) {
        EXPECT_NE(written & TARGET_RADIANCE, 0u);
    }
}

INSTANTIATE_TEST_SUITE_P(Combinations, FramePlanTable, testing::ValuesIn(CASES),
                         [](const testing::TestParamInfo<PlanCase>& row) {
                             return nacre::test::testNameOf(row.param.name);
                         });

// FrameSettings::sampleSum: the frames of a supersampled image that add themselves to the sum (the
// deferred lit display and radiance frames whose pixels the lighting and background passes write once)
// and those that write their own target for render::SampleAccumulator to add.
struct SampleSumCase {
    const char* name;
    Output output;
    RenderPath path;
    LightCulling culling;
    SampleSum sampleSum;
    bool environment;
    bool keepRadiance;
    SceneFeatures features;
    bool sums;
};

// clang-format off
const SampleSumCase SAMPLE_SUM_CASES[] = {
    // name                               output             path                  culling                 sum               env    keep   features           sums
    {"display, first sample",             Output::Display,   RenderPath::Deferred, LightCulling::Auto,    SampleSum::First, false, false, {},                true},
    {"radiance, next sample",             Output::Radiance,  RenderPath::Deferred, LightCulling::Auto,    SampleSum::Add,   false, false, {},                true},
    {"display with a background",         Output::Display,   RenderPath::Deferred, LightCulling::Tiled,   SampleSum::Add,   true,  false, {},                true},
    {"not asked",                         Output::Display,   RenderPath::Deferred, LightCulling::Auto,    SampleSum::None,  false, false, {},                false},
    {"forward draws over itself",         Output::Display,   RenderPath::Forward,  LightCulling::Auto,    SampleSum::First, false, false, {},                false},
    {"volumes add to the radiance",       Output::Display,   RenderPath::Deferred, LightCulling::Volumes, SampleSum::Add,   false, false, {},                false},
    {"unlit lines draw over the lighting",Output::Display,   RenderPath::Deferred, LightCulling::Auto,    SampleSum::Add,   false, false, withUnlitLines(),  false},
    {"kept radiance",                     Output::Display,   RenderPath::Deferred, LightCulling::Auto,    SampleSum::First, false, true,  {},                false},
    {"aov frames",                        Output::AovImage,  RenderPath::Deferred, LightCulling::Auto,    SampleSum::First, false, false, {},                false},
};
// clang-format on

class SampleSumTable : public testing::TestWithParam<SampleSumCase> {};

TEST_P(SampleSumTable, SumsWhereNothingDrawsOverTheLighting) {
    const SampleSumCase& c = GetParam();
    FramePlanInputs in;
    in.settings.output = c.output;
    in.settings.path = c.path;
    in.settings.lightCulling = c.culling;
    in.settings.aov = Aov::Albedo;
    in.settings.keepRadiance = c.keepRadiance;
    in.settings.sampleSum = c.sampleSum;
    in.lights = pointLights(4);
    in.volumeLights = in.lights;
    in.features = c.features;
    if (c.environment) in.environment = EnvironmentSummary{true, false, 2};
    const FramePlan plan = planFrame(in);
    EXPECT_EQ(plan.sumsSamples, c.sums);
    EXPECT_EQ(plan.clearsSampleSum, c.sums && c.sampleSum == SampleSum::First);
    EXPECT_EQ(plan.hasTarget(TARGET_SAMPLE_SUM), c.sums);
    // A summed frame is one sample of an anti-aliased image: FXAA asked for is not run on it.
    in.settings.postAa = PostAa::Fxaa;
    EXPECT_EQ(planFrame(in).has(PassKind::PostAa), !c.sums && c.output == Output::Display);
    const std::uint32_t own = c.output == Output::Display    ? TARGET_DISPLAY
                              : c.output == Output::AovImage ? TARGET_AOV
                                                             : TARGET_RADIANCE;
    EXPECT_EQ(plan.hasTarget(static_cast<TargetBit>(own)), !c.sums); // the sum replaces the output
    // Every pass that writes the output writes the sum instead.
    for (const PassKind kind : plan.passes) {
        const PassIo io = passIo(kind, plan);
        if (c.sums) {
            EXPECT_EQ(io.writes & own, 0u) << passKindName(kind);
        }
        if (kind == PassKind::Lighting) {
            EXPECT_EQ((io.writes & TARGET_SAMPLE_SUM) != 0, c.sums);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Frames, SampleSumTable, testing::ValuesIn(SAMPLE_SUM_CASES),
                         [](const testing::TestParamInfo<SampleSumCase>& row) {
                             return nacre::test::testNameOf(row.param.name);
                         });

TEST(FramePlan, LightingDefinesInTheirOrder) {
    FramePlanInputs in;
    in.settings.tonemap = Tonemap::Aces;
    in.features.emission = true;
    in.lights = pointLights(3);
    in.lights.classic = true;
    in.environment = EnvironmentSummary{true, true, 2};
    in.shFlatInputs = true;
    const FramePlan plan = planFrame(in);
    EXPECT_EQ(names(plan.lightingDefines),
              (std::vector<std::string>{"HAS_EMISSION_TARGET", "OUTPUT_DISPLAY", "DISPLAY_ACES",
                                        "HAS_ENVIRONMENT", "ENV_SPECULAR_SH", "SH_ORDER=2", "SH_FLAT_INPUTS",
                                        "HAS_POINT", "HAS_CLASSIC", "FIXED_LIGHT_COUNT=3"}));
    // The lighting pass shades covered pixels only: the background pass after it draws the environment.
    EXPECT_EQ(plan.passes.back(), PassKind::Background);
    EXPECT_EQ(names(plan.backgroundDefines),
              (std::vector<std::string>{"HAS_ENVIRONMENT", "ENV_BACKGROUND", "ENV_SPECULAR_SH", "SH_ORDER=2",
                                        "OUTPUT_DISPLAY", "DISPLAY_ACES"}));
}

// The ids target exists only in a frame that reads it: --aov node or material, or kept ids; then the
// geometry pass writes it (WRITE_IDS) and the AOV pass reads it (HAS_IDS_TARGET).
TEST(FramePlan, IdsTargetOnlyWhereAnIdIsRead) {
    FramePlanInputs in;
    in.lights = oneDirectional();
    in.settings.output = Output::AovImage;
    for (const Aov aov : {Aov::Node, Aov::Material}) {
        in.settings.aov = aov;
        const FramePlan plan = planFrame(in);
        EXPECT_TRUE(plan.hasTarget(TARGET_IDS));
        EXPECT_EQ(names(plan.geometryDefines), std::vector<std::string>{"WRITE_IDS"});
        EXPECT_EQ(names(plan.aovDefines), std::vector<std::string>{"HAS_IDS_TARGET"});
        EXPECT_NE(passIo(PassKind::Geometry, plan).writes & TARGET_IDS, 0u);
        EXPECT_NE(passIo(PassKind::Aov, plan).reads & TARGET_IDS, 0u);
    }
    in.settings.aov = Aov::Depth;
    const FramePlan depth = planFrame(in);
    EXPECT_FALSE(depth.hasTarget(TARGET_IDS));
    EXPECT_TRUE(depth.geometryDefines.empty());
    EXPECT_TRUE(depth.aovDefines.empty());
}

// A deferred display frame keeping AOVs allocates the AOV target (and ids for node or material) and
// runs no AOV pass of its own; an AOV frame keeps others beside its own; the forward path keeps none;
// light-count is never kept.
TEST(FramePlan, KeptAovs) {
    FramePlanInputs in;
    in.lights = oneDirectional();
    in.settings.keptAovs = aovBit(Aov::Depth) | aovBit(Aov::Node) | aovBit(Aov::LightCount);
    const FramePlan plan = planFrame(in);
    EXPECT_EQ(plan.passes, (Passes{G, U, L}));
    EXPECT_EQ(plan.targets, GB | TARGET_DISPLAY | TARGET_AOV | TARGET_IDS);
    EXPECT_EQ(plan.keptAovs, aovBit(Aov::Depth) | aovBit(Aov::Node));
    EXPECT_EQ(names(plan.geometryDefines), std::vector<std::string>{"WRITE_IDS"});

    in.settings.keptAovs = aovBit(Aov::Depth);
    const FramePlan depthOnly = planFrame(in);
    EXPECT_EQ(depthOnly.targets, GB | TARGET_DISPLAY | TARGET_AOV);
    EXPECT_TRUE(depthOnly.geometryDefines.empty());

    in.settings.output = Output::AovImage;
    in.settings.aov = Aov::Depth;
    in.settings.keptAovs = aovBit(Aov::Material);
    const FramePlan aovFrame = planFrame(in);
    EXPECT_EQ(aovFrame.passes, (Passes{G, A}));
    EXPECT_EQ(aovFrame.targets, GB | TARGET_AOV | TARGET_IDS);
    EXPECT_EQ(aovFrame.keptAovs, aovBit(Aov::Material));
    EXPECT_EQ(names(aovFrame.aovDefines), std::vector<std::string>{"HAS_IDS_TARGET"});

    in.settings.output = Output::Display;
    in.settings.path = RenderPath::Forward;
    const FramePlan forward = planFrame(in);
    EXPECT_EQ(forward.keptAovs, 0u);
    EXPECT_EQ(forward.targets & (TARGET_AOV | TARGET_IDS), 0u);
}

TEST(FramePlan, ShFlatInputsOnlyUpToOrderTwoAndWhereTheGlHasRoom) {
    FramePlanInputs in;
    in.lights = oneDirectional();
    in.environment = EnvironmentSummary{false, false, 4};
    in.shFlatInputs = true;
    EXPECT_EQ(names(planFrame(in).lightingDefines),
              (std::vector<std::string>{"OUTPUT_DISPLAY", "DISPLAY_PBR_NEUTRAL", "HAS_ENVIRONMENT",
                                        "SH_ORDER=4", "HAS_DIRECTIONAL", "FIXED_LIGHT_COUNT"}));
    in.environment->shOrder = 2;
    in.shFlatInputs = false;
    const auto defines = names(planFrame(in).lightingDefines);
    EXPECT_EQ(std::count(defines.begin(), defines.end(), "SH_FLAT_INPUTS"), 0);
}

TEST(FramePlan, TiledLoopHasNoFixedCountAndManyLightsNone) {
    FramePlanInputs in;
    in.lights = pointLights(64);
    const auto tiled = names(planFrame(in).lightingDefines);
    EXPECT_NE(std::find(tiled.begin(), tiled.end(), "TILED_CULLING"), tiled.end());
    EXPECT_EQ(std::find_if(tiled.begin(), tiled.end(),
                           [](const std::string& d) { return d.rfind("FIXED", 0) == 0; }),
              tiled.end());
    in.settings.lightCulling = LightCulling::None;
    const auto unculled = names(planFrame(in).lightingDefines);
    EXPECT_EQ(std::find_if(unculled.begin(), unculled.end(),
                           [](const std::string& d) { return d.rfind("FIXED", 0) == 0; }),
              unculled.end()); // 64 lights: more than MAX_FIXED_LIGHT_COUNT
    // Above MAX_CULLED_LIGHTS lights the frame is shaded unculled, even when tiling is asked for.
    in.settings.lightCulling = LightCulling::Tiled;
    in.lights = pointLights(static_cast<std::size_t>(shading::MAX_CULLED_LIGHTS) + 1);
    EXPECT_EQ(planFrame(in).lighting, LightingMode::Unculled);
}

TEST(FramePlan, LightCountHasNoEnvironmentAndNoDisplay) {
    FramePlanInputs in;
    in.settings.output = Output::AovImage;
    in.settings.aov = Aov::LightCount;
    in.lights = pointLights(2);
    in.environment = EnvironmentSummary{true, false, 2};
    EXPECT_EQ(names(planFrame(in).lightingDefines),
              (std::vector<std::string>{"HAS_POINT", "FIXED_LIGHT_COUNT=2", "LIGHT_COUNT"}));
}

// Specular anti-aliasing widens the roughness where the surfaces are drawn: every geometry and forward
// program of a frame, AOV frames included (the roughness AOV is the one the surfaces are shaded with),
// unless it is off.
TEST(FramePlan, SpecularAaInEveryGeometryProgram) {
    for (const bool on : {true, false})
        for (const Output output : {Output::Display, Output::Radiance, Output::AovImage})
            for (const RenderPath path : {RenderPath::Deferred, RenderPath::Forward}) {
                FramePlanInputs in;
                in.lights = oneDirectional();
                in.settings.output = output;
                in.settings.path = path;
                in.settings.aov = Aov::Roughness;
                in.settings.specularAa = on;
                const FramePlan plan = planFrame(in);
                const auto& defines =
                    plan.path == RenderPath::Forward ? plan.forwardDefines : plan.geometryDefines;
                const std::vector<std::string> all = names(defines);
                EXPECT_EQ(std::count(all.begin(), all.end(), "SPECULAR_AA"), on ? 1 : 0)
                    << on << " " << static_cast<int>(output) << " " << static_cast<int>(path);
            }
}

TEST(FramePlan, ForwardDefinesLeaveTheBackgroundToItsPass) {
    FramePlanInputs in;
    in.settings.path = RenderPath::Forward;
    in.lights = pointLights(2);
    in.environment = EnvironmentSummary{true, false, 3};
    const FramePlan plan = planFrame(in);
    EXPECT_EQ(names(plan.forwardDefines),
              (std::vector<std::string>{"FORWARD", "OUTPUT_DISPLAY", "DISPLAY_PBR_NEUTRAL", "HAS_POINT",
                                        "FIXED_LIGHT_COUNT=2", "HAS_ENVIRONMENT", "SH_ORDER=3"}));
    EXPECT_EQ(names(plan.backgroundDefines),
              (std::vector<std::string>{"HAS_ENVIRONMENT", "ENV_BACKGROUND", "SH_ORDER=3", "OUTPUT_DISPLAY",
                                        "DISPLAY_PBR_NEUTRAL"}));
    // Without a background, no background pass.
    in.environment->background = false;
    EXPECT_FALSE(planFrame(in).has(PassKind::Background));
}

TEST(FramePlan, VolumesShadeTheFullScreenLightsThenTheVolumeLights) {
    FramePlanInputs in;
    in.settings.lightCulling = LightCulling::Volumes;
    in.features.specularTarget = true;
    in.lights.count = 3;
    in.fullScreenLights = oneDirectional();
    in.volumeLights.count = in.volumeLights.local = 2;
    in.volumeLights.spot = in.volumeLights.classic = true;
    const FramePlan plan = planFrame(in);
    EXPECT_TRUE(plan.uploadsFullScreenLightsOnly);
    EXPECT_EQ(names(plan.lightingDefines),
              (std::vector<std::string>{"HAS_SPECULAR_TARGET", "HAS_DIRECTIONAL", "FIXED_LIGHT_COUNT"}));
    EXPECT_EQ(names(plan.volumeDefines),
              (std::vector<std::string>{"HAS_SPECULAR_TARGET", "HAS_SPOT", "HAS_CLASSIC"}));
    EXPECT_EQ(names(plan.resolveDefines),
              (std::vector<std::string>{"OUTPUT_DISPLAY", "DISPLAY_PBR_NEUTRAL"}));
}

TEST(FramePlan, OptionalTargetsOnlyForTheSceneThatNeedsThem) {
    FramePlanInputs in;
    in.lights = oneDirectional();
    EXPECT_FALSE(planFrame(in).hasTarget(TARGET_SPECULAR));
    EXPECT_FALSE(planFrame(in).hasTarget(TARGET_EMISSION));
    EXPECT_FALSE(planFrame(in).hasTarget(TARGET_COAT));
    in.features.specularTarget = in.features.emission = true;
    EXPECT_TRUE(planFrame(in).hasTarget(TARGET_SPECULAR));
    EXPECT_TRUE(planFrame(in).hasTarget(TARGET_EMISSION));
    EXPECT_FALSE(planFrame(in).hasTarget(TARGET_COAT));
    EXPECT_TRUE(std::ranges::none_of(planFrame(in).lightingDefines,
                                     [](const gl::ShaderDefine& d) { return d.name == "HAS_COAT_TARGET"; }));
    in.features.coatTarget = true; // KHR_materials_clearcoat: the coat target and the lighting variant
    EXPECT_TRUE(planFrame(in).hasTarget(TARGET_COAT));
    EXPECT_TRUE(std::ranges::any_of(planFrame(in).lightingDefines,
                                    [](const gl::ShaderDefine& d) { return d.name == "HAS_COAT_TARGET"; }));
    EXPECT_FALSE(planFrame(in).hasTarget(TARGET_SHEEN));
    in.features.sheenTarget = true; // KHR_materials_sheen: the sheen target and the lighting variant
    EXPECT_TRUE(planFrame(in).hasTarget(TARGET_SHEEN));
    EXPECT_TRUE(std::ranges::any_of(planFrame(in).lightingDefines,
                                    [](const gl::ShaderDefine& d) { return d.name == "HAS_SHEEN_TARGET"; }));
    EXPECT_TRUE(passIo(PassKind::Geometry, planFrame(in)).writes & TARGET_SHEEN);
    EXPECT_TRUE(passIo(PassKind::Lighting, planFrame(in)).reads & TARGET_SHEEN);
    EXPECT_FALSE(planFrame(in).hasTarget(TARGET_ANISOTROPY));
    in.features.anisotropyTarget = true; // KHR_materials_anisotropy: its target and lighting variant
    EXPECT_TRUE(planFrame(in).hasTarget(TARGET_ANISOTROPY));
    EXPECT_TRUE(std::ranges::any_of(planFrame(in).lightingDefines, [](const gl::ShaderDefine& d) {
        return d.name == "HAS_ANISOTROPY_TARGET";
    }));
    EXPECT_FALSE(planFrame(in).hasTarget(TARGET_IRIDESCENCE));
    in.features.iridescenceTarget = true; // KHR_materials_iridescence: its target and lighting variant
    EXPECT_TRUE(planFrame(in).hasTarget(TARGET_IRIDESCENCE));
    EXPECT_TRUE(std::ranges::any_of(planFrame(in).lightingDefines, [](const gl::ShaderDefine& d) {
        return d.name == "HAS_IRIDESCENCE_TARGET";
    }));
    in.settings.path = RenderPath::Forward; // the forward path keeps no G-buffer target
    EXPECT_EQ(planFrame(in).targets, TARGET_DEPTH | TARGET_DISPLAY);
}

} // namespace
} // namespace nacre::render
