// Debug overlay lines: the vertex colour, a display-referred 8-bit value written as it is (the
// target is the frame's RGBA8 display image, no sRGB conversion).
in vec4 vColor;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vColor;
}
