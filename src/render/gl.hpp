// OpenGL core-profile declarations for the render layer. The functions are linked directly
// (libOSMesa exports them, as would libOpenGL for an EGL backend); gl_context.hpp makes a
// context current before any of them is called.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
