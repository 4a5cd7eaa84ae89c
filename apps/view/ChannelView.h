#pragma once
// How the viewer shows one G-buffer channel: the AOV the Renderer resolved (Output::AovImage, the
// floats nacre-shot --aov writes) mapped to 8-bit sRGB for the screen. No shading: a value remap only.

#include "render/Renderer.h"

#include <cstdint>
#include <vector>

namespace nacre::view {

// `linear`: RGBA32F rows top to bottom, alpha = coverage. Background (alpha 0) shows dark grey.
//  normal                      n * 0.5 + 0.5
//  albedo, emissive            clamped to [0, 1], sRGB-encoded
//  roughness, metallic         the value as grey (linear, so 0.5 is mid-grey in the numbers)
//  position, depth             per channel, from the covered pixels' min to max
std::vector<std::uint8_t> channelToDisplay(render::Aov aov, const std::vector<float>& linear, int width, int height);

}  // namespace nacre::view
