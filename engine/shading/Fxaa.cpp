#include "shading/Fxaa.h"

#include "shading/Constants.h"

#include <algorithm>
#include <cmath>

namespace nacre::shading {
namespace {

// An image as GL samples it: reads outside clamp to the edge, bilinear between texel centers.
template <typename Texel> struct Sampled {
    const std::vector<Texel>& texels;
    int width, height;

    Texel fetch(int x, int y) const {
        x = std::clamp(x, 0, width - 1);
        y = std::clamp(y, 0, height - 1);
        return texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)];
    }
    // GL's bilinear filter at texture coordinates uv (texel centers at (i + 1/2) / size), clamped.
    Texel bilinear(glm::vec2 uv) const {
        const float x = uv.x * static_cast<float>(width) - 0.5f, y = uv.y * static_cast<float>(height) - 0.5f;
        const float x0 = std::floor(x), y0 = std::floor(y);
        const float fx = x - x0, fy = y - y0;
        const int i = static_cast<int>(x0), j = static_cast<int>(y0);
        return glm::mix(glm::mix(fetch(i, j), fetch(i + 1, j), fx),
                        glm::mix(fetch(i, j + 1), fetch(i + 1, j + 1), fx), fy);
    }
};

// fxaa_luma.frag's image: the luma stored in 16 bits (GL_R16 rounds to the nearest step).
std::vector<float> lumaImage(const std::vector<glm::vec4>& image) {
    std::vector<float> luma(image.size());
    for (std::size_t i = 0; i < image.size(); ++i)
        luma[i] = std::round(std::clamp(fxaaLuma(glm::vec3(image[i])), 0.0f, 1.0f) * 65535.0f) / 65535.0f;
    return luma;
}

struct Image {
    Sampled<glm::vec4> color;
    Sampled<float> luma;
    int width, height;
    glm::vec4 fetch(int x, int y) const { return color.fetch(x, y); }
    glm::vec4 bilinear(glm::vec2 uv) const { return color.bilinear(uv); }
    float lumaAt(int x, int y) const { return luma.fetch(x, y); }
    float lumaAt(glm::vec2 uv) const { return luma.bilinear(uv); }
};

