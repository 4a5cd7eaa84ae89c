#ifndef NACRE_SH_GLSL
#define NACRE_SH_GLSL
// Diffuse environment light from spherical harmonics (Ramamoorthi & Hanrahan 2001). The CPU folds the
// clamped-cosine coefficients A_l, the window w_l, 1/pi and the basis normalization into uShIrradiance
// (shading::shaderIrradianceCoefficients), so the sum below is E(n) / pi directly. CPU twin:
// shading::shIrradianceOverPi (same recurrence, line for line).

layout(std140, binding = 1) uniform EnvironmentSh {
    vec4 uShIrradiance[81];  // (order + 1)^2 used, index l*l + l + m
    int uShOrder;
};

vec3 shIrradianceOverPi(vec3 n) {
    float cosM = 1.0f, sinM = 0.0f, pmm = 1.0f;
    vec3 sum = vec3(0.0f);
    for (int m = 0; m <= uShOrder; ++m) {
        if (m > 0) {
            float nextCos = cosM * n.x - sinM * n.y;
            sinM = cosM * n.y + sinM * n.x;
            cosM = nextCos;
            pmm *= 2.0f * float(m) - 1.0f;
        }
        float previous = 0.0f, current = pmm;
        for (int l = m; l <= uShOrder; ++l) {
            if (l == m + 1) {
                previous = current;
                current = n.z * (2.0f * float(m) + 1.0f) * pmm;
            } else if (l > m + 1) {
                float next = ((2.0f * float(l) - 1.0f) * n.z * current - (float(l) + float(m) - 1.0f) * previous) /
                             float(l - m);
                previous = current;
                current = next;
            }
            int base = l * l + l;
            if (m == 0) {
                sum += uShIrradiance[base].rgb * current;
            } else {
                sum += uShIrradiance[base + m].rgb * (current * cosM);
                sum += uShIrradiance[base - m].rgb * (current * sinM);
            }
        }
    }
    return sum;
}

#endif

#ifdef ENV_SPECULAR_SH
#ifndef NACRE_SH_SPECULAR_GLSL
#define NACRE_SH_SPECULAR_GLSL
// Specular environment light from SH alone (rough scenes; environment/SpecularSh.h): the radiance
// coefficients with their basis normalization folded in, and g_l(r), the GGX lobe's Legendre
// moments, tabulated at r = i / 15 for l <= 8.
layout(std140, binding = 2) uniform EnvironmentShRadiance {
    vec4 uShRadiance[81];
    vec4 uGgxZonal[16 * 9 / 4];  // [step * 9 + l], packed four to a vec4
};

float ggxZonal(int step, int l) {
    int i = step * 9 + l;
    return uGgxZonal[i / 4][i % 4];
}

vec3 specularFromSh(vec3 r, float roughness) {
    float x = clamp(roughness, 0.0f, 1.0f) * 15.0f;
    int step = min(int(x), 14);
    float t = x - float(step);
    float band[9];
    for (int l = 0; l <= uShOrder; ++l) band[l] = mix(ggxZonal(step, l), ggxZonal(step + 1, l), t);
    float cosM = 1.0f, sinM = 0.0f, pmm = 1.0f;
    vec3 sum = vec3(0.0f);
    for (int m = 0; m <= uShOrder; ++m) {
        if (m > 0) {
            float nextCos = cosM * r.x - sinM * r.y;
            sinM = cosM * r.y + sinM * r.x;
            cosM = nextCos;
            pmm *= 2.0f * float(m) - 1.0f;
        }
        float previous = 0.0f, current = pmm;
        for (int l = m; l <= uShOrder; ++l) {
            if (l == m + 1) {
                previous = current;
                current = r.z * (2.0f * float(m) + 1.0f) * pmm;
            } else if (l > m + 1) {
                float next = ((2.0f * float(l) - 1.0f) * r.z * current - (float(l) + float(m) - 1.0f) * previous) /
                             float(l - m);
                previous = current;
                current = next;
            }
            int base = l * l + l;
            if (m == 0) {
                sum += uShRadiance[base].rgb * (band[l] * current);
            } else {
                sum += uShRadiance[base + m].rgb * (band[l] * current * cosM);
                sum += uShRadiance[base - m].rgb * (band[l] * current * sinM);
            }
        }
    }
    return max(sum, vec3(0.0f));
}
#endif
#endif
