#include "geometry/Displacement.h"

#include "VertexMath.h"
#include "geometry/Normals.h"
#include "geometry/Perlin.h"
#include "geometry/Tangents.h"
#include "scene/Gltf.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>

namespace nacre::geometry {
namespace {

constexpr int kGlRepeat = 0x2901;
constexpr int kGlClampToEdge = 0x812F;
constexpr int kGlMirroredRepeat = 0x8370;
constexpr double kProgressAfterSeconds = 1.0; // quiet below: most loads take milliseconds

std::string grouped(std::uint64_t value) {
    const std::string digits = std::to_string(value);
    std::string out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

std::string place(std::size_t mesh, std::size_t primitive) {
    return "meshes[" + std::to_string(mesh) + "].primitives[" + std::to_string(primitive) + "]";
}

std::int64_t wrapTexel(std::int64_t i, std::int64_t size, int mode) {
    if (mode == kGlClampToEdge) return std::clamp<std::int64_t>(i, 0, size - 1);
    if (mode == kGlMirroredRepeat) {
        const std::int64_t period = 2 * size;
        std::int64_t m = i % period;
        if (m < 0) m += period;
        return m < size ? m : period - 1 - m;
    }
    std::int64_t m = i % size; // GL_REPEAT (and anything else: the loader only lets the three through)
    return m < 0 ? m + size : m;
}

bool isNoOp(const scene::Displacement& d) {
    return d.subdivisions == 0 && d.factor == 0.0f && d.offset == 0.0f;
}

NormalWeighting weightingOf(scene::Displacement::Normals normals) {
    switch (normals) {
    case scene::Displacement::Normals::Uniform:
        return NormalWeighting::Uniform;
    case scene::Displacement::Normals::Area:
        return NormalWeighting::Area;
    case scene::Displacement::Normals::Angle:
        break;
    }
    return NormalWeighting::Angle;
}

// computeSmoothNormals' votes (the course's "Normales" slide) on an already welded mesh: no position
// hashing, one normal per welded vertex. Zero-area faces do not vote; a vertex whose votes cancel
// takes its first face's normal; one without faces +Z.
std::vector<glm::dvec3> weldedNormals(const WeldedMesh& mesh, NormalWeighting weighting) {
    const std::size_t V = mesh.positions.size();
    std::vector<glm::dvec3> sums(V, glm::dvec3(0.0)), first(V, glm::dvec3(0.0));
    std::vector<double> magnitudes(V, 0.0);
    for (std::size_t f = 0; f < mesh.triangles.size() / 3; ++f) {
        const std::uint32_t* v = &mesh.triangles[3 * f];
        const glm::dvec3 p[3] = {mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]]};
        if (isZeroArea(p[0], p[1], p[2])) continue;
        const glm::dvec3 areaVector = glm::cross(p[1] - p[0], p[2] - p[0]);
        const glm::dvec3 unit = glm::normalize(areaVector);
        for (int k = 0; k < 3; ++k) {
            double weight = 1.0;
            if (weighting == NormalWeighting::Angle)
                weight = cornerAngle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
            const glm::dvec3 vote = weighting == NormalWeighting::Area ? areaVector : unit * weight;
            if (glm::dot(first[v[k]], first[v[k]]) == 0.0) first[v[k]] = unit;
            sums[v[k]] += vote;
            magnitudes[v[k]] += glm::length(vote);
        }
    }
    std::vector<glm::dvec3> normals(V, glm::dvec3(0.0, 0.0, 1.0));
    for (std::size_t v = 0; v < V; ++v) {
        const double length = glm::length(sums[v]);
        if (length > 1e-9 * magnitudes[v] && std::isfinite(length))
            normals[v] = sums[v] / length;
        else if (glm::dot(first[v], first[v]) > 0.0)
            normals[v] = first[v];
    }
    return normals;
}

class Progress {
  public:
    Progress(std::ostream* out, std::string where) : out_(out), where_(std::move(where)) {}
    void step(const std::string& what) {
        if (!out_) return;
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        if (seconds < kProgressAfterSeconds) return;
        std::ostringstream line;
        line.precision(1);
        line << std::fixed << "nacre: displacing " << where_ << ": " << what << " (" << seconds << " s)\n";
        *out_ << line.str() << std::flush;
    }

