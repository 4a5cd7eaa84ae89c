#include "render/Supersampler.h"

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
    const std::vector<glm::dvec2> pattern = subpixelPattern(samples); // throws below one sample
    renderer_ = &renderer;
    width_ = settings.width;
    height_ = settings.height;
    const bool blends = settings.output != Output::AovImage || aovBlendsAcrossSamples(settings.aov);
    if (samples == 1 || !blends) {
        accumulated_ = false;
        const glm::dvec2 nearest = pattern[static_cast<std::size_t>(nearestToCenter(pattern))];
        return renderer.render(scene, samples == 1 ? view : jitteredView(view, nearest, width_, height_),
                               lights, settings, environment);
    }

    accumulated_ = true;
    const double start = nowMs();
    const SampleBlend blend = settings.output == Output::Display ? SampleBlend::Display : SampleBlend::Linear;
    accumulator_.begin(width_, height_, blend);
    FrameStats image;
    image.samples = samples;
    for (const glm::dvec2& offset : pattern) {
        FrameStats frame = renderer.render(scene, jitteredView(view, offset, width_, height_), lights,
                                           settings, environment);
        accumulator_.add(renderer.outputTexture(), frame);
        addStats(image, frame);
    }
    if (blend == SampleBlend::Display) accumulator_.resolveDisplay(image);
    image.frameMs = nowMs() - start;
    return image;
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
    if (accumulated_) {
        accumulator_.readDisplayInto(pixels);
        return;
    }
    last().readDisplayInto(pixels);
}

void Supersampler::readLinearInto(float* values) const {
    if (accumulated_) {
        accumulator_.readLinearInto(values, 4);
        return;
    }
    last().readLinearInto(values);
}

} // namespace nacre::render
