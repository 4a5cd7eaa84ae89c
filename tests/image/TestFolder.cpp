#include "TestFolder.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <string>

namespace nacre::image::test {

std::filesystem::path freshTestFolder() {
    const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
    const std::string name = std::string(info->test_suite_name()) + "." + info->name();
    const std::filesystem::path folder = std::filesystem::path(NACRE_TEST_OUTPUT_DIR) / "image" / name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

std::vector<std::filesystem::path> folderEntries(const std::filesystem::path& folder) {
    std::vector<std::filesystem::path> entries;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) entries.push_back(entry.path());
    std::sort(entries.begin(), entries.end());
    return entries;
}

} // namespace nacre::image::test
