// Nacre's shading constants: THE single list, read by both languages.
//  - GLSL: the shader loader defines NACRE_CONSTANT(type, name, value) as `const type name = value;`
//    before including this file (see engine/gl/ShaderSource.cpp).
//  - C++: engine/shading/Constants.h defines it as `inline constexpr type name = value;` in namespace
//    nacre::shading.
// Only comments and NACRE_CONSTANT lines belong here; values must be literals valid in both
// languages. docs/shading.md explains each constant and the error it introduces.

// ---- Numbers ------------------------------------------------------------------------------------

NACRE_CONSTANT(float, PI, 3.14159265358979)

// ---- BRDF clamps (brdf.glsl, engine/shading/Brdf*.h) ----------------------------------------------

// Smallest perceptual roughness shaded. alpha = r^2 and D's peak is 1 / (pi alpha^2) = 1 / (pi r^4).
// At r = 0.045, alpha^2 = 4.1e-6: D's denominator at N.H = 1, (N.H^2 (alpha^2 - 1) + 1)^2, is then
// computed from 1 + (alpha^2 - 1) with an fp32 rounding of ~3e-8 on a result of 4.1e-6, i.e. D's
// peak (7.8e4) is exact to ~1.5%; below r ~ 0.016 that sum rounds to 0 and D becomes infinite. The
// peak times V (0.25 at normal incidence) stays below the fp16 maximum 65504, so one light of unit
// irradiance on a mirror cannot overflow a half-float HDR target. Same value as Filament's
// non-mobile MIN_PERCEPTUAL_ROUGHNESS (shaders/src/common_material.fs; its mobile fp16 value is
// 0.089), here for the fp32 reason above.
NACRE_CONSTANT(float, MIN_PERCEPTUAL_ROUGHNESS, 0.045)
// N.V is clamped to this before V_SmithGGXCorrelated: at grazing view (N.V -> 0, or < 0 with normal
// maps) the visibility term grows as 1 / N.V; 1e-4 bounds it while changing N.V only for views within
// 0.006 degrees of the horizon (Filament's clampNoV, shaders/src/common_material.fs, after Neubelt &
// Pettineo 2013, "Crafting a Next-gen Material Pipeline for The Order: 1886").
NACRE_CONSTANT(float, MIN_N_DOT_V, 1e-4)
// v + l shorter than this (v and l opposite, only possible with one of them below the horizon) has no
// direction; the half vector is then taken as n (the contribution is zero anyway, as N.L <= 0).
NACRE_CONSTANT(float, MIN_HALF_VECTOR_LENGTH, 1e-6)

// ---- Punctual lights (lights.glsl, engine/shading/Lights.h) ---------------------------------------

