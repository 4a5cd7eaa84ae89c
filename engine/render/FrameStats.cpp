#include "render/FrameStats.h"

#include <algorithm>

namespace nacre::render {

void addPasses(FrameStats& total, const FrameStats& part) {
    for (const PassTiming& pass : part.passes) {
        const auto same = std::find_if(total.passes.begin(), total.passes.end(),
                                       [&](const PassTiming& p) { return p.name == pass.name; });
        if (same == total.passes.end()) {
            total.passes.push_back(pass);
        } else {
            same->gpuMs += pass.gpuMs;
            same->cpuMs += pass.cpuMs;
        }
    }
    for (const std::string& variant : part.variants)
        if (std::find(total.variants.begin(), total.variants.end(), variant) == total.variants.end())
            total.variants.push_back(variant);
}

void addStats(FrameStats& total, const FrameStats& part) {
    addPasses(total, part);
    total.frameMs += part.frameMs;
    total.cullMs += part.cullMs;
    total.drawCalls = part.drawCalls;
    total.triangles = part.triangles;
    total.objectsTotal = part.objectsTotal;
    total.objectsVisible = part.objectsVisible;
    total.lightsTotal = part.lightsTotal;
    total.lightsShaded = part.lightsShaded;
    total.lightsPerPixelMean = part.lightsPerPixelMean;
    total.lightsPerPixelMax = part.lightsPerPixelMax;
    total.tilesOverflowed = part.tilesOverflowed;
    total.lightCulling = part.lightCulling;
    total.path = part.path;
}

} // namespace nacre::render
