#include "KnobBench.h"

#include "common/RotatedSquare.h"
#include "common/SceneLoading.h"
#include "environment/EnvironmentMap.h"
#include "environment/ShProjection.h"
#include "environment/SpecularSh.h"
#include "geometry/PrepareForRendering.h"
#include "gl/Program.h"
#include "math/PolygonCoverage.h"
#include "render/Renderer.h"
#include "render/Supersampler.h"
#include "scene/Gltf.h"
#include "shading/ColorSpace.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <numbers>
#include <sstream>
#include <thread>

namespace nacre::bench {

Summary summarize(std::vector<double> v) {
    if (v.empty()) return {};
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return {n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]), v.front(), v.back()};
}

std::string cell(const Summary& s) {
    char text[64];
    std::snprintf(text, sizeof text, "%.1f (%.1f-%.1f)", s.median, s.min, s.max);
    return text;
}

namespace {

namespace fs = std::filesystem;

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Every caller passes a literal with one double conversion; -Wformat-nonliteral cannot see through
// the parameter, so it is silenced here alone.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
std::string format(const char* pattern, double value) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}
#pragma GCC diagnostic pop

struct Measured {
    Summary frame;
    render::FrameStats last;
    std::vector<float> image; // radiance of the last frame
};

// One warm-up frame (program compiles, first-use costs), then `frames` measured ones.
Measured measure(render::Renderer& renderer, const render::GpuScene& scene, const render::CameraView& view,
                 const render::LightSet& lights, const render::FrameSettings& settings, int frames,
                 const render::GpuEnvironment* environment = nullptr) {
    renderer.render(scene, view, lights, settings, environment);
    Measured m;
    std::vector<double> times;
    for (int i = 0; i < frames; ++i) {
        m.last = renderer.render(scene, view, lights, settings, environment);
        times.push_back(m.last.frameMs);
    }
    m.frame = summarize(times);
    m.image = renderer.readLinear();
    return m;
}

struct ImageError {
    double max = 0.0, mean = 0.0, relative = 0.0;
};

// Over the pixels either image covers (alpha > 0): the background would only add zeros to the mean.
// A non-finite difference makes the max infinite (std::max would drop a NaN silently).
ImageError compare(const std::vector<float>& image, const std::vector<float>& reference) {
    double worst = 0.0, sum = 0.0, referenceSum = 0.0;
    std::size_t covered = 0;
    for (std::size_t i = 0; i + 3 < std::min(image.size(), reference.size()); i += 4) {
        if (!(image[i + 3] > 0.0f) && !(reference[i + 3] > 0.0f)) continue;
        ++covered;
        for (std::size_t c = 0; c < 3; ++c) {
            const double d = std::abs(static_cast<double>(image[i + c]) - reference[i + c]);
            if (!std::isfinite(d)) worst = std::numeric_limits<double>::infinity();
            worst = std::max(worst, d);
            sum += d;
            referenceSum += std::abs(static_cast<double>(reference[i + c]));
        }
    }
    if (covered == 0) return {};
    return {worst, sum / (3.0 * static_cast<double>(covered)), referenceSum > 0.0 ? sum / referenceSum : 0.0};
}

void setError(KnobRow& row, const std::vector<float>& image, const std::vector<float>& reference) {
    const ImageError e = compare(image, reference);
    row.maxError = e.max;
    row.meanError = e.mean;
    row.relativeMeanError = e.relative;
}

// A sweep whose reference is its last (highest) setting: every row's image against the last one's.
struct Sample {
    KnobRow row;
    std::vector<float> image;
};
std::vector<KnobRow> againstLast(std::vector<Sample>& samples) {
    std::vector<KnobRow> rows;
    for (Sample& s : samples) {
        setError(s.row, s.image, samples.back().image);
        rows.push_back(s.row);
    }
    rows.back().reference = true;
    return rows;
}

void printTable(std::ostream& out, const KnobTable& table) {
    bool preprocess = false, bytes = false, triangles = false, lpp = false;
    for (const KnobRow& r : table.rows) {
        preprocess |= r.preprocessMs.has_value();
        bytes |= r.bytes.has_value();
        triangles |= r.triangles.has_value();
        lpp |= r.lightsPerPixel.has_value();
    }
    char line[512];
    out << "\nknob: " << table.title << "\n";
    std::snprintf(line, sizeof line, "%-18s %-22s", "setting", "frame ms");
    std::string header = line;
    if (preprocess) header += "   preproc ms     time ms";
    header += "    max error   mean error  rel mean %";
    if (bytes) header += "     GPU bytes";
    if (triangles) header += "  triangles";
    if (lpp) header += "  lpp mean";
    out << header << "\n";
    for (const KnobRow& r : table.rows) {
        std::snprintf(line, sizeof line, "%-18s %-22s", (r.value + (r.reference ? " (ref)" : "")).c_str(),
                      cell(r.frame).c_str());
        std::string text = line;
        if (preprocess) text += r.preprocessMs ? format(" %12.1f", *r.preprocessMs) : std::string(13, ' ');
        if (preprocess) text += format(" %11.1f", r.timeMs());
        text += format(" %12.4g", r.maxError) + format(" %12.4g", r.meanError) +
                format(" %11.3f", 100.0 * r.relativeMeanError);
        if (bytes) text += r.bytes ? format(" %13.0f", *r.bytes) : std::string(14, ' ');
        if (triangles) text += r.triangles ? format(" %10.0f", *r.triangles) : std::string(11, ' ');
        if (lpp) text += r.lightsPerPixel ? format(" %9.2f", *r.lightsPerPixel) : std::string(10, ' ');
        out << text << "\n";
    }
    out.flush();
}

