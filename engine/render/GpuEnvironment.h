#pragma once
// The environment light on the GPU: SH irradiance coefficients (a uniform block), a GGX-prefiltered
// cube map with one perceptual roughness per level, and the DFG table. Built once per map and
// settings: SH and the prefiltered cube come from the preprocessing cache when it has them.

#include "environment/EnvironmentMap.h"
#include "gl/Objects.h"
#include "render/EnvironmentSettings.h"
#include "shading/ShIrradiance.h"

#include <filesystem>
#include <optional>

namespace nacre::render {

struct EnvironmentStats {
    double preprocessMs = 0.0; // SH projection, window choice, cube, prefilter, DFG (or cache reads)
    bool shFromCache = false;
    bool cubeFromCache = false;
    std::size_t sanitizedTexels = 0;
    shading::ShWindow window;
    int cubeSize = 0, cubeLevels = 0;
    std::size_t gpuBytes = 0;
    bool specularFromSh = false;          // the prefiltered cube was left out
    float specularShThreshold = 2.0f;     // least roughness where SH specular is within the bound (> 1: none)
    double specularShErrorPercent = -1.0; // measured at the scene's minimum roughness (< 0: not measured)
    // The cache folder a result could not be stored in (not writable): the next run preprocesses again.
    std::filesystem::path cacheNotWritten;
};

class GpuEnvironment {
  public:
    GpuEnvironment(const environment::EnvironmentMap& map, const EnvironmentSettings& settings,
                   const std::filesystem::path& shaderRoot);

    const EnvironmentSettings& settings() const { return settings_; }
    const EnvironmentStats& stats() const { return stats_; }
    const std::vector<glm::vec3>& shRadiance() const { return shRadiance_; } // L_lm of the map

    GLuint specularCube() const { return specular_.name(); }
    GLuint dfgTable() const { return dfg_.name(); }
    GLuint shBlock() const { return shBlock_.name(); }
    GLuint shRadianceBlock() const { return shRadianceBlock_.name(); } // ENV_SPECULAR_SH only
    float maxLevel() const { return static_cast<float>(stats_.cubeLevels - 1); }
    // The SH order the coefficients were projected at (settings' shOrder, clamped to 0..MAX_SH_ORDER).
    int shOrder() const { return shOrder_; }
    glm::mat3 environmentFromWorld() const;

    // Roughness that every level of the cube represents: level / (levels - 1).
    static constexpr int DFG_TABLE_SIZE = 32;
    static constexpr int DFG_SAMPLES = 512;

  private:
    void buildCube(const environment::EnvironmentMap& map, const std::filesystem::path& shaderRoot);

    EnvironmentSettings settings_;
    int shOrder_ = 0;
    EnvironmentStats stats_;
    std::vector<glm::vec3> shRadiance_;
    gl::Texture specular_, dfg_;
    gl::Buffer shBlock_, shRadianceBlock_;
};

} // namespace nacre::render
