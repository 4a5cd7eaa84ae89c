#pragma once
// The sum of a supersampled image's frames on the GPU, where the frame could not add itself to the
// renderer's sample sum (FramePlan::sumsSamples: the forward path, light volumes, unlit primitives,
// AOV frames), and the mean of a sum read back. A frame's output texture is added to one RGBA32F
// target by a full-screen pass with additive blending (sample_accumulate.frag), so that N samples
// cost N frames and N small passes, never N read-backs. Its targets are made on first use: a
// one-sample image, or one the renderer sums itself, never makes the sum here.
//
// What is averaged (docs/antialiasing.md says why): a display image in display-linear values, read
// through its sRGB texture (after exposure and tone mapping, before the sRGB curve), the mean stored
// through the sRGB curve into an 8-bit target; radiance and the AOVs that blend as they are, RGBA32F.

#include "gl/Objects.h"
#include "render/PassTimer.h"
#include "render/PipelineState.h"
#include "render/ProgramCache.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace nacre::render {

class SampleAccumulator {
  public:
    explicit SampleAccumulator(std::filesystem::path shaderRoot);

    // Adds one frame: texel (x, y) of `source` (a 2D texture of this size: an SRGB8_ALPHA8 display
    // target, or a float target) to the sum's; `first` clears the sum before. Its pass
    // ("sample_accumulate") is timed into `stats`, GPU time included (the call waits for it).
    void add(GLuint source, int width, int height, bool first, FrameStats& stats);
    // The sum add() made; empty before any.
    const gl::Texture& sum() const { return sum_; }

    // The mean of `sampleCount` frames summed in `sum` (a display image's) into the 8-bit display
    // target, opaque as display frames are (pass "sample_resolve", timed into `stats`); then read it.
    void resolveDisplay(const gl::Texture& sum, int width, int height, int sampleCount, FrameStats& stats);
    void readDisplayInto(std::uint8_t* pixels) const; // width * height * 4 bytes, rows top to bottom
    // The mean of `sampleCount` frames summed in `sum`, width * height * channels floats (1, 3 or 4),
    // rows top to bottom.
    static void readMeanInto(const gl::Texture& sum, int width, int height, int sampleCount, float* values,
                             int channels);

    std::size_t bytes() const;                              // the sum and the display target, once made
    const gl::Texture& display() const { return display_; } // resolveDisplay's image

  private:
    void fullScreen(GLuint framebuffer, const gl::Program& program, const PipelineState& state,
                    const char* pass, FrameStats& stats);

    ProgramCache programs_;
    PipelineStateCache state_;
    PassTimer timer_;
    gl::VertexArray emptyVertexArray_;
    gl::Texture sum_, display_;
    gl::Framebuffer sumPass_, displayPass_;
    int sumWidth_ = 0, sumHeight_ = 0, displayWidth_ = 0, displayHeight_ = 0;
};

} // namespace nacre::render