// The scene columns nacre-bench's header starts with (RenderBench.cpp), then KNOB_CSV_COLUMNS.
void writeCsv(std::ostream& csv, const KnobTable& table) {
    // Ten significant digits: byte and triangle counts in the millions stay exact (the stream's default
    // six would print 73984128 as 7.39841e+07).
    const auto optional = [](const std::optional<double>& v) {
        std::ostringstream s;
        s.precision(10);
        if (v) s << *v;
        return s.str();
    };
    for (const KnobRow& r : table.rows) {
        std::ostringstream line;
        line.precision(10);
        line << "knob:" << table.name << "=" << r.value << ",,," << r.frame.median << "," << r.frame.min
             << "," << r.frame.max << ",,,,,,," << optional(r.lightsPerPixel) << ",,,,"
             << optional(r.preprocessMs) << "," << r.timeMs() << "," << r.maxError << "," << r.meanError
             << "," << r.relativeMeanError << "," << optional(r.bytes) << "," << optional(r.triangles) << ","
             << (r.reference ? 1 : 0) << "\n";
        csv << line.str();
    }
    csv.flush();
}

// A finished table: printed, written to the CSV when there is one, and kept for the plot.
void publish(KnobTable table, std::ostream& out, std::ostream* csv, std::vector<KnobTable>& tables) {
    printTable(out, table);
    if (csv) writeCsv(*csv, table);
    tables.push_back(std::move(table));
}

void skipped(std::ostream& err, const std::string& knob, const fs::path& missing) {
    err << "nacre-bench: " << missing.string() << " is absent (NACRE_SHARED_ASSETS, --shared-assets): knobs "
        << knob << " skipped\n";
}

std::string sizeText(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

// ---- light cut-off ----------------------------------------------------------------------------------

// lights-64 with its ranges removed (so the cut-off decides each radius), tiled culling; error against
// cut-off 0, the exact sum.
void cutoffKnob(const KnobOptions& o, std::ostream& out, std::vector<KnobTable>& tables, std::ostream* csv) {
    const app::LoadedScene loaded = app::loadScene(o.source / "assets/bench/lights-64.gltf", std::nullopt);
    render::GpuScene gpu(loaded.scene, loaded.flat);
    const float aspect = static_cast<float>(o.width) / static_cast<float>(o.height);
    const render::CameraView view = render::defaultCamera(loaded.scene, loaded.flat, aspect);
    render::LightSet lights = render::lightsFromScene(loaded.scene, loaded.flat, view);
    for (auto& light : lights.lights) light.positionRange.w = 0.0f;
    render::FrameSettings settings;
    settings.width = o.width;
    settings.height = o.height;
    settings.output = render::Output::Radiance;
    settings.lightCulling = render::LightCulling::Tiled;
    render::Renderer renderer(gl::defaultShaderRoot());
    KnobTable table{"light_cutoff",
                    "light cut-off (lights-64 without ranges, tiled culling, " + sizeText(o.width, o.height) +
                        "; error in radiance against cut-off 0, the exact sum)",
                    {}};
    settings.lightCutoff = 0.0f;
    const Measured reference = measure(renderer, gpu, view, lights, settings, o.frames);
    for (float cutoff :
         {1.0f / 16.0f, 1.0f / 64.0f, 1.0f / 256.0f, 1.0f / 1024.0f, 1.0f / 4096.0f, 1.0f / 16384.0f, 0.0f}) {
        settings.lightCutoff = cutoff;
        const Measured m =
            cutoff > 0.0f ? measure(renderer, gpu, view, lights, settings, o.frames) : reference;
        KnobRow row;
        row.value = format("%.6g", cutoff);
        row.frame = m.frame;
        row.lightsPerPixel = m.last.lightsPerPixelMean;
        setError(row, m.image, reference.image);
        row.reference = cutoff == 0.0f;
        table.rows.push_back(row);
    }
    publish(std::move(table), out, csv, tables);
}

// The first GpuEnvironment of a run pays for the driver's first compiles of the environment's compute
// shaders (later builds of the same source are served by Mesa's shader cache): built once and dropped,
// so that the first row's preprocessing is not inflated by it.
void warmUp(const environment::EnvironmentMap& map, const render::EnvironmentSettings& settings) {
    const render::GpuEnvironment discarded(map, settings, gl::defaultShaderRoot());
}

// ---- SH order and window --------------------------------------------------------------------------

// The map with 2 x 2 texels merged (solid-angle weighted, so the merged texel carries the same power):
// the brute-force reference below costs 4 times less per halving. Irradiance is a cosine-wide blur,
// so what this loses is measured and printed, not assumed.
environment::EnvironmentMap halved(const environment::EnvironmentMap& map) {
    const int w = map.width / 2, h = map.height / 2;
    std::vector<glm::vec3> texels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    const auto weight = [&](int y) {
        const double top = std::numbers::pi * y / map.height,
                     bottom = std::numbers::pi * (y + 1) / map.height;
        return static_cast<float>(std::cos(top) - std::cos(bottom));
    };
    for (int y = 0; y < h; ++y) {
        const float w0 = weight(2 * y), w1 = weight(2 * y + 1);
        for (int x = 0; x < w; ++x)
            texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] =
                (w0 * (map.at(2 * x, 2 * y) + map.at(2 * x + 1, 2 * y)) +
                 w1 * (map.at(2 * x, 2 * y + 1) + map.at(2 * x + 1, 2 * y + 1))) /
                (2.0f * (w0 + w1));
    }
    return environment::environmentFromTexels(w, h, std::move(texels), map.source + " (halved)");
}

