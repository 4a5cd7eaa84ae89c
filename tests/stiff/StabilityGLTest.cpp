// Issue 8: the extreme case of every stage, each a scene built in code with an assertion (the suite is
// `ctest -L stability`; tests/stiff/CMakeLists.txt also points to the cases that live elsewhere).
// Every frame is checked for NaN and infinity in the radiance and in every G-buffer AOV; where a
// reference exists (the CPU twin of lighting.frag on the G-buffer's inputs, the same scene at the
// origin, a hand value) the error is held to a stated bound. docs/numerics.md lists the figures.
#include "StiffFrames.h"
#include "geometry/PrepareForRendering.h"
#include "gl/GL.h"
#include "gl/Objects.h"
#include "math/LookAt.h"
#include "math/Projection.h"
#include "shading/Shading.h"
#include "support/GlContext.h"
#include "support/Shapes.h"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <iostream>
#include <limits>

namespace nacre::test {
namespace {

constexpr double PI_D = 3.14159265358979323846;

// ---- Scenes built in code ---------------------------------------------------------------------------

scene::Primitive quadXZ(float half) { // y = 0, facing +Y
    scene::Primitive q;
    q.positions = {{-half, 0, -half}, {-half, 0, half}, {half, 0, half}, {half, 0, -half}};
    q.normals.assign(4, glm::vec3(0, 1, 0));
    q.texCoords = {{{0, 0}, {0, 1}, {1, 1}, {1, 0}}};
    q.indices = {0, 1, 2, 0, 2, 3};
    q.boundsMin = glm::vec3(-half, 0, -half);
    q.boundsMax = glm::vec3(half, 0, half);
    return q;
}

scene::Primitive quadXY(float half, float z) { // facing +Z
    scene::Primitive q;
    q.positions = {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
    q.normals.assign(4, glm::vec3(0, 0, 1));
    q.texCoords = {{{0, 1}, {1, 1}, {1, 0}, {0, 0}}};
    q.indices = {0, 1, 2, 0, 2, 3};
    q.boundsMin = glm::vec3(-half, -half, z);
    q.boundsMax = glm::vec3(half, half, z);
    return q;
}

scene::Material material(float base, float roughness, float metallic) {
    scene::Material m;
    m.baseColorFactor = glm::vec4(glm::vec3(base), 1.0f);
    m.roughnessFactor = roughness;
    m.metallicFactor = metallic;
    return m;
}

glm::dmat4 translation(const glm::dvec3& t) {
    glm::dmat4 m(1.0);
    m[3] = glm::dvec4(t, 1.0);
    return m;
}

// A camera node's world matrix from math::lookAt (the inverse of its view matrix), in double.
glm::dmat4 lookAtWorld(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up) {
    glm::dmat4 world = glm::inverse(glm::dmat4(math::lookAt(eye, target, up)));
    world[3] = glm::dvec4(glm::dvec3(eye), 1.0);
    return world;
}

struct Builder {
    scene::Scene scene;
    int root = -1; // when set, every node added is its child
    Builder() { scene.scenes.push_back({"scene", {}}); }
    int node(scene::Node n) {
        scene.nodes.push_back(std::move(n));
        const int index = static_cast<int>(scene.nodes.size() - 1);
        if (root >= 0)
            scene.nodes[static_cast<std::size_t>(root)].children.push_back(index);
        else
            scene.scenes[0].nodes.push_back(index);
        return index;
    }
    void setRoot(const glm::dmat4& local) {
        scene::Node n;
        n.name = "root";
        n.local = local;
        root = node(n);
    }
    void mesh(scene::Primitive primitive, const scene::Material& m,
              const glm::dmat4& world = glm::dmat4(1.0)) {
        scene.materials.push_back(m);
        primitive.material = static_cast<int>(scene.materials.size() - 1);
        scene.meshes.push_back({"mesh", {std::move(primitive)}, {}});
        scene::Node n;
        n.mesh = static_cast<int>(scene.meshes.size() - 1);
        n.local = world;
        node(n);
    }
    void light(scene::Light l, const glm::dmat4& world) {
        scene.lights.push_back(l);
        scene::Node n;
        n.light = static_cast<int>(scene.lights.size() - 1);
        n.local = world;
        node(n);
    }
    void sun(float lux, const glm::vec3& toSun) {
        scene::Light l;
        l.type = scene::Light::Type::Directional;
        l.intensity = lux;
        light(l, lookAtWorld(glm::vec3(0), -toSun,
                             std::abs(toSun.y) > 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
    }
    void point(float candela, const glm::vec3& at, std::optional<float> range = {}) {
        scene::Light l;
        l.type = scene::Light::Type::Point;
        l.intensity = candela;
        l.range = range;
        light(l, translation(glm::dvec3(at)));
    }
    void camera(const scene::Camera& c, const glm::dmat4& world) {
        scene.cameras.push_back(c);
        scene::Node n;
        n.camera = static_cast<int>(scene.cameras.size() - 1);
        n.local = world;
        node(n);
    }
    void perspective(float yfovDegrees, const glm::vec3& eye, const glm::vec3& target, float znear = 0.01f,
                     std::optional<float> zfar = {}, glm::vec3 up = glm::vec3(0, 1, 0)) {
        scene::Camera c;
        c.yfov = static_cast<float>(yfovDegrees * PI_D / 180.0);
        c.znear = znear;
        c.zfar = zfar;
        camera(c, lookAtWorld(eye, target, up));
    }
};

// The usual stage: a floor (albedo 0.5, roughness 0.6) and a ball of radius 0.5 resting on it.
void addStage(Builder& b, const scene::Material& ball = material(0.8f, 0.4f, 0.0f)) {
    b.mesh(quadXZ(4.0f), material(0.5f, 0.6f, 0.0f));
    b.mesh(uvSphere(0.5f, 64, 32), ball, translation({0.0, 0.5, 0.0}));
}

Frame render(scene::Scene scene, int width = 200, int height = 150) {
    geometry::prepareForRendering(scene); // flat normals, sanitized vectors, tangents: as nacre-shot does
    return renderScene(scene, width, height);
}

// NaN or infinity anywhere: the radiance and every G-buffer AOV (the issue's first assertion).
int nonFiniteValues(const Frame& f) {
    int bad = 0;
    for (const auto* image :
         {&f.radiance, &f.position, &f.normal, &f.albedo, &f.roughness, &f.metallic, &f.depth})
        for (float v : *image) bad += std::isfinite(v) ? 0 : 1;
    return bad;
}

int coveredPixels(const Frame& f) {
    int n = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) n += f.covered(x, y) ? 1 : 0;
    return n;
}

// Finite everywhere, and every covered pixel the CPU twin of the lighting loop within 1e-2.
TwinComparison expectFiniteAndTwin(const Frame& f, const std::string& name, double tolerance = 1e-2) {
    const TwinComparison t = compareWithCpuTwin(f, tolerance);
    std::cout << name << ": covered " << t.covered << ", lit " << t.lit
              << ", largest relative difference to the CPU twin " << t.maxRelative << " (" << t.worst
              << "), brightest " << t.maxMeasured << "\n";
    EXPECT_EQ(nonFiniteValues(f), 0) << name;
    EXPECT_EQ(t.nonFinite, 0) << name;
    EXPECT_EQ(t.negative, 0) << name;
    // A black hole is a lit pixel the GPU leaves at 0. Below 1e-6 (20 EV under white at exposure 0) it
    // is rounding, not a hole: a metal with F0 = 0 keeps only Schlick's (1 - v.h)^5, 6e-11 on the CPU
    // where llvmpipe's v.h rounds to 1 (MetallicBlackBaseColor).
    EXPECT_TRUE(t.blackHoles == 0 || t.blackHoleMaxExpected < 1e-6f)
        << name << ": " << t.blackHoles << " black holes, the CPU says up to " << t.blackHoleMaxExpected;
    EXPECT_EQ(t.outliers, 0) << name << ": worst " << t.worst;
    ::testing::Test::RecordProperty("max_relative_difference", std::to_string(t.maxRelative));
    return t;
}

class StabilityGLTest : public GlTest {};

// ---- Depth ------------------------------------------------------------------------------------------
// Near 1e-3, far 1e7; two parallel surfaces 1e-3 apart at distance 1000. The far one is drawn first,
// so the near one must win the depth test strictly: a tie (equal stored depths) leaves the far one.
constexpr float DEPTH_NEAR = 1e-3f, DEPTH_FAR = 1e7f, DEPTH_DISTANCE = 1000.0f, DEPTH_GAP = 1e-3f;

// "Before": the conventional depth mapping into the same DEPTH_COMPONENT32F buffer (near -> 0, far -> 1,
// GL_LESS, cleared to 1), drawn by a minimal program outside the renderer. Returns the fraction of
// pixels where the far surface shows.
double conventionalDepthFarFraction(bool zeroToOne) {
    const char* vs = R"(#version 450
uniform mat4 uProjection; uniform float uDistance; uniform float uHalf;
void main() {
    vec2 c = vec2((gl_VertexID & 1) == 0 ? -1.0 : 1.0, (gl_VertexID & 2) == 0 ? -1.0 : 1.0);
    gl_Position = uProjection * vec4(c * uHalf, -uDistance, 1.0);
})";
    const char* fs = R"(#version 450
uniform vec4 uColor; out vec4 color;
void main() { color = uColor; })";
    auto compile = [](GLenum type, const char* source) {
        const GLuint shader = glCreateShader(type);
        glShaderSource(shader, 1, &source, nullptr);
        glCompileShader(shader);
        GLint ok = 0;
        glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        EXPECT_EQ(ok, GL_TRUE);
        return shader;
    };
    const GLuint program = glCreateProgram();
    const GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
    glAttachShader(program, v);
    glAttachShader(program, f);
    glLinkProgram(program);
    glDeleteShader(v);
    glDeleteShader(f);
    constexpr int W = 64, H = 64;
    gl::Texture color = gl::Texture::create2D(GL_RGBA8, W, H);
    gl::Texture depth = gl::Texture::create2D(GL_DEPTH_COMPONENT32F, W, H);
    gl::Framebuffer fbo = gl::Framebuffer::create();
    glNamedFramebufferTexture(fbo.name(), GL_COLOR_ATTACHMENT0, color.name(), 0);
    glNamedFramebufferTexture(fbo.name(), GL_DEPTH_ATTACHMENT, depth.name(), 0);
    gl::VertexArray vao = gl::VertexArray::create();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.name());
    glViewport(0, 0, W, H);
    const float fovY = static_cast<float>(10.0 * PI_D / 180.0);
    glm::mat4 projection = math::perspectiveCourse(fovY, 1.0f, DEPTH_NEAR, DEPTH_FAR); // clip z in [-1, 1]
    if (zeroToOne) { // the same mapping into [0, 1] (D3D style): z' = (z + w) / 2
        glm::mat4 half(1.0f);
        half[2][2] = 0.5f;
        half[3][2] = 0.5f;
        projection = half * projection;
    }
    glClipControl(GL_LOWER_LEFT, zeroToOne ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    const float clearColor[4] = {0, 0, 0, 0}, clearDepth = 1.0f;
    glClearNamedFramebufferfv(fbo.name(), GL_COLOR, 0, clearColor);
    glClearNamedFramebufferfv(fbo.name(), GL_DEPTH, 0, &clearDepth);
    glUseProgram(program);
    glProgramUniformMatrix4fv(program, glGetUniformLocation(program, "uProjection"), 1, GL_FALSE,
                              &projection[0][0]);
    glProgramUniform1f(program, glGetUniformLocation(program, "uHalf"), 400.0f);
    glBindVertexArray(vao.name());
    for (const auto& [distance, red] :
         {std::pair{DEPTH_DISTANCE + DEPTH_GAP, 1.0f}, std::pair{DEPTH_DISTANCE, 0.0f}}) {
        glProgramUniform1f(program, glGetUniformLocation(program, "uDistance"), distance);
        glProgramUniform4f(program, glGetUniformLocation(program, "uColor"), red, 1.0f - red, 0.0f, 1.0f);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    std::vector<std::uint8_t> pixels(W * H * 4);
    glGetTextureImage(color.name(), 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(pixels.size()),
                      pixels.data());
    glDisable(GL_DEPTH_TEST);
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glUseProgram(0);
    glDeleteProgram(program);
    int far = 0;
    for (int i = 0; i < W * H; ++i) far += pixels[static_cast<std::size_t>(i) * 4] > 128 ? 1 : 0;
    return static_cast<double>(far) / (W * H);
}

TEST_F(StabilityGLTest, DepthConventionalFightsReversedZSeparates) {
    // The stored values, on the CPU: float32 of each scheme's window depth for the two distances.
    const double n = DEPTH_NEAR, f = DEPTH_FAR;
    auto conventional = [&](double d) { return static_cast<float>(f / (f - n) - f * n / ((f - n) * d)); };
    auto reversed = [&](double d) { return static_cast<float>(-n / (f - n) + f * n / ((f - n) * d)); };
    const double d1 = DEPTH_DISTANCE, d2 = DEPTH_DISTANCE + DEPTH_GAP;
    std::cout << "stored depth, conventional: " << conventional(d1) << " vs " << conventional(d2)
              << "; reversed: " << reversed(d1) << " vs " << reversed(d2) << " ("
              << (reversed(d1) - reversed(d2)) / (std::nextafter(reversed(d2), 1.0f) - reversed(d2))
              << " ulp apart)\n";
    EXPECT_EQ(conventional(d1), conventional(d2)) << "conventional float depth cannot tell them apart";
    EXPECT_GT(reversed(d1), reversed(d2)) << "reversed Z must";

    // Before: a real render with conventional depth, [-1, 1] (OpenGL) and [0, 1] (D3D) clip ranges.
    const double beforeGl = conventionalDepthFarFraction(false),
                 beforeD3d = conventionalDepthFarFraction(true);
    std::cout << "conventional depth: the far surface shows on " << beforeGl * 100 << " % ([-1, 1]) and "
              << beforeD3d * 100 << " % ([0, 1]) of the pixels\n";
    EXPECT_GT(beforeGl, 0.5);
    EXPECT_GT(beforeD3d, 0.5);

    // After: the engine (reversed Z, DEPTH_COMPONENT32F, GL_GREATER), far plane 1e7.
    Builder b;
    b.mesh(quadXY(400.0f, -(DEPTH_DISTANCE + DEPTH_GAP)), material(0.5f, 0.9f, 0.0f)); // drawn first
    b.mesh(quadXY(400.0f, -DEPTH_DISTANCE), material(0.5f, 0.2f, 0.0f));
    b.sun(3.0f, glm::normalize(glm::vec3(0.2f, 0.3f, 1.0f)));
    b.perspective(10.0f, glm::vec3(0), glm::vec3(0, 0, -1), DEPTH_NEAR, DEPTH_FAR);
    const Frame frame = render(b.scene, 64, 64);
    int farShows = 0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            ASSERT_TRUE(frame.covered(x, y));
            farShows += frame.rgb(frame.roughness, x, y).x > 0.5f ? 1 : 0;
        }
    std::cout << "reversed Z (the engine): the far surface shows on " << farShows << " of " << 64 * 64
              << " pixels\n";
    RecordProperty("conventional_far_fraction", std::to_string(beforeGl));
    RecordProperty("reversed_far_pixels", std::to_string(farShows));
    EXPECT_EQ(farShows, 0);
    expectFiniteAndTwin(frame, "depth");
}

// ---- Far from the origin ------------------------------------------------------------------------------
// The stage, its lights and its camera under a root node translated by 1e6 m in x, y and z (composed in
// double, made camera-relative before the cast to float) render the image they render at the origin.
TEST_F(StabilityGLTest, SceneTranslatedBy1e6RendersTheImageAtTheOrigin) {
    auto make = [](double offset) {
        Builder b;
        b.setRoot(translation(glm::dvec3(offset)));
        addStage(b);
        b.sun(2.0f, glm::normalize(glm::vec3(0.3f, 1.0f, 0.5f)));
        b.point(5.0f, glm::vec3(0.8f, 1.2f, 0.6f));
        b.perspective(40.0f, glm::vec3(0.3f, 1.2f, 3.0f), glm::vec3(0.0f, 0.4f, 0.0f));
        return render(b.scene);
    };
    const Frame origin = make(0.0), far = make(1e6);
    ASSERT_EQ(nonFiniteValues(far), 0);
    double worst = 0.0;
    int coverageDiffers = 0;
    for (int y = 0; y < origin.height; ++y)
        for (int x = 0; x < origin.width; ++x) {
            coverageDiffers += origin.covered(x, y) != far.covered(x, y) ? 1 : 0;
            const glm::vec3 a = origin.rgb(origin.radiance, x, y), c = far.rgb(far.radiance, x, y);
            const float scale = std::max({a.x, a.y, a.z, 1e-4f});
            for (int i = 0; i < 3; ++i)
                worst = std::max(worst, static_cast<double>(std::abs(a[i] - c[i]) / scale));
        }
    std::cout << "translated by 1e6: " << coverageDiffers
              << " pixels change coverage, largest relative radiance "
              << "difference " << worst << "\n";
    RecordProperty("max_relative_difference", std::to_string(worst));
    // Camera-relative in double: the GPU sees the same float inputs, up to the last bit of the
    // eye-relative translations (1e6 + 0.3 - 1e6 is exact in double).
    EXPECT_EQ(coverageDiffers, 0);
    EXPECT_LE(worst, 1e-4);
    expectFiniteAndTwin(origin, "far-from-origin (the origin frame)");
}

// ---- Scale --------------------------------------------------------------------------------------------
// A 1e-4 m object and a 1e5 m terrain, each framed by the camera nacre-shot makes for a scene without
// one (cameraFramingBounds): covered, finite, the CPU twin, and positions inside the object's bounds.
scene::Primitive terrain(float size, int cells) { // a height field facing +Z: z = 0.05 size sin sin
    scene::Primitive t;
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            const float u = static_cast<float>(i) / cells, v = static_cast<float>(j) / cells;
            const float z = 0.05f * size * std::sin(6.0f * u) * std::cos(5.0f * v);
            t.positions.push_back({(u - 0.5f) * size, (v - 0.5f) * size, z});
        }
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const auto a = static_cast<std::uint32_t>(j * (cells + 1) + i),
                       w = static_cast<std::uint32_t>(cells + 1);
            t.indices.insert(t.indices.end(), {a, a + 1, a + w + 1, a, a + w + 1, a + w});
        }
    t.boundsMin = t.boundsMax = t.positions[0];
    for (const auto& p : t.positions)
        t.boundsMin = glm::min(t.boundsMin, p), t.boundsMax = glm::max(t.boundsMax, p);
    return t; // no normals: flat ones are generated
}

