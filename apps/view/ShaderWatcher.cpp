#include "view/ShaderWatcher.h"

#include <string>
#include <system_error>

namespace nacre::view {
namespace {

std::map<std::filesystem::path, std::filesystem::file_time_type>
shaderTimes(const std::filesystem::path& root) {
    std::map<std::filesystem::path, std::filesystem::file_time_type> times;
    std::error_code error;
    for (auto it = std::filesystem::recursive_directory_iterator(root, error);
         !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
        std::error_code timeError;
        if (it->is_regular_file(timeError)) times[it->path()] = it->last_write_time(timeError);
    }
    return times;
}

} // namespace

ShaderWatcher::ShaderWatcher(std::filesystem::path root)
    : root_(std::move(root)), times_(shaderTimes(root_)), lastPoll_(std::chrono::steady_clock::now()) {}

bool ShaderWatcher::poll() {
    const auto now = std::chrono::steady_clock::now();
    if (now - lastPoll_ < std::chrono::seconds(1)) return false;
    lastPoll_ = now;
    return changed();
}

bool ShaderWatcher::changed() {
    auto times = shaderTimes(root_);
    if (times == times_) return false;
    changedFiles_.clear();
    for (const auto& [file, time] : times)
        if (auto old = times_.find(file); old == times_.end() || old->second != time)
            changedFiles_.push_back(file);
    for (const auto& [file, time] : times_)
        if (!times.count(file)) changedFiles_.push_back(file);
    times_ = std::move(times);
    return true;
}

bool ShaderWatcher::environmentTouched() const {
    bool touched = false;
    for (const auto& file : changedFiles_) {
        const std::string name = file.filename().string();
        touched |= name.rfind("env_", 0) == 0 || file.parent_path().filename() == "include";
    }
    return touched;
}

} // namespace nacre::view
