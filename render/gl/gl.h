#pragma once
// OpenGL 3.3 core through glad's function table (generated at build time from Khronos' registry by
// Debian's python3-glad), loaded from whichever back end made its context current: EGL and OSMesa
// each export their own entry points, so nothing links a GL library directly.
#include <glad/gl.h>
