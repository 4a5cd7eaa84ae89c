#pragma once
// The sum of a supersampled frame's samples on the GPU, and its mean read back: each sample's output
// texture is added to one RGBA32F target by a full-screen pass with additive blending
// (sample_accumulate.frag), so that N samples cost N frames and N small passes, never N read-backs.
// Allocated by the first begin() of a size: a one-sample frame never makes one.
//
// What is averaged (docs/antialiasing.md says why): a display image (PNG) in display-linear values,
// read through its sRGB texture (after exposure and tone mapping, before the sRGB curve), its mean
// stored through the sRGB curve into an 8-bit target; radiance (EXR) and the AOVs that blend as they
// are, RGBA32F.

#include "gl/Objects.h"
#include "render/PassTimer.h"
#include "render/PipelineState.h"
#include "render/ProgramCache.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace nacre::render {

enum class SampleBlend { Display, Linear };

class SampleAccumulator {
  public:
    explicit SampleAccumulator(std::filesystem::path shaderRoot);

    // Starts an image of this size (a zero sum; the targets made or remade when the size changes).
    void begin(int width, int height, SampleBlend blend);
    // Adds one sample: texel (x, y) of `source` (a 2D texture of the image's size: an SRGB8_ALPHA8
    // display target for Display, a float target for Linear) to the sum's texel (x, y). Its pass
    // ("sample_accumulate") is timed into `stats`, GPU time included (the call waits for it).
    void add(GLuint source, FrameStats& stats);
    int sampleCount() const { return samples_; }

    // Display: the mean into the 8-bit display target (its pass "sample_resolve" timed into `stats`).
    void resolveDisplay(FrameStats& stats);
    // The mean, rows top to bottom: width * height * 4 bytes (Display, after resolveDisplay) or
    // width * height * channels floats (Linear; channels 1, 3 or 4). Throw std::logic_error before
    // any sample or resolve, or for the other blend.
    void readDisplayInto(std::uint8_t* pixels) const;
    void readLinearInto(float* values, int channels) const;

    std::size_t bytes() const; // the sum and the display target, once made

  private:
    void requireSamples(SampleBlend blend) const;

    ProgramCache programs_;
    PipelineStateCache state_;
    PassTimer timer_;
    gl::VertexArray emptyVertexArray_;
    gl::Texture sum_, display_;
    gl::Framebuffer sumPass_, displayPass_;
    int width_ = 0, height_ = 0, samples_ = 0;
    bool resolved_ = false;
    SampleBlend blend_ = SampleBlend::Display;
};

} // namespace nacre::render
