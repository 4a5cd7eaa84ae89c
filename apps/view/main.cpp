// nacre-view: a window onto a glTF scene, rendered by render::Renderer exactly as nacre-shot renders
// it (same options, same loading, same camera choice, same frame); the window only presents the
// Renderer's output. Exit status: 0 ok, 1 internal error, 2 bad input, 3 no window or GL context.
// See docs/viewer.md. This file parses the options, checks the input before any window opens, opens
// the window and runs the scripted or the interactive loop; the viewer itself is Viewer.h (the core),
// Input.h, Panel.h, ScriptPlayer.h, ShaderWatcher.h and LightEdits.h.

#include "common/ExitStatus.h"
#include "common/Options.h"
#include "common/SceneLoading.h"
#include "gl/Window.h"
#include "render/CameraView.h"
#include "scene/Animation.h"
#include "view/Input.h"
#include "view/Panel.h"
#include "view/Script.h"
#include "view/ScriptPlayer.h"
#include "view/ShaderWatcher.h"
#include "view/ViewOptions.h"
#include "view/Viewer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <iomanip>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace nacre;
using app::EXIT_BAD_INPUT, app::EXIT_INTERNAL, app::EXIT_OK;

// After a scripted run: where the animation stopped, to the last digit (the tests check the clock).
void reportAnimation(view::Viewer& viewer) {
    const view::AnimationPlayer* animation = viewer.animation();
    if (!animation || !animation->hasAnimations()) return;
    const scene::AnimationSelection& selection = animation->selection();
    std::cerr << "nacre-view: animation "
              << (selection.all ? std::string("all") : std::to_string(selection.index));
    if (animation->posed())
        std::cerr << " at " << std::setprecision(17) << animation->time() << std::setprecision(6) << " s";
    else
        std::cerr << " at the rest pose";
    std::cerr << (animation->playing() ? ", playing\n" : ", paused\n");
}

int run(const view::ViewOptions& options) {
    // Everything that is bad input is found before the window opens, as nacre-shot does.
    std::vector<view::ScriptEvent> script;
    if (!options.script.empty()) script = view::readScript(options.script);
    app::LoadedScene loaded;
    if (!options.noScene) {
        loaded = app::loadScene(options.shot.scene, options.shot.sceneIndex, options.shot.maxTriangles,
                                options.shot.limits);
        app::checkGpuBytes(options.shot.scene, loaded.scene, options.shot.maxGpuBytes);
    }
    if (options.shot.cameraIndex &&
        !options.noScene) { // a camera the file lacks: std::out_of_range naming the file, exit 2
        try {
            render::cameraFromScene(loaded.scene, loaded.flat, *options.shot.cameraIndex, 1.0f);
        } catch (const std::out_of_range& error) {
            throw std::out_of_range(options.shot.scene.string() + ": " + error.what());
        }
    }
    if (!options.noScene) { // an animation the file lacks: bad input (exit 2), as nacre-shot's --animation
        try {
            scene::parseAnimationSelection(loaded.scene, options.shot.animation);
        } catch (const std::invalid_argument& error) {
            throw std::out_of_range(std::string("--animation: ") + error.what());
        }
    }
    std::optional<environment::EnvironmentMap> environmentMap =
        app::loadEnvironment(options.shot.environment, options.shot.limits.maxImagePixels, "nacre-view");

    gl::Window window({options.shot.width, options.shot.height,
                       options.noScene ? std::string("nacre-view (drop a glTF)")
                                       : "nacre-view " + options.shot.scene.filename().string(),
                       !options.hidden, options.vsync, true});
    const auto [fbWidth, fbHeight] = window.framebufferSize();
    if (fbWidth != options.shot.width || fbHeight != options.shot.height)
        std::cerr << "nacre-view: the window's framebuffer is " << fbWidth << "x" << fbHeight << " (asked "
                  << options.shot.width << "x" << options.shot.height
                  << "): frames are rendered at its size\n";

    view::Viewer viewer(options, window, std::move(environmentMap));
    view::ShaderWatcher shaders(viewer.shaderRoot());
    if (options.noScene)
        std::cerr << "nacre-view: no scene: drop a glTF file (.gltf, .glb) on the window\n";
    else
        viewer.adopt(options.shot.scene, std::move(loaded));

    view::Input input(viewer);
    input.installCallbacks(
        window.handle()); // before ImGui_ImplGlfw_InitForOpenGL(window, true), which chains to them
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini left in the working folder
    const auto [scaleX, scaleY] = window.contentScale();
    ImGui::GetStyle().ScaleAllSizes(scaleY);
    ImGui::GetIO().FontGlobalScale = scaleY;
    if (scaleX != 1.0f || scaleY != 1.0f) // HiDPI: the panel is scaled, frames keep the framebuffer's size
        std::cerr << "nacre-view: content scale " << scaleX << " x " << scaleY << ": panel scaled\n";
    ImGui_ImplGlfw_InitForOpenGL(window.handle(), true);
    ImGui_ImplOpenGL3_Init("#version 450");
    struct ImGuiShutdown {
        ~ImGuiShutdown() {
            ImGui_ImplOpenGL3_Shutdown();
            ImGui_ImplGlfw_Shutdown();
            ImGui::DestroyContext();
        }
    } imguiShutdown;
    view::Panel panel(viewer, input);
    viewer.setFrameHooks([&input] { input.flyHeldKeys(); }, [&panel] { panel.draw(); });
    view::ScriptPlayer player(viewer, input, shaders);

    int status = EXIT_OK;
    if (options.frames > 0) {
        for (const auto& event : script) player.play(event);
        for (int frame = 0; frame < options.frames; ++frame) {
            glfwPollEvents();
            viewer.touched(); // scripted frames are all drawn; the image again where it changed (or
                              // accumulates)
            viewer.drawFrame(frame + 1 == options.frames ? options.screenshot : std::filesystem::path());
        }
        if (options.printPick) viewer.printPick(std::cout);
        reportAnimation(viewer);
    } else {
        const double quitAt = options.quitAfter > 0.0 ? glfwGetTime() + options.quitAfter : 0.0;
        while (!window.shouldClose()) {
            // No busy loop: sleep until an event when nothing is to be drawn.
            if (viewer.wantsFrame())
                glfwPollEvents();
            else
                glfwWaitEventsTimeout(1.0); // wakes up once a second to look for shader changes
            if (quitAt > 0.0 && glfwGetTime() >= quitAt) break;
            if (shaders.poll()) viewer.reloadShaders(shaders.environmentTouched());
            for (const auto& file : input.takeDropped()) viewer.dropped(file);
            if (viewer.wantsFrame()) viewer.drawFrame();
        }
    }
    for (const auto& error : viewer.takeGlErrors()) {
        std::cerr << "nacre-view: " << error << "\n";
        status = EXIT_INTERNAL;
    }
    std::cerr << "nacre-view: " << viewer.framesDrawn() << " frame(s) drawn\n";
    return status;
}

} // namespace

int main(int argc, char** argv) {
    view::ViewOptions options;
    try {
        options = view::parseViewOptions(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const app::UsageError& error) {
        std::cerr << "nacre-view: " << error.what() << "\n" << view::viewUsage();
        return EXIT_BAD_INPUT;
    }
    if (options.help) {
        std::cout << view::viewUsage();
        return EXIT_OK;
    }
    try {
        return run(options);
    } catch (const view::ScriptError& error) {
        std::cerr << "nacre-view: " << error.what() << "\n";
        return EXIT_BAD_INPUT;
    } catch (...) {
        return app::exitStatusForCurrentException("nacre-view");
    }
}
