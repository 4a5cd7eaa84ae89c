#include "view/ChannelViewPass.h"

#include "render/Bindings.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

namespace nacre::view {
namespace {

constexpr int RANGE_GROUP = 8;  // channel_range.comp's local size
constexpr int RANGE_BLOCK = 16; // and the pixels a side of one invocation's block
struct RangeBlock {
    std::array<std::uint32_t, 3> lo, hi;
    std::uint32_t covered;
};

float fromKey(std::uint32_t key) {
    const std::uint32_t bits = (key & 0x80000000u) != 0u ? key & 0x7fffffffu : ~key;
    float value = 0.0f;
    static_assert(sizeof value == sizeof bits);
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

} // namespace

ChannelViewPass::ChannelViewPass(const std::filesystem::path& shaderRoot)
    : range_(gl::Program::build(shaderRoot, {{GL_COMPUTE_SHADER, "channel_range.comp"}}, {})),
      view_(gl::Program::build(
          shaderRoot, {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "channel_view.frag"}},
          {})),
      rangeBuffer_(gl::Buffer::create(sizeof(RangeBlock), nullptr, GL_DYNAMIC_STORAGE_BIT)),
      emptyVertexArray_(gl::VertexArray::create()) {}

ChannelRange ChannelViewPass::draw(render::Aov aov, GLuint linear, GLuint framebuffer, int width,
                                   int height) {
    const bool heat = aov == render::Aov::LightCount;
    const bool ranged = aov == render::Aov::Position || aov == render::Aov::Depth || heat;
    const RangeBlock cleared{{0xffffffffu, 0xffffffffu, 0xffffffffu}, {0u, 0u, 0u}, 0u};
    glNamedBufferSubData(rangeBuffer_.name(), 0, sizeof cleared, &cleared);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, render::unit(shading::CHANNEL_RANGE_BINDING),
                     rangeBuffer_.name());
    glBindTextureUnit(render::unit(shading::SOURCE_IMAGE_UNIT), linear);
    if (ranged) {
        const int span = RANGE_GROUP * RANGE_BLOCK;
        glUseProgram(range_.name());
        glDispatchCompute(static_cast<GLuint>((width + span - 1) / span),
                          static_cast<GLuint>((height + span - 1) / span), 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glUseProgram(view_.name());
    view_.set("uChannel", static_cast<int>(aov));
    glBindVertexArray(emptyVertexArray_.name());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    ChannelRange range;
    range.ranged = ranged;
    if (!ranged) return range;
    RangeBlock found{};
    glGetNamedBufferSubData(rangeBuffer_.name(), 0, sizeof found, &found);
    if (found.covered == 0) return range; // nothing covered: 0 to 0
    for (std::size_t c = 0; c < 3; ++c) {
        range.lo[c] = fromKey(found.lo[c]);
        range.hi[c] = fromKey(found.hi[c]);
    }
    if (heat) { // counts are >= 0: the ramp starts at 0 lights
        range.lo.fill(0.0f);
        range.hi.fill(std::max(range.hi[0], 0.0f));
    }
    return range;
}

} // namespace nacre::view
