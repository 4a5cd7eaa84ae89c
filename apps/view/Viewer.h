#pragma once
// The viewer's core: the scene (loaded, uploaded, pickable, its light edits, its animations), the
// camera, the Renderer and what it renders with, and one frame: pose the scene when its animation
// moved, render when something changed, present it on the
// GPU (Presenter.h, ChannelViewPass.h), save a screenshot, draw the panel, swap. Input (Input.h), the panel
// (Panel.h), the script player (ScriptPlayer.h) and the shader watcher (ShaderWatcher.h) act on it through
// the handlers below.

#include "common/SceneLoading.h"
#include "common/ScenePick.h"
#include "environment/EnvironmentMap.h"
#include "gl/DebugOutput.h"
#include "gl/Objects.h"
#include "gl/Window.h"
#include "render/CullingOverlay.h"
#include "render/Renderer.h"
#include "render/Supersampler.h"
#include "view/AnimationPlayer.h"
#include "view/ChannelView.h"
#include "view/ChannelViewPass.h"
#include "view/LightEdits.h"
#include "view/OrbitCamera.h"
#include "view/Presenter.h"
#include "view/ViewOptions.h"

#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace nacre::view {

// View 0 is the final image, view 1 + k the G-buffer channel render::Aov(k).
inline constexpr std::array<const char*, 9> VIEW_NAMES = {
    "final", "position", "normal", "albedo", "roughness", "metallic", "depth", "emissive", "light-count"};
std::optional<int> viewFromName(const std::string& name);

// What the user changes besides the camera (keys, the panel, a script): after an edit, changed().
struct ViewState {
    int view = 0;                   // VIEW_NAMES
    render::FrameSettings settings; // exposure, tone map, ...: nacre-shot's; size and output per frame
    bool overlayOn = false;         // B: the culling overlay
    render::CullingOverlaySettings overlaySettings;
    std::optional<render::CameraView> cullingLock; // L: the frozen culling camera
    bool environmentOn = true;                     // edits of these two: rebuildEnvironment()
    render::EnvironmentSettings environmentSettings;
    bool panelVisible = true; // H
};

struct SceneState {
    std::filesystem::path file;
    app::LoadedScene loaded; // loaded.flat: the current pose
    // The flat scene as loaded (the rest pose): the framing camera and the orbit target come from it,
    // as nacre-shot frames the rest pose, so that the framing holds still while the scene moves.
    scene::FlatScene rest;
    std::unique_ptr<render::GpuScene> gpu;
    // Reads `loaded` and `gpu`; it copies the drawables' transforms, so a new pose drops it and the
    // next pick builds it again (Viewer::picked).
    std::unique_ptr<app::ScenePicker> picker;
    std::vector<LightEdit> lights;
    AnimationPlayer animation;  // plays loaded.scene's animations
    std::optional<int> variant; // KHR_materials_variants: the variant drawn (none: the file's defaults)
};

class Viewer {
  public:
    Viewer(ViewOptions options, gl::Window& window,
           std::optional<environment::EnvironmentMap> environmentMap);

    // A file dropped on the window (the drop callback's queue, or a script's `drop`): it replaces the
    // scene, or, when it fails to load, the previous scene stays and the panel shows the error.
    void dropped(const std::filesystem::path& file);
    // Loads `file` (the scene index and triangle limit of the command line). On failure the
    // previous scene stays, and the error is kept for the panel, said on stderr and returned.
    std::optional<std::string> load(const std::filesystem::path& file);
    // Uploads a loaded scene and makes it current. A --camera the file lacks falls back to the
    // default camera (the command line's own scene was checked before the window opened).
    void adopt(const std::filesystem::path& file, app::LoadedScene loaded);

    // The scene's camera `index` (nullopt: the default camera); throws std::out_of_range naming the
    // file for a camera it lacks, as nacre-shot's --camera.
    void useSceneCamera(std::optional<int> index);
    void useCommandLineCamera() { useSceneCamera(options_.shot.cameraIndex); } // R
    void nextSceneCamera();                                                    // C
    void frameScene();                                                         // F
    void toggleCullingLock();                                                  // L

    void changed(); // the image must be rendered again
    void touched(); // the panel may change, not the image
    // A playing animation wants every frame; otherwise only a change or an event does.
    bool wantsFrame() const {
        return framesToDraw_ > 0 || dirty_ || accumulating() || (scene_ && scene_->animation.playing());
    }
    // Still frames accumulate jittered samples (docs/viewer.md): how many the final image converges to
    // (--samples, else nacre-shot's default; 1 for a G-buffer view, with --aa or the culling overlay),
    // and how many it has.
    int stillSamples() const;
    int samplesShown() const { return accumulation_ ? accumulation_->progressiveSamples() : 0; }

    // The scene's animations (null without a scene): the panel and the script change them, and the
    // change shows from the next applyPose (the start of every frame, or a script's event).
    AnimationPlayer* animation() { return scene_ ? &scene_->animation : nullptr; }
    // When the animation's pose changed: the nodes posed, the scene flattened again, the GpuScene's
    // drawables and BVH posed (GpuScene::setPose), the lights not moved by hand at their nodes, and a
    // glTF camera the user has not moved since it was chosen placed where its node is now.
    void applyPose();
    // A script's `weight NODE K W`: morph weight K of node NODE. Throws ScriptError (naming the line) for
    // a node that has no morph targets in the scene shown, or a target it lacks.
    void setMorphWeight(const ScriptEvent& event);
    // KHR_materials_variants: "default", a variant's name or index. The scene's GpuScene is made again
    // with that variant's materials (only the drawn materials are uploaded, as in nacre-shot). A name
    // the scene lacks throws scene::LoadError (bad input), naming the variants.
    void selectMaterialVariant(const std::string& nameOrIndex);

