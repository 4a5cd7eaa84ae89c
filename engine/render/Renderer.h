#pragma once
// The deferred frame, top to bottom: cull -> G-buffer pass -> lighting pass (with the display
// transform when the output is 8-bit) or an AOV resolve -> read back. Each pass is one function in
// Renderer.cpp.

#include "gl/GpuTimer.h"
#include "gl/Program.h"
#include "render/CameraView.h"
#include "render/FrameStats.h"
#include "render/GBuffer.h"
#include "render/GpuEnvironment.h"
#include "render/GpuScene.h"
#include "render/LightData.h"
#include "shading/Constants.h"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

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
    LightCount = 7
};
std::optional<Aov> parseAov(const std::string& name);         // nullopt for an unknown name
std::optional<Tonemap> parseTonemap(const std::string& name); // "neutral", "aces", "none"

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
// Volumes: stenciled light volumes instead (LightVolumes.cpp), kept for the comparison docs/lights.md
// makes: each point or spot light draws its sphere of influence twice (stencil, then lighting with
// additive blending into the radiance target); never chosen by Auto.
enum class LightCulling { Auto, Tiled, None, Volumes };
std::optional<LightCulling> parseLightCulling(const std::string& name); // auto tiled none volumes
inline constexpr std::size_t AUTO_TILED_CULLING_MIN_LIGHTS = 8;

struct FrameSettings {
    int width = 1280;
    int height = 720;
    Output output = Output::Display;
    Aov aov = Aov::Position;
    float exposureEv = 0.0f;
    Tonemap tonemap = Tonemap::PbrNeutral;
    LightCulling lightCulling = LightCulling::Auto;
    // The radius-of-influence cut-off, as the radiance a dropped light may add to a white Lambertian
    // surface at exposure 0 (scaled by 2^-EV); 0: no cut-off. Used only with tiled culling.
    float lightCutoff = shading::LIGHT_CUTOFF_RADIANCE;
    RenderPath path = RenderPath::Deferred;
    // Debug (a frozen culling camera, render::CullingOverlay): frustum culling uses this camera instead
    // of the view's, so that moving the view away shows what the frozen frustum drops. Unset: the view.
    std::optional<CameraView> cullingView;
};

class Renderer {
  public:
    explicit Renderer(std::filesystem::path shaderRoot);

    // `environment` is optional: without one, the frame has no environment code, texture or pass.
    FrameStats render(const GpuScene& scene, const CameraView& view, const LightSet& lights,
                      const FrameSettings& settings, const GpuEnvironment* environment = nullptr);

    // Results of the last frame, rows top to bottom.
    std::vector<std::uint8_t> readDisplay() const;                                // RGBA8
    std::vector<float> readLinear() const;                                        // RGBA32F (radiance or AOV)
    std::size_t gbufferBytes() const { return gbuffer_ ? gbuffer_->bytes() : 0; } // every frame target

