// The inverse of the frame's view-projection (camera-relative world -> clip; engine/render/CameraView.h),
// shared by the G-buffer position reconstruction (gbuffer_position.glsl) and the environment background
// (environment_light.glsl). Inverted in double on the CPU.
#ifndef NACRE_CLIP_TO_WORLD_GLSL
#define NACRE_CLIP_TO_WORLD_GLSL
uniform mat4 uClipToWorld;  // clip -> camera-relative world
#endif
