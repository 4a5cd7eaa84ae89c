#pragma once
// A walk over an OpenEXR file's headers before OpenImageIO opens it: OpenEXR 3.1 allocates each
// attribute's value at the size the file declares, before reading it, so a 5 KB file declaring a
// 1.8 GB string attribute made the reader allocate 1.8 GB (found by fuzz-environment, 2026-12-17).
// This check refuses any attribute whose declared size runs past the end of the file, which is what
// OpenEXR would find out only after the allocation. A second finding (a 518-byte file, 396 MB asked at
// open): OpenEXR sizes its decompression buffers from the data window's width, the channel count and
// the lines a chunk holds (up to 256), so each part's data window, channels and tiles are bounded too.
//
// The layout (OpenEXR's "File Layout" document): magic 76 2f 31 01, a 4-byte version field (bit 12:
// multi-part, bit 10: long names), then for each part a header of attributes
// (name\0 type\0 int32-size value), ended by an empty name; a multi-part file ends its list of
// headers with one more empty name.

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace nacre::image {

// True when `bytes` start with OpenEXR's magic number.
bool startsWithExrMagic(std::span<const std::uint8_t> bytes);

// At most this many channel values in a scanline (data window width x channels), or in a tile: the
// decompression buffers of 256 such lines of 4-byte values stay within 512 MiB (a 16384-wide RGBA
// map needs 65536).
inline constexpr std::uint64_t EXR_MAX_LINE_VALUES = std::uint64_t{1} << 17;
inline constexpr std::uint64_t EXR_MAX_CHANNELS = 64;

// Why the headers of the OpenEXR file in `bytes` cannot be read within the file and the bounds (an
// attribute's size negative or past the end, a name not terminated, the headers cut short; a data
// window empty or of more than `maxPixels` pixels, more than EXR_MAX_CHANNELS channels, a scanline or
// tile of more than EXR_MAX_LINE_VALUES values), or nothing when they can.
std::optional<std::string> exrHeaderProblem(std::span<const std::uint8_t> bytes,
                                            std::uint64_t maxPixels = ~std::uint64_t{0});

} // namespace nacre::image
