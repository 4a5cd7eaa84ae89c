#include "shading/SheenAlbedo.h"

#include "shading/Constants.h"
#include "shading/Sheen.h"

#include <algorithm>
#include <cmath>

namespace nacre::shading {

float integrateSheenAlbedo(float NdotV, float roughness, int samples) {
    // The view in the xz plane over n = +z; the lobe terms are Sheen.cpp's. Lambda(N.L) and V depend on
    // theta only, D_Charlie on theta and phi: the inner loop pays one pow a point.
    const float clampedNdotV = std::clamp(NdotV, MIN_N_DOT_V, 1.0f);
    const float r = std::clamp(roughness, MIN_SHEEN_ROUGHNESS, 1.0f);
    const float alpha = r * r;
    const vec3 v(std::sqrt(1.0f - clampedNdotV * clampedNdotV), 0.0f, clampedNdotV);
    const float fitAtHalf = lambdaSheenNumericHelper(0.5f, alpha);
    const float lambdaV = lambdaSheen(clampedNdotV, alpha, fitAtHalf);
    const int thetaSteps = samples, phiSteps = 2 * samples;
    const double dTheta = 0.5 * static_cast<double>(PI) / thetaSteps;
    const double dPhi = static_cast<double>(PI) / phiSteps;
    double sum = 0.0;
    for (int i = 0; i < thetaSteps; ++i) {
        const double theta = (i + 0.5) * dTheta;
        const float NdotL = static_cast<float>(std::cos(theta));
        const float sinTheta = static_cast<float>(std::sin(theta));
        const float visibility = V_Sheen(clampedNdotV, NdotL, lambdaV, lambdaSheen(NdotL, alpha, fitAtHalf));
        double row = 0.0;
        for (int j = 0; j < phiSteps; ++j) {
            const double phi = (j + 0.5) * dPhi;
            const vec3 l(sinTheta * static_cast<float>(std::cos(phi)),
                         sinTheta * static_cast<float>(std::sin(phi)), NdotL);
            const float NdotH = std::clamp((clampedNdotV + NdotL) / glm::length(v + l), 0.0f, 1.0f);
            row += D_Charlie(NdotH, alpha);
        }
        sum += row * visibility * NdotL * sinTheta;
    }
    return static_cast<float>(2.0 * sum * dTheta * dPhi); // both halves of phi
}

std::vector<float> computeSheenAlbedoTable(int size, int samples) {
    std::vector<float> table(static_cast<std::size_t>(size * size));
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            table[static_cast<std::size_t>(j * size + i)] = std::min(
                integrateSheenAlbedo((static_cast<float>(i) + 0.5f) / static_cast<float>(size),
                                     (static_cast<float>(j) + 0.5f) / static_cast<float>(size), samples),
                1.0f);
    return table;
}

const std::vector<float>& sheenAlbedoTable() {
    static const std::vector<float> table = computeSheenAlbedoTable(SHEEN_ALBEDO_SIZE, SHEEN_ALBEDO_SAMPLES);
    return table;
}

float lookUpSheenAlbedo(const std::vector<float>& table, int size, float NdotV, float roughness) {
    // GL_LINEAR at (u, v): texel coordinates u size - 0.5, the two nearest texels weighted by the
    // fraction, indices clamped to the edge.
    const auto axis = [size](float coordinate, int& i0, int& i1, float& fraction) {
        const float x = std::clamp(coordinate, 0.0f, 1.0f) * static_cast<float>(size) - 0.5f;
        const float base = std::floor(x);
        fraction = x - base;
        i0 = std::clamp(static_cast<int>(base), 0, size - 1);
        i1 = std::clamp(static_cast<int>(base) + 1, 0, size - 1);
    };
    int x0, x1, y0, y1;
    float fx, fy;
    axis(NdotV, x0, x1, fx);
    axis(roughness, y0, y1, fy);
    const auto at = [&](int x, int y) { return table[static_cast<std::size_t>(y * size + x)]; };
    const float top = at(x0, y0) + (at(x1, y0) - at(x0, y0)) * fx;
    const float bottom = at(x0, y1) + (at(x1, y1) - at(x0, y1)) * fx;
    return top + (bottom - top) * fy;
}

float sheenAlbedo(float NdotV, float roughness) {
    return lookUpSheenAlbedo(sheenAlbedoTable(), SHEEN_ALBEDO_SIZE, NdotV, roughness);
}

} // namespace nacre::shading
