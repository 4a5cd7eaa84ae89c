#pragma once
// The one way Nacre reaches OpenGL: the glad 4.5 core loader. Include this, never GL/gl.h.
#include <glad/gl.h>
