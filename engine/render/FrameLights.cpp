#include "render/FrameLights.h"

#include "shading/Lights.h"

#include <algorithm>

namespace nacre::render {

LightSummary summarizeLights(const std::vector<GpuLight>& lights) {
    LightSummary summary;
    summary.count = lights.size();
    for (const GpuLight& light : lights) {
        const LightType type = lightType(light);
        summary.directional |= type == LightType::Directional;
        summary.point |= type == LightType::Point;
        summary.spot |= type == LightType::Spot;
        summary.local += type != LightType::Directional;
        summary.classic |= usesClassicAttenuation(light) && type != LightType::Directional;
    }
    return summary;
}

std::vector<GpuLight> withRadii(const std::vector<GpuLight>& lights, const FrameSettings& settings) {
    std::vector<GpuLight> result = lights;
    const float cutoff = settings.lightCutoff > 0.0f
                             ? shading::lightCutoffIlluminance(settings.lightCutoff, settings.exposureEv)
                             : 0.0f;
    for (GpuLight& light : result) {
        const float intensity =
            std::max({light.intensityModel.x, light.intensityModel.y, light.intensityModel.z});
        light.classic.w =
            lightType(light) == LightType::Directional
                ? shading::MAX_LIGHT_RADIUS
                : shading::lightRadius(intensity, light.positionRange.w, usesClassicAttenuation(light),
                                       glm::vec3(light.classic), cutoff);
    }
    return result;
}

FrameLights prepareFrameLights(const LightSet& lights, const FrameSettings& settings, bool splitForVolumes) {
    FrameLights frame;
    frame.all = withRadii(lights.lights, settings);
    if (!splitForVolumes) return frame;
    for (const GpuLight& light : frame.all) {
        // NaN radii are shaded full screen too (the comparison is false).
        if (lightType(light) == LightType::Directional || !(light.classic.w <= MAX_VOLUME_RADIUS))
            frame.fullScreen.push_back(light);
        else if (light.classic.w > 0.0f) // 0: its cut-off is above its intensity
            frame.volumes.push_back(light);
    }
    return frame;
}

} // namespace nacre::render
