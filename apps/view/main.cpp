// nacre-view: a window onto a glTF scene, rendered by render::Renderer exactly as nacre-shot renders
// it (same options, same loading, same camera choice, same frame); the window only presents the
// Renderer's output (read back, uploaded, blitted). Exit status: 0 ok, 1 internal error, 2 bad input,
// 3 no window or GL context. See docs/viewer.md.

#include "common/ExitStatus.h"
#include "common/Options.h"
#include "common/SceneLoading.h"
#include "common/ScenePick.h"
#include "environment/EnvironmentMap.h"
#include "gl/DebugOutput.h"
#include "gl/GL.h"
#include "gl/Objects.h"
#include "gl/ShaderSource.h"
#include "gl/Window.h"
#include "image/Image.h"
#include "render/CullingOverlay.h"
#include "render/Renderer.h"
#include "shading/ShIrradiance.h"
#include "scene/Gltf.h"
#include "view/ChannelView.h"
#include "view/OrbitCamera.h"
#include "view/Script.h"
#include "view/ViewOptions.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <thread>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace {

using namespace nacre;
using app::EXIT_BAD_INPUT, app::EXIT_INTERNAL, app::EXIT_NO_CONTEXT, app::EXIT_OK;

// View 0 is the final image, view 1 + k the G-buffer channel render::Aov(k).
constexpr std::array<const char*, 9> VIEW_NAMES = {"final",     "position", "normal",   "albedo",     "roughness",
                                                   "metallic",  "depth",    "emissive", "light-count"};
constexpr std::array<const char*, 3> TONEMAP_NAMES = {"none", "neutral", "aces"};  // render::Tonemap order
// Frames drawn after an input event, so that the panel settles (Dear ImGui lays out over two frames).
constexpr int FRAMES_AFTER_EVENT = 3;

std::optional<int> viewFromName(const std::string& name) {
    for (std::size_t i = 0; i < VIEW_NAMES.size(); ++i)
        if (name == VIEW_NAMES[i]) return static_cast<int>(i);
    return std::nullopt;
}

// A light of the scene as the panel edits it (per light instance, FlatScene::lights order, which is
// the LightSet's order). Unedited, it gives the LightSet nacre-shot makes, bit for bit.
struct LightEdit {
    std::string name;
    scene::Light::Type type = scene::Light::Type::Point;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f;  // <= 0: infinite
    // World position and the direction the light points to, as lightsFromScene derives them from the
    // node (-Z of its frame); cone angles in radians (spot), glTF's 0 <= inner <= outer <= pi/2.
    glm::dvec3 position{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};
    float innerCone = 0.0f, outerCone = 0.0f;
};

struct SceneState {
    std::filesystem::path file;
    app::LoadedScene loaded;
    std::unique_ptr<render::GpuScene> gpu;
    std::unique_ptr<app::ScenePicker> picker;  // reads `loaded` and `gpu`
    std::vector<LightEdit> lights;
};

const char* lightTypeName(scene::Light::Type type) {
    return type == scene::Light::Type::Directional ? "directional" : type == scene::Light::Type::Spot ? "spot" : "point";
}

// Every file under the shader folder and its modification time (the reload's change test).
std::map<std::filesystem::path, std::filesystem::file_time_type> shaderTimes(const std::filesystem::path& root) {
    std::map<std::filesystem::path, std::filesystem::file_time_type> times;
    std::error_code error;
    for (auto it = std::filesystem::recursive_directory_iterator(root, error);
         !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
        std::error_code timeError;
        if (it->is_regular_file(timeError)) times[it->path()] = it->last_write_time(timeError);
    }
    return times;
}

class Viewer {
public:
    Viewer(view::ViewOptions options, gl::Window& window, std::optional<environment::EnvironmentMap> environmentMap)
        : options_(std::move(options)), window_(window), environmentMap_(std::move(environmentMap)),
          shaderRoot_(gl::defaultShaderRoot()), renderer_(std::make_unique<render::Renderer>(shaderRoot_)),
          overlay_(std::make_unique<render::CullingOverlay>(shaderRoot_)) {
        shaderTimes_ = shaderTimes(shaderRoot_);
        lastShaderPoll_ = std::chrono::steady_clock::now();
        // As nacre-shot's frame (--forward: the G-buffer views still come from the G-buffer); the size
        // is the framebuffer's, set per frame.
        settings_ = app::frameSettingsFrom(options_.shot);
        environmentSettings_ = options_.shot.environmentSettings;
        if (options_.shot.aov) view_ = 1 + static_cast<int>(*options_.shot.aov);
        presentFramebuffer_ = gl::Framebuffer::create();
    }

    // Loads `file` (the scene index and triangle limit of the command line). On failure the
    // previous scene stays, and the error is kept for the panel, said on stderr and returned.
    // A file dropped on the window (the drop callback's queue, or a script's `drop`): it replaces the
    // scene, or, when it fails to load, the previous scene stays and the panel shows the error.
    void dropped(const std::filesystem::path& file) {
        std::cerr << "nacre-view: dropped " << file.string() << "\n";
        load(file);
    }

    std::optional<std::string> load(const std::filesystem::path& file) {
        try {
            adopt(file, app::loadScene(file, options_.shot.sceneIndex, options_.shot.maxTriangles));
        } catch (const std::exception& error) {
            error_ = error.what();
            std::cerr << "nacre-view: " << error_ << "\n";
            touched();
            return error_;
        }
        return std::nullopt;
    }

