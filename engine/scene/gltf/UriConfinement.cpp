#include "UriConfinement.h"

#include <cctype>
#include <fstream>
#include <system_error>

namespace nacre::scene::gltf {
namespace {

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// RFC 3986 §3.1: scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) followed by ':'.
bool hasScheme(std::string_view uri) {
    const auto colon = uri.find(':');
    if (colon == std::string_view::npos || colon == 0) return false;
    if (!std::isalpha(static_cast<unsigned char>(uri[0]))) return false;
    for (std::size_t i = 1; i < colon; ++i) {
        const auto c = static_cast<unsigned char>(uri[i]);
        if (!std::isalnum(c) && c != '+' && c != '-' && c != '.') return false;
    }
    return true;
}

bool isInside(const std::filesystem::path& candidate, const std::filesystem::path& root) {
    const auto relative = candidate.lexically_relative(root);
    return !relative.empty() && *relative.begin() != ".." && !relative.is_absolute();
}

} // namespace

std::string percentDecode(std::string_view uri) {
    std::string decoded;
    decoded.reserve(uri.size());
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size()) {
            const int high = hexValue(uri[i + 1]);
            const int low = hexValue(uri[i + 2]);
            if (high >= 0 && low >= 0) {
                decoded.push_back(static_cast<char>(high * 16 + low));
                i += 2;
                continue;
            }
        }
        decoded.push_back(uri[i]);
    }
    return decoded;
}

bool isDataUri(std::string_view uri) {
    return uri.starts_with("data:");
}

std::optional<std::string> confinementViolation(std::string_view decodedPath) {
    if (decodedPath.empty()) return "empty uri";
    if (decodedPath.find('\0') != std::string_view::npos) return "uri contains a NUL byte";
    if (hasScheme(decodedPath)) return "uri has a scheme (only data: and relative paths are allowed)";
    if (decodedPath.front() == '/' || decodedPath.front() == '\\') return "absolute path";
    // Backslashes are separators on Windows: normalize them too, so "..\\x" cannot escape there.
    std::string slashes(decodedPath);
    for (char& c : slashes)
        if (c == '\\') c = '/';
    const auto normal = std::filesystem::path(slashes).lexically_normal();
    if (normal.empty() || normal == ".") return "uri names the model's folder, not a file";
    if (*normal.begin() == "..") return "path escapes the model's folder";
    return std::nullopt;
}

ConfinedFileSystem::ConfinedFileSystem(std::filesystem::path modelFolder)
    : root_(std::filesystem::absolute(modelFolder).lexically_normal()) {
    if (!root_.has_filename() && root_.has_parent_path()) root_ = root_.parent_path(); // drop a trailing '/'
    std::error_code error;
    canonicalRoot_ = std::filesystem::weakly_canonical(root_, error);
    if (error) canonicalRoot_ = root_;
    rootString_ = root_.string();
}

tinygltf::FsCallbacks ConfinedFileSystem::callbacks() {
    return tinygltf::FsCallbacks{&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, this};
}

std::optional<std::filesystem::path> ConfinedFileSystem::confine(const std::string& path) {
    // tinygltf hands us JoinPath(baseDir, decodedUri): take the uri part back and check it. Paths that do
    // not start with the root come from its fallback search of "." and are simply not found.
    const std::string prefix = rootString_ + "/";
    if (!path.starts_with(prefix)) return std::nullopt;
    const std::string relative = path.substr(prefix.size());
    if (const auto violation = confinementViolation(relative)) {
        violations_.push_back("'" + relative + "': " + *violation);
        return std::nullopt;
    }
    const auto resolved = (root_ / relative).lexically_normal();
    // A symbolic link inside the folder must not lead outside it either.
    std::error_code error;
    const auto canonical = std::filesystem::weakly_canonical(resolved, error);
    if (!error && !isInside(canonical, canonicalRoot_)) {
        violations_.push_back("'" + relative +
                              "': resolves through a symbolic link outside the model's folder");
        return std::nullopt;
    }
    return resolved;
}

std::string ConfinedFileSystem::expandFilePath(const std::string& path, void* self) {
    // No "~" or environment expansion: the path is checked as written.
    const auto confined = static_cast<ConfinedFileSystem*>(self)->confine(path);
    return confined ? confined->string() : std::string();
}

bool ConfinedFileSystem::fileExists(const std::string& path, void* self) {
    if (path.empty()) return false;
    auto* fs = static_cast<ConfinedFileSystem*>(self);
    if (!isInside(std::filesystem::path(path).lexically_normal(), fs->root_)) return false;
    std::error_code error;
    return std::filesystem::is_regular_file(path, error);
}

bool ConfinedFileSystem::readWholeFile(std::vector<unsigned char>* out, std::string* err,
                                       const std::string& path, void* self) {
    auto* fs = static_cast<ConfinedFileSystem*>(self);
    if (path.empty() || !isInside(std::filesystem::path(path).lexically_normal(), fs->root_)) {
        if (err) *err += "refused to read outside the model's folder: " + path + "\n";
        return false;
    }
    std::ifstream stream(path, std::ios::binary);
    if (!stream) {
        if (err) *err += "cannot open " + path + "\n";
        return false;
    }
    std::error_code error;
    const auto size = std::filesystem::file_size(path, error);
    if (error) {
        if (err) *err += "cannot read " + path + ": " + error.message() + "\n";
        return false;
    }
    out->resize(static_cast<std::size_t>(size));
    stream.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(out->size()));
    if (!stream) {
        if (err) *err += "read error in " + path + "\n";
        return false;
    }
    return true;
}

bool ConfinedFileSystem::writeWholeFile(std::string* err, const std::string&,
                                        const std::vector<unsigned char>&, void*) {
    // The loader never writes; refuse rather than leave tinygltf's default (which writes anywhere).
    if (err) *err += "the Nacre loader does not write files\n";
    return false;
}

} // namespace nacre::scene::gltf
