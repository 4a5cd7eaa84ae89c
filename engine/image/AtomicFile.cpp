#include "image/AtomicFile.h"

#include "image/Image.h"

#include <atomic>
#include <random>
#include <string>
#include <system_error>

namespace nacre::image::detail {

namespace {

// Unique within the process (counter) and, with overwhelming probability, across processes writing
// into the same folder at once (random tag): parallel ctest runs write side by side.
std::string uniqueTag() {
    static std::atomic<unsigned> counter{0};
    static const unsigned processTag = std::random_device{}();
    return std::to_string(processTag) + "-" + std::to_string(counter.fetch_add(1));
}

} // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
    // Hidden (leading dot) so a half-written file is never mistaken for a result while it exists.
    const std::string name =
        "." + target_.stem().string() + ".tmp-" + uniqueTag() + target_.extension().string();
    temporary_ = target_.parent_path() / name;
}

AtomicFile::~AtomicFile() {
    if (!committed_) {
        std::error_code ignored; // best effort: the write already failed and is being reported
        std::filesystem::remove(temporary_, ignored);
    }
}

void AtomicFile::commit() {
    std::error_code error;
    std::filesystem::rename(temporary_, target_, error);
    if (error) {
        throw ImageError("cannot write " + target_.string() + ": rename from " + temporary_.string() +
                         " failed: " + error.message());
    }
    committed_ = true;
}

} // namespace nacre::image::detail
