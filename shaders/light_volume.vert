// Stenciled light volumes (LightCulling::Volumes, engine/render/LightVolumes.cpp): one light's sphere of
// influence, drawn as a polyhedron that contains it (a unit icosphere scaled by 1 / its inradius), at
// the light's camera-relative position.
layout(location = 0) in vec3 aPosition;  // the polyhedron around the unit sphere

uniform vec4 uSphere;          // camera-relative center (xyz), radius of influence (w)
uniform mat4 uViewProjection;  // camera-relative world -> clip

void main() {
    gl_Position = uViewProjection * vec4(uSphere.xyz + aPosition * uSphere.w, 1.0);
}