    // Uploads a loaded scene and makes it current. A --camera the file lacks falls back to the
    // default camera (the command line's own scene was checked before the window opened).
    void adopt(const std::filesystem::path& file, app::LoadedScene loaded) {
        for (const auto& warning : loaded.warnings) std::cerr << "nacre-view: warning: " << warning << "\n";
        auto next = std::make_unique<SceneState>();
        next->file = file;
        next->loaded = std::move(loaded);
        next->gpu = std::make_unique<render::GpuScene>(next->loaded.scene, next->loaded.flat,
                                                       render::TextureSettings{options_.shot.anisotropy});
        next->picker = std::make_unique<app::ScenePicker>(next->loaded, *next->gpu);
        for (const auto& instance : next->loaded.flat.lights) {
            const scene::Light& light = next->loaded.scene.lights.at(static_cast<std::size_t>(instance.light));
            LightEdit edit{light.name, light.type, light.color, light.intensity, light.range.value_or(0.0f)};
            // As lightsFromScene computes them, so that unedited values give its LightSet bit for bit.
            edit.position = glm::dvec3(instance.world[3]);
            const glm::dvec3 back = glm::dvec3(instance.world[2]);
            if (glm::length(back) > 0.0) edit.direction = -glm::normalize(back);
            edit.innerCone = light.innerConeAngle;
            edit.outerCone = light.outerConeAngle;
            next->lights.push_back(edit);
        }
        scene_ = std::move(next);
        cullingLock_.reset();  // a frozen frustum of the previous scene means nothing here
        error_.clear();
        sceneCamera_ = options_.shot.cameraIndex;
        if (sceneCamera_ && *sceneCamera_ >= static_cast<int>(scene_->loaded.flat.cameras.size())) sceneCamera_.reset();
        rebuildEnvironment();
        resetCamera();
    }

    // --camera as nacre-shot reads it: a camera the file lacks is bad input (std::out_of_range).
    void resetCamera() {
        if (!scene_) return;
        const float aspect = aspectRatio();
        const auto& loaded = scene_->loaded;
        render::CameraView chosen;
        if (!sceneCamera_) {
            chosen = render::defaultCamera(loaded.scene, loaded.flat, aspect);
        } else {
            try {
                chosen = render::cameraFromScene(loaded.scene, loaded.flat, *sceneCamera_, aspect);
            } catch (const std::out_of_range& error) {
                throw std::out_of_range(scene_->file.string() + ": " + error.what());
            }
        }
        camera_.reset(chosen, 0.5 * (loaded.flat.boundsMin + loaded.flat.boundsMax));
        changed();
    }

    void nextSceneCamera() {
        if (!scene_) return;
        const int count = static_cast<int>(scene_->loaded.flat.cameras.size());
        if (count == 0) return;
        sceneCamera_ = sceneCamera_ ? (*sceneCamera_ + 1) % count : (count > 1 ? 1 : 0);
        resetCamera();
    }

    void changed() { dirty_ = true; pickStale_ = true; framesToDraw_ = FRAMES_AFTER_EVENT; }
    void touched() { framesToDraw_ = FRAMES_AFTER_EVENT; }  // the panel may change, not the image
    bool wantsFrame() const { return framesToDraw_ > 0 || dirty_; }

    // ---- input, from the window or from a script: the same handlers ---------------------------------
    // In fly mode a drag looks about the eye instead of orbiting the target.
    void orbit(double dx, double dy) {
        if (flyMode_) camera_.look(dx, dy);
        else camera_.orbit(dx, dy);
        changed();
    }
    void fly(double forward, double right, double up) { camera_.fly(forward, right, up); changed(); }
    // The cursor in framebuffer pixels (y down): what is under it shows in the panel.
    void setCursor(double x, double y) {
        cursor_ = {x, y};
        pickStale_ = true;
        touched();
    }
    void pan(double dx, double dy) { camera_.pan(dx, dy, window_.framebufferSize().second); changed(); }
    void zoom(double steps) { camera_.zoom(steps); changed(); }
    void key(int glfwKey) {
        if (flyMode_ && flyDirection(glfwKey)) {
            const glm::dvec3 d = *flyDirection(glfwKey) * flyStep();
            fly(d.x, d.y, d.z);
        } else if (glfwKey == GLFW_KEY_G) {
            flyMode_ = !flyMode_;
            touched();
        } else if (glfwKey == GLFW_KEY_F) {
            if (!scene_) return;
            const auto& flat = scene_->loaded.flat;
            camera_.frame(flat.boundsMin, flat.boundsMax, aspectRatio());
            changed();
        } else if (glfwKey == GLFW_KEY_R) {
            sceneCamera_ = options_.shot.cameraIndex;
            resetCamera();
        } else if (glfwKey == GLFW_KEY_C) {
            nextSceneCamera();
        } else if (glfwKey == GLFW_KEY_P) {
            screenshotRequested_ = true;
            changed();
        } else if (glfwKey == GLFW_KEY_H) {
            panelVisible_ = !panelVisible_;
            changed();
        } else if (glfwKey == GLFW_KEY_B) {
            overlayOn_ = !overlayOn_;
            changed();
        } else if (glfwKey == GLFW_KEY_L) {
            // Freeze (or release) the culling camera where the view is now: moving away then shows
            // what that frustum drops (the Renderer culls with it, the overlay colours the dropped).
            if (cullingLock_) cullingLock_.reset();
            else cullingLock_ = camera_.view();
            changed();
        } else if (glfwKey == GLFW_KEY_ESCAPE) {
            window_.requestClose();
        } else if (glfwKey >= GLFW_KEY_1 && glfwKey <= GLFW_KEY_9) {
            view_ = glfwKey - GLFW_KEY_1;
            changed();
        }
    }

    // Throws view::ScriptError for a bad argument.
    void play(const view::ScriptEvent& event) {
        if (event.verb == "orbit") orbit(event.number(0), event.number(1));
        else if (event.verb == "pan") pan(event.number(0), event.number(1));
        else if (event.verb == "zoom") zoom(event.number(0));
        else if (event.verb == "exposure") { settings_.exposureEv = static_cast<float>(event.number(0)); changed(); }
        else if (event.verb == "camera") { sceneCamera_ = static_cast<int>(event.number(0)); resetCamera(); }
        else if (event.verb == "cursor") setCursor(event.number(0), event.number(1));
        else if (event.verb == "fly") fly(event.number(0), event.number(1), event.number(2));
        else if (event.verb == "frame") { changed(); drawFrame(); }
        else if (event.verb == "drop") { for (const auto& file : event.arguments) dropped(file); }
        else if (event.verb == "wait-shaders") waitForShaders(event.number(0));
        else if (event.verb == "light") playLight(event);
        else if (event.verb == "bvh-depth") { overlaySettings_.maxDepth = static_cast<int>(event.number(0)); changed(); }
        else if (event.verb == "view" || event.verb == "tonemap" || event.verb == "key") {
            const std::string& name = event.arguments[0];
            if (event.verb == "view") {
                const auto index = viewFromName(name);
                if (!index) throw view::ScriptError("line " + std::to_string(event.line) + ": unknown view '" + name + "'");
                view_ = *index;
            } else if (event.verb == "tonemap") {
                const auto tonemap = render::parseTonemap(name);
                if (!tonemap) throw view::ScriptError("line " + std::to_string(event.line) + ": unknown tone map '" + name + "'");
                settings_.tonemap = *tonemap;
            } else {
                if (name.size() != 1 || !((name[0] >= 'A' && name[0] <= 'Z') || (name[0] >= '1' && name[0] <= '9')))
                    throw view::ScriptError("line " + std::to_string(event.line) + ": unknown key '" + name + "'");
                key(name[0] >= 'A' ? GLFW_KEY_A + (name[0] - 'A') : GLFW_KEY_1 + (name[0] - '1'));
            }
            changed();
        }
    }

