#include "render/LightCullPass.h"

#include "render/Bindings.h"

#include <algorithm>

namespace nacre::render {

void LightCullPass::run(const FrameContext& frame) {
    const FrameSettings& settings = frame.settings;
    const std::vector<GpuLight>& lights = frame.lights.all;
    TileLists& tiles = frame.resources.tiles;
    const int tile = shading::LIGHT_TILE_SIZE;
    tiles.countX = (settings.width + tile - 1) / tile;
    tiles.countY = (settings.height + tile - 1) / tile;
    const std::size_t tileCount =
        static_cast<std::size_t>(tiles.countX) * static_cast<std::size_t>(tiles.countY);

    // Candidates per tile from the lights' projected spheres (CPU; docs/lights.md), one SSBO:
    // global count, global indices, tile offsets, tile indices.
    const LightBins bins = binLightsToTiles(lights, frame.view, settings.width, settings.height, tile);
    // A tile's list holds at most its candidates: the largest candidate count (capped at
    // MAX_LIGHTS_PER_TILE) sizes every list, so the lists take what this frame's lights need.
    std::size_t mostCandidates = 0;
    for (std::size_t t = 0; t + 1 < bins.offsets.size(); ++t)
        mostCandidates = std::max<std::size_t>(mostCandidates, bins.offsets[t + 1] - bins.offsets[t]);
    mostCandidates += bins.global.size();
    tiles.capacity = static_cast<int>(
        std::clamp<std::size_t>(mostCandidates, 1, static_cast<std::size_t>(shading::MAX_LIGHTS_PER_TILE)));
    // The header, then the indices in whole groups of 4 (lighting.frag reads uvec4s).
    tiles.stride = shading::TILE_LIST_HEADER_UINTS + (tiles.capacity + 3) / 4 * 4;
    const std::size_t listBytes = tileCount * static_cast<std::size_t>(tiles.stride) * sizeof(std::uint32_t);
    if (!tiles.lists || tiles.lists.size() < listBytes) {
        tiles.lists = gl::Buffer::create(listBytes, nullptr, 0);
        tiles.listTexels = gl::Texture::createBuffer(GL_RGBA32UI, tiles.lists.name());
    }
    if (!tiles.statistics || tiles.statistics.size() < tileCount * 2 * sizeof(std::uint32_t))
        tiles.statistics = gl::Buffer::create(tileCount * 2 * sizeof(std::uint32_t), nullptr, 0);
    std::vector<std::uint32_t> binData;
    binData.reserve(1 + bins.global.size() + bins.offsets.size() + bins.indices.size());
    binData.push_back(static_cast<std::uint32_t>(bins.global.size()));
    binData.insert(binData.end(), bins.global.begin(), bins.global.end());
    const int offsetsBase = static_cast<int>(binData.size());
    binData.insert(binData.end(), bins.offsets.begin(), bins.offsets.end());
    const int indicesBase = static_cast<int>(binData.size());
    binData.insert(binData.end(), bins.indices.begin(), bins.indices.end());
    const std::size_t binBytes = binData.size() * sizeof(std::uint32_t);
    if (!binBuffer_ || binBuffer_.size() < binBytes)
        binBuffer_ = gl::Buffer::create(binBytes, nullptr, GL_DYNAMIC_STORAGE_BIT);
    glNamedBufferSubData(binBuffer_.name(), 0, static_cast<GLsizeiptr>(binBytes), binData.data());
    // Each light's sphere of influence, the one texel a candidate's test reads.
    std::vector<glm::vec4> spheres;
    spheres.reserve(lights.size());
    for (const GpuLight& light : lights)
        spheres.emplace_back(glm::vec3(light.positionRange),
                             lightType(light) == LightType::Directional ? -1.0f : light.classic.w);
    const std::size_t sphereBytes = std::max<std::size_t>(spheres.size(), 1) * sizeof(glm::vec4);
    if (!sphereBuffer_ || sphereBuffer_.size() < sphereBytes) {
        sphereBuffer_ = gl::Buffer::create(sphereBytes, nullptr, GL_DYNAMIC_STORAGE_BIT);
        sphereTexels_ = gl::Texture::createBuffer(GL_RGBA32UI, sphereBuffer_.name());
    }
    glNamedBufferSubData(sphereBuffer_.name(), 0, static_cast<GLsizeiptr>(spheres.size() * sizeof(glm::vec4)),
                         spheres.data());

    // The G-buffer's framebuffer stays bound: changing it would lose the timer query's start (llvmpipe).
    frame.resources.timer.begin("light_cull");
    const gl::Program& cull = frame.program("light_cull", {{GL_COMPUTE_SHADER, "light_cull.comp"}}, {});
    cull.set("uLightCount", static_cast<int>(lights.size()));
    cull.set("uTileCountX", tiles.countX);
    cull.set("uTileStride", tiles.stride);
    cull.set("uTileCapacity", tiles.capacity);
    cull.set("uPaddingLight", static_cast<int>(lights.size())); // LightUploadPass put it after the lights
    cull.set("uGlobalCount", static_cast<int>(bins.global.size()));
    cull.set("uOffsetsBase", offsetsBase);
    cull.set("uIndicesBase", indicesBase);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, unit(shading::LIGHT_BINS_BINDING), binBuffer_.name());
    glBindTextureUnit(unit(shading::LIGHT_SPHERES_UNIT), sphereTexels_.name());
    glBindTextureUnit(GBUFFER_DEPTH,
                      frame.gbuffer().depth.name()); // gbuffer_position.glsl reconstructs positions
    setPositionReconstruction(cull, frame.view, settings.width, settings.height);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, unit(shading::TILE_LISTS_BINDING), tiles.lists.name());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, unit(shading::TILE_STATS_BINDING), tiles.statistics.name());
    glUseProgram(cull.name());
    const int groupsX =
        (tiles.countX + shading::LIGHT_CULL_TILES_PER_GROUP - 1) / shading::LIGHT_CULL_TILES_PER_GROUP;
    glDispatchCompute(static_cast<GLuint>(groupsX), static_cast<GLuint>(tiles.countY), 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    frame.endPass();
    tiles.statisticsPending = true;
}

void LightCullPass::collect(TileLists& tiles, FrameStats& stats) {
    if (!tiles.statisticsPending) return;
    tiles.statisticsPending = false;
    const std::size_t tileCount =
        static_cast<std::size_t>(tiles.countX) * static_cast<std::size_t>(tiles.countY);
    std::vector<std::uint32_t> values(tileCount * 2);
    glGetNamedBufferSubData(tiles.statistics.name(), 0,
                            static_cast<GLsizeiptr>(values.size() * sizeof(std::uint32_t)), values.data());
    double weighted = 0.0, covered = 0.0;
    std::size_t maxCount = 0, overflowed = 0;
    const auto capacity = static_cast<std::size_t>(tiles.capacity);
    for (std::size_t t = 0; t < tileCount; ++t) {
        const std::size_t reached = values[2 * t], pixels = values[2 * t + 1];
        if (pixels == 0) continue;
        const std::size_t evaluated = std::min(reached, capacity);
        weighted += static_cast<double>(evaluated) * static_cast<double>(pixels);
        covered += static_cast<double>(pixels);
        maxCount = std::max(maxCount, evaluated);
        overflowed += reached > capacity;
    }
    stats.lightsPerPixelMean = covered > 0.0 ? weighted / covered : 0.0;
    stats.lightsPerPixelMax = maxCount;
    stats.tilesOverflowed = overflowed;
}

} // namespace nacre::render
