// pss-demo: renders the scientific scene (the porous scaffold) with god rays offscreen and
// writes a PNG (`./pss demo`). The medium is chosen for the picture: a thin haze (sigma_t
// 0.06 per unit, the sample is 3.2 units wide), forward scattering (g 0.5) and the in-scattered
// light scaled by 2.5 so that the shafts read in 8 bits.
#include "pssScenes.h"
#include "vtkPrefilteredScatteringPass.h"

#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkOpenGLRenderer.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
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

  vtkNew<vtkOpenGLRenderer> renderer;
  renderer->SetBackground(0.02, 0.025, 0.035);
  pss::scenes::SceneDefaults view;
  std::string error;
  if (!pss::scenes::BuildScene(scene, renderer, view, error))
  {
    std::cerr << "pss-demo: " << error << "\n";
    return 1;
  }
  pss::scenes::ApplyCamera(view, renderer);

  vtkNew<vtkRenderStepsPass> sceneSteps;
  vtkNew<vtkPrefilteredScatteringPass> scattering;
  scattering->SetDelegatePass(sceneSteps);
  // The pass's defaults for the medium (optical depth 1 along the longest view ray, scale 2):
  // the demo is what a user sees first. Forward scattering, as haze does, towards the light.
  scattering->GetMedium()->SetAnisotropy(0.5);
  renderer->SetPass(scattering);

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
