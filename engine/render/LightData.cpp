#include "render/LightData.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nacre::render {
namespace {

// 3 lux on a white Lambertian surface facing the light gives a radiance of 3/pi ~ 0.95: bright but
// not clipped after the PBR Neutral tone mapper at 0 EV.
constexpr float DEFAULT_LIGHT_LUX = 3.0f;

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

void noteType(LightSet& set, LightType type) {
    set.hasDirectional |= type == LightType::Directional;
    set.hasPoint |= type == LightType::Point;
    set.hasSpot |= type == LightType::Spot;
}

}  // namespace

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

LightSet lightsFromScene(const scene::Scene& scene, const scene::FlatScene& flat, const CameraView& view) {
    LightSet set;
    for (const auto& instance : flat.lights) {
        const auto& light = scene.lights.at(static_cast<std::size_t>(instance.light));
        GpuLight gpu{};
        const glm::dvec3 worldPosition = glm::dvec3(instance.world[3]);
        const glm::dvec3 back = glm::dvec3(instance.world[2]);
        // KHR_lights_punctual: lights point down the node's -Z; a degenerate (zero-scale) node
        // keeps -Z of the world.
        const glm::dvec3 direction = glm::length(back) > 0.0 ? -glm::normalize(back) : glm::dvec3(0, 0, -1);
        LightType type = light.type == scene::Light::Type::Directional ? LightType::Directional
                         : light.type == scene::Light::Type::Spot      ? LightType::Spot
                                                                       : LightType::Point;
        gpu.positionRange = glm::vec4(glm::vec3(worldPosition - view.eye), light.range.value_or(0.0f));
        gpu.directionType = glm::vec4(glm::vec3(direction), static_cast<float>(type));
        gpu.intensityModel = glm::vec4(radiantIntensity(light.color, light.intensity), light.classicAttenuation ? 1.0f : 0.0f);
        gpu.spotCones = glm::vec4(std::cos(light.outerConeAngle), std::cos(light.innerConeAngle), 0.0f, 0.0f);
        gpu.classic = glm::vec4(light.classicAttenuation.value_or(glm::vec3(0.0f, 0.0f, 1.0f)), 0.0f);
        set.hasClassic |= light.classicAttenuation.has_value();
        noteType(set, type);
        set.lights.push_back(gpu);
    }
    return set;
}

}  // namespace nacre::render
