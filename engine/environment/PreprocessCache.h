#pragma once
// A cache of environment preprocessing results (SH coefficients, prefiltered cube maps), keyed by
// the map's content hash and every parameter that changes the result, so a second run with the same
// map and settings does no work again. Files live in $NACRE_CACHE_DIR, else $XDG_CACHE_HOME/nacre,
// else ~/.cache/nacre; each is written atomically (temporary, then rename) and carries its size, so a
// truncated or foreign file is a miss, never wrong data.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace nacre::environment {

class PreprocessCache {
  public:
    explicit PreprocessCache(std::filesystem::path folder);
    static std::filesystem::path defaultFolder();

    std::optional<std::vector<std::uint8_t>> load(const std::string& key) const;
    // Failures to write are not errors (the cache is an optimization); returns whether it was stored.
    bool store(const std::string& key, const std::vector<std::uint8_t>& bytes) const;
    const std::filesystem::path& folder() const { return folder_; }

  private:
    std::filesystem::path pathFor(const std::string& key) const;
    std::filesystem::path folder_;
};

std::string hexHash(std::uint64_t hash);

} // namespace nacre::environment
