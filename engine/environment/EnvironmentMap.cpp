#include "environment/EnvironmentMap.h"

#include "image/Image.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

namespace nacre::environment {
namespace {
constexpr double PI_D = 3.14159265358979323846;

void sanitize(EnvironmentMap& map) {
    float largest = 0.0f;
    for (const auto& texel : map.texels)
        for (int c = 0; c < 3; ++c)
            if (std::isfinite(texel[c])) largest = std::max(largest, texel[c]);
    for (auto& texel : map.texels) {
        for (int c = 0; c < 3; ++c) {
            float& value = texel[c];
            if (std::isnan(value)) {
                ++map.sanitized.nan;
                value = 0.0f;
            } else if (std::isinf(value)) {
                ++(value > 0.0f ? map.sanitized.positiveInf : map.sanitized.negativeInf);
                value = value > 0.0f ? largest : 0.0f;
            } else if (value < 0.0f) {
                ++map.sanitized.negative;
                value = 0.0f;
            }
        }
    }
}
} // namespace

std::uint64_t fnv1a64(const void* data, std::size_t bytes, std::uint64_t seed) {
    std::uint64_t hash = seed;
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) {
        hash ^= p[i];
        hash *= 1099511628211ull;
    }
    return hash;
}

EnvironmentMap loadEnvironmentMap(const std::filesystem::path& file, std::uint64_t maxPixels) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw EnvironmentError(file.string() + ": cannot open the environment map");
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    image::ImageF image;
    try {
        image = image::readImage(file, maxPixels);
    } catch (const std::exception& error) {
        throw EnvironmentError(file.string() + ": cannot read the environment map: " + error.what());
    }
    if (image.channels < 3 || image.width < 2 || image.height < 1)
        throw EnvironmentError(file.string() + ": an environment map needs RGB texels, got " +
                               std::to_string(image.channels) + " channel(s)");
    if (std::abs(image.width - 2 * image.height) > 1)
        throw EnvironmentError(file.string() + ": not an equirectangular (2:1) map: " +
                               std::to_string(image.width) + "x" + std::to_string(image.height));
    std::vector<glm::vec3> texels(static_cast<std::size_t>(image.width) *
                                  static_cast<std::size_t>(image.height));
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            texels[static_cast<std::size_t>(y * image.width + x)] =
                glm::vec3(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
    EnvironmentMap map = environmentFromTexels(image.width, image.height, std::move(texels), file.string());
    map.contentHash = fnv1a64(bytes.data(), bytes.size());
    return map;
}

EnvironmentMap environmentFromTexels(int width, int height, std::vector<glm::vec3> texels, std::string name) {
    EnvironmentMap map;
    map.source = std::move(name);
    map.width = width;
    map.height = height;
    map.texels = std::move(texels);
    map.contentHash = fnv1a64(map.texels.data(), map.texels.size() * sizeof(glm::vec3));
    sanitize(map);
    return map;
}

glm::vec3 directionFromUv(float u, float v) {
    const double theta = PI_D * v, phi = 2.0 * PI_D * (u - 0.5);
    return glm::vec3(static_cast<float>(std::sin(theta) * std::cos(phi)), static_cast<float>(std::cos(theta)),
                     static_cast<float>(std::sin(theta) * std::sin(phi)));
}

glm::vec3 texelDirection(int x, int y, int width, int height) {
    return directionFromUv((static_cast<float>(x) + 0.5f) / static_cast<float>(width),
                           (static_cast<float>(y) + 0.5f) / static_cast<float>(height));
}

glm::vec2 uvFromDirection(const glm::vec3& d) {
    const double u = 0.5 + std::atan2(d.z, d.x) / (2.0 * PI_D);
    const double v = std::acos(std::clamp(static_cast<double>(d.y), -1.0, 1.0)) / PI_D;
    return glm::vec2(static_cast<float>(u), static_cast<float>(v));
}

double texelSolidAngle(int y, int width, int height) {
    const double top = PI_D * y / height, bottom = PI_D * (y + 1) / height;
    return (2.0 * PI_D / width) * (std::cos(top) - std::cos(bottom));
}

glm::mat3 environmentRotation(float degrees) {
    const double a = degrees * PI_D / 180.0;
    const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
    // Rotation about +Y (columns): x -> (c, 0, -s), z -> (s, 0, c).
    return glm::mat3(glm::vec3(c, 0.0f, -s), glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(s, 0.0f, c));
}

} // namespace nacre::environment
