#ifndef NACRE_GBUFFER_LAYOUT_GLSL
#define NACRE_GBUFFER_LAYOUT_GLSL
// The G-buffer's attachments, their fragment output locations and texture units (the C++ side is
// engine/render/GBuffer.h; docs/pipeline.md says why each format). The color targets are integer
// words (gbuffer_packing.glsl packs and unpacks them): llvmpipe fetches an integer texel without a
// format conversion (docs/performance.md). A target is allocated only when the scene needs it: the
// specular target with KHR_materials_ior/specular, emission with emissive (or unlit) materials, coat
// with KHR_materials_clearcoat, sheen with KHR_materials_sheen, anisotropy with
// KHR_materials_anisotropy, iridescence with KHR_materials_iridescence.
//   (Each target is read on the texture unit of its location's number, but iridescence's: below.)
//   0 depth      DEPTH32F   reversed Z, for the depth test and the tile culling's depth bounds; the
//                           lighting pass reads the same depth from the surface target's w.
//                           Texture unit 0 (a depth attachment: no color output).
//   0 ids        RG32UI     only in a frame that asks for the node or material AOV: the glTF node
//                           and material indices (the default material's -1 as 0xFFFFFFFF). Color
//                           output location 0; read on unit 0 by the AOV pass, which has no depth
//                           texture bound.
//   1 surface    RGBA32UI   x: octahedral normal (2 x unorm16); y: perceptual roughness (low 16 bits),
//                           metallic (high 16), unorm16; z: base color (3 x sRGB-encoded unorm8),
//                           ambient occlusion (unorm8, high byte); w: the window depth's float bits.
//                           Not cleared: read only where a surface was drawn (the depth test says).
//   2 specular   RG32UI     dielectric F0 (rgb) and specular weight, 4 x unorm16
//   3 emission   RG32UI     emitted radiance, 3 x half float, clamped to the half-float maximum
//   4 coat       RG32UI     KHR_materials_clearcoat: x: the coat's octahedral normal (2 x unorm16);
//                           y: clearcoat factor (low 16 bits) and perceptual roughness (high), unorm16
//   5 sheen      R32UI      KHR_materials_sheen: sheen color (3 x sRGB-encoded unorm8) and roughness
//                           (unorm8, high byte): packBaseColorOcclusion's word
//   6 anisotropy RG32UI     KHR_materials_anisotropy: x: the direction (octahedral, 2 x unorm16);
//                           y: strength (unorm16, low bits)
//   7 iridescence RG32UI    KHR_materials_iridescence: factor, film index, thickness (nm), 3 x half float
#define GBUFFER_DEPTH 0
#define GBUFFER_IDS 0
#define GBUFFER_SURFACE 1
#define GBUFFER_SPECULAR 2
#define GBUFFER_EMISSION 3
#define GBUFFER_COAT 4
#define GBUFFER_SHEEN 5
#define GBUFFER_ANISOTROPY 6
#define GBUFFER_IRIDESCENCE 7
// Unit 7 is the light texels' (constants.glsl's LIGHT_TEXELS_UNIT) in the passes that read the G-buffer:
// the iridescence target is read on unit 12, which only the geometry and forward passes' morph deltas
// use (MORPH_DELTAS_UNIT; no G-buffer reader morphs). Unit 13, tried first, read as zeros in AOV-only
// frames on llvmpipe (the lighting pass read it right); the cause was not found.
#define GBUFFER_IRIDESCENCE_UNIT 12
#endif
