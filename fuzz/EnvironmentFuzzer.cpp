// Fuzz target: the environment map reader (environment/EnvironmentMap.h), Radiance HDR and OpenEXR
// through OpenImageIO, then the 2:1 and RGB checks and the sanitizing of non-finite texels. The input
// is written as .exr when it starts with OpenEXR's magic number, as .hdr otherwise. An
// EnvironmentError is the reader refusing the file; anything else is a finding.
#include "FuzzInput.h"
#include "environment/EnvironmentMap.h"

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace {
constexpr std::uint8_t OPENEXR_MAGIC[4] = {0x76, 0x2f, 0x31, 0x01};
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const bool exr = size >= 4 && data[0] == OPENEXR_MAGIC[0] && data[1] == OPENEXR_MAGIC[1] &&
                     data[2] == OPENEXR_MAGIC[2] && data[3] == OPENEXR_MAGIC[3];
    const auto file = nacre::fuzz::writeInput(data, size, exr ? ".exr" : ".hdr");
    try {
        const auto map = nacre::environment::loadEnvironmentMap(file);
        // The reader promises finite, non-negative texels (it sanitizes the rest).
        for (const auto& texel : map.texels)
            if (!(std::isfinite(texel.x) && std::isfinite(texel.y) && std::isfinite(texel.z)) ||
                texel.x < 0 || texel.y < 0 || texel.z < 0)
                __builtin_trap();
    } catch (const nacre::environment::EnvironmentError&) {
    }
    return 0;
}
