// FXAA, step 2: post-process anti-aliasing of a one-sample display image (engine/render/PostAaPass.cpp;
// docs/antialiasing.md), at the pixels of fxaa_edges.frag's mask (the depth test; the others keep the
// display's value, copied before). Lottes 2009 ("FXAA", NVIDIA white paper) and FXAA 3.11's quality path with
// preset 39's search steps; the constants are constants.glsl's FXAA_*. The CPU twin, step for step:
// engine/shading/Fxaa.cpp.
//  1. Luma of the pixel and its cross (fxaa_luma.frag's image); too small a range (against
//     FXAA_EDGE_THRESHOLD*) is no edge.
//  2. The edge's orientation from the 3x3 second differences; its side from the steeper neighbour.
//  3. Search along the edge, half a texel to that side, both ways, until the luma leaves the
//     edge's average by a quarter of its gradient: the edge's two ends.
//  4. The pixel moves towards the edge by how far it is from the nearer end (a step's staircase
//     becomes a ramp), or by the sub-pixel blend where that is larger; one bilinear read there.
// The luma reads are of the 16-bit luma image (bilinear where the search reads between texels); the
// final read is of the display target through its sRGB texture (display-linear values, bilinear
// filtering in linear light).
#include "include/fxaa.glsl"

layout(binding = SOURCE_IMAGE_UNIT) uniform sampler2D uDisplay;
layout(binding = FXAA_LUMA_UNIT) uniform sampler2D uLuma;

layout(location = 0) out vec4 outColor;

// Preset 39's steps along the edge, in texels: 1, 1, 1, 1, 1, 1.5, 2, 2, 2, 2, 4, 8.
float fxaaSearchStep(int i) {
    return i < 5 ? 1.0 : i == 5 ? 1.5 : i < 10 ? 2.0 : i == 10 ? 4.0 : 8.0;
}

float lumaAt(vec2 uv) {
    return textureLod(uLuma, uv, 0.0).r;
}

