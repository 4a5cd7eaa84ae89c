#include "environment/PreprocessCache.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>

namespace nacre::environment {
namespace {
constexpr char MAGIC[8] = {'N', 'A', 'C', 'R', 'E', 'C', 'H', '1'};
}

std::string hexHash(std::uint64_t hash) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

PreprocessCache::PreprocessCache(std::filesystem::path folder) : folder_(std::move(folder)) {}

std::filesystem::path PreprocessCache::defaultFolder() {
    if (const char* dir = std::getenv("NACRE_CACHE_DIR"); dir && *dir) return dir;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
        return std::filesystem::path(xdg) / "nacre";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::filesystem::path(home) / ".cache" / "nacre";
    return std::filesystem::temp_directory_path() / "nacre-cache";
}

std::filesystem::path PreprocessCache::pathFor(const std::string& key) const {
    return folder_ / (key + ".bin");
}

std::optional<std::vector<std::uint8_t>> PreprocessCache::load(const std::string& key) const {
    std::ifstream in(pathFor(key), std::ios::binary);
    if (!in) return std::nullopt;
    char magic[8];
    std::uint64_t size = 0;
    if (!in.read(magic, 8) || std::memcmp(magic, MAGIC, 8) != 0) return std::nullopt;
    if (!in.read(reinterpret_cast<char*>(&size), sizeof size)) return std::nullopt;
    constexpr std::uint64_t MAX_ENTRY_BYTES = 1ull << 32;
    if (size > MAX_ENTRY_BYTES) return std::nullopt;
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
        return std::nullopt;
    if (in.peek() != std::char_traits<char>::eof()) return std::nullopt;
    return bytes;
}

bool PreprocessCache::store(const std::string& key, const std::vector<std::uint8_t>& bytes) const {
    std::error_code error;
    std::filesystem::create_directories(folder_, error);
    if (error) return false;
    const auto target = pathFor(key);
    const auto temporary = target.string() + ".tmp" + std::to_string(std::rand());
    {
        std::ofstream out(temporary, std::ios::binary);
        const std::uint64_t size = bytes.size();
        out.write(MAGIC, 8);
        out.write(reinterpret_cast<const char*>(&size), sizeof size);
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        if (!out) {
            std::filesystem::remove(temporary, error);
            return false;
        }
    }
    std::filesystem::rename(temporary, target, error);
    if (error) std::filesystem::remove(temporary, error);
    return !error;
}

} // namespace nacre::environment
