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

struct DecodedImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
};

// Throws std::runtime_error with the decoder's reason.
DecodedImage decodeImage(std::span<const std::uint8_t> encoded);

// Remembers the first image that failed, so that the loader can name it in its LoadError.
struct ImageDecodeLog {
    std::optional<int> failedIndex;
    std::string failure;
    std::vector<bool> leaveUndecoded; // per image index (DocumentSummary::basisuOnlyImages)
};

// The tinygltf::LoadImageDataFunction; userData is an ImageDecodeLog.
bool decodeImageForTinygltf(tinygltf::Image* image, int imageIndex, std::string* err, std::string* warn,
                            int requestedWidth, int requestedHeight, const unsigned char* bytes, int size,
                            void* userData);

} // namespace nacre::scene::gltf
