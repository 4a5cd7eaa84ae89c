#include "render/CullingOverlay.h"

#include "math/Frustum.h"

#include <algorithm>
#include <limits>

namespace nacre::render {
namespace {

struct Vertex {
    glm::vec3 position; // relative to the observer's eye
    glm::vec4 color;
};

glm::vec4 toColor(const std::array<std::uint8_t, 3>& rgb) {
    return {rgb[0] / 255.0f, rgb[1] / 255.0f, rgb[2] / 255.0f, 1.0f};
}

// The 12 edges of a box given by its corners in double, relative to `eye` before the cast to float
// (a box far from the origin keeps its shape near the eye).
void addBox(std::vector<Vertex>& out, const glm::dvec3& min, const glm::dvec3& max, const glm::dvec3& eye,
            const glm::vec4& color) {
    const auto corner = [&](int i) {
        return glm::vec3(glm::dvec3(i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z) -
                         eye);
    };
    static constexpr int EDGES[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                         {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (const auto& edge : EDGES) {
        out.push_back({corner(edge[0]), color});
        out.push_back({corner(edge[1]), color});
    }
}

// The culling frustum's 12 edges, from its near plane to `depth` along its view axis (its far plane,
// or where the scene ends when the far plane is at infinity).
void addFrustum(std::vector<Vertex>& out, const CameraView& culling, double depth, const glm::dvec3& eye,
                const glm::vec4& color) {
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(culling.viewProjection()));
    const glm::dvec3 forward(culling.forward());
    const auto unproject = [&](double x, double y, double z) {
        const glm::dvec4 p = inverse * glm::dvec4(x, y, z, 1.0);
        return glm::dvec3(p) / p.w; // relative to the culling camera's eye
    };
    glm::dvec3 corners[8];
    for (int i = 0; i < 4; ++i) {
        const double x = (i & 1) ? 1.0 : -1.0, y = (i & 2) ? 1.0 : -1.0;
        // Reversed Z: clip depth 1 is the near plane; 0.5 lies between it and the far plane (at
        // infinity or not), so the two points give the corner's ray for either projection.
        const glm::dvec3 near = unproject(x, y, 1.0), between = unproject(x, y, 0.5);
        const glm::dvec3 along = between - near;
        const double step = glm::dot(along, forward);
        const double s = step > 0.0 ? (depth - glm::dot(near, forward)) / step : 0.0;
        corners[i] = near + culling.eye - eye;
        corners[4 + i] = near + std::max(s, 0.0) * along + culling.eye - eye;
    }
    static constexpr int EDGES[12][2] = {{0, 1}, {2, 3}, {0, 2}, {1, 3}, {4, 5}, {6, 7},
                                         {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (const auto& edge : EDGES) {
        out.push_back({glm::vec3(corners[edge[0]]), color});
        out.push_back({glm::vec3(corners[edge[1]]), color});
    }
}

} // namespace

bool sameFrustum(const CameraView& a, const CameraView& b) {
    return a.eye == b.eye && a.worldFromCamera == b.worldFromCamera && a.projection == b.projection;
}

CullingOverlay::CullingOverlay(const std::filesystem::path& shaderRoot)
    : program_(gl::Program::build(
          shaderRoot, {{GL_VERTEX_SHADER, "overlay.vert"}, {GL_FRAGMENT_SHADER, "overlay.frag"}}, {})),
      vertexArray_(gl::VertexArray::create()) {
    const GLuint vao = vertexArray_.name();
    glEnableVertexArrayAttrib(vao, 0);
    glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, position));
    glVertexArrayAttribBinding(vao, 0, 0);
    glEnableVertexArrayAttrib(vao, 1);
    glVertexArrayAttribFormat(vao, 1, 4, GL_FLOAT, GL_FALSE, offsetof(Vertex, color));
    glVertexArrayAttribBinding(vao, 1, 0);
}

CullingOverlayStats CullingOverlay::draw(const GpuScene& scene, const CameraView& observer,
                                         const CameraView& culling, GLuint framebuffer, int width, int height,
                                         const CullingOverlaySettings& settings, bool topRowFirst) {
    CullingOverlayStats stats;
    const spatial::ObjectBvh& bvh = scene.objectBvh();

    // Visibility exactly as render::visibleDrawables decides it for this camera.
    std::vector<std::uint32_t> indices;
    bvh.cull(math::frustumFromViewProjection(culling.viewProjection()), culling.eye, indices);
    std::vector<bool> visible(scene.drawables().size(), false);
    for (const std::uint32_t index : indices) visible[index] = true;

    std::vector<Vertex> vertices;
    const glm::dvec3& eye = observer.eye;
    if (settings.nodes) {
        // Depth-first layout: a node's children come after it, so one pass in index order has every
        // parent's depth before its children's.
        const auto nodes = bvh.nodes();
        std::vector<std::size_t> depth(nodes.size(), 0);
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            stats.treeDepth = std::max(stats.treeDepth, depth[i]);
            if (!nodes[i].isLeaf()) depth[i + 1] = depth[nodes[i].right] = depth[i] + 1;
            if (settings.maxDepth >= 0 && depth[i] > static_cast<std::size_t>(settings.maxDepth)) continue;
            const auto& palette = OVERLAY_NODE_COLORS[depth[i] % OVERLAY_NODE_COLORS.size()];
            addBox(vertices, bvh.origin() + glm::dvec3(nodes[i].min), bvh.origin() + glm::dvec3(nodes[i].max),
                   eye, toColor(palette));
            ++stats.nodesDrawn;
        }
    }
    glm::dvec3 sceneMin(std::numeric_limits<double>::max()), sceneMax(-std::numeric_limits<double>::max());
    for (std::uint32_t object = 0; object < bvh.objectCount(); ++object) {
        (visible[object] ? stats.objectsVisible : stats.objectsCulled) += 1;
        const spatial::BoxD& box = bvh.box(object);
        if (box.isEmpty() || !box.isFinite()) continue;
        sceneMin = glm::min(sceneMin, box.min);
        sceneMax = glm::max(sceneMax, box.max);
    }
    if (settings.frustum && !sameFrustum(observer, culling) && sceneMin.x <= sceneMax.x) {
        // As deep as the scene's farthest box corner along the culling camera's axis (or the far plane).
        const glm::dvec3 forward(culling.forward());
        double depth = 2.0 * culling.znear;
        for (int i = 0; i < 8; ++i) {
            const glm::dvec3 corner(i & 1 ? sceneMax.x : sceneMin.x, i & 2 ? sceneMax.y : sceneMin.y,
                                    i & 4 ? sceneMax.z : sceneMin.z);
            depth = std::max(depth, glm::dot(corner - culling.eye, forward));
        }
        if (culling.zfar) depth = std::min(depth, static_cast<double>(*culling.zfar));
        addFrustum(vertices, culling, depth, eye, toColor(OVERLAY_FRUSTUM_COLOR));
    }
    if (settings.objects) {
        // Culled boxes last, on top: they are what this view is for.
        for (const bool drawnPass : {true, false}) {
            for (std::uint32_t object = 0; object < bvh.objectCount(); ++object) {
                if (visible[object] != drawnPass) continue;
                const spatial::BoxD& box = bvh.box(object);
                if (box.isEmpty() || !box.isFinite()) continue;
                addBox(vertices, box.min, box.max, eye,
                       toColor(drawnPass ? OVERLAY_VISIBLE_COLOR : OVERLAY_CULLED_COLOR));
            }
        }
    }
    stats.lines = vertices.size() / 2;
    if (vertices.empty()) return stats;

