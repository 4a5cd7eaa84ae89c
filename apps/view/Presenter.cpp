#include "view/Presenter.h"

#include <algorithm>

namespace nacre::view {

Presenter::Presenter() : framebuffer_(gl::Framebuffer::create()) {}

void Presenter::resize(int width, int height) {
    if (width == width_ && height == height_) return;
    image_ = gl::Texture::create2D(GL_RGBA8, width, height);
    outputView_.reset();
    width_ = width;
    height_ = height;
    attach(image_.name());
    showEmpty();
}

void Presenter::attach(GLuint texture) {
    glNamedFramebufferTexture(framebuffer_.name(), GL_COLOR_ATTACHMENT0, texture, 0);
    shown_ = texture;
}

void Presenter::showTexture(GLuint displayTexture) {
    // A new view each time: the Renderer may have replaced its target (a new size, scene or path),
    // and a view keeps the storage it was made from.
    GLuint view = 0;
    glGenTextures(1, &view); // glTextureView wants a name never bound: glGen*, not glCreate*
    glTextureView(view, GL_TEXTURE_2D, displayTexture, GL_RGBA8, 0, 1, 0, 1);
    outputView_ = gl::Texture(view);
    attach(outputView_.name());
    empty_ = false;
}

GLuint Presenter::drawTarget(bool keepShown) {
    if (keepShown && shown_ != image_.name())
        glCopyImageSubData(shown_, GL_TEXTURE_2D, 0, 0, 0, 0, image_.name(), GL_TEXTURE_2D, 0, 0, 0, 0,
                           width_, height_, 1);
    attach(image_.name());
    empty_ = false;
    return framebuffer_.name();
}

void Presenter::showEmpty() {
    attach(image_.name());
    const GLubyte grey[4] = {32, 32, 32, 255};
    glClearTexImage(image_.name(), 0, GL_RGBA, GL_UNSIGNED_BYTE, grey);
    empty_ = true;
}

void Presenter::blitToWindow() const {
    glBlitNamedFramebuffer(framebuffer_.name(), 0, 0, 0, width_, height_, 0, 0, width_, height_,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

std::vector<std::uint8_t> Presenter::presentedAlpha() const {
    const std::size_t count = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    std::vector<std::uint8_t> alpha(count, 0);
    if (empty_) return alpha;
    std::vector<std::uint8_t> rgba(count * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(shown_, 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(rgba.size()), rgba.data());
    const std::size_t width = static_cast<std::size_t>(width_);
    for (std::size_t y = 0; y < static_cast<std::size_t>(height_); ++y) // GL's rows are bottom-first
        for (std::size_t x = 0; x < width; ++x)
            alpha[y * width + x] = rgba[4 * ((static_cast<std::size_t>(height_) - 1 - y) * width + x) + 3];
    return alpha;
}

} // namespace nacre::view
