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

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace nacre::render {

enum class Tonemap { None = 0, PbrNeutral = 1, Aces = 2 };
enum class Aov { Position = 0, Normal = 1, Albedo = 2, Roughness = 3, Metallic = 4, Depth = 5, Emissive = 6 };
std::optional<Aov> parseAov(const std::string& name);          // nullopt for an unknown name
std::optional<Tonemap> parseTonemap(const std::string& name);  // "neutral", "aces", "none"

enum class Output {
    Display,   // exposure, tone mapping, sRGB: 8-bit RGBA
    Radiance,  // linear scene-referred radiance, 32-bit float RGBA
    AovImage,  // one G-buffer channel, 32-bit float RGBA
};

struct FrameSettings {
    int width = 1280;
    int height = 720;
    Output output = Output::Display;
    Aov aov = Aov::Position;
    float exposureEv = 0.0f;
    Tonemap tonemap = Tonemap::PbrNeutral;
};

class Renderer {
public:
    explicit Renderer(std::filesystem::path shaderRoot);

    // `environment` is optional: without one, the frame has no environment code, texture or pass.
    FrameStats render(const GpuScene& scene, const CameraView& view, const LightSet& lights,
                      const FrameSettings& settings, const GpuEnvironment* environment = nullptr);

    // Results of the last frame, rows top to bottom.
    std::vector<std::uint8_t> readDisplay() const;  // RGBA8
    std::vector<float> readLinear() const;          // RGBA32F (radiance or AOV)
    std::size_t gbufferBytes() const { return gbuffer_ ? gbuffer_->bytes() : 0; }  // every frame target

private:
    std::vector<const Drawable*> cull(const GpuScene& scene, const CameraView& view, FrameStats& stats) const;
    void geometryPass(const GpuScene& scene, const CameraView& view, const std::vector<const Drawable*>& visible,
                      FrameStats& stats);
    void lightingPass(const CameraView& view, const LightSet& lights, const FrameSettings& settings,
                      const GpuEnvironment* environment, FrameStats& stats);
    void aovPass(const CameraView& view, Aov aov, FrameStats& stats);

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
    gl::GpuTimer timer_;
    std::string currentPass_;
    double passStartMs_ = 0.0;
    Output lastOutput_ = Output::Display;
    bool timerWarmedUp_ = false;
};

}  // namespace nacre::render
