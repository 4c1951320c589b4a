#include "Frame/Parallel.h"

#include "vtkCommunicator.h"
#include "vtkLogger.h"
#include "vtkMultiProcessController.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <chrono>
#include <limits>
#include <vector>

namespace pss
{
namespace parallel
{

namespace
{
/// @p controller where it has more than one process, else nullptr.
vtkMultiProcessController* Several(vtkMultiProcessController* controller)
{
  return controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr;
}
}

void ReduceBounds(vtkMultiProcessController* controller, double bounds[6], bool& has)
{
  vtkMultiProcessController* c = Several(controller);
  if (!c)
  {
    return;
  }
  // Minima of (xmin, ymin, zmin, -xmax, -ymax, -zmax): one reduction. A rank without props
  // brings +inf, which every other rank's bounds replace.
  const double inf = std::numeric_limits<double>::infinity();
  double local[6], global[6];
  for (int i = 0; i < 3; ++i)
  {
    local[i] = has ? bounds[2 * i] : inf;
    local[3 + i] = has ? -bounds[2 * i + 1] : inf;
  }
  c->AllReduce(local, global, 6, vtkCommunicator::MIN_OP);
  has = global[0] <= -global[3];
  for (int i = 0; i < 3 && has; ++i)
  {
    bounds[2 * i] = global[i];
    bounds[2 * i + 1] = -global[3 + i];
  }
}

double Sum(vtkMultiProcessController* controller, double value)
{
  vtkMultiProcessController* c = Several(controller);
  if (!c)
  {
    return value;
  }
  double sum = 0.0;
  c->AllReduce(&value, &sum, 1, vtkCommunicator::SUM_OP);
  return sum;
}

double Maximum(vtkMultiProcessController* controller, double value)
{
  vtkMultiProcessController* c = Several(controller);
  if (!c)
  {
    return value;
  }
  double maximum = value;
  c->AllReduce(&value, &maximum, 1, vtkCommunicator::MAX_OP);
  return maximum;
}

bool IsParallel(vtkMultiProcessController* controller)
{
  return Several(controller) != nullptr;
}

namespace
{
/// Reads @p depth back as @p format / @p type texels of T, replaces each by its minimum over
/// the ranks and uploads the result; T's order must be the depth's.
template <typename T>
long long ReduceTexelMinimum(vtkMultiProcessController* c, vtkTextureObject* depth,
  unsigned int format, unsigned int type, const char* what)
{
  const auto start = std::chrono::steady_clock::now();
  const int width = depth->GetWidth(), height = depth->GetHeight();
  const vtkIdType n = vtkIdType(width) * height;
  std::vector<T> local(n), global(n);
  depth->Activate();
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTexImage(GL_TEXTURE_2D, 0, format, type, local.data());
  c->AllReduce(local.data(), global.data(), n, vtkCommunicator::MIN_OP);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, format, type, global.data());
  depth->Deactivate();
  // Where the frame's time goes under MPI: `pvbatch -v TRACE` (or vtkLogger) shows it.
  vtkLogF(TRACE, "%s %dx%d reduced over %d ranks: %lld bytes in %.2f ms", what, width, height,
    c->GetNumberOfProcesses(), 4LL * n,
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  return 4LL * n;
}
}

long long ReduceDepthMinimum(vtkMultiProcessController* controller, vtkTextureObject* depth)
{
  vtkMultiProcessController* c = Several(controller);
  if (!c || !depth)
  {
    return 0;
  }
  // The map is a 32-bit float depth texture (vtkLightDepthMap): read and written as floats.
  return ReduceTexelMinimum<float>(
    c, depth, GL_DEPTH_COMPONENT, GL_FLOAT, "light depth map");
}

long long ReduceWindowDepthMinimum(
  vtkMultiProcessController* controller, vtkTextureObject* depth, bool depthStencil)
{
  vtkMultiProcessController* c = Several(controller);
  if (!c || !depth)
  {
    return 0;
  }
  // Packed 24-bit depth over 8-bit stencil, or 32-bit fixed point: as unsigned integers both
  // order as the depth does (the stencil, in the low bits, only breaks ties).
  return depthStencil
    ? ReduceTexelMinimum<unsigned int>(c, depth, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, "scene depth")
    : ReduceTexelMinimum<unsigned int>(
        c, depth, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, "scene depth");
}

} // namespace parallel
} // namespace pss
