// The adaptive quality mode (AdaptiveQuality.h): its GPU signal against the
// core's, texel by texel on the read-back rectified map, and the level it chooses for a scene
// of a few smooth shadows (the spheres: Fast), a forest (Accurate) and a thick medium (Fast),
// in which a dense forest still gets Accurate,
// with the settings of that level actually used. Custom quality uses the settings and measures
// nothing. Above about a million pixels it evaluates one ray per N x N block.
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkScatteringReadBack.h"

#include "AdaptiveQuality.h"
#include "Rectification.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace pss::test;

namespace
{
const int Width = 320, Height = 180;

/// The core's mean of RowShadowEdges over the GPU's rectified map of the last frame.
double CoreShadowEdges(vtkPrefilteredScatteringPass* pass, double sigmaT)
{
  pss::RectifiedShadowMap map;
  if (!vtkScatteringReadBack::RectifiedShadowMap(pass, map))
  {
    return -1.0;
  }
  const pss::Rectification& rect = *vtkScatteringReadBack::LastRectification(pass);
  const std::vector<double>& forms = vtkScatteringReadBack::RowTexelDistanceForms(pass);
  double sum = 0.0;
  for (int row = 0; row < map.Rows; ++row)
  {
    const glm::dvec4 form(forms[4 * row], forms[4 * row + 1], forms[4 * row + 2], forms[4 * row + 3]);
    sum += pss::RowShadowEdges(&map.Depth[size_t(row) * map.Columns], map.Columns, sigmaT,
      [&](int i) { return rect.TexelDistanceOf(form, i); });
  }
  return sum / map.Rows;
}

void CheckLevel(const std::string& scene, double extinction, int expected)
{
  vtkNew<vtkPrefilteredScatteringPass> pass;
  if (extinction > 0.0)
  {
    pass->GetMedium()->SetExtinctionModeToAbsolute();
    pass->GetMedium()->SetExtinction(extinction);
  }
  pass->SetOutputModeToInScattering();
  ScatteringView v;
  v.Adaptive = true;
  if (!v.Setup(scene, pass, Width, Height))
  {
    Check(false, ("set up " + scene).c_str());
    return;
  }
  v.Render();
  const int level = pass->GetLastFrame()->GetQualityLevel();
  std::printf("%s, sigma_t %g: level %d (M %d, map %d x %d), %.3f shadow edges per row\n",
    scene.c_str(), pass->GetLastFrame()->GetEffectiveExtinction(), level, pass->GetLastFrame()->GetCoefficients(),
    pass->GetLastFrame()->GetShadowMapSize()[0], pass->GetLastFrame()->GetShadowMapSize()[1], pass->GetLastFrame()->GetShadowEdges());
  Check(level == expected, ("the level chosen for " + scene).c_str());
  Check(pass->GetLastFrame()->GetImageSampleDistance() == 1, "every pixel's ray in a small view");
  // The level's settings are the ones the frame used.
  const int m[] = { 8, 16, 32 };
  Check(pass->GetLastFrame()->GetCoefficients() == m[expected], "M of the chosen level");
  if (expected == vtkPrefilteredScatteringPass::QUALITY_FAST)
  {
    Check(pass->GetLastFrame()->GetShadowMapSize()[0] == 256 && pass->GetLastFrame()->GetShadowMapSize()[1] == 256,
      "Fast's 256 x 256 map");
  }
  if (expected == vtkPrefilteredScatteringPass::QUALITY_ACCURATE)
  {
    Check(!pass->GetLastFrame()->GetLinear(), "Accurate's reprojection");
  }
  // The level is kept: a second full frame chooses the same and prefilters once.
  const int before = pass->GetLastFrame()->GetPrefilterCount();
  pass->Modified();
  v.Render();
  Check(pass->GetLastFrame()->GetQualityLevel() == expected, "the level is kept on the next frame");
  Check(pass->GetLastFrame()->GetPrefilterCount() == before + 1, "one prefilter per frame");
  // The GPU's count against the core's over the same map (this frame's: the first frame
  // measured the map of the level it started from, then rendered the chosen level's) (fp32 against double: a depth step
  // within rounding of the threshold may count on one side only).
  v.Window->MakeCurrent();
  const double core = CoreShadowEdges(pass, pass->GetLastFrame()->GetEffectiveExtinction());
  const double gpu = pass->GetLastFrame()->GetShadowEdges();
  std::printf("  GPU %.6f, core %.6f\n", gpu, core);
  Check(std::abs(gpu - core) <= 1e-3 * std::max(1.0, core), "the GPU's shadow edges equal the core's");
}
}