// Distances to a punctual light are clamped to 1 cm: a real light has a size, and 1 / d^2 diverges at
// the light's position. Frostbite's choice ("Moving Frostbite to Physically Based Rendering 3.0",
// Lagarde & de Rousiers 2014, punctual lights). It bounds the inverse square factor by
// 1 / 0.01^2 = 1e4, so the irradiance from a light of intensity I candela is at most 1e4 I lux.
NACRE_CONSTANT(float, MIN_LIGHT_DISTANCE, 0.01)
// The course's attenuation 1 / (kc + kl d + kq d^2) is evaluated with the denominator clamped to
// this: a light with kc = kl = kq = 0, or a point at d = 0 with kc = 0, stays finite. Equal to
// MIN_LIGHT_DISTANCE^2 so that (kc, kl, kq) = (0, 0, 1) gives exactly inverseSquareAttenuation.
NACRE_CONSTANT(float, MIN_CLASSIC_ATTENUATION_DENOMINATOR, 1e-4)
// KHR_lights_punctual's spot falloff divides by cos(inner) - cos(outer); the specification's sample
// code clamps that difference to 0.001 so that inner == outer gives a (very steep) ramp, not a NaN.
NACRE_CONSTANT(float, MIN_SPOT_COS_DIFFERENCE, 0.001)
// Below this squared length, a direction given to spotAttenuation is taken as zero (cos = 0).
NACRE_CONSTANT(float, MIN_DIRECTION_LENGTH_SQUARED, 1e-24)
// A punctual light's radius of influence (lightRadius, docs/lights.md): without a range, the distance
// where its illuminance falls to LIGHT_CUTOFF_RADIANCE * pi * 2^-EV lux, i.e. where it adds at most
// LIGHT_CUTOFF_RADIANCE (times 2^-EV) of radiance to a white Lambertian surface. 1/4096 of the radiance
// that exposure maps to display white: under the default PBR Neutral tone mapper (x - 6.25 x^2 near
// black) it changes no 8-bit value; without tone mapping it is 0.8 of the darkest sRGB step.
NACRE_CONSTANT(float, LIGHT_CUTOFF_RADIANCE, 0.000244140625)
// intensity / cutoff is clamped to this (an infinite intensity, or a cut-off of 0, gives a finite
// radius); its square root, 1.8e19 m, is as good as infinite.
NACRE_CONSTANT(float, MAX_LIGHT_THRESHOLD, 3.4e38)
// The radius of a light that never falls below the cut-off (kl = kq = 0, or a denominator that falls).
NACRE_CONSTANT(float, MAX_LIGHT_RADIUS, 1e30)
// Tiled light culling (light_cull.comp): 8 x 8 pixel tiles (16 x 16 tiles' lists were 33 % longer
// with 4096 lights, 11.1 against 8.3 lights a pixel, and the lighting pass pays per listed light), each
// list as long as the frame's largest candidate count (CPU binning) and at most MAX_LIGHTS_PER_TILE
// (a tile that reaches more keeps the first ones and is counted in lights.tiles_overflowed);
// scenes with more than MAX_CULLED_LIGHTS lights are shaded without culling (the bound that the tests
// cover). One invocation culls one tile, LIGHT_CULL_TILES_PER_GROUP tiles of a row per work group (the
// SIMD width llvmpipe runs a group with on AVX2: one vector, no barrier).
NACRE_CONSTANT(int, LIGHT_TILE_SIZE, 8)
NACRE_CONSTANT(int, LIGHT_CULL_TILES_PER_GROUP, 8)
NACRE_CONSTANT(int, MAX_LIGHTS_PER_TILE, 1024)
// A tile's list starts with a header of 4 uints (count, covered pixels, 2 unused) and its indices fill
// whole groups of 4, so that the lighting pass reads them 4 at a time, as RGBA32UI texels of a buffer
// texture (TILE_LISTS_UNIT): llvmpipe loads a storage buffer lane by lane and component by component,
// with a bounds check each, and the one-uint loads cost the 4096-light lighting pass 30 of its 85 ms
// (docs/performance.md); an integer texel is one unconverted fetch.
NACRE_CONSTANT(int, TILE_LIST_HEADER_UINTS, 4)
NACRE_CONSTANT(int, MAX_CULLED_LIGHTS, 8192)
// A frame shaded without tiled culling and with at most MAX_FIXED_LIGHT_COUNT lights compiles its light
// count in (FIXED_LIGHT_COUNT = n, one variant per count): the loop unrolls and each light's fields
// load from constant offsets. llvmpipe otherwise gathers them lane by lane, since it cannot tell the
// loop's index is the same in every lane: one light's lighting pass then costs 21.6 ms instead of
// 17.8 ms at 1280x720 (docs/lights.md). Above 8 lights tiled culling takes over (Renderer.h).
NACRE_CONSTANT(int, MAX_FIXED_LIGHT_COUNT, 8)
// The lights are read through a buffer texture (texels over the light buffer, 5 per GpuLight) rather
// than a storage buffer: llvmpipe loads a storage-buffer element lane by lane, with a bounds check
// each, where a texel fetch gathers the lanes at once; with 4096 lights the lighting pass took 13 %
// less time in nacre-bench (docs/lights.md). The texels are RGBA32UI, the floats' bits: an integer
// texel is fetched without a format conversion (docs/performance.md).
NACRE_CONSTANT(int, LIGHT_TEXELS_PER_LIGHT, 5)
// Texture units beyond the G-buffer's (0-4) and the materials' (0-6, gbuffer.frag): the light texels, the
// environment's prefiltered cube and DFG table (the forward path samples them beside the materials').
NACRE_CONSTANT(int, LIGHT_TEXELS_UNIT, 7)
NACRE_CONSTANT(int, ENV_SPECULAR_UNIT, 8)
NACRE_CONSTANT(int, ENV_DFG_UNIT, 9)
// The cull pass's spheres of influence (light_cull.comp): one RGBA32UI texel of float bits per light.
// The tiles' light lists, as lighting.frag reads them (TILE_LIST_HEADER_UINTS).
NACRE_CONSTANT(int, LIGHT_SPHERES_UNIT, 10)
NACRE_CONSTANT(int, TILE_LISTS_UNIT, 11)

