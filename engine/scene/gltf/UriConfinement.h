#pragma once
// URI confinement: a model may only read files inside its own folder. Every external uri (buffers,
// images) is percent-decoded (RFC 3986 §2.1, as glTF 2.0 §2.8 "URIs" asks), normalized, and rejected
// when it is absolute, has a scheme other than data:, or climbs out with "..".
//
// The check runs twice: DocumentPrecheck applies it to each uri of the JSON (precise messages), and
// the FsCallbacks below apply it to every path tinygltf tries to open (nothing slips through).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <tiny_gltf.h>
#include <vector>

namespace nacre::scene::gltf {

std::string percentDecode(std::string_view uri);

bool isDataUri(std::string_view uri);

// Why an already percent-decoded relative reference may not be opened; nullopt when it is confined.
std::optional<std::string> confinementViolation(std::string_view decodedPath);

// The file system tinygltf sees: only regular files under `root`, never the working directory
// (tinygltf 2.7 also searches "." for a relative uri). Holds the violations met while loading.
class ConfinedFileSystem {
  public:
    explicit ConfinedFileSystem(std::filesystem::path modelFolder);

    tinygltf::FsCallbacks callbacks();
    const std::string& rootForTinygltf() const { return rootString_; }
    const std::vector<std::string>& violations() const { return violations_; }

  private:
    static bool fileExists(const std::string& path, void* self);
    static std::string expandFilePath(const std::string& path, void* self);
    static bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                              void* self);
    static bool writeWholeFile(std::string* err, const std::string& path, const std::vector<unsigned char>&,
                               void* self);

    // The absolute path `path` names when it is confined to the root; nullopt (violation recorded) otherwise.
    std::optional<std::filesystem::path> confine(const std::string& path);

    std::filesystem::path root_;          // absolute, lexically normal
    std::filesystem::path canonicalRoot_; // symbolic links resolved
    std::string rootString_;
    std::vector<std::string> violations_;
};

} // namespace nacre::scene::gltf