TEST_F(StabilityGLTest, TinyObjectAndHugeTerrainEachFramedByItsCamera) {
    for (const auto& [name, size] : {std::pair{"object-1e-4-m", 1e-4f}, std::pair{"terrain-1e5-m", 1e5f}}) {
        Builder b;
        scene::Primitive shape = size < 1.0f ? uvSphere(0.5f * size, 64, 32) : terrain(size, 64);
        const glm::vec3 lo = shape.boundsMin, hi = shape.boundsMax;
        b.mesh(std::move(shape), material(0.7f, 0.5f, 0.0f));
        b.sun(1000.0f, glm::normalize(glm::vec3(0.4f, 0.5f, 1.0f)));
        const Frame frame = render(b.scene);
        const int covered = coveredPixels(frame);
        int outside = 0;
        for (int y = 0; y < frame.height; ++y)
            for (int x = 0; x < frame.width; ++x) {
                if (!frame.covered(x, y)) continue;
                const glm::vec3 p = frame.rgb(frame.position, x, y), slack(1e-3f * size);
                if (glm::any(glm::lessThan(p, lo - slack)) || glm::any(glm::greaterThan(p, hi + slack)))
                    ++outside;
            }
        std::cout << name << ": " << covered << " of " << frame.width * frame.height << " pixels covered, "
                  << outside << " positions outside the bounds\n";
        EXPECT_GT(covered, frame.width * frame.height / 5) << name;
        EXPECT_EQ(outside, 0) << name;
        const TwinComparison t = expectFiniteAndTwin(frame, name);
        EXPECT_GT(t.lit, covered / 2) << name;
    }
}

