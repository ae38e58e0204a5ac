#pragma once
// OpenGL declarations: the GL 3.3 core entry points, linked directly from the context's library.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
