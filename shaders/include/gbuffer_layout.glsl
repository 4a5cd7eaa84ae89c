#ifndef NACRE_GBUFFER_LAYOUT_GLSL
#define NACRE_GBUFFER_LAYOUT_GLSL
// The G-buffer's attachments, their fragment output locations and texture units (the C++ side is
// engine/render/GBuffer.h; docs/pipeline.md says why each format). A target is allocated only when
// the scene needs it: the specular target with KHR_materials_ior/specular, emission with emissive
// materials.
//   0 depth      DEPTH32F       reversed Z; the camera-relative position is reconstructed from it
//                               (gbuffer_position.glsl), 0 (the clear value) marks the background.
//                               Texture unit 0; no color output at location 0.
//   1 surface    RGBA16         octahedral normal (xy in [0,1]), perceptual roughness, metallic
//   2 albedo     SRGB8_ALPHA8   base color (sRGB-encoded storage), ambient occlusion (linear alpha)
//   3 specular   RGBA16         dielectric F0 (rgb), specular weight (a)
//   4 emission   RGBA16F        emitted radiance (emissiveFactor * strength * texture), clamped to fp16
#define GBUFFER_DEPTH 0
#define GBUFFER_SURFACE 1
#define GBUFFER_ALBEDO 2
#define GBUFFER_SPECULAR 3
#define GBUFFER_EMISSION 4
#endif
