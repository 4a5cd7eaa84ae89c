#include "render/LightData.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nacre::render {
namespace {

// 3 lux on a white Lambertian surface facing the light gives a radiance of 3/pi ~ 0.95: bright but
// not clipped after the PBR Neutral tone mapper at 0 EV.
constexpr float DEFAULT_LIGHT_LUX = 3.0f;

} // namespace

// color * intensity per channel, saturating at the largest float, and 0 where the color is 0: an
// infinite intensity must neither make Inf (then 0 * Inf = NaN where the light does not reach) nor
// turn a black channel into NaN (docs/numerics.md).
glm::vec3 radiantIntensity(const glm::vec3& color, float intensity) {
    glm::vec3 result(0.0f);
    for (int c = 0; c < 3; ++c)
        if (color[c] > 0.0f && intensity > 0.0f)
            result[c] = static_cast<float>(std::min(static_cast<double>(color[c]) * intensity,
                                                    static_cast<double>(std::numeric_limits<float>::max())));
    return result;
}

GpuLight defaultDirectionalLight(const CameraView& view) {
    // In camera space the light travels forward (-Z), down and to the left: it comes from the upper
    // right, behind the viewer, so that the visible side of the scene is lit.
    const glm::dvec3 cameraSpaceDirection = glm::normalize(glm::dvec3(-0.35, -0.5, -1.0));
    const glm::vec3 direction = glm::vec3(glm::normalize(view.worldFromCamera * cameraSpaceDirection));
    GpuLight light{};
    light.directionType = glm::vec4(direction, static_cast<float>(LightType::Directional));
    light.intensityModel = glm::vec4(glm::vec3(DEFAULT_LIGHT_LUX), 0.0f);
    return light;
}

GpuLight paddingLight() {
    GpuLight light{};
    light.directionType = glm::vec4(0.0f, 0.0f, -1.0f, static_cast<float>(LightType::Point));
    light.spotCones = glm::vec4(-1.0f, 1.0f, 0.0f, 0.0f);
    light.classic = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
    return light; // position 0, range 0 (infinite), intensity 0, inverse-square model
}

GpuLight gpuLightFrom(const scene::Light& light, const glm::dmat4& world, const CameraView& view) {
    GpuLight gpu{};
    const glm::dvec3 worldPosition = glm::dvec3(world[3]);
    const glm::dvec3 back = glm::dvec3(world[2]);
    // KHR_lights_punctual: lights point down the node's -Z; a degenerate (zero-scale) node
    // keeps -Z of the world.
    const glm::dvec3 direction = glm::length(back) > 0.0 ? -glm::normalize(back) : glm::dvec3(0, 0, -1);
    LightType type = light.type == scene::Light::Type::Directional ? LightType::Directional
                     : light.type == scene::Light::Type::Spot      ? LightType::Spot
                                                                   : LightType::Point;
    gpu.positionRange = glm::vec4(glm::vec3(worldPosition - view.eye), light.range.value_or(0.0f));
    gpu.directionType = glm::vec4(glm::vec3(direction), static_cast<float>(type));
    gpu.intensityModel =
        glm::vec4(radiantIntensity(light.color, light.intensity), light.classicAttenuation ? 1.0f : 0.0f);
    gpu.spotCones = glm::vec4(std::cos(light.outerConeAngle), std::cos(light.innerConeAngle), 0.0f, 0.0f);
    gpu.classic = glm::vec4(light.classicAttenuation.value_or(glm::vec3(0.0f, 0.0f, 1.0f)), 0.0f);
    return gpu;
}

LightSet lightsFromScene(const scene::Scene& scene, const scene::FlatScene& flat, const CameraView& view) {
    LightSet set;
    for (const auto& instance : flat.lights)
        set.lights.push_back(
            gpuLightFrom(scene.lights.at(static_cast<std::size_t>(instance.light)), instance.world, view));
    return set;
}

