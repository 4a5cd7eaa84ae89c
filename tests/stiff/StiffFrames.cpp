#include "StiffFrames.h"

#include "common/SceneLoading.h"
#include "gl/Context.h"
#include "shading/Shading.h"
#include "support/GlContext.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace nacre::test {
namespace {

Frame renderFlat(const scene::Scene& scene, const scene::FlatScene& flat, int width, int height,
                 std::optional<int> camera) {
    GlContext::get();
    Frame frame;
    frame.width = width;
    frame.height = height;
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    frame.view = camera ? render::cameraFromScene(scene, flat, *camera, aspect)
                        : render::defaultCamera(scene, flat, aspect);
    frame.lights = render::lightsFromScene(scene, flat, frame.view);
    render::GpuScene gpu(scene, flat);
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = width;
    settings.height = height;

    settings.output = render::Output::Radiance;
    renderer.render(gpu, frame.view, frame.lights, settings);
    frame.radiance = renderer.readLinear();

    settings.output = render::Output::Display; // exposure 0, PBR Neutral: nacre-shot's PNG defaults
    renderer.render(gpu, frame.view, frame.lights, settings);
    frame.display = renderer.readDisplay();

    settings.output = render::Output::AovImage;
    const std::pair<render::Aov, std::vector<float>*> aovs[] = {
        {render::Aov::Position, &frame.position}, {render::Aov::Normal, &frame.normal},
        {render::Aov::Albedo, &frame.albedo},     {render::Aov::Roughness, &frame.roughness},
        {render::Aov::Metallic, &frame.metallic}, {render::Aov::Depth, &frame.depth}};
    for (const auto& [aov, out] : aovs) {
        settings.aov = aov;
        renderer.render(gpu, frame.view, frame.lights, settings);
        *out = renderer.readLinear();
    }
    return frame;
}

float maxOf(const glm::vec3& c) {
    return std::max({c.x, c.y, c.z});
}

} // namespace

Frame renderFile(const std::filesystem::path& file, int width, int height, std::optional<int> camera) {
    const app::LoadedScene loaded = app::loadScene(file, std::nullopt);
    return renderFlat(loaded.scene, loaded.flat, width, height, camera);
}

Frame renderScene(const scene::Scene& scene, int width, int height) {
    const scene::FlatScene flat = scene::flatten(scene, 0);
    return renderFlat(scene, flat, width, height, std::nullopt);
}

shading::MaterialInputs gbufferMaterial(const Frame& frame, int x, int y) {
    shading::MaterialInputs material;
    material.baseColor = frame.rgb(frame.albedo, x, y);
    material.perceptualRoughness = frame.rgb(frame.roughness, x, y).x;
    material.metallic = frame.rgb(frame.metallic, x, y).x;
    material.dielectricF0 = glm::vec3(shading::DEFAULT_DIELECTRIC_F0);
    material.specularWeight = 1.0f;
    return material;
}

glm::vec3 cpuRadiance(const Frame& frame, int x, int y) {
    using namespace shading;
    const MaterialInputs material = gbufferMaterial(frame, x, y);
    const glm::vec3 position = frame.rgb(frame.position, x, y) - glm::vec3(frame.view.eye);
    const glm::vec3 n = frame.rgb(frame.normal, x, y);
    const glm::vec3 v = frame.view.orthographic ? -frame.view.forward() : glm::normalize(-position);
    glm::vec3 radiance(0.0f);
    for (const render::GpuLight& light : frame.lights.lights) {
        const render::LightType type = render::lightType(light);
        glm::vec3 l;
        float attenuation = 1.0f;
        if (type == render::LightType::Directional) {
            l = -glm::vec3(light.directionType);
        } else {
            const glm::vec3 toLight = glm::vec3(light.positionRange) - position;
            const float distance = glm::length(toLight);
            l = distance > 0.0f ? toLight * (1.0f / distance) : n;
            attenuation = render::usesClassicAttenuation(light)
                              ? classicAttenuation(distance, glm::vec3(light.classic))
                              : inverseSquareAttenuation(distance, light.positionRange.w);
            if (render::usesClassicAttenuation(light))
                attenuation *= rangeWindow(distance, light.positionRange.w);
            if (type == render::LightType::Spot)
                attenuation *= spotAttenuation(toLight, glm::vec3(light.directionType), light.spotCones.x,
                                               light.spotCones.y);
        }
        radiance += brdfTimesCosine(material, n, v, l) * glm::vec3(light.intensityModel) * attenuation;
    }
    return radiance;
}

