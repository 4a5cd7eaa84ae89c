// nacre-shader-flatten ROOT OUT_DIR NAME VARIANT STAGE... [-D DEFINE...]
// Writes each stage of a program as the engine would compile it (version line, defines, includes
// resolved by gl::assembleShader) to OUT_DIR/NAME.VARIANT.<stage extension>, so that glslang
// validates exactly the text the engine compiles. Needs no GL context.
#include "gl/ShaderSource.h"

#include <fstream>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc < 6) {
        std::cerr << "usage: nacre-shader-flatten ROOT OUT_DIR NAME VARIANT STAGE... [-D DEFINE...]\n";
        return 2;
    }
    const std::filesystem::path root = argv[1], outDir = argv[2];
    const std::string name = argv[3], variant = argv[4];
    std::vector<std::string> stages;
    std::vector<nacre::gl::ShaderDefine> defines;
    for (int i = 5; i < argc; ++i) {
        const std::string argument = argv[i];
        if (argument == "-D" && i + 1 < argc)
            defines.push_back({argv[++i]});
        else
            stages.push_back(argument);
    }
    try {
        std::filesystem::create_directories(outDir);
        for (const auto& stage : stages) {
            const auto source = nacre::gl::assembleShader(root, stage, defines);
            const auto out =
                outDir / (name + "." + variant + std::filesystem::path(stage).extension().string());
            std::ofstream file(out, std::ios::binary);
            file << source.text;
            if (!file) throw std::runtime_error(out.string() + ": cannot write");
            std::cout << out.string() << "\n";
        }
    } catch (const std::exception& error) {
        std::cerr << "nacre-shader-flatten: " << error.what() << "\n";
        return 1;
    }
    return 0;
}