    // ---- one frame --------------------------------------------------------------------------------
    // Renders when something changed, presents, reads the presented image back when a screenshot is
    // due (before the panel is drawn over it), draws the panel, swaps.
    void drawFrame(const std::filesystem::path& screenshotFile = {}) {
        flyHeldKeys();
        auto [width, height] = window_.framebufferSize();
        if (framesToDraw_ > 0) --framesToDraw_;
        if (width <= 0 || height <= 0) return;  // minimized
        if (width != imageWidth_ || height != imageHeight_) {
            camera_.setAspect(static_cast<float>(width) / static_cast<float>(height));
            dirty_ = true;
        }
        if (dirty_) renderImage(width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, width, height);
        glDisable(GL_SCISSOR_TEST);
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        // Rows are top to bottom in the image, bottom to top in GL: the blit flips them.
        glBlitNamedFramebuffer(presentFramebuffer_.name(), 0, 0, 0, imageWidth_, imageHeight_, 0, imageHeight_,
                               imageWidth_, 0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        if (!screenshotFile.empty() || screenshotRequested_) {
            std::filesystem::path file = screenshotFile;
            if (file.empty()) file = "nacre-view-" + std::to_string(++screenshotCount_) + ".png";
            screenshotRequested_ = false;
            saveScreenshot(file);
        }
        if (options_.panel && panelVisible_) drawPanel();
        window_.swapBuffers();
        ++framesDrawn_;
    }

    int framesDrawn() const { return framesDrawn_; }
    const std::string& error() const { return error_; }
    std::vector<std::string> takeGlErrors() {
        std::vector<std::string> errors = std::move(glErrors_);
        glErrors_.clear();
        for (auto& error : debug_.takeErrors()) errors.push_back(std::move(error));
        return errors;
    }

    // ---- what is under the cursor ---------------------------------------------------------------------
    const app::PickResult* picked() {
        if (!scene_ || !cursor_) return nullptr;
        if (pickStale_) {
            const auto [width, height] = window_.framebufferSize();
            pick_ = scene_->picker->pick(camera_.view(), std::max(width, 1), std::max(height, 1), cursor_->x, cursor_->y);
            pickStale_ = false;
        }
        return &pick_;
    }

    // --print-pick: the node, mesh and material under the cursor, one item a line.
    void printPick(std::ostream& out) {
        const app::PickResult* pick = picked();
        if (!pick) {
            out << "pick: no cursor (script event 'cursor X Y') or no scene\n";
            return;
        }
        out << "pick " << cursor_->x << " " << cursor_->y << ": " << (*pick ? "hit" : "nothing") << "\n";
        if (!*pick) return;
        out << "node " << pick->node << " " << pick->nodeName << "\n";
        out << "mesh " << pick->mesh << " " << pick->meshName << " primitive " << pick->primitive << "\n";
        out << "material " << pick->material << " " << pick->materialName << "\n";
        for (const auto& line : app::describeMaterial(*pick->materialData)) out << line << "\n";
        out << "position " << pick->position.x << " " << pick->position.y << " " << pick->position.z << "\n";
    }

    // ---- shader reload ------------------------------------------------------------------------------
    // At most once a second (the idle loop wakes up for it): a changed shader file makes a new Renderer.
    void pollShaders() {
        const auto now = std::chrono::steady_clock::now();
        if (now - lastShaderPoll_ < std::chrono::seconds(1)) return;
        lastShaderPoll_ = now;
        if (shadersChanged()) reloadShaders();
    }

    // A new render::Renderer (its programs compile on first use) and CullingOverlay render the
    // current frame; when an environment shader (env_*, or an include) changed, the GpuEnvironment is
    // rebuilt too, its programs compiled from the new files (and the preprocessing cache bypassed from
    // then on, or it would hand back results of the old shaders). When a shader fails to compile or
    // link, the previous objects stay and the message is shown.
    void reloadShaders() {
        for (auto& error : debug_.takeErrors()) glErrors_.push_back(std::move(error));
        auto previous = std::move(renderer_);
        auto previousOverlay = std::move(overlay_);
        auto previousEnvironment = std::move(environment_);
        const bool previousEdited = environmentShadersEdited_;
        renderer_ = std::make_unique<render::Renderer>(shaderRoot_);
        bool environmentTouched = false;
        for (const auto& file : changedShaderFiles_) {
            const std::string name = file.filename().string();
            environmentTouched |= name.rfind("env_", 0) == 0 || file.parent_path().filename() == "include";
        }
        try {
            overlay_ = std::make_unique<render::CullingOverlay>(shaderRoot_);  // compiles its program now
            if (environmentTouched && environmentMap_) {
                environmentShadersEdited_ = true;
                rebuildEnvironment();
            } else {
                environment_ = std::move(previousEnvironment);
            }
            const auto [width, height] = window_.framebufferSize();
            if (width > 0 && height > 0) renderImage(width, height);
            shaderError_.clear();
            message_ = "shaders reloaded from " + shaderRoot_.string();
            std::cerr << "nacre-view: " << message_ << "\n";
        } catch (const std::exception& error) {
            renderer_ = std::move(previous);
            overlay_ = std::move(previousOverlay);
            if (previousEnvironment) environment_ = std::move(previousEnvironment);
            environmentShadersEdited_ = previousEdited;
            shaderError_ = std::string("shader reload failed, the previous shaders stay: ") + error.what();
            std::cerr << "nacre-view: " << shaderError_ << "\n";
            debug_.takeErrors();  // the compiler's message, said above: not an internal error
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glUseProgram(0);
        }
        changed();
    }

private:
    // Fly mode's keys: (forward, right, up) of one press.
    static std::optional<glm::dvec3> flyDirection(int glfwKey) {
        switch (glfwKey) {
        case GLFW_KEY_W: return glm::dvec3(1, 0, 0);
        case GLFW_KEY_S: return glm::dvec3(-1, 0, 0);
        case GLFW_KEY_D: return glm::dvec3(0, 1, 0);
        case GLFW_KEY_A: return glm::dvec3(0, -1, 0);
        case GLFW_KEY_E: return glm::dvec3(0, 0, 1);
        case GLFW_KEY_Q: return glm::dvec3(0, 0, -1);
        default: return std::nullopt;
        }
    }
    // One key press moves 2 % of the scene's diagonal (held keys: 25 % a second).
    double flyStep() const {
        if (!scene_) return 0.1;
        const auto& flat = scene_->loaded.flat;
        const double diagonal = flat.boundsMin.x <= flat.boundsMax.x ? glm::length(flat.boundsMax - flat.boundsMin) : 1.0;
        return std::max(diagonal, 1e-3) * 0.02;
    }

    // Held fly keys move the camera continuously (interactive mode).
    void flyHeldKeys() {
        const auto now = std::chrono::steady_clock::now();
        const double seconds = std::min(std::chrono::duration<double>(now - lastFlyTime_).count(), 0.1);
        lastFlyTime_ = now;
        if (!flyMode_ || ImGui::GetCurrentContext() == nullptr || ImGui::GetIO().WantCaptureKeyboard) return;
        glm::dvec3 move(0.0);
        for (int key : {GLFW_KEY_W, GLFW_KEY_S, GLFW_KEY_A, GLFW_KEY_D, GLFW_KEY_E, GLFW_KEY_Q})
            if (glfwGetKey(window_.handle(), key) == GLFW_PRESS) move += *flyDirection(key);
        if (move == glm::dvec3(0.0)) return;
        move *= flyStep() * 12.5 * seconds;
        fly(move.x, move.y, move.z);
    }

    void playLight(const view::ScriptEvent& event) {
        const std::string where = "line " + std::to_string(event.line) + ": light: ";
        const double index = event.number(0);
        if (!scene_ || index < 0 || index >= static_cast<double>(scene_->lights.size()) || index != std::floor(index))
            throw view::ScriptError(where + "no light " + event.arguments[0] + " (the scene has " +
                                    std::to_string(scene_ ? scene_->lights.size() : 0) + ")");
        LightEdit& light = scene_->lights[static_cast<std::size_t>(index)];
        const std::string& what = event.arguments[1];
        const std::size_t count = event.arguments.size();
        if (what == "intensity" && count == 3) light.intensity = static_cast<float>(event.number(2));
        else if (what == "range" && count == 3) light.range = static_cast<float>(event.number(2));
        else if (what == "color" && count == 5)
            light.color = glm::vec3(static_cast<float>(event.number(2)), static_cast<float>(event.number(3)),
                                    static_cast<float>(event.number(4)));
        else if (what == "position" && count == 5)
            light.position = glm::dvec3(event.number(2), event.number(3), event.number(4));
        else if (what == "direction" && count == 5) {
            const glm::dvec3 direction(event.number(2), event.number(3), event.number(4));
            if (glm::length(direction) == 0.0) throw view::ScriptError(where + "a direction of length 0");
            light.direction = glm::normalize(direction);
        } else if (what == "cone" && count == 4) {
            light.innerCone = static_cast<float>(glm::radians(event.number(2)));
            light.outerCone = static_cast<float>(glm::radians(event.number(3)));
        } else
            throw view::ScriptError(where + "expected 'light I intensity V', 'light I range R', 'light I color R G B', "
                                            "'light I position X Y Z', 'light I direction X Y Z' or "
                                            "'light I cone INNER OUTER' (degrees)");
        clampCones(light);
        changed();
    }

    // glTF's bounds (KHR_lights_punctual): 0 <= inner <= outer <= pi/2.
    static void clampCones(LightEdit& light) {
        constexpr float HALF_PI = 1.57079632679489662f;
        light.outerCone = std::clamp(light.outerCone, 0.0f, HALF_PI);
        light.innerCone = std::clamp(light.innerCone, 0.0f, light.outerCone);
    }

    bool shadersChanged() {
        auto times = shaderTimes(shaderRoot_);
        if (times == shaderTimes_) return false;
        changedShaderFiles_.clear();
        for (const auto& [file, time] : times)
            if (auto old = shaderTimes_.find(file); old == shaderTimes_.end() || old->second != time)
                changedShaderFiles_.push_back(file);
        for (const auto& [file, time] : shaderTimes_)
            if (!times.count(file)) changedShaderFiles_.push_back(file);
        shaderTimes_ = std::move(times);
        return true;
    }

    void waitForShaders(double seconds) {
        changed();
        drawFrame();
        std::cerr << "nacre-view: waiting for a change under " << shaderRoot_.string() << std::endl;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (std::chrono::steady_clock::now() < deadline) {
            if (shadersChanged()) {
                reloadShaders();
                return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        std::cerr << "nacre-view: no shader changed in " << seconds << " s\n";
    }

    float aspectRatio() const {
        const auto [width, height] = window_.framebufferSize();
        return width > 0 && height > 0 ? static_cast<float>(width) / static_cast<float>(height)
                                        : static_cast<float>(options_.shot.width) / static_cast<float>(options_.shot.height);
    }

    // The scene's lights as nacre-shot makes them; the default light follows the current camera.
    render::LightSet lights(const render::CameraView& view) const {
        render::LightSet set = render::lightsFromScene(scene_->loaded.scene, scene_->loaded.flat, view);
        for (std::size_t i = 0; i < set.lights.size() && i < scene_->lights.size(); ++i) {  // the panel's edits
            const LightEdit& edit = scene_->lights[i];
            set.lights[i].intensityModel = glm::vec4(render::radiantIntensity(edit.color, edit.intensity), set.lights[i].intensityModel.w);
            set.lights[i].positionRange = glm::vec4(glm::vec3(edit.position - view.eye), edit.range);
            set.lights[i].directionType = glm::vec4(glm::vec3(edit.direction), set.lights[i].directionType.w);
            set.lights[i].spotCones = glm::vec4(std::cos(edit.outerCone), std::cos(edit.innerCone), 0.0f, 0.0f);
        }
        if (set.lights.empty() && options_.shot.defaultLight && !environment_) {
            set.lights.push_back(render::defaultDirectionalLight(view));
            set.hasDirectional = true;
            set.isDefault = true;
        }
        return set;
    }

    void rebuildEnvironment() {
        environment_.reset();
        if (!environmentMap_ || !environmentOn_ || !scene_) return;
        render::EnvironmentSettings settings = environmentSettings_;
        settings.sceneMinimumRoughness = scene_->gpu->minimumRoughness();
        if (environmentShadersEdited_) settings.useCache = false;
        environment_ = std::make_unique<render::GpuEnvironment>(*environmentMap_, settings, shaderRoot_);
        changed();
    }

    render::FrameSettings frameSettings(int width, int height, render::Output output) const {
        render::FrameSettings settings = settings_;
        settings.width = width;
        settings.height = height;
        settings.output = output;
        settings.cullingView = cullingLock_;
        return settings;
    }

    void renderImage(int width, int height) {
        dirty_ = false;
        if (width != imageWidth_ || height != imageHeight_) {
            image_ = gl::Texture::create2D(GL_RGBA8, width, height);
            glNamedFramebufferTexture(presentFramebuffer_.name(), GL_COLOR_ATTACHMENT0, image_.name(), 0);
            imageWidth_ = width;
            imageHeight_ = height;
        }
        const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
        if (!scene_) {  // no scene yet: the G-buffer views' dark grey, uncovered
            std::vector<std::uint8_t> pixels(count * 4, 32);
            for (std::size_t i = 0; i < count; ++i) pixels[4 * i + 3] = 255;
            glTextureSubImage2D(image_.name(), 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
            alpha_.assign(count, 0);
            return;
        }
        const render::CameraView& view = camera_.view();
        const bool final = view_ == 0;
        render::FrameSettings settings = frameSettings(width, height, final ? render::Output::Display : render::Output::AovImage);
        if (!final) settings.aov = static_cast<render::Aov>(view_ - 1);
        stats_ = renderer_->render(*scene_->gpu, view, lights(view), settings, environment_.get());
        const std::vector<std::uint8_t> pixels =
            final ? renderer_->readDisplay()
                  : view::channelToDisplay(settings.aov, renderer_->readLinear(), width, height, &channelRange_);
        glTextureSubImage2D(image_.name(), 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        alpha_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
        for (std::size_t i = 0; i < alpha_.size(); ++i) alpha_[i] = pixels[4 * i + 3];
        overlayDrawn_ = false;
        if (overlayOn_) {
            // Over the uploaded frame (rows top first, hence the flip), seen through the current camera,
            // visibility from the frozen culling camera when there is one.
            overlayStats_ = overlay_->draw(*scene_->gpu, view, cullingLock_ ? *cullingLock_ : view,
                                           presentFramebuffer_.name(), width, height, overlaySettings_, true);
            overlayDrawn_ = true;
        }
    }

    // The PNG is the window's back buffer as presented (the panel not yet drawn); where the window has
    // no alpha channel, alpha is the frame's coverage, as nacre-shot writes it. The EXR beside it is
    // the frame's linear radiance (or the G-buffer channel's floats), rendered by the same Renderer.
    void saveScreenshot(const std::filesystem::path& file) {
        const int width = imageWidth_, height = imageHeight_;
        std::vector<std::uint8_t> rows(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
        glFinish();
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadBuffer(GL_BACK);
        glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
        std::vector<std::uint8_t> pixels(rows.size());
        const std::size_t stride = static_cast<std::size_t>(width) * 4;
        for (int y = 0; y < height; ++y)
            std::copy_n(rows.data() + static_cast<std::size_t>(height - 1 - y) * stride, stride,
                        pixels.data() + static_cast<std::size_t>(y) * stride);
        if (window_.alphaBits() == 0 || view_ != 0) {
            std::vector<std::uint8_t> alpha = alpha_;
            if (overlayDrawn_) {  // the overlay's lines are opaque: the presented image's alpha has them
                std::vector<std::uint8_t> presented(pixels.size());
                glGetTextureImage(image_.name(), 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(presented.size()),
                                  presented.data());
                for (std::size_t i = 0; i < alpha.size(); ++i) alpha[i] = presented[4 * i + 3];
            }
            for (std::size_t i = 0; i < alpha.size(); ++i) pixels[4 * i + 3] = alpha[i];
        }
        image::writePng8(file, width, height, 4, pixels.data());

        std::filesystem::path exr = file;
        exr.replace_extension(".exr");
        if (scene_) {
            const render::CameraView& view = camera_.view();
            render::FrameSettings settings =
                frameSettings(width, height, view_ == 0 ? render::Output::Radiance : render::Output::AovImage);
            if (view_ != 0) settings.aov = static_cast<render::Aov>(view_ - 1);
            renderer_->render(*scene_->gpu, view, lights(view), settings, environment_.get());
            image::writeExrFloat(exr, image::ImageF{width, height, 4, renderer_->readLinear()});
        } else {
            image::writeExrFloat(exr, image::ImageF{width, height, 4, std::vector<float>(alpha_.size() * 4, 0.0f)});
        }
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        std::cerr << "nacre-view: wrote " << file.string() << " and " << exr.string() << "\n";
        message_ = "wrote " + file.string() + " and " + exr.string();
    }

    void drawPanel() {
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowBgAlpha(0.8f);
        ImGui::Begin("nacre-view");
        if (scene_) ImGui::TextUnformatted(scene_->file.filename().string().c_str());
        else ImGui::TextColored(ImVec4(1, 0.9f, 0.4f, 1), "no scene: drop a glTF file (.gltf, .glb) on this window");
        if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", error_.c_str());
        if (!shaderError_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", shaderError_.c_str());
        if (!message_.empty()) ImGui::TextUnformatted(message_.c_str());
        ImGui::Text("%dx%d  frame %.2f ms (%.0f fps if every frame rendered)", imageWidth_, imageHeight_, stats_.frameMs,
                    stats_.frameMs > 0 ? 1000.0 / stats_.frameMs : 0.0);
        ImGui::Text("cull %.3f ms", stats_.cullMs);
        if (ImGui::BeginTable("passes", 3, ImGuiTableFlags_SizingFixedFit)) {
            ImGui::TableSetupColumn("pass");
            ImGui::TableSetupColumn("GPU ms");
            ImGui::TableSetupColumn("CPU ms");
            ImGui::TableHeadersRow();
            for (const auto& pass : stats_.passes) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn(); ImGui::TextUnformatted(pass.name.c_str());
                ImGui::TableNextColumn(); ImGui::Text("%.3f", pass.gpuMs);
                ImGui::TableNextColumn(); ImGui::Text("%.3f", pass.cpuMs);
            }
            ImGui::EndTable();
        }
        ImGui::Text("objects %zu drawn / %zu (%zu culled)", stats_.objectsVisible, stats_.objectsTotal,
                    stats_.objectsTotal - stats_.objectsVisible);
        ImGui::Text("triangles %zu  draw calls %zu  lights %zu", stats_.triangles, stats_.drawCalls, stats_.lightsTotal);
        int view = view_;
        if (ImGui::Combo("view", &view, VIEW_NAMES.data(), static_cast<int>(VIEW_NAMES.size()))) { view_ = view; changed(); }
        drawLegend();
        if (ImGui::SliderFloat("exposure EV", &settings_.exposureEv, -10.0f, 10.0f)) changed();
        int tonemap = static_cast<int>(settings_.tonemap);
        if (ImGui::Combo("tone map", &tonemap, TONEMAP_NAMES.data(), static_cast<int>(TONEMAP_NAMES.size()))) {
            settings_.tonemap = static_cast<render::Tonemap>(tonemap);
            changed();
        }
        if (environmentMap_) {
            bool rebuild = ImGui::Checkbox("environment", &environmentOn_);
            ImGui::SliderFloat("env intensity", &environmentSettings_.intensity, 0.0f, 10.0f);
            rebuild |= ImGui::IsItemDeactivatedAfterEdit();
            ImGui::SliderFloat("env rotation", &environmentSettings_.rotationDegrees, -180.0f, 180.0f);
            rebuild |= ImGui::IsItemDeactivatedAfterEdit();
            ImGui::SliderInt("SH order", &environmentSettings_.shOrder, 0, 8);
            rebuild |= ImGui::IsItemDeactivatedAfterEdit();
            if (environment_)
                ImGui::Text("SH window %s", shading::shWindowName(environment_->stats().window.type));
            if (rebuild) {
                rebuildEnvironment();
                changed();
            }
        } else {
            ImGui::TextUnformatted("no environment (--env FILE)");
        }
        drawPickPanel();
        drawLightsPanel();
        drawCullingPanel();
        const auto& target = camera_.target();
        ImGui::Text("target %.3g %.3g %.3g  distance %.3g", target.x, target.y, target.z, camera_.distance());
        if (flyMode_) ImGui::TextUnformatted("fly mode (G): WASD move, E/Q up/down, drag looks");
        ImGui::TextUnformatted("F frame  R reset  C camera  G fly  1-9 view  B boxes  L freeze culling  P screenshot  H panel");
        ImGui::End();
        ImGui::Render();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (ImGui::GetIO().WantCaptureMouse) touched();
    }

    // The light-count heat map's scale (0 to the frame's largest count, the ramp drawn beside it), or
    // the min..max a position or depth view spans.
    void drawLegend() {
        if (view_ == 0 || !channelRange_.ranged) return;
        const auto aov = static_cast<render::Aov>(view_ - 1);
        if (aov == render::Aov::LightCount) {
            ImGui::Text("lights per pixel: 0");
            ImGui::SameLine();
            const ImVec2 at = ImGui::GetCursorScreenPos();
            const float width = 120.0f * ImGui::GetIO().FontGlobalScale, height = ImGui::GetTextLineHeight();
            ImDrawList* draw = ImGui::GetWindowDrawList();
            constexpr int STEPS = 10;
            for (int i = 0; i < STEPS; ++i) {
                const auto a = view::heatRamp(static_cast<float>(i) / STEPS);
                const auto b = view::heatRamp(static_cast<float>(i + 1) / STEPS);
                const ImU32 left = IM_COL32(a[0], a[1], a[2], 255), right = IM_COL32(b[0], b[1], b[2], 255);
                draw->AddRectFilledMultiColor(ImVec2(at.x + width * i / STEPS, at.y),
                                              ImVec2(at.x + width * (i + 1) / STEPS, at.y + height), left, right,
                                              right, left);
            }
            ImGui::Dummy(ImVec2(width, height));
            ImGui::SameLine();
            ImGui::Text("%.0f (the frame's most)", channelRange_.hi[0]);
            ImGui::Text("light culling %s, mean %.2f, max %zu per pixel", stats_.lightCulling.c_str(),
                        stats_.lightsPerPixelMean, stats_.lightsPerPixelMax);
        } else if (aov == render::Aov::Depth) {
            ImGui::Text("depth %.4g to %.4g", channelRange_.lo[0], channelRange_.hi[0]);
        } else {
            ImGui::Text("x %.4g..%.4g  y %.4g..%.4g  z %.4g..%.4g", channelRange_.lo[0], channelRange_.hi[0],
                        channelRange_.lo[1], channelRange_.hi[1], channelRange_.lo[2], channelRange_.hi[2]);
        }
    }

    void drawPickPanel() {
        if (!ImGui::CollapsingHeader("under the cursor", ImGuiTreeNodeFlags_DefaultOpen)) return;
        const app::PickResult* pick = picked();
        if (!pick) return ImGui::TextUnformatted(scene_ ? "(move the cursor over the image)" : "-");
        if (!*pick) return ImGui::TextUnformatted("nothing");
        ImGui::Text("node %d %s", pick->node, pick->nodeName.c_str());
        ImGui::Text("mesh %d %s, primitive %d", pick->mesh, pick->meshName.c_str(), pick->primitive);
        ImGui::Text("material %d %s", pick->material, pick->materialName.c_str());
        for (const auto& line : app::describeMaterial(*pick->materialData)) ImGui::BulletText("%s", line.c_str());
        ImGui::Text("at %.4g %.4g %.4g, %.4g away", pick->position.x, pick->position.y, pick->position.z, pick->hit.distance);
    }

    void drawLightsPanel() {
        if (!scene_ || !ImGui::CollapsingHeader("lights")) return;
        if (scene_->lights.empty()) ImGui::TextUnformatted(lightsTotalText().c_str());
        for (std::size_t i = 0; i < scene_->lights.size(); ++i) {
            LightEdit& light = scene_->lights[i];
            ImGui::PushID(static_cast<int>(i));
            ImGui::Text("%zu %s (%s)", i, light.name.empty() ? "(unnamed)" : light.name.c_str(), lightTypeName(light.type));
            bool edited = ImGui::ColorEdit3("color", &light.color.x);
            edited |= ImGui::DragFloat("intensity", &light.intensity, 0.01f * std::max(light.intensity, 1.0f), 0.0f, 1e9f);
            if (light.type != scene::Light::Type::Directional) {
                edited |= ImGui::DragFloat("range (0: infinite)", &light.range, 0.05f, 0.0f, 1e9f);
                edited |= ImGui::DragScalarN("position", ImGuiDataType_Double, &light.position.x, 3,
                                             static_cast<float>(flyStep() * 0.5), nullptr, nullptr, "%.3f");
            }
            if (light.type != scene::Light::Type::Point) {
                glm::dvec3 direction = light.direction;
                if (ImGui::DragScalarN("direction", ImGuiDataType_Double, &direction.x, 3, 0.01f, nullptr, nullptr,
                                       "%.3f") &&
                    glm::length(direction) > 0.0) {
                    light.direction = glm::normalize(direction);
                    edited = true;
                }
            }
            if (light.type == scene::Light::Type::Spot) {
                edited |= ImGui::SliderAngle("inner cone", &light.innerCone, 0.0f, 90.0f);
                edited |= ImGui::SliderAngle("outer cone", &light.outerCone, 0.0f, 90.0f);
            }
            if (edited) {
                light.intensity = std::max(light.intensity, 0.0f);
                light.range = std::max(light.range, 0.0f);
                clampCones(light);
                changed();
            }
            ImGui::PopID();
        }
    }

    void drawCullingPanel() {
        if (!scene_ || !ImGui::CollapsingHeader("culling")) return;
        if (ImGui::Checkbox("BVH and object boxes (B)", &overlayOn_)) changed();
        bool locked = cullingLock_.has_value();
        if (ImGui::Checkbox("freeze the culling camera (L)", &locked)) {
            if (locked) cullingLock_ = camera_.view();
            else cullingLock_.reset();
            changed();
        }
        if (ImGui::Checkbox("node boxes", &overlaySettings_.nodes)) changed();
        ImGui::SameLine();
        if (ImGui::Checkbox("object boxes", &overlaySettings_.objects)) changed();
        ImGui::SameLine();
        if (ImGui::Checkbox("frustum", &overlaySettings_.frustum)) changed();
        if (ImGui::SliderInt("BVH depth", &overlaySettings_.maxDepth, -1, 32, overlaySettings_.maxDepth < 0 ? "all" : "%d"))
            changed();
        if (overlayDrawn_)
            ImGui::Text("%zu visible (green), %zu culled (red); %zu nodes drawn, tree depth %zu",
                        overlayStats_.objectsVisible, overlayStats_.objectsCulled, overlayStats_.nodesDrawn,
                        overlayStats_.treeDepth);
        if (cullingLock_)
            ImGui::TextUnformatted("frozen: the image shows only what the frozen frustum (white) keeps");
    }

    std::string lightsTotalText() const {
        return options_.shot.defaultLight && !environment_ ? "no glTF light: the default light follows the camera"
                                                           : "no lights";
    }

    view::ViewOptions options_;
    gl::Window& window_;
    gl::DebugOutput debug_{true};
    std::optional<environment::EnvironmentMap> environmentMap_;
    std::unique_ptr<render::GpuEnvironment> environment_;
    render::EnvironmentSettings environmentSettings_;
    bool environmentOn_ = true;
    std::filesystem::path shaderRoot_;
    std::unique_ptr<render::Renderer> renderer_;
    std::unique_ptr<render::CullingOverlay> overlay_;
    bool overlayOn_ = false, overlayDrawn_ = false;
    std::optional<render::CameraView> cullingLock_;  // L: the frozen culling camera
    render::CullingOverlaySettings overlaySettings_;
    render::CullingOverlayStats overlayStats_;
    bool environmentShadersEdited_ = false;  // an env shader was reloaded: the cache would hide the edit
    std::map<std::filesystem::path, std::filesystem::file_time_type> shaderTimes_;
    std::vector<std::filesystem::path> changedShaderFiles_;  // by the last shadersChanged()
    std::chrono::steady_clock::time_point lastShaderPoll_, lastFlyTime_;
    std::string shaderError_;
    std::vector<std::string> glErrors_;
    std::optional<glm::dvec2> cursor_;
    app::PickResult pick_;
    bool pickStale_ = true;
    bool flyMode_ = false;
    std::unique_ptr<SceneState> scene_;
    std::optional<int> sceneCamera_;
    view::OrbitCamera camera_;
    render::FrameSettings settings_;
    render::FrameStats stats_;
    int view_ = 0;
    bool dirty_ = true;
    int framesToDraw_ = FRAMES_AFTER_EVENT;
    bool panelVisible_ = true;
    bool screenshotRequested_ = false;
    int screenshotCount_ = 0;
    int framesDrawn_ = 0;
    std::string error_, message_;
    gl::Texture image_;
    gl::Framebuffer presentFramebuffer_;
    int imageWidth_ = 0, imageHeight_ = 0;
    std::vector<std::uint8_t> alpha_;
    view::ChannelRange channelRange_;  // what the last channel view's mapping spanned (the legend)
};

// ---- the window's input, routed to the viewer's handlers --------------------------------------------
struct Input {
    Viewer* viewer = nullptr;
    double lastX = 0.0, lastY = 0.0;
    bool orbiting = false, panning = false;
    std::vector<std::filesystem::path> dropped;
};

Input* inputOf(GLFWwindow* window) { return static_cast<Input*>(glfwGetWindowUserPointer(window)); }

void installCallbacks(GLFWwindow* window) {
    // Installed before ImGui_ImplGlfw_InitForOpenGL(window, true), which chains to these.
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
        Input* input = inputOf(w);
        const double dx = x - input->lastX, dy = y - input->lastY;
        input->lastX = x;
        input->lastY = y;
        if (input->orbiting) input->viewer->orbit(dx, dy);
        else if (input->panning) input->viewer->pan(dx, dy);
        int windowWidth = 0, windowHeight = 0, fbWidth = 0, fbHeight = 0;
        glfwGetWindowSize(w, &windowWidth, &windowHeight);
        glfwGetFramebufferSize(w, &fbWidth, &fbHeight);
        if (windowWidth > 0 && windowHeight > 0)  // window coordinates to framebuffer pixels (HiDPI)
            input->viewer->setCursor(x * fbWidth / windowWidth, y * fbHeight / windowHeight);
    });
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
        Input* input = inputOf(w);
        input->viewer->touched();
        const bool press = action == GLFW_PRESS;
        if (press && ImGui::GetIO().WantCaptureMouse) return;
        if (button == GLFW_MOUSE_BUTTON_LEFT) {
            const bool pan = (mods & GLFW_MOD_SHIFT) != 0;
            input->orbiting = press && !pan;
            input->panning = press && pan;
        } else if (button == GLFW_MOUSE_BUTTON_MIDDLE) {
            input->panning = press;
            input->orbiting = false;
        }
        glfwGetCursorPos(w, &input->lastX, &input->lastY);
    });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double y) {
        if (ImGui::GetIO().WantCaptureMouse) return inputOf(w)->viewer->touched();
        inputOf(w)->viewer->zoom(y);
    });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
        inputOf(w)->viewer->touched();
        if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
        inputOf(w)->viewer->key(key);
    });
    glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
        for (int i = 0; i < count; ++i) inputOf(w)->dropped.emplace_back(paths[i]);
        inputOf(w)->viewer->touched();
    });
    glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) { inputOf(w)->viewer->changed(); });
    glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) { inputOf(w)->viewer->touched(); });
    glfwSetCharCallback(window, [](GLFWwindow* w, unsigned int) { inputOf(w)->viewer->touched(); });
}

