#include "render/SampleAccumulator.h"

#include "render/Bindings.h"
#include "render/GBuffer.h"
#include "render/ReadBack.h"
#include "shading/Constants.h"

#include <stdexcept>

namespace nacre::render {
namespace {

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

void SampleAccumulator::fullScreen(GLuint framebuffer, const gl::Program& program, const PipelineState& state,
                                   const char* pass, FrameStats& stats) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    FrameStats timed;
    timer_.begin(pass);
    glUseProgram(program.name());
    state_.invalidate(); // the frame before set GL state this cache does not know
    state_.apply(state);
    glBindVertexArray(emptyVertexArray_.name());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    timer_.end(timed);
    state_.apply(PipelineState{});
    timer_.collect(timed);
    addPasses(stats, timed);
}

void SampleAccumulator::add(GLuint source, int width, int height, bool first, FrameStats& stats) {
    if (!sum_ || width != sumWidth_ || height != sumHeight_) {
        sumPass_ = {};
        sum_ = gl::Texture::create2D(SAMPLE_SUM_FORMAT, width, height, 1);
        sumPass_ = framebufferOf(sum_, "sample sum target");
        sumWidth_ = width;
        sumHeight_ = height;
    }
    glViewport(0, 0, width, height);
    if (first) {
        state_.invalidate();
        state_.apply(PipelineState{}); // color writes on: the clear honours the color mask
        constexpr float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        glClearNamedFramebufferfv(sumPass_.name(), GL_COLOR, 0, zero);
    }
    glBindTextureUnit(unit(shading::SOURCE_IMAGE_UNIT), source);
    PipelineState sumUp;
    sumUp.blend = true; // sum += sample
    sumUp.blendSource = GL_ONE;
    sumUp.blendDestination = GL_ONE;
    fullScreen(sumPass_.name(), programs_.get("sample_accumulate", ACCUMULATE_STAGES, {}, stats), sumUp,
               "sample_accumulate", stats);
}

void SampleAccumulator::resolveDisplay(const gl::Texture& sum, int width, int height, int sampleCount,
                                       FrameStats& stats) {
    if (!display_ || width != displayWidth_ || height != displayHeight_) {
        displayPass_ = {};
        display_ = gl::Texture::create2D(DISPLAY_FORMAT, width, height, 1);
        displayPass_ = framebufferOf(display_, "sample display target");
        displayWidth_ = width;
        displayHeight_ = height;
    }
    const gl::Program& resolve = programs_.get("sample_resolve", RESOLVE_STAGES, {}, stats);
    resolve.set("uInverseSampleCount", 1.0f / static_cast<float>(sampleCount));
    glViewport(0, 0, width, height);
    glBindTextureUnit(unit(shading::SOURCE_IMAGE_UNIT), sum.name());
    PipelineState store;
    store.framebufferSrgb = true; // the store applies the sRGB curve, as the display target's does
    fullScreen(displayPass_.name(), resolve, store, "sample_resolve", stats);
}

void SampleAccumulator::readDisplayInto(std::uint8_t* pixels) const {
    if (!display_) throw std::logic_error("SampleAccumulator: read before resolveDisplay");
    readRgba8Into(display_, displayWidth_, displayHeight_, pixels);
}

void SampleAccumulator::readMeanInto(const gl::Texture& sum, int width, int height, int sampleCount,
                                     float* values, int channels) {
    readFloatChannelsInto(sum, width, height, channels, values);
    const float scale = 1.0f / static_cast<float>(sampleCount);
    const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                              static_cast<std::size_t>(channels);
    for (std::size_t i = 0; i < count; ++i) values[i] *= scale;
}

std::size_t SampleAccumulator::bytes() const {
    return (sum_ ? static_cast<std::size_t>(sumWidth_) * static_cast<std::size_t>(sumHeight_) *
                       bytesPerPixel(SAMPLE_SUM_FORMAT)
                 : 0) +
           (display_ ? static_cast<std::size_t>(displayWidth_) * static_cast<std::size_t>(displayHeight_) *
                           bytesPerPixel(DISPLAY_FORMAT)
                     : 0);
}

} // namespace nacre::render
