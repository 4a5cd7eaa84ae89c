// fuzz-environment's findings (scripts/fuzz.sh, docs/reliability.md), kept as the inputs that found
// them under tests/fuzz-cases/environment/ and replayed by the normal build: each map loads or is
// refused with an EnvironmentError, never anything else, and within the memory its texels need.
#include "environment/EnvironmentMap.h"

#include <algorithm>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <sys/resource.h>
#include <typeinfo>
#include <vector>

namespace nacre::environment {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> environmentCases() {
    std::vector<fs::path> files;
    const fs::path folder = fs::path(NACRE_SOURCE_DIR) / "tests" / "fuzz-cases" / "environment";
    if (fs::is_directory(folder))
        for (const auto& entry : fs::directory_iterator(folder))
            if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::uint64_t peakResidentBytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return std::uint64_t(usage.ru_maxrss) * 1024;
}

class EnvironmentFuzzRegression : public testing::TestWithParam<fs::path> {};

TEST_P(EnvironmentFuzzRegression, LoadsOrIsRefusedWithAnEnvironmentError) {
    // The findings made OpenEXR allocate 1.8 GB (a 5 KB file) and 396 MB (518 bytes): the load raises the
    // process's peak by far less. The rise is measured, not the peak itself: under scripts/sanitize.sh
    // AddressSanitizer's own memory puts the process above 128 MiB before anything is loaded.
    constexpr std::uint64_t PEAK_RISE_BOUND = std::uint64_t{64} << 20;
    const std::uint64_t before = peakResidentBytes();
    try {
        (void)loadEnvironmentMap(GetParam());
    } catch (const EnvironmentError&) {
    } catch (const std::exception& error) {
        ADD_FAILURE() << GetParam() << ": escaped as " << typeid(error).name() << ": " << error.what();
    }
    EXPECT_LT(peakResidentBytes() - before, PEAK_RISE_BOUND);
}

INSTANTIATE_TEST_SUITE_P(Findings, EnvironmentFuzzRegression, testing::ValuesIn(environmentCases()),
                         [](const testing::TestParamInfo<fs::path>& row) {
                             std::string name = row.param.stem().string();
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

TEST(EnvironmentFuzzRegression, HasCases) {
    EXPECT_FALSE(environmentCases().empty());
}

} // namespace
} // namespace nacre::environment
