#include "render/Supersampler.h"

#include "render/GBuffer.h"
#include "render/PassTimer.h"
#include "render/SubpixelJitter.h"

#include <stdexcept>

namespace nacre::render {

bool aovBlendsAcrossSamples(Aov aov) {
    switch (aov) {
    case Aov::Position:
    case Aov::Normal:
    case Aov::Depth:
    case Aov::ClearcoatNormal:
    case Aov::AnisotropyDirection:
    case Aov::Node:
    case Aov::Material:
        return false;
    default:
        return true;
    }
}

FrameStats Supersampler::render(Renderer& renderer, const GpuScene& scene, const CameraView& view,
                                const LightSet& lights, const FrameSettings& settings,
                                const GpuEnvironment* environment, int samples) {
    return renderOffsets(renderer, scene, view, lights, settings, environment,
                         subpixelPattern(samples)); // throws below one sample
}

FrameStats Supersampler::renderOffsets(Renderer& renderer, const GpuScene& scene, const CameraView& view,
                                       const LightSet& lights, const FrameSettings& settings,
                                       const GpuEnvironment* environment, std::vector<glm::dvec2> pattern) {
    if (pattern.empty()) throw std::invalid_argument("Supersampler::renderOffsets: no offsets");
    const int samples = static_cast<int>(pattern.size());
    progressive_ = false; // the sums are this image's now
    renderer_ = &renderer;
    width_ = settings.width;
    height_ = settings.height;
    samples_ = samples;
    display_ = settings.output == Output::Display;
    const bool blends = settings.output != Output::AovImage || aovBlendsAcrossSamples(settings.aov);
    if (samples == 1 || !blends) {
        accumulated_ = false;
        const glm::dvec2 nearest = pattern[static_cast<std::size_t>(nearestToCenter(pattern))];
        return renderer.render(
            scene, nearest == glm::dvec2(0.0) ? view : jitteredView(view, nearest, width_, height_), lights,
            settings, environment);
    }

    accumulated_ = true;
    const double start = nowMs();
    FrameStats image;
    image.samples = samples;
    for (std::size_t i = 0; i < pattern.size(); ++i)
        addStats(image, addFrame(renderer, scene, view, lights, settings, environment, pattern[i], i == 0));
    if (display_) accumulator_.resolveDisplay(sum(), width_, height_, samples, image);
    image.frameMs = nowMs() - start;
    return image;
}

FrameStats Supersampler::addFrame(Renderer& renderer, const GpuScene& scene, const CameraView& view,
                                  const LightSet& lights, const FrameSettings& settings,
                                  const GpuEnvironment* environment, glm::dvec2 offset, bool first) {
    FrameSettings sample = settings;
    sample.postAa = PostAa::None; // the samples anti-alias the image; a post filter would blur it more
    sample.sampleSum = first ? SampleSum::First : SampleSum::Add;
    // The frame adds itself to the renderer's sum where its plan can (FramePlan::sumsSamples);
    // otherwise its output is added here, by one more full-screen pass.
    FrameStats frame =
        renderer.render(scene, jitteredView(view, offset, width_, height_), lights, sample, environment);
    rendererSums_ = renderer.lastPlan().sumsSamples;
    if (!rendererSums_) accumulator_.add(renderer.outputTexture(), width_, height_, first, frame);
    return frame;
}

void Supersampler::beginProgressive(int samples) {
    pattern_ = subpixelPattern(samples); // throws below one sample
    progressive_ = true;
    progressiveDone_ = 0;
}

FrameStats Supersampler::addSample(Renderer& renderer, const GpuScene& scene, const CameraView& view,
                                   const LightSet& lights, const FrameSettings& settings,
                                   const GpuEnvironment* environment) {
    if (!progressive_) throw std::logic_error("Supersampler::addSample before beginProgressive");
    if (progressiveDone_ >= pattern_.size())
        throw std::logic_error("Supersampler::addSample: the image has its samples already");
    if (settings.output != Output::Display)
        throw std::logic_error("Supersampler::addSample: progressive images are display images");
    const double start = nowMs();
    const std::size_t i = progressiveDone_;
    renderer_ = &renderer;
    width_ = settings.width;
    height_ = settings.height;
    display_ = true;
    accumulated_ = true;
    FrameStats frame = addFrame(renderer, scene, view, lights, settings, environment, pattern_[i], i == 0);
    ++progressiveDone_;
    samples_ = static_cast<int>(progressiveDone_);
    accumulator_.resolveDisplay(sum(), width_, height_, samples_, frame);
    frame.samples = samples_;
    frame.frameMs = nowMs() - start;
    return frame;
}

GLuint Supersampler::displayTexture() const {
    if (!accumulated_) return last().outputTexture();
    return accumulator_.display().name();
}

const gl::Texture& Supersampler::sum() const {
    return rendererSums_ ? renderer_->sampleSum() : accumulator_.sum();
}

const Renderer& Supersampler::last() const {
    if (!renderer_) throw std::logic_error("Supersampler: read before any image");
    return *renderer_;
}

std::vector<std::uint8_t> Supersampler::readDisplay() const {
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) *
                                     4);
    readDisplayInto(pixels.data());
    return pixels;
}

std::vector<float> Supersampler::readLinear() const {
    std::vector<float> values(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4);
    readLinearInto(values.data());
    return values;
}

void Supersampler::readDisplayInto(std::uint8_t* pixels) const {
    if (!accumulated_) {
        last().readDisplayInto(pixels);
        return;
    }
    if (!display_) throw std::logic_error("Supersampler::readDisplay: the last image is not a display image");
    accumulator_.readDisplayInto(pixels);
}

void Supersampler::readLinearInto(float* values) const {
    if (!accumulated_) {
        last().readLinearInto(values);
        return;
    }
    if (display_) throw std::logic_error("Supersampler::readLinear: the last image is a display image");
    SampleAccumulator::readMeanInto(sum(), width_, height_, samples_, values, 4);
}

std::size_t Supersampler::bytes() const {
    const std::size_t pixels = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    return accumulator_.bytes() + (rendererSums_ ? pixels * bytesPerPixel(SAMPLE_SUM_FORMAT) : 0);
}

} // namespace nacre::render
