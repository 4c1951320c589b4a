// What pss-render checks before it opens a window (pss::render::CheckDisplay).
#ifndef pssRenderDisplay_h
#define pssRenderDisplay_h

#include <string>

namespace pss
{
namespace render
{
/**
 * In a VTK built for EGL (the vtk9.1-egl configuration): the EGL device the window will take,
 * VTK_DEFAULT_EGL_DEVICE_INDEX (default 0), exists and initialises. VTK 9.1's EGL window
 * warns and then crashes without one (it falls back to a default display that a headless
 * machine lacks), so pss-render refuses first: false with the reason in @p error (no device,
 * an index out of range, a device that does not initialise or offers EGL below 1.4). True
 * elsewhere (X, OSMesa: their windows say what they lack themselves).
 */
bool CheckDisplay(std::string& error);
} // namespace render
} // namespace pss

#endif
