#pragma once
// Which library gives the renderer its headless OpenGL, chosen at run time like MuJoCo's
// MUJOCO_GL: AVT_GL=egl (default) or AVT_GL=osmesa. Mesa dropped OSMesa in 25.1, so EGL
// (surfaceless or device platform) is the path that stays; OSMesa remains for machines whose
// EGL cannot start (the context falls back to it with a one-line notice on stderr).
#include <string>

namespace avt {

enum class GlBackend { Egl, OsMesa };

// The backend $AVT_GL asks for (unset or empty: Egl). Throws InputError naming the variable
// and its choices for any other value.
GlBackend requested_gl_backend();

// The backend that serves this process's GL contexts (defined in gl_context.cpp, which loads
// it with the first GlContext). Before that, the requested one (which may still fall back).
GlBackend active_gl_backend();

const char* to_string(GlBackend backend);

// $AVT_EGL_DEVICE: the EGL device to render on, by its index in eglQueryDevicesEXT's list
// (as MUJOCO_EGL_DEVICE_ID picks MuJoCo's), or -1 when unset or empty (the first hardware
// device, else Mesa's surfaceless platform). Throws InputError naming the variable for
// anything but a non-negative integer.
int requested_egl_device();  // "egl" or "osmesa", as AVT_GL spells them

}  // namespace avt