// Runs body(i) for i in [0, n) on every core: the brute-force reference is the SH knob's main cost.
void parallelFor(std::size_t n, const std::function<void(std::size_t)>& body) {
    const std::size_t threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> workers;
    for (std::size_t t = 0; t < threads; ++t)
        workers.emplace_back([&, t] {
            for (std::size_t i = t; i < n; i += threads) body(i);
        });
    for (auto& w : workers) w.join();
}

void shKnobs(const KnobOptions& o, std::ostream& out, std::vector<KnobTable>& tables, std::ostream* csv) {
    const fs::path mapFile = o.sharedAssets / "hdr/venice_sunset_1k.hdr";
    // The analytic dielectric sphere (roughness 0.7) with specular factor 0: its radiance is the
    // environment's diffuse term alone, albedo * E(n) / pi, which the brute-force irradiance gives.
    app::LoadedScene loaded =
        app::loadScene(o.source / "assets/analytic/dielectric-r07-directional.gltf", std::nullopt);
    for (auto& material : loaded.scene.materials) {
        material.specularFactor = 0.0f;
        material.usesSpecularExtension = true;
    }
    const environment::EnvironmentMap map = environment::loadEnvironmentMap(mapFile);
    const int side = o.knobHeight;
    render::GpuScene gpu(loaded.scene, loaded.flat);
    const render::CameraView view = render::cameraFromScene(loaded.scene, loaded.flat, 0, 1.0f);
    const render::LightSet lights; // none: the environment alone lights the sphere
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = settings.height = side;
    settings.output = render::Output::AovImage;
    settings.aov = render::Aov::Normal;
    renderer.render(gpu, view, lights, settings);
    const std::vector<float> normals = renderer.readLinear();
    settings.aov = render::Aov::Albedo;
    renderer.render(gpu, view, lights, settings);
    const std::vector<float> albedo = renderer.readLinear();
    settings.output = render::Output::Radiance;

    // The reference: albedo (as the G-buffer holds it) times the brute-force irradiance of the map
    // averaged to 128 x 64, at the G-buffer's normal of each pixel.
    auto start = std::chrono::steady_clock::now();
    const environment::EnvironmentMap small = halved(environment::downsampledForReference(map));
    const environment::BruteForceIrradiance brute(small);
    const glm::mat3 environmentFromWorld = glm::transpose(environment::environmentRotation(0.0f));
    std::vector<float> reference(normals.size(), 0.0f);
    parallelFor(normals.size() / 4, [&](std::size_t p) {
        const std::size_t i = 4 * p;
        if (!(normals[i + 3] > 0.0f)) return;
        const glm::vec3 n = glm::normalize(glm::vec3(normals[i], normals[i + 1], normals[i + 2]));
        const glm::vec3 e = brute(environmentFromWorld * n) / std::numbers::pi_v<float>;
        for (std::size_t c = 0; c < 3; ++c)
            reference[i + c] = albedo[i + c] * e[static_cast<glm::length_t>(c)];
        reference[i + 3] = 1.0f;
    });
    // What the averaging costs the reference: against the full map's brute force on 64 normals, as
    // sum |error| / sum E (the tables' "rel mean") and the largest error over the mean E.
    const environment::BruteForceIrradiance full(map);
    double errorSum = 0.0, exactSum = 0.0, errorMax = 0.0;
    const auto normalsChecked = environment::fibonacciDirections(64);
    for (const glm::vec3& n : normalsChecked) {
        const glm::vec3 exact = full(n), approximate = brute(n);
        for (int c = 0; c < 3; ++c) {
            const double d = std::abs(static_cast<double>(approximate[c]) - exact[c]);
            errorSum += d;
            exactSum += exact[c];
            errorMax = std::max(errorMax, d);
        }
    }
    const double referenceMean = exactSum > 0.0 ? errorSum / exactSum : 0.0;
    const double referenceMax = exactSum > 0.0 ? errorMax / (exactSum / (3.0 * normalsChecked.size())) : 0.0;
    const double referenceMs = msSince(start);

    render::EnvironmentSettings environment;
    environment.background = render::EnvironmentBackground::None;
    environment.useCache = false;
    // The specular term is 0 here, but GpuEnvironment would still build the cube for orders whose SH
    // specular fails its bound and skip it for the others: a fixed, small cube for every row keeps the
    // preprocessing column SH's cost plus a constant.
    environment.sceneMinimumRoughness = 0.0f;
    environment.cubeSize = 32;
    const auto row = [&](const std::string& value) {
        const render::GpuEnvironment gpuEnvironment(map, environment, gl::defaultShaderRoot());
        const Measured m = measure(renderer, gpu, view, lights, settings, o.frames, &gpuEnvironment);
        KnobRow r;
        r.value = value;
        r.frame = m.frame;
        r.preprocessMs = gpuEnvironment.stats().preprocessMs;
        r.bytes = static_cast<double>(gpuEnvironment.stats().gpuBytes);
        setError(r, m.image, reference);
        return std::pair{r, gpuEnvironment.stats().window};
    };
    const std::string where = "venice_sunset_1k, white-furnace-style diffuse sphere (albedo 0.8/0.3/0.2, "
                              "specular 0), " +
                              sizeText(side, side) +
                              ", no cache (a 32 cube in the preprocessing); error in "
                              "radiance against brute-force irradiance (" +
                              format("%.0f", referenceMs) +
                              " ms; the map averaged to 128x64: against the full "
                              "map's on 64 normals, rel mean " +
                              format("%.3f", 100.0 * referenceMean) + " %, max " +
                              format("%.2f", 100.0 * referenceMax) + " % of the mean E)";
    KnobTable orders{"sh_order", "SH order, no window: " + where, {}};
    environment.window = shading::ShWindowType::None;
    warmUp(map, environment);
    for (int order = 0; order <= 8; ++order) {
        environment.shOrder = order;
        orders.rows.push_back(row(std::to_string(order)).first);
    }
    publish(std::move(orders), out, csv, tables);

    KnobTable windows{
        "sh_window", "SH window at order 2 (auto: environment::defaultShWindow's choice): " + where, {}};
    environment.shOrder = 2;
    for (const auto type :
         {shading::ShWindowType::None, shading::ShWindowType::Hann, shading::ShWindowType::Lanczos}) {
        environment.window = type;
        windows.rows.push_back(row(shading::shWindowName(type)).first);
    }
    environment.window.reset();
    auto [automatic, chosen] = row("auto");
    automatic.value =
        std::string("auto:") + shading::shWindowName(chosen.type) +
        (chosen.type == shading::ShWindowType::None ? "" : format("/%.3g", chosen.effectiveWidth(2)));
    windows.rows.push_back(automatic);
    publish(std::move(windows), out, csv, tables);
}

