#include "PrintableMessage.h"

#include <cstdint>
#include <cstdio>

namespace nacre::scene::gltf {
namespace {

// The length of the valid UTF-8 sequence at `at` (RFC 3629: no overlong forms, no surrogates, nothing
// above U+10FFFF), 0 when the bytes there are not one.
std::size_t utf8SequenceLength(std::string_view text, std::size_t at) {
    const auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(text[i]); };
    const std::uint8_t lead = byte(at);
    std::size_t length = 0;
    std::uint32_t codePoint = 0;
    if (lead < 0x80) return 1;
    if (lead >= 0xC2 && lead <= 0xDF)
        length = 2, codePoint = lead & 0x1Fu;
    else if (lead >= 0xE0 && lead <= 0xEF)
        length = 3, codePoint = lead & 0x0Fu;
    else if (lead >= 0xF0 && lead <= 0xF4)
        length = 4, codePoint = lead & 0x07u;
    else
        return 0;
    if (at + length > text.size()) return 0;
    for (std::size_t i = 1; i < length; ++i) {
        if ((byte(at + i) & 0xC0u) != 0x80u) return 0;
        codePoint = (codePoint << 6) | (byte(at + i) & 0x3Fu);
    }
    if ((length == 3 && codePoint < 0x800) || (length == 4 && codePoint < 0x10000) || codePoint > 0x10FFFF ||
        (codePoint >= 0xD800 && codePoint <= 0xDFFF))
        return 0;
    return length;
}

} // namespace

std::string printableMessage(std::string_view text, std::size_t maxBytes) {
    std::string out;
    out.reserve(std::min(text.size(), maxBytes) + 16);
    std::size_t at = 0;
    while (at < text.size()) {
        if (out.size() >= maxBytes) {
            out += "... (" + std::to_string(text.size() - at) + " more bytes)";
            break;
        }
        const auto byte = static_cast<std::uint8_t>(text[at]);
        const std::size_t length = utf8SequenceLength(text, at);
        // Tabs stay; every other C0 control character, DEL and the C1 range written out.
        const bool control = byte < 0x20 ? byte != '\t' : byte == 0x7F;
        const bool c1 = length == 2 && byte == 0xC2 && static_cast<std::uint8_t>(text[at + 1]) < 0xA0;
        if (length == 0 || control || c1) {
            const std::size_t bytes = c1 ? 2 : 1;
            for (std::size_t i = 0; i < bytes; ++i) {
                char escaped[5];
                std::snprintf(escaped, sizeof escaped, "\\x%02X",
                              static_cast<unsigned>(static_cast<std::uint8_t>(text[at + i])));
                out += escaped;
            }
            at += bytes;
            continue;
        }
        out.append(text.substr(at, length));
        at += length;
    }
    return out;
}

} // namespace nacre::scene::gltf
