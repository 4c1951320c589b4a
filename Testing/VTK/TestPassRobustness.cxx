// The pass's life in a VTK application: resizing between frames, two render windows at once,
// ReleaseGraphicsResources then a new frame, FXAA after it, caching of the prefilter, bad
// parameters, a positional light; never a GL error, a NaN, or a crash.
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkOpenGLFXAAPass.h"

#include <cmath>
#include <cstdio>
#include <sstream>

using namespace pss::test;

int main()
{
  vtkNew<EventCounter> events;

  // Resizing between frames: the targets follow, the derived map size too.
  {
    vtkNew<vtkPrefilteredScatteringPass> pass;
    events->Observe(pass);
    ScatteringView v;
    v.Setup("spheres", pass, 320, 180);
    int previousColumns = 0;
    for (const int* size : { (const int[]){ 320, 180 }, (const int[]){ 480, 360 }, (const int[]){ 160, 120 } })
    {
      v.Window->SetSize(size[0], size[1]);
      vtkSmartPointer<vtkImageData> image = v.Render();
      int dims[3];
      image->GetDimensions(dims);
      Check(dims[0] == size[0] && dims[1] == size[1], "image follows the window size");
      Check(pass->GetLastFrame()->GetShadowMapSize()[0] != previousColumns, "derived map size follows the screen");
      previousColumns = pass->GetLastFrame()->GetShadowMapSize()[0];
      Check(Finite(image), "finite image after a resize");
      Check(GLErrors(v.Window) == 0, "no GL error after a resize");
    }

    // Caching: nothing changed, nothing recomputed; light, camera, geometry each recompute.
    const int count = pass->GetLastFrame()->GetPrefilterCount();
    v.Render();
    Check(pass->GetLastFrame()->GetPrefilterCount() == count, "unchanged frame skips shadow map and prefilter");
    vtkScatteringGeometry::FindScatteringLight(v.Renderer)->SetPosition(0.2, 1.0, 0.4);
    v.Render();
    Check(pass->GetLastFrame()->GetPrefilterCount() == count + 1, "a light change recomputes");
    v.Renderer->GetActiveCamera()->Azimuth(5.0);
    v.Render();
    Check(pass->GetLastFrame()->GetPrefilterCount() == count + 2, "a camera change recomputes");
    vtkActor* actor = v.Renderer->GetActors()->GetLastActor();
    actor->SetPosition(0.3, 0.0, 0.0);
    v.Render();
    Check(pass->GetLastFrame()->GetPrefilterCount() == count + 3, "a moved actor recomputes");

    // ReleaseGraphicsResources, then a new frame: the same image.
    vtkSmartPointer<vtkImageData> before = v.Render();
    pass->ReleaseGraphicsResources(v.Window);
    vtkSmartPointer<vtkImageData> after = v.Render();
    Check(MaxDifference(before, after) < 1e-6, "same image after ReleaseGraphicsResources");
    Check(GLErrors(v.Window) == 0, "no GL error after ReleaseGraphicsResources");

    // Timing: every stage is named and measured; the linear rectification renders the map
    // rectified, so it has no rectification (resampling) stage (Sec. 6.1).
    pass->TimingOn();
    for (const bool linear : { false, true })
    {
      Tune(pass, [&](pss::PrefilterSettings& s) { s.Rectification = linear ? pss::RectificationMode::Linear : pss::RectificationMode::Reprojection; });
      v.Render();
      std::ostringstream stages;
      for (int i = 0; i < pass->GetLastFrame()->GetNumberOfStages(); ++i)
      {
        stages << pass->GetLastFrame()->GetStageName(i) << "=" << pass->GetLastFrame()->GetStageMilliseconds(i) << " ";
        Check(pass->GetLastFrame()->GetStageMilliseconds(i) >= 0.0, "stage time measured");
      }
      std::printf("%s stages (%s): %s\n", linear ? "linear" : "reprojection",
        pass->GetLastFrame()->GetStageTimerKind(), stages.str().c_str());
      Check(stages.str().find("shadow map=") != std::string::npos &&
          stages.str().find("prefilter=") != std::string::npos &&
          stages.str().find("composite=") != std::string::npos,
        "shadow map, prefilter and composite are timed");
      Check((stages.str().find("rectification=") != std::string::npos) == !linear,
        "a rectification stage exactly for the reprojection");
    }
    std::ostringstream print;
    pass->Print(print);
    Check(print.str().find("NumberOfCoefficients: 16") != std::string::npos, "PrintSelf");
  }

  // The ray-marched pass renders its shadow map again only when something changed.
  {
    vtkNew<vtkRayMarchedScatteringPass> pass;
    events->Observe(pass);
    ScatteringView v;
    v.Setup("spheres", pass, 200, 120);
    pass->TimingOn();
    const auto hasShadowMapStage = [&] {
      for (int i = 0; i < pass->GetLastFrame()->GetNumberOfStages(); ++i)
      {
        if (std::string(pass->GetLastFrame()->GetStageName(i)) == "shadow map")
        {
          return true;
        }
      }
      return false;
    };
    vtkSmartPointer<vtkImageData> first = v.Render();
    Check(hasShadowMapStage(), "the first frame renders the shadow map");
    vtkSmartPointer<vtkImageData> again = v.Render();
    Check(!hasShadowMapStage(), "an unchanged frame reuses it");
    Check(MaxDifference(first, again) == 0.0, "and gives the same image");
    vtkScatteringGeometry::FindScatteringLight(v.Renderer)->SetPosition(0.2, 1.0, 0.4);
    v.Render();
    Check(hasShadowMapStage(), "a light change renders it again");
  }

  // Two render windows at once, each with its pass, rendered in turn.
  {
    vtkNew<vtkPrefilteredScatteringPass> a;
    vtkNew<vtkRayMarchedScatteringPass> b;
    events->Observe(a);
    events->Observe(b);
    ScatteringView va, vb;
    va.Setup("spheres", a, 200, 120);
    vb.Setup("colonnade", b, 240, 160);
    for (int i = 0; i < 3; ++i)
    {
      Check(Finite(va.Render()) && Finite(vb.Render()), "finite images in two windows");
      Check(GLErrors(va.Window) == 0 && GLErrors(vb.Window) == 0, "no GL error in two windows");
    }
  }

  // FXAA after the pass (see TestScatteringRegression for why there is no image here).
  {
    vtkNew<vtkPrefilteredScatteringPass> pass;
    events->Observe(pass);
    ScatteringView v;
    v.Setup("spheres", pass, 200, 120);
    vtkNew<vtkOpenGLFXAAPass> fxaa;
    fxaa->SetDelegatePass(pass);
    v.Capture->SetDelegatePass(fxaa);
    v.Render();
    Check(pass->GetLastFrame()->GetScattered(), "scattering under FXAA");
    // vtkOpenGLFXAAPass raises GL_INVALID_OPERATION on Mesa llvmpipe by itself (measured with
    // the plain scene as its delegate); the pass must add none (its own checks report any GL
    // error inside it as a VTK error, counted by the observer).
    const int withPass = GLErrors(v.Window);
    fxaa->SetDelegatePass(v.Steps);
    v.Render();
    const int withoutPass = GLErrors(v.Window);
    std::printf("GL errors after a frame under FXAA: %d with the pass, %d without\n", withPass, withoutPass);
    Check(withPass == withoutPass, "the pass adds no GL error under FXAA");
  }
  Check(events->Errors == 0 && events->Warnings == 0, "no VTK error or warning so far");
  if (events->Errors || events->Warnings)
  {
    std::fprintf(stderr, "last message: %s\n", events->Last.c_str());
  }

  // Bad parameters: refused with an error, or clamped, never taken.
  {
    vtkNew<vtkPrefilteredScatteringPass> pass;
    vtkNew<EventCounter> errors;
    errors->Observe(pass);
    Tune(pass, [](pss::PrefilterSettings& s) {
      s.Coefficients = 7;
      s.StoragePrecision = 12;
    });
    Check(errors->Errors == 2, "bad M and precision raise errors");
    Check(pass->GetSettings().Coefficients == 16 && pass->GetSettings().StoragePrecision == 16,
      "and are not taken");
    pass->GetMedium()->SetExtinction(-1.0);
    Tune(pass, [](pss::PrefilterSettings& s) { s.Regions = 7; });
    pass->GetMedium()->SetAnisotropy(1.0);
    Check(pass->GetMedium()->GetExtinction() == 0.0 && pass->GetSettings().Regions == 3 &&
        pass->GetMedium()->GetAnisotropy() == 0.99,
      "clamped to their ranges");
  }

  // A positional light: rectified around its position, without a message; with a parallel
  // camera ray-marched with one warning (TestPositionalLights has the images).
  {
    vtkNew<vtkPrefilteredScatteringPass> pass;
    vtkNew<EventCounter> warnings;
    warnings->Observe(pass);
    ScatteringView v;
    v.Setup("spheres", pass, 200, 120);
    vtkScatteringGeometry::FindScatteringLight(v.Renderer)->PositionalOn();
    for (int i = 0; i < 3; ++i)
    {
      Check(Finite(v.Render()), "finite image with a positional light");
    }
    Check(warnings->Warnings == 0, "no warning for a positional light");
    Check(pass->GetLastFrame()->GetScattered() && pass->GetLastFrame()->GetPositional() && !pass->GetLastFrame()->GetRayMarched(),
      "a positional light rectified around its position");
    MakeCameraParallel(v.Renderer);
    for (int i = 0; i < 3; ++i)
    {
      Check(Finite(v.Render()), "finite image with a positional light and a parallel camera");
    }
    Check(warnings->Warnings == 1 && pass->GetLastFrame()->GetRayMarched(),
      "a parallel camera's view of a positional light ray-marched, with one warning");
    Check(GLErrors(v.Window) == 0, "no GL error with a positional light");
  }
  return Failures() != 0;
}