// ---- Lights -------------------------------------------------------------------------------------------
struct LightCase {
    const char* name;
    void (*add)(Builder&);
};
void PrintTo(const LightCase& c, std::ostream* out) {
    *out << c.name;
}
class StabilityLightGLTest : public GlTest, public ::testing::WithParamInterface<LightCase> {};

TEST_P(StabilityLightGLTest, FiniteAndTheCpuTwin) {
    Builder b;
    addStage(b);
    b.sun(0.5f, glm::normalize(glm::vec3(-0.3f, 1.0f, 0.4f))); // a fill, so that most pixels are lit
    GetParam().add(b);
    b.perspective(45.0f, glm::vec3(0.0f, 1.5f, 2.5f), glm::vec3(0.0f, 0.3f, 0.0f));
    const Frame frame = render(b.scene);
    const TwinComparison t = expectFiniteAndTwin(frame, GetParam().name);
    EXPECT_GT(t.covered, 20000);
}

INSTANTIATE_TEST_SUITE_P(
    Lights, StabilityLightGLTest,
    ::testing::Values(
        // Inside the closed ball: every outer facet faces away (N.L < 0), it adds exactly nothing.
        LightCase{"InsideASurface", [](Builder& b) { b.point(100.0f, glm::vec3(0.0f, 0.5f, 0.0f)); }},
        // 1e-6 m above the floor, in front of the ball: MIN_LIGHT_DISTANCE holds 1/d^2 at 1e4.
        LightCase{"Distance1e-6", [](Builder& b) { b.point(1.0f, glm::vec3(0.0f, 1e-6f, 1.0f)); }},
        LightCase{"Point1e9cd", [](Builder& b) { b.point(1e9f, glm::vec3(0.9f, 1.0f, 0.5f)); }},
        // inner = outer = 90 degrees: a hemisphere with a step at the horizon (MIN_SPOT_COS_DIFFERENCE).
        LightCase{"SpotInnerEqualsOuter90",
                  [](Builder& b) {
                      scene::Light spot;
                      spot.type = scene::Light::Type::Spot;
                      spot.intensity = 20.0f;
                      spot.innerConeAngle = spot.outerConeAngle = static_cast<float>(PI_D / 2);
                      b.light(spot, lookAtWorld(glm::vec3(0.8f, 1.2f, 0.8f), glm::vec3(0.8f, 0.0f, 0.8f),
                                                glm::vec3(0, 0, -1)));
                  }},
        // range 1e-7 m: the window is 0 beyond it, the light adds nothing (and no 0/0).
        LightCase{"RangeBelow1e-6", [](Builder& b) { b.point(1e6f, glm::vec3(0.0f, 1.2f, 0.8f), 1e-7f); }}),
    [](const ::testing::TestParamInfo<LightCase>& p) {
        std::string name = p.param.name;
        for (char& c : name)
            if (c == '-') c = '_';
        return name;
    });

