// nacre-shot: render a glTF scene headless to a PNG (display-referred) or an EXR (linear radiance,
// or one G-buffer channel). Exit status: 0 ok, 1 internal error, 2 bad input, 3 no GL context.

#include "common/FrameReport.h"
#include "common/Options.h"
#include "common/SceneLoading.h"
#include "gl/Context.h"
#include "gl/DebugOutput.h"
#include "image/Image.h"
#include "render/Renderer.h"
#include "scene/Gltf.h"

#include <chrono>
#include <cstdio>
#include <iostream>

namespace {

enum ExitStatus { EXIT_OK = 0, EXIT_INTERNAL = 1, EXIT_BAD_INPUT = 2, EXIT_NO_CONTEXT = 3 };

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

int run(const nacre::app::ShotOptions& options) {
    using namespace nacre;
    app::LoadedScene loaded = app::loadScene(options.scene, options.sceneIndex);
    for (const auto& warning : loaded.warnings) std::cerr << "nacre-shot: warning: " << warning << "\n";

    auto start = std::chrono::steady_clock::now();
    auto context = gl::createHeadlessContext({options.backend, true});
    gl::DebugOutput debug(true);
    const double contextMs = msSince(start);

    const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
    const render::CameraView view = options.cameraIndex
                                        ? render::cameraFromScene(loaded.scene, loaded.flat, *options.cameraIndex, aspect)
                                        : render::defaultCamera(loaded.scene, loaded.flat, aspect);

    start = std::chrono::steady_clock::now();
    render::GpuScene gpuScene(loaded.scene, loaded.flat, {options.anisotropy});
    glFinish();
    const double uploadMs = msSince(start);

    render::LightSet lights = render::lightsFromScene(loaded.scene, loaded.flat, view);
    if (lights.lights.empty() && options.defaultLight) {
        lights.lights.push_back(render::defaultDirectionalLight(view));
        lights.hasDirectional = true;
        lights.isDefault = true;
        std::cerr << "nacre-shot: the scene has no lights: added one directional light (--no-default-light: none)\n";
    }

    render::FrameSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    settings.exposureEv = options.exposureEv;
    settings.tonemap = options.tonemap;
    const bool exr = options.output.extension() == ".exr";
    settings.output = options.aov ? render::Output::AovImage : exr ? render::Output::Radiance : render::Output::Display;
    if (options.aov) settings.aov = *options.aov;

    render::Renderer renderer(gl::defaultShaderRoot());
    std::vector<render::FrameStats> frames;
    if (options.repeat > 0) renderer.render(gpuScene, view, lights, settings);  // warm-up: compiles, first-use costs
    const int count = options.repeat > 0 ? options.repeat : 1;
    for (int i = 0; i < count; ++i) frames.push_back(renderer.render(gpuScene, view, lights, settings));

    const auto errors = debug.takeErrors();
    for (const auto& error : errors) std::cerr << "nacre-shot: " << error << "\n";

    if (settings.output == render::Output::Display) {
        const auto pixels = renderer.readDisplay();
        image::writePng8(options.output, options.width, options.height, 4, pixels.data());
    } else {
        image::ImageF linear{options.width, options.height, 4, renderer.readLinear()};
        image::writeExrFloat(options.output, linear);
    }

    if (options.json) {
        app::ReportContext report;
        report.scene = options.scene.string();
        report.backend = context->description();
        report.renderer = context->renderer();
        report.width = options.width;
        report.height = options.height;
        report.textureBytes = gpuScene.textureBytes();
        report.bufferBytes = gpuScene.bufferBytes();
        report.gbufferBytes = renderer.gbufferBytes();
        std::cout << app::frameReportJson(report, {loaded.loadMs, loaded.prepareMs, contextMs, uploadMs}, frames) << "\n";
    } else {
        std::cerr << "nacre-shot: wrote " << options.output.string() << "\n";
    }
    return errors.empty() ? EXIT_OK : EXIT_INTERNAL;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace nacre;
    app::ShotOptions options;
    try {
        options = app::parseShotOptions(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const app::UsageError& error) {
        std::cerr << "nacre-shot: " << error.what() << "\n" << app::shotUsage();
        return EXIT_BAD_INPUT;
    }
    if (options.help) {
        std::cout << app::shotUsage();
        return EXIT_OK;
    }
    try {
        return run(options);
    } catch (const scene::LoadError& error) {
        std::cerr << "nacre-shot: " << error.what() << "\n";
        return EXIT_BAD_INPUT;
    } catch (const std::out_of_range& error) {
        std::cerr << "nacre-shot: " << error.what() << "\n";
        return EXIT_BAD_INPUT;
    } catch (const gl::ContextError& error) {
        std::cerr << "nacre-shot: " << error.what() << "\n";
        return EXIT_NO_CONTEXT;
    } catch (const image::ImageError& error) {
        std::cerr << "nacre-shot: " << error.what() << "\n";
        return EXIT_INTERNAL;
    } catch (const std::exception& error) {
        std::cerr << "nacre-shot: error: " << error.what() << "\n";
        return EXIT_INTERNAL;
    }
}
