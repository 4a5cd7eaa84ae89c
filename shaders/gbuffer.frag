// G-buffer pass, fragment stage: evaluate the material's textures and factors once per pixel and
// store what the lighting pass needs (glTF 2.0 §3.9 materials; the layout in gbuffer_layout.glsl).
// FORWARD: the forward path instead shades the fragment here (forward_shading.glsl) with the same
// material values, clamped as the G-buffer stores them but not quantized.
#include "include/constants.glsl"
#include "include/gbuffer_layout.glsl"
#include "include/gbuffer_packing.glsl"
#include "include/vectors.glsl"
#include "include/specular_aa.glsl"

in vec3 vPosition;
in vec3 vNormal;
#ifdef HAS_TANGENTS
in vec4 vTangent;
#endif
#ifdef HAS_UV0
in vec2 vTexCoord0;
#endif
#ifdef HAS_UV1
in vec2 vTexCoord1;
#endif
#ifdef HAS_COLOR0
in vec4 vColor0;
#endif

// The material, baked at load into one std140 block per material (render::MaterialBlock, uploaded
// once by GpuScene; the layout is the same in every variant): glTF pbrMetallicRoughness and the
// extensions' factors, and per texture slot its TEXCOORD set and KHR_texture_transform matrix.
layout(std140, binding = MATERIAL_BLOCK) uniform Material {
    vec4 uBaseColorFactor;
    float uMetallicFactor;
    float uRoughnessFactor;
    float uNormalScale;
    float uOcclusionStrength;
    vec3 uEmission;            // emissiveFactor * KHR_materials_emissive_strength
    float uAlphaCutoff;
    float uIorF0;              // ((ior-1)/(ior+1))^2, KHR_materials_ior (0.04 for ior 1.5)
    vec3 uSpecularColorFactor; // KHR_materials_specular
    float uSpecularWeight;     // KHR_materials_specular specularFactor
    float uClearcoat;          // KHR_materials_clearcoat clearcoatFactor (0: no coat)
    float uClearcoatRoughness;
    float uClearcoatNormalScale;
    float uMaterialPadding;
    vec3 uSheenColor;          // KHR_materials_sheen sheenColorFactor (0: no sheen)
    float uSheenRoughness;
    vec4 uAnisotropy;          // KHR_materials_anisotropy: strength (0: none), cos and sin of the rotation
    vec4 uIridescence;         // KHR_materials_iridescence: factor (0: none), film index, thickness min, max
    int uTexCoord[MATERIAL_MAP_COUNT];
    mat3 uUvTransform[MATERIAL_MAP_COUNT]; // identity for a map without one (read with HAS_UV_TRANSFORM)
};

// Each texture's sampler, on its MATERIAL_*_UNIT.
layout(binding = MATERIAL_BASE_COLOR_UNIT) uniform sampler2D uBaseColorTexture;
layout(binding = MATERIAL_METAL_ROUGH_UNIT) uniform sampler2D uMetallicRoughnessTexture;
layout(binding = MATERIAL_NORMAL_UNIT) uniform sampler2D uNormalTexture;
layout(binding = MATERIAL_OCCLUSION_UNIT) uniform sampler2D uOcclusionTexture;
layout(binding = MATERIAL_EMISSIVE_UNIT) uniform sampler2D uEmissiveTexture;
layout(binding = MATERIAL_SPECULAR_UNIT) uniform sampler2D uSpecularTexture;
layout(binding = MATERIAL_SPECULAR_COLOR_UNIT) uniform sampler2D uSpecularColorTexture;
layout(binding = MATERIAL_CLEARCOAT_UNIT) uniform sampler2D uClearcoatTexture;
layout(binding = MATERIAL_CLEARCOAT_ROUGHNESS_UNIT) uniform sampler2D uClearcoatRoughnessTexture;
layout(binding = MATERIAL_CLEARCOAT_NORMAL_UNIT) uniform sampler2D uClearcoatNormalTexture;
layout(binding = MATERIAL_SHEEN_COLOR_UNIT) uniform sampler2D uSheenColorTexture;
layout(binding = MATERIAL_SHEEN_ROUGHNESS_UNIT) uniform sampler2D uSheenRoughnessTexture;
layout(binding = MATERIAL_ANISOTROPY_UNIT) uniform sampler2D uAnisotropyTexture;
layout(binding = MATERIAL_IRIDESCENCE_UNIT) uniform sampler2D uIridescenceTexture;
layout(binding = MATERIAL_IRIDESCENCE_THICKNESS_UNIT) uniform sampler2D uIridescenceThicknessTexture;

