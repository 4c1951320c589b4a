#include "pssRenderDisplay.h"

#ifdef PSS_WITH_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstdlib>
#include <vector>
#endif

namespace pss
{
namespace render
{

bool CheckDisplay(std::string& error)
{
#ifdef PSS_WITH_EGL
  // The same device and extensions as vtkEGLRenderWindow takes (EGL_EXT_device_base,
  // EGL_EXT_platform_device); glvnd's libEGL enumerates every vendor's devices.
  const auto queryDevices =
    reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  const auto platformDisplay =
    reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLint count = 0;
  if (!queryDevices || !platformDisplay || !queryDevices(0, nullptr, &count) || count < 1)
  {
    error = "no EGL device: this VTK renders through EGL, and no driver offers a device (a GPU's "
            "driver, or Mesa's libegl-mesa0 for llvmpipe)";
    return false;
  }
  const char* asked = std::getenv("VTK_DEFAULT_EGL_DEVICE_INDEX");
  char* end = nullptr;
  const long index = asked ? std::strtol(asked, &end, 10) : 0;
  if (asked && (end == asked || *end != '\0' || index < 0 || index >= count))
  {
    error = std::string("VTK_DEFAULT_EGL_DEVICE_INDEX=") + asked + ": there " +
      (count == 1 ? "is 1 EGL device (index 0)"
                  : "are " + std::to_string(count) + " EGL devices (indices 0 to " +
            std::to_string(count - 1) + ")");
    return false;
  }
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
  queryDevices(count, devices.data(), &count);
  EGLDisplay display = platformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[size_t(index)], nullptr);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor))
  {
    char code[16];
    std::snprintf(code, sizeof code, "0x%x", unsigned(eglGetError()));
    error = "EGL device " + std::to_string(index) + " does not initialise (EGL error " + code + ")";
    return false;
  }
  eglTerminate(display);
  if (major < 1 || (major == 1 && minor < 4))
  {
    error = "EGL device " + std::to_string(index) + " offers EGL " + std::to_string(major) + "." +
      std::to_string(minor) + "; OpenGL through EGL needs 1.4";
    return false;
  }
#else
  (void)error;
#endif
  return true;
}

} // namespace render
} // namespace pss