int run(const view::ViewOptions& options) {
    // Everything that is bad input is found before the window opens, as nacre-shot does.
    std::vector<view::ScriptEvent> script;
    if (!options.script.empty()) script = view::readScript(options.script);
    app::LoadedScene loaded;
    if (!options.noScene) loaded = app::loadScene(options.shot.scene, options.shot.sceneIndex, options.shot.maxTriangles);
    if (options.shot.cameraIndex && !options.noScene) {  // a camera the file lacks: std::out_of_range naming the file, exit 2
        try {
            render::cameraFromScene(loaded.scene, loaded.flat, *options.shot.cameraIndex, 1.0f);
        } catch (const std::out_of_range& error) {
            throw std::out_of_range(options.shot.scene.string() + ": " + error.what());
        }
    }
    std::optional<environment::EnvironmentMap> environmentMap;
    if (!options.shot.environment.empty()) {
        environmentMap = environment::loadEnvironmentMap(options.shot.environment);
        if (environmentMap->sanitized.total() > 0)
            std::cerr << "nacre-view: warning: " << options.shot.environment.string() << ": "
                      << environmentMap->sanitized.total() << " texel channel(s) were NaN, infinite or negative: replaced\n";
    }

    gl::Window window({options.shot.width, options.shot.height, options.noScene ? std::string("nacre-view (drop a glTF)") : "nacre-view " + options.shot.scene.filename().string(),
                       !options.hidden, options.vsync, true});
    const auto [fbWidth, fbHeight] = window.framebufferSize();
    if (fbWidth != options.shot.width || fbHeight != options.shot.height)
        std::cerr << "nacre-view: the window's framebuffer is " << fbWidth << "x" << fbHeight << " (asked "
                  << options.shot.width << "x" << options.shot.height << "): frames are rendered at its size\n";

    Viewer viewer(options, window, std::move(environmentMap));
    if (options.noScene) std::cerr << "nacre-view: no scene: drop a glTF file (.gltf, .glb) on the window\n";
    else viewer.adopt(options.shot.scene, std::move(loaded));

    Input input;
    input.viewer = &viewer;
    glfwSetWindowUserPointer(window.handle(), &input);
    installCallbacks(window.handle());
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working folder
    const auto [scaleX, scaleY] = window.contentScale();
    ImGui::GetStyle().ScaleAllSizes(scaleY);
    ImGui::GetIO().FontGlobalScale = scaleY;
    if (scaleX != 1.0f || scaleY != 1.0f)  // HiDPI: the panel is scaled, frames keep the framebuffer's size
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

    int status = EXIT_OK;
    if (options.frames > 0) {
        for (const auto& event : script) viewer.play(event);
        for (int frame = 0; frame < options.frames; ++frame) {
            glfwPollEvents();
            viewer.changed();  // scripted frames are all drawn
            viewer.drawFrame(frame + 1 == options.frames ? options.screenshot : std::filesystem::path());
        }
        if (options.printPick) viewer.printPick(std::cout);
    } else {
        const double quitAt = options.quitAfter > 0.0 ? glfwGetTime() + options.quitAfter : 0.0;
        while (!window.shouldClose()) {
            // No busy loop: sleep until an event when nothing is to be drawn.
            if (viewer.wantsFrame()) glfwPollEvents();
            else glfwWaitEventsTimeout(1.0);  // wakes up once a second to look for shader changes
            if (quitAt > 0.0 && glfwGetTime() >= quitAt) break;
            viewer.pollShaders();
            for (const auto& file : input.dropped) viewer.dropped(file);
            input.dropped.clear();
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

}  // namespace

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