// ---- prefiltered map: samples and cube size --------------------------------------------------------

void prefilterKnobs(const KnobOptions& o, std::ostream& out, std::vector<KnobTable>& tables,
                    std::ostream* csv) {
    const fs::path mapFile = o.sharedAssets / "hdr/venice_sunset_1k.hdr";
    const app::LoadedScene loaded = app::loadScene(
        o.sharedAssets / "gltf/MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf",
        std::nullopt);
    const environment::EnvironmentMap map = environment::loadEnvironmentMap(mapFile);
    render::GpuScene gpu(loaded.scene, loaded.flat);
    const float aspect = static_cast<float>(o.knobWidth) / static_cast<float>(o.knobHeight);
    const render::CameraView view = render::defaultCamera(loaded.scene, loaded.flat, aspect);
    const render::LightSet lights;
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = o.knobWidth;
    settings.height = o.knobHeight;
    settings.output = render::Output::Radiance;
    render::EnvironmentSettings environment;
    environment.window = shading::ShWindowType::None; // the SH part stays fixed: only the cube varies
    environment.background = render::EnvironmentBackground::None;
    environment.useCache = false;             // the preprocessing is what is measured
    environment.sceneMinimumRoughness = 0.0f; // always the prefiltered cube
    const auto sample = [&](const std::string& value) {
        const render::GpuEnvironment gpuEnvironment(map, environment, gl::defaultShaderRoot());
        Measured m = measure(renderer, gpu, view, lights, settings, o.frames, &gpuEnvironment);
        Sample s;
        s.row.value = value;
        s.row.frame = m.frame;
        s.row.preprocessMs = gpuEnvironment.stats().preprocessMs;
        s.row.bytes = static_cast<double>(gpuEnvironment.stats().gpuBytes);
        s.image = std::move(m.image);
        return s;
    };
    const std::string where = "MetalRoughSpheresNoTextures under venice_sunset_1k, " +
                              sizeText(o.knobWidth, o.knobHeight) +
                              ", no cache; time = preprocessing + frame; error in radiance against ";
    std::vector<Sample> samples;
    environment.prefilterSamples = 16;
    warmUp(map, environment);
    for (int count : {16, 32, 64, 128, 256, 512}) {
        environment.prefilterSamples = count;
        samples.push_back(sample(std::to_string(count)));
    }
    KnobTable bySamples{"prefilter_samples",
                        "prefiltered-map samples at level 1 (doubled per level), cube 256: " + where + "512",
                        againstLast(samples)};
    publish(std::move(bySamples), out, csv, tables);

    environment.prefilterSamples = 64;
    samples.clear();
    for (int size : {32, 64, 128, 256, 512}) {
        environment.cubeSize = size;
        samples.push_back(sample(std::to_string(size)));
    }
    KnobTable bySize{"cube_size",
                     "prefiltered cube face size (levels down to 4x4: roughness steps coarsen with it), 64 "
                     "samples: " +
                         where + "512",
                     againstLast(samples)};
    publish(std::move(bySize), out, csv, tables);
}

// ---- texture filtering ------------------------------------------------------------------------------

