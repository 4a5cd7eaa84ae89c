#pragma once
// The Python module's engine in plain C++ (no Python types; Module.cpp binds it): one headless GL
// context for the renderer's lifetime, on its own thread (RenderThread.h), scenes that load once and
// stay on the GPU, and frames rendered for a batch of views into stacked arrays. The same loading,
// limits, camera, light and frame choices as nacre-shot (apps/common), so that an array equals the file
// nacre-shot writes for that view (docs/python.md).

#include "Outputs.h"
#include "RenderThread.h"
#include "common/SceneLoading.h"
#include "gl/Context.h"
#include "gl/DebugOutput.h"
#include "render/Renderer.h"
#include "render/Supersampler.h"

#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace nacre::python {

struct EngineSettings {
    int width = 640, height = 480;
    gl::Backend backend = gl::Backend::Auto;
    // The GLSL sources (empty: gl::defaultShaderRoot(), the source tree's or $NACRE_SHADER_DIR); an
    // installed package passes its own copy.
    std::filesystem::path shaderRoot;
};

// What Renderer.load reads a file with (nacre-shot's loading options).
struct LoadRequest {
    std::filesystem::path file;
    std::optional<int> sceneIndex;
    std::string variant;               // KHR_materials_variants: empty, a name or an index
    std::filesystem::path environment; // --env (empty: none)
    render::EnvironmentSettings environmentSettings;
    scene::LoadLimits limits;
    std::uint64_t maxGpuBytes = std::uint64_t{3} << 28; // nacre-shot's --max-gpu-bytes default
    std::uint64_t maxTriangles = geometry::kDefaultMaxTriangles;
    float anisotropy = 1.0f;
};

// A view. Exactly one of: a glTF camera (`cameraIndex`), a pose (camera-to-world in glTF/OpenGL axes,
// with `yfov`), OpenCV intrinsics and extrinsics, or nothing (nacre-shot's default camera).
struct Intrinsics {
    double fx = 0, fy = 0, cx = 0, cy = 0;
};
struct ViewRequest {
    std::optional<int> cameraIndex;
    std::optional<glm::dmat4> pose; // camera-to-world, +X right, +Y up, looking down -Z
    double yfov = 0.8;              // radians, with `pose`
    std::optional<Intrinsics> intrinsics;
    std::optional<glm::dmat4> worldToCameraCv; // OpenCV extrinsics [R | t], with `intrinsics`
    std::optional<float> znear, zfar;          // default: in front of the scene's bounds; infinite
};

// A light given from Python, as KHR_lights_punctual's (and its extras) would give it, at `world`
// (the light points down its -Z).
struct LightRequest {
    scene::Light light;
    glm::dmat4 world{1.0};
};

struct FrameRequest {
    std::vector<std::string> outputs = {"color"};
    std::vector<LightRequest> lights;
    bool sceneLights = true;  // the scene's own KHR_lights_punctual lights, beside `lights`
    bool defaultLight = true; // nacre-shot's default light when there is no light and no environment
    float exposureEv = 0.0f;
    render::Tonemap tonemap = render::Tonemap::PbrNeutral;
    bool specularAa = false;
    // Sub-pixel-jittered frames averaged into the color and radiance (nacre-shot --samples,
    // render::Supersampler); the AOVs stay one frame at the pixel's center, where the centered pattern's
    // mean also lies (docs/python.md). 1: one frame.
    int samples = 1;
    render::LightCulling lightCulling = render::LightCulling::Auto;
    render::RenderPath path = render::RenderPath::Deferred;
    std::optional<double> time; // seconds (nacre-shot --time); none: the rest pose
    std::string animation = "all";
};

// One loaded file: its scene on the CPU, its GPU upload and environment. Made and destroyed on the
// render thread (Engine::load's deleter).
struct LoadedFile {
    std::filesystem::path file;
    app::LoadedScene loaded;
    scene::FlatScene rest;              // the rest pose's flat scene (frames the default camera)
    std::vector<scene::Node> restNodes; // the nodes before any animation
    // The pose the GPU scene holds: none (the rest pose), or the animations' at a time.
    std::optional<double> posedTime;
    std::string posedAnimation;
    std::unique_ptr<render::GpuScene> gpu;
    std::optional<environment::EnvironmentMap> environmentMap;
    std::unique_ptr<render::GpuEnvironment> environment;
    std::vector<std::string> warnings;
};

class Engine : public std::enable_shared_from_this<Engine> {
  public:
    // Makes the thread and its context (gl::ContextError when no backend works).
    static std::shared_ptr<Engine> create(const EngineSettings& settings);
    ~Engine();

    // Reads, checks and uploads a file (scene::LoadError, std::out_of_range, EnvironmentError for
    // bad input, as nacre-shot's exit 2). The file's CPU work runs on the calling thread.
    std::shared_ptr<LoadedFile> load(const LoadRequest& request);

    // Renders every view with the same request; each output stacked over the views (outputs.h).
    std::vector<OutputArray> render(LoadedFile& file, const std::vector<ViewRequest>& views,
                                    const FrameRequest& request);

    // The camera a view request gives for the file (std::out_of_range for a camera it lacks,
    // std::invalid_argument for bad intrinsics), at the file's current pose.
    render::CameraView cameraFor(const LoadedFile& file, const ViewRequest& view) const;

    int width() const { return settings_.width; }
    int height() const { return settings_.height; }
    const std::string& backend() const { return backend_; }
    const std::string& glRenderer() const { return glRenderer_; }
    // The last render call's frame statistics (the last view's frames, in order).
    std::vector<render::FrameStats> lastStats() const;
    // The last render call's wall time in C++ (posing, cameras, frames, read-backs, arrays filled):
    // what the Python call adds above it is the binding's overhead (apps/bench/python_peer.py).
    double lastRenderMs() const;

  private:
    explicit Engine(const EngineSettings& settings);
    void poseAt(LoadedFile& file, const FrameRequest& request);
    std::vector<OutputArray> renderOnThread(LoadedFile& file, const std::vector<ViewRequest>& views,
                                            const FrameRequest& request);

    EngineSettings settings_;
    std::string backend_, glRenderer_;
    std::vector<render::FrameStats> lastStats_;
    double lastRenderMs_ = 0.0;
    // The GL objects, made and destroyed on thread_ (declared first: destroyed last).
    std::unique_ptr<RenderThread> thread_;
    std::unique_ptr<gl::HeadlessContext> context_;
    std::unique_ptr<gl::DebugOutput> debug_;
    std::unique_ptr<render::Renderer> renderer_;
    std::unique_ptr<render::Supersampler> supersampler_; // the frames of `samples` > 1
};

} // namespace nacre::python
