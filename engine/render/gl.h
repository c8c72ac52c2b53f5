#pragma once
// One place that pulls in OpenGL: libOSMesa exports every core entry point directly.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