glm::vec4 fxaaPixel(const Image& image, int x, int y) {
    const glm::vec2 texelSize(1.0f / static_cast<float>(image.width),
                              1.0f / static_cast<float>(image.height));
    const glm::vec2 uv = (glm::vec2(x, y) + 0.5f) * texelSize;
    const glm::vec4 center = image.fetch(x, y);

    const float lumaCenter = image.lumaAt(x, y);
    const float lumaDown = image.lumaAt(x, y - 1), lumaUp = image.lumaAt(x, y + 1);
    const float lumaLeft = image.lumaAt(x - 1, y), lumaRight = image.lumaAt(x + 1, y);
    const float lumaMin = std::min({lumaCenter, lumaDown, lumaUp, lumaLeft, lumaRight});
    const float lumaMax = std::max({lumaCenter, lumaDown, lumaUp, lumaLeft, lumaRight});
    const float lumaRange = lumaMax - lumaMin;
    if (lumaRange < std::max(FXAA_EDGE_THRESHOLD_MIN, lumaMax * FXAA_EDGE_THRESHOLD)) return center;

    const float lumaDownLeft = image.lumaAt(x - 1, y - 1), lumaUpRight = image.lumaAt(x + 1, y + 1);
    const float lumaUpLeft = image.lumaAt(x - 1, y + 1), lumaDownRight = image.lumaAt(x + 1, y - 1);
    const float lumaDownUp = lumaDown + lumaUp, lumaLeftRight = lumaLeft + lumaRight;
    const float lumaLeftCorners = lumaDownLeft + lumaUpLeft, lumaDownCorners = lumaDownLeft + lumaDownRight;
    const float lumaRightCorners = lumaDownRight + lumaUpRight, lumaUpCorners = lumaUpRight + lumaUpLeft;
    const float edgeHorizontal = std::abs(-2.0f * lumaLeft + lumaLeftCorners) +
                                 std::abs(-2.0f * lumaCenter + lumaDownUp) * 2.0f +
                                 std::abs(-2.0f * lumaRight + lumaRightCorners);
    const float edgeVertical = std::abs(-2.0f * lumaUp + lumaUpCorners) +
                               std::abs(-2.0f * lumaCenter + lumaLeftRight) * 2.0f +
                               std::abs(-2.0f * lumaDown + lumaDownCorners);
    const bool horizontal = edgeHorizontal >= edgeVertical;
    const float luma1 = horizontal ? lumaDown : lumaLeft;
    const float luma2 = horizontal ? lumaUp : lumaRight;
    const float gradient1 = luma1 - lumaCenter, gradient2 = luma2 - lumaCenter;
    const bool steeper1 = std::abs(gradient1) >= std::abs(gradient2);
    const float gradientScaled = 0.25f * std::max(std::abs(gradient1), std::abs(gradient2));
    float stepLength = horizontal ? texelSize.y : texelSize.x;
    float lumaLocalAverage = 0.0f;
    if (steeper1) {
        stepLength = -stepLength;
        lumaLocalAverage = 0.5f * (luma1 + lumaCenter);
    } else {
        lumaLocalAverage = 0.5f * (luma2 + lumaCenter);
    }

    glm::vec2 edgeUv = uv;
    if (horizontal)
        edgeUv.y += stepLength * 0.5f;
    else
        edgeUv.x += stepLength * 0.5f;
    const glm::vec2 along = horizontal ? glm::vec2(texelSize.x, 0.0f) : glm::vec2(0.0f, texelSize.y);
    glm::vec2 uv1 = edgeUv - along, uv2 = edgeUv + along;
    float lumaEnd1 = image.lumaAt(uv1) - lumaLocalAverage;
    float lumaEnd2 = image.lumaAt(uv2) - lumaLocalAverage;
    bool reached1 = std::abs(lumaEnd1) >= gradientScaled;
    bool reached2 = std::abs(lumaEnd2) >= gradientScaled;
    for (int i = 1; i < FXAA_SEARCH_STEPS && !(reached1 && reached2); ++i) {
        if (!reached1) {
            uv1 -= along * fxaaSearchStep(i);
            lumaEnd1 = image.lumaAt(uv1) - lumaLocalAverage;
            reached1 = std::abs(lumaEnd1) >= gradientScaled;
        }
        if (!reached2) {
            uv2 += along * fxaaSearchStep(i);
            lumaEnd2 = image.lumaAt(uv2) - lumaLocalAverage;
            reached2 = std::abs(lumaEnd2) >= gradientScaled;
        }
    }

    const float distance1 = horizontal ? uv.x - uv1.x : uv.y - uv1.y;
    const float distance2 = horizontal ? uv2.x - uv.x : uv2.y - uv.y;
    const bool nearer1 = distance1 < distance2;
    const float edgeOffset = -std::min(distance1, distance2) / (distance1 + distance2) + 0.5f;
    const bool centerDarker = lumaCenter < lumaLocalAverage;
    const bool rightWay = ((nearer1 ? lumaEnd1 : lumaEnd2) < 0.0f) != centerDarker;
    float offset = rightWay ? edgeOffset : 0.0f;
    const float lumaAverage =
        (1.0f / 12.0f) * (2.0f * (lumaDownUp + lumaLeftRight) + lumaLeftCorners + lumaRightCorners);
    const float subpixel = std::clamp(std::abs(lumaAverage - lumaCenter) / lumaRange, 0.0f, 1.0f);
    const float subpixelSmooth = (-2.0f * subpixel + 3.0f) * subpixel * subpixel;
    offset = std::max(offset, subpixelSmooth * subpixelSmooth * FXAA_SUBPIXEL_QUALITY);

    glm::vec2 finalUv = uv;
    if (horizontal)
        finalUv.y += offset * stepLength;
    else
        finalUv.x += offset * stepLength;
    return glm::vec4(glm::vec3(image.bilinear(finalUv)), center.w);
}

} // namespace

float fxaaLuma(const glm::vec3& displayLinear) {
    return std::sqrt(glm::dot(displayLinear, glm::vec3(0.299f, 0.587f, 0.114f)));
}

float fxaaSearchStep(int i) {
    return i < 5 ? 1.0f : i == 5 ? 1.5f : i < 10 ? 2.0f : i == 10 ? 4.0f : 8.0f;
}

std::vector<glm::vec4> fxaa(const std::vector<glm::vec4>& image, int width, int height) {
    const std::vector<float> luma = lumaImage(image);
    const Image source{{image, width, height}, {luma, width, height}, width, height};
    std::vector<glm::vec4> out(image.size());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            out[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] =
                fxaaPixel(source, x, y);
    return out;
}

} // namespace nacre::shading