#ifdef FORWARD
#include "include/forward_shading.glsl"
#else
// The integer words of gbuffer_layout.glsl, packed by gbuffer_packing.glsl.
layout(location = GBUFFER_SURFACE) out uvec4 outSurface;
#ifdef WRITE_SPECULAR
layout(location = GBUFFER_SPECULAR) out uvec2 outSpecular;
#endif
#ifdef WRITE_EMISSION
layout(location = GBUFFER_EMISSION) out uvec2 outEmission;
#endif
#ifdef WRITE_COAT
layout(location = GBUFFER_COAT) out uvec2 outCoat;
#endif
#ifdef WRITE_SHEEN
layout(location = GBUFFER_SHEEN) out uint outSheen;
#endif
#ifdef WRITE_ANISOTROPY
layout(location = GBUFFER_ANISOTROPY) out uvec2 outAnisotropy;
#endif
#ifdef WRITE_IRIDESCENCE
layout(location = GBUFFER_IRIDESCENCE) out uvec2 outIridescence;
#endif
#ifdef WRITE_IDS
// A frame-level variant (FramePlan::geometryDefines): the draw's glTF node and material index.
layout(location = GBUFFER_IDS) out uvec2 outIds;
uniform uvec2 uIds;
#endif
#endif  // FORWARD

vec2 uvFor(int slot) {
    vec2 uv = vec2(0.0);
#ifdef HAS_UV0
    uv = vTexCoord0;
#endif
#ifdef HAS_UV1
    if (uTexCoord[slot] == 1) uv = vTexCoord1;
#endif
#ifdef HAS_UV_TRANSFORM
    return (uUvTransform[slot] * vec3(uv, 1.0)).xy;
#else
    return uv;
#endif
}

// The interpolated normal can vanish (opposite vertex normals) or be NaN-free but zero-length; fall
// back to the triangle's geometric normal, which screen-space derivatives always give.
vec3 surfaceNormal() {
    vec3 geometric = cross(dFdx(vPosition), dFdy(vPosition));
    vec3 n = dot(vNormal, vNormal) > MIN_NORMAL_LENGTH_SQUARED ? normalize(vNormal) : normalize(geometric);
#ifdef DOUBLE_SIDED
    // glTF 2.0 §3.9.6: back faces of double-sided materials are lit with the normal reversed.
    if (!gl_FrontFacing) n = -n;
#endif
    return n;
}

#ifdef HAS_TANGENTS
// The tangent frame at n (glTF 2.0 §3.9.3): the interpolated tangent made orthogonal to n, and the
// bitangent from the tangent's sign; a double-sided back face reverses both with the normal.
mat3 tangentFrame(vec3 n) {
    vec3 t = vTangent.xyz - n * dot(n, vTangent.xyz);
    t = dot(t, t) > MIN_NORMAL_LENGTH_SQUARED ? normalize(t) : anyPerpendicular(n);
    vec3 b = cross(n, t) * (vTangent.w < 0.0 ? -1.0 : 1.0);
#ifdef DOUBLE_SIDED
    if (!gl_FrontFacing) b = -b, t = -t;
#endif
    return mat3(t, b, n);
}

// A tangent-space normal map's normal: normalize(TBN * ((2 texel - 1) * (scale, scale, 1))), or n
// itself where that vanishes.
vec3 mappedNormal(vec3 n, vec3 texel, float scale) {
    vec3 mapped = texel * 2.0 - 1.0;
    mapped.xy *= scale;
    vec3 perturbed = tangentFrame(n) * mapped;
    return dot(perturbed, perturbed) > MIN_NORMAL_LENGTH_SQUARED ? normalize(perturbed) : n;
}
#endif

// GpuScene sets one of METALROUGH_MAP and METALROUGH_IN_ALPHA, never both; glslang's all-features
// check sets both, and the map itself is then sampled.
#if defined(METALROUGH_IN_ALPHA) && defined(METALROUGH_MAP)
#undef METALROUGH_IN_ALPHA
#endif
#if defined(UNLIT_MATERIAL) && !defined(FORWARD) && !(defined(WRITE_SPECULAR) && defined(WRITE_EMISSION))
#error "UNLIT_MATERIAL: the unlit surface needs the specular and emission targets (GpuScene's unlitVariant)"
#endif
#if defined(METALROUGH_IN_ALPHA) && !(defined(BASECOLOR_MAP) && defined(NORMAL_MAP) && defined(HAS_TANGENTS))
#error "METALROUGH_IN_ALPHA: the roughness and metallic are carried by the base color and normal maps"
#endif

