# nacre_geometry: vertex data the renderer needs but a glTF file may lack or get wrong:
# normals (flat and smooth), tangents (MikkTSpace-like), and sanitizing of broken vectors;
# subdivision, displacement and Perlin noise (NACRE_materials_displacement, NACRE_texture_procedural).
nacre_add_library(geometry
    SOURCES
        Normals.cpp
        Tangents.cpp
        Sanitize.cpp
        PrepareForRendering.cpp
        VertexMath.cpp
        Perlin.cpp
        Subdivision.cpp
        Displacement.cpp
    DEPS nacre::scene glm::glm)
