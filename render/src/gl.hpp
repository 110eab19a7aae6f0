#pragma once
// The one place render/ includes OpenGL: OSMesa exports the GL 4.5 core entry points itself,
// so prototypes from glext.h resolve against libOSMesa without a loader.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
