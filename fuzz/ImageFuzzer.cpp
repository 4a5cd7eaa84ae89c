// Fuzz target: the texture decoding path (scene/gltf/ImageDecoder.h): PNG and JPEG bytes as a glTF
// image carries them, decoded by OpenImageIO into RGBA8 under the decoder's pixel bound. A
// std::runtime_error is the decoder refusing the bytes; anything else is a finding.
#include "scene/gltf/ImageDecoder.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>

namespace {
// The loader's default per-texture limit (LoadLimits::maxImagePixels): what a real load would allow.
constexpr std::uint64_t FUZZ_MAX_IMAGE_PIXELS = std::uint64_t{8192} * 8192;
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const auto image = nacre::scene::gltf::decodeImage(std::span(data, size), FUZZ_MAX_IMAGE_PIXELS);
        if (image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4) __builtin_trap();
    } catch (const std::runtime_error&) {
    }
    return 0;
}
