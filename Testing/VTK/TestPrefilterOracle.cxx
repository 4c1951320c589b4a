// The GPU stages against the core's oracle (ScatteringOracle.h), on the spheres scene:
//  - stage 2: the filtered-basis textures read back, texel by texel, against the oracle's
//    prefilter of the same (read-back) rectified shadow map with the same Delta_opt per row;
//  - stage 3: each pixel's scattered fraction against the oracle's evaluation of that pixel's
//    view ray on the GPU's own filtered basis.
// Tolerances per storage precision: 8 bit stores [-1, 1] in steps of 1/127 (rounding error
// 1/254 = 0.0039); 16 bit in steps of 1/32767; fp32 accumulation over a row of 256 texels
// differs from the oracle's double by about 1e-6 per texel (running average, bounded
// weights), 1e-4 leaves room for the GPU's sin/cos.
#include "pssTestRendering.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkScatteringReadBack.h"

#include "Rectification.h"
#include "ScatteringOracle.h"
#include "ScatteringPhysics.h"


#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace pss::test;

namespace
{
double BasisTolerance(int bits)
{
  return bits == 8 ? 0.5 / 127 + 1e-4 : bits == 16 ? 0.5 / 32767 + 1e-4 : 1e-4;
}

/// Percentile p in [0, 1] of the values.
double Percentile(std::vector<double> v, double p)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[std::min(v.size() - 1, size_t(p * v.size()))];
}
}

int main()
{
  const int width = 320, height = 180, columns = 256, rows = 160;
  for (pss::RectificationMode mode : { pss::RectificationMode::Reprojection, pss::RectificationMode::Linear })
  for (int regions : { 1, 3 })
  {
    for (int bits : { 8, 16, 32 })
    {
      vtkNew<vtkPrefilteredScatteringPass> pass;
      Tune(pass, [&](pss::PrefilterSettings& s) { s.Rectification = mode; });
      ScatteringView v;
      if (!v.Setup("spheres", pass, width, height))
      {
        return 1;
      }
      Tune(pass, [&](pss::PrefilterSettings& s) {
        s.ShadowMapSize[0] = columns;
        s.ShadowMapSize[1] = rows;
        s.StoragePrecision = bits;
        s.Regions = regions;
      });
      pass->GetMedium()->SetExtinctionModeToAbsolute();
      pass->GetMedium()->SetExtinction(0.08);
      pass->SetOutputModeToInScattering();
      vtkSmartPointer<vtkImageData> image = v.Render();
      Check(pass->GetLastFrame()->GetScattered(), "the frame has scattering");
      v.Window->MakeCurrent();

      // Stage 2, texel by texel.
      pss::RectifiedShadowMap map;
      pss::FilteredBasis gpu;
      if (!vtkScatteringReadBack::RectifiedShadowMap(pass, map) || !vtkScatteringReadBack::FilteredBasis(pass, gpu))
      {
        return 1;
      }
      const long shadowed = std::count_if(map.Depth.begin(), map.Depth.end(), [](float z) { return z < 1.0f; });
      const std::vector<double>& forms = vtkScatteringReadBack::RowTexelDistanceForms(pass);
      const auto rowBoundaries = RowBoundaries(forms, columns);
      const pss::FilteredBasis cpu = pss::Prefilter(map, rowBoundaries,
        pass->GetSettings().Coefficients, regions, pass->GetMedium()->GetExtinction(), pass->GetSettings().DepthOffset);
      double basisError = 0.0;
      for (size_t i = 0; i < cpu.Values.size(); ++i)
      {
        basisError = std::max(basisError, double(std::abs(gpu.Values[i] - cpu.Values[i])));
      }

      // Stage 3, pixel by pixel: the oracle's EvaluateRay on the GPU's textures.
      const pss::Rectification& rect = *vtkScatteringReadBack::LastRectification(pass);
      const double radiance = pass->GetMedium()->GetAlbedo() * pss::IsotropicPhase(); // E = 1, white
      vtkFloatArray* rgb = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
      // The pass's reconstruction (the depth offset, Lanczos' factors, the pieces of rays
      // whose weights differ from their row's reference ray's).
      const pss::Reconstruction how = vtkScatteringReadBack::Reconstruction(pass);
      std::vector<double> errors;
      int inPieces = 0;
      for (int y = 0; y < height; y += 2)
      {
        for (int x = 0; x < width; x += 2)
        {
          pss::OracleRay o = PixelOracleRay(v, rect, columns, rows, x, y);
          const int row = std::clamp(int(o.Row), 0, rows - 1); // the composite's nearest row
          o.HasForms = true;
          o.ReferenceForm =
            glm::dvec4(forms[4 * row], forms[4 * row + 1], forms[4 * row + 2], forms[4 * row + 3]);
          const double sigma = pass->GetMedium()->GetExtinction();
          inPieces += regions == 1 &&
            pss::PieceCount(sigma * o.HitDistance,
              sigma * pss::Rectification::TexelDistance(o.ReferenceForm, o.HitColumn), how) > 1;
          const double expected = pss::EvaluateRay(gpu, o, sigma, how);
          errors.push_back(std::abs(rgb->GetComponent(vtkIdType(y) * width + x, 0) / radiance - expected));
        }
      }
      const double p99 = Percentile(errors, 0.99), worst = Percentile(errors, 1.0);
      Check(pass->GetLastFrame()->GetLinear() == (mode == pss::RectificationMode::Linear),
        "the rectification asked for");
      std::printf("%s, regions %d, %2d bit: %ld shadowed texels; filtered basis max |GPU - oracle| "
                  "%.2e (tolerance %.2e); scattered fraction |GPU - oracle| 99%% %.2e, max %.2e; "
                  "%d of %zu rays in pieces\n",
        pass->GetLastFrame()->GetLinear() ? "linear" : "reprojection", regions, bits, shadowed,
        basisError, BasisTolerance(bits), p99, worst, inPieces, errors.size());
      Check(regions > 1 || inPieces > int(errors.size()) / 20, "rays evaluated in pieces");
      Check(shadowed > columns * rows / 50, "the rectified map holds the spheres' shadows");
      Check(basisError <= BasisTolerance(bits), "filtered basis matches the oracle");
      // The composite's own arithmetic is fp32 (row, depth, weights): 99% of the pixels agree
      // to 2e-4 of the fraction (which is up to about 1 here), all to 1e-3 (a float row
      // coordinate that lands in the neighbouring slice at a shadow edge; measured 1.4e-4).
      Check(p99 <= 2e-4, "composite matches the oracle (99th percentile)");
      Check(worst <= 1e-3, "composite matches the oracle (every pixel)");
      Check(GLErrors(v.Window) == 0, "no GL error");
    }
  }
  return Failures() != 0;
}