    const std::size_t bytes = vertices.size() * sizeof(Vertex);
    if (!vertices_ || vertices_.size() < bytes)
        vertices_ = gl::Buffer::create(std::max<std::size_t>(bytes, 4096), nullptr, GL_DYNAMIC_STORAGE_BIT);
    glNamedBufferSubData(vertices_.name(), 0, static_cast<GLsizeiptr>(bytes), vertices.data());
    glVertexArrayVertexBuffer(vertexArray_.name(), 0, vertices_.name(), 0, sizeof(Vertex));

    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width, height);
    // The observer's projection is reversed Z in [0, 1] clip depth, as the Renderer draws it.
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB); // the colours are display values already
    glLineWidth(1.0f);
    program_.set("uViewProjection", observer.viewProjection());
    program_.set("uFlipY", topRowFirst ? -1.0f : 1.0f);
    glUseProgram(program_.name());
    glBindVertexArray(vertexArray_.name());
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(vertices.size()));
    glBindVertexArray(0);
    glUseProgram(0);
    return stats;
}

CullingOverlayStats CullingOverlay::drawOver(std::vector<std::uint8_t>& rgba, int width, int height,
                                             const GpuScene& scene, const CameraView& observer,
                                             const CameraView& culling,
                                             const CullingOverlaySettings& settings) {
    if (width != imageWidth_ || height != imageHeight_ || !image_) {
        image_ = gl::Texture::create2D(GL_RGBA8, width, height);
        imageFramebuffer_ = gl::Framebuffer::create();
        glNamedFramebufferTexture(imageFramebuffer_.name(), GL_COLOR_ATTACHMENT0, image_.name(), 0);
        imageFramebuffer_.checkComplete("culling overlay");
        imageWidth_ = width;
        imageHeight_ = height;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(image_.name(), 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    const CullingOverlayStats stats =
        draw(scene, observer, culling, imageFramebuffer_.name(), width, height, settings, true);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(image_.name(), 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(rgba.size()),
                      rgba.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return stats;
}

} // namespace nacre::render
