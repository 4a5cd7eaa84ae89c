#include "common/SceneLoading.h"

#include "geometry/PrepareForRendering.h"
#include "scene/Gltf.h"

#include <chrono>
#include <iostream>
#include <stdexcept>

namespace nacre::app {
namespace {
double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

LoadedScene loadScene(const std::filesystem::path& file, std::optional<int> sceneIndex,
                      std::uint64_t maxTriangles) {
    LoadedScene loaded;
    auto start = std::chrono::steady_clock::now();
    loaded.scene = scene::loadGltf(file);
    loaded.loadMs = msSince(start);

    start = std::chrono::steady_clock::now();
    geometry::PreparationOptions preparation;
    preparation.maxTriangles = maxTriangles;
    preparation.progress = &std::cerr;                        // displacement progress, only past a second
    geometry::prepareForRendering(loaded.scene, preparation); // its warnings join Scene::warnings
    loaded.warnings = loaded.scene.warnings;
    const int index = sceneIndex.value_or(loaded.scene.defaultScene);
    if (loaded.scene.scenes.empty() && index == 0) {
        // A file with no scenes at all renders nothing; it is valid glTF (§3.5), so an empty frame.
        loaded.flat = scene::FlatScene{};
        loaded.flat.boundsMin = glm::dvec3(1.0);
        loaded.flat.boundsMax = glm::dvec3(-1.0);
    } else {
        try {
            loaded.flat = scene::flatten(loaded.scene, index);
        } catch (const std::out_of_range& error) {
            throw std::out_of_range(file.string() + ": " + error.what());
        }
    }
    loaded.prepareMs = msSince(start);
    return loaded;
}

std::optional<environment::EnvironmentMap> loadEnvironment(const std::filesystem::path& file,
                                                           const char* program) {
    if (file.empty()) return std::nullopt;
    environment::EnvironmentMap map = environment::loadEnvironmentMap(file);
    const environment::SanitizeReport& sanitized = map.sanitized;
    if (sanitized.total() > 0)
        std::cerr << program << ": warning: " << file.string() << ": " << sanitized.total()
                  << " texel channel(s) were NaN, infinite or negative (" << sanitized.nan << " NaN, "
                  << sanitized.positiveInf << " +Inf, " << sanitized.negativeInf << " -Inf, "
                  << sanitized.negative << " negative): replaced\n";
    return map;
}

void warnIfCacheNotWritten(const render::EnvironmentStats& stats, const char* program) {
    if (stats.cacheNotWritten.empty()) return;
    std::cerr << program << ": warning: cannot write the environment cache in "
              << stats.cacheNotWritten.string()
              << ": every run preprocesses the map again (set XDG_CACHE_HOME to a writable folder)\n";
}

bool addDefaultLight(render::LightSet& lights, const render::CameraView& view, bool defaultLight,
                     bool hasEnvironment) {
    if (!lights.lights.empty() || !defaultLight || hasEnvironment) return false;
    lights.lights.push_back(render::defaultDirectionalLight(view));
    return true;
}

} // namespace nacre::app