TwinComparison compareWithCpuTwin(const Frame& frame, double tolerance) {
    TwinComparison c;
    for (int y = 0; y < frame.height; ++y) {
        for (int x = 0; x < frame.width; ++x) {
            const glm::vec3 gpu = frame.rgb(frame.radiance, x, y);
            for (int i = 0; i < 3; ++i) {
                if (!std::isfinite(gpu[i]))
                    ++c.nonFinite;
                else if (gpu[i] < 0.0f)
                    ++c.negative;
            }
            if (!frame.covered(x, y)) continue;
            ++c.covered;
            const glm::vec3 cpu = cpuRadiance(frame, x, y);
            c.maxExpected = std::max(c.maxExpected, maxOf(cpu));
            if (std::isfinite(maxOf(gpu))) c.maxMeasured = std::max(c.maxMeasured, maxOf(gpu));
            if (!(maxOf(cpu) > 0.0f)) continue;
            ++c.lit;
            if (!(maxOf(gpu) > 0.0f)) {
                ++c.blackHoles;
                c.blackHoleMaxExpected = std::max(c.blackHoleMaxExpected, maxOf(cpu));
            }
            // Relative to the brightest channel, with a floor: a pixel near black differs by float
            // noise alone (1e-4 is far below one 8-bit step of the display at exposure 0).
            const float scale = std::max(maxOf(cpu), 1e-4f);
            double relative = 0.0;
            for (int i = 0; i < 3; ++i) {
                const double d = std::isfinite(gpu[i]) ? std::abs(gpu[i] - cpu[i]) / scale : INFINITY;
                relative = std::max(relative, d);
            }
            if (relative > tolerance) ++c.outliers;
            const float ratio = maxOf(gpu) / maxOf(cpu);
            if (maxOf(cpu) > 1e-3f && !(ratio >= 0.5f && ratio <= 2.0f)) ++c.wild;
            if (relative > c.maxRelative) {
                c.maxRelative = relative;
                std::ostringstream where;
                where << "pixel (" << x << "," << y << "): GPU " << gpu.x << " " << gpu.y << " " << gpu.z
                      << ", CPU " << cpu.x << " " << cpu.y << " " << cpu.z;
                c.worst = where.str();
            }
        }
    }
    return c;
}

SaturationCheck checkSaturation(const Frame& frame, float radiance, float minimum) {
    SaturationCheck s;
    for (int y = 0; y < frame.height; ++y) {
        for (int x = 0; x < frame.width; ++x) {
            const glm::vec3 hdr = frame.rgb(frame.radiance, x, y);
            // NaN compares false: a NaN pixel is not "bright" here; compareWithCpuTwin counts it.
            if (!(std::min({hdr.x, hdr.y, hdr.z}) >= radiance)) continue;
            ++s.bright;
            const glm::vec3 shown = frame.displayRgb(x, y);
            const float low = std::min({shown.x, shown.y, shown.z});
            if (low < minimum) {
                ++s.dark;
                if (low < s.darkest) {
                    s.darkest = low;
                    std::ostringstream where;
                    where << "pixel (" << x << "," << y << "): radiance " << hdr.x << " " << hdr.y << " "
                          << hdr.z << " shows " << shown.x << " " << shown.y << " " << shown.z;
                    s.where = where.str();
                }
            }
        }
    }
    return s;
}

Brightest brightest(const Frame& frame) {
    Brightest b;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const glm::vec3 c = frame.rgb(frame.radiance, x, y);
            for (int i = 0; i < 3; ++i)
                if (std::isfinite(c[i]) && c[i] > b.value) b = {x, y, c[i]};
        }
    return b;
}

} // namespace nacre::test
