// pss-render --timing (pss::render::PrintStageTimes).
#ifndef pssRenderTiming_h
#define pssRenderTiming_h

class vtkRenderWindow;
class vtkScatteringPass;

namespace pss
{
namespace render
{
/**
 * Renders @p frames frames, each recomputing every stage, and prints the median of each
 * stage's time per frame over all of them: a stage run twice in a frame (a map rendered again
 * at another level) counts as their sum, one a frame did not run (a plan's first frame runs
 * both methods) as 0. Then the clock, the texture memory, the pixels that evaluated their own
 * ray (of @p pixels) and the OpenGL device.
 */
void PrintStageTimes(vtkRenderWindow* window, vtkScatteringPass* scattering, int frames, double pixels);
} // namespace render
} // namespace pss

#endif
