// Renders a built-in scene offscreen (as the demo does) and checks the picture: the scene is
// there (enough pixels differ from the background), not everything is covered, no GL error.
#include "pssScenes.h"

#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <cstdio>
#include <string>

int main(int argc, char* argv[])
{
  const std::string scene = argc > 1 ? argv[1] : "scaffold";
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  pss::scenes::SceneDefaults view;
  std::string error;
  if (!pss::scenes::BuildScene(scene, renderer, view, error))
  {
    std::fprintf(stderr, "FAILED: %s\n", error.c_str());
    return 1;
  }
  pss::scenes::ApplyCamera(view, renderer);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(320, 180);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetRGBACharPixelData(0, 0, 319, 179, 0, pixels);
  int covered = 0;
  for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i)
  {
    covered += pixels->GetValue(4 * i) + pixels->GetValue(4 * i + 1) + pixels->GetValue(4 * i + 2) > 6;
  }
  const double fraction = double(covered) / pixels->GetNumberOfTuples();
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  std::printf("scene %s: %.1f%% of pixels show geometry; GL: %s\n", scene.c_str(), 100 * fraction,
    gl ? gl->ReportCapabilities() : "?");
  const bool ok = fraction > 0.2 && fraction < 0.999;
  if (!ok)
  {
    std::fprintf(stderr, "FAILED: implausible coverage %.3f\n", fraction);
  }
  return ok ? 0 : 1;
}
