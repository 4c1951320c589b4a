// pss-demo: renders the default scene offscreen and writes a PNG (`./pss demo`).
// Until the scattering pass exists the image shows the scene without scattering.
#include "pssScenes.h"

#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <cstring>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  std::string output = "demo.png";
  std::string scene = pss::scenes::SceneNames().front();
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if ((arg == "--output" || arg == "--scene") && i + 1 < argc)
    {
      (arg == "--output" ? output : scene) = argv[++i];
    }
    else
    {
      std::cerr << "pss-demo: unknown argument '" << arg
                << "'\nusage: pss-demo [--scene NAME] [--output FILE.png]\n";
      return 2;
    }
  }

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.02, 0.025, 0.035);
  pss::scenes::SceneDefaults view;
  std::string error;
  if (!pss::scenes::BuildScene(scene, renderer, view, error))
  {
    std::cerr << "pss-demo: " << error << "\n";
    return 1;
  }
  pss::scenes::ApplyCamera(view, renderer);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(1280, 720);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(output.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    std::cerr << "pss-demo: could not write " << output << "\n";
    return 1;
  }
  std::cout << output << "\n";
  return 0;
}
