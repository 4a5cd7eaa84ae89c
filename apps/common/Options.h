#pragma once
// Command-line options of nacre-shot (and, where they apply, of the other apps).

#include "geometry/Displacement.h"
#include "gl/Context.h"
#include "render/EnvironmentSettings.h"
#include "render/FrameSettings.h"
#include "scene/Gltf.h"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace nacre::app {

// A command line that cannot be understood: the message says which option and why.
class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct ShotOptions {
    std::filesystem::path scene;
    std::filesystem::path output;
    int width = 1280;
    int height = 720;
    std::optional<int> sceneIndex;  // default: the file's default scene
    std::optional<int> cameraIndex; // default: the first camera, else a framing camera
    gl::Backend backend = gl::Backend::Auto;
    float exposureEv = 0.0f;
    render::Tonemap tonemap = render::Tonemap::PbrNeutral;
    std::optional<render::Aov> aov;
    bool json = false;
    int repeat = 0; // 0: one frame; N: one warm-up frame, then N measured frames
    bool defaultLight = true;
    std::optional<std::pair<int, int>> pick; // --pick X,Y: print what lies under that pixel (JSON)
    float anisotropy = 1.0f;                 // texture anisotropic filtering, 1 = off
    // --max-triangles: refuse a displaced scene above (docs/displacement.md)
    std::uint64_t maxTriangles = geometry::kDefaultMaxTriangles;
    // What a file may ask for (scene::LoadLimits, docs/reliability.md): --max-image-pixels,
    // --max-total-image-pixels, --max-buffer-bytes, --max-node-depth; and the GPU memory its upload
    // would take, estimated before it (--max-gpu-bytes).
    scene::LoadLimits limits;
    // 768 MiB: the sample models need at most 203 MB; on llvmpipe "GPU" memory is the process's own, and
    // a scene at this estimate peaks near 1.7 GiB resident (docs/reliability.md), under the 2 GiB bound.
    std::uint64_t maxGpuBytes = std::uint64_t{3} << 28;
    // Environment light (docs/environment.md); none unless --env is given.
    std::filesystem::path environment;
    render::EnvironmentSettings environmentSettings;
    render::RenderPath path = render::RenderPath::Deferred;         // --forward: the forward path
    render::LightCulling lightCulling = render::LightCulling::Auto; // --light-culling
    bool specularAa = false;                                        // --specular-aa on|off
    // Motion (docs/motion.md): the pose at --time T seconds, or a sequence of frames over --time-range at
    // --fps; without either, the scene's rest pose. --animation: "all" (default), an index or a name.
    std::optional<double> time;
    std::optional<std::pair<double, double>> timeRange;
    double fps = 30.0;
    std::string animation = "all";
    // --variant NAME|N: the KHR_materials_variants variant drawn (empty: the file's default materials).
    std::string variant;
    std::optional<double> orbitDegrees; // --orbit: the default camera turned about the scene's up axis
    // --samples N: sub-pixel-jittered frames averaged into each image (render::Supersampler). Unset:
    // DEFAULT_SHOT_SAMPLES for display and radiance images, one for an AOV (shotSamples).
    std::optional<int> samples;
    // --aa fxaa: post-process anti-aliasing of a one-sample PNG (and of the viewer's frames).
    render::PostAa postAa = render::PostAa::None;
    bool help = false;
};

// The samples of an image when --samples is not given (docs/antialiasing.md: what it costs and buys).
inline constexpr int DEFAULT_SHOT_SAMPLES = 8;
inline constexpr int MAX_SHOT_SAMPLES = 256;
// The samples an image of these options takes: --samples, else the default of its output (one with
// --aa, which filters a one-sample image).
int shotSamples(const ShotOptions& options);

// The times of a --time-range sequence: START, START + 1/fps, ... up to END (within a millionth of a
// frame, so that 0:1 at 24 fps gives 25 frames, both ends included).
std::vector<double> sequenceTimes(double start, double end, double fps);

// The output file of frame `number`: the first run of '#' in the name replaced by the number, zero
// padded to the run's length ("frame_####.png", 7 -> "frame_0007.png").
std::filesystem::path sequenceFrameName(const std::filesystem::path& pattern, std::size_t number);

// Throws UsageError.
ShotOptions parseShotOptions(const std::vector<std::string>& arguments);

// The frame the options ask for (size, exposure, tone mapping, path, light culling): one place, so that
// nacre-shot and nacre-view render the same frame from the same options. The output is the caller's.
render::FrameSettings frameSettingsFrom(const ShotOptions& options);
std::string shotUsage();

} // namespace nacre::app
