// Debug overlay lines (render::CullingOverlay): boxes and frustum edges, positions relative to the
// observer's eye (composed in double on the CPU), coloured per vertex.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;

uniform mat4 uViewProjection; // camera-relative world -> clip (CameraView::viewProjection)
uniform float uFlipY;         // -1 over an image stored top row first (the viewer's uploaded frame)

out vec4 vColor;

void main() {
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
    gl_Position.y *= uFlipY;
    vColor = aColor;
}
