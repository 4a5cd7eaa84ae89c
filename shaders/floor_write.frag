// nacre-bench's conventional floor (docs/performance.md): writes constants to a 4-target G-buffer, the
// least a deferred frame of this size can cost on this machine.
layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outSurface;
layout(location = 2) out vec4 outAlbedo;
void main() {
    outPosition = vec4(gl_FragCoord.xy, 0.0, 1.0);
    outSurface = vec4(0.5, 0.5, 0.5, 0.0);
    outAlbedo = vec4(0.8, 0.8, 0.8, 1.0);
}
