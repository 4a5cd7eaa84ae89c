# Every GLSL program of the engine: name | stages | the feature defines its variants can take.
# The one table of variant names: glslang validates each program with none and with all of its
# defines (ValidateShaders.cmake), and the C++ reads the same rows (engine/render/ProgramVariants.h,
# generated as render/ProgramTable.inc): a define the C++ names that is not here does not compile.
set(NACRE_SHADER_PROGRAMS
    "gbuffer|gbuffer.vert gbuffer.frag|HAS_SKIN HAS_SKIN_8 HAS_MORPH HAS_INSTANCES HAS_TANGENTS HAS_UV0 HAS_UV1 HAS_UV_TRANSFORM HAS_COLOR0 BASECOLOR_MAP METALROUGH_MAP METALROUGH_IN_ALPHA NORMAL_MAP OCCLUSION_MAP EMISSIVE_MAP ALPHA_MASK DOUBLE_SIDED WRITE_SPECULAR SPECULAR_MAP SPECULAR_COLOR_MAP WRITE_EMISSION UNLIT_MATERIAL WRITE_COAT COAT_MAP COAT_ROUGHNESS_MAP COAT_NORMAL_MAP WRITE_SHEEN SHEEN_COLOR_MAP SHEEN_ROUGHNESS_MAP SHEEN_ROUGHNESS_IN_COLOR_MAP WRITE_ANISOTROPY ANISOTROPY_MAP WRITE_IRIDESCENCE IRIDESCENCE_MAP IRIDESCENCE_THICKNESS_MAP WRITE_IDS SPECULAR_AA"
    "forward|gbuffer.vert gbuffer.frag|FORWARD UNLIT HAS_SKIN HAS_SKIN_8 HAS_MORPH HAS_INSTANCES HAS_TANGENTS HAS_UV0 HAS_UV1 HAS_UV_TRANSFORM HAS_COLOR0 BASECOLOR_MAP METALROUGH_MAP METALROUGH_IN_ALPHA NORMAL_MAP OCCLUSION_MAP EMISSIVE_MAP ALPHA_MASK DOUBLE_SIDED WRITE_SPECULAR SPECULAR_MAP SPECULAR_COLOR_MAP WRITE_EMISSION UNLIT_MATERIAL WRITE_COAT COAT_MAP COAT_ROUGHNESS_MAP COAT_NORMAL_MAP WRITE_SHEEN SHEEN_COLOR_MAP SHEEN_ROUGHNESS_MAP SHEEN_ROUGHNESS_IN_COLOR_MAP WRITE_ANISOTROPY ANISOTROPY_MAP WRITE_IRIDESCENCE IRIDESCENCE_MAP IRIDESCENCE_THICKNESS_MAP SPECULAR_AA OUTPUT_DISPLAY DISPLAY_PBR_NEUTRAL DISPLAY_ACES KEEP_RADIANCE HAS_DIRECTIONAL HAS_POINT HAS_SPOT HAS_CLASSIC FIXED_LIGHT_COUNT HAS_ENVIRONMENT ENV_SPECULAR_SH SH_ORDER"
    "lighting|screen_pass.vert lighting.frag|HAS_SPECULAR_TARGET HAS_EMISSION_TARGET HAS_COAT_TARGET HAS_SHEEN_TARGET HAS_ANISOTROPY_TARGET HAS_IRIDESCENCE_TARGET OUTPUT_DISPLAY DISPLAY_PBR_NEUTRAL DISPLAY_ACES KEEP_RADIANCE HAS_ENVIRONMENT ENV_SPECULAR_SH SH_ORDER SH_FLAT_INPUTS HAS_DIRECTIONAL HAS_POINT HAS_SPOT HAS_CLASSIC TILED_CULLING LIGHT_COUNT FIXED_LIGHT_COUNT"
    "light_cull|light_cull.comp|"
    "floor_write|fullscreen.vert floor_write.frag|"
    "floor_read|fullscreen.vert floor_read.frag|"
    "floor_write_nacre|fullscreen.vert floor_write_nacre.frag|"
    "floor_read_nacre|fullscreen.vert floor_read_nacre.frag|"
    "aov|fullscreen.vert aov.frag|HAS_EMISSION_TARGET HAS_COAT_TARGET HAS_SHEEN_TARGET HAS_ANISOTROPY_TARGET HAS_IRIDESCENCE_TARGET HAS_IDS_TARGET AOV_CHANNEL"
    "env_to_cube|env_to_cube.comp|"
    "env_prefilter|env_prefilter.comp|"
    "overlay|overlay.vert overlay.frag|"
    "light_volume|light_volume.vert light_volume.frag|HAS_SPECULAR_TARGET HAS_COAT_TARGET HAS_SHEEN_TARGET HAS_ANISOTROPY_TARGET HAS_IRIDESCENCE_TARGET HAS_POINT HAS_SPOT HAS_CLASSIC"
    "light_volume_stencil|light_volume.vert|"
    "display_resolve|fullscreen.vert display_resolve.frag|OUTPUT_DISPLAY DISPLAY_PBR_NEUTRAL DISPLAY_ACES"
    "env_background|fullscreen.vert env_background.frag|OUTPUT_DISPLAY DISPLAY_PBR_NEUTRAL DISPLAY_ACES KEEP_RADIANCE ENV_SPECULAR_SH SH_ORDER"
    "channel_range|channel_range.comp|"
    "channel_view|fullscreen.vert channel_view.frag|"
    "sample_accumulate|fullscreen.vert sample_accumulate.frag|"
    "sample_resolve|fullscreen.vert sample_resolve.frag|"
    "fxaa_luma|fullscreen.vert fxaa_luma.frag|"
    "fxaa_edges|fullscreen.vert fxaa_edges.frag|"
    "fxaa|fullscreen.vert fxaa.frag|"
)
