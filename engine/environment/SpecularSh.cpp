#include "environment/SpecularSh.h"

#include "environment/ShProjection.h"
#include "math/SphericalHarmonics.h"
#include "shading/BrdfTerms.h"

#include <algorithm>
#include <cmath>

namespace nacre::environment {

std::vector<double> ggxZonalMoments(float perceptualRoughness, int order) {
    const float alpha = shading::alphaFromPerceptualRoughness(perceptualRoughness);
    std::vector<double> moments(static_cast<std::size_t>(order + 1), 0.0);
    double total = 0.0;
    // Midpoint rule in theta over [0, pi/2]; the lobe of r >= 0.3 is resolved by 4096 steps.
    constexpr int STEPS = 4096;
    const double pi = 3.14159265358979323846;
    for (int i = 0; i < STEPS; ++i) {
        const double theta = (i + 0.5) * (pi / 2.0) / STEPS;
        const double w = shading::D_GGX(static_cast<float>(std::cos(theta / 2.0)), alpha) * std::cos(theta) *
                         std::sin(theta);
        total += w;
        const double x = std::cos(theta);
        double previous = 1.0, current = x; // P_0, P_1
        moments[0] += w;
        if (order >= 1) moments[1] += w * x;
        for (int l = 2; l <= order; ++l) {
            const double next = ((2.0 * l - 1.0) * x * current - (l - 1.0) * previous) / l;
            previous = current;
            current = next;
            moments[static_cast<std::size_t>(l)] += w * current;
        }
    }
    for (auto& m : moments) m /= total;
    return moments;
}

std::vector<float> ggxZonalTable() {
    std::vector<float> table;
    for (int step = 0; step < GGX_ZONAL_ROUGHNESS_STEPS; ++step) {
        const auto moments = ggxZonalMoments(
            static_cast<float>(step) / static_cast<float>(GGX_ZONAL_ROUGHNESS_STEPS - 1), math::MAX_SH_ORDER);
        for (double m : moments) table.push_back(static_cast<float>(m));
    }
    return table;
}

glm::vec3 specularFromSh(const std::vector<glm::vec3>& radiance, int order, const glm::vec3& reflected,
                         float perceptualRoughness) {
    const auto moments = ggxZonalMoments(perceptualRoughness, order);
    const auto y = math::evaluateSh(glm::normalize(reflected), order);
    glm::dvec3 sum(0.0);
    for (int l = 0; l <= order; ++l)
        for (int m = -l; m <= l; ++m) {
            const auto i = static_cast<std::size_t>(math::shIndex(l, m));
            sum += moments[static_cast<std::size_t>(l)] * static_cast<double>(y[i]) * glm::dvec3(radiance[i]);
        }
    return glm::max(glm::vec3(sum), glm::vec3(0.0f));
}

namespace {
// The prefiltered radiance by brute force over every texel of the map, with the same lobe weight w:
// exact (no sampling noise, which a few small bright lights would make large) and fast enough for the
// 64 directions and 6 roughness steps of a threshold search.
glm::vec3 prefilteredBruteForce(const EnvironmentMap& map, const glm::vec3& reflected,
                                float perceptualRoughness) {
    const float alpha = shading::alphaFromPerceptualRoughness(perceptualRoughness);
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    for (int y = 0; y < map.height; ++y) {
        const double solidAngle = texelSolidAngle(y, map.width, map.height);
        for (int x = 0; x < map.width; ++x) {
            const float cosine = glm::dot(texelDirection(x, y, map.width, map.height), reflected);
            if (cosine <= 0.0f) continue;
            const float halfCosine = std::sqrt(0.5f * (1.0f + cosine)); // cos(theta / 2)
            const double w = shading::D_GGX(halfCosine, alpha) * cosine * solidAngle;
            sum += w * glm::dvec3(map.at(x, y));
            weight += w;
        }
    }
    return weight > 0.0 ? glm::vec3(sum / weight) : glm::vec3(0.0f);
}
} // namespace

double specularShErrorPercent(const EnvironmentMap& map, const std::vector<glm::vec3>& radiance, int order,
                              float perceptualRoughness) {
    const auto directions = fibonacciDirections(64);
    std::vector<double> reference, approximation;
    double mean = 0.0;
    for (const auto& d : directions) {
        const glm::vec3 p = prefilteredBruteForce(map, d, perceptualRoughness);
        const glm::vec3 s = specularFromSh(radiance, order, d, perceptualRoughness);
        reference.push_back(0.2126 * p.x + 0.7152 * p.y + 0.0722 * p.z);
        approximation.push_back(0.2126 * s.x + 0.7152 * s.y + 0.0722 * s.z);
        mean += reference.back() / static_cast<double>(directions.size());
    }
    double error = 0.0;
    for (std::size_t i = 0; i < reference.size(); ++i)
        error += std::abs(approximation[i] - reference[i]) / std::max(reference[i], 0.05 * mean + 1e-30);
    return 100.0 * error / static_cast<double>(reference.size());
}

EnvironmentMap downsampledForReference(const EnvironmentMap& map) {
    EnvironmentMap result = map;
    while (result.width > 256 && result.height % 2 == 0 && result.width % 2 == 0) {
        const int w = result.width / 2, h = result.height / 2;
        std::vector<glm::vec3> texels(static_cast<std::size_t>(w * h));
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                // Area-weighted by the rows' solid angles, so the poles do not gain weight.
                const double a0 = texelSolidAngle(2 * y, result.width, result.height);
                const double a1 = texelSolidAngle(2 * y + 1, result.width, result.height);
                const glm::dvec3 top =
                    glm::dvec3(result.at(2 * x, 2 * y)) + glm::dvec3(result.at(2 * x + 1, 2 * y));
                const glm::dvec3 bottom =
                    glm::dvec3(result.at(2 * x, 2 * y + 1)) + glm::dvec3(result.at(2 * x + 1, 2 * y + 1));
                texels[static_cast<std::size_t>(y * w + x)] =
                    glm::vec3((top * a0 + bottom * a1) / (2.0 * (a0 + a1)));
            }
        result.width = w;
        result.height = h;
        result.texels = std::move(texels);
    }
    return result;
}

float specularShRoughnessThreshold(const EnvironmentMap& map, const std::vector<glm::vec3>& radiance,
                                   int order) {
    float threshold = 2.0f;
    for (int step = 10; step >= 5; --step) { // r = 1.0 down to 0.5
        const float roughness = static_cast<float>(step) / 10.0f;
        if (specularShErrorPercent(map, radiance, order, roughness) > SPECULAR_SH_MAX_ERROR_PERCENT) break;
        threshold = roughness;
    }
    return threshold;
}

} // namespace nacre::environment
