#include "MeshConverter.h"

#include <cmath>
#include <numeric>
#include <optional>

namespace nacre::scene::gltf {
namespace {

bool isDegenerate(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    return a == b || b == c || a == c;
}

template <typename Vec> std::vector<Vec> toVectors(const std::vector<float>& values, int components) {
    const auto count = values.size() / static_cast<std::size_t>(components);
    std::vector<Vec> vectors(count, Vec(0.0f));
    for (std::size_t i = 0; i < count; ++i)
        for (int c = 0; c < components && c < Vec::length(); ++c)
            vectors[i][c] = values[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)];
    return vectors;
}

// TEXCOORD_n, for n = 0, 1, ...: the set number, or -1 when `name` is not a TEXCOORD attribute.
int texCoordSet(const std::string& name) {
    constexpr std::string_view prefix = "TEXCOORD_";
    if (!name.starts_with(prefix) || name.size() == prefix.size() || name.size() > prefix.size() + 2)
        return -1;
    int set = 0;
    for (std::size_t i = prefix.size(); i < name.size(); ++i) {
        if (name[i] < '0' || name[i] > '9') return -1;
        set = set * 10 + (name[i] - '0');
    }
    return set;
}

// The indices of a non-indexed primitive (0, 1, ..., vertexCount - 1) when `indices` is empty: strips,
// fans and loops are converted through their index list.
std::vector<std::uint32_t> orSequential(std::vector<std::uint32_t> indices, std::size_t vertexCount) {
    if (indices.empty()) {
        indices.resize(vertexCount);
        std::iota(indices.begin(), indices.end(), 0u);
    }
    return indices;
}

// A list of `per`-vertex elements whose count is not a multiple of `per` loses its incomplete last one,
// with a warning. A non-indexed primitive keeps its vertices: the draw counts only whole elements.
void dropIncomplete(std::vector<std::uint32_t>& indices, std::size_t vertexCount, std::size_t per,
                    const char* what, const char* consequence, const std::string& where,
                    const LoadContext& context) {
    const std::size_t corners = indices.empty() ? vertexCount : indices.size();
    if (corners % per != 0)
        context.warn(std::string(what) + " of " + std::to_string(corners) +
                         " vertices is not a multiple of " + std::to_string(per) + ": " + consequence,
                     where);
    indices.resize(indices.size() - indices.size() % per);
}

// JOINTS_n / WEIGHTS_n for n = 0, 1 (glTF 2.0 §3.7.3.3), each vertex's weights normalized to sum 1
// over both sets. Sets beyond the second are left out with a warning (Nacre skins with 8 influences).
template <typename ReadAttribute>
void readSkinInfluences(const tinygltf::Primitive& source, const std::string& where,
                        ReadAttribute& readAttribute, Primitive& primitive, const LoadContext& context) {
    const std::size_t vertexCount = primitive.positions.size();
    for (std::size_t set = 0;; ++set) {
        const std::string joints = "JOINTS_" + std::to_string(set),
                          weights = "WEIGHTS_" + std::to_string(set);
        const bool hasJoints = source.attributes.count(joints) > 0,
                   hasWeights = source.attributes.count(weights) > 0;
        if (!hasJoints && !hasWeights) break;
        if (hasJoints != hasWeights)
            context.fail(joints + " and " + weights + " come together (§3.7.3.3)", where + ".attributes");
        if (set >= MAX_INFLUENCE_SETS) {
            context.warn(joints + " and later sets are left out: Nacre skins with up to " +
                             std::to_string(4 * MAX_INFLUENCE_SETS) + " influences a vertex",
                         where + ".attributes");
            break;
        }
        int components = 0;
        const auto jointValues = readAttribute(joints, {4}, &components);
        const auto weightValues = readAttribute(weights, {4}, &components);
        SkinInfluences influences;
        influences.joints.resize(vertexCount);
        influences.weights = toVectors<glm::vec4>(weightValues, 4);
        for (std::size_t v = 0; v < vertexCount; ++v)
            for (int i = 0; i < 4; ++i) {
                const float j = jointValues[v * 4 + static_cast<std::size_t>(i)];
                const float w = influences.weights[v][i];
                if (!(j >= 0.0f && j <= 65535.0f) || j != std::floor(j))
                    context.fail(joints + " value at vertex " + std::to_string(v) + " is not a joint index",
                                 where + ".attributes." + joints);
                if (!(w >= 0.0f) || !std::isfinite(w))
                    context.fail(weights + " value at vertex " + std::to_string(v) +
                                     " is negative or not finite",
                                 where + ".attributes." + weights);
                influences.joints[v][i] = static_cast<std::uint16_t>(j);
            }
        primitive.influences.push_back(std::move(influences));
    }
    if (primitive.influences.empty()) return;
    // §3.7.3.3: the weights MUST sum to 1. Exporters quantize them (to 8 or 16 bits), so every vertex is
    // normalized; a sum off by more than 8-bit quantization can explain, or a vertex with no weight at
    // all (given to its first joint), is reported once.
    constexpr double WEIGHT_SUM_TOLERANCE = 2.0 / 255.0; // four 8-bit weights, each off by half a step
    std::size_t offSum = 0, weightless = 0;
    for (std::size_t v = 0; v < vertexCount; ++v) {
        double sum = 0.0;
        for (const auto& set : primitive.influences)
            for (int i = 0; i < 4; ++i) sum += set.weights[v][i];
        if (sum <= 0.0) {
            primitive.influences[0].weights[v] = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
            ++weightless;
            continue;
        }
        if (std::abs(sum - 1.0) > WEIGHT_SUM_TOLERANCE) ++offSum;
        for (auto& set : primitive.influences) set.weights[v] = glm::vec4(glm::dvec4(set.weights[v]) / sum);
    }
    if (offSum > 0)
        context.warn("the skin weights of " + std::to_string(offSum) + " of " + std::to_string(vertexCount) +
                         " vertices do not sum to 1: normalized",
                     where + ".attributes.WEIGHTS_0");
    if (weightless > 0)
        context.warn(std::to_string(weightless) + " vertices have no skin weight: bound to their first joint",
                     where + ".attributes.WEIGHTS_0");
}

// Morph targets (§3.7.2.2): POSITION, NORMAL and TANGENT displacements. Other target attributes
// (TEXCOORD_n, COLOR_n) are left out with a warning; a non-finite displacement is an error.
void readMorphTargets(const tinygltf::Primitive& source, const std::string& where,
                      const AccessorReader& reader, std::size_t vertexCount, Primitive& primitive,
                      const LoadContext& context) {
    for (std::size_t t = 0; t < source.targets.size(); ++t) {
        MorphTarget target;
        for (const auto& [name, accessor] : source.targets[t]) {
            const std::string place = where + "." + at("targets", t) + "." + name;
            std::vector<glm::vec3>* out = name == "POSITION"  ? &target.positions
                                          : name == "NORMAL"  ? &target.normals
                                          : name == "TANGENT" ? &target.tangents
                                                              : nullptr;
            if (!out) {
                context.warn("morph target attribute " + name + " is not supported: left out", place);
                continue;
            }
            const auto values = reader.readFloats(accessor, {3}, place);
            if (values.size() != vertexCount * 3)
                context.fail(name + " has " + std::to_string(values.size() / 3) +
                                 " elements but POSITION has " + std::to_string(vertexCount),
                             place);
            for (std::size_t i = 0; i < values.size(); ++i)
                if (!std::isfinite(values[i]))
                    context.fail("displacement " + std::to_string(i / 3) + " is not finite", place);
            *out = toVectors<glm::vec3>(values, 3);
        }
        target.measure();
        primitive.targets.push_back(std::move(target));
    }
}

std::optional<Primitive> convertPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& source,
                                          const std::string& where, const AccessorReader& reader,
                                          LoadContext& context) {
    Primitive primitive;
    const auto position = source.attributes.find("POSITION");
    if (position == source.attributes.end())
        context.fail("primitive has no POSITION attribute", where + ".attributes");
    const std::string positionPlace = where + ".attributes.POSITION";
    primitive.positions = toVectors<glm::vec3>(reader.readFloats(position->second, {3}, positionPlace), 3);
    const std::size_t vertexCount = primitive.positions.size();
    // A NaN or infinite position has no place in space: the primitive is dropped (with a warning that
    // names the first such vertex), the rest of the scene is drawn (docs/numerics.md).
    for (std::size_t i = 0; i < vertexCount; ++i)
        if (!std::isfinite(primitive.positions[i].x) || !std::isfinite(primitive.positions[i].y) ||
            !std::isfinite(primitive.positions[i].z)) {
            std::size_t bad = 0;
            for (const auto& p : primitive.positions)
                bad += (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) ? 0 : 1;
            context.warn("POSITION " + std::to_string(i) + " is not finite (" + std::to_string(bad) + " of " +
                             std::to_string(vertexCount) + " vertices): primitive skipped",
                         positionPlace);
            return std::nullopt;
        }

    // Every attribute of a primitive has the same count (§3.7.2.1).
    auto readAttribute = [&](const std::string& name, std::initializer_list<int> components,
                             int* componentsOut) {
        const std::string place = where + ".attributes." + name;
        auto values = reader.readFloats(source.attributes.at(name), components, place, componentsOut);
        if (values.size() / static_cast<std::size_t>(*componentsOut) != vertexCount)
            context.fail(name + " has " +
                             std::to_string(values.size() / static_cast<std::size_t>(*componentsOut)) +
                             " elements but POSITION has " + std::to_string(vertexCount),
                         place);
        return values;
    };

    int components = 0;
    int highestTexCoordSet = -1;
    for (const auto& [name, accessorIndex] : source.attributes) {
        (void)accessorIndex;
        if (name == "NORMAL") {
            primitive.normals = toVectors<glm::vec3>(readAttribute(name, {3}, &components), 3);
        } else if (name == "TANGENT") {
            primitive.tangents = toVectors<glm::vec4>(readAttribute(name, {4}, &components), 4);
        } else if (name == "COLOR_0") {
            const auto values = readAttribute(name, {3, 4}, &components);
            primitive.colors = toVectors<glm::vec4>(values, components);
            if (components == 3)
                for (auto& color : primitive.colors) color.w = 1.0f; // RGB sources are opaque (Scene.h)
        } else if (const int set = texCoordSet(name); set >= 0) {
            highestTexCoordSet = std::max(highestTexCoordSet, set);
        }
    }
    // §3.7.2.1: TEXCOORD_n sets are numbered from 0 without gaps; a gap is filled with zeros and reported.
    primitive.texCoords.resize(static_cast<std::size_t>(highestTexCoordSet + 1));
    for (int set = 0; set <= highestTexCoordSet; ++set) {
        const std::string name = "TEXCOORD_" + std::to_string(set);
        if (source.attributes.count(name) == 0) {
            context.warn(name + " is missing although a higher set exists: zeros used",
                         where + ".attributes");
            primitive.texCoords[static_cast<std::size_t>(set)].assign(vertexCount, glm::vec2(0.0f));
            continue;
        }
        primitive.texCoords[static_cast<std::size_t>(set)] =
            toVectors<glm::vec2>(readAttribute(name, {2}, &components), 2);
    }

    readSkinInfluences(source, where, readAttribute, primitive, context);
    readMorphTargets(source, where, reader, vertexCount, primitive, context);

    std::vector<std::uint32_t> indices;
    if (source.indices >= 0) {
        indices = reader.readIndices(source.indices, where + ".indices");
        for (std::size_t i = 0; i < indices.size(); ++i)
            if (indices[i] >= vertexCount)
                context.fail("index value " + std::to_string(indices[i]) + " at position " +
                                 std::to_string(i) + " is >= the vertex count " + std::to_string(vertexCount),
                             where + ".indices");
    }

    const int mode = source.mode < 0 ? TINYGLTF_MODE_TRIANGLES : source.mode;
    if (mode == TINYGLTF_MODE_POINTS) {
        primitive.topology = Topology::Points;
    } else if (mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
               mode == TINYGLTF_MODE_LINE_STRIP) {
        primitive.topology = Topology::Lines;
        if (mode != TINYGLTF_MODE_LINE) {
            indices = lineStripToList(orSequential(std::move(indices), vertexCount),
                                      mode == TINYGLTF_MODE_LINE_LOOP);
        } else {
            dropIncomplete(indices, vertexCount, 2, "line list", "the last vertex is dropped", where,
                           context);
        }
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        indices = orSequential(std::move(indices), vertexCount);
        indices =
            mode == TINYGLTF_MODE_TRIANGLE_STRIP ? triangleStripToList(indices) : triangleFanToList(indices);
    } else {
        dropIncomplete(indices, vertexCount, 3, "triangle list", "the last incomplete triangle is dropped",
                       where, context);
    }

    // An empty index list means "non-indexed" in Scene.h, so a primitive left without elements must go.
    const bool usesIndexList =
        source.indices >= 0 ||
        (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_POINTS && mode != TINYGLTF_MODE_LINE);
    const std::size_t leastVertices = mode == TINYGLTF_MODE_POINTS ? 1 : mode == TINYGLTF_MODE_LINE ? 2 : 3;
    if ((usesIndexList && indices.empty()) || (!usesIndexList && vertexCount < leastVertices)) {
        context.warn(mode == TINYGLTF_MODE_POINTS            ? "primitive has no point: skipped"
                     : primitive.topology == Topology::Lines ? "primitive has no complete line: skipped"
                                                             : "primitive has no complete triangle: skipped",
                     where);
        return std::nullopt;
    }
    primitive.indices = std::move(indices);

    if (source.material >= 0 && static_cast<std::size_t>(source.material) >= model.materials.size())
        context.fail("material index " + std::to_string(source.material) + " out of range (" +
                         std::to_string(model.materials.size()) + " materials)",
                     where + ".material");
    primitive.material = primitive.defaultMaterial = source.material;
    if (const auto variants = source.extensions.find("KHR_materials_variants");
        variants != source.extensions.end()) {
        // {"mappings": [{"material": m, "variants": [v, ...]}, ...]}: indices checked against the file's.
        const std::string place = where + ".extensions.KHR_materials_variants";
        const tinygltf::Value& mappings = variants->second.Get("mappings");
        if (!mappings.IsArray()) context.fail("'mappings' is not an array", place);
        std::size_t variantCount = 0;
        if (const auto root = model.extensions.find("KHR_materials_variants"); root != model.extensions.end())
            if (root->second.Get("variants").IsArray())
                variantCount = root->second.Get("variants").ArrayLen();
        for (std::size_t m = 0; m < mappings.ArrayLen(); ++m) {
            const tinygltf::Value& mapping = mappings.Get(static_cast<int>(m));
            const std::string at = place + ".mappings[" + std::to_string(m) + "]";
            const tinygltf::Value& material = mapping.Get("material");
            const tinygltf::Value& list = mapping.Get("variants");
            if (!(material.IsInt() || material.IsNumber()) || !list.IsArray())
                context.fail("a mapping needs a 'material' index and a 'variants' array", at);
            const int materialIndex = material.GetNumberAsInt();
            if (materialIndex < 0 || static_cast<std::size_t>(materialIndex) >= model.materials.size())
                context.fail("material index " + std::to_string(materialIndex) + " out of range (" +
                                 std::to_string(model.materials.size()) + " materials)",
                             at + ".material");
            for (std::size_t v = 0; v < list.ArrayLen(); ++v) {
                const tinygltf::Value& variant = list.Get(static_cast<int>(v));
                const int variantIndex =
                    variant.IsInt() || variant.IsNumber() ? variant.GetNumberAsInt() : -1;
                if (variantIndex < 0 || static_cast<std::size_t>(variantIndex) >= variantCount)
                    context.fail("variant index " + std::to_string(variantIndex) + " out of range (" +
                                     std::to_string(variantCount) + " variants)",
                                 at + ".variants[" + std::to_string(v) + "]");
                primitive.variantMaterials.emplace_back(variantIndex, materialIndex);
            }
        }
    }

    primitive.boundsMin = primitive.boundsMax = primitive.positions.front();
    for (const auto& p : primitive.positions) {
        primitive.boundsMin = glm::min(primitive.boundsMin, p);
        primitive.boundsMax = glm::max(primitive.boundsMax, p);
    }
    return primitive;
}

} // namespace

