#pragma once
// Private to nacre_image: the "write beside, then rename over" protocol that makes writes atomic.

#include <filesystem>

namespace nacre::image::detail {

// A temporary path in the target's folder (rename is only atomic within one file system). The name
// keeps the target's extension, so format detection by name still works on the temporary file.
// On destruction the temporary is removed unless commit() renamed it over the target.
class AtomicFile {
  public:
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::filesystem::path& temporaryPath() const { return temporary_; }
    const std::filesystem::path& targetPath() const { return target_; }

    // Renames the finished temporary over the target. Throws ImageError on failure (and the
    // destructor then removes the temporary).
    void commit();

  private:
    std::filesystem::path target_;
    std::filesystem::path temporary_;
    bool committed_ = false;
};

} // namespace nacre::image::detail
