#pragma once
// What a frame is asked to be: its size, output, path, lighting mode and display transform. Plain
// values with no GL, read by the frame plan (FramePlan.h) and parsed by the apps' options.

#include "render/CameraView.h"
#include "shading/Constants.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace nacre::render {

enum class Tonemap { None = 0, PbrNeutral = 1, Aces = 2 };
// LightCount: the lights the lighting pass evaluates at each pixel (the tile's list with tiled
// culling; every light without), as a float.
enum class Aov {
    Position = 0,
    Normal = 1,
    Albedo = 2,
    Roughness = 3,
    Metallic = 4,
    Depth = 5,
    Emissive = 6,
    LightCount = 7,
    Clearcoat = 8,            // KHR_materials_clearcoat: (factor, perceptual roughness, 0); 0 without a coat
    ClearcoatNormal = 9,      // the coat's normal (the geometric one, or its own normal map's)
    Sheen = 10,               // KHR_materials_sheen: the sheen color (linear); 0 without sheen
    SheenRoughness = 11,      // the sheen roughness, as stored (before the shading's clamp)
    Anisotropy = 12,          // KHR_materials_anisotropy: (strength, 0, 0); 0 without anisotropy
    AnisotropyDirection = 13, // the anisotropy direction (world space, unit, in the surface plane)
    Iridescence = 14,         // KHR_materials_iridescence: (factor, film index, thickness in nm)
    // The glTF node and material index of the pixel's surface (-1: the default material), exact as
    // floats up to 2^24; the background is -1 in every channel (alpha 0 as for every AOV).
    Node = 15,
    Material = 16,
};
inline constexpr int AOV_COUNT = 17;
// One bit per AOV, for FrameSettings::keptAovs.
constexpr std::uint32_t aovBit(Aov aov) {
    return 1u << static_cast<int>(aov);
}
// The AOVs that read the ids target (GBuffer::ids), which only a frame asking for them allocates.
constexpr bool readsIds(Aov aov) {
    return aov == Aov::Node || aov == Aov::Material;
}
std::optional<Aov> parseAov(const std::string& name);         // nullopt for an unknown name
const char* aovName(Aov aov);                                 // "position", ... (parseAov's names)
std::optional<Tonemap> parseTonemap(const std::string& name); // "neutral", "aces", "none"

// Post-process anti-aliasing of a display frame (PostAaPass.cpp, docs/antialiasing.md): FXAA over the
// finished 8-bit image. Display frames only, and not the frames of a supersampled image (which are
// anti-aliased by their samples).
enum class PostAa { None, Fxaa };
std::optional<PostAa> parsePostAa(const std::string& name); // "none", "fxaa"

enum class Output {
    Display,  // exposure, tone mapping, sRGB: 8-bit RGBA
    Radiance, // linear scene-referred radiance, 32-bit float RGBA
    AovImage, // one G-buffer channel, 32-bit float RGBA
};

// Deferred: G-buffer pass, then one lighting pass (the default). Forward: one pass over the geometry
// shading every fragment with every light (gbuffer.frag with FORWARD; ForwardPass.cpp), no G-buffer
// read, no tiled culling, no environment term; AOVs always come from the G-buffer.
enum class RenderPath { Deferred, Forward };

// Tiled light culling (light_cull.comp, docs/lights.md). Auto: tiled when the frame has at least
// AUTO_TILED_CULLING_MIN_LIGHTS point or spot lights (and at most MAX_CULLED_LIGHTS lights).
// Volumes: stenciled light volumes instead (LightVolumesPass.cpp), kept for the comparison docs/lights.md
// makes: each point or spot light draws its sphere of influence twice (stencil, then lighting with
// additive blending into the radiance target); never chosen by Auto.
enum class LightCulling { Auto, Tiled, None, Volumes };
std::optional<LightCulling> parseLightCulling(const std::string& name); // auto tiled none volumes
inline constexpr std::size_t AUTO_TILED_CULLING_MIN_LIGHTS = 8;

// A frame of a supersampled image (render::Supersampler): it adds its output (display-linear values
// for Display, radiance for Radiance) into the renderer's sample sum, an RGBA32F target with additive
// blending, instead of writing its own target, where its plan can (FramePlan::sumsSamples); First
// clears the sum before. Where the plan cannot, the frame writes its own target as usual.
enum class SampleSum { None, First, Add };

struct FrameSettings {
    int width = 1280;
    int height = 720;
    Output output = Output::Display;
    Aov aov = Aov::Position;
    float exposureEv = 0.0f;
    Tonemap tonemap = Tonemap::PbrNeutral;
    LightCulling lightCulling = LightCulling::Auto;
    // The radius-of-influence cut-off, as the radiance a dropped light may add to a white Lambertian
    // surface at exposure 0 (scaled by 2^-EV); 0: no cut-off. It sizes each light's sphere of
    // influence, which tiled culling bins and tests and the light volumes draw; an unculled loop
    // evaluates every light at every pixel and never drops one.
    float lightCutoff = shading::LIGHT_CUTOFF_RADIANCE;
    RenderPath path = RenderPath::Deferred;
    // A display frame that also keeps its linear radiance, for readLinear() after it (the viewer's
    // screenshot writes its PNG and its EXR from one frame); the radiance target is allocated then only.
    bool keepRadiance = false;
    // AOVs a deferred frame keeps readable after it (aovBit set; Renderer::renderKeptAov): the frame
    // allocates the AOV target (and the ids target for Node and Material) and the AOV pass reads its
    // G-buffer later, so that the color, the depth and the ids of one view cost one G-buffer pass (an
    // AOV frame keeps others beside its own). The forward path has no G-buffer and keeps none;
    // light-count, a lighting frame, is never kept.
    std::uint32_t keptAovs = 0;
    SampleSum sampleSum = SampleSum::None;
    PostAa postAa = PostAa::None;
    // Specular anti-aliasing (specular_aa.glsl, docs/antialiasing.md): the roughness the surfaces are
    // shaded with, and the G-buffer's (the roughness AOV), widened by the normals' variance in the
    // pixel. Off by default: measured, it moves one-sample images away from the supersampled ones and
    // adds frame-to-frame change (docs/antialiasing.md); --specular-aa on to compare.
    bool specularAa = false;
    // Debug (a frozen culling camera, render::CullingOverlay): frustum culling uses this camera instead
    // of the view's, so that moving the view away shows what the frozen frustum drops. Unset: the view.
    std::optional<CameraView> cullingView;
};

} // namespace nacre::render
