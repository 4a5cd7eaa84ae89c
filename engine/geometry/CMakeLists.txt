# nacre_geometry: vertex data the renderer needs but a glTF file may lack or get wrong:
# normals (flat and smooth), tangents (MikkTSpace-like), and sanitizing of broken vectors.
nacre_add_library(geometry
    SOURCES
        Normals.cpp
        Tangents.cpp
        Sanitize.cpp
        PrepareForRendering.cpp
        VertexMath.cpp
    DEPS nacre::scene glm::glm)
