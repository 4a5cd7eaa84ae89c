// nacre-bench's conventional floor: reads the three targets floor_write.frag wrote and writes an 8-bit
// pixel.
layout(binding = 0) uniform sampler2D gPosition;
layout(binding = 1) uniform sampler2D gSurface;
layout(binding = 2) uniform sampler2D gAlbedo;
layout(location = 0) out vec4 outColor;
void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    outColor = vec4(texelFetch(gAlbedo, pixel, 0).rgb * texelFetch(gSurface, pixel, 0).x + texelFetch(gPosition, pixel, 0).w * 1e-3, 1.0);
}
