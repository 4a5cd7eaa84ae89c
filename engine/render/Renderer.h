#pragma once
// The frame's orchestrator. render() prepares the lights, asks planFrame() what the frame does
// (FramePlan.h: path, lighting mode, targets, passes, variants), allocates the targets the plan
// names, culls the scene against the camera, and runs the plan's passes in order, each one a class
// of its own (GeometryPass.cpp, LightingPass.cpp, ...; docs/pipeline.md draws them).

#include "render/CameraView.h"
#include "render/FramePass.h"
#include "render/FramePlan.h"
#include "render/FrameSettings.h"
#include "render/FrameStats.h"
#include "render/GpuEnvironment.h"
#include "render/GpuScene.h"
#include "render/LightData.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace nacre::render {

class Renderer {
  public:
    explicit Renderer(std::filesystem::path shaderRoot);

    // `environment` is optional: without one, the frame has no environment code, texture or pass.
    FrameStats render(const GpuScene& scene, const CameraView& view, const LightSet& lights,
                      const FrameSettings& settings, const GpuEnvironment* environment = nullptr);

    // Results of the last frame, rows top to bottom.
    std::vector<std::uint8_t> readDisplay() const; // RGBA8
    // RGBA32F: the AOV of an AOV frame, else the radiance (of a radiance frame, or a display frame that
    // kept it: FrameSettings::keepRadiance).
    std::vector<float> readLinear() const;
    // One AOV of the last frame, read from its G-buffer (FrameSettings::keptAovs named it) as an AOV
    // frame of the same view gives it, RGBA32F rows top to bottom, without drawing the scene
    // again: the AOV pass alone. Throws std::logic_error when the last frame did not keep `aov` (an
    // forward frame, or keptAovs without it).
    // It draws into the AOV target: read an AOV frame's own image (readLinear) before. The last
    // frame's GpuScene must still exist. `channels` 1
    // or 3 read back R or RGB only (the background then shows as 0, or -1 for the ids, in R).
    std::vector<float> renderKeptAov(Aov aov, int channels = 4);
    // The same reads into memory the caller owns (the Python module's arrays): width * height * 4
    // bytes; width * height * channels floats.
    void readDisplayInto(std::uint8_t* pixels) const;
    void readLinearInto(float* values) const; // RGBA
    void renderKeptAovInto(Aov aov, int channels, float* values);
    // The last frame's output texture, bottom row first as GL stores it: the SRGB8_ALPHA8 display target
    // of a display frame, the RGBA32F AOV or radiance target otherwise; 0 before any frame.
    GLuint outputTexture() const;
    // The sample sum a frame with FrameSettings::sampleSum added itself to (lastPlan().sumsSamples);
    // throws std::logic_error when the last frame did not.
    const gl::Texture& sampleSum() const;
    // Bytes of every frame target (the G-buffer's and the outputs').
    std::size_t gbufferBytes() const;
    // What the last frame did.
    const FramePlan& lastPlan() const { return plan_; }

  private:
    void ensureTargets(const GpuScene& scene, const FrameSettings& settings);
    FramePass& pass(PassKind kind) { return *passes_[static_cast<std::size_t>(kind)]; }
    const gl::Texture& linearOutput() const;
    const gl::Texture& displayOutput() const; // the display target, or the post-processed one

    FrameResources resources_;
    std::array<std::unique_ptr<FramePass>, PASS_KIND_COUNT> passes_;
    FramePlan plan_;
    // What the last frame was, for renderKeptAov.
    const GpuScene* lastScene_ = nullptr;
    CameraView lastView_;
    FrameSettings lastSettings_;
};

} // namespace nacre::render