// ---- Binding points (every texture unit, image unit and buffer binding, named once) -------------
// The G-buffer's units (GBUFFER_DEPTH ... GBUFFER_EMISSION, 0-4) are in gbuffer_layout.glsl, where
// they double as the fragment output locations.

// The material maps (gbuffer.frag), in the order of the material block's texture slots.
NACRE_CONSTANT(int, MATERIAL_BASE_COLOR_UNIT, 0)
NACRE_CONSTANT(int, MATERIAL_METAL_ROUGH_UNIT, 1)
NACRE_CONSTANT(int, MATERIAL_NORMAL_UNIT, 2)
NACRE_CONSTANT(int, MATERIAL_OCCLUSION_UNIT, 3)
NACRE_CONSTANT(int, MATERIAL_EMISSIVE_UNIT, 4)
NACRE_CONSTANT(int, MATERIAL_SPECULAR_UNIT, 5)
NACRE_CONSTANT(int, MATERIAL_SPECULAR_COLOR_UNIT, 6)
// KHR_materials_clearcoat's maps: slots 7-9 of the material block, on units past those the forward
// path's lights and environment take (7-9) and the morph deltas (12).
NACRE_CONSTANT(int, MATERIAL_CLEARCOAT_UNIT, 13)
NACRE_CONSTANT(int, MATERIAL_CLEARCOAT_ROUGHNESS_UNIT, 14)
NACRE_CONSTANT(int, MATERIAL_CLEARCOAT_NORMAL_UNIT, 15)
// KHR_materials_sheen's maps: slots 10-11, past the 16 units GL 4.5 guarantees a stage (llvmpipe and
// the desktop drivers give 32); GpuScene refuses a sheen scene on a context with fewer (its message
// names GL_MAX_TEXTURE_IMAGE_UNITS). The sheen's directional albedo table (sheen_albedo.glsl) has its
// own unit, the same in the lighting passes and the forward path.
NACRE_CONSTANT(int, MATERIAL_SHEEN_COLOR_UNIT, 16)
NACRE_CONSTANT(int, MATERIAL_SHEEN_ROUGHNESS_UNIT, 17)
NACRE_CONSTANT(int, SHEEN_ALBEDO_UNIT, 18)
// KHR_materials_anisotropy's map (direction RG, strength B): slot 12.
NACRE_CONSTANT(int, MATERIAL_ANISOTROPY_UNIT, 19)
// KHR_materials_iridescence's maps (factor R, thickness G): slots 13-14.
NACRE_CONSTANT(int, MATERIAL_IRIDESCENCE_UNIT, 20)
NACRE_CONSTANT(int, MATERIAL_IRIDESCENCE_THICKNESS_UNIT, 21)
NACRE_CONSTANT(int, MATERIAL_MAP_COUNT, 15)
// The image a full-screen pass or a compute pass transforms: display_resolve.frag's radiance, the
// environment's equirectangular map and prefilter source; and the image unit a compute pass writes.
NACRE_CONSTANT(int, SOURCE_IMAGE_UNIT, 0)
// FXAA's luma image (fxaa_luma.frag writes it; fxaa_edges.frag and fxaa.frag read it).
NACRE_CONSTANT(int, FXAA_LUMA_UNIT, 1)
NACRE_CONSTANT(int, TARGET_IMAGE_UNIT, 0)
// Shader storage buffers: the tiles' light lists and their statistics (light_cull.comp writes them,
// lighting.frag reads the lists), the CPU's light bins (light_cull.comp reads them).
NACRE_CONSTANT(int, TILE_LISTS_BINDING, 1)
NACRE_CONSTANT(int, TILE_STATS_BINDING, 2)
NACRE_CONSTANT(int, LIGHT_BINS_BINDING, 3)
// The viewer's channel range (channel_range.comp writes it, channel_view.frag reads it).
NACRE_CONSTANT(int, CHANNEL_RANGE_BINDING, 4)
// Motion (gbuffer.vert, render::DrawUploadPass): the draw's camera-relative skin matrices (a uniform
// block: llvmpipe reads a uniform array indexed per vertex twice as fast as a storage buffer, measured
// in docs/motion.md), at most MAX_SKIN_JOINTS (16 KiB, the least GL 4.5 guarantees a block); the
// draw's active morph targets as (target, weight) pairs, at most MAX_MORPH_TARGETS (a uniform block too,
// for the same reason: the morphed grid of docs/motion.md went from 1.64x to 1.26x its baked pass); the
// morph displacements' buffer texture.
NACRE_CONSTANT(int, SKIN_MATRICES_BLOCK, 5)
NACRE_CONSTANT(int, MAX_SKIN_JOINTS, 256)
NACRE_CONSTANT(int, MORPH_WEIGHTS_BLOCK, 6)
NACRE_CONSTANT(int, MAX_MORPH_TARGETS, 2048)
NACRE_CONSTANT(int, MORPH_DELTAS_UNIT, 12)
// EXT_mesh_gpu_instancing (gbuffer.vert's HAS_INSTANCES): the instances' camera-relative model matrices.
NACRE_CONSTANT(int, INSTANCE_MATRICES_BINDING, 7)
// Uniform blocks: the environment's SH irradiance and SH radiance (sh.glsl).
NACRE_CONSTANT(int, ENV_SH_BLOCK, 1)
NACRE_CONSTANT(int, ENV_SH_RADIANCE_BLOCK, 2)
// The material's factors and texture slots (gbuffer.frag, render::MaterialBlock).
NACRE_CONSTANT(int, MATERIAL_BLOCK, 3)

