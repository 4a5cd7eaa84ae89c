#include "common/FrameReport.h"

#include <algorithm>
#include <functional>
#include <nlohmann/json.hpp>

namespace nacre::app {
namespace {

using Json = nlohmann::ordered_json;

Json summarize(std::vector<double> values, bool several) {
    if (values.empty()) return nullptr;
    if (!several) return values.front();
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    const double median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
    return Json{{"median", median}, {"min", values.front()}, {"max", values.back()}};
}

Json timing(const std::vector<render::FrameStats>& frames,
            const std::function<double(const render::FrameStats&)>& get) {
    std::vector<double> values;
    for (const auto& frame : frames) values.push_back(get(frame));
    return summarize(std::move(values), frames.size() > 1);
}

} // namespace

std::string frameReportJson(const ReportContext& context, const RunTimings& timings,
                            const std::vector<render::FrameStats>& frames) {
    Json report;
    const render::FrameStats& last = frames.back();
    report["scene"] = context.scene;
    report["backend"] = context.backend;
    report["renderer"] = context.renderer;
    report["size"] = {context.width, context.height};
    report["frames"] = frames.size();
    // Each frame of the report is one image: `samples` jittered frames averaged (frame_ms the image's).
    report["samples"] = last.samples;
    report["frame_ms"] = timing(frames, [](const auto& f) { return f.frameMs; });
    Json passes = Json::array();
    for (std::size_t p = 0; p < last.passes.size(); ++p) {
        Json pass;
        pass["name"] = last.passes[p].name;
        pass["gpu_ms"] =
            timing(frames, [p](const auto& f) { return p < f.passes.size() ? f.passes[p].gpuMs : 0.0; });
        pass["cpu_ms"] =
            timing(frames, [p](const auto& f) { return p < f.passes.size() ? f.passes[p].cpuMs : 0.0; });
        passes.push_back(pass);
    }
    report["passes"] = passes;
    report["cull_ms"] = timing(frames, [](const auto& f) { return f.cullMs; });
    report["draw_calls"] = last.drawCalls;
    report["triangles"] = last.triangles;
    report["objects"] = {{"total", last.objectsTotal}, {"visible", last.objectsVisible}};
    report["lights"] = {{"total", last.lightsTotal},
                        {"shaded", last.lightsShaded},
                        {"culling", last.lightCulling},
                        // null with stenciled light volumes, which decide per pixel (not measured).
                        {"per_pixel", last.lightsPerPixelMean < 0.0 ? Json(nullptr)
                                                                    : Json{{"mean", last.lightsPerPixelMean},
                                                                           {"max", last.lightsPerPixelMax}}},
                        {"tiles_overflowed", last.tilesOverflowed}};
    report["path"] = last.path;
    report["variants"] = last.variants;
    report["memory_bytes"] = {{"gbuffer", context.gbufferBytes},
                              {"samples", context.sampleBytes},
                              {"textures", context.textureBytes},
                              {"buffers", context.bufferBytes},
                              {"estimated_gpu", context.estimatedGpuBytes},
                              {"peak_resident", context.peakMemoryBytes}};
    if (context.environment) {
        const EnvironmentReport& e = *context.environment;
        report["environment"] = {
            {"file", e.file},
            {"size", {e.width, e.height}},
            {"sh_order", e.shOrder},
            {"sh_window", e.window},
            {"sh_window_width", e.windowWidth},
            {"preprocess_ms", e.preprocessMs},
            {"cache", {{"sh", e.shFromCache}, {"prefiltered", e.cubeFromCache}}},
            {"prefiltered_cube", {{"size", e.cubeSize}, {"levels", e.cubeLevels}}},
            {"sanitized_texels", e.sanitizedTexels},
            {"specular",
             {{"source", e.specularFromSh ? "sh" : "prefiltered"},
              {"scene_min_roughness", e.sceneMinimumRoughness},
              {"sh_roughness_threshold", e.specularShThreshold <= 1.0f
                                             ? nlohmann::ordered_json(e.specularShThreshold)
                                             : nlohmann::ordered_json(nullptr)}}},
            {"gpu_bytes", e.gpuBytes}};
    } else {
        report["environment"] = nullptr;
    }
    if (context.motion) {
        const MotionReport& m = *context.motion;
        nlohmann::ordered_json animations = nlohmann::ordered_json::array();
        for (const auto& a : m.animations)
            animations.push_back({{"name", a.name}, {"start", a.start}, {"end", a.end}});
        const auto orNull = [&](double value) {
            return m.measured ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
        };
        report["motion"] = {{"animations", animations},
                            {"animation", m.selection},
                            {"times", m.times.size() <= 1
                                          ? nlohmann::ordered_json(m.times)
                                          : nlohmann::ordered_json({{"first", m.times.front()},
                                                                    {"last", m.times.back()},
                                                                    {"count", m.times.size()}})},
                            {"skins", m.skins},
                            {"skinned_drawables", m.skinnedDrawables},
                            {"morphed_drawables", m.morphedDrawables},
                            {"bounds_ms", orNull(m.boundsMs)},
                            {"refit_ms", orNull(m.refitMs)},
                            {"bvh_rebuilt", m.measured ? nlohmann::ordered_json(m.rebuilt)
                                                       : nlohmann::ordered_json(nullptr)}};
    } else {
        report["motion"] = nullptr;
    }
    report["material_variants"] = context.materialVariants;
    report["material_variant"] = context.materialVariant.empty()
                                     ? nlohmann::ordered_json(nullptr)
                                     : nlohmann::ordered_json(context.materialVariant);
    report["load_ms"] = timings.loadMs;
    report["prepare_ms"] = timings.prepareMs;
    report["context_ms"] = timings.contextMs;
    report["upload_ms"] = timings.uploadMs;
    return report.dump(2);
}

} // namespace nacre::app
