// NACRE_materials_displacement applied on the CPU (geometry/Displacement.h) and NACRE_texture_procedural
// baking: analytic heights, bit-exact no-ops, closedness across seams, degenerate and huge input, the
// triangle limit, and what a scene without the extensions costs (nothing).
#include "geometry/Displacement.h"

#include "GeometryTestSupport.h"
#include "MeshTestSupport.h"
#include "geometry/Perlin.h"
#include "geometry/PrepareForRendering.h"
#include "scene/Gltf.h"

#include <cstring>
#include <map>
#include <random>
#include <sstream>
#include <tuple>

namespace nacre::test {
namespace {

constexpr int kGlRepeat = 0x2901;
constexpr int kGlClampToEdge = 0x812F;

// A scene holding one 8-bit image whose red channel is f(u, v) at the texel centres.
template <typename F> scene::Scene sceneWithHeightImage(int size, int wrap, F f) {
    scene::Scene scene;
    scene::Image image{"height", size, size,
                       std::vector<std::uint8_t>(static_cast<std::size_t>(size * size * 4), 255)};
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            image.rgba[static_cast<std::size_t>((j * size + i) * 4)] =
                static_cast<std::uint8_t>(std::lround(255.0 * f((i + 0.5) / size, (j + 0.5) / size)));
    scene.images.push_back(image);
    scene.samplers.push_back({0x2601, 0x2601, wrap, wrap});
    scene.textures.push_back({0, 0});
    return scene;
}

scene::Displacement
textureDisplacement(float factor, float offset, int levels,
                    scene::Displacement::Scheme scheme = scene::Displacement::Scheme::Loop) {
    scene::Displacement d;
    d.texture.texture = 0;
    d.factor = factor;
    d.offset = offset;
    d.subdivisions = levels;
    d.scheme = scheme;
    return d;
}

void expectAllFinite(const scene::Primitive& p) {
    for (const auto& q : p.positions)
        ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z));
    for (const auto& n : p.normals) expectUnitAndFinite(n);
    for (const auto& t : p.tangents)
        ASSERT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z) && std::isfinite(t.w));
}

TEST(Displacement, APlaneMatchesTheAnalyticHeightAtItsVerticesWithinTextureError) {
    // t(u, v) = 0.5 + 0.4 sin(2 pi u) cos(2 pi v), periodic: REPEAT reconstructs it everywhere.
    const auto f = [](double u, double v) {
        return 0.5 + 0.4 * std::sin(2 * std::numbers::pi * u) * std::cos(2 * std::numbers::pi * v);
    };
    const int size = 64;
    const scene::Scene scene = sceneWithHeightImage(size, kGlRepeat, f);
    // Texture error: 8-bit rounding (0.5/255) + bilinear reconstruction (h^2/8)(|t_uu| + |t_vv|),
    // h = 1/64, |t_uu|, |t_vv| <= 0.4 (2 pi)^2.
    const double texel = 1.0 / size;
    const double textureError =
        0.5 / 255.0 + texel * texel / 8.0 * 2.0 * 0.4 * 4.0 * std::numbers::pi * std::numbers::pi;
    const float factor = 0.3f, offset = -0.1f;
    for (auto scheme : {scene::Displacement::Scheme::Loop, scene::Displacement::Scheme::Linear}) {
        scene::Primitive plane = gridPlane(8);
        const auto report =
            geometry::displacePrimitive(plane, textureDisplacement(factor, offset, 3, scheme), scene, -1);
        EXPECT_TRUE(report.applied);
        EXPECT_EQ(plane.triangleCount(), 128u * 64u);
        double worst = 0.0;
        for (std::size_t v = 0; v < plane.vertexCount(); ++v) {
            const glm::vec2 uv = plane.texCoords[0][v];
            const double expected = factor * f(uv.x, uv.y) + offset;
            worst = std::max(worst, std::abs(plane.positions[v].y - expected));
            // Displaced along the plane's normal only: the vertex stays above its (u, v).
            EXPECT_NEAR(plane.positions[v].x, uv.x, 1e-6f);
            EXPECT_NEAR(plane.positions[v].z, uv.y, 1e-6f);
        }
        EXPECT_LE(worst, factor * textureError + 1e-6) << "bound " << factor * textureError;
        EXPECT_GT(worst, 0.0);
        expectAllFinite(plane);
    }
}

