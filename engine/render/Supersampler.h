#pragma once
// A supersampled image: N frames of one view, each through a camera jittered to one offset of the
// sub-pixel pattern (SubpixelJitter.h), rendered by the same Renderer (one scene upload, one set of
// programs and targets) and averaged. A deferred frame adds its lit pixels to the renderer's sample
// sum itself (FrameSettings::sampleSum, FramePlan::sumsSamples: no pass of its own); other frames are
// added by a SampleAccumulator pass. One sample is the Renderer's frame alone: no jitter, no sum,
// nothing else allocated. docs/antialiasing.md.
//
// What is averaged: display images after tone mapping (display-linear), radiance as it is, and the
// AOVs that blend (aovBlendsAcrossSamples). The AOVs that
// must not blend across an edge (a depth halfway between a surface and the background is neither)
// are one frame at the pattern's offset nearest the pixel's center.

#include "render/Renderer.h"
#include "render/SampleAccumulator.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace nacre::render {

// False for position, normal, depth, the coat normal, the anisotropy direction and the node and
// material ids: a mean of two surfaces' values is neither's.
bool aovBlendsAcrossSamples(Aov aov);

class Supersampler {
  public:
    explicit Supersampler(std::filesystem::path shaderRoot) : accumulator_(std::move(shaderRoot)) {}

    // The image `settings` asks for, at `samples` samples a pixel (subpixelPattern; throws
    // std::invalid_argument below 1). Its stats are the frames' sums (FrameStats::samples, addStats)
    // with the accumulation and resolve passes, frameMs the whole image's wall time.
    FrameStats render(Renderer& renderer, const GpuScene& scene, const CameraView& view,
                      const LightSet& lights, const FrameSettings& settings,
                      const GpuEnvironment* environment, int samples);
    // The same through the given offsets (pixels from the center, as subpixelPattern gives them): the
    // image of the first k samples of a progressive image (progressiveOffsets), for its radiance.
    FrameStats renderOffsets(Renderer& renderer, const GpuScene& scene, const CameraView& view,
                             const LightSet& lights, const FrameSettings& settings,
                             const GpuEnvironment* environment, std::vector<glm::dvec2> pattern);

    // The last image, rows top to bottom, as Renderer's reads give a frame: RGBA8 for a display
    // image, RGBA32F otherwise. Throws std::logic_error before any image.
    std::vector<std::uint8_t> readDisplay() const;
    std::vector<float> readLinear() const;
    void readDisplayInto(std::uint8_t* pixels) const;
    void readLinearInto(float* values) const;

    // The bytes of the sample sum and the display target of the last image (0 for one sample).
    std::size_t bytes() const;

    // Progressive accumulation, one frame at a time (the viewer's still frames, docs/viewer.md):
    // beginProgressive(N) starts an N-sample display image; each addSample renders the next offset of
    // subpixelPattern(N), in the order render() takes them, and resolves the mean of the frames so
    // far, which displayTexture() then holds. After N frames the image is render()'s, bit for bit.
    // The renderer must draw nothing else between them (it may hold the sum). Throws
    // std::logic_error past N frames, or before beginProgressive.
    void beginProgressive(int samples);
    FrameStats addSample(Renderer& renderer, const GpuScene& scene, const CameraView& view,
                         const LightSet& lights, const FrameSettings& settings,
                         const GpuEnvironment* environment);
    int progressiveSamples() const { return progressive_ ? static_cast<int>(progressiveDone_) : 0; }
    // The offsets of the progressive image's samples so far.
    std::vector<glm::dvec2> progressiveOffsets() const {
        return {pattern_.begin(), pattern_.begin() + static_cast<std::ptrdiff_t>(progressiveSamples())};
    }
    bool progressiveComplete() const { return progressive_ && progressiveDone_ == pattern_.size(); }
    void endProgressive() { progressive_ = false; } // nothing accumulates until the next beginProgressive
    GLuint displayTexture() const; // the last display image resolved: render()'s or addSample()'s

  private:
    // One jittered frame added to the sum (the first clears it): the renderer's own, or the accumulator's.
    FrameStats addFrame(Renderer& renderer, const GpuScene& scene, const CameraView& view,
                        const LightSet& lights, const FrameSettings& settings,
                        const GpuEnvironment* environment, glm::dvec2 offset, bool first);
    const Renderer& last() const;
    const gl::Texture& sum() const; // the last image's: the renderer's, or the accumulator's

    SampleAccumulator accumulator_;
    const Renderer* renderer_ = nullptr;
    bool accumulated_ = false;  // the last image is a mean of several frames, not the renderer's frame
    bool rendererSums_ = false; // its frames added themselves to the renderer's sum (sumsSamples)
    bool display_ = false;
    int width_ = 0, height_ = 0, samples_ = 1;
    bool progressive_ = false;
    std::vector<glm::dvec2> pattern_; // the progressive image's
    std::size_t progressiveDone_ = 0;
};

} // namespace nacre::render
