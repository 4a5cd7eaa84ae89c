#include "image/ExrHeaderCheck.h"

#include <algorithm>
#include <cstddef>
#include <cstring>

namespace nacre::image {
namespace {

constexpr std::uint8_t EXR_MAGIC[4] = {0x76, 0x2f, 0x31, 0x01};
constexpr std::uint32_t EXR_LONG_NAMES_FLAG = 1u << 10;
constexpr std::uint32_t EXR_MULTI_PART_FLAG = 1u << 12;
constexpr std::size_t EXR_SHORT_NAME_MAX = 31; // bytes before the terminating 0
constexpr std::size_t EXR_LONG_NAME_MAX = 255;
// A real file holds a few dozen attributes a header and a few parts; this bounds the walk.
constexpr std::size_t EXR_MAX_HEADERS = 4096;

class Cursor {
  public:
    explicit Cursor(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
    std::size_t at() const { return at_; }
    std::size_t left() const { return bytes_.size() - at_; }
    // A 0-terminated string of at most `max` bytes: its length, or nothing when it is not terminated.
    std::optional<std::size_t> name(std::size_t max) {
        for (std::size_t n = 0; n <= max && at_ + n < bytes_.size(); ++n)
            if (bytes_[at_ + n] == 0) {
                at_ += n + 1;
                return n;
            }
        return std::nullopt;
    }
    std::optional<std::int32_t> int32() {
        if (left() < 4) return std::nullopt;
        const std::uint32_t v = std::uint32_t(bytes_[at_]) | std::uint32_t(bytes_[at_ + 1]) << 8 |
                                std::uint32_t(bytes_[at_ + 2]) << 16 | std::uint32_t(bytes_[at_ + 3]) << 24;
        at_ += 4;
        std::int32_t s;
        std::memcpy(&s, &v, sizeof s);
        return s;
    }
    void skip(std::size_t n) { at_ += n; }

  private:
    std::span<const std::uint8_t> bytes_;
    std::size_t at_ = 0;
};

} // namespace

bool startsWithExrMagic(std::span<const std::uint8_t> bytes) {
    return bytes.size() >= 4 && std::memcmp(bytes.data(), EXR_MAGIC, 4) == 0;
}

std::optional<std::string> exrHeaderProblem(std::span<const std::uint8_t> bytes, std::uint64_t maxPixels) {
    if (!startsWithExrMagic(bytes)) return "not an OpenEXR file (no magic number)";
    Cursor cursor(bytes.subspan(4));
    const auto version = cursor.int32();
    if (!version) return "the file ends inside its version field";
    const std::uint32_t flags = static_cast<std::uint32_t>(*version);
    const std::size_t nameMax = (flags & EXR_LONG_NAMES_FLAG) ? EXR_LONG_NAME_MAX : EXR_SHORT_NAME_MAX;
    const bool multiPart = (flags & EXR_MULTI_PART_FLAG) != 0;
    const auto where = [&] { return " at byte " + std::to_string(cursor.at() + 4); };
    for (std::size_t header = 0; header < EXR_MAX_HEADERS; ++header) {
        bool empty = true;
        std::uint64_t width = 0, height = 0, channels = 0, tileValues = 0;
        for (;;) {
            const std::size_t nameAt = cursor.at();
            const auto name = cursor.name(nameMax);
            if (!name)
                return "an attribute name is not terminated within " + std::to_string(nameMax) + " bytes" +
                       where();
            if (*name == 0) break; // the end of this header
            empty = false;
            const std::string attribute(reinterpret_cast<const char*>(bytes.data() + 4 + nameAt), *name);
            const std::size_t typeAt = cursor.at();
            const auto typeLength = cursor.name(nameMax);
            if (!typeLength) return "an attribute type is not terminated" + where();
            const std::string type(reinterpret_cast<const char*>(bytes.data() + 4 + typeAt), *typeLength);
            const auto size = cursor.int32();
            if (!size) return "the file ends inside an attribute's size" + where();
            if (*size < 0 || static_cast<std::size_t>(*size) > cursor.left())
                return "an attribute declares " + std::to_string(*size) + " bytes with " +
                       std::to_string(cursor.left()) + " left in the file" + where();
            const auto value = bytes.subspan(4 + cursor.at(), static_cast<std::size_t>(*size));
            const auto int32At = [&](std::size_t i) {
                std::int32_t v;
                std::memcpy(&v, value.data() + 4 * i, 4);
                return static_cast<std::int64_t>(v);
            };
            if (attribute == "dataWindow" && type == "box2i" && value.size() == 16) {
                const std::int64_t w = int32At(2) - int32At(0) + 1, h = int32At(3) - int32At(1) + 1;
                if (w <= 0 || h <= 0) return "an empty data window" + where();
                width = static_cast<std::uint64_t>(w);
                height = static_cast<std::uint64_t>(h);
            } else if (attribute == "channels" && type == "chlist") {
                // Each channel: its name and a 0, then 16 bytes (type, pLinear, reserved, sampling).
                for (std::size_t at = 0; at < value.size() && value[at] != 0; ++channels) {
                    while (at < value.size() && value[at] != 0) ++at;
                    at += 1 + 16;
                }
            } else if (attribute == "tiles" && type == "tiledesc" && value.size() >= 8) {
                tileValues = static_cast<std::uint64_t>(static_cast<std::uint32_t>(int32At(0))) *
                             static_cast<std::uint64_t>(static_cast<std::uint32_t>(int32At(1)));
            }
            cursor.skip(static_cast<std::size_t>(*size));
        }
        const std::uint64_t perPixel = std::max<std::uint64_t>(channels, 1);
        if (width > 0 && height > maxPixels / width)
            return std::to_string(width) + "x" + std::to_string(height) + " pixels, over the limit of " +
                   std::to_string(maxPixels);
        if (channels > EXR_MAX_CHANNELS)
            return std::to_string(channels) + " channels, over the limit of " +
                   std::to_string(EXR_MAX_CHANNELS);
        if (width * perPixel > EXR_MAX_LINE_VALUES)
            return "a scanline of " + std::to_string(width) + " pixels x " + std::to_string(channels) +
                   " channels, over the limit of " + std::to_string(EXR_MAX_LINE_VALUES) + " values";
        if (tileValues > EXR_MAX_LINE_VALUES * 256 / perPixel)
            return "tiles of " + std::to_string(tileValues) + " pixels x " + std::to_string(channels) +
                   " channels, over the limit of " + std::to_string(EXR_MAX_LINE_VALUES * 256) + " values";
        // A single-part file has one header; a multi-part file ends its headers with an empty one.
        if (!multiPart || empty) return std::nullopt;
    }
    return "more than " + std::to_string(EXR_MAX_HEADERS) + " part headers";
}

} // namespace nacre::image