// ---- Tone mapping and color (tonemap.glsl, engine/shading/Tonemap.h, ColorSpace.h) ---------------

// Tone mappers clamp their input to [0, MAX_TONEMAP_INPUT] first: Inf (or a huge value whose square
// overflows) would make Inf / Inf = NaN in the curves. 65504 is the largest half float (an RGBA16F HDR
// target cannot hold more); both curves are saturated there to within 1e-6 of their limit.
NACRE_CONSTANT(float, MAX_TONEMAP_INPUT, 65504.0)
// Khronos PBR Neutral (KhronosGroup/ToneMapping, PBR_Neutral/README.md and pbrNeutral.glsl): the
// curve is linear (identity after the offset) up to startCompression = 0.8 - 0.04, then compresses.
NACRE_CONSTANT(float, PBR_NEUTRAL_START_COMPRESSION, 0.76)
NACRE_CONSTANT(float, PBR_NEUTRAL_DESATURATION, 0.15)
// The offset the curve subtracts in the linear part, the 4% Fresnel reflectance of a default glTF
// dielectric at normal incidence, so that a base color lit by a unit white light reads back exactly;
// below PBR_NEUTRAL_OFFSET_KNEE of the darkest channel the offset tapers to 0 as x - 6.25 x^2.
NACRE_CONSTANT(float, PBR_NEUTRAL_OFFSET, 0.04)
NACRE_CONSTANT(float, PBR_NEUTRAL_OFFSET_KNEE, 0.08)
// The taper's coefficient, 1 / (4 PBR_NEUTRAL_OFFSET) = 6.25: x - 6.25 x^2 reaches the offset 0.04
// with zero slope at the knee x = 0.08, so the offset is C1-continuous.
NACRE_CONSTANT(float, PBR_NEUTRAL_OFFSET_TAPER, 6.25)
// ACES (Hill fit): the glTF Sample Viewer's "ACES Hill exposure boost" variant divides the input by
// 0.6 before the fit (three.js PR 19621): the fit is calibrated for a darker reference exposure.
NACRE_CONSTANT(float, ACES_EXPOSURE_BOOST_DIVISOR, 0.6)
// sRGB transfer function, IEC 61966-2-1:1999 §5.2 (OETF) and §5.3 (EOTF).
NACRE_CONSTANT(float, SRGB_LINEAR_THRESHOLD, 0.0031308)
NACRE_CONSTANT(float, SRGB_ENCODED_THRESHOLD, 0.04045)
NACRE_CONSTANT(float, SRGB_LINEAR_SLOPE, 12.92)
NACRE_CONSTANT(float, SRGB_GAMMA, 2.4)
NACRE_CONSTANT(float, SRGB_OFFSET, 0.055)

