#pragma once
// nacre-bench's motion rows (docs/motion.md): what skinning and morphing add to the G-buffer pass.
// Each case renders a posed skinned or morphed scene and the same pose baked into plain vertices on the
// CPU (the same triangles, the same pixels: only the vertex work differs), alternating frame by frame;
// the ratio is the median of the pairs' G-buffer pass times (target: at most 1.2).

#include "KnobBench.h"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace nacre::bench {

struct MotionBenchOptions {
    int width = 1280, height = 720;
    int frames = 5;
    std::filesystem::path sharedAssets; // CesiumMan and Fox, skipped where absent
};

struct MotionRow {
    std::string name;
    std::size_t vertices = 0;
    Summary moving, baked; // G-buffer pass ms
    double ratio = 0.0;    // median of moving / baked over the frame pairs
};

std::vector<MotionRow> runMotionBench(const MotionBenchOptions& options, std::ostream& out,
                                      std::ostream& errors);

} // namespace nacre::bench
