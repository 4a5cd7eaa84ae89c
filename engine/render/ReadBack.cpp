#include "render/ReadBack.h"

#include "gl/GL.h"

#include <algorithm>

namespace nacre::render {
namespace {
// GL's first row is the bottom one; images are stored top row first. RGBA, 4 values a pixel.
template <typename T> void flipRows(std::vector<T>& pixels, int w, int h, int channels = 4) {
    const std::size_t row = static_cast<std::size_t>(w) * static_cast<std::size_t>(channels);
    for (int y = 0; y < h / 2; ++y)
        std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(y * row),
                         pixels.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                         pixels.begin() + static_cast<std::ptrdiff_t>((h - 1 - y) * row));
}
} // namespace

std::vector<std::uint8_t> readRgba8(const gl::Texture& texture, int width, int height) {
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(texture.name(), 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(pixels.size()),
                      pixels.data());
    flipRows(pixels, width, height);
    return pixels;
}

std::vector<float> readFloatChannels(const gl::Texture& texture, int width, int height, int channels) {
    const GLenum format = channels == 1 ? GL_RED : channels == 3 ? GL_RGB : GL_RGBA;
    if (format == GL_RGBA) return readRgba32f(texture, width, height);
    std::vector<float> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                              static_cast<std::size_t>(channels));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(texture.name(), 0, format, GL_FLOAT,
                      static_cast<GLsizei>(pixels.size() * sizeof(float)), pixels.data());
    flipRows(pixels, width, height, channels);
    return pixels;
}

std::vector<float> readRgba32f(const gl::Texture& texture, int width, int height) {
    std::vector<float> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(texture.name(), 0, GL_RGBA, GL_FLOAT,
                      static_cast<GLsizei>(pixels.size() * sizeof(float)), pixels.data());
    flipRows(pixels, width, height);
    return pixels;
}

} // namespace nacre::render
