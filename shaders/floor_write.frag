// nacre-bench's floor (docs/lights.md): writes constants to targets of the G-buffer's formats, the
// least a deferred frame of this size can cost on this machine.
layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outSurface;
layout(location = 2) out vec4 outAlbedo;
void main() {
    outPosition = vec4(gl_FragCoord.xy, 0.0, 1.0);
    outSurface = vec4(0.5, 0.5, 0.5, 0.0);
    outAlbedo = vec4(0.8, 0.8, 0.8, 1.0);
}