    // Renders when something changed, presents, saves the screenshot when one is due (`file`, or P's
    // nacre-view-N.png) before the panel is drawn over it, draws the panel, swaps. `beforeFrame` runs
    // first (held fly keys), `drawPanel` draws the panel.
    void drawFrame(const std::filesystem::path& screenshotFile = {});
    void setFrameHooks(std::function<void()> beforeFrame, std::function<void()> drawPanel);
    void requestScreenshot() {
        screenshotRequested_ = true;
        changed();
    }

    // A new Renderer and CullingOverlay (and GpuEnvironment when an environment shader changed) from
    // the shader files; on a compile or link failure the previous ones stay and the message is shown.
    void reloadShaders(bool environmentTouched);
    void rebuildEnvironment();

    // The cursor in framebuffer pixels (y down): what is under it shows in the panel.
    void setCursor(double x, double y);
    const app::PickResult* picked();
    void printPick(std::ostream& out); // --print-pick: the node, mesh and material, one item a line

    std::vector<std::string> takeGlErrors();
    int framesDrawn() const { return framesDrawn_; }

    ViewState& state() { return state_; }
    OrbitCamera& camera() { return camera_; }
    SceneState* scene() { return scene_.get(); }
    gl::Window& window() { return window_; }
    const ViewOptions& options() const { return options_; }
    const std::filesystem::path& shaderRoot() const { return shaderRoot_; }
    bool hasEnvironmentMap() const { return environmentMap_.has_value(); }
    const render::GpuEnvironment* environment() const { return environment_.get(); }
    const render::FrameStats& stats() const { return stats_; }
    const ChannelRange& channelRange() const { return channelRange_; }
    const render::CullingOverlayStats* overlayStats() const {
        return overlayDrawn_ ? &overlayStats_ : nullptr;
    }
    const std::string& error() const { return error_; }
    const std::string& shaderError() const { return shaderError_; }
    const std::string& message() const { return message_; }
    std::pair<int, int> imageSize() const { return {presenter_.width(), presenter_.height()}; }
    float aspectRatio() const;

  private:
    // Frames drawn after an input event, so that the panel settles (Dear ImGui lays out over two frames).
    static constexpr int FRAMES_AFTER_EVENT = 3;

    void resetCamera();
    // The time that passed since the last frame, for a playing animation: wall clock, or in scripted
    // mode (--frames) one fixed step, so that a scripted run is the same at any frame rate.
    void advanceAnimation();
    bool cameraUnmoved() const; // the view is still the one resetCamera chose (or its resize)
    render::LightSet lights(const render::CameraView& view) const;
    render::FrameSettings frameSettings(int width, int height, render::Output output) const;
    // keepRadiance: the final image's frame also keeps its radiance, for a screenshot's EXR.
    void renderImage(int width, int height, bool keepRadiance = false);
    void saveScreenshot(const std::filesystem::path& file);

    ViewOptions options_;
    gl::Window& window_;
    gl::DebugOutput debug_{true};
    std::optional<environment::EnvironmentMap> environmentMap_;
    std::unique_ptr<render::GpuEnvironment> environment_;
    std::filesystem::path shaderRoot_;
    std::unique_ptr<render::Renderer> renderer_;
    // The still image's samples, added one a frame (render::Supersampler's progressive image).
    std::unique_ptr<render::Supersampler> accumulation_;
    bool accumulating() const;
    void accumulateSample(int width, int height);
    std::unique_ptr<render::CullingOverlay> overlay_;
    bool overlayDrawn_ = false;
    render::CullingOverlayStats overlayStats_;
    bool environmentShadersEdited_ = false; // an env shader was reloaded: the cache would hide the edit
    std::string shaderError_;
    std::vector<std::string> glErrors_;
    std::optional<glm::dvec2> cursor_;
    app::PickResult pick_;
    bool pickStale_ = true;
    std::unique_ptr<SceneState> scene_;
    std::optional<int> sceneCamera_;
    OrbitCamera camera_;
    render::CameraView chosenView_; // the view resetCamera set (the aspect kept up to date)
    std::optional<std::chrono::steady_clock::time_point> lastTick_; // the last frame that advanced time
    ViewState state_;
    render::FrameStats stats_;
    bool dirty_ = true;
    bool keptRadiance_ = false; // the image on screen was rendered with FrameSettings::keepRadiance
    int framesToDraw_ = FRAMES_AFTER_EVENT;
    bool screenshotRequested_ = false;
    int screenshotCount_ = 0;
    int framesDrawn_ = 0;
    std::string error_, message_;
    std::function<void()> beforeFrame_, drawPanel_;
    Presenter presenter_;
    std::unique_ptr<ChannelViewPass> channelPass_; // made on the first channel view
    ChannelRange channelRange_; // what the last channel view's mapping spanned (the legend)
};

} // namespace nacre::view
