// Stenciled light volumes (engine/render/LightVolumes.cpp): the G-buffer's depth copied to an R32F
// target, which the volumes' lighting draws read while their framebuffer tests against (and writes the
// stencil of) the depth-stencil texture itself. gbuffer_position.glsl reads either alike (.r).
#include "include/gbuffer_layout.glsl"

layout(binding = GBUFFER_DEPTH) uniform sampler2D gDepth;
layout(location = 0) out vec4 outDepth;

void main() {
    outDepth = vec4(texelFetch(gDepth, ivec2(gl_FragCoord.xy), 0).r);
}