void anisotropyKnob(const KnobOptions& o, std::ostream& out, std::vector<KnobTable>& tables,
                    std::ostream* csv) {
    const app::LoadedScene loaded =
        app::loadScene(o.sharedAssets / "gltf/DamagedHelmet/glTF-Binary/DamagedHelmet.glb", std::nullopt);
    const float aspect = static_cast<float>(o.knobWidth) / static_cast<float>(o.knobHeight);
    // The framing camera turned 70 degrees about +Y around the bounds' centre: the visor and the
    // helmet's front are seen at a grazing angle, where anisotropic filtering changes the texels read.
    render::CameraView view =
        render::cameraFramingBounds(loaded.flat.boundsMin, loaded.flat.boundsMax, aspect);
    const glm::dvec3 centre = 0.5 * (loaded.flat.boundsMin + loaded.flat.boundsMax);
    const glm::dmat3 turn(glm::rotate(glm::dmat4(1.0), glm::radians(70.0), glm::dvec3(0.0, 1.0, 0.0)));
    view.eye = centre + turn * (view.eye - centre);
    view.worldFromCamera = turn * view.worldFromCamera;
    render::LightSet lights;
    lights.lights.push_back(render::defaultDirectionalLight(view));
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = o.knobWidth;
    settings.height = o.knobHeight;
    settings.output = render::Output::Radiance;
    float driverMax = 1.0f; // GpuScene clamps to it: settings above it render the same image
    if (GLAD_GL_EXT_texture_filter_anisotropic || GLAD_GL_ARB_texture_filter_anisotropic)
        glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &driverMax);
    std::vector<Sample> samples;
    for (float anisotropy : {1.0f, 2.0f, 4.0f, 8.0f, 16.0f}) {
        const render::GpuScene gpu(loaded.scene, loaded.flat, {anisotropy});
        Measured m = measure(renderer, gpu, view, lights, settings, o.frames);
        Sample s;
        s.row.value = format("%.0f", anisotropy);
        s.row.frame = m.frame;
        s.image = std::move(m.image);
        samples.push_back(std::move(s));
    }
    KnobTable table{
        "anisotropy",
        "anisotropic texture filtering (max anisotropy; 1 = trilinear): DamagedHelmet seen 70 degrees "
        "off its front, default light, " +
            sizeText(o.knobWidth, o.knobHeight) + ", driver maximum " + format("%.0f", driverMax) +
            "; error in radiance against 16",
        againstLast(samples)};
    publish(std::move(table), out, csv, tables);
}

// ---- subdivision level ------------------------------------------------------------------------------

void subdivisionKnob(const KnobOptions& o, std::ostream& out, std::vector<KnobTable>& tables,
                     std::ostream* csv) {
    const fs::path file = o.source / "assets/displacement/perlin-terrain.gltf";
    const float aspect = static_cast<float>(o.knobWidth) / static_cast<float>(o.knobHeight);
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = o.knobWidth;
    settings.height = o.knobHeight;
    settings.output = render::Output::Radiance;
    std::vector<Sample> samples;
    for (int level = 0; level <= o.maxSubdivision; ++level) {
        // app::loadScene with the level overridden between parsing and preparation, where
        // NACRE_materials_displacement is applied (and consumed).
        scene::Scene scene = scene::loadGltf(file);
        for (auto& material : scene.materials)
            if (material.displacement) material.displacement->subdivisions = level;
        const auto start = std::chrono::steady_clock::now();
        geometry::prepareForRendering(scene);
        const double prepareMs = msSince(start);
        const scene::FlatScene flat = scene::flatten(scene, scene.defaultScene);
        const render::GpuScene gpu(scene, flat);
        const render::CameraView view = render::defaultCamera(scene, flat, aspect);
        const render::LightSet lights = render::lightsFromScene(scene, flat, view);
        Measured m = measure(renderer, gpu, view, lights, settings, o.frames);
        Sample s;
        s.row.value = std::to_string(level);
        s.row.frame = m.frame;
        s.row.preprocessMs = prepareMs;
        s.row.triangles = static_cast<double>(m.last.triangles);
        s.row.bytes = static_cast<double>(gpu.bufferBytes());
        s.image = std::move(m.image);
        samples.push_back(std::move(s));
    }
    KnobTable table{"subdivision",
                    "subdivision level of every NACRE_materials_displacement material: perlin-terrain, " +
                        sizeText(o.knobWidth, o.knobHeight) +
                        "; preprocessing = geometry::prepareForRendering (subdivide, displace, normals, "
                        "tangents, the procedural textures' bake); error in radiance against level " +
                        std::to_string(o.maxSubdivision),
                    againstLast(samples)};
    publish(std::move(table), out, csv, tables);
}

// ---- anti-aliasing ----------------------------------------------------------------------------------

// Over the pixels the square's edge crosses (0 < coverage < 1): |red - coverage|, the white square's
// radiance against its exact area in the pixel.
void setEdgeError(KnobRow& row, const std::vector<float>& radiance, const std::vector<double>& coverage) {
    double sum = 0.0, worst = 0.0, coverageSum = 0.0;
    std::size_t pixels = 0;
    for (std::size_t i = 0; i < coverage.size(); ++i) {
        if (coverage[i] <= 0.0 || coverage[i] >= 1.0) continue;
        const double error = std::abs(static_cast<double>(radiance[i * 4]) - coverage[i]);
        sum += error;
        worst = std::max(worst, error);
        coverageSum += coverage[i];
        ++pixels;
    }
    row.maxError = worst;
    row.meanError = pixels ? sum / static_cast<double>(pixels) : 0.0;
    row.relativeMeanError = coverageSum > 0.0 ? sum / coverageSum : 0.0;
}

