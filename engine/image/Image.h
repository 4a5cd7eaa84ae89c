#pragma once
// Float images in memory and the files they come from or go to (PNG, JPEG, EXR, HDR).
// The codec (OpenImageIO) is an implementation detail of ImageIO.cpp.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace nacre::image {

// Any failure to read, write or compare images. The message names the file and the cause.
class ImageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Interleaved float pixels, row 0 at the top, channels in file order (R, G, B, A).
struct ImageF {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<float> pixels; // width * height * channels

    std::size_t index(int x, int y, int channel) const {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                   static_cast<std::size_t>(channels) +
               static_cast<std::size_t>(channel);
    }
    float at(int x, int y, int channel) const { return pixels[index(x, y, channel)]; }
    float& at(int x, int y, int channel) { return pixels[index(x, y, channel)]; }
};

// Reads any format OpenImageIO knows (PNG, JPEG, EXR, HDR, ...). Integer pixels become value / max
// (8-bit: value / 255) with no transfer function and no alpha premultiplication, so an 8-bit PNG reads
// back exactly as it was written. Throws ImageError naming the file, and before any pixel is allocated
// when the file declares more than `maxPixels` pixels or, for OpenEXR, headers that run past its end
// (image/ExrHeaderCheck.h).
inline constexpr std::uint64_t DEFAULT_MAX_READ_PIXELS = std::uint64_t{16384} * 16384;
ImageF readImage(const std::filesystem::path& path, std::uint64_t maxPixels = DEFAULT_MAX_READ_PIXELS);

// Writes 8-bit PNG (1 to 4 channels, interleaved, rows top to bottom). Atomic: the target either keeps
// its old contents or gets the complete new file, never a partial one.
void writePng8(const std::filesystem::path& path, int width, int height, int channels,
               const std::uint8_t* data);

// Writes a 32-bit float OpenEXR with 3 (RGB) or 4 (RGBA) channels. Atomic, like writePng8.
void writeExrFloat(const std::filesystem::path& path, const ImageF& image);

// Rounds each value to 8 bits after clamping to [0, 1]: the inverse of readImage on 8-bit files.
std::vector<std::uint8_t> quantizeToUint8(const ImageF& image);

} // namespace nacre::image
