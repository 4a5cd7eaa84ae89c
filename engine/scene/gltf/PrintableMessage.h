#pragma once
// Messages that quote a file's bytes (names, uris, strings, what a parser saw) are printed to
// terminals and logs: a hostile or broken file must not put raw control characters or invalid UTF-8
// there, nor a megabyte of text. printableMessage keeps valid, printable UTF-8 as it is, writes every
// other byte as \xNN (a control character, a byte of an invalid or overlong sequence, an encoded
// surrogate), and cuts the text after `maxBytes` bytes at a character boundary, saying how much it cut.
// LoadContext applies it to every error and warning the loader makes.
#include <cstddef>
#include <string>
#include <string_view>

namespace nacre::scene::gltf {

inline constexpr std::size_t MAX_MESSAGE_BYTES = 2048;

std::string printableMessage(std::string_view text, std::size_t maxBytes = MAX_MESSAGE_BYTES);

} // namespace nacre::scene::gltf