std::vector<std::uint32_t> triangleStripToList(const std::vector<std::uint32_t>& strip) {
    std::vector<std::uint32_t> list;
    for (std::size_t i = 0; i + 2 < strip.size(); ++i) {
        // §3.7.2.1: p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}} keeps every triangle's winding.
        const std::uint32_t a = strip[i], b = strip[i + 1 + i % 2], c = strip[i + 2 - i % 2];
        if (isDegenerate(a, b, c)) continue;
        list.insert(list.end(), {a, b, c});
    }
    return list;
}

std::vector<std::uint32_t> lineStripToList(const std::vector<std::uint32_t>& strip, bool loop) {
    std::vector<std::uint32_t> list;
    // §3.7.2.1: line i joins vertices i and i + 1; a loop also joins the last to the first.
    for (std::size_t i = 0; i + 1 < strip.size(); ++i) list.insert(list.end(), {strip[i], strip[i + 1]});
    if (loop && strip.size() > 2) list.insert(list.end(), {strip.back(), strip.front()});
    return list;
}

std::vector<std::uint32_t> triangleFanToList(const std::vector<std::uint32_t>& fan) {
    std::vector<std::uint32_t> list;
    for (std::size_t i = 0; i + 2 < fan.size(); ++i) {
        // §3.7.2.1: p_i = {v_{i+1}, v_{i+2}, v_0}.
        const std::uint32_t a = fan[i + 1], b = fan[i + 2], c = fan[0];
        if (isDegenerate(a, b, c)) continue;
        list.insert(list.end(), {a, b, c});
    }
    return list;
}

