#pragma once
// Every program variant a renderer has built, built on first use and kept: a variant is a program
// kind (its stages) and its defines; its name ("gbuffer+HAS_UV0+...") is what --json lists.

#include "gl/Program.h"
#include "render/FrameStats.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace nacre::render {

// "kind+DEFINE+NAME=value...", in the defines' order.
std::string variantName(const std::string& kind, const std::vector<gl::ShaderDefine>& defines);

class ProgramCache {
  public:
    explicit ProgramCache(std::filesystem::path shaderRoot) : shaderRoot_(std::move(shaderRoot)) {}

    // The variant, built now if it is new (gl::ShaderCompileError on a bad shader); named in
    // stats.variants once a frame.
    const gl::Program& get(const std::string& kind, const std::vector<gl::ShaderStage>& stages,
                           const std::vector<gl::ShaderDefine>& defines, FrameStats& stats);

  private:
    std::filesystem::path shaderRoot_;
    std::map<std::string, gl::Program> programs_;
};

} // namespace nacre::render
