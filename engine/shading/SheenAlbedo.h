#pragma once
// The sheen lobe's directional albedo E(N.V, r) = integral over the hemisphere of
// D_Charlie V_Sheen (N.L) dl, sheen color 1 (Sheen.h): what KHR_materials_sheen's albedo scaling takes
// from the base, and the split sum's albedo of the sheen's environment term. A table of
// SHEEN_ALBEDO_SIZE^2 values at the cell centers (N.V along a row, the clamped sheen roughness down the
// columns), read on the GPU with bilinear filtering (sheen_albedo.glsl) and here by the same
// interpolation (sheenAlbedo), so that the CPU twin and the shaders agree.

#include <vector>

namespace nacre::shading {

// E(NdotV, roughness) by the midpoint rule: `samples` steps of theta_l in [0, pi/2] times 2 `samples`
// steps of phi in [0, pi] (the lobe is symmetric about the plane of n and v), each weighted by its
// solid angle sin(theta) dtheta dphi. The roughness is clamped as prepareSheenPoint clamps it.
float integrateSheenAlbedo(float NdotV, float roughness, int samples);

// size x size values of min(integrateSheenAlbedo, 1): column i at N.V = (i + 0.5) / size, row j at
// roughness (j + 0.5) / size. The lobe, its visibility clamped at 1 as the extension's reference code
// clamps it, reflects more than it receives towards grazing views at low roughness (E = 1.53 at
// N.V = 0.01 and r = 0.07, above 1 below N.V ~ 0.06 for r <= 0.15; docs/shading.md): stored as 1, the
// base under it keeps 1 - max3(color) E >= 0 and no light ever subtracts.
std::vector<float> computeSheenAlbedoTable(int size, int samples);

// The engine's table (SHEEN_ALBEDO_SIZE, SHEEN_ALBEDO_SAMPLES), computed once per process when first
// asked for (about 30 ms on the developers' machine; only scenes with sheen ask).
const std::vector<float>& sheenAlbedoTable();

// A size x size table read as OpenGL's GL_LINEAR filter with GL_CLAMP_TO_EDGE reads it at texture
// coordinates (NdotV, roughness).
float lookUpSheenAlbedo(const std::vector<float>& table, int size, float NdotV, float roughness);
// lookUpSheenAlbedo of the engine's table: the CPU side of sheen_albedo.glsl's sheenAlbedo.
float sheenAlbedo(float NdotV, float roughness);

} // namespace nacre::shading
