// The GLSL half of nacre::shading: shaders/include/{brdf,lights,tonemap,normal_encoding,vectors,
// gbuffer_packing,clearcoat}.glsl.
//  1. They compile: a fragment shader calling every function is assembled as the engine's loader does
//     (engine/gl/ShaderSource.cpp: `#version 450 core`, NACRE_CONSTANT defined, `#include "..."` lines
//     replaced by the file, each file once) and glslangValidator checks it as OpenGL GLSL 4.50.
//  2. They are the C++ twins' text: every function defined in engine/shading/X.cpp is defined in the
//     matching .glsl with the identical body, and the .glsl defines no function the C++ lacks, so a fix
//     made on one side only fails here.

#include "gl/ShaderSource.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

const std::filesystem::path SOURCE_DIR = NACRE_SOURCE_DIR;
const std::filesystem::path SHADER_ROOT = SOURCE_DIR / "shaders";

std::string readFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    EXPECT_TRUE(in.good()) << "cannot open " << file;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Calls every function of the six include files.
constexpr const char* TEST_SHADER_BODY = R"(
layout(location = 0) in vec3 inNormal;
layout(location = 0) out vec4 outColor;
void main() {
    MaterialInputs m = MaterialInputs(vec3(1.0), 1.0, 0.5, dielectricF0FromIor(1.5, vec3(1.0)), 1.0);
    vec3 n = octDecode(octEncode(inNormal));
    vec3 c = brdfTimesCosine(m, n, vec3(0.0, 0.0, 1.0), normalize(vec3(0.3, 0.2, 1.0)));
    c *= inverseSquareAttenuation(2.0, 10.0) * classicAttenuation(2.0, vec3(1.0, 0.1, 0.01))
         * spotAttenuation(vec3(1.0), vec3(-1.0), 0.7, 0.9) * rangeWindow(1.0, 3.0);
    c += vec3(D_GGX(0.9, 0.1) * V_SmithGGXCorrelated(0.5, 0.5, 0.1)) * F_Schlick(vec3(0.04), vec3(1.0), 0.5)
         + diffuseLambert(vec3(0.5)) * alphaFromPerceptualRoughness(0.3) * maxOfComponents(c);
    CoatPoint coat = prepareCoatPoint(0.5, 0.3, n, vec3(0.0, 0.0, 1.0));
    c += coatedBrdfTimesCosineAt(prepareBrdfPoint(m, n, vec3(0.0, 0.0, 1.0)), coat, normalize(vec3(0.1, 0.2, 1.0)))
         + coatEnvironmentTimesBrdf(coat, vec3(1.0), vec2(0.9, 0.05))
         + vec3(coatTimesCosineAt(coat, vec3(0.0, 0.0, 1.0)) + clearcoatFresnel(0.5));
    BrdfPoint base = prepareBrdfPoint(m, n, vec3(0.0, 0.0, 1.0));
    SheenPoint sheen = prepareSheenPoint(vec3(0.5), 0.3, base, 0.4);
    c += sheenedBrdfTimesCosineAt(base, sheen, normalize(vec3(0.1, 0.2, 1.0)), 0.3)
         + sheenEnvironmentTimesBrdf(sheen, vec3(1.0)) + sheenTimesCosineAt(sheen, base, vec3(0.0, 0.0, 1.0))
         + vec3(D_Charlie(0.5, 0.2) * V_Sheen(0.5, 0.5, lambdaSheen(0.5, 0.2, 0.1), lambdaSheenNumericHelper(0.3, 0.2))
                + sheenBaseWeightAt(sheen, 0.2));
    AnisotropyPoint aniso = prepareAnisotropyPoint(vec3(1.0, 0.0, 0.0), 0.5, 0.3, base);
    c += anisotropicBrdfTimesCosineAt(base, aniso, normalize(vec3(0.1, 0.2, 1.0))) + anisotropicBentNormal(aniso, base, 0.3)
         + vec3(D_GGX_anisotropic(0.9, 0.1, 0.2, 0.3, 0.1));
    BrdfPoint filmed = iridescentBrdfPoint(base, m, 0.8, 1.3, 300.0);
    c += environmentTimesBrdfAt(filmed, vec3(0.5), vec3(1.0), vec2(0.9, 0.05)) + iridescenceFresnel(1.3, 0.5, 300.0, vec3(0.04))
         + iridescenceSensitivity(600.0, vec3(0.0));
    c = applyExposure(c, 1.0);
    c = tonemapPbrNeutral(c) + tonemapAces(c) + tonemapAcesExposureBoost(c) + acesRrtOdtFit(c);
    outColor = vec4(linearToSrgb(c) + srgbToLinear(c) + vec3(linearToSrgbChannel(c.x) + srgbToLinearChannel(c.y))
                    + vec3(octSignNotZero(c.xy), PI) + anyPerpendicular(n)
                    + unpackNormal(packNormal(n)) + unpackBaseColorOcclusion(packBaseColorOcclusion(c, 0.5)).xyz
                    + unpackUnorm4x16(packUnorm4x16(vec4(c, 1.0))).xyz + unpackHalf3(packHalf3(c))
                    + vec3(specularAntialiasedRoughness(0.3, geometricRoughnessKernel(c, n)
                                                        + normalMapRoughnessKernel(0.9, 1.0))), 1.0);
}
)";