constexpr int AA_SAMPLE_COUNTS[] = {1, 2, 4, 8, 16};

// One image of each sample count per round, the rounds interleaved (the machine's drift spreads over
// every setting alike): the image times of each setting and, per round, each one's ratio to one sample.
struct InterleavedSamples {
    std::vector<std::vector<double>> imageMs; // [setting][round]
    std::vector<std::vector<float>> radiance; // [setting], the last round's image
};
InterleavedSamples renderInterleaved(render::Renderer& renderer, render::Supersampler& supersampler,
                                     const render::GpuScene& gpu, const render::CameraView& view,
                                     const render::LightSet& lights, const render::FrameSettings& settings,
                                     int rounds) {
    constexpr std::size_t SETTINGS = std::size(AA_SAMPLE_COUNTS);
    InterleavedSamples result{std::vector<std::vector<double>>(SETTINGS),
                              std::vector<std::vector<float>>(SETTINGS)};
    for (const int samples : AA_SAMPLE_COUNTS) // warm-up: compiles, first-use costs, the sum target
        supersampler.render(renderer, gpu, view, lights, settings, nullptr, samples);
    for (int round = 0; round < rounds; ++round)
        for (std::size_t s = 0; s < SETTINGS; ++s) {
            const render::FrameStats stats =
                supersampler.render(renderer, gpu, view, lights, settings, nullptr, AA_SAMPLE_COUNTS[s]);
            result.imageMs[s].push_back(stats.frameMs);
            if (round + 1 == rounds) result.radiance[s] = supersampler.readLinear();
        }
    return result;
}

// One-sample display frames without and with FXAA (FrameSettings::postAa), interleaved frame by frame:
// the frame times of each, and FXAA's image decoded from sRGB to display-linear values.
struct InterleavedFxaa {
    std::vector<double> noneMs, fxaaMs;
    std::vector<float> fxaaImage; // display-linear RGBA
};
InterleavedFxaa renderFxaaInterleaved(render::Renderer& renderer, const render::GpuScene& gpu,
                                      const render::CameraView& view, const render::LightSet& lights,
                                      render::FrameSettings settings, int rounds) {
    settings.output = render::Output::Display;
    render::FrameSettings fxaa = settings;
    fxaa.postAa = render::PostAa::Fxaa;
    renderer.render(gpu, view, lights, settings); // warm-up: compiles, the post target
    renderer.render(gpu, view, lights, fxaa);
    InterleavedFxaa result;
    for (int round = 0; round < rounds; ++round) {
        result.noneMs.push_back(renderer.render(gpu, view, lights, settings).frameMs);
        result.fxaaMs.push_back(renderer.render(gpu, view, lights, fxaa).frameMs);
    }
    const std::vector<std::uint8_t> codes = renderer.readDisplay();
    result.fxaaImage.resize(codes.size());
    for (std::size_t i = 0; i < codes.size(); ++i) {
        const float v = static_cast<float>(codes[i]) / 255.0f;
        result.fxaaImage[i] = i % 4 == 3 ? v : shading::srgbToLinearChannel(v);
    }
    return result;
}

