#include "Report.h"

#include "environment/ShProjection.h"
#include "gl/Context.h"
#include "math/SphericalHarmonics.h"
#include "render/Renderer.h"
#include "shading/ShIrradiance.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

namespace nacre::envgen {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The lighting pass's cost per covered pixel with this environment: a sphere filling most of a
// 512 x 512 orthographic view, median of 5 frames after a warm-up.
class GpuTimer {
  public:
    GpuTimer() : context_(gl::createHeadlessContext({gl::Backend::Auto, false})) {
        scene::Primitive sphere;
        const int segments = 64, rings = 32;
        for (int r = 0; r <= rings; ++r)
            for (int s = 0; s <= segments; ++s) {
                const double theta = 3.14159265358979 * r / rings, phi = 2 * 3.14159265358979 * s / segments;
                const glm::vec3 n(static_cast<float>(std::sin(theta) * std::sin(phi)),
                                  static_cast<float>(std::cos(theta)),
                                  static_cast<float>(std::sin(theta) * std::cos(phi)));
                sphere.positions.push_back(n);
                sphere.normals.push_back(n);
            }
        for (int r = 0; r < rings; ++r)
            for (int s = 0; s < segments; ++s) {
                const auto i = static_cast<std::uint32_t>(r * (segments + 1) + s),
                           j = i + static_cast<std::uint32_t>(segments + 1);
                sphere.indices.insert(sphere.indices.end(), {i, j, j + 1, i, j + 1, i + 1});
            }
        sphere.boundsMin = glm::vec3(-1.0f);
        sphere.boundsMax = glm::vec3(1.0f);
        sphere.material = 0;
        scene::Material material;
        material.metallicFactor = 0.0f;
        material.roughnessFactor = 0.5f;
        scene_.materials.push_back(material);
        scene_.meshes.push_back({"sphere", {sphere}, {}});
        scene::Camera camera;
        camera.type = scene::Camera::Type::Orthographic;
        camera.xmag = camera.ymag = 1.0f;
        camera.znear = 0.1f;
        camera.zfar = 10.0f;
        scene_.cameras.push_back(camera);
        scene::Node object, eye;
        object.mesh = 0;
        eye.camera = 0;
        eye.local[3] = glm::dvec4(0, 0, 5, 1);
        scene_.nodes = {object, eye};
        scene_.scenes.push_back({"report", {0, 1}});
        flat_ = scene::flatten(scene_, 0);
        gpuScene_ = std::make_unique<render::GpuScene>(scene_, flat_);
        view_ = render::cameraFromScene(scene_, flat_, 0, 1.0f);
    }

    double nsPerPixel(const environment::EnvironmentMap& map, render::EnvironmentSettings settings) {
        render::GpuEnvironment environment(map, settings, gl::defaultShaderRoot());
        render::Renderer renderer(gl::defaultShaderRoot());
        render::FrameSettings frame;
        frame.width = frame.height = SIZE;
        frame.output = render::Output::Radiance;
        renderer.render(*gpuScene_, view_, {}, frame, &environment);
        std::vector<double> times;
        for (int i = 0; i < 5; ++i)
            for (const auto& pass : renderer.render(*gpuScene_, view_, {}, frame, &environment).passes)
                if (pass.name == "lighting") times.push_back(pass.gpuMs);
        std::sort(times.begin(), times.end());
        const double coveredPixels = 3.14159265358979 / 4.0 * SIZE * SIZE;
        return times[times.size() / 2] * 1e6 / coveredPixels;
    }

  private:
    static constexpr int SIZE = 512;
    std::unique_ptr<gl::HeadlessContext> context_;
    scene::Scene scene_;
    scene::FlatScene flat_;
    std::unique_ptr<render::GpuScene> gpuScene_;
    render::CameraView view_;
};

} // namespace

std::vector<ReportRow> makeReport(const environment::EnvironmentMap& map, bool gpu) {
    const auto normals = environment::fibonacciDirections(256);
    const environment::BruteForceIrradiance brute(map);
    const std::vector<float> reference = environment::referenceLuminance(brute, normals);
    std::unique_ptr<GpuTimer> timer;
    if (gpu) {
        try {
            timer = std::make_unique<GpuTimer>();
        } catch (const std::exception& error) {
            std::fprintf(stderr, "nacre-envgen: no GPU timing (%s)\n", error.what());
        }
    }
    const auto cacheFolder = std::filesystem::temp_directory_path() / "nacre-envgen-report-cache";

    std::vector<ReportRow> rows;
    for (int order = 0; order <= math::MAX_SH_ORDER; ++order) {
        std::vector<double> projections;
        std::vector<glm::vec3> sh;
        for (int i = 0; i < 3; ++i) {
            const auto start = Clock::now();
            sh = environment::projectSh(map, order);
            projections.push_back(msSince(start));
        }
        std::sort(projections.begin(), projections.end());
        const shading::ShWindow automatic = environment::defaultShWindow(sh, order);
        const shading::ShWindow windowed = automatic.type != shading::ShWindowType::None
                                               ? automatic
                                               : shading::ShWindow{shading::ShWindowType::Hann};
        for (const auto& window : {shading::NO_SH_WINDOW, windowed}) {
            ReportRow row;
            row.order = order;
            char name[64];
            std::snprintf(name, sizeof name, "%s", shading::shWindowName(window.type));
            if (window.type != shading::ShWindowType::None)
                std::snprintf(name, sizeof name, "%s w=%.2f", shading::shWindowName(window.type),
                              window.effectiveWidth(order));
            row.window = name;
            row.projectionMs = projections[1];
            const auto coefficients = shading::shaderIrradianceCoefficients(sh, order, window);
            const auto error = environment::measureIrradianceError(sh, order, window, normals, reference);
            row.meanErrorPercent = error.meanPercent;
            row.maxErrorPercent = error.maxPercent;
            const int evaluations = 200000;
            glm::vec3 sink(0.0f);
            const auto start = Clock::now();
            for (int i = 0; i < evaluations; ++i)
                sink += shading::shIrradianceOverPi(coefficients, order,
                                                    normals[static_cast<std::size_t>(i) % normals.size()]);
            row.cpuNsPerPixel = msSince(start) * 1e6 / evaluations + (sink.x == 12345.0f ? 1e-9 : 0.0);
            if (timer) {
                render::EnvironmentSettings settings;
                settings.shOrder = order;
                settings.window = window.type;
                settings.background = render::EnvironmentBackground::None;
                settings.cacheFolder = cacheFolder;
                row.gpuNsPerPixel = timer->nsPerPixel(map, settings);
            }
            rows.push_back(row);
        }
    }
    return rows;
}

