#pragma once
// Typed reads from tinygltf::Value (the parsed JSON of extensions and extras), with a LoadError
// naming the place when a value has the wrong type.

#include "LoadContext.h"

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <tiny_gltf.h>

namespace nacre::scene::gltf {

// The extension's object in an ExtensionMap, or nullptr when absent (a non-object is an error).
const tinygltf::Value* findExtension(const tinygltf::ExtensionMap& extensions, const std::string& name,
                                     const LoadContext& context, const std::string& where);

std::optional<double> optionalNumber(const tinygltf::Value& object, const std::string& key,
                                     const LoadContext& context, const std::string& where);
std::optional<int> optionalInteger(const tinygltf::Value& object, const std::string& key,
                                   const LoadContext& context, const std::string& where);
// An array of exactly N numbers.
template <int N>
std::optional<glm::vec<N, double>> optionalVector(const tinygltf::Value& object, const std::string& key,
                                                  const LoadContext& context, const std::string& where);

// A std::vector<double> tinygltf filled from the JSON: empty means absent; otherwise exactly N numbers.
template <int N>
glm::vec<N, double> vectorOr(const std::vector<double>& values, glm::vec<N, double> fallback,
                             const LoadContext& context, const std::string& where);

} // namespace nacre::scene::gltf
