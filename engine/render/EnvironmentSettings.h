#pragma once
// How an environment map lights a frame (nacre-shot's --env options): plain values, no GL, so that
// option parsing and frame planning need not include the GPU side (GpuEnvironment.h).

#include "shading/ShIrradiance.h"

#include <filesystem>
#include <optional>
#include <string>

namespace nacre::render {

enum class EnvironmentBackground { Blur, Sharp, None };
// "blur", "sharp", "none" (--env-background, and the Python module's env_background); nullopt otherwise.
inline std::optional<EnvironmentBackground> parseEnvironmentBackground(const std::string& name) {
    if (name == "blur") return EnvironmentBackground::Blur;
    if (name == "sharp") return EnvironmentBackground::Sharp;
    if (name == "none") return EnvironmentBackground::None;
    return std::nullopt;
}

struct EnvironmentSettings {
    float intensity = 1.0f;
    float rotationDegrees = 0.0f; // about +Y
    int shOrder = 2;
    std::optional<shading::ShWindowType> window; // absent: environment::defaultShWindow decides
    EnvironmentBackground background = EnvironmentBackground::Blur;
    int prefilterSamples = 64; // GGX samples per texel of level 1, doubled at each rougher level
    int cubeSize = 0;          // 0: the map's width / 4, a power of two in [32, 512]
    bool useCache = true;
    // The least perceptual roughness any material of the scene can have (GpuScene::minimumRoughness).
    // When it is at least the map's measured threshold (environment::specularShRoughnessThreshold), the
    // specular term comes from SH alone and the prefiltered cube is neither computed nor allocated.
    // 0: always prefilter. A sharp background always needs the cube.
    float sceneMinimumRoughness = 0.0f;
    std::filesystem::path cacheFolder; // empty: environment::PreprocessCache::defaultFolder()
};

} // namespace nacre::render
