#include "render/FramePlan.h"

#include "shading/Constants.h"

#include <algorithm>
#include <string>

namespace nacre::render {
namespace {

void addIf(std::vector<gl::ShaderDefine>& defines, bool condition, const char* name) {
    if (condition) defines.push_back({name});
}

void append(std::vector<gl::ShaderDefine>& defines, const std::vector<gl::ShaderDefine>& more) {
    defines.insert(defines.end(), more.begin(), more.end());
}

// FIXED_LIGHT_COUNT = n for an unculled loop over at most MAX_FIXED_LIGHT_COUNT lights
// (shaders/include/constants.glsl says why).
void addFixedLightCount(std::vector<gl::ShaderDefine>& defines, bool tiled, std::size_t lightCount) {
    if (!tiled && lightCount <= static_cast<std::size_t>(shading::MAX_FIXED_LIGHT_COUNT))
        defines.push_back({"FIXED_LIGHT_COUNT", std::to_string(lightCount)});
}

// Tiled culling (docs/lights.md): asked for, or chosen by Auto from AUTO_TILED_CULLING_MIN_LIGHTS local
// lights; never above MAX_CULLED_LIGHTS lights, and pointless without a local light.
bool choosesTiledCulling(const FrameSettings& settings, const LightSummary& lights) {
    return lights.count <= static_cast<std::size_t>(shading::MAX_CULLED_LIGHTS) && lights.local > 0 &&
           (settings.lightCulling == LightCulling::Tiled ||
            (settings.lightCulling == LightCulling::Auto && lights.local >= AUTO_TILED_CULLING_MIN_LIGHTS));
}

// The G-buffer's targets for this scene (the optional ones only where a material needs them).
std::uint32_t gbufferTargets(const SceneFeatures& features) {
    return TARGET_DEPTH | TARGET_SURFACE | (features.specularTarget ? TARGET_SPECULAR : 0u) |
           (features.emission ? TARGET_EMISSION : 0u) | (features.coatTarget ? TARGET_COAT : 0u) |
           (features.sheenTarget ? TARGET_SHEEN : 0u) | (features.anisotropyTarget ? TARGET_ANISOTROPY : 0u) |
           (features.iridescenceTarget ? TARGET_IRIDESCENCE : 0u);
}

// lighting.frag's defines: the G-buffer's optional targets, the display transform, the environment,
// the light types, the culling and the loop's count, in this order (the order names the variant).
std::vector<gl::ShaderDefine> lightingDefinesFor(const FramePlanInputs& in, const LightSummary& lights,
                                                 bool toDisplay, bool environment, bool tiled,
                                                 bool lightCount, bool keepRadiance) {
    std::vector<gl::ShaderDefine> defines;
    addIf(defines, in.features.specularTarget, "HAS_SPECULAR_TARGET");
    addIf(defines, in.features.emission, "HAS_EMISSION_TARGET");
    addIf(defines, in.features.coatTarget, "HAS_COAT_TARGET");
    addIf(defines, in.features.sheenTarget, "HAS_SHEEN_TARGET");
    addIf(defines, in.features.anisotropyTarget, "HAS_ANISOTROPY_TARGET");
    addIf(defines, in.features.iridescenceTarget, "HAS_IRIDESCENCE_TARGET");
    if (toDisplay) append(defines, displayDefines(in.settings.tonemap));
    addIf(defines, keepRadiance, "KEEP_RADIANCE");
    if (environment) {
        append(defines, environmentDefines(*in.environment, false)); // the Background pass draws it
        // Up to order 2 the nine coefficients come from screen_pass.vert as flat inputs, where they fit.
        addIf(defines, in.shFlatInputs && in.environment->shOrder <= 2, "SH_FLAT_INPUTS");
    }
    append(defines, lightTypeDefines(lights));
    addIf(defines, tiled, "TILED_CULLING");
    addFixedLightCount(defines, tiled, lights.count);
    addIf(defines, lightCount, "LIGHT_COUNT");
    return defines;
}

} // namespace

const char* passKindName(PassKind kind) {
    static const char* const names[PASS_KIND_COUNT] = {"Geometry",   "LightUpload",  "LightCull", "Lighting",
                                                       "Aov",        "LightVolumes", "Resolve",   "Forward",
                                                       "Background", "DrawUpload",   "Unlit",     "PostAa"};
    return names[static_cast<int>(kind)];
}

std::vector<gl::ShaderDefine> displayDefines(Tonemap tonemap) {
    std::vector<gl::ShaderDefine> defines = {{"OUTPUT_DISPLAY"}};
    addIf(defines, tonemap == Tonemap::PbrNeutral, "DISPLAY_PBR_NEUTRAL");
    addIf(defines, tonemap == Tonemap::Aces, "DISPLAY_ACES");
    return defines;
}

std::vector<gl::ShaderDefine> lightTypeDefines(const LightSummary& lights) {
    std::vector<gl::ShaderDefine> defines;
    addIf(defines, lights.directional, "HAS_DIRECTIONAL");
    addIf(defines, lights.point, "HAS_POINT");
    addIf(defines, lights.spot, "HAS_SPOT");
    addIf(defines, lights.classic, "HAS_CLASSIC");
    return defines;
}

std::vector<gl::ShaderDefine> environmentDefines(const EnvironmentSummary& environment,
                                                 bool drawsBackground) {
    std::vector<gl::ShaderDefine> defines = {{"HAS_ENVIRONMENT"}};
    addIf(defines, drawsBackground && environment.background, "ENV_BACKGROUND");
    addIf(defines, environment.specularFromSh, "ENV_SPECULAR_SH");
    // The order compiled in: sh.glsl's loops unroll.
    defines.push_back({"SH_ORDER", std::to_string(environment.shOrder)});
    return defines;
}

bool FramePlan::has(PassKind kind) const {
    return std::find(passes.begin(), passes.end(), kind) != passes.end();
}

const char* FramePlan::lightCullingName() const {
    if (lighting == LightingMode::Volumes) return "volumes";
    return has(PassKind::LightCull) ? "tiled" : "none";
}

namespace {
// aov.frag's defines: the optional targets it may read.
std::vector<gl::ShaderDefine> aovDefinesFor(const SceneFeatures& features, bool ids) {
    std::vector<gl::ShaderDefine> defines;
    addIf(defines, features.emission, "HAS_EMISSION_TARGET");
    addIf(defines, features.coatTarget, "HAS_COAT_TARGET");
    addIf(defines, features.sheenTarget, "HAS_SHEEN_TARGET");
    addIf(defines, features.anisotropyTarget, "HAS_ANISOTROPY_TARGET");
    addIf(defines, features.iridescenceTarget, "HAS_IRIDESCENCE_TARGET");
    addIf(defines, ids, "HAS_IDS_TARGET");
    return defines;
}

// The environment's background, where no surface was drawn, after the pass that lit the surfaces (into
// its framebuffer: the display or radiance, or the volumes' radiance).
void addBackgroundPass(FramePlan& plan, const FramePlanInputs& in, bool toDisplay) {
    if (!in.environment || !in.environment->background) return;
    plan.passes.push_back(PassKind::Background);
    plan.backgroundDefines = environmentDefines(*in.environment, true);
    if (toDisplay) append(plan.backgroundDefines, displayDefines(in.settings.tonemap));
    addIf(plan.backgroundDefines, plan.keepRadiance, "KEEP_RADIANCE");
}

// The plan's passes and variants, MotionUpload aside (planFrame adds it).
FramePlan planWithoutMotion(const FramePlanInputs& in) {
    const FrameSettings& settings = in.settings;
    FramePlan plan;
    plan.output = settings.output;
    const bool aov = settings.output == Output::AovImage;
    const bool toDisplay = settings.output == Output::Display;
    // AOVs always come from the G-buffer, whatever the path.
    plan.path = aov ? RenderPath::Deferred : settings.path;
    plan.keepRadiance = toDisplay && settings.keepRadiance;
    const std::uint32_t output = toDisplay ? TARGET_DISPLAY : aov ? TARGET_AOV : TARGET_RADIANCE;
    const std::uint32_t kept = plan.keepRadiance ? TARGET_RADIANCE : 0u;

    if (plan.path == RenderPath::Forward) {
        // Depth and the output only; every light at every fragment; the environment's background drawn
        // after, where no surface is.
        plan.lighting = LightingMode::Unculled;
        plan.targets = TARGET_DEPTH | output | kept;
        plan.passes = {PassKind::LightUpload, PassKind::Forward};
        plan.forwardDefines = {{"FORWARD"}};
        addIf(plan.forwardDefines, settings.specularAa, "SPECULAR_AA");
        if (toDisplay) append(plan.forwardDefines, displayDefines(settings.tonemap));
        addIf(plan.forwardDefines, plan.keepRadiance, "KEEP_RADIANCE");
        append(plan.forwardDefines, lightTypeDefines(in.lights));
        addFixedLightCount(plan.forwardDefines, false, in.lights.count);
        if (in.environment)
            append(plan.forwardDefines, environmentDefines(*in.environment, false)); // Background draws it
        addBackgroundPass(plan, in, toDisplay);
        return plan;
    }

    plan.targets = gbufferTargets(in.features) | output | kept;
    // Kept AOVs: the AOV pass runs after the frame (Renderer::renderKeptAov), on this frame's G-buffer;
    // light-count is a lighting frame of its own, never kept.
    plan.keptAovs = settings.keptAovs & ~aovBit(Aov::LightCount);
    if (plan.keptAovs != 0) plan.targets |= TARGET_AOV;
    // The ids target only for a frame that reads it: an ids AOV, or kept ids.
    const std::uint32_t aovsRead = (aov ? aovBit(settings.aov) : 0u) | plan.keptAovs;
    if (aovsRead & (aovBit(Aov::Node) | aovBit(Aov::Material))) {
        plan.targets |= TARGET_IDS;
        plan.geometryDefines = {{"WRITE_IDS"}};
    }
    addIf(plan.geometryDefines, settings.specularAa, "SPECULAR_AA");
    if ((aov && settings.aov != Aov::LightCount) || plan.keptAovs != 0)
        plan.aovDefines = aovDefinesFor(in.features, plan.hasTarget(TARGET_IDS));
    if (aov && settings.aov != Aov::LightCount) {
        plan.lighting = LightingMode::None;
        plan.passes = {PassKind::Geometry, PassKind::Aov};
        return plan;
    }
    if (aov) { // light-count: the lighting pass's loop, counting instead of shading; no environment
        const bool tiled = choosesTiledCulling(settings, in.lights);
        plan.lighting = LightingMode::LightCount;
        plan.passes = {PassKind::Geometry, PassKind::LightUpload};
        if (tiled) plan.passes.push_back(PassKind::LightCull);
        plan.passes.push_back(PassKind::Lighting);
        plan.lightingDefines = lightingDefinesFor(in, in.lights, false, false, tiled, true, false);
        return plan;
    }
    if (settings.lightCulling == LightCulling::Volumes) {
        // The full-screen lights into the radiance, the volumes added to it, then (PNG) the display
        // transform of the sum.
        plan.lighting = LightingMode::Volumes;
        plan.uploadsFullScreenLightsOnly = true;
        plan.targets |= TARGET_STENCIL | TARGET_RADIANCE;
        plan.passes = {PassKind::Geometry, PassKind::LightUpload, PassKind::Lighting};
        addBackgroundPass(plan, in, false); // into the radiance, which Resolve displays
        plan.passes.push_back(PassKind::LightVolumes);
        if (toDisplay) plan.passes.push_back(PassKind::Resolve);
        plan.lightingDefines = lightingDefinesFor(in, in.fullScreenLights, false, in.environment.has_value(),
                                                  false, false, false);
        addIf(plan.volumeDefines, in.features.specularTarget, "HAS_SPECULAR_TARGET");
        addIf(plan.volumeDefines, in.features.coatTarget, "HAS_COAT_TARGET");
        addIf(plan.volumeDefines, in.features.sheenTarget, "HAS_SHEEN_TARGET");
        addIf(plan.volumeDefines, in.features.anisotropyTarget, "HAS_ANISOTROPY_TARGET");
        addIf(plan.volumeDefines, in.features.iridescenceTarget, "HAS_IRIDESCENCE_TARGET");
        addIf(plan.volumeDefines, in.volumeLights.point, "HAS_POINT");
        addIf(plan.volumeDefines, in.volumeLights.spot, "HAS_SPOT");
        addIf(plan.volumeDefines, in.volumeLights.classic, "HAS_CLASSIC");
        if (toDisplay) plan.resolveDefines = displayDefines(settings.tonemap);
        return plan;
    }
    const bool tiled = choosesTiledCulling(settings, in.lights);
    plan.lighting = tiled ? LightingMode::Tiled : LightingMode::Unculled;
    // A sample of a supersampled image adds itself to the sum where nothing draws over the lighting.
    if (settings.sampleSum != SampleSum::None && !plan.keepRadiance && !in.features.unlitPrimitives) {
        plan.sumsSamples = true;
        plan.clearsSampleSum = settings.sampleSum == SampleSum::First;
        plan.targets = (plan.targets & ~output) | TARGET_SAMPLE_SUM;
    }
    plan.passes = {PassKind::Geometry, PassKind::LightUpload};
    if (tiled) plan.passes.push_back(PassKind::LightCull);
    plan.passes.push_back(PassKind::Lighting);
    plan.lightingDefines = lightingDefinesFor(in, in.lights, toDisplay, in.environment.has_value(), tiled,
                                              false, plan.keepRadiance);
    addBackgroundPass(plan, in, toDisplay);
    return plan;
}

} // namespace

FramePlan planFrame(const FramePlanInputs& in) {
    FramePlan plan = planWithoutMotion(in);
    // Unlit lines and points over the lit frame: last, but before the display transform of a radiance
    // that light volumes summed (Resolve), so that they are tone mapped like the rest.
    if (in.features.unlitPrimitives && plan.output != Output::AovImage) {
        const bool resolves = plan.has(PassKind::Resolve);
        plan.unlitToDisplay = plan.output == Output::Display && !resolves;
        plan.unlitDefines = {{"FORWARD"}, {"UNLIT"}};
        if (plan.unlitToDisplay) append(plan.unlitDefines, displayDefines(in.settings.tonemap));
        addIf(plan.unlitDefines, plan.unlitToDisplay && plan.keepRadiance, "KEEP_RADIANCE");
        const auto at = resolves ? std::find(plan.passes.begin(), plan.passes.end(), PassKind::Resolve)
                                 : plan.passes.end();
        plan.passes.insert(at, PassKind::Unlit);
    }
    // Post-process anti-aliasing of the finished display image, last.
    if (in.settings.postAa != PostAa::None && plan.output == Output::Display && !plan.sumsSamples) {
        plan.passes.push_back(PassKind::PostAa);
        plan.targets |= TARGET_POST_DISPLAY;
    }
    // Skin matrices and morph weights before the first pass that draws the scene's geometry.
    if (in.features.drawData) {
        std::vector<PassKind> passes = {PassKind::DrawUpload};
        passes.insert(passes.end(), plan.passes.begin(), plan.passes.end());
        plan.passes = std::move(passes);
    }
    return plan;
}

PassIo passIo(PassKind kind, const FramePlan& plan) {
    const std::uint32_t gbuffer =
        plan.targets & (TARGET_DEPTH | TARGET_SURFACE | TARGET_SPECULAR | TARGET_EMISSION | TARGET_COAT |
                        TARGET_SHEEN | TARGET_ANISOTROPY | TARGET_IRIDESCENCE | TARGET_IDS);
    const std::uint32_t output = plan.sumsSamples                  ? TARGET_SAMPLE_SUM
                                 : plan.output == Output::Display  ? TARGET_DISPLAY
                                 : plan.output == Output::AovImage ? TARGET_AOV
                                                                   : TARGET_RADIANCE;
    const std::uint32_t kept = plan.keepRadiance ? TARGET_RADIANCE : 0u;
    const bool tiled = plan.has(PassKind::LightCull);
    const std::uint32_t motion = plan.has(PassKind::DrawUpload) ? RESOURCE_DRAW_DATA : 0u;
    switch (kind) {
    case PassKind::DrawUpload:
        return {0u, RESOURCE_DRAW_DATA};
    case PassKind::Unlit: {
        const std::uint32_t into = plan.unlitToDisplay ? TARGET_DISPLAY | kept : TARGET_RADIANCE;
        return {TARGET_DEPTH | motion | into, into};
    }
    case PassKind::Geometry:
        return {motion, gbuffer};
    case PassKind::LightUpload:
        return {0u, RESOURCE_LIGHTS};
    case PassKind::LightCull:
        return {TARGET_DEPTH | RESOURCE_LIGHTS, RESOURCE_TILE_LISTS};
    case PassKind::Lighting:
        return {gbuffer | RESOURCE_LIGHTS | (tiled ? RESOURCE_TILE_LISTS : 0u),
                plan.lighting == LightingMode::Volumes ? TARGET_RADIANCE : output | kept};
    case PassKind::Aov:
        return {gbuffer, TARGET_AOV};
    case PassKind::LightVolumes:
        return {TARGET_DEPTH | (gbuffer & ~TARGET_EMISSION) | TARGET_RADIANCE,
                TARGET_RADIANCE | TARGET_STENCIL};
    case PassKind::Resolve:
        return {TARGET_RADIANCE, TARGET_DISPLAY};
    case PassKind::Forward:
        return {RESOURCE_LIGHTS | motion, TARGET_DEPTH | output | kept};
    case PassKind::PostAa:
        return {TARGET_DISPLAY, TARGET_POST_DISPLAY};
    case PassKind::Background:
        return {TARGET_DEPTH, plan.lighting == LightingMode::Volumes ? TARGET_RADIANCE : output | kept};
    }
    return {};
}

} // namespace nacre::render
