#pragma once
// nacre-envgen --report: the error against run time of the SH diffuse environment light.

#include "environment/EnvironmentMap.h"

#include <filesystem>
#include <string>
#include <vector>

namespace nacre::envgen {

struct ReportRow {
    int order = 0;
    std::string window; // "none", or the window used when one is ("hann w=3.6")
    double projectionMs = 0.0;
    double cpuNsPerPixel = 0.0;  // CPU twin's evaluation of one normal
    double gpuNsPerPixel = -1.0; // lighting pass with the environment, per covered pixel (< 0: not measured)
    double meanErrorPercent = 0.0, maxErrorPercent = 0.0; // against brute force, relative, over the normals
};

// Every order 0..8, without and with the window (the default one, narrowed until non-negative).
// `gpu`: also measure the lighting pass on a headless context.
std::vector<ReportRow> makeReport(const environment::EnvironmentMap& map, bool gpu);
std::string reportTable(const std::string& mapName, const std::vector<ReportRow>& rows);
void writeReportSvg(const std::filesystem::path& file, const std::string& mapName,
                    const std::vector<ReportRow>& rows);

} // namespace nacre::envgen
