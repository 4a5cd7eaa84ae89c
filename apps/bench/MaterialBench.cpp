#include "MaterialBench.h"

#include "common/SceneLoading.h"
#include "render/Renderer.h"

#include <cstdio>
#include <functional>
#include <iostream>

namespace nacre::bench {
namespace {

struct Case {
    std::string name;
    app::LoadedScene with, without;
};

// The model with `strip` applied to every material: the extension removed.
app::LoadedScene stripped(const app::LoadedScene& loaded,
                          const std::function<void(scene::Material&)>& strip) {
    app::LoadedScene out = loaded;
    for (scene::Material& material : out.scene.materials) strip(material);
    return out;
}

} // namespace

std::vector<MaterialRow> runMaterialBench(const MaterialBenchOptions& options, std::ostream& out,
                                          std::ostream& errors) {
    std::vector<Case> cases;
    const auto sample = [&](const char* model, const char* extension,
                            const std::function<void(scene::Material&)>& strip) {
        const auto file = options.sharedAssets / "gltf" / model / "glTF" / (std::string(model) + ".gltf");
        if (!std::filesystem::exists(file)) {
            errors << "nacre-bench: " << file.string() << " is absent: " << model << " skipped\n";
            return;
        }
        app::LoadedScene loaded = app::loadScene(file, std::nullopt);
        cases.push_back({std::string(model) + " " + extension, loaded, stripped(loaded, strip)});
    };
    sample("ClearCoatTest", "clearcoat", [](scene::Material& m) { m.clearcoatFactor = 0.0f; });
    sample("SheenCloth", "sheen", [](scene::Material& m) { m.sheenColorFactor = glm::vec3(0.0f); });
    sample("AnisotropyStrengthTest", "anisotropy", [](scene::Material& m) { m.anisotropyStrength = 0.0f; });
    sample("IridescenceSuzanne", "iridescence", [](scene::Material& m) { m.iridescenceFactor = 0.0f; });

    out << "\nmaterials: each model as it is against the same model with the extension removed, "
        << options.width << "x" << options.height << ", " << options.frames
        << " alternating frame pairs; frame ms: median (min-max); ratio: median of the pairs'\n";
    std::printf("%-26s %-22s %-22s %12s\n", "case", "with", "without", "ratio");
    std::vector<MaterialRow> rows;
    render::FrameSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    for (const Case& c : cases) {
        const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
        const render::CameraView view =
            render::cameraFramingBounds(c.with.flat.boundsMin, c.with.flat.boundsMax, aspect);
        render::LightSet lights;
        lights.lights.push_back(render::defaultDirectionalLight(view));
        render::GpuScene with(c.with.scene, c.with.flat), without(c.without.scene, c.without.flat);
        render::Renderer withRenderer(gl::defaultShaderRoot()), withoutRenderer(gl::defaultShaderRoot());
        withRenderer.render(with, view, lights, settings); // warm-up: compiles, first-use costs
        withoutRenderer.render(without, view, lights, settings);
        std::vector<double> a, b, ratios;
        for (int round = 0; round < options.frames; ++round) {
            const double w = withRenderer.render(with, view, lights, settings).frameMs;
            const double wo = withoutRenderer.render(without, view, lights, settings).frameMs;
            a.push_back(w);
            b.push_back(wo);
            ratios.push_back(w / wo);
        }
        MaterialRow row;
        row.name = c.name;
        row.with = summarize(a);
        row.without = summarize(b);
        row.ratio = summarize(ratios).median;
        std::printf("%-26s %-22s %-22s %12.3f\n", row.name.c_str(), cell(row.with).c_str(),
                    cell(row.without).c_str(), row.ratio);
        std::fflush(stdout);
        rows.push_back(row);
    }
    return rows;
}

} // namespace nacre::bench
