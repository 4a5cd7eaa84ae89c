#pragma once
// The course's procedural texture ("Bruit de Perlin ... sommes de bruit de Perlin à plusieurs
// échelles"): Ken Perlin's improved gradient noise (SIGGRAPH 2002, the reference Java code at
// mrl.nyu.edu/~perlin/noise/), with the permutation shuffled by a seed, and its fractal sum over
// octaves. Deterministic: the same seed gives the same values on every platform (the shuffle is our
// own Fisher-Yates over splitmix64, not std::shuffle, whose algorithm the standard leaves open).

#include "scene/Scene.h"

#include <array>
#include <cstdint>
#include <glm/glm.hpp>

namespace nacre::geometry {

class PerlinNoise {
  public:
    explicit PerlinNoise(std::uint32_t seed);

    // Perlin 2002 in 3D: C2 fade 6t^5 - 15t^4 + 10t^3, 12 edge gradients; 0 at every lattice point;
    // values in [-1, 1]. Periodic with period 256 in every axis (the permutation's size).
    double noise(double x, double y, double z) const;

    // The z = 0 slice, with the lattice wrapped every `periodX` / `periodY` cells when > 0 (so that a
    // texture made of it tiles).
    double noise2(double x, double y, std::int64_t periodX = 0, std::int64_t periodY = 0) const;

    // The fractal sum over `octaves` (frequency doubling, amplitude halving from 1), divided by the sum
    // of amplitudes and mapped to t = 0.5 + 0.5 * sum, clamped to [0, 1]. `uv` is scaled by `frequency`
    // lattice cells per unit; when the frequency is a whole number the result tiles the unit UV square.
    double fractal(glm::dvec2 uv, double frequency, int octaves) const;

  private:
    std::array<std::uint8_t, 512> permutation_{}; // the shuffled 0..255, twice (as the reference code)
};

// t in [0, 1] of the material parameters at `uv` (a new PerlinNoise per call: keep one for loops).
double perlinValue(const scene::PerlinNoiseParams& params, glm::dvec2 uv);

} // namespace nacre::geometry
