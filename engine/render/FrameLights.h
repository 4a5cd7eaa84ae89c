#pragma once
// A frame's lights as the passes use them, prepared once per frame on the CPU: each light with its
// radius of influence for this frame's exposure and cut-off (classic.w), which lights the light-type
// variants need, and, for stenciled light volumes, the split into full-screen and volume lights.

#include "render/FrameSettings.h"
#include "render/LightData.h"

#include <cstddef>
#include <vector>

namespace nacre::render {

// A light of a radius above this is shaded full screen rather than as a volume: a volume's vertices
// are camera-relative floats, and at 1e6 m their spacing is 0.06 m, still far below any such radius
// (unbounded lights have MAX_LIGHT_RADIUS).
inline constexpr float MAX_VOLUME_RADIUS = 1e6f;

// What a list of lights holds, which chooses a program's light-type variant (HAS_DIRECTIONAL, ...).
struct LightSummary {
    std::size_t count = 0;
    std::size_t local = 0; // point and spot lights
    bool directional = false, point = false, spot = false;
    bool classic = false; // a point or spot light with the classic (kc, kl, kq) attenuation
};
LightSummary summarizeLights(const std::vector<GpuLight>& lights);

struct FrameLights {
    std::vector<GpuLight> all; // every light, with its radius of influence in classic.w
    // LightCulling::Volumes only: the lights of the full-screen pass (directional ones, and radii above
    // MAX_VOLUME_RADIUS) and the lights drawn as volumes (a radius of 0 reaches nothing: in neither).
    std::vector<GpuLight> fullScreen, volumes;
};

// The radius of influence of each light for this frame (classic.w).
std::vector<GpuLight> withRadii(const std::vector<GpuLight>& lights, const FrameSettings& settings);
// splitForVolumes: also fill fullScreen and volumes.
FrameLights prepareFrameLights(const LightSet& lights, const FrameSettings& settings, bool splitForVolumes);

} // namespace nacre::render
