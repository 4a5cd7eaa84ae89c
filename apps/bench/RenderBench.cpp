// nacre-bench [SCENES...] [--size WxH] [--frames N] [--csv FILE] [--plot FILE.svg] [--backend egl|osmesa]
//             [--knobs-only | --no-knobs] [--knobs LIST] [--knob-size WxH] [--max-subdivision N]
//             [--shared-assets DIR] [--motion-only] [--materials-only]
// Renders each scene N frames after a warm-up and prints per-pass medians (min, max) beside this
// machine's floor (a G-buffer of the same size written and read back with trivial shaders), the lights
// evaluated per pixel (docs/lights.md); the floor and the scenes are measured in interleaved rounds and
// every ratio is taken within a round, then every quality knob's error against time (KnobBench.h,
// docs/quality-knobs.md). With no scene,
// the project's benchmark set: assets/bench/lights-{1,8,64,512,4096}.gltf, DamagedHelmet with 3 lights
// (from NACRE_SHARED_ASSETS, skipped when absent) and assets/many/city.gltf. The light scenes of at most
// FORWARD_MAX_LIGHTS lights are rendered forward too, and the forward/deferred frame-time ratio printed.
#include "KnobBench.h"
#include "MaterialBench.h"
#include "MotionBench.h"
#include "common/SceneLoading.h"
#include "gl/Context.h"
#include "gl/GpuTimer.h"
#include "gl/Program.h"
#include "render/Bindings.h"
#include "render/GBuffer.h"
#include "render/Renderer.h"
#include "shading/Constants.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace nacre;

using bench::cell;
using bench::summarize;
using bench::Summary;

