#ifndef NACRE_SH_GLSL
#define NACRE_SH_GLSL
// Diffuse environment light from spherical harmonics (Ramamoorthi & Hanrahan 2001). The CPU folds the
// clamped-cosine coefficients A_l, the window w_l, 1/pi and the basis normalization into uShIrradiance
// (shading::shaderIrradianceCoefficients), so the sum below is E(n) / pi directly. CPU twin:
// shading::shIrradianceOverPi (same recurrence, line for line).

layout(std140, binding = ENV_SH_BLOCK) uniform EnvironmentSh {
    vec4 uShIrradiance[81];  // (order + 1)^2 used, index l*l + l + m
    int uShOrder;
};

// SH_ORDER (environmentVariant): the order compiled in, so that the loops below unroll.
#ifdef SH_ORDER
#define SH_LOOP_ORDER SH_ORDER
#else
#define SH_LOOP_ORDER uShOrder
#endif
// SH_FLAT_INPUTS (order 2 or less, where the GL has room): the lighting pass takes the nine irradiance
// coefficients from screen_pass.vert as flat inputs: a uniform block's loads cost lane by lane in a
// fragment shader on llvmpipe (screen_pass.vert).
#if defined(SCREEN_PASS_INPUTS) && defined(SH_FLAT_INPUTS)
#define SH_IRRADIANCE_FROM_VERTEX_STAGE
flat in vec3 vShIrradiance[9];
#define SH_IRRADIANCE(i) vShIrradiance[i]
#else
#define SH_IRRADIANCE(i) uShIrradiance[i].rgb
#endif

#ifdef ENV_SPECULAR_SH
layout(std140, binding = ENV_SH_RADIANCE_BLOCK) uniform EnvironmentShRadiance {
    vec4 uShRadiance[81];        // radiance coefficients times the basis normalization
    vec4 uGgxZonal[16 * 9 / 4];  // g_l(r) at r = i / 15, [step * 9 + l], packed four to a vec4
};
#endif

// sum_lm band[l] c_lm P~_l^m(d.z) Re/Im((d.x + i d.y)^m): the Legendre recurrence of
// math::evaluateSh, with the normalization folded into the coefficients c. `radiance` selects the
// specular block's coefficients (ENV_SPECULAR_SH) instead of the irradiance block's.
vec3 shWeightedSum(vec3 d, float band[9], bool radiance) {
    float cosM = 1.0f, sinM = 0.0f, pmm = 1.0f;
    vec3 sum = vec3(0.0f);
    for (int m = 0; m <= SH_LOOP_ORDER; ++m) {
        if (m > 0) {
            float nextCos = cosM * d.x - sinM * d.y;
            sinM = cosM * d.y + sinM * d.x;
            cosM = nextCos;
            pmm *= 2.0f * float(m) - 1.0f;
        }
        float previous = 0.0f, current = pmm;
        for (int l = m; l <= SH_LOOP_ORDER; ++l) {
            if (l == m + 1) {
                previous = current;
                current = d.z * (2.0f * float(m) + 1.0f) * pmm;
            } else if (l > m + 1) {
                float next = ((2.0f * float(l) - 1.0f) * d.z * current - (float(l) + float(m) - 1.0f) * previous) /
                             float(l - m);
                previous = current;
                current = next;
            }
            int base = l * l + l;
            float w = band[l] * current;
#ifdef ENV_SPECULAR_SH
            vec3 c0 = radiance ? uShRadiance[base].rgb : SH_IRRADIANCE(base);
            vec3 cPlus = radiance ? uShRadiance[base + m].rgb : SH_IRRADIANCE(base + m);
            vec3 cMinus = radiance ? uShRadiance[base - m].rgb : SH_IRRADIANCE(base - m);
#else
            vec3 c0 = SH_IRRADIANCE(base), cPlus = SH_IRRADIANCE(base + m), cMinus = SH_IRRADIANCE(base - m);
#endif
            if (m == 0) sum += c0 * w;
            else sum += cPlus * (w * cosM) + cMinus * (w * sinM);
        }
    }
    return sum;
}

// E(n) / pi (not clamped). CPU twin: shading::shIrradianceOverPi.
vec3 shIrradianceOverPi(vec3 n) {
    float ones[9] = float[9](1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f);
    return shWeightedSum(n, ones, false);
}

#ifdef ENV_SPECULAR_SH
float ggxZonal(int step, int l) {
    int i = step * 9 + l;
    return uGgxZonal[i / 4][i % 4];
}

// The GGX-prefiltered radiance along r from SH alone (environment::specularFromSh is its CPU twin).
vec3 specularFromSh(vec3 r, float roughness) {
    float x = clamp(roughness, 0.0f, 1.0f) * 15.0f;
    int step = min(int(x), 14);
    float t = x - float(step);
    float band[9];
    for (int l = 0; l < 9; ++l) band[l] = mix(ggxZonal(step, l), ggxZonal(step + 1, l), t);
    return max(shWeightedSum(r, band, true), vec3(0.0f));
}
#endif

#endif