// The exact-coverage reference (the rotated square: error against each pixel's covered area) and the
// cost on a real scene (DamagedHelmet, default light: time, ratio to one sample, error against 16).
void antialiasingKnobs(const KnobOptions& o, std::ostream& out, std::ostream& err,
                       std::vector<KnobTable>& tables, std::ostream* csv) {
    render::Renderer renderer(gl::defaultShaderRoot());
    render::Supersampler supersampler(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.output = render::Output::Radiance;
    {
        const app::LoadedScene loaded =
            app::loadScene(o.source / "assets/antialiasing/rotated-square.gltf", std::nullopt);
        const render::GpuScene gpu(loaded.scene, loaded.flat);
        settings.width = o.knobWidth;
        settings.height = o.knobHeight;
        const render::CameraView view = render::defaultCamera(
            loaded.scene, loaded.flat, static_cast<float>(o.knobWidth) / static_cast<float>(o.knobHeight));
        const std::vector<double> coverage = math::convexPolygonCoverage(
            app::rotatedSquareInImage(loaded, view, o.knobWidth, o.knobHeight), o.knobWidth, o.knobHeight);
        const InterleavedSamples measured =
            renderInterleaved(renderer, supersampler, gpu, view, render::LightSet{}, settings, o.frames);
        KnobTable table{
            "aa_edges",
            "anti-aliasing, samples a pixel (Halton 2,3, box filter) or fxaa (one sample, its display "
            "image filtered, decoded to display-linear values): the white emissive square "
            "turned by (sqrt 5 - 1) / 2 rad on black, " +
                sizeText(o.knobWidth, o.knobHeight) +
                "; error of the edge pixels against their exact covered area",
            {}};
        for (std::size_t s = 0; s < std::size(AA_SAMPLE_COUNTS); ++s) {
            KnobRow row;
            row.value = std::to_string(AA_SAMPLE_COUNTS[s]);
            row.frame = summarize(measured.imageMs[s]);
            setEdgeError(row, measured.radiance[s], coverage);
            table.rows.push_back(row);
        }
        // FXAA filters the one-sample display image: tone map none, so that its display-linear value is
        // the radiance (to the 8-bit sRGB step, under 0.005 here).
        render::FrameSettings display = settings;
        display.tonemap = render::Tonemap::None;
        const InterleavedFxaa fxaa =
            renderFxaaInterleaved(renderer, gpu, view, render::LightSet{}, display, o.frames);
        KnobRow row;
        row.value = "fxaa";
        row.frame = summarize(fxaa.fxaaMs);
        setEdgeError(row, fxaa.fxaaImage, coverage);
        table.rows.push_back(row);
        publish(std::move(table), out, csv, tables);
    }

    const fs::path helmet = o.sharedAssets / "gltf/DamagedHelmet/glTF-Binary/DamagedHelmet.glb";
    if (!fs::exists(helmet)) {
        skipped(err, "aa_cost", helmet);
        return;
    }
    const app::LoadedScene loaded = app::loadScene(helmet, std::nullopt);
    const render::GpuScene gpu(loaded.scene, loaded.flat);
    settings.width = o.width;
    settings.height = o.height;
    const render::CameraView view = render::defaultCamera(
        loaded.scene, loaded.flat, static_cast<float>(o.width) / static_cast<float>(o.height));
    render::LightSet lights;
    lights.lights.push_back(render::defaultDirectionalLight(view));
    const InterleavedSamples measured =
        renderInterleaved(renderer, supersampler, gpu, view, lights, settings, o.frames);
    std::vector<Sample> rows;
    for (std::size_t s = 0; s < std::size(AA_SAMPLE_COUNTS); ++s) {
        Sample sample;
        sample.row.value = std::to_string(AA_SAMPLE_COUNTS[s]);
        sample.row.frame = summarize(measured.imageMs[s]);
        sample.image = measured.radiance[s];
        rows.push_back(std::move(sample));
    }
    KnobTable table{"aa_cost",
                    "anti-aliasing, samples a pixel: DamagedHelmet, default light, " +
                        sizeText(o.width, o.height) +
                        ", the settings interleaved round by round; error in radiance against 16 samples",
                    againstLast(rows)};
    publish(std::move(table), out, csv, tables);
    // Each round's image time over the same round's one-sample image: the ratio the drift of the
    // machine between rounds leaves alone.
    for (std::size_t s = 1; s < std::size(AA_SAMPLE_COUNTS); ++s) {
        std::vector<double> ratios;
        for (std::size_t r = 0; r < measured.imageMs[s].size(); ++r)
            ratios.push_back(measured.imageMs[s][r] / measured.imageMs[0][r]);
        const Summary ratio = summarize(ratios);
        out << "  " << AA_SAMPLE_COUNTS[s] << " samples / 1 sample: " << format("%.2f", ratio.median) << "x ("
            << format("%.2f", ratio.min) << "-" << format("%.2f", ratio.max) << " over " << ratios.size()
            << " rounds)\n";
    }
    // FXAA's cost on the same frame: one-sample display frames with and without it, interleaved (its
    // error is aa_edges' "fxaa" row: it filters the 8-bit image, so a radiance error is not its own).
    const InterleavedFxaa fxaa = renderFxaaInterleaved(renderer, gpu, view, lights, settings, o.frames);
    std::vector<double> ratios;
    for (std::size_t r = 0; r < fxaa.fxaaMs.size(); ++r) ratios.push_back(fxaa.fxaaMs[r] / fxaa.noneMs[r]);
    const Summary ratio = summarize(ratios), none = summarize(fxaa.noneMs), with = summarize(fxaa.fxaaMs);
    out << "  fxaa: one-sample display frame " << format("%.2f", with.median) << " ms against "
        << format("%.2f", none.median) << " ms without, " << format("%.2f", ratio.median) << "x ("
        << format("%.2f", ratio.min) << "-" << format("%.2f", ratio.max) << " over " << ratios.size()
        << " rounds)\n";
    out.flush();
}

bool wanted(const KnobOptions& o, const std::string& group) {
    return o.only.empty() || std::find(o.only.begin(), o.only.end(), group) != o.only.end();
}

} // namespace

std::vector<KnobTable> runKnobs(const KnobOptions& o, std::ostream& out, std::ostream& err,
                                std::ostream* csv) {
    std::vector<KnobTable> tables;
    if (wanted(o, "cutoff")) {
        cutoffKnob(o, out, tables, csv);
    }
    const fs::path map = o.sharedAssets / "hdr/venice_sunset_1k.hdr";
    const bool haveMap = fs::exists(map);
    if (wanted(o, "sh")) {
        if (haveMap)
            shKnobs(o, out, tables, csv);
        else
            skipped(err, "sh_order, sh_window", map);
    }
    if (wanted(o, "prefilter")) {
        const fs::path spheres =
            o.sharedAssets / "gltf/MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf";
        if (!haveMap)
            skipped(err, "prefilter_samples, cube_size", map);
        else if (!fs::exists(spheres))
            skipped(err, "prefilter_samples, cube_size", spheres);
        else
            prefilterKnobs(o, out, tables, csv);
    }
    if (wanted(o, "anisotropy")) {
        const fs::path helmet = o.sharedAssets / "gltf/DamagedHelmet/glTF-Binary/DamagedHelmet.glb";
        if (fs::exists(helmet))
            anisotropyKnob(o, out, tables, csv);
        else
            skipped(err, "anisotropy", helmet);
    }
    if (wanted(o, "subdivision")) subdivisionKnob(o, out, tables, csv);
    if (wanted(o, "antialiasing")) antialiasingKnobs(o, out, err, tables, csv);
    return tables;
}

