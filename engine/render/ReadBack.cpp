#include "render/ReadBack.h"

#include "gl/GL.h"

#include <algorithm>

namespace nacre::render {
namespace {
// GL's first row is the bottom one; images are stored top row first. `channels` values a pixel.
template <typename T> void flipRows(T* pixels, int w, int h, int channels) {
    const std::size_t row = static_cast<std::size_t>(w) * static_cast<std::size_t>(channels);
    for (int y = 0; y < h / 2; ++y)
        std::swap_ranges(pixels + static_cast<std::size_t>(y) * row,
                         pixels + static_cast<std::size_t>(y + 1) * row,
                         pixels + static_cast<std::size_t>(h - 1 - y) * row);
}
std::size_t pixelsOf(int width, int height) {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}
} // namespace

void readRgba8Into(const gl::Texture& texture, int width, int height, std::uint8_t* pixels) {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(texture.name(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                      static_cast<GLsizei>(pixelsOf(width, height) * 4), pixels);
    flipRows(pixels, width, height, 4);
}

void readFloatChannelsInto(const gl::Texture& texture, int width, int height, int channels, float* values) {
    const GLenum format = channels == 1 ? GL_RED : channels == 3 ? GL_RGB : GL_RGBA;
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(
        texture.name(), 0, format, GL_FLOAT,
        static_cast<GLsizei>(pixelsOf(width, height) * static_cast<std::size_t>(channels) * sizeof(float)),
        values);
    flipRows(values, width, height, channels);
}

std::vector<std::uint8_t> readRgba8(const gl::Texture& texture, int width, int height) {
    std::vector<std::uint8_t> pixels(pixelsOf(width, height) * 4);
    readRgba8Into(texture, width, height, pixels.data());
    return pixels;
}

std::vector<float> readFloatChannels(const gl::Texture& texture, int width, int height, int channels) {
    std::vector<float> values(pixelsOf(width, height) * static_cast<std::size_t>(channels));
    readFloatChannelsInto(texture, width, height, channels, values.data());
    return values;
}

std::vector<float> readRgba32f(const gl::Texture& texture, int width, int height) {
    return readFloatChannels(texture, width, height, 4);
}

} // namespace nacre::render
