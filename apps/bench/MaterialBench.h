#pragma once
// nacre-bench's material rows (docs/shading.md): what a layered material costs the frame. Each case
// renders a sample model as it is and the same model with the extension removed (the same triangles,
// pixels and lights: only the material work and the G-buffer target differ), alternating frame by
// frame; the ratio is the median of the pairs' frame times (glFinish included). Target for
// ClearCoatTest: at most 1.25.

#include "KnobBench.h"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace nacre::bench {

struct MaterialBenchOptions {
    int width = 1280, height = 720;
    int frames = 5;
    std::filesystem::path sharedAssets; // ClearCoatTest, skipped where absent
};

struct MaterialRow {
    std::string name;
    Summary with, without; // frame ms
    double ratio = 0.0;    // median of with / without over the frame pairs
};

std::vector<MaterialRow> runMaterialBench(const MaterialBenchOptions& options, std::ostream& out,
                                          std::ostream& errors);

} // namespace nacre::bench
