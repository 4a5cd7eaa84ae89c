// nacre-bench's floor in Nacre's own layout (docs/performance.md): the RGBA32UI surface target of
// gbuffer_layout.glsl written with constant words and the depth's bits, as gbuffer.frag writes it.
layout(location = 0) out uvec4 outSurface;
void main() {
    outSurface = uvec4(0x80008000u, 0x00008000u, 0xffccccccu, floatBitsToUint(gl_FragCoord.z));
}
