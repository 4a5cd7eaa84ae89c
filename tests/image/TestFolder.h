#pragma once
// A fresh, empty folder per test under <build>/test-output/image/, so tests can look at exactly
// what a write left behind (and a failed run leaves its files there to inspect).

#include <filesystem>
#include <vector>

namespace nacre::image::test {

// <build>/test-output/image/<Suite>.<Test>, emptied on creation. Call from inside a TEST body.
std::filesystem::path freshTestFolder();

// Every entry of `folder` (hidden files included), sorted by name.
std::vector<std::filesystem::path> folderEntries(const std::filesystem::path& folder);

} // namespace nacre::image::test
