#include "environment/Prefilter.h"

#include "shading/BrdfTerms.h"
#include "shading/Ibl.h"

#include <algorithm>
#include <cmath>

namespace nacre::environment {

glm::vec3 sampleEnvironment(const EnvironmentMap& map, const glm::vec3& direction) {
    const glm::vec2 uv = uvFromDirection(direction);
    const float x = uv.x * static_cast<float>(map.width) - 0.5f,
                y = uv.y * static_cast<float>(map.height) - 0.5f;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
    auto texel = [&](int tx, int ty) {
        tx = ((tx % map.width) + map.width) % map.width;
        ty = std::clamp(ty, 0, map.height - 1);
        return map.at(tx, ty);
    };
    return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), fx),
                    glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), fx), fy);
}

glm::vec3 prefilteredRadianceReference(const EnvironmentMap& map, const glm::vec3& reflected,
                                       float perceptualRoughness, int samples) {
    const glm::vec3 n = glm::normalize(reflected);
    const glm::vec3 tangent =
        std::abs(n.z) < 0.999f ? glm::normalize(glm::cross(glm::vec3(0, 0, 1), n)) : glm::vec3(1, 0, 0);
    const glm::vec3 bitangent = glm::cross(n, tangent);
    const float alpha = shading::alphaFromPerceptualRoughness(perceptualRoughness);
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    for (int i = 0; i < samples; ++i) {
        const glm::vec3 local = shading::importanceSampleGgx(
            shading::hammersley(static_cast<unsigned>(i), static_cast<unsigned>(samples)), alpha);
        const glm::vec3 h = tangent * local.x + bitangent * local.y + n * local.z;
        const glm::vec3 l = 2.0f * glm::dot(n, h) * h - n;
        const float NdotL = glm::dot(n, l);
        if (NdotL <= 0.0f) continue;
        sum += glm::dvec3(sampleEnvironment(map, l)) * static_cast<double>(NdotL);
        weight += NdotL;
    }
    return weight > 0.0 ? glm::vec3(sum / weight) : glm::vec3(0.0f);
}

} // namespace nacre::environment
