#include "render/LightVolumesPass.h"

#include "render/Bindings.h"

#include <cmath>
#include <map>
#include <utility>

namespace nacre::render {
namespace {

// An icosphere subdivided once (42 vertices, 80 faces), scaled by 1 / its inradius so that it contains
// the unit sphere: every point of the sphere of influence is inside the drawn polyhedron.
struct VolumeMesh {
    std::vector<glm::vec3> vertices;
    std::vector<std::uint32_t> indices;
};

VolumeMesh makeVolumeMesh() {
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    VolumeMesh mesh;
    mesh.vertices = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                     {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    for (auto& v : mesh.vertices) v = glm::normalize(v);
    std::vector<std::uint32_t> faces = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                                        4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                                        6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
        const auto key = std::minmax(a, b);
        const auto found = midpoints.find(key);
        if (found != midpoints.end()) return found->second;
        mesh.vertices.push_back(glm::normalize(mesh.vertices[a] + mesh.vertices[b]));
        const auto index = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
        midpoints.emplace(key, index);
        return index;
    };
    for (std::size_t f = 0; f < faces.size(); f += 3) {
        const std::uint32_t a = faces[f], b = faces[f + 1], c = faces[f + 2];
        const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
        mesh.indices.insert(mesh.indices.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    // Faces wound counter-clockwise seen from outside (the lighting draw culls front faces), and the
    // least distance from the center to a face's plane.
    float inradius = 1.0f;
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const glm::vec3 a = mesh.vertices[mesh.indices[i]], b = mesh.vertices[mesh.indices[i + 1]],
                        c = mesh.vertices[mesh.indices[i + 2]];
        float distance = glm::dot(glm::normalize(glm::cross(b - a, c - a)), a);
        if (distance < 0.0f) {
            std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
            distance = -distance;
        }
        inradius = std::min(inradius, distance);
    }
    // 1% more than the exact ratio: the float rounding of the scaled vertices cannot cut the sphere.
    const float scale = 1.01f / inradius;
    for (auto& v : mesh.vertices) v *= scale;
    return mesh;
}

} // namespace

void LightVolumesPass::ensureVolumeMesh() {
    if (indexCount_ > 0) return;
    const VolumeMesh mesh = makeVolumeMesh();
    vertices_ = gl::Buffer::create(mesh.vertices.size() * sizeof(glm::vec3), mesh.vertices.data());
    indices_ = gl::Buffer::create(mesh.indices.size() * sizeof(std::uint32_t), mesh.indices.data());
    vertexArray_ = gl::VertexArray::create();
    glVertexArrayVertexBuffer(vertexArray_.name(), 0, vertices_.name(), 0, sizeof(glm::vec3));
    glVertexArrayAttribFormat(vertexArray_.name(), 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vertexArray_.name(), 0, 0);
    glEnableVertexArrayAttrib(vertexArray_.name(), 0);
    glVertexArrayElementBuffer(vertexArray_.name(), indices_.name());
    indexCount_ = static_cast<GLsizei>(mesh.indices.size());
}

void LightVolumesPass::run(const FrameContext& frame) {
    const std::vector<GpuLight>& local = frame.lights.volumes;
    const CameraView& view = frame.view;
    ensureVolumeMesh();
    const std::size_t bytes = std::max<std::size_t>(local.size(), 1) * sizeof(GpuLight);
    if (!lightBuffer_ || lightBuffer_.size() < bytes) {
        lightBuffer_ = gl::Buffer::create(bytes, nullptr, GL_DYNAMIC_STORAGE_BIT);
        lightTexels_ = gl::Texture::createBuffer(GL_RGBA32UI, lightBuffer_.name()); // as LightUploadPass's
    }
    if (!local.empty())
        glNamedBufferSubData(lightBuffer_.name(), 0, static_cast<GLsizeiptr>(local.size() * sizeof(GpuLight)),
                             local.data());

    const GLuint framebuffer = frame.targets().radianceFramebuffer(); // with the depth-stencil
    frame.beginPass("light_volumes", framebuffer);
    const gl::Program& stencil =
        frame.program("light_volume_stencil", {{GL_VERTEX_SHADER, "light_volume.vert"}}, {});
    const gl::Program& shade = frame.program(
        "light_volume", {{GL_VERTEX_SHADER, "light_volume.vert"}, {GL_FRAGMENT_SHADER, "light_volume.frag"}},
        frame.plan.volumeDefines);
    const glm::mat4 viewProjection = view.viewProjection();
    stencil.set("uViewProjection", viewProjection);
    shade.set("uViewProjection", viewProjection);
    shade.set("uOrthographic", view.orthographic ? 1 : 0);
    shade.set("uViewForward", view.forward());
    glBindTextureUnit(unit(shading::LIGHT_TEXELS_UNIT), lightTexels_.name());
    // The volumes' framebuffer tests against the depth-stencil texture and writes its stencil; the
    // shader reads the depth from the surface target (its word w), so no texture is sampled while
    // it is written.
    setPositionReconstruction(shade, view, frame.settings.width, frame.settings.height);
    bindGBufferInputs(frame.gbuffer(), true, false);
    bindLayerResources(frame.scene);
    const GLint zero = 0;
    glClearNamedFramebufferiv(framebuffer, GL_STENCIL, 0, &zero);
    glBindVertexArray(vertexArray_.name());

    // Stencil: where a face lies behind the surface (depth test fails), back faces add one and front
    // faces take one away. Reversed Z: a volume face passes where it is nearer than the surface.
    PipelineState stencilDraw;
    stencilDraw.depthClamp = true;
    stencilDraw.depthWrite = false;
    stencilDraw.depthTest = true;
    stencilDraw.colorWrite = false;
    stencilDraw.stencilTest = true;
    stencilDraw.stencilFunc = GL_ALWAYS;
    stencilDraw.stencilBack = {GL_KEEP, GL_INCR_WRAP, GL_KEEP};
    stencilDraw.stencilFront = {GL_KEEP, GL_DECR_WRAP, GL_KEEP};
    // Lighting: the back faces (present whether or not the camera is inside), where the stencil is
    // non-zero; each lit pixel's stencil goes back to 0 for the next light.
    PipelineState lightDraw;
    lightDraw.depthClamp = true;
    lightDraw.depthWrite = false;
    lightDraw.cull = CullMode::Front;
    lightDraw.blend = true;
    lightDraw.blendSource = GL_ONE;
    lightDraw.blendDestination = GL_ONE;
    lightDraw.stencilTest = true;
    lightDraw.stencilFunc = GL_NOTEQUAL;
    lightDraw.stencilFront = lightDraw.stencilBack = {GL_KEEP, GL_KEEP, GL_ZERO};
    for (std::size_t i = 0; i < local.size(); ++i) {
        const glm::vec4 sphere(glm::vec3(local[i].positionRange), local[i].classic.w);
        glUseProgram(stencil.name());
        stencil.set("uSphere", sphere);
        frame.resources.state.apply(stencilDraw);
        glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
        glUseProgram(shade.name());
        shade.set("uSphere", sphere);
        shade.set("uLightIndex", static_cast<int>(i));
        frame.resources.state.apply(lightDraw);
        glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
        frame.stats.drawCalls += 2;
    }
    frame.resources.state.apply(PipelineState{});
    frame.endPass();

    frame.stats.lightsShaded = frame.lights.fullScreen.size() + local.size();
    // Per-pixel counts would need a query per light; the stencil decides per pixel, not per tile.
    frame.stats.lightsPerPixelMean = -1.0;
    frame.stats.lightsPerPixelMax = 0;
}

} // namespace nacre::render