  private:
    std::vector<const Drawable*> cull(const GpuScene& scene, const CameraView& view, FrameStats& stats) const;
    // The forward path's per-frame inputs to geometryPass (ForwardPass.cpp); null: the G-buffer pass.
    struct ForwardInputs {
        GLuint framebuffer = 0; // display or radiance target, with the G-buffer's depth
        std::vector<gl::ShaderDefine> defines;
        int lightCount = 0;
        bool toDisplay = true;
        const GpuEnvironment* environment = nullptr;
    };
    void geometryPass(const GpuScene& scene, const CameraView& view,
                      const std::vector<const Drawable*>& visible, FrameStats& stats,
                      const ForwardInputs* forward = nullptr, const FrameSettings* settings = nullptr);
    void forwardPass(const GpuScene& scene, const CameraView& view,
                     const std::vector<const Drawable*>& visible, const LightSet& lights,
                     const FrameSettings& settings, const GpuEnvironment* environment, FrameStats& stats);
    void lightingPass(const CameraView& view, const LightSet& lights, const FrameSettings& settings,
                      const GpuEnvironment* environment, FrameStats& stats);
    void aovPass(const CameraView& view, Aov aov, FrameStats& stats);
    // The environment's variant defines (HAS_ENVIRONMENT, ENV_BACKGROUND, ENV_SPECULAR_SH); its textures
    // and blocks (bound once a pass); its uniforms for a program built with them (environment_light.glsl).
    // drawsBackground: the program shows the environment where no surface is (ENV_BACKGROUND).
    // OUTPUT_DISPLAY and the compiled-in tone mapper (display.glsl) of an 8-bit frame.
    static std::vector<gl::ShaderDefine> displayVariant(Tonemap tonemap);
    static std::vector<gl::ShaderDefine> environmentVariant(const GpuEnvironment& environment,
                                                            bool drawsBackground = true);
    static void bindEnvironmentResources(const GpuEnvironment& environment);
    static void setEnvironmentUniforms(const gl::Program& program, const GpuEnvironment& environment,
                                       const CameraView& view);
    // uClipToWorld (clip_to_world.glsl): the view-projection's inverse, computed in double.
    static glm::mat4 clipToWorld(const CameraView& view);
    // uClipToWorld and uPixelToNdc of a program that reads positions (gbuffer_position.glsl).
    void setPositionReconstruction(const gl::Program& program, const CameraView& view) const;
    void lightVolumesPass(const CameraView& view, const LightSet& lights, const FrameSettings& settings,
                          const GpuEnvironment* environment, FrameStats& stats);
    void ensureVolumeMesh();
    // The lights with this frame's radius of influence in classic.w (exposure and cut-off).
    static std::vector<GpuLight> withRadii(const LightSet& lights, const FrameSettings& settings);
    // Uploads the lights (with their radius of influence) and returns the light-type defines.
    std::vector<gl::ShaderDefine> uploadLights(const LightSet& lights, const FrameSettings& settings,
                                               FrameStats& stats);
    // FIXED_LIGHT_COUNT = n for an unculled loop over at most MAX_FIXED_LIGHT_COUNT lights
    // (shaders/include/constants.glsl says why).
    static void addFixedLightCount(std::vector<gl::ShaderDefine>& defines, bool tiled,
                                   std::size_t lightCount);
    bool lightCullPass(const CameraView& view, const LightSet& lights, const FrameSettings& settings,
                       FrameStats& stats);
    void collectTileStats(FrameStats& stats);

    const gl::Program& program(const std::string& kind, const std::vector<gl::ShaderStage>& stages,
                               const std::vector<gl::ShaderDefine>& defines, FrameStats& stats);
    void beginPass(const std::string& name);
    void endPass(FrameStats& stats);

    std::filesystem::path shaderRoot_;
    std::map<std::string, gl::Program> programs_;
    std::unique_ptr<GBuffer> gbuffer_;
    const GpuScene* gbufferScene_ = nullptr;
    gl::VertexArray emptyVertexArray_;
    gl::Buffer lightBuffer_;
    GLint maxLightTexels_ = 0;  // GL_MAX_TEXTURE_BUFFER_SIZE
    bool shFlatInputs_ = false; // screen_pass.vert can hand the SH coefficients over (SH_FLAT_INPUTS)
    gl::Texture lightTexels_;   // lightBuffer_ as RGBA32F texels (shaders' lightAt)
    gl::Buffer tileLightBuffer_, tileStatsBuffer_;
    gl::Buffer lightBinBuffer_;     // binLightsToTiles's candidates, for light_cull.comp
    gl::Buffer lightSphereBuffer_;  // per light: centre, radius of influence (< 0: directional)
    gl::Texture lightSphereTexels_; // lightSphereBuffer_ as RGBA32F texels (light_cull.comp)
    gl::Buffer volumeLightBuffer_;  // the local lights of LightCulling::Volumes
    gl::Texture volumeLightTexels_;
    gl::Buffer volumeVertices_, volumeIndices_;
    gl::VertexArray volumeArray_;
    GLsizei volumeIndexCount_ = 0;
    std::vector<GpuLight> uploaded_; // the last upload (with radii), for the binning
    int tileCountX_ = 0, tileCountY_ = 0;
    int tileStride_ = 2, tileCapacity_ = 1; // a tile list's uints (count, covered, indices), its indices
    bool tileStatsPending_ = false;
    gl::GpuTimer timer_;
    std::string currentPass_;
    double passStartMs_ = 0.0;
    Output lastOutput_ = Output::Display;
    bool timerWarmedUp_ = false;
};

} // namespace nacre::render