Mesh convertMesh(const tinygltf::Model& model, std::size_t meshIndex, const AccessorReader& reader,
                 LoadContext& context) {
    const tinygltf::Mesh& source = model.meshes[meshIndex];
    Mesh mesh;
    mesh.name = source.name;
    for (std::size_t p = 0; p < source.primitives.size(); ++p) {
        const tinygltf::Primitive& primitive = source.primitives[p];
        const std::string where = at("meshes", meshIndex) + "." + at("primitives", p);
        const int mode = primitive.mode;
        if (mode > TINYGLTF_MODE_TRIANGLE_FAN || mode < -1)
            context.fail("unknown primitive mode " + std::to_string(mode), where + ".mode");
        // §3.7.2.2: every primitive of a mesh has the same number of targets.
        if (p > 0 && primitive.targets.size() != source.primitives[0].targets.size())
            context.fail("primitive has " + std::to_string(primitive.targets.size()) +
                             " morph targets, primitive 0 " +
                             std::to_string(source.primitives[0].targets.size()),
                         where + ".targets");
        if (auto converted = convertPrimitive(model, primitive, where, reader, context))
            mesh.primitives.push_back(std::move(*converted));
    }
    const std::size_t targets = source.primitives.empty() ? 0 : source.primitives[0].targets.size();
    if (!source.weights.empty() && source.weights.size() != targets)
        context.fail("mesh has " + std::to_string(source.weights.size()) + " weights for " +
                         std::to_string(targets) + " morph targets",
                     at("meshes", meshIndex) + ".weights");
    for (std::size_t w = 0; w < source.weights.size(); ++w)
        if (!std::isfinite(source.weights[w]))
            context.fail("morph weight is not finite", at("meshes", meshIndex) + "." + at("weights", w));
    mesh.weights = source.weights;
    mesh.weights.resize(targets, 0.0); // §3.7.2.2: absent weights are 0
    return mesh;
}

} // namespace nacre::scene::gltf
