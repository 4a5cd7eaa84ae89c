// What FXAA's three passes share (fxaa_luma.frag, fxaa_edges.frag, fxaa.frag; PostAaPass.cpp): the
// luma and the edge test. CPU twin: engine/shading/Fxaa.cpp.
#include "include/constants.glsl"

// Perceptual luma: sqrt of the Rec. 601 luminance of display-linear values. FXAA wants gamma-space
// luma; sqrt is the white paper's approximation of it (Lottes 2009, "luma").
float fxaaLuma(vec3 displayLinear) {
    return sqrt(dot(displayLinear, vec3(0.299, 0.587, 0.114)));
}

// A pixel is on an edge when its cross's luma range exceeds max(FXAA_EDGE_THRESHOLD_MIN,
// FXAA_EDGE_THRESHOLD x the cross's largest luma).
bool fxaaIsEdge(float lumaRange, float lumaMax) {
    return lumaRange >= max(FXAA_EDGE_THRESHOLD_MIN, lumaMax * FXAA_EDGE_THRESHOLD);
}