std::string reportTable(const std::string& mapName, const std::vector<ReportRow>& rows) {
    std::ostringstream out;
    out << "# " << mapName
        << ": SH irradiance against brute-force integration over 256 normals (luminance error,\n"
        << "# relative to max(reference, 5% of the mean reference irradiance))\n";
    out << "# order | window        | projection ms | CPU ns/px | GPU lighting ns/px | mean err % | max err "
           "%\n";
    for (const auto& row : rows) {
        char line[256];
        std::snprintf(line, sizeof line, "  %5d | %-13s | %13.1f | %9.1f | %18s | %10.3f | %9.3f\n",
                      row.order, row.window.c_str(), row.projectionMs, row.cpuNsPerPixel,
                      row.gpuNsPerPixel < 0 ? "-" : std::to_string(row.gpuNsPerPixel).substr(0, 6).c_str(),
                      row.meanErrorPercent, row.maxErrorPercent);
        out << line;
    }
    return out.str();
}

void writeReportSvg(const std::filesystem::path& file, const std::string& mapName,
                    const std::vector<ReportRow>& rows) {
    // Two panels: error (log scale) against order, and cost against order, one line per window.
    const double width = 900, height = 380, panel = 380, top = 40, plotHeight = 280, left1 = 70, left2 = 520;
    double maxError = 0.01, minError = 1e9, maxCost = 1e-3;
    for (const auto& r : rows) {
        maxError = std::max(maxError, r.maxErrorPercent);
        minError = std::min(minError, std::max(r.meanErrorPercent, 1e-3));
        maxCost = std::max(maxCost, std::max(r.gpuNsPerPixel, r.cpuNsPerPixel));
    }
    const double logMin = std::floor(std::log10(minError)), logMax = std::ceil(std::log10(maxError));
    auto x = [&](double left, int order) { return left + order * panel / 8.0; };
    auto yError = [&](double e) {
        return top +
               plotHeight * (1.0 - (std::log10(std::max(e, 1e-3)) - logMin) / std::max(1.0, logMax - logMin));
    };
    auto yCost = [&](double c) { return top + plotHeight * (1.0 - c / maxCost); };
    std::ofstream svg(file);
    svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height + 40
        << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
    svg << "<text x='10' y='20' font-size='14'>" << mapName
        << ": SH irradiance, error and cost against order</text>\n";
    for (double left : {left1, left2}) {
        svg << "<rect x='" << left << "' y='" << top << "' width='" << panel << "' height='" << plotHeight
            << "' fill='none' stroke='black'/>\n";
        for (int o = 0; o <= 8; ++o)
            svg << "<text x='" << x(left, o) - 3 << "' y='" << top + plotHeight + 15 << "'>" << o
                << "</text>\n";
        svg << "<text x='" << left + panel / 2 - 20 << "' y='" << top + plotHeight + 32
            << "'>SH order</text>\n";
    }
    for (double e = logMin; e <= logMax; e += 1.0)
        svg << "<text x='" << 20 << "' y='" << yError(std::pow(10.0, e)) + 4 << "'>" << std::pow(10.0, e)
            << "%</text>\n";
    svg << "<text x='" << left2 - 60 << "' y='" << top + 10 << "'>" << static_cast<int>(maxCost)
        << " ns</text>\n";
    const char* colors[] = {"#1f77b4", "#d62728"};
    for (int variant = 0; variant < 2; ++variant) {
        std::ostringstream mean, worst, gpu;
        for (const auto& r : rows) {
            if ((r.window == "none") != (variant == 0)) continue;
            mean << x(left1, r.order) << "," << yError(r.meanErrorPercent) << " ";
            worst << x(left1, r.order) << "," << yError(r.maxErrorPercent) << " ";
            gpu << x(left2, r.order) << "," << yCost(r.gpuNsPerPixel >= 0 ? r.gpuNsPerPixel : r.cpuNsPerPixel)
                << " ";
        }
        svg << "<polyline fill='none' stroke='" << colors[variant] << "' stroke-width='2' points='"
            << mean.str() << "'/>\n";
        svg << "<polyline fill='none' stroke='" << colors[variant] << "' stroke-dasharray='4 3' points='"
            << worst.str() << "'/>\n";
        svg << "<polyline fill='none' stroke='" << colors[variant] << "' stroke-width='2' points='"
            << gpu.str() << "'/>\n";
        svg << "<text x='" << left1 + 10 << "' y='" << top + 15 + 15 * variant << "' fill='"
            << colors[variant] << "'>" << (variant == 0 ? "no window" : "windowed")
            << " (solid: mean, dashed: max)</text>\n";
    }
    svg << "<text x='" << left2 + 10 << "' y='" << top + 15
        << "'>lighting pass ns per pixel</text>\n</svg>\n";
}

} // namespace nacre::envgen
