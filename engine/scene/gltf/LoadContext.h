#pragma once
// What every conversion step of the glTF loader shares: the file name for messages, and the warnings.

#include "PrintableMessage.h"
#include "scene/Gltf.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace nacre::scene::gltf {

class LoadContext {
  public:
    explicit LoadContext(std::string file) : file_(std::move(file)) {}

    const std::string& file() const { return file_; }

    // Every error reads "<file>: <what> (<where>)" so that a user can find the culprit in the JSON; it
    // may quote the file, so it is made printable (PrintableMessage.h).
    [[noreturn]] void fail(const std::string& what, const std::string& where) const {
        throw LoadError(printableMessage(file_ + ": " + what + " (" + where + ")"));
    }
    [[noreturn]] void fail(const std::string& what) const {
        throw LoadError(printableMessage(file_ + ": " + what));
    }

    // Warnings are collected even by conversions that otherwise only read the context.
    void warn(const std::string& what, const std::string& where) const {
        warnings_.push_back(printableMessage(what + " (" + where + ")"));
    }
    std::vector<std::string> takeWarnings() { return std::move(warnings_); }

  private:
    std::string file_;
    mutable std::vector<std::string> warnings_;
};

// "meshes[3]": the JSON path of an array element, as messages name places.
inline std::string at(std::string_view array, std::size_t index) {
    return std::string(array) + "[" + std::to_string(index) + "]";
}

} // namespace nacre::scene::gltf
