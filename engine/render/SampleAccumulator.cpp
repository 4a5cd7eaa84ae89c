#include "render/SampleAccumulator.h"

#include "render/Bindings.h"
#include "render/ReadBack.h"
#include "shading/Constants.h"

#include <stdexcept>

namespace nacre::render {
namespace {

constexpr GLenum SAMPLE_SUM_FORMAT = GL_RGBA32F;          // exact sums of 8-bit and float samples alike
constexpr GLenum SAMPLE_DISPLAY_FORMAT = GL_SRGB8_ALPHA8; // the display target's, so that PNGs read the same

const std::vector<gl::ShaderStage> ACCUMULATE_STAGES{{GL_VERTEX_SHADER, "fullscreen.vert"},
                                                     {GL_FRAGMENT_SHADER, "sample_accumulate.frag"}};
const std::vector<gl::ShaderStage> RESOLVE_STAGES{{GL_VERTEX_SHADER, "fullscreen.vert"},
                                                  {GL_FRAGMENT_SHADER, "sample_resolve.frag"}};

gl::Framebuffer framebufferOf(const gl::Texture& color, const char* what) {
    gl::Framebuffer framebuffer = gl::Framebuffer::create();
    glNamedFramebufferTexture(framebuffer.name(), GL_COLOR_ATTACHMENT0, color.name(), 0);
    framebuffer.checkComplete(what);
    return framebuffer;
}

} // namespace

SampleAccumulator::SampleAccumulator(std::filesystem::path shaderRoot)
    : programs_(std::move(shaderRoot)), emptyVertexArray_(gl::VertexArray::create()) {}

void SampleAccumulator::begin(int width, int height, SampleBlend blend) {
    if (!sum_ || width != width_ || height != height_) {
        displayPass_ = {};
        display_ = {};
        sumPass_ = {};
        sum_ = gl::Texture::create2D(SAMPLE_SUM_FORMAT, width, height, 1);
        sumPass_ = framebufferOf(sum_, "sample sum target");
        width_ = width;
        height_ = height;
    }
    blend_ = blend;
    samples_ = 0;
    resolved_ = false;
    state_.invalidate();
    state_.apply(PipelineState{}); // color writes on: the clear below honours the color mask
    constexpr float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearNamedFramebufferfv(sumPass_.name(), GL_COLOR, 0, zero);
}

void SampleAccumulator::add(GLuint source, FrameStats& stats) {
    if (!sum_) throw std::logic_error("SampleAccumulator::add before begin");
    const gl::Program& accumulate = programs_.get("sample_accumulate", ACCUMULATE_STAGES, {}, stats);
    glBindFramebuffer(GL_FRAMEBUFFER, sumPass_.name());
    glViewport(0, 0, width_, height_);
    glBindTextureUnit(unit(shading::SOURCE_IMAGE_UNIT), source);
    glUseProgram(accumulate.name());
    FrameStats pass;
    timer_.begin("sample_accumulate");
    PipelineState state;
    state.blend = true; // sum += sample
    state.blendSource = GL_ONE;
    state.blendDestination = GL_ONE;
    state_.invalidate(); // the frame between two samples set GL state this cache does not know
    state_.apply(state);
    glBindVertexArray(emptyVertexArray_.name());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    timer_.end(pass);
    state_.apply(PipelineState{});
    timer_.collect(pass);
    addPasses(stats, pass);
    ++samples_;
    resolved_ = false;
}

void SampleAccumulator::requireSamples(SampleBlend blend) const {
    if (samples_ == 0) throw std::logic_error("SampleAccumulator: read before any sample");
    if (blend != blend_) throw std::logic_error("SampleAccumulator: read as the other blend");
}

void SampleAccumulator::resolveDisplay(FrameStats& stats) {
    requireSamples(SampleBlend::Display);
    if (!display_) {
        display_ = gl::Texture::create2D(SAMPLE_DISPLAY_FORMAT, width_, height_, 1);
        displayPass_ = framebufferOf(display_, "sample display target");
    }
    const gl::Program& resolve = programs_.get("sample_resolve", RESOLVE_STAGES, {}, stats);
    resolve.set("uInverseSampleCount", 1.0f / static_cast<float>(samples_));
    glBindFramebuffer(GL_FRAMEBUFFER, displayPass_.name());
    glViewport(0, 0, width_, height_);
    glBindTextureUnit(unit(shading::SOURCE_IMAGE_UNIT), sum_.name());
    glUseProgram(resolve.name());
    FrameStats pass;
    timer_.begin("sample_resolve");
    PipelineState state;
    state.framebufferSrgb = true; // the store applies the sRGB curve, as the display target's does
    state_.invalidate();
    state_.apply(state);
    glBindVertexArray(emptyVertexArray_.name());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    timer_.end(pass);
    state_.apply(PipelineState{});
    timer_.collect(pass);
    addPasses(stats, pass);
    resolved_ = true;
}

void SampleAccumulator::readDisplayInto(std::uint8_t* pixels) const {
    requireSamples(SampleBlend::Display);
    if (!resolved_) throw std::logic_error("SampleAccumulator: read before resolveDisplay");
    readRgba8Into(display_, width_, height_, pixels);
}

void SampleAccumulator::readLinearInto(float* values, int channels) const {
    requireSamples(SampleBlend::Linear);
    readFloatChannelsInto(sum_, width_, height_, channels, values);
    const float scale = 1.0f / static_cast<float>(samples_);
    const std::size_t count = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) *
                              static_cast<std::size_t>(channels);
    for (std::size_t i = 0; i < count; ++i) values[i] *= scale;
}

std::size_t SampleAccumulator::bytes() const {
    const std::size_t pixels = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    return (sum_ ? pixels * 16 : 0) + (display_ ? pixels * 4 : 0);
}

} // namespace nacre::render
