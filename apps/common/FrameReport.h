#pragma once
// The --json report: one JSON object describing the frames rendered.

#include "render/FrameStats.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nacre::app {

struct RunTimings {
    double loadMs = 0.0;
    double prepareMs = 0.0;
    double contextMs = 0.0;
    double uploadMs = 0.0;
};

struct EnvironmentReport {
    std::string file;
    int width = 0, height = 0;
    int shOrder = 0;
    std::string window;
    double windowWidth = 0.0;
    double preprocessMs = 0.0;
    bool shFromCache = false, cubeFromCache = false;
    int cubeSize = 0, cubeLevels = 0;
    std::size_t sanitizedTexels = 0, gpuBytes = 0;
    bool specularFromSh = false;
    float specularShThreshold = 2.0f;
    float sceneMinimumRoughness = 0.0f;
};

// The scene's motion and what posing it cost (docs/motion.md).
struct MotionReport {
    struct AnimationInfo {
        std::string name;
        double start = 0.0, end = 0.0; // seconds
    };
    std::vector<AnimationInfo> animations;
    std::string selection = "all";
    std::vector<double> times; // the posed times: none (rest pose), one (--time) or a sequence's
    std::size_t skins = 0, skinnedDrawables = 0, morphedDrawables = 0;
    // The last pose's update of the drawables' boxes and the object BVH (GpuScene::setPose).
    double boundsMs = 0.0, refitMs = 0.0;
    bool rebuilt = false;
    bool measured = false; // false: no pose was set after the upload (the rest pose)
};

struct ReportContext {
    std::string scene;
    std::string backend;  // "EGL surfaceless (Mesa)", ...
    std::string renderer; // GL_RENDERER
    int width = 0, height = 0;
    std::size_t gbufferBytes = 0, textureBytes = 0, bufferBytes = 0;
    std::size_t sampleBytes = 0;         // the supersampling targets (render::Supersampler::bytes)
    std::uint64_t estimatedGpuBytes = 0; // app::estimatedGpuBytes, checked against --max-gpu-bytes
    std::uint64_t peakMemoryBytes = 0;   // the process's peak resident memory when the report is written
    std::optional<EnvironmentReport> environment; // absent: "environment": null
    std::optional<MotionReport> motion; // absent: "motion": null (nothing animated, skinned or morphed)
    // KHR_materials_variants: the file's variants, and the one drawn (empty: the file's defaults).
    std::vector<std::string> materialVariants;
    std::string materialVariant;
};

// With one frame, timings are plain numbers; with several (--repeat), each timing is
// {"median", "min", "max"} over the measured frames.
std::string frameReportJson(const ReportContext& context, const RunTimings& timings,
                            const std::vector<render::FrameStats>& frames);

} // namespace nacre::app
