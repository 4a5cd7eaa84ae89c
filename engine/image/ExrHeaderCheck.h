#pragma once
// A walk over an OpenEXR file's headers before OpenImageIO opens it: OpenEXR 3.1 allocates each
// attribute's value at the size the file declares, before reading it, so a 5 KB file declaring a
// 1.8 GB string attribute made the reader allocate 1.8 GB (found by fuzz-environment, 2026-12-17).
// This check refuses any attribute whose declared size runs past the end of the file, which is what
// OpenEXR would find out only after the allocation.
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

// Why the headers of the OpenEXR file in `bytes` cannot be read within the file (an attribute's size
// negative or past the end, a name not terminated, the headers cut short), or nothing when they can.
std::optional<std::string> exrHeaderProblem(std::span<const std::uint8_t> bytes);

} // namespace nacre::image
