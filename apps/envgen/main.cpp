// nacre-envgen: the SH coefficients of an environment map (like Filament's cmgen), and the report of
// their error against run time.
//   nacre-envgen ENV [--order L] [--window none|hann|lanczos] [--json]
//   nacre-envgen ENV --report [--plot FILE.svg (default: ENV-sh-report.svg)] [--no-gpu]
#include "Report.h"
#include "environment/ShProjection.h"
#include "math/SphericalHarmonics.h"

#include <charconv>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

constexpr int EXIT_BAD_INPUT = 2;

int usage(const std::string& message) {
    std::cerr << "nacre-envgen: " << message << "\n"
              << "usage: nacre-envgen ENV.hdr|ENV.exr [--order L (0-8, default 2)] [--window "
                 "none|hann|lanczos] [--json]\n"
              << "       nacre-envgen ENV --report [--plot FILE.svg] [--no-gpu]\n";
    return EXIT_BAD_INPUT;
}

} // namespace

int main(int argc, char** argv) {
    using namespace nacre;
    std::string file, plot;
    int order = 2;
    std::optional<shading::ShWindowType> window;
    bool json = false, report = false, gpu = true;
    for (int i = 1; i < argc; ++i) {
        const std::string argument = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument(argument + ": missing value");
            return argv[++i];
        };
        try {
            if (argument == "--order") {
                const std::string text = value();
                const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), order);
                if (error != std::errc() || end != text.data() + text.size() || order < 0 ||
                    order > math::MAX_SH_ORDER)
                    return usage("--order: expected 0 to 8, got '" + text + "'");
            } else if (argument == "--window") {
                window = shading::parseShWindow(value());
            } else if (argument == "--json") {
                json = true;
            } else if (argument == "--report") {
                report = true;
            } else if (argument == "--plot") {
                plot = value();
            } else if (argument == "--no-gpu") {
                gpu = false;
            } else if (!argument.empty() && argument[0] == '-') {
                return usage("unknown option '" + argument + "'");
            } else if (file.empty()) {
                file = argument;
            } else {
                return usage("more than one environment map given");
            }
        } catch (const std::invalid_argument& error) {
            return usage(error.what());
        }
    }
    if (file.empty()) return usage("no environment map given");

    try {
        const auto map = environment::loadEnvironmentMap(file);
        if (map.sanitized.total() > 0)
            std::cerr << "nacre-envgen: warning: " << file << ": " << map.sanitized.total()
                      << " NaN, infinite or negative texel channel(s) replaced\n";
        if (report) {
            const auto rows = envgen::makeReport(map, gpu);
            std::cout << envgen::reportTable(file, rows);
            // The plot goes beside the working folder unless --plot names it: MAP-sh-report.svg.
            if (plot.empty()) plot = std::filesystem::path(file).stem().string() + "-sh-report.svg";
            envgen::writeReportSvg(plot, file, rows);
            std::cerr << "nacre-envgen: wrote " << plot << "\n";
            return 0;
        }
        const auto sh = environment::projectSh(map, order);
        const shading::ShWindow chosen =
            window ? shading::ShWindow{*window} : environment::defaultShWindow(sh, order);
        if (json) {
            nlohmann::ordered_json out;
            out["order"] = order;
            out["window"] = shading::shWindowName(chosen.type);
            if (chosen.type != shading::ShWindowType::None)
                out["window_width"] = chosen.effectiveWidth(order);
            out["sh"] = nlohmann::json::array();
            for (const auto& c : sh) out["sh"].push_back({c.x, c.y, c.z});
            std::cout << out.dump(2) << "\n";
        } else {
            std::cout << "# " << file << ": SH radiance coefficients L_lm, order " << order
                      << " (window for irradiance: " << shading::shWindowName(chosen.type) << ")\n";
            for (int l = 0; l <= order; ++l)
                for (int m = -l; m <= l; ++m) {
                    const auto& c = sh[static_cast<std::size_t>(math::shIndex(l, m))];
                    std::cout << "L" << l << (m < 0 ? "" : "+") << m << "  " << c.x << " " << c.y << " "
                              << c.z << "\n";
                }
        }
    } catch (const environment::EnvironmentError& error) {
        std::cerr << "nacre-envgen: " << error.what() << "\n";
        return EXIT_BAD_INPUT;
    } catch (const std::exception& error) {
        std::cerr << "nacre-envgen: error: " << error.what() << "\n";
        return 1;
    }
    return 0;
}
