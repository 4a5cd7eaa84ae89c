#pragma once
// The G-buffer channel views on the GPU: the AOV image the Renderer resolved (Output::AovImage,
// RGBA32F) remapped to bytes for the screen by shaders/channel_view.frag into the viewer's RGBA8
// image, the range of the position, depth and light-count views found by shaders/channel_range.comp.
// The mapping is view::channelToDisplay's (ChannelView.h), its CPU twin; nothing is read back but the
// range, seven numbers, for the panel's legend.

#include "gl/Objects.h"
#include "gl/Program.h"
#include "render/FrameSettings.h"
#include "view/ChannelView.h"

#include <filesystem>

namespace nacre::view {

class ChannelViewPass {
  public:
    // Builds both programs now (gl::ShaderCompileError on failure), as the culling overlay does: a
    // shader reload finds a broken one when it makes the pass.
    explicit ChannelViewPass(const std::filesystem::path& shaderRoot);

    // Draws `aov` from `linear` (width x height, rows bottom-first as GL stores them) into colour
    // attachment 0 of `framebuffer`, the same size; returns what a ranged mapping spanned.
    ChannelRange draw(render::Aov aov, GLuint linear, GLuint framebuffer, int width, int height);

  private:
    gl::Program range_, view_;
    gl::Buffer rangeBuffer_;
    gl::VertexArray emptyVertexArray_;
};

} // namespace nacre::view
