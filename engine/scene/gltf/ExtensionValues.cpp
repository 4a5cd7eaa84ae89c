#include "ExtensionValues.h"

namespace nacre::scene::gltf {

const tinygltf::Value* findExtension(const tinygltf::ExtensionMap& extensions, const std::string& name,
                                     const LoadContext& context, const std::string& where) {
    const auto it = extensions.find(name);
    if (it == extensions.end()) return nullptr;
    if (!it->second.IsObject()) context.fail(name + " is not an object", where + ".extensions." + name);
    return &it->second;
}

std::optional<double> optionalNumber(const tinygltf::Value& object, const std::string& key,
                                     const LoadContext& context, const std::string& where) {
    if (!object.IsObject() || !object.Has(key)) return std::nullopt;
    const tinygltf::Value& value = object.Get(key);
    if (!value.IsNumber()) context.fail("'" + key + "' is not a number", where + "." + key);
    return value.GetNumberAsDouble();
}

std::optional<int> optionalInteger(const tinygltf::Value& object, const std::string& key,
                                   const LoadContext& context, const std::string& where) {
    if (!object.IsObject() || !object.Has(key)) return std::nullopt;
    const tinygltf::Value& value = object.Get(key);
    if (!value.IsInt()) context.fail("'" + key + "' is not an integer", where + "." + key);
    return value.GetNumberAsInt();
}

template <int N>
std::optional<glm::vec<N, double>> optionalVector(const tinygltf::Value& object, const std::string& key,
                                                  const LoadContext& context, const std::string& where) {
    if (!object.IsObject() || !object.Has(key)) return std::nullopt;
    const tinygltf::Value& value = object.Get(key);
    if (!value.IsArray() || value.ArrayLen() != static_cast<std::size_t>(N))
        context.fail("'" + key + "' is not an array of " + std::to_string(N) + " numbers", where + "." + key);
    glm::vec<N, double> result(0.0);
    for (int i = 0; i < N; ++i) {
        const tinygltf::Value& element = value.Get(i);
        if (!element.IsNumber())
            context.fail("'" + key + "' is not an array of " + std::to_string(N) + " numbers",
                         where + "." + key);
        result[i] = element.GetNumberAsDouble();
    }
    return result;
}

template <int N>
glm::vec<N, double> vectorOr(const std::vector<double>& values, glm::vec<N, double> fallback,
                             const LoadContext& context, const std::string& where) {
    if (values.empty()) return fallback;
    if (values.size() != static_cast<std::size_t>(N))
        context.fail("expected " + std::to_string(N) + " numbers, got " + std::to_string(values.size()),
                     where);
    glm::vec<N, double> result(0.0);
    for (int i = 0; i < N; ++i) result[i] = values[static_cast<std::size_t>(i)];
    return result;
}

template std::optional<glm::dvec2> optionalVector<2>(const tinygltf::Value&, const std::string&,
                                                     const LoadContext&, const std::string&);
template std::optional<glm::dvec3> optionalVector<3>(const tinygltf::Value&, const std::string&,
                                                     const LoadContext&, const std::string&);
template std::optional<glm::dvec4> optionalVector<4>(const tinygltf::Value&, const std::string&,
                                                     const LoadContext&, const std::string&);
template glm::dvec3 vectorOr<3>(const std::vector<double>&, glm::dvec3, const LoadContext&,
                                const std::string&);
template glm::dvec4 vectorOr<4>(const std::vector<double>&, glm::dvec4, const LoadContext&,
                                const std::string&);

} // namespace nacre::scene::gltf