TEST(Displacement, ImageRowsRunDownFromUvZero) {
    // glTF UV (0, 0) is the image's top-left: a ramp bright at the top row gives height 1 at v = 0.
    const scene::Scene scene = sceneWithHeightImage(
        16, kGlClampToEdge, [](double u, double v) { return 0.25 * u + 0.75 * (1.0 - v); });
    const scene::Sampler& sampler = scene.samplers[0];
    EXPECT_NEAR(geometry::sampleRed(scene.images[0], sampler, {0.5, 0.5}), 0.25 * 0.5 + 0.75 * 0.5,
                1.0 / 255);
    // Linear between texel centres (bilinear reproduces a linear ramp up to 8-bit rounding).
    for (double u : {0.1, 0.37, 0.9})
        for (double v : {0.05, 0.5, 0.93})
            if (u > 0.5 / 16 && u < 1 - 0.5 / 16 && v > 0.5 / 16 && v < 1 - 0.5 / 16) {
                EXPECT_NEAR(geometry::sampleRed(scene.images[0], sampler, {u, v}),
                            0.25 * u + 0.75 * (1.0 - v), 1.0 / 255);
            }
    EXPECT_NEAR(geometry::sampleRed(scene.images[0], sampler, {-3.0, -2.0}),
                0.25 * 0.5 / 16 + 0.75 * (1 - 0.5 / 16), 1.0 / 255)
        << "CLAMP_TO_EDGE";
}

TEST(Displacement, FactorZeroLeavesTheMeshUnchangedToTheBit) {
    const scene::Scene scene = sceneWithHeightImage(4, kGlRepeat, [](double, double) { return 1.0; });
    // No levels, factor 0, offset 0: a no-op, the primitive untouched (not even re-indexed).
    scene::Primitive cube = splitCube();
    const scene::Primitive before = cube;
    EXPECT_FALSE(geometry::displacePrimitive(cube, textureDisplacement(0.0f, 0.0f, 0), scene, -1).applied);
    EXPECT_EQ(std::memcmp(cube.positions.data(), before.positions.data(),
                          before.positions.size() * sizeof(glm::vec3)),
              0);
    EXPECT_EQ(cube.normals, before.normals);
    EXPECT_EQ(cube.indices, before.indices);
    EXPECT_EQ(cube.texCoords, before.texCoords);
    // With levels, factor 0: exactly the subdivided positions.
    for (auto scheme : {scene::Displacement::Scheme::Loop, scene::Displacement::Scheme::Linear}) {
        scene::Primitive displaced = splitCube();
        geometry::displacePrimitive(displaced, textureDisplacement(0.0f, 0.0f, 2, scheme), scene, -1);
        const auto subdivided = geometry::subdivide(splitCube(),
                                                    scheme == scene::Displacement::Scheme::Loop
                                                        ? geometry::SubdivisionScheme::Loop
                                                        : geometry::SubdivisionScheme::Linear,
                                                    2);
        ASSERT_EQ(displaced.positions.size(), subdivided.primitive.positions.size());
        EXPECT_EQ(std::memcmp(displaced.positions.data(), subdivided.primitive.positions.data(),
                              displaced.positions.size() * sizeof(glm::vec3)),
                  0);
    }
}

TEST(Displacement, AClosedMeshStaysClosedAcrossUvSeamsAfterDisplacement) {
    scene::Scene scene;
    scene::Displacement d;
    d.procedural = scene::PerlinNoiseParams{3.0f, 4, 11}; // differs on both sides of every seam
    d.factor = 0.4f;
    d.offset = -0.2f;
    d.subdivisions = 3;
    for (auto normals : {scene::Displacement::Normals::Uniform, scene::Displacement::Normals::Angle,
                         scene::Displacement::Normals::Area}) {
        d.normals = normals;
        for (scene::Primitive mesh : {splitCube(), seamSphere(1.0f, 16, 8)}) {
            const std::size_t faces = mesh.triangleCount();
            const Topology before = topologyOf(mesh);
            ASSERT_TRUE(before.closed());
            geometry::displacePrimitive(mesh, d, scene, 0); // normal map on set 0: tangents regenerated
            EXPECT_EQ(mesh.triangleCount(), faces * 64);
            const Topology after = topologyOf(mesh);
            EXPECT_TRUE(after.closed())
                << "boundary " << after.boundaryEdges << ", non-manifold " << after.nonManifoldEdges;
            EXPECT_EQ(after.vertices - after.edges + mesh.triangleCount(), 2u) << "still a sphere";
            ASSERT_EQ(mesh.tangents.size(), mesh.vertexCount());
            expectAllFinite(mesh);
        }
    }
}

