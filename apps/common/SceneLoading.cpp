#include "common/SceneLoading.h"

#include "geometry/PrepareForRendering.h"
#include "scene/Gltf.h"

#include <chrono>
#include <iostream>
#include <stdexcept>
#include <sys/resource.h>

namespace nacre::app {
namespace {
double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

LoadedScene loadScene(const std::filesystem::path& file, std::optional<int> sceneIndex,
                      std::uint64_t maxTriangles, const scene::LoadLimits& limits) {
    LoadedScene loaded;
    auto start = std::chrono::steady_clock::now();
    scene::LoadOptions options;
    options.limits = limits;
    loaded.scene = scene::loadGltf(file, options);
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

std::uint64_t estimatedGpuBytes(const scene::Scene& scene) {
    std::uint64_t bytes = 0;
    // RGBA8 and its mipmap chain (a third more); an image uploaded in two color spaces is rare.
    for (const scene::Image& image : scene.images)
        bytes += std::uint64_t(image.width) * std::uint64_t(image.height) * 4 * 4 / 3;
    for (const scene::Mesh& mesh : scene.meshes)
        for (const scene::Primitive& p : mesh.primitives) {
            const std::uint64_t v = p.positions.size();
            bytes +=
                v * (sizeof(glm::vec3) * 2 + (p.tangents.empty() ? 0 : sizeof(glm::vec4)) +
                     p.texCoords.size() * sizeof(glm::vec2) + (p.colors.empty() ? 0 : sizeof(glm::vec4)) +
                     p.influences.size() * (sizeof(glm::u16vec4) + sizeof(glm::vec4)));
            bytes += p.indices.size() * sizeof(std::uint32_t);
            for (const scene::MorphTarget& t : p.targets)
                bytes +=
                    v * sizeof(glm::vec3) * (1 + (t.normals.empty() ? 0 : 1) + (t.tangents.empty() ? 0 : 1));
        }
    return bytes;
}

void checkGpuBytes(const std::filesystem::path& file, const scene::Scene& scene, std::uint64_t limit) {
    const std::uint64_t bytes = estimatedGpuBytes(scene);
    if (bytes > limit)
        throw scene::LoadError(file.string() + ": the scene would take about " + std::to_string(bytes) +
                               " bytes of GPU memory, over the limit of " + std::to_string(limit) +
                               " (nacre-shot --max-gpu-bytes N raises it)");
}

std::uint64_t peakMemoryBytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return std::uint64_t(usage.ru_maxrss) * 1024; // Linux: kilobytes
}

std::optional<environment::EnvironmentMap> loadEnvironment(const std::filesystem::path& file,
                                                           std::uint64_t maxPixels, const char* program) {
    if (file.empty()) return std::nullopt;
    environment::EnvironmentMap map = environment::loadEnvironmentMap(file, maxPixels);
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
