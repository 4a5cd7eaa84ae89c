#pragma once
// The frame's results back on the CPU, rows top to bottom (GL stores the bottom row first).

#include "render/FrameTargets.h"

#include <cstdint>
#include <vector>

namespace nacre::render {

std::vector<std::uint8_t> readRgba8(const gl::Texture& texture, int width, int height); // RGBA8
std::vector<float> readRgba32f(const gl::Texture& texture, int width, int height);      // RGBA32F
// The first `channels` (1, 3 or 4) of a float texture: R, RGB or RGBA floats a pixel, rows top to bottom
// (a scalar AOV reads a quarter of the bytes).
std::vector<float> readFloatChannels(const gl::Texture& texture, int width, int height, int channels);
// The same into memory the caller owns (width * height * 4 bytes, or width * height * channels floats):
// the Python module reads straight into its numpy arrays.
void readRgba8Into(const gl::Texture& texture, int width, int height, std::uint8_t* pixels);
void readFloatChannelsInto(const gl::Texture& texture, int width, int height, int channels, float* values);

} // namespace nacre::render
