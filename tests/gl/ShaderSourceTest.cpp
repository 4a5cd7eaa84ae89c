// Guards the engine's #include handling: files are inlined once, defines come before the code, a
// missing include is an error naming the file.
#include "gl/ShaderSource.h"

#include <fstream>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

// One folder per test: ctest runs the tests of this binary in parallel processes, which rewrote (and
// truncated) each other's files when they shared one.
std::filesystem::path makeRoot() {
    const auto root = std::filesystem::path(NACRE_TEST_OUTPUT_DIR) / "shader-source-test" /
                      ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::create_directories(root / "include");
    std::ofstream(root / "include" / "a.glsl") << "float a() { return 1.0; }\n";
    std::ofstream(root / "include" / "b.glsl") << "#include \"include/a.glsl\"\nfloat b() { return a(); }\n";
    std::ofstream(root / "main.frag")
        << "#include \"include/a.glsl\"\n#include \"include/b.glsl\"\nvoid main() {}\n";
    std::ofstream(root / "missing.frag") << "#include \"include/nothere.glsl\"\n";
    return root;
}

TEST(ShaderSourceTest, IncludesOnceWithDefinesFirst) {
    const auto root = makeRoot();
    const auto source = gl::assembleShader(root, "main.frag", {{"FEATURE_X"}});
    EXPECT_EQ(source.text.rfind("#version 450 core\n", 0), 0u);
    const auto define = source.text.find("#define FEATURE_X 1");
    const auto first = source.text.find("float a()");
    ASSERT_NE(define, std::string::npos);
    ASSERT_NE(first, std::string::npos);
    EXPECT_LT(define, first);
    EXPECT_EQ(source.text.find("float a()", first + 1), std::string::npos) << "a.glsl inlined twice";
    EXPECT_NE(source.text.find("float b()"), std::string::npos);
    EXPECT_EQ(source.files.size(), 3u);
}

TEST(ShaderSourceTest, MissingIncludeNamesTheFile) {
    const auto root = makeRoot();
    try {
        gl::assembleShader(root, "missing.frag", {});
        FAIL() << "missing include accepted";
    } catch (const gl::ShaderSourceError& error) {
        EXPECT_NE(std::string(error.what()).find("nothere.glsl"), std::string::npos) << error.what();
    }
}

TEST(ShaderSourceTest, CompilerLogPointsIntoTheRightFile) {
    const auto root = makeRoot();
    const auto source = gl::assembleShader(root, "main.frag", {});
    const std::string mapped = source.describeLocation("0:7(3): error: something");
    EXPECT_NE(mapped.find("main.frag:7"), std::string::npos) << mapped;
}

} // namespace
} // namespace nacre::test