// A 1e5 lux sun and a 0.01 cd candle 5 cm above the floor in one frame, with a mirror ball whose
// highlight (~1e9) is far beyond fp16: no Inf, and the candle's share of the floor under it is what it
// adds alone, to the fp32 rounding of the sum (the accumulation is fp32, written once to RGBA32F).
TEST_F(StabilityGLTest, SunAndCandleInOneFrame) {
    const glm::vec3 candle(0.0f, 0.05f, 1.2f);
    auto make = [&](bool sun, bool withCandle) {
        Builder b;
        addStage(b, material(0.9f, 0.0f, 1.0f));
        if (sun) b.sun(1e5f, glm::normalize(glm::vec3(0.0f, 0.6f, 1.0f)));
        if (withCandle) b.point(0.01f, candle);
        b.perspective(45.0f, glm::vec3(0.0f, 1.5f, 2.8f), glm::vec3(0.0f, 0.3f, 0.5f));
        return render(b.scene);
    };
    const Frame both = make(true, true), sun = make(true, false), alone = make(false, true);
    EXPECT_EQ(nonFiniteValues(both), 0);
    expectFiniteAndTwin(both, "sun-and-candle");
    EXPECT_GT(brightest(both).value, 65504.0f) << "the mirror's highlight must exceed fp16 and stay finite";
    // The floor pixels within 10 cm of the candle's foot: both - sun = candle alone, within 4 ulps of the
    // sum.
    int pixels = 0, off = 0;
    double worstUlps = 0.0, smallestShareUlps = INFINITY;
    for (int y = 0; y < both.height; ++y)
        for (int x = 0; x < both.width; ++x) {
            if (!both.covered(x, y)) continue;
            const glm::vec3 p = both.rgb(both.position, x, y);
            if (std::abs(p.y) > 1e-4f || glm::length(glm::vec2(p.x - candle.x, p.z - candle.z)) > 0.1f)
                continue;
            ++pixels;
            const float total = both.rgb(both.radiance, x, y).x;
            const float ulp = std::nextafter(total, INFINITY) - total;
            const float share = total - sun.rgb(sun.radiance, x, y).x;
            const float expected = alone.rgb(alone.radiance, x, y).x;
            const double ulps = std::abs(share - expected) / ulp;
            worstUlps = std::max(worstUlps, ulps);
            smallestShareUlps = std::min(smallestShareUlps, static_cast<double>(expected / ulp));
            if (!(ulps <= 4.0)) ++off;
        }
    std::cout << "sun-and-candle: " << pixels
              << " floor pixels near the candle; candle share = candle alone within " << worstUlps
              << " ulp of the sum; the smallest share is " << smallestShareUlps << " ulp\n";
    RecordProperty("worst_ulps", std::to_string(worstUlps));
    EXPECT_GT(pixels, 20);
    EXPECT_EQ(off, 0);
    EXPECT_GT(smallestShareUlps, 100.0) << "the candle must count: hundreds of ulps of the sunlit floor";
}

