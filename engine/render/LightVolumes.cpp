// Stenciled light volumes (LightCulling::Volumes): the alternative to tiled culling that docs/lights.md
// measures against it. Top to bottom:
//   1. the full-screen lighting pass (lighting.frag) into the radiance target, with emission, the
//      environment, the background and the global lights only: directional lights and lights whose
//      radius of influence is too large for a volume (MAX_VOLUME_RADIUS);
//   2. per local light, its sphere of influence (a polyhedron that contains it) drawn twice against the
//      G-buffer's depth: a stencil draw (no color; back faces behind the surface +1, front faces behind
//      it -1, so the stencil is non-zero exactly where a surface lies inside the volume, the camera
//      inside the volume included), then a lighting draw of its back faces where the stencil is
//      non-zero (light_volume.frag, additive blending; it also resets the stencil to 0);
//   3. for PNG output, the display transform of the accumulated radiance (display_resolve.frag).
// Depth clamping keeps a volume crossing the near or far plane whole.
#include "render/Renderer.h"
#include "shading/Lights.h"

#include <array>
#include <cmath>
#include <map>
#include <utility>

namespace nacre::render {
namespace {

// A volume's vertices are camera-relative floats: at 1e6 m their spacing is 0.06 m, still far below any
// such radius; larger spheres (and unbounded ones, MAX_LIGHT_RADIUS) are shaded full screen.
constexpr float MAX_VOLUME_RADIUS = 1e6f;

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

void Renderer::ensureVolumeMesh() {
    if (volumeIndexCount_ > 0) return;
    const VolumeMesh mesh = makeVolumeMesh();
    volumeVertices_ = gl::Buffer::create(mesh.vertices.size() * sizeof(glm::vec3), mesh.vertices.data());
    volumeIndices_ = gl::Buffer::create(mesh.indices.size() * sizeof(std::uint32_t), mesh.indices.data());
    volumeArray_ = gl::VertexArray::create();
    glVertexArrayVertexBuffer(volumeArray_.name(), 0, volumeVertices_.name(), 0, sizeof(glm::vec3));
    glVertexArrayAttribFormat(volumeArray_.name(), 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(volumeArray_.name(), 0, 0);
    glEnableVertexArrayAttrib(volumeArray_.name(), 0);
    glVertexArrayElementBuffer(volumeArray_.name(), volumeIndices_.name());
    volumeIndexCount_ = static_cast<GLsizei>(mesh.indices.size());
}

void Renderer::lightVolumesPass(const CameraView& view, const LightSet& lights, const FrameSettings& settings,
                                const GpuEnvironment* environment, FrameStats& stats) {
    // Radii of influence for this frame, then the split.
    const std::vector<GpuLight> withRadius = withRadii(lights, settings);
    LightSet global;
    std::vector<GpuLight> local;
    bool point = false, spot = false, classic = false;
    for (std::size_t i = 0; i < withRadius.size(); ++i) {
        const GpuLight& light = withRadius[i];
        const int type = static_cast<int>(light.directionType.w);
        if (type == static_cast<int>(LightType::Directional) || !(light.classic.w <= MAX_VOLUME_RADIUS)) {
            global.lights.push_back(lights.lights[i]);
            continue;
        }
        if (light.classic.w <= 0.0f) continue; // reaches nothing (its cut-off is above its intensity)
        local.push_back(light);
        point |= type == static_cast<int>(LightType::Point);
        spot |= type == static_cast<int>(LightType::Spot);
        classic |= light.intensityModel.w > 0.5f;
    }

    // 1. Emission, environment, background and the global lights, full screen, into the radiance target.
    FrameSettings base = settings;
    base.output = Output::Radiance;
    base.lightCulling = LightCulling::None;
    lightingPass(view, global, base, environment, stats);

    // 2. The local lights' volumes.
    ensureVolumeMesh();
    const std::size_t bytes = std::max<std::size_t>(local.size(), 1) * sizeof(GpuLight);
    if (!volumeLightBuffer_ || volumeLightBuffer_.size() < bytes) {
        volumeLightBuffer_ = gl::Buffer::create(bytes, nullptr, GL_DYNAMIC_STORAGE_BIT);
        volumeLightTexels_ = gl::Texture::createBuffer(GL_RGBA32F, volumeLightBuffer_.name());
    }
    if (!local.empty())
        glNamedBufferSubData(volumeLightBuffer_.name(), 0,
                             static_cast<GLsizeiptr>(local.size() * sizeof(GpuLight)), local.data());
    // A copy of the depth for the lighting draws to read (their framebuffer writes the stencil of the
    // depth-stencil texture itself).
    const GLuint copyTarget = gbuffer_->ensureDepthCopyTarget();
    glBindFramebuffer(GL_FRAMEBUFFER, copyTarget);
    beginPass("depth_copy");
    const gl::Program& copy =
        program("depth_copy",
                {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "depth_copy.frag"}}, {}, stats);
    glBindTextureUnit(0, gbuffer_->depth.name());
    glUseProgram(copy.name());
    glBindVertexArray(emptyVertexArray_.name());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++stats.drawCalls;
    endPass(stats);
    const GLuint depthCopy = gbuffer_->depthCopy.name();

    const GLuint framebuffer = gbuffer_->ensureVolumeTarget();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer); // before the timer query (llvmpipe, geometryPass)
    beginPass("light_volumes");
    std::vector<gl::ShaderDefine> defines;
    if (gbuffer_->hasSpecular()) defines.push_back({"HAS_SPECULAR_TARGET"});
    if (point) defines.push_back({"HAS_POINT"});
    if (spot) defines.push_back({"HAS_SPOT"});
    if (classic) defines.push_back({"HAS_CLASSIC"});
    const gl::Program& stencil =
        program("light_volume_stencil", {{GL_VERTEX_SHADER, "light_volume.vert"}}, {}, stats);
    const gl::Program& shade = program(
        "light_volume", {{GL_VERTEX_SHADER, "light_volume.vert"}, {GL_FRAGMENT_SHADER, "light_volume.frag"}},
        defines, stats);
    const glm::mat4 viewProjection = view.viewProjection();
    stencil.set("uViewProjection", viewProjection);
    shade.set("uViewProjection", viewProjection);
    shade.set("uOrthographic", view.orthographic ? 1 : 0);
    shade.set("uViewForward", view.forward());
    glBindTextureUnit(static_cast<GLuint>(shading::LIGHT_TEXELS_UNIT), volumeLightTexels_.name());
    // The volumes' framebuffer tests against this depth-stencil texture and writes its stencil: the
    // shader reads a copy of the depth instead, so that no texture is sampled while it is written.
    glBindTextureUnit(0, depthCopy);
    setPositionReconstruction(shade, view);
    glBindTextureUnit(1, gbuffer_->surface.name());
    glBindTextureUnit(2, gbuffer_->albedo.name());
    if (gbuffer_->hasSpecular()) glBindTextureUnit(3, gbuffer_->specular.name());
    const GLint zero = 0;
    glClearNamedFramebufferiv(framebuffer, GL_STENCIL, 0, &zero);
    glBindVertexArray(volumeArray_.name());
    glEnable(GL_DEPTH_CLAMP);
    glEnable(GL_STENCIL_TEST);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_GREATER); // reversed Z: a volume face passes where it is nearer than the surface
    glBlendFunc(GL_ONE, GL_ONE);
    glFrontFace(GL_CCW);
    glCullFace(GL_FRONT);
    for (std::size_t i = 0; i < local.size(); ++i) {
        const glm::vec4 sphere(glm::vec3(local[i].positionRange), local[i].classic.w);
        // Stencil: where a face lies behind the surface (depth test fails), back faces add one and
        // front faces take one away.
        glUseProgram(stencil.name());
        stencil.set("uSphere", sphere);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glEnable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        glDisable(GL_BLEND);
        glStencilFunc(GL_ALWAYS, 0, 0xFF);
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_INCR_WRAP, GL_KEEP);
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_DECR_WRAP, GL_KEEP);
        glDrawElements(GL_TRIANGLES, volumeIndexCount_, GL_UNSIGNED_INT, nullptr);
        // Lighting: the back faces (present whether or not the camera is inside), where the stencil is
        // non-zero; each lit pixel's stencil goes back to 0 for the next light.
        glUseProgram(shade.name());
        shade.set("uSphere", sphere);
        shade.set("uLightIndex", static_cast<int>(i));
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_CULL_FACE);
        glEnable(GL_BLEND);
        glStencilFunc(GL_NOTEQUAL, 0, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
        glDrawElements(GL_TRIANGLES, volumeIndexCount_, GL_UNSIGNED_INT, nullptr);
        stats.drawCalls += 2;
    }
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_CLAMP);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    endPass(stats);

    stats.lightsTotal = lights.lights.size();
    stats.lightsShaded = global.lights.size() + local.size();
    stats.lightCulling = "volumes";
    // Per-pixel counts would need a query per light; the stencil decides per pixel, not per tile.
    stats.lightsPerPixelMean = -1.0;
    stats.lightsPerPixelMax = 0;

    // 3. PNG output: the display transform of the sum.
    if (settings.output != Output::Display) return;
    gbuffer_->ensureDisplayTarget();
    glBindFramebuffer(GL_FRAMEBUFFER, gbuffer_->displayPass.name());
    beginPass("resolve");
    const gl::Program& resolve =
        program("display_resolve",
                {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "display_resolve.frag"}},
                displayVariant(settings.tonemap), stats);
    resolve.set("uExposureEv", settings.exposureEv);
    glBindTextureUnit(0, gbuffer_->radiance.name());
    glUseProgram(resolve.name());
    glBindVertexArray(emptyVertexArray_.name());
    glEnable(GL_FRAMEBUFFER_SRGB);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_FRAMEBUFFER_SRGB);
    ++stats.drawCalls;
    endPass(stats);
}

} // namespace nacre::render
