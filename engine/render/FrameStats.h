#pragma once
// What one frame cost and did: the numbers behind nacre-shot --json.

#include <cstddef>
#include <string>
#include <vector>

namespace nacre::render {

struct PassTiming {
    std::string name;
    double gpuMs = 0.0; // GL_TIME_ELAPSED
    double cpuMs = 0.0; // wall time spent issuing the pass on the CPU
};

struct FrameStats {
    double frameMs = 0.0; // CPU wall time of the whole frame, GPU work finished (glFinish) included
    double cullMs = 0.0;
    std::vector<PassTiming> passes;
    std::size_t drawCalls = 0;
    std::size_t triangles = 0;
    std::size_t objectsTotal = 0;
    std::size_t objectsVisible = 0;
    std::size_t lightsTotal = 0;
    std::size_t lightsShaded = 0;
    // Lights evaluated per covered pixel (the tile's list with tiled culling, every light without);
    // mean < 0: not measured (stenciled light volumes).
    double lightsPerPixelMean = 0.0;
    std::size_t lightsPerPixelMax = 0;
    std::size_t tilesOverflowed = 0;   // tiles that reached more than MAX_LIGHTS_PER_TILE lights
    std::string lightCulling = "none"; // "tiled", "none" or "volumes"
    std::string path = "deferred";     // "deferred" or "forward"
    std::vector<std::string> variants; // program variants the frame used
    // The frames averaged into this image (render::Supersampler): its times are their sums (passes
    // summed by name), its counts (draw calls, triangles, objects, lights) one frame's.
    int samples = 1;
};

// `part`'s passes added into `total`: summed by name (new names appended in order); its variants
// united with total's.
void addPasses(FrameStats& total, const FrameStats& part);
// `part`, one more frame of an image, added into `total`: addPasses, and its frame and culling times
// summed; the counts (draw calls, triangles, objects, lights, light statistics) are the last frame's.
void addStats(FrameStats& total, const FrameStats& part);

} // namespace nacre::render
