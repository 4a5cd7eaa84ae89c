# Golden-image tests (label "image") and finite-output tests for the stiff cases. See docs/testing.md.
include(${PROJECT_SOURCE_DIR}/cmake/NacreGolden.cmake)

# The committed assets must be exactly what scripts/make-assets.py generates (no hand edits).
if(Python3_Interpreter_FOUND)
    add_test(NAME assets.up-to-date
        COMMAND ${NACRE_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/make-assets.py --check)
    set_tests_properties(assets.up-to-date PROPERTIES LABELS cpu)
endif()

if(NOT TARGET nacre-shot OR NOT TARGET nacre-imgcompare)
    message(STATUS "Golden-image tests off: no nacre-shot or nacre-imgcompare target")
    return()
endif()

# ---- the project's own scenes (assets/, always present) -------------------------------------------
nacre_add_golden_test(NAME default SCENE assets/default/default.gltf)

foreach(material metal-r03 dielectric-r07)
    foreach(light directional point spot)
        nacre_add_golden_test(NAME analytic-${material}-${light} SCENE assets/analytic/${material}-${light}.gltf)
    endforeach()
endforeach()

set(stiff_scenes material-extremes grazing-plane light-on-surface sun-100000-lux point-1e6-cd
    degenerate-triangles zero-normals-tangents)
foreach(scene IN LISTS stiff_scenes)
    nacre_add_golden_test(NAME stiff-${scene} SCENE assets/stiff/${scene}.gltf)
    nacre_add_finite_test(NAME stiff-${scene} SCENE assets/stiff/${scene}.gltf)
endforeach()
# The second camera sits exactly in the floor's plane (N.V = 0 everywhere).
nacre_add_finite_test(NAME stiff-grazing-plane-in-plane SCENE assets/stiff/grazing-plane.gltf ARGS --camera 1)
# The sun alone and the 1e6 cd light alone, without the default light nacre-shot might add.
nacre_add_finite_test(NAME stiff-sun-100000-lux-no-default-light SCENE assets/stiff/sun-100000-lux.gltf
    ARGS --no-default-light)

# ---- Khronos sample models (NACRE_SHARED_ASSETS, skipped when absent) --------------------------------
# nacre_add_sample_golden(<Model> [NAME <test name>] [VARIANT glTF|glTF-Binary] [any nacre_add_golden_test option])
function(nacre_add_sample_golden model)
    cmake_parse_arguments(PARSE_ARGV 1 ARG "" "NAME;VARIANT" "")
    if(NOT ARG_NAME)
        set(ARG_NAME ${model})
    endif()
    if(NOT ARG_VARIANT)
        set(ARG_VARIANT glTF)
    endif()
    if(ARG_VARIANT STREQUAL "glTF-Binary")
        set(file ${model}.glb)
    else()
        set(file ${model}.gltf)
    endif()
    nacre_add_golden_test(NAME ${ARG_NAME} SCENE "${NACRE_SHARED_ASSETS}/gltf/${model}/${ARG_VARIANT}/${file}"
        NEEDS_SHARED ${ARG_UNPARSED_ARGUMENTS})
endfunction()

foreach(model Box BoxTextured Duck DamagedHelmet MetalRoughSpheresNoTextures NormalTangentTest
        NormalTangentMirrorTest TextureCoordinateTest TextureSettingsTest TextureTransformTest OrientationTest
        NegativeScaleTest VertexColorTest SimpleMeshes Triangle TriangleWithoutIndices Suzanne WaterBottle
        Avocado)
    nacre_add_sample_golden(${model})
endforeach()

# KHR_draco_mesh_compression: the Draco variants against the uncompressed models' goldens. Their
# positions and texture coordinates are quantized (11 and 10-12 bits over the model's box in the
# samples), which moves silhouettes and texture seams by a fraction of a pixel: an edge pixel may
# change from the object to the background (no hard-fail bound), at most 0.5 % of the pixels by more
# than 0.02. tests/scene/DracoTest.cpp holds the geometry to one quantization step.
foreach(model Box Duck)
    nacre_add_sample_golden(${model} NAME ${model}-draco VARIANT glTF-Draco GOLDEN_OF ${model}
        FAIL_FRACTION 0.005 HARD_FAIL 1.0)
endforeach()

# Cameras holds a perspective (0) and an orthographic (1) camera; MultipleScenes two scenes.
# KHR_materials_unlit: flat colors, whatever the default light (render/UnlitGLTest.cpp holds the
# radiance to the base color).
nacre_add_sample_golden(UnlitTest)
# KHR_materials_emissive_strength (emitters past 1), KHR_materials_specular (its factors and textures),
# KHR_texture_transform on every slot, and KHR_materials_pbrSpecularGlossiness converted at load.
foreach(model EmissiveStrengthTest SpecularTest TextureTransformMultiTest SpecGlossVsMetalRough)
    nacre_add_sample_golden(${model})
endforeach()
# KHR_materials_clearcoat, under the default light and with an environment (the coat's reflection).
nacre_add_sample_golden(ClearCoatTest)
# KHR_materials_variants: each of the shoe's three variants (the default is midnight's materials).
foreach(variant midnight beach street)
    nacre_add_sample_golden(MaterialsVariantsShoe NAME MaterialsVariantsShoe-${variant} ARGS --variant ${variant})
endforeach()
nacre_add_sample_golden(ClearCoatTest NAME ClearCoatTest-env ARGS --env ${NACRE_SHARED_ASSETS}/hdr/studio_small_03_1k.hdr)
# KHR_materials_sheen: the cloth's grazing sheen under the default light and with an environment.
nacre_add_sample_golden(SheenCloth)
nacre_add_sample_golden(SheenCloth NAME SheenCloth-env ARGS --env ${NACRE_SHARED_ASSETS}/hdr/studio_small_03_1k.hdr)
# KHR_materials_anisotropy: highlights stretched along the tangents, more with strength (rows) and
# roughness (columns); the environment shows the bent reflection.
nacre_add_sample_golden(AnisotropyStrengthTest)
nacre_add_sample_golden(AnisotropyStrengthTest NAME AnisotropyStrengthTest-env ARGS --env ${NACRE_SHARED_ASSETS}/hdr/studio_small_03_1k.hdr)
# KHR_materials_iridescence: thin films over a dielectric, a metal and a transmissive base (drawn
# opaque: transmission is issue 17's), under the scene's lights and with an environment.
nacre_add_sample_golden(IridescenceSuzanne)
nacre_add_sample_golden(IridescenceSuzanne NAME IridescenceSuzanne-env ARGS --env ${NACRE_SHARED_ASSETS}/hdr/studio_small_03_1k.hdr)
nacre_add_sample_golden(Cameras NAME Cameras-perspective ARGS --camera 0)
nacre_add_sample_golden(Cameras NAME Cameras-orthographic ARGS --camera 1)
nacre_add_sample_golden(MultipleScenes NAME MultipleScenes-scene0 ARGS --scene 0)
nacre_add_sample_golden(MultipleScenes NAME MultipleScenes-scene1 ARGS --scene 1)

# Motion (docs/motion.md): skins, morph targets and animations at a time, framed from the rest pose.
# Checked by eye against the models' screenshots (Sample Viewer renders) when made; --orbit turns the
# framing camera to the side the screenshot shows.
nacre_add_sample_golden(CesiumMan NAME CesiumMan-t1 ARGS --time 1)
nacre_add_sample_golden(Fox NAME Fox-t0.5 ARGS --time 0.5 --orbit 90)
nacre_add_sample_golden(RiggedFigure NAME RiggedFigure-t0.5 ARGS --time 0.5)
nacre_add_sample_golden(RiggedSimple NAME RiggedSimple-t0.5 ARGS --time 0.5)
nacre_add_sample_golden(SimpleSkin NAME SimpleSkin-t0.5 ARGS --time 0.5)
nacre_add_sample_golden(RecursiveSkeletons NAME RecursiveSkeletons-t0.5 ARGS --time 0.5)
nacre_add_sample_golden(AnimatedMorphCube NAME AnimatedMorphCube-t1 ARGS --time 1 --orbit 35)
nacre_add_sample_golden(MorphPrimitivesTest)
nacre_add_sample_golden(BoxAnimated NAME BoxAnimated-t1 ARGS --time 1)
nacre_add_sample_golden(InterpolationTest NAME InterpolationTest-t1.5 ARGS --time 1.5)
# EXT_mesh_gpu_instancing: 125 cubes of one mesh, instanced draws.
nacre_add_sample_golden(SimpleInstancing)
# POINTS, LINES, LINE_LOOP, LINE_STRIP (unlit: no normals) and the three triangle modes.
nacre_add_sample_golden(MeshPrimitiveModes)

# AlphaBlendModeTest has no camera; its five boxes stand in a row (x = -3 OPAQUE, -1.5 BLEND, 0 MASK
# cutoff 0.25, 1.5 MASK default 0.5, 3 MASK cutoff 0.75) in front of a bed. Only the three MASK boxes
# (with the green arrows beside them and their labels) are compared: rendered at 800x600 (the later
# --size wins) with nacre-shot's framing camera, the MASK part is x 350..697, y 227..407.
nacre_add_sample_golden(AlphaBlendModeTest NAME AlphaBlendModeTest-mask ARGS --size 800x600
    CROP 350 227 347 180)

# ---- displacement (docs/displacement.md): a Perlin terrain subdivided and displaced at load, its
# base color and roughness baked from the same noise, and a sphere displaced by a height texture.
nacre_add_golden_test(NAME displacement-perlin-terrain SCENE assets/displacement/perlin-terrain.gltf)
nacre_add_finite_test(NAME displacement-perlin-terrain SCENE assets/displacement/perlin-terrain.gltf)
# Over --max-triangles: refused with the counts (exit 2, no image written).
add_test(NAME displacement.max-triangles-refused
    COMMAND nacre-shot ${PROJECT_SOURCE_DIR}/assets/displacement/perlin-terrain.gltf
        -o ${NACRE_GOLDEN_OUTPUT_DIR}/displacement-refused.png --max-triangles 100000)
set_tests_properties(displacement.max-triangles-refused PROPERTIES LABELS cpu
    PASS_REGULAR_EXPRESSION "displacement would make 139,520 triangles, over the limit of 100,000")

# ---- many objects (assets/many; docs/spatial.md): 10 000 towers, a few percent of them drawn ----------
nacre_add_golden_test(NAME many-city SCENE assets/many/city.gltf)

# Environment lighting (docs/environment.md): two sample models under two of the shared HDR maps.
set(hdr "${NACRE_SHARED_ASSETS}/hdr")
foreach(map venice_sunset_1k studio_small_03_1k)
    nacre_add_sample_golden(DamagedHelmet NAME DamagedHelmet-env-${map} ARGS --env ${hdr}/${map}.hdr)
    nacre_add_sample_golden(MetalRoughSpheresNoTextures NAME MetalRoughSpheresNoTextures-env-${map}
        ARGS --env ${hdr}/${map}.hdr)
endforeach()