  private:
    std::ostream* out_;
    std::string where_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

} // namespace

double sampleRed(const scene::Image& image, const scene::Sampler& sampler, glm::dvec2 uv) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() <
            static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
        return 0.0;
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return 0.0;
    // Texel centres at (i + 0.5) / width; glTF's v runs down the image, as its rows are stored.
    const double x = uv.x * image.width - 0.5, y = uv.y * image.height - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y);
    if (std::abs(x0) > 1e15 || std::abs(y0) > 1e15) return 0.0; // beyond exact integers in double
    const double fx = x - x0, fy = y - y0;
    const auto texel = [&](double i, double j) {
        const std::int64_t column = wrapTexel(static_cast<std::int64_t>(i), image.width, sampler.wrapS);
        const std::int64_t row = wrapTexel(static_cast<std::int64_t>(j), image.height, sampler.wrapT);
        return image.rgba[static_cast<std::size_t>((row * image.width + column) * 4)] / 255.0;
    };
    const double top = texel(x0, y0) + fx * (texel(x0 + 1, y0) - texel(x0, y0));
    const double bottom = texel(x0, y0 + 1) + fx * (texel(x0 + 1, y0 + 1) - texel(x0, y0 + 1));
    return top + fy * (bottom - top);
}

double displacementHeight(const scene::Displacement& displacement, const scene::Scene& scene, glm::dvec2 uv) {
    double t = 0.0;
    if (displacement.procedural) {
        t = perlinValue(*displacement.procedural, uv);
    } else if (displacement.texture.present()) {
        const auto& ref = displacement.texture;
        if (ref.transform) uv = glm::dvec2(glm::dmat3(ref.transform->matrix()) * glm::dvec3(uv, 1.0));
        const auto textureIndex = static_cast<std::size_t>(ref.texture);
        if (textureIndex < scene.textures.size()) {
            const scene::Texture& texture = scene.textures[textureIndex];
            const scene::Sampler sampler =
                texture.sampler >= 0 && static_cast<std::size_t>(texture.sampler) < scene.samplers.size()
                    ? scene.samplers[static_cast<std::size_t>(texture.sampler)]
                    : scene::Sampler{};
            if (texture.image >= 0 && static_cast<std::size_t>(texture.image) < scene.images.size())
                t = sampleRed(scene.images[static_cast<std::size_t>(texture.image)], sampler, uv);
        }
    }
    return static_cast<double>(displacement.factor) * t + static_cast<double>(displacement.offset);
}