double nowMs() {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// The floors: the least a deferred frame of this size costs on this machine, a G-buffer written and
// read back with trivial shaders (full-screen triangles, glFinish'd wall time; docs/performance.md).
//  conventional  the brief's 4-target yardstick: position RGBA32F, surface RGBA16, albedo SRGB8_ALPHA8
//                and depth, written with constants, the three read into the display format.
//  nacre         Nacre's own layout (engine/render/GBuffer.h): depth and the RGBA32UI surface target,
//                both cleared as the geometry pass clears them, the surface written with constants and
//                the depth's bits, then fetched and unpacked into the display format.
// A scene's frame over the nacre floor is what its shading costs above the bandwidth of its layout.
enum class FloorLayout { Conventional, Nacre };
constexpr GLenum CONVENTIONAL_POSITION_FORMAT = GL_RGBA32F;
constexpr GLenum CONVENTIONAL_SURFACE_FORMAT = GL_RGBA16;
constexpr GLenum CONVENTIONAL_ALBEDO_FORMAT = GL_SRGB8_ALPHA8;
struct FloorFrame {
    double frameMs = 0.0, writeMs = 0.0, readMs = 0.0; // wall time of both; GPU time of each pass
};

class FloorBench {
  public:
    FloorBench(int width, int height, FloorLayout layout)
        : width_(width), height_(height), layout_(layout),
          depth_(gl::Texture::create2D(render::DEPTH_FORMAT, width, height)),
          display_(gl::Texture::create2D(render::DISPLAY_FORMAT, width, height)),
          write_(gl::Framebuffer::create()), read_(gl::Framebuffer::create()),
          empty_(gl::VertexArray::create()) {
        std::vector<GLenum> formats = {CONVENTIONAL_POSITION_FORMAT, CONVENTIONAL_SURFACE_FORMAT,
                                       CONVENTIONAL_ALBEDO_FORMAT};
        if (layout == FloorLayout::Nacre) formats = {render::SURFACE_FORMAT};
        std::size_t bytes = 0;
        std::vector<GLenum> buffers;
        for (GLenum format : formats) {
            const GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(targets_.size());
            targets_.push_back(render::makeTarget(format, width, height, bytes));
            glNamedFramebufferTexture(write_.name(), attachment, targets_.back().name(), 0);
            buffers.push_back(attachment);
        }
        glNamedFramebufferTexture(write_.name(), GL_DEPTH_ATTACHMENT, depth_.name(), 0);
        glNamedFramebufferDrawBuffers(write_.name(), static_cast<GLsizei>(buffers.size()), buffers.data());
        glNamedFramebufferTexture(read_.name(), GL_COLOR_ATTACHMENT0, display_.name(), 0);
        const auto root = gl::defaultShaderRoot();
        const bool nacre = layout == FloorLayout::Nacre;
        writer_ =
            gl::Program::build(root,
                               {{GL_VERTEX_SHADER, "fullscreen.vert"},
                                {GL_FRAGMENT_SHADER, nacre ? "floor_write_nacre.frag" : "floor_write.frag"}},
                               {});
        reader_ =
            gl::Program::build(root,
                               {{GL_VERTEX_SHADER, "fullscreen.vert"},
                                {GL_FRAGMENT_SHADER, nacre ? "floor_read_nacre.frag" : "floor_read.frag"}},
                               {});
        frame(); // warm-up
    }

    FloorFrame frame() {
        glBindVertexArray(empty_.name());
        glViewport(0, 0, width_, height_);
        const double start = nowMs();
        glBindFramebuffer(GL_FRAMEBUFFER,
                          write_.name()); // before the query: llvmpipe loses its start otherwise
        timer_.begin("write");
        if (layout_ == FloorLayout::Nacre) { // as GeometryPass clears
            const float farDepth = 0.0f;
            glClearNamedFramebufferfv(write_.name(), GL_DEPTH, 0, &farDepth);
            const GLuint background[4] = {0, 0, 0, 0};
            glClearNamedFramebufferuiv(write_.name(), GL_COLOR, 0, background);
        } else { // as it always has (its figures stay comparable with docs/lights.md's history)
            const float zero[4] = {0, 0, 0, 0};
            glClearNamedFramebufferfv(write_.name(), GL_COLOR, 0, zero);
        }
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glUseProgram(writer_.name());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glDisable(GL_DEPTH_TEST);
        glBindFramebuffer(GL_FRAMEBUFFER, read_.name());
        timer_.begin("read");
        // floor_read.frag reads its position from the depth unit; floor_read_nacre.frag the surface only.
        for (std::size_t i = 0; i < targets_.size(); ++i)
            glBindTextureUnit(layout_ == FloorLayout::Nacre ? GBUFFER_SURFACE : static_cast<GLuint>(i),
                              targets_[i].name());
        glUseProgram(reader_.name());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        timer_.end();
        glFinish();
        const auto gpu = timer_.collect();
        return {nowMs() - start, gpu.at(0).second, gpu.at(1).second};
    }

  private:
    int width_, height_;
    FloorLayout layout_;
    gl::Texture depth_, display_;
    std::vector<gl::Texture> targets_;
    gl::Framebuffer write_, read_;
    gl::VertexArray empty_;
    gl::Program writer_, reader_;
    gl::GpuTimer timer_;
};

// One scene ready to render with one path: its camera, lights and renderer over the scene's GPU copy
// (shared by the deferred and forward benches), warmed up (shaders compiled, first-use costs paid) at
// construction.
class SceneBench {
  public:
    SceneBench(const app::LoadedScene& loaded, const render::GpuScene& gpu,
               const render::FrameSettings& settings)
        : gpu_(gpu), renderer_(gl::defaultShaderRoot()), settings_(settings) {
        const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
        view_ = loaded.flat.cameras.empty() ? render::defaultCamera(loaded.scene, loaded.flat, aspect)
                                            : render::cameraFromScene(loaded.scene, loaded.flat, 0, aspect);
        lights_ = render::lightsFromScene(loaded.scene, loaded.flat, view_);
        if (lights_.lights.empty()) lights_.lights.push_back(render::defaultDirectionalLight(view_));
        frame();
    }
    render::FrameStats frame() { return renderer_.render(gpu_, view_, lights_, settings_); }

  private:
    const render::GpuScene& gpu_;
    render::CameraView view_;
    render::LightSet lights_;
    render::Renderer renderer_;
    render::FrameSettings settings_;
};

// DamagedHelmet with 3 lights: a key sun, a warm point and a cool point.
void addHelmetLights(app::LoadedScene& loaded) {
    const auto add = [&](scene::Light light, glm::dvec3 at) {
        loaded.scene.lights.push_back(light);
        scene::LightInstance instance;
        instance.light = static_cast<int>(loaded.scene.lights.size()) - 1;
        instance.world = glm::dmat4(1.0);
        instance.world[3] = glm::dvec4(at, 1.0);
        loaded.flat.lights.push_back(instance);
    };
    scene::Light sun;
    sun.type = scene::Light::Type::Directional;
    sun.intensity = 2.0f;
    add(sun, {0, 0, 0});
    scene::Light warm;
    warm.intensity = 4.0f;
    warm.color = {1.0f, 0.8f, 0.6f};
    add(warm, {1.5, 1.0, 2.0});
    scene::Light cool = warm;
    cool.color = {0.6f, 0.8f, 1.0f};
    add(cool, {-1.5, 0.5, 2.0});
}

Summary passTime(const std::vector<render::FrameStats>& frames, const std::string& name) {
    std::vector<double> v;
    for (const auto& f : frames)
        for (const auto& p : f.passes)
            if (p.name == name) v.push_back(p.gpuMs);
    return summarize(v);
}

// Forward at 4096 lights costs about 20 s a frame on llvmpipe at 1280x720: the comparison stops at 512.
constexpr std::size_t FORWARD_MAX_LIGHTS = 512;

struct ForwardRow {
    std::string name;
    std::size_t lights = 0;
    Summary deferred, forward;
    double ratio = 0.0; // median of forward / deferred over alternating frame pairs
};

int usage(const char* message) {
    std::cerr
        << "nacre-bench: " << message
        << "\nusage: nacre-bench [SCENES...] [--size WxH] [--frames N] [--csv FILE] [--plot FILE.svg] "
           "[--backend egl|osmesa]\n"
           "                   [--knobs-only | --no-knobs] [--knobs LIST] [--knob-size WxH] "
           "[--max-subdivision N]\n"
           "                   [--shared-assets DIR] [--motion-only] [--materials-only]\n"
           "  SCENES            glTF files (default: the benchmark set, docs/lights.md)\n"
           "  --size WxH        frame size of the scenes and the light cut-off knob (default 1280x720)\n"
           "  --frames N        measured frames per scene or setting, after a warm-up (default 5)\n"
           "  --csv FILE        every row: scenes, then \"knob:<name>=<value>\" rows\n"
           "  --plot FILE.svg   one panel per knob: radiance error (log) against time\n"
           "  --knobs-only      only the quality knobs (docs/quality-knobs.md), no scenes\n"
           "  --motion-only     only the motion rows: skinning and morphing against the pose baked "
           "(docs/motion.md)\n"
           "  --materials-only  only the material rows: ClearCoatTest, SheenCloth, AnisotropyStrengthTest\n"
           "                    and IridescenceSuzanne against their coat, sheen, anisotropy and film\n"
           "                    removed (docs/shading.md)\n"
           "  --no-knobs        only the scenes\n"
           "  --knobs LIST      knob groups, comma-separated, of: "
        << bench::KNOB_GROUPS
        << "\n"
           "  --knob-size WxH   size of every knob but the cut-off (default: --size, at most 640x360)\n"
           "  --max-subdivision N  highest subdivision level, the reference (default 5)\n"
           "  --shared-assets DIR  the sample models and HDR maps (default NACRE_SHARED_ASSETS); what needs\n"
           "                    them is skipped, with a message, where they are absent\n";
    return 2;
}

} // namespace