int main()
{
  CheckLevel("spheres", 0.0, vtkPrefilteredScatteringPass::QUALITY_FAST);
  CheckLevel("forest", 0.0, vtkPrefilteredScatteringPass::QUALITY_ACCURATE);
  CheckLevel("colonnade", 0.0, vtkPrefilteredScatteringPass::QUALITY_ACCURATE);
  // A thick medium (sigma_t times the longest view ray about 18) hides the far edges.
  CheckLevel("spheres", 0.6, vtkPrefilteredScatteringPass::QUALITY_FAST);
  // A medium 8 times thicker than the relative default: the forest's edges still count.
  CheckLevel("forest", 0.08, vtkPrefilteredScatteringPass::QUALITY_ACCURATE);

  // Custom quality: the settings as given, nothing measured; settings select it.
  {
    vtkNew<vtkPrefilteredScatteringPass> pass;
    Check(pass->GetQuality() == vtkPrefilteredScatteringPass::QUALITY_ADAPTIVE, "Adaptive by default");
    Tune(pass, [](pss::PrefilterSettings& s) { s.Coefficients = 64; });
    Check(pass->GetQuality() == vtkPrefilteredScatteringPass::QUALITY_CUSTOM, "settings select Custom");
    pass->SetOutputModeToInScattering();
    ScatteringView v;
    v.Adaptive = true; // fixed by the test itself
    if (v.Setup("forest", pass, Width, Height))
    {
      v.Render();
      Check(pass->GetLastFrame()->GetQualityLevel() == -1, "no level in Custom quality");
      Check(pass->GetLastFrame()->GetCoefficients() == 64, "Custom quality's M");
      Check(pass->GetLastFrame()->GetShadowEdges() == 0.0, "Custom quality measures nothing");
    }
    pass->SetQualityToAdaptive();
    pass->SetQualityToFast();
    Check(pass->GetQuality() == vtkPrefilteredScatteringPass::QUALITY_FAST &&
        pass->GetSettings().Coefficients == 8,
      "a preset's settings");
    pass->SetQualityToAdaptive();
    Check(pass->GetSettings().Coefficients == 8, "the adaptive quality keeps the settings");
  }

  // The adaptive quality's rays: at Accurate about a quarter million at most
  // (pss::AdaptiveSampleDistance), so 1400x760 takes N 3 for the forest; a larger
  // ImageSampleDistance is kept; a point light, a preset and Fast (the spheres) evaluate every
  // pixel.
  {
    vtkNew<vtkPrefilteredScatteringPass> pass;
    pass->SetOutputModeToInScattering();
    ScatteringView v;
    v.Adaptive = true;
    if (v.Setup("forest", pass, 1400, 760))
    {
      v.Render();
      Check(pass->GetLastFrame()->GetQualityLevel() == vtkPrefilteredScatteringPass::QUALITY_ACCURATE,
        "the forest is Accurate at 1400x760");
      Check(pass->GetLastFrame()->GetImageSampleDistance() == 3, "the adaptive quality's rays at 1400x760");
      Check(pass->GetLastFrame()->GetScattered(), "it scatters");
      pass->SetImageSampleDistance(4);
      v.Render();
      Check(pass->GetLastFrame()->GetImageSampleDistance() == 4, "a larger ImageSampleDistance is kept");
      pass->SetImageSampleDistance(1);
      // A point light above the trees: its glow peaks at the light, so every pixel.
      vtkLight* light = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
      light->PositionalOn();
      light->SetConeAngle(180.0);
      light->SetPosition(0.0, 8.0, 0.0);
      v.Render();
      Check(pass->GetLastFrame()->GetQualityLevel() != vtkPrefilteredScatteringPass::QUALITY_FAST,
        "the point light's forest is not Fast (where N is 1 anyway)");
      Check(pass->GetLastFrame()->GetScattered() && pass->GetLastFrame()->GetImageSampleDistance() == 1,
        "a point light evaluates every pixel");
      light->PositionalOff();
      pass->SetQualityToAccurate();
      v.Render();
      Check(pass->GetLastFrame()->GetImageSampleDistance() == 1, "a preset evaluates every pixel");
    }
  }
  {
    vtkNew<vtkPrefilteredScatteringPass> pass;
    pass->SetOutputModeToInScattering();
    ScatteringView v;
    v.Adaptive = true;
    if (v.Setup("spheres", pass, 1400, 760))
    {
      v.Render();
      Check(pass->GetLastFrame()->GetQualityLevel() == vtkPrefilteredScatteringPass::QUALITY_FAST &&
          pass->GetLastFrame()->GetImageSampleDistance() == 1,
        "Fast evaluates every pixel at 1400x760");

      // The bench's point light among the spheres: the Balanced map from the screen measures
      // 0.65 shadow edges per row (Fast), Fast's 256x256 map 1.93 (Balanced). The level
      // settles on Balanced and stays there, its map rendered once per frame after the first.
      vtkLight* light = vtkScatteringGeometry::FindScatteringLight(v.Renderer);
      light->PositionalOn();
      light->SetConeAngle(180.0);
      light->SetPosition(1.5, 2.2, -0.8);
      light->SetAttenuationValues(0.0, 0.0, 1.0);
      pass->TimingOn();
      for (int frame = 0; frame < 4; ++frame)
      {
        pass->Modified(); // every stage again, as when the camera moves
        v.Render();
        int maps = 0;
        for (int i = 0; i < pass->GetLastFrame()->GetNumberOfStages(); ++i)
        {
          maps += std::string(pass->GetLastFrame()->GetStageName(i)) == "rectification";
        }
        std::printf("point light, frame %d: %s (%.2f shadow edges per row), %d rectified maps\n",
          frame, pss::QualityLevelName(pss::QualityLevel(pass->GetLastFrame()->GetQualityLevel())),
          pass->GetLastFrame()->GetShadowEdges(), maps);
        Check(pass->GetLastFrame()->GetQualityLevel() == vtkPrefilteredScatteringPass::QUALITY_BALANCED,
          "the point light's level settles on Balanced");
        Check(frame == 0 || maps == 1, "its map rendered once per frame after the first");
      }
    }
  }
  return Failures() != 0;
}