// ---- Materials ----------------------------------------------------------------------------------------
// (Roughness 0 and 1, metallic 0 and 1 against the CPU BRDF: MaterialExtremesGLTest.)
int addNormalMap(scene::Scene& scene, std::vector<std::uint8_t> rgba, int width) {
    scene::Image image;
    image.name = "normal map";
    image.width = width;
    image.height = static_cast<int>(rgba.size() / 4) / width;
    image.rgba = std::move(rgba);
    scene.images.push_back(std::move(image));
    scene.textures.push_back({static_cast<int>(scene.images.size() - 1), -1});
    return static_cast<int>(scene.textures.size() - 1);
}

struct MaterialCase {
    const char* name;
    void (*edit)(scene::Scene&, scene::Material&, scene::Primitive&);
    double coveredFraction; // of the opaque ball's coverage: 1 drawn, 0 discarded
};
void PrintTo(const MaterialCase& c, std::ostream* out) {
    *out << c.name;
}
class StabilityMaterialGLTest : public GlTest, public ::testing::WithParamInterface<MaterialCase> {};

Frame ballFrame(const MaterialCase* c) {
    Builder b;
    scene::Material m = material(0.8f, 0.5f, 0.0f);
    scene::Primitive ball = uvSphere(1.0f, 96, 48);
    if (c) c->edit(b.scene, m, ball);
    b.mesh(std::move(ball), m);
    b.sun(3.0f, glm::normalize(glm::vec3(0.4f, 0.6f, 1.0f)));
    b.point(4.0f, glm::vec3(-1.5f, 1.0f, 1.5f));
    b.perspective(45.0f, glm::vec3(0.0f, 0.0f, 3.5f), glm::vec3(0.0f));
    return render(b.scene);
}