void writeKnobPlot(const fs::path& file, const std::vector<KnobTable>& tables) {
    constexpr double W = 480, H = 320, left = 64, right = 16, top = 44, bottom = 40;
    const std::size_t columns = 2, rowsOfPanels = (tables.size() + columns - 1) / columns;
    std::ofstream svg(file);
    svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W * columns << "' height='"
        << H * static_cast<double>(std::max<std::size_t>(rowsOfPanels, 1))
        << "' font-family='sans-serif' font-size='11'>\n<rect width='100%' height='100%' fill='white'/>\n";
    for (std::size_t t = 0; t < tables.size(); ++t) {
        const KnobTable& table = tables[t];
        const double x0 = W * static_cast<double>(t % columns), y0 = H * static_cast<double>(t / columns);
        double tMax = 0.0, eMin = std::numeric_limits<double>::infinity(), eMax = 0.0;
        bool withPreprocess = false;
        for (const KnobRow& r : table.rows) {
            tMax = std::max(tMax, r.timeMs());
            withPreprocess |= r.preprocessMs.has_value();
            for (double e : {r.maxError, r.meanError})
                if (e > 0.0 && std::isfinite(e)) eMin = std::min(eMin, e), eMax = std::max(eMax, e);
        }
        if (!(eMax > 0.0)) eMin = 1e-4, eMax = 1.0;
        const double dLow = std::floor(std::log10(eMin)) - 1.0, dHigh = std::ceil(std::log10(eMax));
        const double plotW = W - left - right, plotH = H - top - bottom;
        const double xMax = tMax > 0.0 ? 1.1 * tMax : 1.0;
        // Error 0 (the reference) sits on the lowest decade line, which stands for "0 or below".
        const auto px = [&](double ms) { return x0 + left + plotW * ms / xMax; };
        const auto py = [&](double e) {
            const double d = e > 0.0 ? std::clamp(std::log10(e), dLow, dHigh) : dLow;
            return y0 + top + plotH * (dHigh - d) / (dHigh - dLow);
        };
        svg << "<text x='" << x0 + 8 << "' y='" << y0 + 16 << "' font-weight='bold'>" << table.name
            << ": radiance error (log) vs " << (withPreprocess ? "preprocessing + frame ms" : "frame ms")
            << "</text>\n<text x='" << x0 + 8 << "' y='" << y0 + 30
            << "' fill='#555'>filled: max, hollow: mean; bottom line: 0 (reference)</text>\n";
        svg << "<rect x='" << x0 + left << "' y='" << y0 + top << "' width='" << plotW << "' height='"
            << plotH << "' fill='none' stroke='#999'/>\n";
        for (double d = dLow; d <= dHigh; d += 1.0)
            svg << "<line x1='" << x0 + left << "' x2='" << x0 + left + plotW << "' y1='"
                << py(std::pow(10, d)) << "' y2='" << py(std::pow(10, d)) << "' stroke='#ddd'/><text x='"
                << x0 + 4 << "' y='" << py(std::pow(10, d)) + 4 << "'>" << (d == dLow ? "0, " : "") << "1e"
                << d << "</text>\n";
        for (int i = 0; i <= 4; ++i) {
            const double ms = xMax * i / 4.0;
            svg << "<text x='" << px(ms) - 10 << "' y='" << y0 + H - bottom + 16 << "'>" << format("%.0f", ms)
                << "</text>\n";
        }
        svg << "<text x='" << x0 + left + plotW / 2 - 10 << "' y='" << y0 + H - 8 << "'>ms</text>\n";
        std::string meanLine, maxLine;
        for (const KnobRow& r : table.rows) {
            meanLine += format("%.1f,", px(r.timeMs())) + format("%.1f ", py(r.meanError));
            maxLine += format("%.1f,", px(r.timeMs())) + format("%.1f ", py(r.maxError));
        }
        svg << "<polyline points='" << maxLine << "' fill='none' stroke='steelblue' stroke-opacity='0.4'/>\n"
            << "<polyline points='" << meanLine
            << "' fill='none' stroke='darkorange' stroke-opacity='0.4'/>\n";
        for (const KnobRow& r : table.rows) {
            svg << "<circle cx='" << px(r.timeMs()) << "' cy='" << py(r.maxError)
                << "' r='4' fill='steelblue'/>\n<circle cx='" << px(r.timeMs()) << "' cy='" << py(r.meanError)
                << "' r='4' fill='none' stroke='darkorange' stroke-width='1.5'/>\n<text x='"
                << px(r.timeMs()) + 5 << "' y='" << py(r.maxError) - 5 << "' fill='#333'>" << r.value
                << "</text>\n";
        }
    }
    svg << "</svg>\n";
}

} // namespace nacre::bench
