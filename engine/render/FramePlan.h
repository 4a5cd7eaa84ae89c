#pragma once
// The frame plan: what a frame does, decided once, before any GL call, from what it is asked
// (FrameSettings) and what it has (the scene's features, its lights, its environment). It names
// the path, the lighting mode, the targets to allocate, the passes in their order and every
// frame-level program variant; the passes then carry it out and re-derive nothing. Plain data and a
// plain function, so tests/render/FramePlanTest.cpp checks every combination without a GL context.
//
// clang-format off
//   deferred  Geometry -> LightUpload -> [LightCull] -> Lighting -> [Background]     (display, radiance)
//   AOV       Geometry -> Aov     (light-count: Geometry -> LightUpload -> [LightCull] -> Lighting)
//   volumes   Geometry -> LightUpload -> Lighting -> [Background] -> LightVolumes -> [Resolve]
//   forward   LightUpload -> Forward -> [Background]
// clang-format on
// A display frame asking for FrameSettings::postAa (and not summing samples) runs PostAa last.
// A scene with skinned, morphed or instanced drawables (SceneFeatures::drawData) runs DrawUpload first;
// one with unlit lines or points (SceneFeatures::unlitPrimitives) runs Unlit last before Resolve
// (display and radiance frames: AOVs read the G-buffer, where unlit primitives are not).
//
// docs/pipeline.md draws the passes with what each reads and writes.

#include "gl/ShaderSource.h"
#include "render/FrameLights.h"
#include "render/FrameSettings.h"
#include "render/SceneFeatures.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nacre::render {

// Every pass a frame can run, one class each in engine/render/<Name>Pass.cpp (FramePass.h).
enum class PassKind {
    Geometry,     // the G-buffer: depth, surface, [specular], [emission], ..., [ids]
    LightUpload,  // the lights into the light texels (untimed: a buffer update)
    LightCull,    // the tiles' light lists (light_cull.comp)
    Lighting,     // the full-screen lighting pass (lighting.frag)
    Aov,          // one G-buffer channel as floats (aov.frag)
    LightVolumes, // a stenciled volume per local light, added to the radiance
    Resolve,      // the display transform of the radiance (display_resolve.frag)
    Forward,      // the forward path: every light at every fragment (gbuffer.frag with FORWARD)
    Background,   // the forward path's environment background (env_background.frag)
    DrawUpload,   // the visible drawables' skin, morph and instance data (untimed: a buffer update)
    Unlit,        // lines and points without normals, unlit, over the lit frame (gbuffer.frag, UNLIT)
    PostAa,       // FXAA over the finished display image (fxaa.frag), into the post target
};
inline constexpr int PASS_KIND_COUNT = 12;
const char* passKindName(PassKind kind); // "Geometry", ...

// The frame's targets and shared resources, as bits: what the plan allocates and what a pass
// reads and writes.
enum TargetBit : std::uint32_t {
    TARGET_DEPTH = 1u << 0,
    TARGET_STENCIL = 1u << 1, // the depth texture is DEPTH32F_STENCIL8 (light volumes)
    TARGET_SURFACE = 1u << 2,
    TARGET_IDS = 1u << 3, // the node and material indices (--aov node|material, kept ids)
    TARGET_SPECULAR = 1u << 4,
    TARGET_EMISSION = 1u << 5,
    TARGET_COAT = 1u << 9,         // KHR_materials_clearcoat's normal, factor and roughness
    TARGET_SHEEN = 1u << 13,       // KHR_materials_sheen's color and roughness
    TARGET_ANISOTROPY = 1u << 14,  // KHR_materials_anisotropy's direction and strength
    TARGET_IRIDESCENCE = 1u << 15, // KHR_materials_iridescence's factor, film index and thickness
    TARGET_DISPLAY = 1u << 6,
    TARGET_RADIANCE = 1u << 7,
    TARGET_AOV = 1u << 8,
    RESOURCE_LIGHTS = 1u << 10,     // the light texels
    RESOURCE_TILE_LISTS = 1u << 11, // the tiles' light lists
    RESOURCE_DRAW_DATA = 1u << 12,  // the frame's skin matrices and morph weights
    TARGET_SAMPLE_SUM = 1u << 16,   // the sum of a supersampled image's frames (FramePlan::sumsSamples)
    TARGET_POST_DISPLAY = 1u << 17, // the display image after post-process anti-aliasing (PostAa)
};