TEST_P(StabilityMaterialGLTest, FiniteAndTheCpuTwin) {
    const MaterialCase& c = GetParam();
    static const int opaque = coveredPixels(ballFrame(nullptr));
    const Frame frame = ballFrame(&c);
    const int covered = coveredPixels(frame);
    EXPECT_EQ(covered, static_cast<int>(c.coveredFraction * opaque))
        << c.name << " covers " << covered << " of " << opaque;
    // The normals the G-buffer holds are unit vectors, whatever the map says.
    double worstLength = 0.0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x)
            if (frame.covered(x, y))
                worstLength =
                    std::max(worstLength, std::abs(glm::length(frame.rgb(frame.normal, x, y)) - 1.0));
    EXPECT_LT(worstLength, 1e-3) << c.name;
    expectFiniteAndTwin(frame, c.name);
}

INSTANTIATE_TEST_SUITE_P(
    Materials, StabilityMaterialGLTest,
    ::testing::Values(
        MaterialCase{"MetallicBlackBaseColor",
                     [](scene::Scene&, scene::Material& m, scene::Primitive&) {
                         m.baseColorFactor = glm::vec4(0, 0, 0, 1);
                         m.metallicFactor = 1.0f;
                     },
                     1.0},
        // Tangent-space (0, 0, -1): every mapped normal points into the surface (N.V < 0: MIN_N_DOT_V).
        MaterialCase{"NormalMapBelowTheSurface",
                     [](scene::Scene& s, scene::Material& m, scene::Primitive&) {
                         m.normalTexture.texture = addNormalMap(
                             s, {128, 128, 0, 255, 128, 128, 0, 255, 128, 128, 0, 255, 128, 128, 0, 255}, 2);
                     },
                     1.0},
        // A bumpy map scaled 100x: mapped xy 100x z, the normals lie almost in the tangent plane.
        MaterialCase{"NormalScale100",
                     [](scene::Scene& s, scene::Material& m, scene::Primitive&) {
                         m.normalTexture.texture = addNormalMap(
                             s,
                             {200, 128, 220, 255, 128, 60, 220, 255, 60, 128, 220, 255, 128, 200, 220, 255},
                             2);
                         m.normalScale = 100.0f;
                     },
                     1.0},
        // Texture coordinates of zero area: no tangent frame from the UVs, the fallback perpendicular.
        MaterialCase{"ZeroAreaTexCoordsTangentFallback",
                     [](scene::Scene& s, scene::Material& m, scene::Primitive& p) {
                         m.normalTexture.texture = addNormalMap(
                             s,
                             {200, 128, 220, 255, 128, 60, 220, 255, 60, 128, 220, 255, 128, 200, 220, 255},
                             2);
                         for (auto& uv : p.texCoords[0]) uv = glm::vec2(0.25f);
                     },
                     1.0},
        // MASK: drawn where alpha >= cutoff (glTF 2.0 §3.9.4).
        MaterialCase{"AlphaCutoff0Transparent",
                     [](scene::Scene&, scene::Material& m, scene::Primitive&) {
                         m.alphaMode = scene::AlphaMode::Mask;
                         m.alphaCutoff = 0.0f;
                         m.baseColorFactor.w = 0.0f;
                     },
                     1.0},
        MaterialCase{"AlphaCutoff1Opaque",
                     [](scene::Scene&, scene::Material& m, scene::Primitive&) {
                         m.alphaMode = scene::AlphaMode::Mask;
                         m.alphaCutoff = 1.0f;
                     },
                     1.0},
        MaterialCase{"AlphaCutoff1AlmostOpaque",
                     [](scene::Scene&, scene::Material& m, scene::Primitive&) {
                         m.alphaMode = scene::AlphaMode::Mask;
                         m.alphaCutoff = 1.0f;
                         m.baseColorFactor.w = 0.99f;
                     },
                     0.0}),
    [](const ::testing::TestParamInfo<MaterialCase>& p) { return std::string(p.param.name); });

