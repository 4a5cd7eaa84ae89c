// The fuzzers' findings (scripts/fuzz.sh, docs/reliability.md), each kept as the input that found it
// under tests/fuzz-cases/<target>/ and replayed here by the normal build, without clang or
// sanitizers: every case must load or be refused with the loader's own error (a LoadError for glTF
// and GLB, a std::runtime_error for an image), never escape with anything else. One test row a file;
// the case's name says what it found.
#include "scene/Gltf.h"
#include "scene/gltf/ImageDecoder.h"
#include "support/TestNames.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

namespace nacre::test {
namespace {

namespace fs = std::filesystem;

struct FuzzCase {
    std::string target; // the fuzz target that found it: gltf, glb, image
    fs::path file;
    std::string name;
};

fs::path casesFolder() {
    return fs::path(NACRE_SOURCE_DIR) / "tests" / "fuzz-cases";
}

std::vector<FuzzCase> fuzzCases() {
    std::vector<FuzzCase> cases;
    for (const char* target : {"gltf", "glb", "image"}) {
        const fs::path folder = casesFolder() / target;
        if (!fs::is_directory(folder)) continue;
        for (const auto& entry : fs::directory_iterator(folder))
            if (entry.is_regular_file())
                cases.push_back(
                    {target, entry.path(), std::string(target) + "_" + entry.path().stem().string()});
    }
    std::sort(cases.begin(), cases.end(),
              [](const FuzzCase& a, const FuzzCase& b) { return a.name < b.name; });
    return cases;
}

std::vector<std::uint8_t> readBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class FuzzRegression : public testing::TestWithParam<FuzzCase> {};

TEST_P(FuzzRegression, LoadsOrIsRefusedWithTheLoadersOwnError) {
    const FuzzCase& c = GetParam();
    try {
        if (c.target == "image") {
            const std::vector<std::uint8_t> bytes = readBytes(c.file);
            (void)scene::gltf::decodeImage(bytes);
        } else {
            // The loader picks the container by magic and the path by extension: the fuzzers wrote
            // .gltf and .glb files, so the case is loaded under the same extension.
            const fs::path folder = fs::path(NACRE_TEST_OUTPUT_DIR) / "scene" / "fuzz-cases";
            fs::create_directories(folder);
            const fs::path copy = folder / (c.file.stem().string() + "." + c.target);
            fs::copy_file(c.file, copy, fs::copy_options::overwrite_existing);
            (void)scene::loadGltf(copy);
        }
    } catch (const scene::LoadError&) {
        SUCCEED();
    } catch (const std::runtime_error& error) {
        if (c.target != "image")
            ADD_FAILURE() << c.file << ": escaped as " << typeid(error).name() << ": " << error.what();
    } catch (const std::exception& error) {
        ADD_FAILURE() << c.file << ": escaped as " << typeid(error).name() << ": " << error.what();
    }
}

INSTANTIATE_TEST_SUITE_P(Findings, FuzzRegression, testing::ValuesIn(fuzzCases()),
                         [](const testing::TestParamInfo<FuzzCase>& row) {
                             return testNameOf(row.param.name);
                         });

// The folder is where scripts/fuzz.sh's instructions put findings: a rename that left it empty would
// make the table above test nothing.
TEST(FuzzRegression, HasCases) {
    EXPECT_FALSE(fuzzCases().empty()) << casesFolder();
}

// The first finding (fuzz-gltf, 2026-12-17): a number past double's range ("1e3081") made
// nlohmann::json throw out_of_range, which the pre-check did not catch, so nacre-shot reported an
// internal error instead of exit 2. It is a LoadError naming the malformed JSON.
TEST(FuzzRegression, NumberOverflowIsMalformedJson) {
    const fs::path folder = fs::path(NACRE_TEST_OUTPUT_DIR) / "scene" / "fuzz-cases";
    fs::create_directories(folder);
    const fs::path file = folder / "overflow.gltf";
    std::ofstream(file) << R"({"asset": {"version": "2.0"}, "nodes": [{"translation": [1e3081, 0, 0]}]})";
    try {
        (void)scene::loadGltf(file);
        FAIL() << "loaded";
    } catch (const scene::LoadError& error) {
        EXPECT_NE(std::string(error.what()).find("malformed JSON"), std::string::npos) << error.what();
    }
}

} // namespace
} // namespace nacre::test
