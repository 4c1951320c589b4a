/**
 * @file Frame/Parallel.h
 * @brief The passes under MPI (ParaView's pvbatch and pvserver): what every rank must
 * agree on, reduced through VTK's global multi-process controller. Internal to the passes.
 *
 * In ParaView the pass wraps IceT's compositing (vtkIceTSynchronizedRenderers: the image
 * processing pass's delegate is the camera pass, whose delegate is vtkIceTCompositePass), so
 * the pass composites the in-scattering onto the composited colour and depth on the rank that
 * displays. Each rank holds its own pieces only; what the pass derives from the scene must be
 * global: the light depth maps (every rank's pieces cast shadows: a minimum over the ranks),
 * the props' bounds (the medium's scale and the light's frustum), and whether the geometry
 * changed (each rank's props have their own time stamps; the ranks must decide alike whether
 * to re-render the maps, or the reductions would not pair up). Every function is collective
 * over @p controller's processes: every one calls it, in the same order. With no controller,
 * or one of one process, each is the identity and costs nothing (vtkScatteringPass's
 * Controller: the global one by default, as VTK's parallel classes take it).
 */
#ifndef pssFrameParallel_h
#define pssFrameParallel_h

class vtkMultiProcessController;
class vtkTextureObject;

namespace pss
{
namespace parallel
{

/**
 * @p bounds (xmin, xmax, ymin, ymax, zmin, zmax) of every rank's props, and whether any rank
 * has any (@p has): the union over the ranks.
 */
void ReduceBounds(vtkMultiProcessController* controller, double bounds[6], bool& has);

/// The sum of @p value over the ranks.
double Sum(vtkMultiProcessController* controller, double value);

/// The largest @p value over the ranks.
double Maximum(vtkMultiProcessController* controller, double value);

/// True where @p controller has more than one process.
bool IsParallel(vtkMultiProcessController* controller);

/**
 * Replaces the depth texture's texels by their minimum over the ranks (the nearest blocker of
 * every rank's pieces): read back, reduced, uploaded. Returns the bytes each rank sent.
 */
long long ReduceDepthMinimum(vtkMultiProcessController* controller, vtkTextureObject* depth);

/**
 * The same for a depth texture in a window's formats (24-bit depth with 8-bit stencil where
 * @p depthStencil, else 32-bit fixed point; Frame/DelegateTarget's): the nearest surface
 * of all ranks per pixel, for a frame whose compositing carries no depth.
 */
long long ReduceWindowDepthMinimum(
  vtkMultiProcessController* controller, vtkTextureObject* depth, bool depthStencil);

} // namespace parallel
} // namespace pss

#endif