void main() {
    const ivec2 texel = ivec2(gl_FragCoord.xy);
    const vec2 texelSize = 1.0 / vec2(textureSize(uDisplay, 0));
    const vec2 uv = gl_FragCoord.xy * texelSize;
    const vec4 center = texelFetch(uDisplay, texel, 0);

    // 1. The cross, and the 3x3 neighbourhood's corners, in four gathers at the pixel's corners
    // (textureGather's order: (i0, j1), (i1, j1), (i1, j0), (i0, j0)); the sampler clamps to the edge.
    const vec2 corner = floor(gl_FragCoord.xy);
    const vec4 lowerLeft = textureGather(uLuma, corner * texelSize, 0);                    // L C D DL
    const vec4 upperRight = textureGather(uLuma, (corner + 1.0) * texelSize, 0);           // U UR R C
    const vec4 upperLeft = textureGather(uLuma, (corner + vec2(0.0, 1.0)) * texelSize, 0); // UL U C L
    const vec4 lowerRight = textureGather(uLuma, (corner + vec2(1.0, 0.0)) * texelSize, 0); // C R DR D
    const float lumaCenter = lowerLeft.y;
    const float lumaDown = lowerLeft.z;
    const float lumaUp = upperRight.x;
    const float lumaLeft = lowerLeft.x;
    const float lumaRight = upperRight.z;
    const float lumaMin = min(lumaCenter, min(min(lumaDown, lumaUp), min(lumaLeft, lumaRight)));
    const float lumaMax = max(lumaCenter, max(max(lumaDown, lumaUp), max(lumaLeft, lumaRight)));
    const float lumaRange = lumaMax - lumaMin;
    if (!fxaaIsEdge(lumaRange, lumaMax)) { // not reached through the mask; kept for the twin's sake
        outColor = center;
        return;
    }

    // 2. Orientation and side.
    const float lumaDownLeft = lowerLeft.w;
    const float lumaUpRight = upperRight.y;
    const float lumaUpLeft = upperLeft.x;
    const float lumaDownRight = lowerRight.z;
    const float lumaDownUp = lumaDown + lumaUp;
    const float lumaLeftRight = lumaLeft + lumaRight;
    const float lumaLeftCorners = lumaDownLeft + lumaUpLeft;
    const float lumaDownCorners = lumaDownLeft + lumaDownRight;
    const float lumaRightCorners = lumaDownRight + lumaUpRight;
    const float lumaUpCorners = lumaUpRight + lumaUpLeft;
    const float edgeHorizontal = abs(-2.0 * lumaLeft + lumaLeftCorners) +
                                 abs(-2.0 * lumaCenter + lumaDownUp) * 2.0 +
                                 abs(-2.0 * lumaRight + lumaRightCorners);
    const float edgeVertical = abs(-2.0 * lumaUp + lumaUpCorners) + abs(-2.0 * lumaCenter + lumaLeftRight) * 2.0 +
                               abs(-2.0 * lumaDown + lumaDownCorners);
    const bool horizontal = edgeHorizontal >= edgeVertical;
    const float luma1 = horizontal ? lumaDown : lumaLeft;
    const float luma2 = horizontal ? lumaUp : lumaRight;
    const float gradient1 = luma1 - lumaCenter;
    const float gradient2 = luma2 - lumaCenter;
    const bool steeper1 = abs(gradient1) >= abs(gradient2);
    const float gradientScaled = 0.25 * max(abs(gradient1), abs(gradient2));
    float stepLength = horizontal ? texelSize.y : texelSize.x;
    float lumaLocalAverage;
    if (steeper1) {
        stepLength = -stepLength;
        lumaLocalAverage = 0.5 * (luma1 + lumaCenter);
    } else {
        lumaLocalAverage = 0.5 * (luma2 + lumaCenter);
    }

    // 3. The search, half a texel to the edge's side.
    vec2 edgeUv = uv;
    if (horizontal) {
        edgeUv.y += stepLength * 0.5;
    } else {
        edgeUv.x += stepLength * 0.5;
    }
    const vec2 along = horizontal ? vec2(texelSize.x, 0.0) : vec2(0.0, texelSize.y);
    vec2 uv1 = edgeUv - along;
    vec2 uv2 = edgeUv + along;
    float lumaEnd1 = lumaAt(uv1) - lumaLocalAverage;
    float lumaEnd2 = lumaAt(uv2) - lumaLocalAverage;
    bool reached1 = abs(lumaEnd1) >= gradientScaled;
    bool reached2 = abs(lumaEnd2) >= gradientScaled;
    for (int i = 1; i < FXAA_SEARCH_STEPS && !(reached1 && reached2); ++i) {
        if (!reached1) {
            uv1 -= along * fxaaSearchStep(i);
            lumaEnd1 = lumaAt(uv1) - lumaLocalAverage;
            reached1 = abs(lumaEnd1) >= gradientScaled;
        }
        if (!reached2) {
            uv2 += along * fxaaSearchStep(i);
            lumaEnd2 = lumaAt(uv2) - lumaLocalAverage;
            reached2 = abs(lumaEnd2) >= gradientScaled;
        }
    }

    // 4. The offset towards the edge: from the nearer end, where the luma changes the right way.
    const float distance1 = horizontal ? uv.x - uv1.x : uv.y - uv1.y;
    const float distance2 = horizontal ? uv2.x - uv.x : uv2.y - uv.y;
    const bool nearer1 = distance1 < distance2;
    const float edgeLength = distance1 + distance2;
    const float edgeOffset = -min(distance1, distance2) / edgeLength + 0.5;
    const bool centerDarker = lumaCenter < lumaLocalAverage;
    const bool rightWay = ((nearer1 ? lumaEnd1 : lumaEnd2) < 0.0) != centerDarker;
    float offset = rightWay ? edgeOffset : 0.0;
    // The sub-pixel blend: the 3x3 low-pass's distance from the center, smoothed.
    const float lumaAverage =
        (1.0 / 12.0) * (2.0 * (lumaDownUp + lumaLeftRight) + lumaLeftCorners + lumaRightCorners);
    const float subpixel = clamp(abs(lumaAverage - lumaCenter) / lumaRange, 0.0, 1.0);
    const float subpixelSmooth = (-2.0 * subpixel + 3.0) * subpixel * subpixel;
    offset = max(offset, subpixelSmooth * subpixelSmooth * FXAA_SUBPIXEL_QUALITY);

    vec2 finalUv = uv;
    if (horizontal) {
        finalUv.y += offset * stepLength;
    } else {
        finalUv.x += offset * stepLength;
    }
    outColor = vec4(textureLod(uDisplay, finalUv, 0.0).rgb, center.a);
}
