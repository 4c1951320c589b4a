#include "pssRenderTiming.h"

#include "vtkRenderWindow.h"
#include "vtkScatteringPass.h"
#include "vtkScatteringReadBack.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace pss
{
namespace render
{
namespace
{
double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
}

void PrintStageTimes(vtkRenderWindow* window, vtkScatteringPass* scattering, int frames, double pixels)
{
  scattering->TimingOn();
  std::map<std::string, std::vector<double>> times, wall, query;
  std::vector<std::string> order;
  for (int f = 0; f < frames; ++f)
  {
    scattering->Modified();
    window->Render();
    for (int i = 0; i < scattering->GetLastFrame()->GetNumberOfStages(); ++i)
    {
      const std::string name = scattering->GetLastFrame()->GetStageName(i);
      if (!times.count(name))
      {
        order.push_back(name);
      }
      const double ms[3] = { scattering->GetLastFrame()->GetStageMilliseconds(i),
        scattering->GetLastFrame()->GetStageWallMilliseconds(i), scattering->GetLastFrame()->GetStageQueryMilliseconds(i) };
      std::vector<double>* stage[3] = { &times[name], &wall[name], &query[name] };
      for (int k = 0; k < 3; ++k)
      {
        stage[k]->resize(f + 1, 0.0);
        stage[k]->back() += ms[k];
      }
    }
  }
  for (const std::string& name : order)
  {
    for (auto* stage : { &times[name], &wall[name], &query[name] })
    {
      stage->resize(frames, 0.0);
    }
  }
  double total = 0.0;
  for (const std::string& name : order)
  {
    const double ms = Median(times[name]);
    total += ms;
    std::printf("stage %-14s %10.3f ms   (wall clock %.3f, timer query %.3f)\n", name.c_str(), ms,
      Median(wall[name]), Median(query[name]));
  }
  std::printf("stage %-14s %10.3f ms\n", "total", total);
  std::printf("timer: %s, median of %d frame(s); texture memory %lld bytes\n",
    scattering->GetLastFrame()->GetStageTimerKind(), frames, scattering->GetTextureMemoryBytes());
  window->MakeCurrent();
  // The device that rendered (an EGL machine has no glxinfo to ask).
  const auto text = [](GLenum name) {
    const char* s = reinterpret_cast<const char*>(glGetString(name));
    return s ? s : "?";
  };
  std::printf("OpenGL: %s; %s; %s\n", text(GL_VENDOR), text(GL_RENDERER), text(GL_VERSION));
  const int own = vtkScatteringReadBack::SilhouettePixelCount(scattering);
  if (own >= 0)
  {
    std::printf("image sample distance %d: %d pixels (%.2f%%) evaluated their own ray\n",
      scattering->GetImageSampleDistance(), own, 100.0 * own / pixels);
  }
}

} // namespace render
} // namespace pss
