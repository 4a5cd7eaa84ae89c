#pragma once
// Shader reload's change test: every file under the shader folder and its modification time,
// compared with the last scan. The viewer polls it at most once a second (the idle loop wakes up for
// it) and makes new shader objects when it says something changed (Viewer::reloadShaders).

#include <chrono>
#include <filesystem>
#include <map>
#include <vector>

namespace nacre::view {

class ShaderWatcher {
  public:
    explicit ShaderWatcher(std::filesystem::path root); // scans now: the files as they are count as unchanged

    // At most once a second: changed(); false in between.
    bool poll();
    // Scans again: true when a file was added, removed or modified since the last scan.
    bool changed();
    // Whether the last change touched an environment shader (env_*, or a file under include/).
    bool environmentTouched() const;
    const std::filesystem::path& root() const { return root_; }

  private:
    std::filesystem::path root_;
    std::map<std::filesystem::path, std::filesystem::file_time_type> times_;
    std::vector<std::filesystem::path> changedFiles_; // by the last changed()
    std::chrono::steady_clock::time_point lastPoll_;
};

} // namespace nacre::view
