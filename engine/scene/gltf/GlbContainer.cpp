#include "GlbContainer.h"

#include <cstring>

namespace nacre::scene::gltf {
namespace {

constexpr std::uint32_t kJsonChunk = 0x4E4F534A; // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;  // "BIN\0"
constexpr std::uint64_t kHeaderSize = 12;
constexpr std::uint64_t kChunkHeaderSize = 8;

// GLB is little endian (§4.4.2); read byte by byte so that the host order does not matter.
std::uint32_t readU32(std::span<const std::uint8_t> bytes, std::uint64_t offset) {
    return static_cast<std::uint32_t>(bytes[offset]) | static_cast<std::uint32_t>(bytes[offset + 1]) << 8 |
           static_cast<std::uint32_t>(bytes[offset + 2]) << 16 |
           static_cast<std::uint32_t>(bytes[offset + 3]) << 24;
}

void appendU32(std::vector<std::uint8_t>& bytes, std::uint64_t value) {
    for (int shift = 0; shift < 32; shift += 8) bytes.push_back(static_cast<std::uint8_t>(value >> shift));
}

} // namespace

std::vector<std::uint8_t> buildGlb(std::string_view json, std::span<const std::uint8_t> bin) {
    const std::uint64_t jsonLength = (json.size() + 3) / 4 * 4;
    const std::uint64_t total =
        kHeaderSize + kChunkHeaderSize + jsonLength + (bin.empty() ? 0 : kChunkHeaderSize + bin.size());
    std::vector<std::uint8_t> bytes;
    bytes.reserve(total);
    appendU32(bytes, kGlbMagic);
    appendU32(bytes, 2);
    appendU32(bytes, total);
    appendU32(bytes, jsonLength);
    appendU32(bytes, kJsonChunk);
    bytes.insert(bytes.end(), json.begin(), json.end());
    bytes.resize(bytes.size() + (jsonLength - json.size()), ' ');
    if (!bin.empty()) {
        appendU32(bytes, bin.size());
        appendU32(bytes, kBinChunk);
        bytes.insert(bytes.end(), bin.begin(), bin.end());
    }
    return bytes;
}

bool startsWithGlbMagic(std::span<const std::uint8_t> bytes) {
    return bytes.size() >= 4 && readU32(bytes, 0) == kGlbMagic;
}

GlbChunks parseGlbContainer(std::span<const std::uint8_t> bytes, const LoadContext& context) {
    const std::uint64_t fileSize = bytes.size();
    if (fileSize < kHeaderSize) context.fail("GLB file shorter than its 12-byte header", "GLB header");
    if (readU32(bytes, 0) != kGlbMagic)
        context.fail("not a GLB file: bad magic (expected \"glTF\")", "GLB header");
    const std::uint32_t version = readU32(bytes, 4);
    if (version != 2)
        context.fail("GLB container version " + std::to_string(version) + " is not 2", "GLB header");
    const std::uint64_t declaredLength = readU32(bytes, 8);
    if (declaredLength > fileSize)
        context.fail("GLB truncated: header says " + std::to_string(declaredLength) + " bytes, file has " +
                         std::to_string(fileSize),
                     "GLB header");

    GlbChunks chunks;
    bool sawJson = false;
    bool sawBin = false;
    std::uint64_t offset = kHeaderSize;
    for (int chunkIndex = 0; offset < declaredLength; ++chunkIndex) {
        const std::string where = "GLB chunk " + std::to_string(chunkIndex);
        if (offset + kChunkHeaderSize > declaredLength)
            context.fail("GLB truncated inside a chunk header", where);
        const std::uint64_t chunkLength = readU32(bytes, offset);
        const std::uint32_t chunkType = readU32(bytes, offset + 4);
        const std::uint64_t dataStart = offset + kChunkHeaderSize;
        if (dataStart + chunkLength > declaredLength)
            context.fail("GLB chunk truncated: it declares " + std::to_string(chunkLength) + " bytes, " +
                             std::to_string(declaredLength - dataStart) + " remain",
                         where);
        const auto data = bytes.subspan(dataStart, chunkLength);
        // §4.4.3: the first chunk MUST be JSON; at most one BIN chunk, second; others are ignored.
        if (chunkIndex == 0 && chunkType != kJsonChunk)
            context.fail("the first GLB chunk is not JSON", where);
        if (chunkType == kJsonChunk) {
            if (sawJson) context.fail("more than one JSON chunk", where);
            sawJson = true;
            chunks.json = std::string_view(reinterpret_cast<const char*>(data.data()), data.size());
        } else if (chunkType == kBinChunk) {
            if (sawBin || chunkIndex != 1) context.fail("the BIN chunk must be the second chunk", where);
            if (chunkLength % 4 != 0) context.fail("the BIN chunk length is not a multiple of 4", where);
            sawBin = true;
            chunks.bin = data;
        }
        offset = dataStart + chunkLength;
    }
    if (!sawJson) context.fail("GLB has no JSON chunk", "GLB header");
    if (chunks.json.empty()) context.fail("GLB JSON chunk is empty", "GLB chunk 0");
    return chunks;
}

} // namespace nacre::scene::gltf
