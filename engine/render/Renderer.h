#pragma once
// The deferred frame, top to bottom: cull -> G-buffer pass -> lighting pass (with the display
// transform when the output is 8-bit) or an AOV resolve -> read back. Each pass is one function in
// Renderer.cpp.

#include "gl/GpuTimer.h"
#include "gl/Program.h"
#include "render/CameraView.h"
#include "render/FrameSettings.h"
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

class Renderer {
  public:
    explicit Renderer(std::filesystem::path shaderRoot);

    // `environment` is optional: without one, the frame has no environment code, texture or pass.
    FrameStats render(const GpuScene& scene, const CameraView& view, const LightSet& lights,
                      const FrameSettings& settings, const GpuEnvironment* environment = nullptr);

    // Results of the last frame, rows top to bottom.
    std::vector<std::uint8_t> readDisplay() const;                                // RGBA8
    std::vector<float> readLinear() const;                                        // RGBA32F (radiance or AOV)
    // The last frame's output texture (rows bottom-first as GL stores them): the SRGB8_ALPHA8 display
    // target for Output::Display, the RGBA32F target for Output::AovImage / Output::Radiance; 0 before
    // any frame.
    GLuint outputTexture() const;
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