// ---- Camera -------------------------------------------------------------------------------------------
struct CameraCase {
    const char* name;
    float yfovDegrees;
    glm::vec3 eye, target, up;
    int width, height;
};
void PrintTo(const CameraCase& c, std::ostream* out) {
    *out << c.name;
}
class StabilityCameraGLTest : public GlTest, public ::testing::WithParamInterface<CameraCase> {};

TEST_P(StabilityCameraGLTest, FiniteAndTheCpuTwin) {
    const CameraCase& c = GetParam();
    Builder b;
    addStage(b);
    // A double-sided box-like shell around the eye of the "inside" case, a ball high above for "up".
    scene::Material shell = material(0.6f, 0.7f, 0.0f);
    shell.doubleSided = true;
    b.mesh(uvSphere(0.3f, 32, 16), shell, translation({2.0, 0.3, 0.0}));
    b.mesh(uvSphere(1.5f, 32, 16), material(0.7f, 0.3f, 0.0f), translation({0.0, 4.0, 2.0}));
    b.sun(2.0f, glm::normalize(glm::vec3(0.3f, 1.0f, 0.4f)));
    b.sun(1.0f, glm::normalize(glm::vec3(-0.2f, -1.0f, 0.1f))); // lights the high ball's underside
    b.point(3.0f, glm::vec3(0.5f, 1.5f, 1.0f));
    b.perspective(c.yfovDegrees, c.eye, c.target, 0.01f, {}, c.up);
    const Frame frame = render(b.scene, c.width, c.height);
    // The camera frame stays orthonormal (math::lookAt's fallback when up is parallel to the view).
    const glm::dmat3 r = frame.view.worldFromCamera;
    const double orthonormality =
        glm::length(glm::dvec3(glm::dot(r[0], r[1]), glm::dot(r[1], r[2]), glm::dot(r[0], r[2]))) +
        std::abs(glm::length(r[0]) - 1.0) + std::abs(glm::length(r[1]) - 1.0);
    EXPECT_LT(orthonormality, 1e-6) << c.name;
    const TwinComparison t = expectFiniteAndTwin(frame, c.name);
    EXPECT_GT(t.covered, c.width * c.height / 10) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Cameras, StabilityCameraGLTest,
    ::testing::Values(
        CameraCase{"Fov1Degree", 1.0f, {0.0f, 1.0f, 40.0f}, {0.0f, 0.5f, 0.0f}, {0, 1, 0}, 200, 150},
        CameraCase{"Fov170Degrees", 170.0f, {0.0f, 1.0f, 1.5f}, {0.0f, 0.5f, 0.0f}, {0, 1, 0}, 200, 150},
        CameraCase{"Aspect10To1", 45.0f, {0.0f, 0.6f, 3.0f}, {0.0f, 0.5f, 0.0f}, {0, 1, 0}, 500, 50},
        CameraCase{"InsideAnObject", 60.0f, {2.0f, 0.3f, 0.0f}, {0.0f, 0.3f, 0.0f}, {0, 1, 0}, 200, 150},
        CameraCase{
            "StraightDownUpParallel", 60.0f, {0.3f, 3.0f, 0.2f}, {0.3f, 0.0f, 0.2f}, {0, 1, 0}, 200, 150},
        CameraCase{
            "StraightUpUpParallel", 60.0f, {0.0f, 0.05f, 2.0f}, {0.0f, 4.0f, 2.0f}, {0, 1, 0}, 200, 150}),
    [](const ::testing::TestParamInfo<CameraCase>& p) { return std::string(p.param.name); });

} // namespace
} // namespace nacre::test
