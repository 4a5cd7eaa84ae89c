#pragma once
// Punctual lights as the lighting pass reads them (std430, mirrors GpuLight in lighting.frag),
// built from the scene's KHR_lights_punctual instances relative to the eye.

#include "render/CameraView.h"
#include "scene/Scene.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace nacre::render {

struct GpuLight {
    glm::vec4 positionRange;  // camera-relative position, range (<= 0: infinite)
    glm::vec4 directionType;  // direction the light points to, type (0 directional, 1 point, 2 spot)
    glm::vec4 intensityModel; // color * intensity, attenuation model (0 inverse square, 1 classic)
    glm::vec4 spotCones;      // cos(outer), cos(inner)
    glm::vec4 classic;        // kc, kl, kq
};
static_assert(sizeof(GpuLight) == 80, "GpuLight must match the std430 layout of lighting.frag");

enum class LightType { Directional = 0, Point = 1, Spot = 2 };
// The type and attenuation model a GpuLight carries as floats (directionType.w, intensityModel.w).
inline LightType lightType(const GpuLight& light) {
    return static_cast<LightType>(static_cast<int>(light.directionType.w));
}
inline bool usesClassicAttenuation(const GpuLight& light) {
    return light.intensityModel.w > 0.5f;
}

struct LightSet {
    std::vector<GpuLight> lights; // the light-type variants come from these (render::summarizeLights)
};

// One KHR_lights_punctual light at `world` (it points down the frame's -Z), relative to the view's eye.
GpuLight gpuLightFrom(const scene::Light& light, const glm::dmat4& world, const CameraView& view);

// The scene's lights, relative to the view's eye (world positions composed in double).
LightSet lightsFromScene(const scene::Scene& scene, const scene::FlatScene& flat, const CameraView& view);

// Lights binned to screen tiles on the CPU (docs/lights.md, "CPU binning"): each light's sphere of
// influence (positionRange.xyz, classic.w) is projected to a conservative screen rectangle with the
// view; `global` holds the lights that must be tested in every tile (directional lights, spheres that
// cross the eye plane, rectangles covering at least half the tiles), `offsets` / `indices` a CSR list
// per tile (tile = y * tilesX + x, y from the bottom row as gl_FragCoord), ascending light order.
// Lights whose sphere is wholly behind the eye plane or off screen are in no list.
struct LightBins {
    int tilesX = 0, tilesY = 0;
    std::vector<std::uint32_t> global;
    std::vector<std::uint32_t> offsets; // tilesX * tilesY + 1
    std::vector<std::uint32_t> indices;
};
// `lights` with their radius already in classic.w; tileSize in pixels.
LightBins binLightsToTiles(const std::vector<GpuLight>& lights, const CameraView& view, int width, int height,
                           int tileSize);

// The light a scene without lights gets: one directional light of DEFAULT_LIGHT_LUX, coming from
// above and to the right of the camera.
GpuLight defaultDirectionalLight(const CameraView& view);

// The light that pads each tile's list to a whole group of 4 (light_cull.comp), so that the tiled
// loop of lighting.frag evaluates 4 lights a group with no remainder test: on llvmpipe the remainder's
// per-lane loop mask cost the 4096-light lighting pass more (about 14 %) than the padding's extra
// evaluations (docs/performance.md). A point light at the eye with no intensity and an infinite range:
// its attenuation is finite (the distance is clamped, lights.glsl) and its contribution exactly 0, so
// the sum it is added to keeps its bits. Uploaded after the frame's lights, at index lights.size().
GpuLight paddingLight();

// color * intensity per channel as GpuLight holds it: saturating at the largest float, and 0 where
// the color (or the intensity) is 0, so an infinite intensity never makes NaN (docs/numerics.md).
glm::vec3 radiantIntensity(const glm::vec3& color, float intensity);

} // namespace nacre::render