int main(int argc, char** argv) {
    std::vector<std::string> scenes;
    int width = 1280, height = 720, frames = 5;
    std::string csvFile, plotFile;
    gl::Backend backend = gl::Backend::Auto;
    bool knobsOnly = false, noKnobs = false, motionOnly = false, materialsOnly = false;
    std::filesystem::path sharedAssets = NACRE_SHARED_ASSETS;
    std::optional<std::pair<int, int>> knobSize;
    bench::KnobOptions knobs;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
            return argv[++i];
        };
        try {
            if (a == "--size") {
                const std::string v = value();
                if (std::sscanf(v.c_str(), "%dx%d", &width, &height) != 2 || width <= 0 || height <= 0)
                    return usage("--size takes WxH");
            } else if (a == "--frames") {
                frames = std::stoi(value());
                if (frames < 1) return usage("--frames takes N >= 1");
            } else if (a == "--csv")
                csvFile = value();
            else if (a == "--plot")
                plotFile = value();
            else if (a == "--backend")
                backend = gl::parseBackend(value());
            else if (a == "--shared-assets")
                sharedAssets = value();
            else if (a == "--knobs-only")
                knobsOnly = true;
            else if (a == "--motion-only")
                motionOnly = true;
            else if (a == "--materials-only")
                materialsOnly = true;
            else if (a == "--no-knobs")
                noKnobs = true;
            else if (a == "--knobs") {
                std::stringstream list(value());
                for (std::string group; std::getline(list, group, ',');) {
                    if (("," + std::string(bench::KNOB_GROUPS) + ",").find("," + group + ",") ==
                        std::string::npos)
                        return usage(("--knobs: unknown knob group " + group).c_str());
                    knobs.only.push_back(group);
                }
            } else if (a == "--knob-size") {
                const std::string v = value();
                int w = 0, h = 0;
                if (std::sscanf(v.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0)
                    return usage("--knob-size takes WxH");
                knobSize = {w, h};
            } else if (a == "--max-subdivision") {
                knobs.maxSubdivision = std::stoi(value());
                if (knobs.maxSubdivision < 1 || knobs.maxSubdivision > 6)
                    return usage("--max-subdivision takes 1..6");
            } else if (a == "--help")
                return usage("renders scenes and prints their per-pass times"), 0;
            else if (!a.empty() && a[0] == '-')
                return usage(("unknown option " + a).c_str());
            else
                scenes.push_back(a);
        } catch (const std::exception& e) {
            return usage(e.what());
        }
    }
    if (knobsOnly && noKnobs) return usage("--knobs-only and --no-knobs exclude each other");
    if (knobsOnly && !scenes.empty()) return usage("--knobs-only takes no scenes");
    const std::filesystem::path source = NACRE_SOURCE_DIR;
    bool defaultSet = scenes.empty() && !knobsOnly;
    if (defaultSet) {
        for (int n : {1, 8, 64, 512, 4096})
            scenes.push_back((source / "assets/bench" / ("lights-" + std::to_string(n) + ".gltf")).string());
        const std::filesystem::path helmet =
            sharedAssets / "gltf/DamagedHelmet/glTF-Binary/DamagedHelmet.glb";
        if (std::filesystem::exists(helmet))
            scenes.push_back(helmet.string());
        else
            std::cerr << "nacre-bench: " << helmet.string() << " is absent: DamagedHelmet skipped\n";
        scenes.push_back((source / "assets/many/city.gltf").string());
    }
    try {
        auto context = gl::createHeadlessContext({backend, false});
        std::cout << "nacre-bench: " << context->renderer() << ", " << width << "x" << height << ", "
                  << frames << " frames after a warm-up; times in ms: median (min-max)\n";
        std::ofstream csv;
        if (!csvFile.empty()) {
            csv.open(csvFile);
            csv << "scene,lights,culling,frame_median,frame_min,frame_max,gbuffer_median,light_cull_median,"
                   "lighting_median,"
                   "floor_median,ratio_to_floor,ratio_to_first,lights_per_pixel_mean,lights_per_pixel_max,"
                   "nacre_floor_median,ratio_to_nacre_floor,"
                << bench::KNOB_CSV_COLUMNS << "\n";
        }
        // The knob columns stay empty in the scene rows.
        const std::string knobColumns(bench::KNOB_CSV_COLUMN_COUNT, ',');
        if (materialsOnly) {
            bench::runMaterialBench({width, height, frames, sharedAssets}, std::cout, std::cerr);
            return 0;
        }
        if (motionOnly) {
            bench::runMotionBench({width, height, frames, sharedAssets}, std::cout, std::cerr);
            return 0;
        }
        if (!knobsOnly) {
            render::FrameSettings settings;
            settings.width = width;
            settings.height = height;
            // Every scene is loaded and warmed up first, then measured in rounds: each round renders the
            // floor once and every scene once, so that the minutes-long drift of a shared machine's speed
            // (tens of percent here) falls on all of them alike. Ratios are taken within a round (to
            // that round's floor, to that round's frame of the first scene) and their median printed.
            std::vector<std::string> names;
            std::vector<app::LoadedScene> loadedScenes;
            for (const std::string& file : scenes) {
                app::LoadedScene loaded = app::loadScene(file, std::nullopt);
                if (file.find("DamagedHelmet") != std::string::npos && defaultSet) addHelmetLights(loaded);
                names.push_back(std::filesystem::path(file).filename().string());
                loadedScenes.push_back(std::move(loaded));
            }
            FloorBench floorBench(width, height, FloorLayout::Conventional);
            FloorBench nacreFloorBench(width, height, FloorLayout::Nacre);
            std::vector<std::unique_ptr<render::GpuScene>> gpuScenes;
            std::vector<std::unique_ptr<SceneBench>> benches;
            for (const app::LoadedScene& loaded : loadedScenes) {
                gpuScenes.push_back(std::make_unique<render::GpuScene>(loaded.scene, loaded.flat));
                benches.push_back(std::make_unique<SceneBench>(loaded, *gpuScenes.back(), settings));
            }
            std::vector<FloorFrame> floorFrames, nacreFloorFrames;
            std::vector<std::vector<render::FrameStats>> runs(benches.size());
            for (int round = 0; round < frames; ++round) {
                floorFrames.push_back(floorBench.frame());
                nacreFloorFrames.push_back(nacreFloorBench.frame());
                for (std::size_t i = 0; i < benches.size(); ++i) runs[i].push_back(benches[i]->frame());
            }
            const auto printFloor = [](const char* title, const std::vector<FloorFrame>& floorRun) {
                std::vector<double> times, writes, reads;
                for (const FloorFrame& f : floorRun) {
                    times.push_back(f.frameMs);
                    writes.push_back(f.writeMs);
                    reads.push_back(f.readMs);
                }
                const Summary summary = summarize(times);
                std::cout << title << cell(summary) << "; GPU: write " << cell(summarize(writes)) << ", read "
                          << cell(summarize(reads)) << "\n";
                return summary;
            };
            const Summary floor =
                printFloor("floor (the conventional 4-target G-buffer written and read, trivial shaders): ",
                           floorFrames);
            const Summary nacreFloor =
                printFloor("nacre floor (Nacre's own layout, depth + RGBA32UI surface, trivial shaders): ",
                           nacreFloorFrames);
            std::cout
                << "rounds: " << frames
                << ", each the two floors then every scene once; /floor, /nacre and /first: the "
                   "median over the rounds of the frame's ratio to that round's floors and first scene ("
                << names.front() << ")\n\n";
            std::printf("%-22s %6s %-6s %-22s %-20s %-20s %-22s %7s %7s %7s %9s %5s\n", "scene", "lights",
                        "cull", "frame", "gbuffer", "light_cull", "lighting", "/floor", "/nacre", "/first",
                        "lpp mean", "max");
            std::vector<ForwardRow> forwardRows;
            for (std::size_t i = 0; i < benches.size(); ++i) {
                const auto& run = runs[i];
                std::vector<double> frameTimes, toFloor, toNacreFloor, toFirst;
                for (int round = 0; round < frames; ++round) {
                    const double ms = run[static_cast<std::size_t>(round)].frameMs;
                    frameTimes.push_back(ms);
                    toFloor.push_back(ms / floorFrames[static_cast<std::size_t>(round)].frameMs);
                    toNacreFloor.push_back(ms / nacreFloorFrames[static_cast<std::size_t>(round)].frameMs);
                    toFirst.push_back(ms / runs[0][static_cast<std::size_t>(round)].frameMs);
                }
                const Summary frame = summarize(frameTimes);
                const double ratioToFloor = summarize(toFloor).median,
                             ratioToNacreFloor = summarize(toNacreFloor).median,
                             ratioToFirst = summarize(toFirst).median;
                const auto& last = run.back();
                const std::string& name = names[i];
                std::printf("%-22s %6zu %-6s %-22s %-20s %-20s %-22s %7.2f %7.2f %7.2f %9.2f %5zu\n",
                            name.c_str(), last.lightsTotal, last.lightCulling.c_str(), cell(frame).c_str(),
                            cell(passTime(run, "gbuffer")).c_str(), cell(passTime(run, "light_cull")).c_str(),
                            cell(passTime(run, "lighting")).c_str(), ratioToFloor, ratioToNacreFloor,
                            ratioToFirst, last.lightsPerPixelMean, last.lightsPerPixelMax);
                if (csv)
                    csv << name << "," << last.lightsTotal << "," << last.lightCulling << "," << frame.median
                        << "," << frame.min << "," << frame.max << "," << passTime(run, "gbuffer").median
                        << "," << passTime(run, "light_cull").median << ","
                        << passTime(run, "lighting").median << "," << floor.median << "," << ratioToFloor
                        << "," << ratioToFirst << "," << last.lightsPerPixelMean << ","
                        << last.lightsPerPixelMax << "," << nacreFloor.median << "," << ratioToNacreFloor
                        << knobColumns << "\n";
                // The light scenes and DamagedHelmet (the brief's "within 1.25x of forward at 3 lights").
                const bool forwardPeer = name.rfind("lights-", 0) == 0 || name == "DamagedHelmet.glb";
                if (forwardPeer && last.lightsTotal <= FORWARD_MAX_LIGHTS) {
                    // Forward and deferred alternate, frame by frame, for the same reason as the rounds.
                    render::FrameSettings forward = settings;
                    forward.path = render::RenderPath::Forward;
                    SceneBench forwardBench(loadedScenes[i], *gpuScenes[i], forward);
                    std::vector<double> forwardTimes, deferredTimes, ratios;
                    benches[i]->frame();  // an unmeasured pair first: the deferred frame right after the
                    forwardBench.frame(); // forward path's set-up was 4x slower once
                    for (int round = 0; round < frames; ++round) {
                        const double deferredMs = benches[i]->frame().frameMs;
                        const double forwardMs = forwardBench.frame().frameMs;
                        deferredTimes.push_back(deferredMs);
                        forwardTimes.push_back(forwardMs);
                        ratios.push_back(forwardMs / deferredMs);
                    }
                    forwardRows.push_back({name, last.lightsTotal, summarize(deferredTimes),
                                           summarize(forwardTimes), summarize(ratios).median});
                    if (csv)
                        csv << "forward:" << name << "," << last.lightsTotal << ",none,"
                            << forwardRows.back().forward.median << "," << forwardRows.back().forward.min
                            << "," << forwardRows.back().forward.max << ",,,," << floor.median << ",,"
                            << forwardRows.back().ratio << "," << last.lightsTotal << "," << last.lightsTotal
                            << "," << nacreFloor.median << "," << knobColumns << "\n";
                }
            }
            if (!forwardRows.empty()) {
                // Forward: one pass, every light at every shaded fragment (overdraw included), no culling.
                std::cout << "\nforward vs deferred (frame ms, the two alternating frame by frame; forward: "
                             "one pass, every "
                             "light at every fragment; fwd/def: median of the frame pairs' ratios)\n";
                std::printf("%-22s %6s %-22s %-22s %9s\n", "scene", "lights", "deferred", "forward",
                            "fwd/def");
                for (const ForwardRow& row : forwardRows)
                    std::printf("%-22s %6zu %-22s %-22s %9.2f\n", row.name.c_str(), row.lights,
                                cell(row.deferred).c_str(), cell(row.forward).c_str(), row.ratio);
            }
        }

        // Skinning and morphing against the same pose baked (MotionBench.h), with the default set.
        if (defaultSet) bench::runMotionBench({width, height, frames, sharedAssets}, std::cout, std::cerr);
        if (!noKnobs) {
            knobs.width = width;
            knobs.height = height;
            // The knobs render many settings each: at most 640x360 unless asked (docs/quality-knobs.md).
            const double scale = std::min({1.0, 640.0 / width, 360.0 / height});
            knobs.knobWidth =
                knobSize ? knobSize->first : std::max(1, static_cast<int>(std::lround(width * scale)));
            knobs.knobHeight =
                knobSize ? knobSize->second : std::max(1, static_cast<int>(std::lround(height * scale)));
            knobs.frames = frames;
            knobs.source = source;
            knobs.sharedAssets = sharedAssets;
            const auto tables = bench::runKnobs(knobs, std::cout, std::cerr, csv.is_open() ? &csv : nullptr);
            if (!plotFile.empty()) bench::writeKnobPlot(plotFile, tables);
        }
    } catch (const gl::ContextError& e) { // 3, as nacre-shot: the tests skip where no context can be made
        std::cerr << "nacre-bench: " << e.what() << "\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "nacre-bench: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