TEST(Displacement, SeamCopiesAFewUlpsApartAreWeldedToo) {
    // As exporters write a UV sphere: the u = 1 column from sin(2 pi), which is -2.4e-16, not 0.
    scene::Primitive sphere = seamSphere(1.0f, 16, 8);
    for (std::size_t v = 16; v < sphere.positions.size(); v += 17)
        sphere.positions[v].x = std::nextafter(std::nextafter(sphere.positions[v].x, 1.0f), 1.0f);
    scene::Displacement d;
    d.procedural = scene::PerlinNoiseParams{3.0f, 3, 2};
    d.factor = 0.3f;
    d.subdivisions = 2;
    geometry::displacePrimitive(sphere, d, scene::Scene{}, -1);
    EXPECT_TRUE(topologyOf(sphere).closed());
    // Exactly shared positions in the output, not merely close ones.
    std::map<std::tuple<float, float, float>, int> distinct;
    for (const auto& p : sphere.positions) distinct[{p.x, p.y, p.z}] = 1;
    EXPECT_EQ(distinct.size(), topologyOf(sphere).vertices);
}

TEST(Displacement, NormalsAreRecomputedWithTheChosenWeighting) {
    // A coarse bumpy sphere: the three weightings agree roughly but not exactly.
    scene::Scene scene;
    scene::Displacement d;
    d.procedural = scene::PerlinNoiseParams{2.0f, 3, 5};
    d.factor = 0.5f;
    d.subdivisions = 1;
    std::vector<std::vector<glm::vec3>> normals;
    for (auto weighting : {scene::Displacement::Normals::Uniform, scene::Displacement::Normals::Angle,
                           scene::Displacement::Normals::Area}) {
        d.normals = weighting;
        scene::Primitive sphere = seamSphere(1.0f, 12, 6);
        geometry::displacePrimitive(sphere, d, scene, -1);
        expectAllFinite(sphere);
        normals.push_back(sphere.normals);
    }
    double maxAngle = 0.0;
    for (std::size_t v = 0; v < normals[0].size(); ++v)
        for (int a = 0; a < 3; ++a) {
            maxAngle = std::max(maxAngle, std::acos(std::clamp<double>(
                                              glm::dot(normals[a][v], normals[(a + 1) % 3][v]), -1, 1)));
        }
    EXPECT_GT(maxAngle, 1e-3);
    EXPECT_LT(maxAngle, 0.5);
}

TEST(Displacement, DegenerateInputGivesFiniteOutputOrAClearMessage) {
    scene::Scene scene;
    scene::Primitive p;
    p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0},  {1, 1, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0},
                   {5, 5, 5}, {0, 0, 1}, {0, 0, -1}, {7, 7, 7}, {7, 7, 7}, {7, 7, 7}};
    p.indices = {0, 1, 2, 2, 1, 3, 4, 5, 6, 0, 1, 8, 1, 0, 9, 10, 11, 12, 2, 2, 3};
    p.texCoords = {std::vector<glm::vec2>(p.positions.size(), glm::vec2(0.3f))};
    scene::Displacement d;
    d.procedural = scene::PerlinNoiseParams{};
    d.subdivisions = 2;
    d.factor = 1.0f;
    const auto report = geometry::displacePrimitive(p, d, scene, 0);
    EXPECT_EQ(report.droppedTriangles, 2u);
    ASSERT_EQ(report.warnings.size(), 1u);
    EXPECT_NE(report.warnings[0].find("2 triangle(s) with coincident corners dropped"), std::string::npos);
    expectAllFinite(p);
    EXPECT_EQ(p.positions[7], glm::vec3(5, 5, 5)) << "isolated vertices are not displaced";
}

TEST(Displacement, HugeFactorsStayFinite) {
    scene::Scene scene;
    for (float factor : {1e6f, 1e30f, 3.0e38f, -3.0e38f}) {
        scene::Displacement d;
        d.procedural = scene::PerlinNoiseParams{4.0f, 2, 1};
        d.factor = factor;
        d.offset = factor;
        d.subdivisions = 1;
        scene::Primitive sphere = seamSphere(1.0f, 8, 4);
        geometry::displacePrimitive(sphere, d, scene, 0);
        expectAllFinite(sphere);
        for (const auto& q : sphere.positions)
            EXPECT_LE(glm::length(glm::dvec3(q)), 2.0 * geometry::kMaxDisplacement);
        EXPECT_TRUE(topologyOf(sphere).closed());
    }
}