DisplacementReport displacePrimitive(scene::Primitive& primitive, const scene::Displacement& displacement,
                                     const scene::Scene& scene, int normalTexCoord,
                                     const DisplacementOptions& options) {
    DisplacementReport report;
    report.trianglesBefore = primitive.triangleCount();
    report.trianglesAfter = report.trianglesBefore;
    if (isNoOp(displacement)) return report; // costs nothing: not even a re-index

    // The limit first, from counts alone: nothing is allocated for a refused primitive.
    const std::uint64_t after = subdividedTriangleCount(primitive.triangleCount(), displacement.subdivisions);
    if (after > options.maxTriangles)
        throw scene::LoadError(scene.sourcePath + ": " + std::to_string(displacement.subdivisions) +
                               " subdivision level(s) of " + grouped(primitive.triangleCount()) +
                               " triangles make " + grouped(after) + " triangles, over the limit of " +
                               grouped(options.maxTriangles) + " (" + options.where +
                               "; raise it with --max-triangles)");

    Progress progress(options.progress, options.where);
    const bool hadTangents = !primitive.tangents.empty();
    SubdivisionResult result =
        subdivide(primitive,
                  displacement.scheme == scene::Displacement::Scheme::Loop ? SubdivisionScheme::Loop
                                                                           : SubdivisionScheme::Linear,
                  displacement.subdivisions, [&](int level, int levels, std::size_t triangles) {
                      progress.step("level " + std::to_string(level) + "/" + std::to_string(levels) + ", " +
                                    grouped(triangles) + " triangles");
                  });
    report.droppedTriangles = result.droppedTriangles;
    if (result.droppedTriangles > 0)
        report.warnings.push_back(std::to_string(result.droppedTriangles) +
                                  " triangle(s) with coincident corners dropped before subdivision (" +
                                  options.where + ")");
    scene::Primitive& out = result.primitive;
    WeldedMesh& welded = result.welded;
    const NormalWeighting weighting = weightingOf(displacement.normals);

    if (displacement.factor != 0.0f || displacement.offset != 0.0f) {
        const int set = displacement.texture.effectiveTexCoord();
        const bool hasSet = set >= 0 && static_cast<std::size_t>(set) < out.texCoords.size();
        const bool sourced = displacement.procedural || displacement.texture.present();
        if (!hasSet && sourced && displacement.factor != 0.0f)
            report.warnings.push_back("the height reads TEXCOORD_" + std::to_string(set) +
                                      ", which the primitive lacks: height = offset (" + options.where + ")");
        // One height per welded vertex, the mean over its corners' texture coordinates: both sides of a
        // UV seam move to the same place.
        std::vector<double> heights(welded.positions.size(), 0.0);
        std::vector<std::uint32_t> counts(welded.positions.size(), 0);
        std::vector<char> referenced(out.positions.size(), 0);
        for (const std::uint32_t v : out.indices) referenced[v] = 1;
        std::optional<PerlinNoise> noise;
        if (displacement.procedural) noise.emplace(displacement.procedural->seed);
        for (std::size_t v = 0; v < out.positions.size(); ++v) {
            if (!referenced[v]) continue; // isolated vertices stay where they are
            double h = displacement.offset;
            if (hasSet && sourced) {
                const glm::dvec2 uv(out.texCoords[static_cast<std::size_t>(set)][v]);
                h = noise ? displacement.factor * noise->fractal(uv, displacement.procedural->frequency,
                                                                 displacement.procedural->octaves) +
                                static_cast<double>(displacement.offset)
                          : displacementHeight(displacement, scene, uv);
            }
            heights[welded.weldOf[v]] += h;
            ++counts[welded.weldOf[v]];
        }
        progress.step("heights sampled at " + grouped(out.positions.size()) + " vertices");
        const std::vector<glm::dvec3> normals = weldedNormals(welded, weighting);
        progress.step("normals before displacement");
        for (std::size_t g = 0; g < welded.positions.size(); ++g) {
            if (counts[g] == 0) continue;
            double h = heights[g] / counts[g];
            if (!std::isfinite(h)) h = h > 0 ? kMaxDisplacement : -kMaxDisplacement; // inf; NaN cannot occur
            h = std::clamp(h, -kMaxDisplacement, kMaxDisplacement);
            glm::dvec3 p = welded.positions[g] + normals[g] * h;
            for (int i = 0; i < 3; ++i) p[i] = std::clamp(p[i], -kMaxDisplacement, kMaxDisplacement);
            welded.positions[g] = p;
        }
        for (std::size_t v = 0; v < out.positions.size(); ++v)
            out.positions[v] = glm::vec3(welded.positions[welded.weldOf[v]]);
        progress.step("displaced");
    }

    const std::vector<glm::dvec3> normals = weldedNormals(welded, weighting);
    out.normals.resize(out.positions.size());
    for (std::size_t v = 0; v < out.positions.size(); ++v)
        out.normals[v] = glm::vec3(normals[welded.weldOf[v]]);
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& p : out.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    if (!out.positions.empty()) {
        out.boundsMin = lo;
        out.boundsMax = hi;
    }
    // Tangents: regenerated on the normal map's UV set (or TEXCOORD_0 when the file had tangents and no
    // normal map); without that set the interpolated ones stay, and sanitizeVertexData re-orthogonalizes.
    const int tangentSet = normalTexCoord >= 0 ? normalTexCoord : hadTangents ? 0 : -1;
    if (tangentSet >= 0 && static_cast<std::size_t>(tangentSet) < out.texCoords.size())
        generateTangents(out, tangentSet);
    progress.step("normals and tangents, " + grouped(out.triangleCount()) + " triangles");

    report.applied = true;
    report.trianglesAfter = out.triangleCount();
    primitive = std::move(out);
    return report;
}

std::uint64_t triangleCountAfterDisplacement(const scene::Scene& scene) {
    std::uint64_t total = 0;
    for (const auto& mesh : scene.meshes)
        for (const auto& primitive : mesh.primitives) {
            std::uint64_t count = primitive.triangleCount();
            if (primitive.material >= 0 &&
                static_cast<std::size_t>(primitive.material) < scene.materials.size()) {
                const auto& displacement =
                    scene.materials[static_cast<std::size_t>(primitive.material)].displacement;
                if (displacement && !isNoOp(*displacement))
                    count = subdividedTriangleCount(count, displacement->subdivisions);
            }
            total = count > std::numeric_limits<std::uint64_t>::max() - total
                        ? std::numeric_limits<std::uint64_t>::max()
                        : total + count;
        }
    return total;
}

