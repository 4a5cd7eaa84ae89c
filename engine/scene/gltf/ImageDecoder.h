#pragma once
// Image decoding for tinygltf's SetImageLoader hook: PNG and JPEG (the two formats glTF 2.0 §3.8.2
// allows) decoded from memory by OpenImageIO into 8-bit RGBA.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace nacre::scene::gltf {

// Far above any texture a GPU takes (16384^2): the decoder's own bound whatever the caller's limit.
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t{16384} * 16384;

struct DecodedImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
};

// Throws std::runtime_error with the decoder's reason, or before any pixel is allocated when the header
// claims more than `maxPixels` (the message names the limit).
DecodedImage decodeImage(std::span<const std::uint8_t> encoded, std::uint64_t maxPixels = kMaxImagePixels);

// Remembers the first image that failed, so that the loader can name it in its LoadError.
struct ImageDecodeLog {
    std::optional<int> failedIndex;
    std::string failure;
    std::vector<bool> leaveUndecoded; // per image index (DocumentSummary::basisuOnlyImages)
    // LoadLimits: each image's pixels, and all of them together (totalPixels counts them).
    std::uint64_t maxImagePixels = kMaxImagePixels;
    std::uint64_t maxTotalPixels = ~std::uint64_t{0};
    std::uint64_t totalPixels = 0;
};

// The tinygltf::LoadImageDataFunction; userData is an ImageDecodeLog.
bool decodeImageForTinygltf(tinygltf::Image* image, int imageIndex, std::string* err, std::string* warn,
                            int requestedWidth, int requestedHeight, const unsigned char* bytes, int size,
                            void* userData);

} // namespace nacre::scene::gltf
