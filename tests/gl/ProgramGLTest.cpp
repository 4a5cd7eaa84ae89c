// Guards: a shader that fails to compile gives an exception naming the file and the line (the
// #line mapping of ShaderSource), and every program of the engine compiles on this driver in its
// variant with every feature on.
#include "gl/Program.h"
#include "support/GlContext.h"

#include <fstream>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

class ProgramGLTest : public GlTest {};

TEST_F(ProgramGLTest, CompileErrorNamesFileAndLine) {
    const auto root = std::filesystem::path(NACRE_TEST_OUTPUT_DIR) / "program-test";
    std::filesystem::create_directories(root / "include");
    std::ofstream(root / "include" / "ok.glsl") << "float ok() { return 1.0; }\n";
    std::ofstream(root / "broken.frag") << "#include \"include/ok.glsl\"\nout vec4 color;\n"
                                        << "void main() { color = vec4(ok()) + undefinedThing; }\n";
    try {
        gl::Program::build(root, {{GL_FRAGMENT_SHADER, "broken.frag"}}, {});
        FAIL() << "a broken shader compiled";
    } catch (const gl::ShaderCompileError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("broken.frag:3"), std::string::npos) << message;
    }
    GlContext::get().debug().takeErrors(); // the failed compile may be reported as a debug message too
}

TEST_F(ProgramGLTest, EngineProgramsCompileWithAllFeatures) {
    const auto root = gl::defaultShaderRoot();
    const std::vector<gl::ShaderDefine> gbufferAll = {
        {"HAS_TANGENTS"},     {"HAS_UV0"},      {"HAS_UV1"},
        {"HAS_UV_TRANSFORM"}, {"HAS_COLOR0"},   {"BASECOLOR_MAP"},
        {"METALROUGH_MAP"},   {"NORMAL_MAP"},   {"OCCLUSION_MAP"},
        {"EMISSIVE_MAP"},     {"ALPHA_MASK"},   {"DOUBLE_SIDED"},
        {"WRITE_SPECULAR"},   {"SPECULAR_MAP"}, {"SPECULAR_COLOR_MAP"},
        {"WRITE_EMISSION"}};
    EXPECT_TRUE(gl::Program::build(
        root, {{GL_VERTEX_SHADER, "gbuffer.vert"}, {GL_FRAGMENT_SHADER, "gbuffer.frag"}}, gbufferAll));
    EXPECT_TRUE(gl::Program::build(
        root, {{GL_VERTEX_SHADER, "gbuffer.vert"}, {GL_FRAGMENT_SHADER, "gbuffer.frag"}}, {}));
    // The metallic-roughness map carried in the base color and normal maps' alpha
    // (MetallicRoughnessInAlpha.h).
    EXPECT_TRUE(gl::Program::build(
        root, {{GL_VERTEX_SHADER, "gbuffer.vert"}, {GL_FRAGMENT_SHADER, "gbuffer.frag"}},
        {{"HAS_TANGENTS"}, {"HAS_UV0"}, {"BASECOLOR_MAP"}, {"METALROUGH_IN_ALPHA"}, {"NORMAL_MAP"}}));
    EXPECT_TRUE(gl::Program::build(
        root, {{GL_VERTEX_SHADER, "screen_pass.vert"}, {GL_FRAGMENT_SHADER, "lighting.frag"}},
        {{"HAS_SPECULAR_TARGET"}, {"HAS_EMISSION_TARGET"}, {"OUTPUT_DISPLAY"}}));
    EXPECT_TRUE(gl::Program::build(
        root, {{GL_VERTEX_SHADER, "screen_pass.vert"}, {GL_FRAGMENT_SHADER, "lighting.frag"}}, {}));
    // The environment with the SH coefficients as flat inputs, and without (higher orders).
    EXPECT_TRUE(gl::Program::build(
        root, {{GL_VERTEX_SHADER, "screen_pass.vert"}, {GL_FRAGMENT_SHADER, "lighting.frag"}},
        {{"OUTPUT_DISPLAY"},
         {"HAS_ENVIRONMENT"},
         {"ENV_BACKGROUND"},
         {"SH_ORDER", "2"},
         {"SH_FLAT_INPUTS"}}));
    EXPECT_TRUE(gl::Program::build(
        root, {{GL_VERTEX_SHADER, "screen_pass.vert"}, {GL_FRAGMENT_SHADER, "lighting.frag"}},
        {{"HAS_ENVIRONMENT"}, {"ENV_SPECULAR_SH"}, {"SH_ORDER", "8"}}));
    EXPECT_TRUE(gl::Program::build(root,
                                   {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "aov.frag"}},
                                   {{"HAS_EMISSION_TARGET"}}));
}

} // namespace
} // namespace nacre::test
