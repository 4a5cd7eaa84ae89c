#pragma once
// How a rendered frame reaches the window without leaving the GPU. The final image is blitted
// straight from the Renderer's display texture (Renderer::outputTexture), through an RGBA8 view of
// it, so that the blit copies its bytes with no sRGB conversion; the G-buffer channel views
// (ChannelViewPass.h), the empty window's grey, and the final image under the culling overlay are
// drawn into the presenter's own RGBA8 image instead. Rows stay bottom-first, as GL stores them, from
// the Renderer to the window: the blit flips nothing. Pixels come back to the CPU only for a
// screenshot (presentedAlpha).

#include "gl/Objects.h"

#include <cstdint>
#include <vector>

namespace nacre::view {

class Presenter {
  public:
    Presenter();

    // Sizes the presenter's image (width x height, the frame's size); a new size drops what was shown.
    void resize(int width, int height);
    int width() const { return width_; }
    int height() const { return height_; }

    // Shows `displayTexture` (SRGB8_ALPHA8 or RGBA8, the frame's size, immutable storage) as it is.
    void showTexture(GLuint displayTexture);
    // Shows the presenter's image and returns a framebuffer with it as colour attachment 0, to draw
    // into; keepShown: a copy of what is shown now first (the final image under the overlay).
    GLuint drawTarget(bool keepShown = false);
    // Shows the empty window's dark grey (the G-buffer views' background), uncovered.
    void showEmpty();

    // Blits what is shown to the window's back buffer (framebuffer 0) at its lower-left corner.
    void blitToWindow() const;
    // The alpha of what is shown, rows top to bottom (a screenshot's coverage); 0 for showEmpty.
    std::vector<std::uint8_t> presentedAlpha() const;

  private:
    void attach(GLuint texture);

    gl::Texture image_;      // RGBA8, the presenter's own
    gl::Texture outputView_; // RGBA8 view of the Renderer's display texture
    gl::Framebuffer framebuffer_;
    GLuint shown_ = 0; // image_ or outputView_
    bool empty_ = true;
    int width_ = 0, height_ = 0;
};

} // namespace nacre::view