void checkTriangleBudget(const scene::Scene& scene, std::uint64_t maxTriangles) {
    const std::uint64_t total = triangleCountAfterDisplacement(scene);
    if (total <= maxTriangles) return;
    std::uint64_t largest = 0;
    std::string culprit;
    for (std::size_t m = 0; m < scene.meshes.size(); ++m)
        for (std::size_t p = 0; p < scene.meshes[m].primitives.size(); ++p) {
            const auto& primitive = scene.meshes[m].primitives[p];
            if (primitive.material < 0 ||
                static_cast<std::size_t>(primitive.material) >= scene.materials.size())
                continue;
            const auto& displacement =
                scene.materials[static_cast<std::size_t>(primitive.material)].displacement;
            if (!displacement || isNoOp(*displacement)) continue;
            const std::uint64_t count =
                subdividedTriangleCount(primitive.triangleCount(), displacement->subdivisions);
            if (count >= largest) {
                largest = count;
                culprit = place(m, p) + ": " + grouped(primitive.triangleCount()) + " triangles x 4^" +
                          std::to_string(displacement->subdivisions) + " = " + grouped(count) +
                          ", materials[" + std::to_string(primitive.material) + "]";
            }
        }
    throw scene::LoadError(scene.sourcePath + ": displacement would make " + grouped(total) +
                           " triangles, over the limit of " + grouped(maxTriangles) +
                           " (largest: " + culprit + "; raise the limit with --max-triangles)");
}

std::size_t bakeProceduralTextures(scene::Scene& scene) {
    std::size_t baked = 0;
    const auto toSrgb = [](double linear) {
        linear = std::clamp(linear, 0.0, 1.0);
        return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
    };
    const auto bake = [&](const scene::ProceduralTexture& source, bool color, const std::string& name) {
        const PerlinNoise noise(source.noise.seed);
        const int size = source.resolution;
        scene::Image image;
        image.name = name;
        image.width = size;
        image.height = size;
        image.rgba.resize(static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 4);
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const double t = noise.fractal({(i + 0.5) / size, (j + 0.5) / size}, source.noise.frequency,
                                               source.noise.octaves);
                const glm::dvec4 value = glm::mix(glm::dvec4(source.low), glm::dvec4(source.high), t);
                std::uint8_t* texel = &image.rgba[(static_cast<std::size_t>(j) * size + i) * 4];
                const auto byte = [](double v) {
                    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
                };
                if (color) {
                    texel[0] = byte(toSrgb(value.x));
                    texel[1] = byte(toSrgb(value.y));
                    texel[2] = byte(toSrgb(value.z));
                    texel[3] = byte(value.w);
                } else {
                    texel[0] = 255;
                    texel[1] = byte(value.x);
                    texel[2] = 255;
                    texel[3] = 255;
                }
            }
        scene.images.push_back(std::move(image));
        scene.samplers.push_back(scene::Sampler{0x2601, 0x2703, kGlRepeat, kGlRepeat});
        scene.textures.push_back(scene::Texture{static_cast<int>(scene.images.size() - 1),
                                                static_cast<int>(scene.samplers.size() - 1)});
        ++baked;
        scene::TextureRef ref;
        ref.texture = static_cast<int>(scene.textures.size() - 1);
        ref.texCoord = source.texCoord;
        return ref;
    };
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
        scene::Material& material = scene.materials[m];
        const std::string label = "materials[" + std::to_string(m) + "] NACRE_texture_procedural";
        // Consumed once baked, so that preparing a scene twice bakes once.
        if (material.proceduralBaseColor)
            material.baseColorTexture = bake(*material.proceduralBaseColor, true, label + ".baseColor");
        if (material.proceduralRoughness)
            material.metallicRoughnessTexture =
                bake(*material.proceduralRoughness, false, label + ".roughness");
        material.proceduralBaseColor.reset();
        material.proceduralRoughness.reset();
    }
    return baked;
}

} // namespace nacre::geometry
