#pragma once
// The frame's results back on the CPU, rows top to bottom (GL stores the bottom row first).

#include "render/FrameTargets.h"

#include <cstdint>
#include <vector>

namespace nacre::render {

std::vector<std::uint8_t> readRgba8(const gl::Texture& texture, int width, int height); // RGBA8
std::vector<float> readRgba32f(const gl::Texture& texture, int width, int height);      // RGBA32F

} // namespace nacre::render
