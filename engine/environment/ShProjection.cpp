#include "environment/ShProjection.h"

#include "math/SphericalHarmonics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nacre::environment {

std::vector<glm::vec3> projectSh(const EnvironmentMap& map, int order) {
    const int count = math::shCoefficientCount(order);
    std::vector<glm::dvec3> sum(static_cast<std::size_t>(count), glm::dvec3(0.0));
    std::vector<float> y(static_cast<std::size_t>(count));
    for (int row = 0; row < map.height; ++row) {
        const double solidAngle = texelSolidAngle(row, map.width, map.height);
        for (int x = 0; x < map.width; ++x) {
            const glm::dvec3 radiance = glm::dvec3(map.at(x, row)) * solidAngle;
            if (radiance == glm::dvec3(0.0)) continue;
            math::evaluateSh(texelDirection(x, row, map.width, map.height), order, y.data());
            for (int i = 0; i < count; ++i)
                sum[static_cast<std::size_t>(i)] +=
                    radiance * static_cast<double>(y[static_cast<std::size_t>(i)]);
        }
    }
    std::vector<glm::vec3> coefficients(sum.size());
    for (std::size_t i = 0; i < sum.size(); ++i) coefficients[i] = glm::vec3(sum[i]);
    return coefficients;
}

BruteForceIrradiance::BruteForceIrradiance(const EnvironmentMap& map) {
    for (int row = 0; row < map.height; ++row) {
        const double solidAngle = texelSolidAngle(row, map.width, map.height);
        for (int x = 0; x < map.width; ++x) {
            const glm::vec3 radiance = map.at(x, row);
            if (radiance == glm::vec3(0.0f)) continue;
            directions_.push_back(texelDirection(x, row, map.width, map.height));
            weightedRadiance_.push_back(glm::vec3(glm::dvec3(radiance) * solidAngle));
        }
    }
}

glm::vec3 BruteForceIrradiance::operator()(const glm::vec3& n) const {
    glm::dvec3 sum(0.0);
    for (std::size_t i = 0; i < directions_.size(); ++i) {
        const float cosine = glm::dot(n, directions_[i]);
        if (cosine > 0.0f) sum += glm::dvec3(weightedRadiance_[i] * cosine);
    }
    return glm::vec3(sum);
}

std::vector<glm::vec3> fibonacciDirections(int count) {
    std::vector<glm::vec3> directions;
    const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double z = 1.0 - (2.0 * i + 1.0) / count;
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        const double phi = golden * i;
        directions.emplace_back(static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)),
                                static_cast<float>(z));
    }
    return directions;
}

namespace {
float luminance(const glm::vec3& c) {
    return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
}
} // namespace

std::vector<float> referenceLuminance(const BruteForceIrradiance& brute,
                                      const std::vector<glm::vec3>& normals) {
    std::vector<float> reference;
    for (const auto& n : normals) reference.push_back(luminance(brute(n)));
    return reference;
}

IrradianceError measureIrradianceError(const std::vector<glm::vec3>& radiance, int order,
                                       const shading::ShWindow& window, const std::vector<glm::vec3>& normals,
                                       const std::vector<float>& reference) {
    double meanReference = 0.0;
    for (float value : reference) meanReference += value;
    meanReference /= static_cast<double>(reference.size());
    const double floor = std::max(IRRADIANCE_ERROR_FLOOR * meanReference, 1e-30);
    IrradianceError error;
    for (std::size_t i = 0; i < normals.size(); ++i) {
        const float value =
            luminance(glm::max(shading::shIrradiance(radiance, order, window, normals[i]), glm::vec3(0.0f)));
        const double relative =
            std::abs(value - reference[i]) / std::max(static_cast<double>(reference[i]), floor);
        error.meanPercent += 100.0 * relative / static_cast<double>(normals.size());
        error.maxPercent = std::max(error.maxPercent, 100.0 * relative);
    }
    return error;
}

float minimumIrradiance(const std::vector<glm::vec3>& radiance, int order, const shading::ShWindow& window,
                        const std::vector<glm::vec3>& normals) {
    float minimum = std::numeric_limits<float>::max();
    for (const auto& n : normals) {
        const glm::vec3 e = shading::shIrradiance(radiance, order, window, n);
        minimum = std::min({minimum, e.x, e.y, e.z});
    }
    return minimum;
}

double nonNegativeWindowWidth(const std::vector<glm::vec3>& radiance, int order, shading::ShWindowType type,
                              const std::vector<glm::vec3>& normals) {
    constexpr double WIDEST_FACTOR = 8.0, NARROWING = 0.9;
    double width = WIDEST_FACTOR * (order + 1.0);
    for (; width > 1.0; width *= NARROWING)
        if (minimumIrradiance(radiance, order, {type, width}, normals) >= 0.0f) return width;
    return 1.0;
}

shading::ShWindow defaultShWindow(const std::vector<glm::vec3>& radiance, int order) {
    const auto normals = fibonacciDirections(1024);
    if (minimumIrradiance(radiance, order, shading::NO_SH_WINDOW, normals) >= 0.0f)
        return shading::NO_SH_WINDOW;
    const shading::ShWindowType type = shading::ShWindowType::Hann;
    return {type, nonNegativeWindowWidth(radiance, order, type, normals)};
}

} // namespace nacre::environment