struct PassIo {
    std::uint32_t reads = 0, writes = 0;
};

// How the lighting pass finds a pixel's lights.
enum class LightingMode {
    Unculled,   // every light at every pixel
    Tiled,      // the tile's list (light_cull.comp)
    Volumes,    // full-screen lights, then a stenciled volume per local light
    LightCount, // --aov light-count: the count the tiled or unculled loop evaluates, not radiance
    None,       // an AOV frame other than light-count: no lighting at all
};

struct EnvironmentSummary {
    bool background = false;     // EnvironmentBackground other than None
    bool specularFromSh = false; // the specular term from SH (no prefiltered cube)
    int shOrder = 2;
};

struct FramePlanInputs {
    FrameSettings settings;
    SceneFeatures features;
    LightSummary lights;           // every light of the frame
    LightSummary fullScreenLights; // with volumes: FrameLights::fullScreen
    LightSummary volumeLights;     // with volumes: FrameLights::volumes
    std::optional<EnvironmentSummary> environment;
    bool shFlatInputs = false; // the GL has room for SH_FLAT_INPUTS (screen_pass.vert)
};

struct FramePlan {
    RenderPath path = RenderPath::Deferred;
    LightingMode lighting = LightingMode::Unculled;
    Output output = Output::Display;
    bool keepRadiance = false;    // a display frame that keeps its linear radiance (KEEP_RADIANCE)
    std::uint32_t targets = 0;    // TargetBit set: what FrameTargets and GBuffer allocate
    std::vector<PassKind> passes; // in order
    // The lights LightUpload puts in the light texels: all of them, or the full-screen ones (volumes).
    bool uploadsFullScreenLightsOnly = false;
    // Frame-level variant defines, per program (a draw's own material bits are baked at load).
    std::vector<gl::ShaderDefine> lightingDefines, forwardDefines, backgroundDefines, resolveDefines,
        aovDefines, volumeDefines, unlitDefines;
    // The geometry pass's frame-level defines, beside each draw's material bits: WRITE_IDS with the ids
    // target.
    std::vector<gl::ShaderDefine> geometryDefines;
    // FrameSettings::keptAovs but light-count, on the deferred path (0 on the forward path):
    // Renderer::renderKeptAov reads these after the frame.
    std::uint32_t keptAovs = 0;
    bool unlitToDisplay = false; // Unlit draws into the display (else into the radiance)
    // FrameSettings::sampleSum honoured: the lighting and background passes add their output into the
    // sample sum (TARGET_SAMPLE_SUM, instead of the display or radiance target), which they write once a
    // pixel each. Only the deferred path's lit display and radiance frames without a pass that draws
    // over them (unlit primitives, light volumes) or a kept radiance; clearsSampleSum: the first sample.
    bool sumsSamples = false;
    bool clearsSampleSum = false;

    bool has(PassKind kind) const;
    bool hasTarget(TargetBit target) const { return (targets & target) != 0; }
    // FrameStats::lightCulling: "tiled", "none" or "volumes".
    const char* lightCullingName() const;
};

FramePlan planFrame(const FramePlanInputs& inputs);
// What a pass of this plan reads and writes (TargetBit); a pass reads only what an earlier one wrote.
PassIo passIo(PassKind kind, const FramePlan& plan);

// The pieces of the plan's defines, shared with the tests' expectations.
std::vector<gl::ShaderDefine> displayDefines(Tonemap tonemap); // OUTPUT_DISPLAY + the tone mapper
std::vector<gl::ShaderDefine> lightTypeDefines(const LightSummary& lights);
std::vector<gl::ShaderDefine> environmentDefines(const EnvironmentSummary& environment, bool drawsBackground);

} // namespace nacre::render