// ---- Normal encoding (normal_encoding.glsl, engine/shading/NormalEncoding.h) ----------------------

// octEncode divides by |x| + |y| + |z|; a zero vector (a degenerate normal) would give 0 / 0. The
// L1 norm is clamped to this, so the zero vector encodes like (0, 0, -1) and decodes to a unit vector.
NACRE_CONSTANT(float, MIN_OCT_L1_NORM, 1e-20)

// ---- Render pipeline (gbuffer.frag, lighting.frag, display.glsl; engine/render) --------------------

// A normal or tangent shorter than this (squared) after interpolation or normal mapping has lost its
// direction (opposite vertex normals, a zero-length input); the shader falls back to the geometric
// normal or to any perpendicular. 1e-12 is far below any length a real unit-vector interpolation
// produces (it would need two normals within 1e-6 of opposite) and far above float underflow.
NACRE_CONSTANT(float, MIN_NORMAL_LENGTH_SQUARED, 1e-12)
// Radiance written to the light accumulation target is clamped to this (fp32 target): Inf from an
// extreme light (10^9 cd at 1 cm gives 10^13) must never reach the image. 1e30 leaves 8 orders of
// magnitude of headroom under the float maximum (3.4e38) and changes no physically plausible value.
NACRE_CONSTANT(float, MAX_RADIANCE, 1e30)
// F0 of a glTF dielectric without KHR_materials_ior/specular: ((1.5 - 1) / (1.5 + 1))^2 = 0.04
// (glTF 2.0 Appendix B).
NACRE_CONSTANT(float, DEFAULT_DIELECTRIC_F0, 0.04)
// KHR_materials_clearcoat: the coat's index of refraction is fixed at 1.5 ("The clearcoat layer's
// IOR is fixed"), so its F0 = ((1.5 - 1) / (1.5 + 1))^2 = 0.04, and its F90 is 1.
NACRE_CONSTANT(float, CLEARCOAT_F0, 0.04)
// KHR_materials_sheen: the smallest sheen roughness shaded. The Charlie distribution
// (2 + 1/alpha) sin(theta_h)^(1/alpha) / (2 pi), alpha = r^2, narrows towards the tangent plane as r
// falls: at r = 0.07 (alpha = 0.0049) it is a rim within ~10 degrees of grazing half vectors, and
// below it the lobe's integral (the albedo table) and its fp32 pow (sin^204 at r = 0.07) lose accuracy
// while the sheen it draws is a vanishing grazing rim either way. 0.07 is the clamp of Filament's cloth
// model and three.js's sheen (the Khronos Sample Viewer clamps at 1e-6: docs/shading.md compares).
NACRE_CONSTANT(float, MIN_SHEEN_ROUGHNESS, 0.07)
// The sheen's directional albedo table E(N.V, r) (engine/shading/SheenAlbedo.h): SHEEN_ALBEDO_SIZE^2
// texels at the cell centers, like the DFG table, each integrated with SHEEN_ALBEDO_SAMPLES^2 points.
NACRE_CONSTANT(int, SHEEN_ALBEDO_SIZE, 32)
NACRE_CONSTANT(int, SHEEN_ALBEDO_SAMPLES, 64)
// Light types, as GpuLight.directionType.w stores them (engine/render/LightData.h).
NACRE_CONSTANT(int, LIGHT_DIRECTIONAL, 0)
NACRE_CONSTANT(int, LIGHT_POINT, 1)
NACRE_CONSTANT(int, LIGHT_SPOT, 2)
// The emission G-buffer target is RGBA16F: emitted radiance is clamped to the largest half float.
// 65504 cd/m^2 is far above any emissive surface a glTF asset describes (a bright display is ~1000,
// KHR_materials_emissive_strength examples stay below 100); a brighter emitter saturates, never wraps.
NACRE_CONSTANT(float, MAX_EMISSION_GBUFFER, 65504.0)
// ---- FXAA (fxaa.frag, engine/shading/Fxaa.h) ------------------------------------------------------
// Lottes 2009, "FXAA" (NVIDIA white paper) and FXAA 3.11's quality preset 39 (Fxaa3_11.h): a pixel is
// an edge when the luma range of its cross exceeds max(FXAA_EDGE_THRESHOLD_MIN, FXAA_EDGE_THRESHOLD x
// its largest luma), 1/32 and 1/8 ("high quality" in the white paper's table; the defaults of 3.11).
NACRE_CONSTANT(float, FXAA_EDGE_THRESHOLD_MIN, 0.03125)
NACRE_CONSTANT(float, FXAA_EDGE_THRESHOLD, 0.125)
// The sub-pixel blend's strength, FXAA_QUALITY__SUBPIX's default 0.75 (1: softest, 0: off).
NACRE_CONSTANT(float, FXAA_SUBPIXEL_QUALITY, 0.75)
// Steps of the search along the edge for its two ends (preset 39, "extreme quality": 1, 1, 1, 1, 1,
// 1.5, 2, 2, 2, 2, 4, 8 texels, 26.5 each way at most; fxaaSearchStep).
NACRE_CONSTANT(int, FXAA_SEARCH_STEPS, 12)
// ---- Specular anti-aliasing (specular_aa.glsl, engine/shading/SpecularAntialiasing.h) -------------
// The geometric term (Kaplanyan and Hoffman 2016; Tokuyoshi and Kaplanyan 2019, "Improved Geometric
// Specular Antialiasing", I3D): the variance of the pixel's filter kernel in screen space, 1/(2 pi)
// (their Gaussian pixel filter), and the largest roughness^2 the normal's screen-space variation may
// add (their kappa, 0.18: derivatives are noisy at silhouettes and at a quad's triangle edges).
NACRE_CONSTANT(float, SPECULAR_AA_PIXEL_VARIANCE, 0.15915494)
NACRE_CONSTANT(float, SPECULAR_AA_THRESHOLD, 0.18)
// The normal map's term (Toksvig 2005; the von Mises-Fisher fit of Han et al. 2007): the mip-averaged
// normal's length r < 1 measures the spread of the normals it averages. A unit normal stored in 8 bits
// a channel is off by up to sqrt(3)/255 = 0.0068 in length: that much shortening is no spread.
NACRE_CONSTANT(float, NORMAL_MAP_LENGTH_NOISE, 0.0068)
