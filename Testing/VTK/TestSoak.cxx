// A long life in one process: 1,000 frames of the prefiltered pass with the camera
// and the light moving every frame (so that every stage runs every frame), the window
// resized every 50 frames, ReleaseGraphicsResources every 250, and a second window with the
// ray-marched pass rendered every 5th frame. Asserts: no GL error, no VTK error or warning,
// finite images, and, after a warm-up of 425 frames, GL objects and resident memory flat:
// no more live GL objects in either context at the end than after the warm-up, and resident
// memory within 16 MB of it. The warm-up is that long because VTK's vtkOpenGLPolyDataMapper
// creates a pair of timer queries per mapper after some 50 renders of it (measured: 68 for
// the colonnade's 34 actors, between its 48th and 49th frame), and Mesa's caches grow with
// them (24 MB at that step).
// Usage: TestSoak [FRAMES] (default 1000); PSS_SOAK_VERBOSE=N prints the counts every N frames.
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>

using namespace pss::test;

namespace
{
/// Resident memory of this process, in MB (/proc/self/status, VmRSS).
double ResidentMegabytes()
{
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key)
  {
    if (key == "VmRSS:")
    {
      double kb = 0.0;
      status >> kb;
      return kb / 1024.0;
    }
    status.ignore(4096, '\n');
  }
  return 0.0;
}

/**
 * Live GL objects in @p window's context: the names below 65536 that glIs* recognises, of
 * every kind the passes and VTK create. GL has no query for a count; names are small integers
 * handed out from 1 (Mesa reuses freed ones), so a leak shows as a growing count.
 */
int LiveGLObjects(vtkRenderWindow* window)
{
  window->MakeCurrent();
  int n = 0;
  for (GLuint name = 1; name < 65536; ++name)
  {
    n += glIsTexture(name) + glIsBuffer(name) + glIsFramebuffer(name) + glIsRenderbuffer(name) +
      glIsProgram(name) + glIsShader(name) + glIsVertexArray(name) + glIsQuery(name);
  }
  return n;
}
}

int main(int argc, char* argv[])
{
  const int frames = argc > 1 ? std::atoi(argv[1]) : 1000;
  // Sampled mid-way between two resizes (every 50 frames), as the last frame is: under OSMesa
  // (vtkOSOpenGLRenderWindow) 10 objects of the window are gone for 1 to 8 frames after each
  // resize and then back (measured frame by frame: 64 live objects there, 74 otherwise; flat
  // over 1,000 frames), which a sample on the resize frame itself took for a leak.
  const int warmUp = std::min(425, frames / 2);
  vtkNew<EventCounter> events;

  vtkNew<vtkPrefilteredScatteringPass> pass;
  events->Observe(pass);
  ScatteringView a;
  a.Setup("spheres", pass, 160, 90);
  pass->TimingOn(); // its queries are GL objects too
  vtkNew<vtkRayMarchedScatteringPass> raymarched;
  events->Observe(raymarched);
  raymarched->SetStepCount(64);
  ScatteringView b;
  b.Setup("colonnade", raymarched, 120, 80);

  const int sizes[][2] = { { 160, 90 }, { 161, 97 }, { 96, 54 }, { 200, 120 }, { 127, 63 } };
  vtkLight* light = vtkScatteringGeometry::FindScatteringLight(a.Renderer);
  vtkLight* lightB = vtkScatteringGeometry::FindScatteringLight(b.Renderer);
  int objectsA = 0, objectsB = 0;
  double memory = 0.0;
  const int recomputedBefore = pass->GetLastFrame()->GetPrefilterCount();
  for (int f = 0; f < frames; ++f)
  {
    if (f % 50 == 0)
    {
      a.Window->SetSize(sizes[(f / 50) % 5][0], sizes[(f / 50) % 5][1]);
    }
    if (f > 0 && f % 250 == 0)
    {
      pass->ReleaseGraphicsResources(a.Window);
      raymarched->ReleaseGraphicsResources(b.Window);
    }
    a.Renderer->GetActiveCamera()->Azimuth(0.7);
    const double t = 0.01 * f;
    light->SetPosition(0.3 * std::cos(t), 0.85, 0.43 + 0.3 * std::sin(t));
    vtkSmartPointer<vtkImageData> image = a.Render();
    if (f % 5 == 0)
    {
      lightB->SetPosition(0.3 * std::sin(t), 0.9, 0.4);
      vtkSmartPointer<vtkImageData> other = b.Render();
      if (f % 50 == 0)
      {
        Check(Finite(image) && Finite(other), "finite images");
      }
    }
    if (f % 100 == 0 || f == frames - 1)
    {
      Check(GLErrors(a.Window) == 0 && GLErrors(b.Window) == 0, "no GL error");
    }
    const char* verbose = std::getenv("PSS_SOAK_VERBOSE");
    if (f == warmUp || f == frames - 1 || (verbose && f % std::max(1, std::atoi(verbose)) == 0))
    {
      const int liveA = LiveGLObjects(a.Window), liveB = LiveGLObjects(b.Window);
      const double rss = ResidentMegabytes();
      std::printf("frame %d: %d and %d live GL objects, resident %.1f MB\n", f, liveA, liveB, rss);
      if (f == warmUp)
      {
        objectsA = liveA;
        objectsB = liveB;
        memory = rss;
      }
      else if (f == frames - 1)
      {
        Check(liveA <= objectsA && liveB <= objectsB, "no GL object leaks after the warm-up");
        Check(rss - memory <= 16.0, "resident memory flat after the warm-up (16 MB)");
      }
    }
  }
  std::printf("stages 1 and 2 ran %d times in %d frames\n", pass->GetLastFrame()->GetPrefilterCount() - recomputedBefore, frames);
  Check(pass->GetLastFrame()->GetPrefilterCount() - recomputedBefore == frames, "every frame recomputed every stage");
  Check(events->Errors == 0 && events->Warnings == 0, "no VTK error or warning");
  if (events->Errors || events->Warnings)
  {
    std::fprintf(stderr, "last message: %s\n", events->Last.c_str());
  }
  return Failures() != 0;
}