TEST(GlslIncludesTest, CompileAsOpenGlGlsl450) {
    const std::filesystem::path outputDir = std::filesystem::path(NACRE_TEST_OUTPUT_DIR) / "shading";
    std::filesystem::create_directories(outputDir);
    // The includes resolved by the engine's own assembler (gl::assembleShader: `#version`, the
    // constants, each file once), exactly as a program's stage is.
    const std::filesystem::path body = outputDir / "all_includes_body.frag";
    {
        std::ofstream out(body);
        for (const char* include : {"brdf.glsl", "lights.glsl", "tonemap.glsl", "normal_encoding.glsl",
                                    "vectors.glsl", "gbuffer_packing.glsl", "clearcoat.glsl", "sheen.glsl",
                                    "anisotropy.glsl", "iridescence.glsl", "specular_aa.glsl"})
            out << "#include \"include/" << include << "\"\n";
        out << TEST_SHADER_BODY;
    }
    const std::string source =
        nacre::gl::assembleShader(SHADER_ROOT, std::filesystem::absolute(body), {}).text;

    const std::filesystem::path shader = outputDir / "all_includes.frag";
    const std::filesystem::path log = outputDir / "all_includes.log";
    std::ofstream(shader) << source;
    const std::string command = std::string("\"") + GLSLANG_VALIDATOR + "\" \"" + shader.string() +
                                "\" > \"" + log.string() + "\" 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << readFile(log) << "\nsource: " << shader;
}

// name -> "signature + body" of every function defined at column 0 ("type name(...) {" ... "}").
std::map<std::string, std::string> functionDefinitions(const std::filesystem::path& file) {
    static const std::regex definitionStart(
        R"(^(?:float|vec2|vec3|vec4|mat3|uint|uvec2|uvec4)\s+(\w+)\s*\(.*)");
    std::map<std::string, std::string> result;
    std::istringstream lines(readFile(file));
    std::string line;
    std::string name;
    std::string text;
    while (std::getline(lines, line)) {
        std::smatch match;
        if (name.empty() && std::regex_match(line, match, definitionStart)) {
            name = match[1].str();
            text.clear();
        }
        if (!name.empty()) {
            text += line + "\n";
            if (line == "}") {
                result[name] = text;
                name.clear();
            }
        }
    }
    return result;
}

TEST(GlslIncludesTest, GlslBodiesAreTheCppBodies) {
    const std::pair<std::vector<const char*>, const char*> twins[] = {
        {{"BrdfTerms.cpp", "Brdf.cpp"}, "brdf.glsl"},
        {{"Lights.cpp"}, "lights.glsl"},
        {{"Tonemap.cpp", "ColorSpace.cpp"}, "tonemap.glsl"},
        {{"NormalEncoding.cpp"}, "normal_encoding.glsl"},
        {{"GBufferPacking.cpp"}, "gbuffer_packing.glsl"},
        {{"Vectors.cpp"}, "vectors.glsl"},
        {{"Clearcoat.cpp"}, "clearcoat.glsl"},
        {{"Sheen.cpp"}, "sheen.glsl"},
        {{"Anisotropy.cpp"}, "anisotropy.glsl"},
        {{"Iridescence.cpp"}, "iridescence.glsl"},
        {{"SpecularAntialiasing.cpp"}, "specular_aa.glsl"},
    };
    for (const auto& [cppFiles, glslFile] : twins) {
        std::map<std::string, std::string> cpp;
        for (const char* file : cppFiles)
            cpp.merge(functionDefinitions(SOURCE_DIR / "engine" / "shading" / file));
        const std::map<std::string, std::string> glsl =
            functionDefinitions(SHADER_ROOT / "include" / glslFile);
        EXPECT_FALSE(cpp.empty()) << glslFile;
        for (const auto& [name, body] : cpp) {
            const auto found = glsl.find(name);
            ASSERT_NE(found, glsl.end()) << name << " is missing from " << glslFile;
            EXPECT_EQ(found->second, body) << name << " differs between C++ and " << glslFile;
        }
        for (const auto& [name, body] : glsl) EXPECT_TRUE(cpp.contains(name)) << name << " has no C++ twin";
    }
}

} // namespace
