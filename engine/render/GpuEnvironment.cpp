#include "render/GpuEnvironment.h"

#include "environment/PreprocessCache.h"
#include "environment/ShProjection.h"
#include "environment/SpecularSh.h"
#include "gl/Program.h"
#include "math/SphericalHarmonics.h"
#include "render/Bindings.h"
#include "shading/Ibl.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

namespace nacre::render {
namespace {
// Stores a preprocessing result; a folder it cannot write is noted for the apps' warning.
void storeOrNote(EnvironmentStats& stats, const environment::PreprocessCache& cache, const std::string& key,
                 const std::vector<std::uint8_t>& bytes) {
    if (!cache.store(key, bytes)) stats.cacheNotWritten = cache.folder();
}

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Bump when the preprocessing changes, so old cache entries are not used.
constexpr int PREPROCESS_VERSION = 2;

template <typename T> std::vector<std::uint8_t> toBytes(const std::vector<T>& values) {
    std::vector<std::uint8_t> bytes(values.size() * sizeof(T));
    std::memcpy(bytes.data(), values.data(), bytes.size());
    return bytes;
}

int defaultCubeSize(int mapWidth) {
    // One cube texel per map texel at the equator: width / 4, as a power of two.
    constexpr int MIN_CUBE_SIZE = 32, MAX_CUBE_SIZE = 512;
    int size = MIN_CUBE_SIZE;
    while (size * 2 <= mapWidth / 4 && size < MAX_CUBE_SIZE) size *= 2;
    return size;
}

} // namespace

glm::mat3 GpuEnvironment::environmentFromWorld() const {
    return glm::transpose(environment::environmentRotation(settings_.rotationDegrees));
}

GpuEnvironment::GpuEnvironment(const environment::EnvironmentMap& map, const EnvironmentSettings& settings,
                               const std::filesystem::path& shaderRoot)
    : settings_(settings) {
    const auto start = std::chrono::steady_clock::now();
    stats_.sanitizedTexels = map.sanitized.total();
    const environment::PreprocessCache cache(
        settings.cacheFolder.empty() ? environment::PreprocessCache::defaultFolder() : settings.cacheFolder);
    const std::string mapKey =
        environment::hexHash(map.contentHash) + "-v" + std::to_string(PREPROCESS_VERSION);

    // SH radiance coefficients of the map.
    const int order = std::clamp(settings.shOrder, 0, math::MAX_SH_ORDER);
    shOrder_ = order;
    const int count = math::shCoefficientCount(order);
    const std::string shKey = mapKey + "-sh" + std::to_string(order);
    if (auto cached = settings.useCache ? cache.load(shKey) : std::nullopt;
        cached && cached->size() == static_cast<std::size_t>(count) * sizeof(glm::vec3)) {
        shRadiance_.resize(static_cast<std::size_t>(count));
        std::memcpy(shRadiance_.data(), cached->data(), cached->size());
        stats_.shFromCache = true;
    } else {
        shRadiance_ = environment::projectSh(map, order);
        if (settings.useCache) storeOrNote(stats_, cache, shKey, toBytes(shRadiance_));
    }
    stats_.window = settings.window ? shading::ShWindow{*settings.window}
                                    : environment::defaultShWindow(shRadiance_, order);

    // The uniform block of sh.glsl: vec4 coefficients[81], then int order (std140).
    const auto coefficients = shading::shaderIrradianceCoefficients(shRadiance_, order, stats_.window);
    std::vector<float> block(81 * 4 + 4, 0.0f);
    for (std::size_t i = 0; i < coefficients.size(); ++i)
        for (int c = 0; c < 3; ++c) block[i * 4 + static_cast<std::size_t>(c)] = coefficients[i][c];
    std::memcpy(&block[81 * 4], &order, sizeof order);
    shBlock_ = gl::Buffer::create(block.size() * sizeof(float), block.data());

    // DFG table: small and cheap (32 x 32 x 512 samples), computed each time.
    const auto table = shading::computeDfgTable(DFG_TABLE_SIZE, DFG_SAMPLES);
    dfg_ = gl::Texture::create2D(GL_RG32F, DFG_TABLE_SIZE, DFG_TABLE_SIZE, 1);
    glTextureSubImage2D(dfg_.name(), 0, 0, 0, DFG_TABLE_SIZE, DFG_TABLE_SIZE, GL_RG, GL_FLOAT, table.data());
    glTextureParameteri(dfg_.name(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(dfg_.name(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(dfg_.name(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(dfg_.name(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    // Can SH carry the specular term too? Only for rough scenes, and only where measured to be within
    // the bound on this map (the threshold is cached with the map's other results).
    constexpr float SPECULAR_SH_MIN_ROUGHNESS = 0.5f; // below it no map passes (docs/environment.md)
    if (settings.sceneMinimumRoughness >= SPECULAR_SH_MIN_ROUGHNESS &&
        settings.background != EnvironmentBackground::Sharp) {
        const std::string thresholdKey = shKey + "-specular-threshold";
        float threshold = 2.0f;
        if (auto cachedThreshold = settings.useCache ? cache.load(thresholdKey) : std::nullopt;
            cachedThreshold && cachedThreshold->size() == sizeof(float)) {
            std::memcpy(&threshold, cachedThreshold->data(), sizeof threshold);
        } else {
            threshold = environment::specularShRoughnessThreshold(environment::downsampledForReference(map),
                                                                  shRadiance_, order);
            if (settings.useCache)
                storeOrNote(stats_, cache, thresholdKey, toBytes(std::vector<float>{threshold}));
        }
        stats_.specularShThreshold = threshold;
        stats_.specularFromSh = settings.sceneMinimumRoughness >= threshold;
    }
    if (stats_.specularFromSh) {
        // The radiance coefficients times the basis normalization, then g_l(r) (sh.glsl).
        std::vector<float> radianceBlock(81 * 4 + 16 * 9, 0.0f);
        for (int l = 0; l <= order; ++l)
            for (int m = -l; m <= l; ++m) {
                const auto i = static_cast<std::size_t>(math::shIndex(l, m));
                const double k = math::shNormalization(l, m) * (m == 0 ? 1.0 : std::sqrt(2.0));
                for (int c = 0; c < 3; ++c)
                    radianceBlock[i * 4 + static_cast<std::size_t>(c)] =
                        static_cast<float>(k * shRadiance_[i][c]);
            }
        const auto zonal = environment::ggxZonalTable();
        std::copy(zonal.begin(), zonal.end(), radianceBlock.begin() + 81 * 4);
        shRadianceBlock_ = gl::Buffer::create(radianceBlock.size() * sizeof(float), radianceBlock.data());
        stats_.gpuBytes =
            table.size() * sizeof(glm::vec2) + (block.size() + radianceBlock.size()) * sizeof(float);
        glFinish();
        stats_.preprocessMs = msSince(start);
        return;
    }

    stats_.cubeSize = settings.cubeSize > 0 ? settings.cubeSize : defaultCubeSize(map.width);
    stats_.cubeLevels = 1 + static_cast<int>(std::log2(stats_.cubeSize / 4)); // down to 4x4 faces
    const std::string cubeKey =
        mapKey + "-cube" + std::to_string(stats_.cubeSize) + "-s" + std::to_string(settings.prefilterSamples);
    specular_ = gl::Texture();
    GLuint cube = 0;
    glCreateTextures(GL_TEXTURE_CUBE_MAP, 1, &cube);
    specular_ = gl::Texture(cube);
    glTextureStorage2D(cube, stats_.cubeLevels, GL_RGBA16F, stats_.cubeSize, stats_.cubeSize);
    glTextureParameteri(cube, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(cube, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);

    // Cube levels as half floats: 6 faces x size^2 x 4 channels x 2 bytes per level.
    std::size_t cubeBytes = 0;
    for (int level = 0; level < stats_.cubeLevels; ++level) {
        const std::size_t size = static_cast<std::size_t>(stats_.cubeSize >> level);
        cubeBytes += 6 * size * size * 4 * 2;
    }
    stats_.gpuBytes = cubeBytes + table.size() * sizeof(glm::vec2) + block.size() * sizeof(float);
    auto cached = settings.useCache ? cache.load(cubeKey) : std::nullopt;
    if (cached && cached->size() == cubeBytes) {
        std::size_t offset = 0;
        for (int level = 0; level < stats_.cubeLevels; ++level) {
            const int size = stats_.cubeSize >> level;
            const std::size_t bytes = 6 * static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 8;
            glTextureSubImage3D(cube, level, 0, 0, 0, size, size, 6, GL_RGBA, GL_HALF_FLOAT,
                                cached->data() + offset);
            offset += bytes;
        }
        stats_.cubeFromCache = true;
    } else {
        buildCube(map, shaderRoot);
        if (settings.useCache) {
            std::vector<std::uint8_t> bytes(cubeBytes);
            std::size_t offset = 0;
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            for (int level = 0; level < stats_.cubeLevels; ++level) {
                const int size = stats_.cubeSize >> level;
                const std::size_t levelBytes =
                    6 * static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 8;
                glGetTextureImage(cube, level, GL_RGBA, GL_HALF_FLOAT, static_cast<GLsizei>(levelBytes),
                                  bytes.data() + offset);
                offset += levelBytes;
            }
            storeOrNote(stats_, cache, cubeKey, bytes);
        }
    }
    glFinish();
    stats_.preprocessMs = msSince(start);
}

void GpuEnvironment::buildCube(const environment::EnvironmentMap& map,
                               const std::filesystem::path& shaderRoot) {
    // The map as a float texture.
    gl::Texture equirect = gl::Texture::create2D(GL_RGB32F, map.width, map.height, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(equirect.name(), 0, 0, 0, map.width, map.height, GL_RGB, GL_FLOAT, map.texels.data());
    glTextureParameteri(equirect.name(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(equirect.name(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(equirect.name(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(equirect.name(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    // Level 0 of a full-chain source cube, then its mips (for filtered importance sampling).
    const int size = stats_.cubeSize;
    const int sourceLevels = 1 + static_cast<int>(std::log2(size));
    GLuint sourceName = 0;
    glCreateTextures(GL_TEXTURE_CUBE_MAP, 1, &sourceName);
    gl::Texture source(sourceName);
    glTextureStorage2D(sourceName, sourceLevels, GL_RGBA16F, size, size);
    glTextureParameteri(sourceName, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(sourceName, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

    const auto toCube = gl::Program::build(shaderRoot, {{GL_COMPUTE_SHADER, "env_to_cube.comp"}}, {});
    toCube.set("uSize", size);
    glUseProgram(toCube.name());
    glBindTextureUnit(unit(shading::SOURCE_IMAGE_UNIT), equirect.name());
    glBindImageTexture(unit(shading::TARGET_IMAGE_UNIT), sourceName, 0, GL_TRUE, 0, GL_WRITE_ONLY,
                       GL_RGBA16F);
    constexpr int GROUP = 8;
    const auto groups = [](int n) { return static_cast<GLuint>((n + GROUP - 1) / GROUP); };
    glDispatchCompute(groups(size), groups(size), 6);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
    glGenerateTextureMipmap(sourceName);

    // Each level of the output: perceptual roughness level / (levels - 1); level 0 is a copy (r = 0).
    const auto prefilter = gl::Program::build(shaderRoot, {{GL_COMPUTE_SHADER, "env_prefilter.comp"}}, {});
    glCopyImageSubData(sourceName, GL_TEXTURE_CUBE_MAP, 0, 0, 0, 0, specular_.name(), GL_TEXTURE_CUBE_MAP, 0,
                       0, 0, 0, size, size, 6);
    glUseProgram(prefilter.name());
    glBindTextureUnit(unit(shading::SOURCE_IMAGE_UNIT), sourceName);
    prefilter.set("uSourceSize", size);
    for (int level = 1; level < stats_.cubeLevels; ++level) {
        const int levelSize = size >> level;
        // Rougher levels integrate wider lobes over fewer texels (a quarter per level): doubling the
        // samples per level keeps their noise down while the total cost still falls level by level.
        constexpr int MAX_PREFILTER_SAMPLES = 2048;
        prefilter.set("uSamples", std::min(settings_.prefilterSamples << (level - 1), MAX_PREFILTER_SAMPLES));
        prefilter.set("uSize", levelSize);
        prefilter.set("uRoughness", static_cast<float>(level) / static_cast<float>(stats_.cubeLevels - 1));
        glBindImageTexture(unit(shading::TARGET_IMAGE_UNIT), specular_.name(), level, GL_TRUE, 0,
                           GL_WRITE_ONLY, GL_RGBA16F);
        glDispatchCompute(groups(levelSize), groups(levelSize), 6);
    }
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
    glUseProgram(0);
}

} // namespace nacre::render