TEST(Displacement, OverTheTriangleLimitIsRefusedBeforeAllocating) {
    scene::Scene scene;
    scene.sourcePath = "big.gltf";
    scene::Displacement d;
    d.procedural = scene::PerlinNoiseParams{};
    d.subdivisions = 12; // 12 triangles x 4^12 = 201 million; allocating would take tens of GB
    scene::Primitive cube = splitCube();
    try {
        geometry::displacePrimitive(cube, d, scene, -1);
        FAIL() << "no error";
    } catch (const scene::LoadError& error) {
        EXPECT_STREQ(error.what(),
                     "big.gltf: 12 subdivision level(s) of 12 triangles make 201,326,592 triangles, "
                     "over the limit of 20,000,000 (primitive; raise it with --max-triangles)");
    }
    EXPECT_EQ(cube.vertexCount(), 24u) << "untouched";

    // The scene-wide check counts every primitive, displaced or not, and names the largest.
    scene::Material material;
    material.displacement = d;
    material.displacement->subdivisions = 5; // 12 * 1024 = 12,288
    scene.materials.push_back(material);
    scene::Primitive displaced = splitCube();
    displaced.material = 0;
    scene.meshes.push_back({"m", {displaced, gridPlane(10)}, {}}); // + 200 plain triangles
    EXPECT_EQ(geometry::triangleCountAfterDisplacement(scene), 12'288u + 200u);
    EXPECT_NO_THROW(geometry::checkTriangleBudget(scene, 12'488));
    try {
        geometry::checkTriangleBudget(scene, 12'487);
        FAIL() << "no error";
    } catch (const scene::LoadError& error) {
        EXPECT_STREQ(error.what(),
                     "big.gltf: displacement would make 12,488 triangles, over the limit of 12,487 "
                     "(largest: meshes[0].primitives[0]: 12 triangles x 4^5 = 12,288, materials[0]; "
                     "raise the limit with --max-triangles)");
    }
    geometry::PreparationOptions options;
    options.maxTriangles = 1000;
    EXPECT_THROW(geometry::prepareForRendering(scene, options), scene::LoadError);
    EXPECT_EQ(scene.meshes[0].primitives[0].vertexCount(), 24u) << "refused before anything changed";
}

TEST(Displacement, ProgressIsQuietForFastPrimitives) {
    scene::Scene scene;
    scene::Displacement d;
    d.procedural = scene::PerlinNoiseParams{};
    d.subdivisions = 2;
    std::ostringstream progress;
    geometry::DisplacementOptions options;
    options.progress = &progress;
    scene::Primitive cube = splitCube();
    geometry::displacePrimitive(cube, d, scene, -1, options);
    EXPECT_EQ(progress.str(), "");
}

TEST(Displacement, AMaterialWithoutTheExtensionCostsNothing) {
    scene::Scene scene;
    scene.materials.push_back(scene::Material{});
    scene::Primitive cube = splitCube();
    cube.material = 0;
    scene.meshes.push_back({"m", {cube}, {}});
    const auto report = geometry::prepareForRendering(scene);
    EXPECT_EQ(report.displacedPrimitives, 0u);
    EXPECT_EQ(report.bakedTextures, 0u);
    EXPECT_TRUE(scene.images.empty());
    const scene::Primitive& after = scene.meshes[0].primitives[0];
    EXPECT_EQ(after.positions, cube.positions);
    EXPECT_EQ(after.indices, cube.indices);
    EXPECT_EQ(after.positions.capacity(), cube.positions.size()) << "not even a re-allocation";
}

TEST(Displacement, PrepareForRenderingDisplacesOnceAndRegeneratesTangents) {
    scene::Scene scene = sceneWithHeightImage(8, kGlRepeat, [](double u, double) { return u; });
    scene::Material material;
    material.displacement = textureDisplacement(0.1f, 0.0f, 2);
    material.normalTexture.texture = 0; // any texture: asks for tangents
    scene.materials.push_back(material);
    scene::Primitive cube = splitCube();
    cube.material = 0;
    scene.meshes.push_back({"m", {cube, splitCube()}, {}}); // the second has the default material
    const auto report = geometry::prepareForRendering(scene);
    EXPECT_EQ(report.displacedPrimitives, 1u);
    const scene::Primitive& displaced = scene.meshes[0].primitives[0];
    EXPECT_EQ(displaced.triangleCount(), 12u * 16u);
    EXPECT_EQ(displaced.tangents.size(), displaced.vertexCount());
    EXPECT_EQ(scene.meshes[0].primitives[1].triangleCount(), 12u);
    EXPECT_FALSE(scene.materials[0].displacement) << "consumed";
    geometry::prepareForRendering(scene);
    EXPECT_EQ(scene.meshes[0].primitives[0].triangleCount(), 12u * 16u) << "not subdivided twice";
}

TEST(ProceduralTexture, BakedTexelsHoldTheNoiseAtTheirCentres) {
    scene::Scene scene;
    scene::Material material;
    scene::ProceduralTexture color;
    color.noise = {4.0f, 4, 9};
    color.resolution = 32;
    color.low = {0.0f, 0.2f, 0.0f, 1.0f};
    color.high = {1.0f, 0.6f, 0.4f, 1.0f};
    scene::ProceduralTexture roughness = color;
    roughness.low = glm::vec4(0.2f);
    roughness.high = glm::vec4(0.9f);
    material.proceduralBaseColor = color;
    material.proceduralRoughness = roughness;
    scene.materials.push_back(material);
    EXPECT_EQ(geometry::bakeProceduralTextures(scene), 2u);
    ASSERT_EQ(scene.images.size(), 2u);
    EXPECT_EQ(scene.materials[0].baseColorTexture.texture, 0);
    EXPECT_EQ(scene.materials[0].metallicRoughnessTexture.texture, 1);
    const geometry::PerlinNoise noise(9);
    for (int j = 0; j < 32; j += 7)
        for (int i = 0; i < 32; i += 5) {
            const double t = noise.fractal({(i + 0.5) / 32, (j + 0.5) / 32}, 4.0, 4);
            const std::uint8_t* rgba = &scene.images[1].rgba[static_cast<std::size_t>((j * 32 + i) * 4)];
            EXPECT_NEAR(rgba[1] / 255.0, 0.2 + 0.7 * t, 0.5 / 255 + 1e-9);
            EXPECT_EQ(rgba[2], 255) << "metallic = metallicFactor";
            const double linearRed = t; // mix(0, 1, t)
            const double srgb =
                linearRed <= 0.0031308 ? 12.92 * linearRed : 1.055 * std::pow(linearRed, 1 / 2.4) - 0.055;
            EXPECT_NEAR(scene.images[0].rgba[static_cast<std::size_t>((j * 32 + i) * 4)] / 255.0, srgb,
                        0.5 / 255 + 1e-9);
        }
    EXPECT_FALSE(scene.materials[0].proceduralBaseColor) << "consumed";
    EXPECT_EQ(geometry::bakeProceduralTextures(scene), 0u);
}

TEST(ProceduralTexture, BakeErrorAgainstPerPixelEvaluation) {
    // What the bake costs against evaluating the noise per pixel: bilinear between texel centres plus
    // 8-bit rounding. Measured for the documented default (256^2) and frequency 4, 4 octaves.
    scene::Scene scene;
    scene::Material material;
    scene::ProceduralTexture roughness;
    roughness.noise = {4.0f, 4, 3};
    roughness.resolution = 256;
    material.proceduralRoughness = roughness;
    scene.materials.push_back(material);
    geometry::bakeProceduralTextures(scene);
    scene::Image green = scene.images[0];
    for (std::size_t i = 0; i < green.rgba.size(); i += 4) green.rgba[i] = green.rgba[i + 1]; // G into R
    const geometry::PerlinNoise noise(3);
    std::mt19937 random(1);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    double worst = 0.0, sum = 0.0;
    const int samples = 20000;
    for (int s = 0; s < samples; ++s) {
        const glm::dvec2 uv(uniform(random), uniform(random));
        const double error =
            std::abs(geometry::sampleRed(green, scene.samplers[0], uv) - noise.fractal(uv, 4.0, 4));
        worst = std::max(worst, error);
        sum += error;
    }
    std::cout << "bake 256^2, f 4, 4 octaves: max error " << worst << ", mean " << sum / samples << "\n";
    EXPECT_LT(worst, 3.0 / 255.0); // documented in docs/displacement.md
}

} // namespace
} // namespace nacre::test
