// G-buffer pass, vertex stage: object space -> camera-relative world space -> clip space.
// Positions are camera-relative (the eye at the origin): the CPU composes model and view
// translation in double, so objects far from the world origin keep their precision.
#include "include/gbuffer_layout.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
#ifdef HAS_TANGENTS
layout(location = 2) in vec4 aTangent;
#endif
#ifdef HAS_UV0
layout(location = 3) in vec2 aTexCoord0;
#endif
#ifdef HAS_UV1
layout(location = 4) in vec2 aTexCoord1;
#endif
#ifdef HAS_COLOR0
layout(location = 5) in vec4 aColor0;
#endif

uniform mat4 uModelRelative;   // object -> camera-relative world
uniform mat3 uNormalMatrix;    // inverse transpose of uModelRelative's 3x3
uniform mat4 uViewProjection;  // camera-relative world -> clip (rotation and projection only)

out vec3 vPosition;
out vec3 vNormal;
#ifdef HAS_TANGENTS
out vec4 vTangent;
#endif
#ifdef HAS_UV0
out vec2 vTexCoord0;
#endif
#ifdef HAS_UV1
out vec2 vTexCoord1;
#endif
#ifdef HAS_COLOR0
out vec4 vColor0;
#endif

void main() {
    vec4 position = uModelRelative * vec4(aPosition, 1.0);
    vPosition = position.xyz;
    vNormal = uNormalMatrix * aNormal;
#ifdef HAS_TANGENTS
    // Tangents transform with the model matrix (they lie in the surface); w keeps the handedness.
    vTangent = vec4(mat3(uModelRelative) * aTangent.xyz, aTangent.w);
#endif
#ifdef HAS_UV0
    vTexCoord0 = aTexCoord0;
#endif
#ifdef HAS_UV1
    vTexCoord1 = aTexCoord1;
#endif
#ifdef HAS_COLOR0
    vColor0 = aColor0;
#endif
    gl_Position = uViewProjection * position;
}