void main() {
    vec4 baseColor = uBaseColorFactor;
#ifdef BASECOLOR_MAP
    vec4 baseColorTexel = texture(uBaseColorTexture, uvFor(0));
#ifdef METALROUGH_IN_ALPHA
    // The texel's alpha is the roughness (render/MetallicRoughnessInAlpha.h): only an OPAQUE material
    // is packed, whose alpha glTF ignores (§3.9.4).
    baseColor.rgb *= baseColorTexel.rgb;
#else
    baseColor *= baseColorTexel;
#endif
#endif
#ifdef HAS_COLOR0
    baseColor *= vColor0;
#endif
#ifdef ALPHA_MASK
    // glTF 2.0 §3.9.4: MASK renders the fragment fully opaque when alpha >= alphaCutoff, else drops it.
    if (baseColor.a < uAlphaCutoff) discard;
#endif
#ifdef WRITE_IDS
    outIds = uIds;
#endif

#ifdef UNLIT_MATERIAL
    // KHR_materials_unlit: the color is the radiance. The forward path outputs it as it is; the
    // G-buffer stores it as emission over a surface that reflects nothing: base color 0, metallic 0 and
    // specular weight 0 make every light's BRDF and the environment's term exactly 0 (brdf.glsl: both
    // Fresnel ends and the diffuse weight vanish), and ambient occlusion 0 drops the environment term
    // outright. No lighting variant, branch or target bit is needed for it; the lighting pass adds the
    // emission as it does for any emitter (half floats: 2^-11 relative, finer than the 8-bit color).
    vec3 unlitColor = clamp(baseColor.rgb, 0.0, MAX_EMISSION_GBUFFER);
#ifdef FORWARD
    shadeUnlit(unlitColor);
#else
    outSurface = uvec4(packNormal(surfaceNormal()), packUnorm2x16(vec2(1.0, 0.0)),
                       packBaseColorOcclusion(vec3(0.0), 0.0), floatBitsToUint(gl_FragCoord.z));
    outSpecular = packUnorm4x16(vec4(0.0));
    outEmission = packHalf3(unlitColor);
#ifdef WRITE_COAT
    outCoat = uvec2(packNormal(surfaceNormal()), 0u);  // no coat
#endif
#ifdef WRITE_SHEEN
    outSheen = 0u;  // no sheen
#endif
#ifdef WRITE_ANISOTROPY
    outAnisotropy = uvec2(packNormal(surfaceNormal()), 0u);  // no anisotropy
#endif
#ifdef WRITE_IRIDESCENCE
    outIridescence = packHalf3(vec3(0.0));  // no film
#endif
#endif
    return;
#endif

    float roughness = uRoughnessFactor;
    float metallic = uMetallicFactor;
#ifdef METALROUGH_MAP
    vec4 metallicRoughness = texture(uMetallicRoughnessTexture, uvFor(1));
    roughness *= metallicRoughness.g;
    metallic *= metallicRoughness.b;
#elif defined(METALROUGH_IN_ALPHA)
    roughness *= baseColorTexel.a;  // the metallic-roughness map's green (and the metallic below)
#endif

    vec3 geometricNormal = surfaceNormal();
    vec3 n = geometricNormal;
#if defined(NORMAL_MAP) && defined(HAS_TANGENTS)
    vec4 normalTexel = texture(uNormalTexture, uvFor(2));
#ifdef METALROUGH_IN_ALPHA
    metallic *= normalTexel.a;  // the metallic-roughness map's blue
#endif
    n = mappedNormal(n, normalTexel.xyz, uNormalScale);
#endif
#ifdef SPECULAR_AA
    // Specular anti-aliasing (specular_aa.glsl): the roughness widened by the interpolated normal's
    // variation across the pixel and by the spread the normal map's mip level averaged away.
    float specularAaKernel = geometricRoughnessKernel(dFdx(geometricNormal), dFdy(geometricNormal));
#if defined(NORMAL_MAP) && defined(HAS_TANGENTS)
    specularAaKernel += normalMapRoughnessKernel(length(normalTexel.xyz * 2.0 - 1.0), uNormalScale);
#endif
    roughness = specularAntialiasedRoughness(clamp(roughness, 0.0, 1.0), specularAaKernel);
#endif

#ifdef WRITE_COAT
    // KHR_materials_clearcoat: factor x texture R, roughness x texture G, and the coat's own normal: its
    // normal map over the geometric normal, or the geometric normal (the base's map does not apply).
    // A material without a coat writes factor 0 (the target is never cleared).
    float coatFactor = uClearcoat;
    float coatRoughness = uClearcoatRoughness;
#ifdef COAT_MAP
    coatFactor *= texture(uClearcoatTexture, uvFor(7)).r;
#endif
#ifdef COAT_ROUGHNESS_MAP
    coatRoughness *= texture(uClearcoatRoughnessTexture, uvFor(8)).g;
#endif
    vec3 coatNormal = geometricNormal;
#if defined(COAT_NORMAL_MAP) && defined(HAS_TANGENTS)
    coatNormal = mappedNormal(geometricNormal, texture(uClearcoatNormalTexture, uvFor(9)).xyz, uClearcoatNormalScale);
#endif
    vec2 coat = clamp(vec2(coatFactor, coatRoughness), 0.0, 1.0);
#ifndef FORWARD
    outCoat = uvec2(packNormal(coatNormal), packUnorm2x16(coat));
#endif
#endif

#ifdef WRITE_SHEEN
    // KHR_materials_sheen: color factor x texture RGB (sRGB), roughness factor x texture A. A material
    // without sheen writes color 0 (the target is never cleared).
    vec3 sheenColor = uSheenColor;
    float sheenRoughness = uSheenRoughness;
#ifdef SHEEN_COLOR_MAP
    vec4 sheenTexel = texture(uSheenColorTexture, uvFor(10));
    sheenColor *= sheenTexel.rgb;
#ifdef SHEEN_ROUGHNESS_IN_COLOR_MAP
    sheenRoughness *= sheenTexel.a;  // one image, the same coordinates: GpuScene's primitiveVariant
#endif
#endif
#ifdef SHEEN_ROUGHNESS_MAP
    sheenRoughness *= texture(uSheenRoughnessTexture, uvFor(11)).a;
#endif
    vec4 sheen = clamp(vec4(sheenColor, sheenRoughness), 0.0, 1.0);
#ifndef FORWARD
    outSheen = packBaseColorOcclusion(sheen.rgb, sheen.a);
#endif
#endif

#ifdef WRITE_ANISOTROPY
    // KHR_materials_anisotropy: the direction in tangent space, (1, 0) or the texture's RG mapped to
    // [-1, 1], rotated by the material's rotation, taken to the surface by the tangent frame about the
    // shading normal and made orthogonal to it; the strength is the factor times the texture's B. Without
    // tangents there is no direction: strength 0 (GpuScene samples no map then).
    float anisotropyStrength = 0.0;
    vec3 anisotropyDirection = anyPerpendicular(n);
#ifdef HAS_TANGENTS
    anisotropyStrength = uAnisotropy.x;
    vec2 direction = vec2(1.0, 0.0);
#ifdef ANISOTROPY_MAP
    vec3 anisotropyTexel = texture(uAnisotropyTexture, uvFor(12)).rgb;
    direction = anisotropyTexel.xy * 2.0 - 1.0;
    anisotropyStrength *= anisotropyTexel.z;
#endif
    direction = mat2(uAnisotropy.y, uAnisotropy.z, -uAnisotropy.z, uAnisotropy.y) * direction;
    vec3 towards = tangentFrame(n) * vec3(direction, 0.0);
    towards -= n * dot(n, towards);
    if (dot(towards, towards) > MIN_NORMAL_LENGTH_SQUARED) anisotropyDirection = normalize(towards);
    else anisotropyStrength = 0.0;  // a zero direction (texel (0.5, 0.5)): no stretch
#endif
    vec4 anisotropy = vec4(anisotropyDirection, clamp(anisotropyStrength, 0.0, 1.0));
#ifndef FORWARD
    outAnisotropy = uvec2(packNormal(anisotropy.xyz), packUnorm2x16(vec2(anisotropy.w, 0.0)));
#endif
#endif

#ifdef WRITE_IRIDESCENCE
    // KHR_materials_iridescence: factor x texture R; thickness mix(minimum, maximum, texture G), the
    // maximum without a texture (the extension's definition).
    float iridescenceFactor = uIridescence.x;
#ifdef IRIDESCENCE_MAP
    iridescenceFactor *= texture(uIridescenceTexture, uvFor(13)).r;
#endif
    float filmThickness = uIridescence.w;
#ifdef IRIDESCENCE_THICKNESS_MAP
    filmThickness = mix(uIridescence.z, uIridescence.w, texture(uIridescenceThicknessTexture, uvFor(14)).g);
#endif
    vec3 iridescence = vec3(clamp(iridescenceFactor, 0.0, 1.0), uIridescence.y, max(filmThickness, 0.0));
#ifndef FORWARD
    outIridescence = packHalf3(iridescence);
#endif
#endif

    float occlusion = 1.0;
#ifdef OCCLUSION_MAP
    // glTF 2.0: occlusion = 1 + strength * (texel.r - 1).
    occlusion = 1.0 + uOcclusionStrength * (texture(uOcclusionTexture, uvFor(3)).r - 1.0);
#endif

#ifndef FORWARD
    // w: the depth the depth test stored, bit for bit: the full-screen passes read it here, not from the
    // depth texture, which they test against (and one fetch less).
    outSurface = uvec4(packNormal(n), packUnorm2x16(clamp(vec2(roughness, metallic), 0.0, 1.0)),
                       packBaseColorOcclusion(baseColor.rgb, occlusion), floatBitsToUint(gl_FragCoord.z));
#endif

#ifdef WRITE_SPECULAR
    // KHR_materials_specular: dielectric F0 = min(F0(ior) * specularColor, 1), F90 = specular weight.
    vec3 specularColor = uSpecularColorFactor;
#ifdef SPECULAR_COLOR_MAP
    specularColor *= texture(uSpecularColorTexture, uvFor(6)).rgb;
#endif
    vec3 f0 = min(vec3(uIorF0) * specularColor, vec3(1.0));
    float weight = uSpecularWeight;
#ifdef SPECULAR_MAP
    weight *= texture(uSpecularTexture, uvFor(5)).a;
#endif
#ifndef FORWARD
    outSpecular = packUnorm4x16(vec4(f0, weight));
#endif
#endif

#ifdef WRITE_EMISSION
    vec3 emission = uEmission;
#ifdef EMISSIVE_MAP
    emission *= texture(uEmissiveTexture, uvFor(4)).rgb;
#endif
#ifndef FORWARD
    outEmission = packHalf3(emission);
#endif
#endif

#ifdef FORWARD
    // What the lighting pass would read back from the G-buffer, before its quantization.
    MaterialInputs material;
    material.baseColor = clamp(baseColor.rgb, 0.0, 1.0);
    material.perceptualRoughness = clamp(roughness, 0.0, 1.0);
    material.metallic = clamp(metallic, 0.0, 1.0);
#ifdef WRITE_SPECULAR
    material.dielectricF0 = clamp(f0, 0.0, 1.0);
    material.specularWeight = clamp(weight, 0.0, 1.0);
#else
    material.dielectricF0 = vec3(DEFAULT_DIELECTRIC_F0);
    material.specularWeight = 1.0;
#endif
    vec3 emitted = vec3(0.0);
#ifdef WRITE_EMISSION
    emitted = min(emission, vec3(MAX_EMISSION_GBUFFER));
#endif
#ifdef UNLIT
    shadeUnlit(baseColor.rgb);
#else
#ifdef HAS_LAYERS
    LayerInputs layerInputs;
#ifdef WRITE_COAT
    layerInputs.coatFactorRoughness = coat;
    layerInputs.coatNormal = coatNormal;
#endif
#ifdef WRITE_SHEEN
    layerInputs.sheenColorRoughness = sheen;
#endif
#ifdef WRITE_ANISOTROPY
    layerInputs.anisotropy = anisotropy;
#endif
#ifdef WRITE_IRIDESCENCE
    layerInputs.iridescence = iridescence;
#endif
    shadeForward(vPosition, n, material, emitted, clamp(occlusion, 0.0, 1.0), layerInputs);
#else
    shadeForward(vPosition, n, material, emitted, clamp(occlusion, 0.0, 1.0));
#endif
#endif
#endif
}
