#pragma once
// How the viewer shows one G-buffer channel: the AOV the Renderer resolved (Output::AovImage, the
// floats nacre-shot --aov writes) mapped to 8-bit sRGB for the screen. No shading: a value remap only.
// The viewer maps on the GPU (ChannelViewPass.h, shaders/channel_view.frag); this is the same mapping
// on the CPU, its twin and reference, and the heat ramp the panel's legend draws.

#include "render/Renderer.h"

#include <array>
#include <cstdint>
#include <vector>

namespace nacre::view {

// What a ranged mapping spanned (the panel's legend): per channel, the covered pixels' min and max.
struct ChannelRange {
    bool ranged = false; // position, depth and light-count only
    std::array<float, 3> lo{}, hi{};
};

// `linear`: RGBA32F rows top to bottom, alpha = coverage. Background (alpha 0) shows dark grey.
//  normal                      n * 0.5 + 0.5
//  albedo, emissive            clamped to [0, 1], sRGB-encoded
//  roughness, metallic         the value as grey (linear, so 0.5 is mid-grey in the numbers)
//  position, depth             per channel, from the covered pixels' min to max
//  light-count                 count / (the frame's largest count) through heatRamp: 0 lights is
//                              the ramp's near-black, the largest count its pale yellow
std::vector<std::uint8_t> channelToDisplay(render::Aov aov, const std::vector<float>& linear, int width,
                                           int height, ChannelRange* range = nullptr);

// The heat map's ramp: matplotlib's "inferno" at 11 stops (t = 0, 0.1, ..., 1), interpolated
// linearly between them in sRGB. Perceptually uniform and monotonic in lightness, so a brighter pixel
// always means more lights, and readable by colour-blind viewers; its dark end (0, 0, 4) is darker
// than the background's grey, so covered pixels with no light still read as covered.
std::array<std::uint8_t, 3> heatRamp(float t);

} // namespace nacre::view