LightBins binLightsToTiles(const std::vector<GpuLight>& lights, const CameraView& view, int width, int height,
                           int tileSize) {
    LightBins bins;
    bins.tilesX = (width + tileSize - 1) / tileSize;
    bins.tilesY = (height + tileSize - 1) / tileSize;
    const std::size_t tiles = static_cast<std::size_t>(bins.tilesX) * static_cast<std::size_t>(bins.tilesY);
    // Per light: its tile rectangle (x0, y0, x1, y1 inclusive), or x0 > x1 for none.
    struct Rect {
        int x0, y0, x1, y1;
    };
    std::vector<Rect> rects(lights.size(), Rect{1, 1, 0, 0});
    const glm::dmat3 cameraFromWorld = glm::transpose(view.worldFromCamera);
    const glm::dmat4 projection = glm::dmat4(view.projection);
    // A pixel's G-buffer position projects to its centre up to interpolation and rounding: a margin of
    // two pixels around the projected box keeps the rectangle conservative.
    constexpr double MARGIN_PIXELS = 2.0;
    std::vector<std::uint32_t> counts(tiles, 0);
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const GpuLight& light = lights[i];
        const double radius = light.classic.w;
        if (lightType(light) == LightType::Directional || !(radius < 1e15) ||
            !std::isfinite(light.positionRange.x + light.positionRange.y + light.positionRange.z)) {
            bins.global.push_back(static_cast<std::uint32_t>(i));
            continue;
        }
        // The sphere's box in camera space (x right, y up, looking down -z), its 8 corners projected.
        const glm::dvec3 center = cameraFromWorld * glm::dvec3(glm::vec3(light.positionRange));
        double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
        double wMin = 1e300, wMax = -1e300;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::dvec4 p(center.x + ((corner & 1) ? radius : -radius),
                               center.y + ((corner & 2) ? radius : -radius),
                               center.z + ((corner & 4) ? radius : -radius), 1.0);
            const glm::dvec4 clip = projection * p;
            wMin = std::min(wMin, clip.w);
            wMax = std::max(wMax, clip.w);
            if (clip.w > 0.0)
                for (int a = 0; a < 2; ++a) {
                    lo[a] = std::min(lo[a], clip[a] / clip.w);
                    hi[a] = std::max(hi[a], clip[a] / clip.w);
                }
        }
        // Visible points have w >= znear > 0 (perspective); orthographic w is 1 everywhere.
        if (wMax <= 0.0) continue; // wholly behind the eye plane: reaches nothing visible
        if (wMin <= 1e-9) {        // crosses the eye plane (or contains the eye): every tile
            bins.global.push_back(static_cast<std::uint32_t>(i));
            continue;
        }
        const double size[2] = {static_cast<double>(width), static_cast<double>(height)};
        const int limit[2] = {bins.tilesX - 1, bins.tilesY - 1};
        int first[2], last[2];
        bool empty = false;
        for (int a = 0; a < 2; ++a) {
            const double p0 = (lo[a] * 0.5 + 0.5) * size[a] - MARGIN_PIXELS;
            const double p1 = (hi[a] * 0.5 + 0.5) * size[a] + MARGIN_PIXELS;
            if (p1 < 0.0 || p0 >= size[a]) empty = true;
            first[a] =
                static_cast<int>(std::clamp(std::floor(p0 / tileSize), 0.0, static_cast<double>(limit[a])));
            last[a] =
                static_cast<int>(std::clamp(std::floor(p1 / tileSize), 0.0, static_cast<double>(limit[a])));
        }
        if (empty) continue;
        const std::size_t area = static_cast<std::size_t>(last[0] - first[0] + 1) *
                                 static_cast<std::size_t>(last[1] - first[1] + 1);
        if (2 * area >= tiles) {
            bins.global.push_back(static_cast<std::uint32_t>(i));
            continue;
        }
        rects[i] = Rect{first[0], first[1], last[0], last[1]};
        for (int y = first[1]; y <= last[1]; ++y)
            for (int x = first[0]; x <= last[0]; ++x) ++counts[static_cast<std::size_t>(y) * bins.tilesX + x];
    }
    bins.offsets.assign(tiles + 1, 0);
    for (std::size_t t = 0; t < tiles; ++t) bins.offsets[t + 1] = bins.offsets[t] + counts[t];
    bins.indices.resize(bins.offsets[tiles]);
    std::vector<std::uint32_t> cursor(bins.offsets.begin(), bins.offsets.end() - 1);
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const Rect& r = rects[i];
        for (int y = r.y0; y <= r.y1; ++y)
            for (int x = r.x0; x <= r.x1; ++x)
                bins.indices[cursor[static_cast<std::size_t>(y) * bins.tilesX + x]++] =
                    static_cast<std::uint32_t>(i);
    }
    return bins;
}

} // namespace nacre::render
