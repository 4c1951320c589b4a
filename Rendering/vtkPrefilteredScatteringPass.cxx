#include "vtkPrefilteredScatteringPass.h"

#include "vtkLightDepthMap.h"
#include "vtkPrefilteredLightStages.h"
#include "vtkScatteringFrameInput.h"
#include "vtkScatteringGL.h"
#include "vtkScatteringLightPattern.h"

#include "vtkObjectFactory.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkScatteringGeometry.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTextureUnitManager.h"
#include "vtk_glew.h"

#include "AdaptiveQuality.h"
#include "EpipoleDisc.h"
#include "FourierBasis.h"
#include "LinearRectification.h"
#include "ParallelRectification.h"
#include "PositionalRectification.h"
#include "RectificationSelection.h"
#include "ReprojectionRectification.h"
#include "ScatteringOracle.h"

#include "pssCompositePrefiltered.h"
#include "pssLightPattern.h"
#include "pssMeasureEdges.h"
#include "pssPrefilter.h"
#include "pssRectifiedRay.h"
#include "pssRectifyPositional.h"
#include "pssRectifyReprojection.h"
#include "pssShadowFaces.h"
#include "pssShadowMarch.h"
#include "pssScatteringCommon.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPrefilteredScatteringPass);

// The adaptive mode's levels are the presets.
static_assert(int(pss::QualityLevel::Fast) == vtkPrefilteredScatteringPass::PRESET_FAST &&
    int(pss::QualityLevel::Balanced) == vtkPrefilteredScatteringPass::PRESET_BALANCED &&
    int(pss::QualityLevel::Accurate) == vtkPrefilteredScatteringPass::PRESET_ACCURATE,
  "QualityLevel and Presets must agree");

namespace
{
glm::vec3 ToFloat(const glm::dvec3& v)
{
  return glm::vec3(v);
}

/// The uniform int[4] of region starts (Sec. 5), padded with @p columns; returns the count.
int RegionStartUniform(int columns, int regions, int out[4])
{
  const std::vector<int> starts = pss::RegionStarts(columns, regions);
  std::fill(out, out + 4, columns);
  std::copy(starts.begin(), starts.end(), out);
  return int(starts.size()) - 1;
}
}

vtkPrefilteredScatteringPass::vtkPrefilteredScatteringPass() = default;

vtkPrefilteredScatteringPass::~vtkPrefilteredScatteringPass() = default;

void vtkPrefilteredScatteringPass::SetNumberOfCoefficients(int m)
{
  if (!pss::IsSupportedCoefficientCount(m))
  {
    vtkErrorMacro("NumberOfCoefficients must be 8, 16, 32 or 64, not " << m);
    return;
  }
  if (m != this->NumberOfCoefficients)
  {
    this->NumberOfCoefficients = m;
    this->Modified();
  }
}

void vtkPrefilteredScatteringPass::SetStoragePrecision(int bits)
{
  if (bits != 8 && bits != 16 && bits != 32)
  {
    vtkErrorMacro("StoragePrecision must be 8, 16 or 32 bits, not " << bits);
    return;
  }
  if (bits != this->StoragePrecision)
  {
    this->StoragePrecision = bits;
    this->Modified();
  }
}

void vtkPrefilteredScatteringPass::SetShadowMapSize(int columns, int rows)
{
  this->SetParameter("ShadowMapSize[0]", columns, 0, 8192, this->ShadowMapSize[0]);
  this->SetParameter("ShadowMapSize[1]", rows, 0, 8192, this->ShadowMapSize[1]);
}

void vtkPrefilteredScatteringPass::SetNumberOfRegions(int regions)
{
  this->SetParameter("NumberOfRegions", regions, 1, 3, this->NumberOfRegions);
}

void vtkPrefilteredScatteringPass::SetDepthOffset(double offset)
{
  this->SetParameter("DepthOffset", offset, 0.0, 2.0, this->DepthOffset);
}

void vtkPrefilteredScatteringPass::SetMaximumPieces(int pieces)
{
  this->SetParameter("MaximumPieces", pieces, 1, 16, this->MaximumPieces);
}

pss::Reconstruction vtkPrefilteredScatteringPass::GetReconstruction() const
{
  const LightStages* light = this->FirstLight();
  return this->ReconstructionFor(light && light->Parallel);
}

pss::Reconstruction vtkPrefilteredScatteringPass::ReconstructionFor(bool parallelCamera) const
{
  pss::Reconstruction how;
  how.RingingSuppression = this->RingingSuppression;
  if (parallelCamera)
  {
    // The parallel camera keeps the paper's reconstruction: its affine rectification spreads
    // the depth range over the whole camera plane, and the offset and Lanczos' wider ramp
    // then leak light a long way behind blockers (docs/accuracy.md: the colonnade at 0.148
    // against 0.034 with ringing suppression). LanczosSigma there selects the paper's
    // remedy for the ripple, ringing suppression, so that the default is the paper's (and an
    // unshadowed view is exact); its rays share their row's weights (no pieces).
    how.RingingSuppression = this->RingingSuppression || this->LanczosSigma;
    return how;
  }
  how.Lanczos = this->LanczosSigma;
  how.DepthOffset = this->DepthOffset;
  how.MaximumPieces = this->MaximumPieces;
  return how;
}

void vtkPrefilteredScatteringPass::SetEpipoleDiscRadius(double degrees)
{
  this->SetParameter("EpipoleDiscRadius", degrees, 0.0, 20.0, this->EpipoleDiscRadius);
}

void vtkPrefilteredScatteringPass::SetEpipoleDiscSteps(int steps)
{
  this->SetParameter("EpipoleDiscSteps", steps, 8, 1024, this->EpipoleDiscSteps);
}

void vtkPrefilteredScatteringPass::SetRectification(int mode)
{
  this->SetParameter("Rectification", mode, int(RECTIFICATION_AUTO),
    int(RECTIFICATION_REPROJECTION), this->Rectification);
}

void vtkPrefilteredScatteringPass::ApplyPreset(int preset)
{
  if (preset != PRESET_FAST && preset != PRESET_BALANCED && preset != PRESET_ACCURATE)
  {
    vtkErrorMacro("unknown preset " << preset << " (PRESET_FAST, PRESET_BALANCED, PRESET_ACCURATE)");
    return;
  }
  // Every preset reconstructs the visibility the same way (the defaults: docs/accuracy.md).
  this->SetRingingSuppression(false);
  this->SetLanczosSigma(true);
  this->SetDepthOffset(0.375);
  this->SetMaximumPieces(8);
  this->SetNumberOfRegions(1);
  // The adaptive mode's levels are the presets (AdaptiveQuality.h).
  const FrameQuality q = LevelQuality(preset);
  this->SetNumberOfCoefficients(q.Coefficients);
  this->SetStoragePrecision(q.StoragePrecision);
  this->SetShadowMapSize(q.Columns, q.Rows);
  this->SetRectification(q.Rectification);
  this->SetQualityModeToFixed();
}

void vtkPrefilteredScatteringPass::SetQualityMode(int mode)
{
  this->SetParameter("QualityMode", mode, int(QUALITY_FIXED), int(QUALITY_ADAPTIVE), this->QualityMode);
}

std::unique_ptr<vtkScatteringPass::MethodState> vtkPrefilteredScatteringPass::NewMethodState() const
{
  return std::make_unique<LightStages>();
}

vtkPrefilteredScatteringPass::LightStages& vtkPrefilteredScatteringPass::L()
{
  return static_cast<LightStages&>(*this->GetMethodState());
}

const vtkPrefilteredScatteringPass::LightStages* vtkPrefilteredScatteringPass::FirstLight() const
{
  return static_cast<const LightStages*>(this->GetMethodStateOf(0));
}

std::string vtkPrefilteredScatteringPass::RayMarchedBecause(const FrameInput& frame) const
{
  // The rectification around a light's position assumes rays from one eye (Sec. 6.2): the
  // reference renders a parallel camera's view of these lights, at its cost.
  return frame.Light.IsPositional() && frame.Camera.Parallel
    ? "the prefiltered method handles positional (spot and point) lights for perspective "
      "cameras only"
    : "";
}

bool vtkPrefilteredScatteringPass::PrepareScattering(const vtkRenderState*, const FrameInput& frame)
{
  // A light the method cannot scatter is ray-marched, as vtkRayMarchedScatteringPass does at
  // its defaults: a method switch of this light's stages.
  const pss::gl::Capabilities gl = pss::gl::QueryCapabilities();
  const std::string because = gl.HasComputeShaders() ? this->RayMarchedBecause(frame) : "";
  this->L().RayMarched = !gl.HasComputeShaders() || !because.empty();
  if (this->L().RayMarched)
  {
    if (!gl.HasComputeShaders())
    {
      this->WarnOnce("OpenGL " + gl.VersionString() +
          " has no compute shaders (4.3 and later have them), which the prefilter needs: "
          "ray marching instead (vtkRayMarchedScatteringPass, 256 steps)",
        "no compute");
    }
    else
    {
      this->WarnOnce(because + ": ray marching instead (vtkRayMarchedScatteringPass, 256 steps)",
        "ray marched light");
    }
    return this->PrepareRayMarch(frame, StandInRayMarch());
  }
  // Stages 1 and 2 depend on what the frame key holds only: when it did not change, the
  // filtered-basis textures (and the rectification they were made with) are still right.
  if (!this->L().PrefilterKey.empty() && frame.Key == this->L().PrefilterKey)
  {
    return true;
  }
  const bool adaptive = this->QualityMode == QUALITY_ADAPTIVE;
  FrameQuality quality = adaptive ? this->LevelQuality(this->L().AdaptiveLevel) : this->FixedQuality();
  std::vector<float> rowRays;
  if (!this->RenderRectifiedMap(frame, quality, rowRays))
  {
    return false;
  }
  if (adaptive)
  {
    // The adaptive mode (AdaptiveQuality.h): the level for what this map contains. Another
    // level renders the map again at its settings (its size, or the rectification, differ);
    // the level is kept between frames, so that happens when the scene changes, not each frame.
    this->BeginStage("adaptive");
    const pss::SceneComplexity scene = this->MeasureScene(frame, rowRays);
    this->EndStage();
    this->L().ShadowEdges = scene.ShadowEdges;
    const pss::QualityLevel level =
      pss::ChooseQualityLevel(scene, pss::QualityLevel(this->L().AdaptiveLevel));
    if (int(level) != this->L().AdaptiveLevel)
    {
      this->L().AdaptiveLevel = int(level);
      quality = this->LevelQuality(this->L().AdaptiveLevel);
      if (!this->RenderRectifiedMap(frame, quality, rowRays))
      {
        return false;
      }
    }
  }
  this->L().Coefficients = quality.Coefficients;
  this->L().StoragePrecision = quality.StoragePrecision;
  return this->FinishPrefilter(frame, rowRays);
}

vtkPrefilteredScatteringPass::FrameQuality vtkPrefilteredScatteringPass::FixedQuality() const
{
  return { this->NumberOfCoefficients, this->StoragePrecision, this->ShadowMapSize[0],
    this->ShadowMapSize[1], this->Rectification };
}

vtkPrefilteredScatteringPass::FrameQuality vtkPrefilteredScatteringPass::LevelQuality(int level)
{
  const pss::QualitySettings s = pss::QualityLevelSettings(pss::QualityLevel(level));
  return { s.Coefficients, s.StoragePrecision, s.Columns, s.Rows,
    s.Reprojection ? RECTIFICATION_REPROJECTION : RECTIFICATION_AUTO };
}

pss::SceneComplexity vtkPrefilteredScatteringPass::MeasureScene(
  const FrameInput& frame, const std::vector<float>& rowRays)
{
  pss::SceneComplexity scene;
  if (this->L().Linear && !this->L().Parallel)
  {
    scene.AngleToLightAxis =
      static_cast<const pss::LinearRectification&>(*this->L().Rectification).MinAngleToLightAxis();
  }
  else if (!this->L().Parallel && !this->L().Positional)
  {
    scene.AngleToLightAxis = static_cast<const pss::ReprojectionRectification&>(*this->L().Rectification)
                               .Bounds()
                               .MinAngleToLightAxis();
  }

  // The shadow edges per row, counted on the GPU (pssMeasureEdges.comp.glsl).
  LightStages& gl = this->L();
  const int columns = this->L().ShadowMapSize[0], rows = this->L().ShadowMapSize[1];
  std::string error;
  const std::string source =
    std::string("#version 430\n") + pssScatteringCommon + pssMeasureEdges;
  if (!gl.MeasureEdgesProgram.Ready(source, error))
  {
    vtkErrorMacro("could not build the adaptive quality's measuring shader:\n" << error);
    return scene;
  }
  std::vector<float> edges(size_t(rows), 0.0f);
  gl.RowEdges.Upload(edges);
  pss::gl::ComputeProgram& p = gl.MeasureEdgesProgram;
  p.Use(this->GetContext());
  p.SetInt("pssColumns", columns);
  p.SetInt("pssRows", rows);
  p.SetFloat("pssSigmaT", float(frame.SigmaT));
  p.SetFloat("pssEdgeDepthStep", float(pss::ShadowEdgeDepthStep));
  p.SetInt("pssAngularForms", this->L().Positional ? 1 : 0);
  vtkTextureObject* map = this->GetRectifiedShadowMap();
  map->Activate();
  p.SetInt("pssRectifiedShadowMap", map->GetTextureUnit());
  gl.RowRays.Bind(2);
  gl.RowEdges.Bind(4);
  p.Dispatch1D(rows, 64);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  map->Deactivate();
  gl.RowEdges.Read(edges);
  vtkOpenGLCheckErrorMacro("failed after measuring the shadow edges");
  double sum = 0.0;
  for (float e : edges)
  {
    sum += std::isfinite(e) ? e : 0.0;
  }
  scene.ShadowEdges = rows > 0 ? sum / rows : 0.0;
  return scene;
}

bool vtkPrefilteredScatteringPass::RenderRectifiedMap(
  const FrameInput& frame, const FrameQuality& quality, std::vector<float>& rowRays)
{
  if (frame.Light.IsPositional())
  {
    return this->RenderPositionalMap(frame, quality, rowRays);
  }
  this->L().Positional = false;
  // A light pattern: Auto takes the reprojection. The linear map's first column holds the
  // whole stretch from the eye to its near plane (fitted to the scene), where the pattern
  // varies; TestLightPatterns' directional light measured relative RMSE 0.081 against the core
  // through the linear map, 0.011 through the reprojection.
  const pss::RectificationMode mode = quality.Rectification == RECTIFICATION_LINEAR
    ? pss::RectificationMode::Linear
    : quality.Rectification == RECTIFICATION_REPROJECTION || frame.Light.HasPattern()
    ? pss::RectificationMode::Reprojection
    : pss::RectificationMode::Auto;
  pss::RectificationChoice choice = pss::SelectRectification(frame.Camera, frame.Light.Direction,
    mode, frame.HasSceneBounds ? frame.SceneBounds : nullptr);
  if (choice.FellBack)
  {
    this->WarnOnce("the linear rectification cannot be built for this view (the light axis is "
                   "in the view cone): using the reprojection");
  }
  if (!choice.Chosen->IsValid() && frame.Camera.Parallel)
  {
    this->WarnOnce("the parallel camera looks within 1 degree of the light's axis, where the "
                   "epipolar slices are undefined: rendering without scattering (the ray-marched "
                   "pass renders this view)");
    return false;
  }
  if (!choice.Chosen->IsValid())
  {
    this->WarnOnce("the rectification is degenerate for this camera and light: rendering "
                   "without scattering");
    return false;
  }
  const pss::Rectification& rect = *choice.Chosen;

  int columns = quality.Columns, rows = quality.Rows;
  if (columns <= 0)
  {
    columns = pss::DefaultRectifiedColumns(frame.Width, frame.Height, quality.Coefficients);
  }
  if (rows <= 0)
  {
    rows = std::min(rect.SliceCount(frame.Width, frame.Height), 1024);
  }
  columns = this->ClampTextureSize("the rectified shadow map's columns", std::max(columns, 4), frame);
  rows = this->ClampTextureSize("the rectified shadow map's rows", std::max(rows, 2), frame);
  this->L().ShadowMapSize[0] = columns;
  this->L().ShadowMapSize[1] = rows;

  rowRays = this->MakeRowForms(rect, columns, rows);
  this->L().Linear = choice.Linear;
  this->L().Parallel = frame.Camera.Parallel;
  this->L().Rectification = std::move(choice.Chosen);

  if (const glm::dmat4* matrix = this->L().Rectification->RenderMatrix())
  {
    // Stage 1 (Sec. 6.1): the shadow map is born rectified (the linear matrix, or the parallel
    // camera's affine one); no resampling stage.
    this->BeginStage("shadow map");
    this->GetLightDepthMap()->Render(frame.Renderer, *matrix, columns, rows);
    this->EndStage();
  }
  else
  {
    // Stage 1: the light's standard shadow map, as fine as the rectified map needs it.
    const int lightMapSize = std::min(
      std::clamp(2 * std::max(columns, rows), 512, 4096), frame.MaxTextureSize);
    this->BeginStage("shadow map");
    this->GetLightDepthMap()->Render(frame.Renderer, frame.Shadow.WorldToClip, lightMapSize,
      lightMapSize, frame.Shadow.HasBlockers);
    this->EndStage();
    this->BeginStage("rectification");
    const bool rectified = this->Rectify(frame);
    this->EndStage();
    if (!rectified)
    {
      return false;
    }
  }
  return true;
}

bool vtkPrefilteredScatteringPass::RenderPositionalMap(
  const FrameInput& frame, const FrameQuality& quality, std::vector<float>& rowRays)
{
  // Sec. 6.2: the rectification around the light's position (PositionalRectification), the
  // light's cube-face shadow maps resampled into it, then the prefilter as for any light.
  auto rect = std::make_unique<pss::PositionalRectification>(frame.Camera, frame.Light.Position);
  if (!rect->IsValid())
  {
    this->WarnOnce("the rectification around the light is degenerate (the light at the eye?): "
                   "rendering without scattering");
    return false;
  }
  int columns = quality.Columns, rows = quality.Rows;
  columns = columns > 0 ? columns
                      : pss::DefaultRectifiedColumns(frame.Width, frame.Height, quality.Coefficients);
  rows = rows > 0 ? rows : std::min(rect->SliceCount(frame.Width, frame.Height), 1024);
  columns = this->ClampTextureSize("the rectified shadow map's columns", std::max(columns, 4), frame);
  rows = this->ClampTextureSize("the rectified shadow map's rows", std::max(rows, 2), frame);
  this->L().ShadowMapSize[0] = columns;
  this->L().ShadowMapSize[1] = rows;
  rowRays = this->MakeRowForms(*rect, columns, rows);
  this->L().Linear = false;
  this->L().Parallel = false;
  this->L().Positional = true;
  this->L().Rectification = std::move(rect);

  this->BeginStage("shadow map");
  this->RenderShadowFaces(frame, std::clamp(2 * std::max(columns, rows), 512, 2048));
  this->EndStage();
  this->BeginStage("rectification");
  const bool rectified = this->RectifyPositional(frame);
  this->EndStage();
  if (!rectified)
  {
    return false;
  }
  return true;
}

std::vector<float> vtkPrefilteredScatteringPass::MakeRowForms(
  const pss::Rectification& rect, int columns, int rows)
{
  // Sec. 4.1: one reference ray per slice, the bisectrix of its limit rays; its texel
  // distances (uniform steps Delta_opt, the linear map's harmonic ones, the law of sines
  // around a positional light) weight the row.
  this->L().RowForms.resize(size_t(4) * rows);
  std::vector<float> rowRays(size_t(4) * rows);
  for (int row = 0; row < rows; ++row)
  {
    const glm::dvec4 form = rect.TexelDistanceForm(rect.ReferenceRay((row + 0.5) / rows), columns);
    for (int k = 0; k < 4; ++k)
    {
      const double value = std::isfinite(form[k]) ? std::clamp(form[k], -1e30, 1e30) : 1e30;
      this->L().RowForms[4 * row + k] = value;
      rowRays[4 * row + k] = float(value);
    }
  }
  this->L().RowRays.Upload(rowRays); // read by the measurement and the prefilter
  return rowRays;
}

bool vtkPrefilteredScatteringPass::FinishPrefilter(const FrameInput& frame, const std::vector<float>& rowRays)
{
  if (frame.Light.HasPattern())
  {
    // Each texel's light ray through its reference ray's point (pssPrefilter.comp.glsl).
    const pss::Rectification& rect = *this->L().Rectification;
    const int rows = this->L().ShadowMapSize[1];
    std::vector<float> lines(size_t(8) * rows, 0.0f);
    for (int row = 0; row < rows; ++row)
    {
      const glm::vec3 origin(rect.RowOrigin((row + 0.5) / rows) - frame.Camera.Eye);
      const glm::vec3 direction(rect.ReferenceRay((row + 0.5) / rows));
      std::copy(glm::value_ptr(origin), glm::value_ptr(origin) + 3, &lines[8 * row]);
      std::copy(glm::value_ptr(direction), glm::value_ptr(direction) + 3, &lines[8 * row + 4]);
    }
    this->L().RowLines.Upload(lines);
  }
  // The composite reads each row's reference form: its pieces (pssFractionInPieces, and
  // around a positional light pssPrefixSums).
  if (!this->L().RowFormsTexture)
  {
    this->L().RowFormsTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->L().RowFormsTexture->SetContext(this->GetContext());
  }
  this->L().RowFormsTexture->Create2DFromRaw(this->L().ShadowMapSize[1], 1, 4, VTK_FLOAT,
    const_cast<float*>(rowRays.data()));
  this->BeginStage(this->RowStageName());
  const bool prefiltered = this->ProcessRows(frame);
  this->EndStage();
  if (!prefiltered)
  {
    return false;
  }
  this->L().PrefilterKey = frame.Key;
  ++this->L().PrefilterCount;
  return true;
}

bool vtkPrefilteredScatteringPass::RectifyPositional(const FrameInput& frame)
{
  vtkOpenGLRenderWindow* window = this->GetContext();
  const int columns = this->L().ShadowMapSize[0], rows = this->L().ShadowMapSize[1];
  LightStages& gl = this->L();
  this->AllocateRectifiedShadowMap(columns, rows);
  std::string log;
  const std::string source = std::string("#version 430\n") + pssScatteringCommon + pssShadowFaces +
    pssRectifyPositional;
  if (!gl.RectifyPositionalProgram.Ready(source, log))
  {
    vtkErrorMacro("could not build the positional rectification compute shader:\n" << log);
    return false;
  }
  const auto& rect = static_cast<const pss::PositionalRectification&>(*this->L().Rectification);
  const pss::ReprojectionBounds& b = rect.Bounds();
  const PositionalLightUniforms u = MakePositionalLightUniforms(frame);
  pss::gl::ComputeProgram& p = gl.RectifyPositionalProgram;
  p.Use(window);
  p.SetVec3("pssLightPosition", u.Position);
  p.SetVec3("pssSliceAxis", glm::value_ptr(ToFloat(rect.LightDirection())));
  p.SetVec3("pssFrameE1", glm::value_ptr(ToFloat(rect.Frame().E1)));
  p.SetVec3("pssFrameE2", glm::value_ptr(ToFloat(rect.Frame().E2)));
  p.SetFloat("pssPhiMin", float(b.PhiMin));
  p.SetFloat("pssPhiRange", float(b.PhiMax - b.PhiMin));
  p.SetFloat("pssBetaMax", float(rect.BetaMax()));
  p.SetFloat("pssThetaMax", float(b.ThetaMax));
  p.SetFloat("pssThetaSpan", float(b.ThetaMax - b.ThetaMin));
  p.SetFloat("pssMargin", float(rect.DepthMargin()));
  p.SetInt("pssColumns", columns);
  p.SetInt("pssRows", rows);
  p.SetInts("pssFaceSlot", 6, u.FaceSlot);
  p.SetMat4s("pssFaceEyeToClip", 6, u.FaceEyeToClip);
  for (int i = 0; i < this->GetNumberOfShadowFaces(); ++i)
  {
    vtkTextureObject* depth = this->GetShadowFace(i)->GetDepthTexture();
    depth->Activate();
    p.SetInt(("pssFaceDepth" + std::to_string(i)).c_str(), depth->GetTextureUnit());
  }
  glBindImageTexture(0, gl.RectifiedShadowMap->GetHandle(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  p.Dispatch2D(columns, rows, 8);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  for (int i = 0; i < this->GetNumberOfShadowFaces(); ++i)
  {
    this->GetShadowFace(i)->GetDepthTexture()->Deactivate();
  }
  vtkOpenGLCheckErrorMacro("failed after the positional rectification");
  return true;
}

void vtkPrefilteredScatteringPass::AllocateRectifiedShadowMap(int columns, int rows)
{
  LightStages& gl = this->L();
  if (!gl.RectifiedShadowMap)
  {
    gl.RectifiedShadowMap = vtkSmartPointer<vtkTextureObject>::New();
    gl.RectifiedShadowMap->SetContext(this->GetContext());
    gl.RectifiedShadowMap->SetFormat(GL_RED);
    gl.RectifiedShadowMap->SetInternalFormat(GL_R32F);
    gl.RectifiedShadowMap->SetDataType(GL_FLOAT);
    gl.RectifiedShadowMap->Allocate2D(columns, rows, 1, VTK_FLOAT);
  }
  gl.RectifiedShadowMap->Resize(columns, rows);
}

vtkTextureObject* vtkPrefilteredScatteringPass::GetRectifiedShadowMap()
{
  return this->L().RenderedDirectly() ? this->GetLightDepthMap()->GetDepthTexture()
                               : this->L().RectifiedShadowMap.GetPointer();
}

bool vtkPrefilteredScatteringPass::Rectify(const FrameInput& frame)
{
  vtkOpenGLRenderWindow* window = this->GetContext();
  const int columns = this->L().ShadowMapSize[0], rows = this->L().ShadowMapSize[1];
  LightStages& gl = this->L();
  this->AllocateRectifiedShadowMap(columns, rows);

  std::string log;
  const std::string source =
    std::string("#version 430\n") + pssScatteringCommon + pssRectifyReprojection;
  if (!gl.RectifyProgram.Ready(source, log))
  {
    vtkErrorMacro("could not build the rectification compute shader:\n" << log);
    return false;
  }
  const auto& rect = static_cast<const pss::ReprojectionRectification&>(*this->L().Rectification);
  const pss::ReprojectionBounds& b = rect.Bounds();
  pss::gl::ComputeProgram& p = gl.RectifyProgram;
  p.Use(window);
  vtkTextureObject* lightDepth = this->GetLightDepthMap()->GetDepthTexture();
  lightDepth->Activate();
  p.SetInt("pssLightDepth", lightDepth->GetTextureUnit());
  const glm::mat4 lightEyeToClip(frame.LightEyeToClip);
  p.SetMat4("pssLightEyeToClip", glm::value_ptr(lightEyeToClip));
  p.SetVec3("pssFrameE1", glm::value_ptr(ToFloat(rect.Frame().E1)));
  p.SetVec3("pssFrameE2", glm::value_ptr(ToFloat(rect.Frame().E2)));
  p.SetFloat("pssPhiMin", float(b.PhiMin));
  p.SetFloat("pssPhiRange", float(b.PhiMax - b.PhiMin));
  p.SetFloat("pssRMax", float(b.RMax));
  p.SetFloat("pssThetaMax", float(b.ThetaMax));
  p.SetFloat("pssThetaSpan", float(b.ThetaMax - b.ThetaMin));
  p.SetFloat("pssMargin", float(rect.DepthMargin()));
  p.SetFloat("pssVNear", float(frame.Shadow.VNear));
  p.SetFloat("pssVFar", float(frame.Shadow.VFar));
  p.SetInt("pssColumns", columns);
  p.SetInt("pssRows", rows);
  p.SetInt("pssHasBlockers", frame.Shadow.HasBlockers ? 1 : 0);
  glBindImageTexture(0, gl.RectifiedShadowMap->GetHandle(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  p.Dispatch2D(columns, rows, 8);
  // The prefilter reads the map with texelFetch. (llvmpipe dispatches synchronously, so no
  // test here can catch a missing barrier: docs/environment.md.)
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  lightDepth->Deactivate();
  vtkOpenGLCheckErrorMacro("failed after the rectification");
  return true;
}

bool vtkPrefilteredScatteringPass::Prefilter(const FrameInput& frame)
{
  vtkOpenGLRenderWindow* window = this->GetContext();
  LightStages& gl = this->L();
  const int columns = this->L().ShadowMapSize[0], rows = this->L().ShadowMapSize[1];
  const int layers = this->L().Coefficients / 2;
  // A light pattern: a set of layers per colour channel (one for a grey pattern) and the
  // pattern's own average.
  const bool patterned = frame.Light.HasPattern();
  const int channels = patterned ? pss::gl::LightPatternTexture::Channels(*frame.Light.Pattern) : 1;
  this->L().PatternChannels = patterned ? channels : 0;
  std::string error;
  if (!gl.FilteredBasis.Allocate(columns, rows, patterned ? channels * layers + 1 : layers,
        pss::gl::FilteredBasisInternalFormat(this->L().StoragePrecision), error))
  {
    vtkErrorMacro("cannot allocate the filtered-basis textures: " << error
                                                                  << "; use a smaller ShadowMapSize or NumberOfCoefficients");
    return false;
  }
  const std::string source = "#version 430\n#define PSS_LAYERS " + std::to_string(layers) +
    "\n#define PSS_IMAGE_FORMAT " + pss::gl::FilteredBasisImageFormat(this->L().StoragePrecision) +
    "\n" + pss::gl::LightPatternTexture::Define(frame.Light) + pssScatteringCommon +
    pssLightPattern + pssPrefilter;
  if (!gl.PrefilterProgram.Ready(source, error))
  {
    vtkErrorMacro("could not build the prefilter compute shader:\n" << error);
    return false;
  }
  int regionStart[4];
  const int regions = RegionStartUniform(columns, this->NumberOfRegions, regionStart);
  pss::gl::ComputeProgram& p = gl.PrefilterProgram;
  p.Use(window);
  p.SetInt("pssColumns", columns);
  p.SetInt("pssRows", rows);
  p.SetInt("pssRegions", regions);
  p.SetInts("pssRegionStart", 4, regionStart);
  p.SetFloat("pssSigmaT", float(frame.SigmaT));
  p.SetFloat("pssEmptyDepth",
    float(pss::EmptyTexelDepth(this->L().Coefficients, this->ReconstructionFor(this->L().Parallel).DepthOffset)));
  p.SetInt("pssAngularForms", this->L().Positional ? 1 : 0);
  vtkTextureObject* map = this->GetRectifiedShadowMap();
  map->Activate();
  p.SetInt("pssRectifiedShadowMap", map->GetTextureUnit());
  gl.FilteredBasis.BindImage(1, GL_WRITE_ONLY);
  gl.RowRays.Bind(2);
  if (patterned)
  {
    gl.RowLines.Bind(3);
    const int unit = this->GetLightPattern().Activate(window, frame.Light);
    pss::gl::LightPatternTexture::Set(
      p, pss::gl::LightPatternTexture::MakeUniforms(frame.Light, frame.Camera.Eye), unit);
  }
  p.Dispatch1D(rows * regions, 64);
  if (patterned)
  {
    this->GetLightPattern().Deactivate();
  }
  map->Deactivate();
  // The composite samples the textures; tests read them back with glGetTexImage.
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  vtkOpenGLCheckErrorMacro("failed after the prefilter");
  return true;
}

std::string vtkPrefilteredScatteringPass::GetCompositeDefines()
{
  if (this->L().RayMarched)
  {
    return std::string();
  }
  // What is fixed for the frame is compiled in, so that a frame runs none of the branches of
  // the others: the rectification kind, M, regions, pieces, ringing suppression.
  int regionStart[4];
  const int regions =
    RegionStartUniform(this->L().ShadowMapSize[0], this->NumberOfRegions, regionStart);
  const pss::Reconstruction how = this->ReconstructionFor(this->L().Parallel);
  return "#define PSS_RECTIFICATION_KIND " + std::to_string(this->L().RectificationKind()) + "\n" +
    "#define PSS_LAYERS " + std::to_string(this->L().Coefficients / 2) + "\n" +
    "#define PSS_REGIONS " + std::to_string(regions) + "\n" +
    "#define PSS_MAX_PIECES " + std::to_string(how.MaximumPieces) + "\n" +
    "#define PSS_RINGING_SUPPRESSION " + (how.RingingSuppression ? "1" : "0") + "\n";
}

std::string vtkPrefilteredScatteringPass::GetScatteredFractionSource()
{
  if (this->L().RayMarched)
  {
    return GetRayMarchSource();
  }
  return this->GetRectifiedRaySource() + pssCompositePrefiltered;
}

std::string vtkPrefilteredScatteringPass::GetRectifiedRaySource()
{
  // The epipole disc (EpipoleDisc.h) where the reprojection's light axis comes within its
  // radius of the view; compiled out otherwise, so that it costs nothing off screen.
  this->L().EpipoleDisc = false;
  if (!this->L().Positional && !this->L().Parallel && !this->L().Linear &&
    this->L().Rectification)
  {
    const auto& rect = static_cast<const pss::ReprojectionRectification&>(*this->L().Rectification);
    this->L().EpipoleDisc = pss::EpipoleDiscOnScreen(
      rect.Bounds().MinAngleToLightAxis(), glm::radians(this->EpipoleDiscRadius));
  }
  return (this->L().EpipoleDisc ? std::string("#define PSS_EPIPOLE_DISC\n") + pssShadowMarch
                                     : std::string()) +
    pssRectifiedRay;
}

void vtkPrefilteredScatteringPass::SetScatteredFractionUniforms(
  vtkShaderProgram* program, const FrameInput& frame)
{
  if (this->L().RayMarched)
  {
    this->SetRayMarchUniforms(program, frame, StandInRayMarch());
    return;
  }
  const int columns = this->L().ShadowMapSize[0];
  this->L().BasisTextureUnit = this->GetContext()->GetTextureUnitManager()->Allocate();
  this->L().FilteredBasis.BindSampler(this->GetContext()->GetState(), this->L().BasisTextureUnit);
  program->SetUniformi("pssFilteredBasis", this->L().BasisTextureUnit);
  int regionStart[4];
  RegionStartUniform(columns, this->NumberOfRegions, regionStart);
  program->SetUniform1iv("pssRegionStart", 4, regionStart);
  const pss::Reconstruction how = this->ReconstructionFor(this->L().Parallel);
  // The ray coefficients' factors f_k = 2 / c_k, times Lanczos' sigma (pssRayCoefficients).
  std::vector<float> scale(size_t(this->L().Coefficients));
  for (int k = 1; k <= this->L().Coefficients; ++k)
  {
    const double c = 3.14159265358979323846 * (2 * k - 1);
    scale[k - 1] = float(2.0 / c * (how.Lanczos ? pss::LanczosSigma(k, this->L().Coefficients) : 1.0));
  }
  program->SetUniform1fv("pssCoefficientScale", this->L().Coefficients, scale.data());
  program->SetUniformf("pssDepthOffset", float(how.DepthOffset / this->L().Coefficients));
  program->SetUniformf("pssPieceDepth", float(how.PieceDepth));
  this->SetRectifiedRayUniforms(program, frame);
}

void vtkPrefilteredScatteringPass::SetRectifiedRayUniforms(vtkShaderProgram* program, const FrameInput& frame)
{
  const int columns = this->L().ShadowMapSize[0];
  program->SetUniformi("pssColumns", columns);
  // The rows' reference-ray distances (pssRowForms) and the weights they were made with.
  this->L().RowFormsTexture->Activate();
  program->SetUniformi("pssRowForms", this->L().RowFormsTexture->GetTextureUnit());
  this->L().RowFormsBound = true;
  if (this->L().Positional)
  {
    const auto& rect = static_cast<const pss::PositionalRectification&>(*this->L().Rectification);
    SetPositionalLightUniforms(program, MakePositionalLightUniforms(frame));
    program->SetUniform3f("pssSliceAxis", glm::value_ptr(ToFloat(rect.LightDirection())));
    program->SetUniformf("pssBetaStep", float(rect.BetaMax() / columns));
    program->SetUniformf("pssLightDistance", float(rect.LightDistance()));
    this->SetSliceUniforms(program, rect.Frame(), rect.Bounds(), rect.DepthMargin());
    return;
  }
  if (const glm::dmat4* matrix = this->L().Rectification->RenderMatrix())
  {
    glm::mat4 eyeToClip(*matrix * glm::translate(glm::dmat4(1.0), this->L().Rectification->Camera().Eye));
    program->SetUniformMatrix4x4("pssRectification", glm::value_ptr(eyeToClip));
  }
  if (this->L().Parallel)
  {
    const auto& parallel = static_cast<const pss::ParallelRectification&>(*this->L().Rectification);
    program->SetUniformf("pssTexelLength", float(parallel.ColumnLength() / columns));
    return;
  }
  if (this->L().Linear)
  {
    const auto& linear = static_cast<const pss::LinearRectification&>(*this->L().Rectification);
    program->SetUniformf("pssNear", float(linear.NearDistance()));
    program->SetUniformf("pssFar", float(linear.FarDistance()));
    return;
  }
  const auto& rect = static_cast<const pss::ReprojectionRectification&>(*this->L().Rectification);
  this->SetSliceUniforms(program, rect.Frame(), rect.Bounds(), rect.DepthMargin());
  if (this->L().EpipoleDisc)
  {
    // The standard shadow map the reprojection resampled, marched inside the disc.
    vtkTextureObject* lightDepth = this->GetLightDepthMap()->GetDepthTexture();
    lightDepth->Activate();
    this->L().LightDepthBound = true;
    program->SetUniformi("pssLightDepth", lightDepth->GetTextureUnit());
    const glm::mat4 lightEyeToClip(frame.LightEyeToClip);
    program->SetUniformMatrix4x4("pssLightEyeToClip", const_cast<float*>(glm::value_ptr(lightEyeToClip)));
    const double radius = glm::radians(this->EpipoleDiscRadius);
    program->SetUniformf("pssEpipoleRadius", float(radius));
    program->SetUniformf("pssEpipoleInner", float(pss::EpipoleDiscInnerFraction * radius));
    program->SetUniformi("pssEpipoleSteps", this->EpipoleDiscSteps);
  }
}

void vtkPrefilteredScatteringPass::SetSliceUniforms(vtkShaderProgram* program,
  const pss::EpipolarFrame& frame, const pss::ReprojectionBounds& b, double margin)
{
  program->SetUniform3f("pssFrameE1", glm::value_ptr(ToFloat(frame.E1)));
  program->SetUniform3f("pssFrameE2", glm::value_ptr(ToFloat(frame.E2)));
  program->SetUniformf("pssPhiMid", float(0.5 * (b.PhiMin + b.PhiMax)));
  program->SetUniformf("pssPhiRange", float(b.PhiMax - b.PhiMin));
  program->SetUniformf("pssRMax", float(b.RMax));
  program->SetUniformf("pssThetaMax", float(b.ThetaMax));
  program->SetUniformf("pssThetaSpan", float(b.ThetaMax - b.ThetaMin));
  program->SetUniformf("pssMargin", float(margin));
}

void vtkPrefilteredScatteringPass::FinishComposite()
{
  if (this->L().RayMarched)
  {
    this->FinishRayMarch();
    return;
  }
  if (this->L().LightDepthBound)
  {
    this->GetLightDepthMap()->GetDepthTexture()->Deactivate();
    this->L().LightDepthBound = false;
  }
  if (this->L().RowFormsBound)
  {
    this->L().RowFormsTexture->Deactivate();
    this->L().RowFormsBound = false;
  }
  if (this->L().BasisTextureUnit >= 0)
  {
    vtkOpenGLState* state = this->GetContext()->GetState();
    state->vtkglActiveTexture(GL_TEXTURE0 + this->L().BasisTextureUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    this->GetContext()->GetTextureUnitManager()->Free(this->L().BasisTextureUnit);
    this->L().BasisTextureUnit = -1;
  }
}

bool vtkPrefilteredScatteringPass::ReadRectifiedShadowMap(pss::RectifiedShadowMap& out)
{
  if (!this->GetRectifiedShadowMap() || this->L().ShadowMapSize[0] <= 0)
  {
    vtkErrorMacro("no rectified shadow map: render a frame with scattering first");
    return false;
  }
  out = pss::RectifiedShadowMap(this->L().ShadowMapSize[0], this->L().ShadowMapSize[1]);
  glBindTexture(GL_TEXTURE_2D, this->GetRectifiedShadowMap()->GetHandle());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTexImage(GL_TEXTURE_2D, 0, this->L().RenderedDirectly() ? GL_DEPTH_COMPONENT : GL_RED, GL_FLOAT,
    out.Depth.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return true;
}

bool vtkPrefilteredScatteringPass::ReadFilteredBasis(pss::FilteredBasis& out)
{
  const pss::gl::ArrayTexture& tex = this->L().FilteredBasis;
  if (tex.Width() <= 0)
  {
    vtkErrorMacro("no filtered-basis textures: render a frame with scattering first");
    return false;
  }
  std::vector<float> layers;
  tex.Read(layers);
  out.Columns = tex.Width();
  out.Rows = tex.Height();
  // With a light pattern, the first channel's layers.
  const int basisLayers = this->L().PatternChannels > 0
    ? (tex.Layers() - 1) / this->L().PatternChannels
    : tex.Layers();
  out.Coefficients = 2 * basisLayers;
  out.Regions = pss::RegionStarts(out.Columns, this->NumberOfRegions);
  const int n = 2 * out.Coefficients;
  out.Values.assign(size_t(out.Columns) * out.Rows * n, 0.0f);
  for (int l = 0; l < basisLayers; ++l)
  {
    for (size_t texel = 0; texel < size_t(out.Columns) * out.Rows; ++texel)
    {
      for (int k = 0; k < 4; ++k)
      {
        out.Values[texel * n + 4 * l + k] = layers[(size_t(l) * out.Columns * out.Rows + texel) * 4 + k];
      }
    }
  }
  return true;
}

long long vtkPrefilteredScatteringPass::LightStages::Bytes() const
{
  return this->FilteredBasis.Bytes() +
    (this->RectifiedShadowMap ? 4LL * this->ShadowMapSize[0] * this->ShadowMapSize[1] : 0LL);
}

void vtkPrefilteredScatteringPass::LightStages::Release(bool contextCurrent)
{
  this->RectifiedShadowMap = nullptr; // these two free themselves through their resource callbacks
  this->RowFormsTexture = nullptr;
  for (pss::gl::ComputeProgram* program : { &this->RectifyProgram, &this->RectifyPositionalProgram,
         &this->PrefilterProgram, &this->MeasureEdgesProgram })
  {
    contextCurrent ? program->Release() : program->Abandon();
  }
  for (pss::gl::StorageBuffer* buffer : { &this->RowRays, &this->RowLines, &this->RowEdges })
  {
    contextCurrent ? buffer->Release() : buffer->Abandon();
  }
  contextCurrent ? this->FilteredBasis.Release() : this->FilteredBasis.Abandon();
  this->PrefilterKey.clear();
}

int vtkPrefilteredScatteringPass::GetLastFrameQualityLevel() const
{
  const LightStages* light = this->FirstLight();
  return this->QualityMode == QUALITY_ADAPTIVE ? (light ? light->AdaptiveLevel : PRESET_BALANCED) : -1;
}

int vtkPrefilteredScatteringPass::GetLastFrameCoefficients() const
{
  const LightStages* light = this->FirstLight();
  return light ? light->Coefficients : this->NumberOfCoefficients;
}

double vtkPrefilteredScatteringPass::GetLastFrameShadowEdges() const
{
  const LightStages* light = this->FirstLight();
  return light ? light->ShadowEdges : 0.0;
}

bool vtkPrefilteredScatteringPass::GetLastFrameLinear() const
{
  const LightStages* light = this->FirstLight();
  return light && light->Linear;
}

bool vtkPrefilteredScatteringPass::GetLastFrameParallel() const
{
  const LightStages* light = this->FirstLight();
  return light && light->Parallel;
}

bool vtkPrefilteredScatteringPass::GetLastFrameEpipoleDisc() const
{
  const LightStages* light = this->FirstLight();
  return light && light->EpipoleDisc;
}

bool vtkPrefilteredScatteringPass::GetLastFramePositional() const
{
  const LightStages* light = this->FirstLight();
  return light && light->Positional;
}

bool vtkPrefilteredScatteringPass::GetLastFrameRayMarched() const
{
  const LightStages* light = this->FirstLight();
  return light && light->RayMarched;
}

int* vtkPrefilteredScatteringPass::GetLastShadowMapSize()
{
  static int none[2] = { 0, 0 };
  const LightStages* light = this->FirstLight();
  return light ? const_cast<int*>(light->ShadowMapSize) : none;
}

int vtkPrefilteredScatteringPass::GetPrefilterCount() const
{
  const LightStages* light = this->FirstLight();
  return light ? light->PrefilterCount : 0;
}

const pss::Rectification* vtkPrefilteredScatteringPass::GetLastRectification() const
{
  const LightStages* light = this->FirstLight();
  return light ? light->Rectification.get() : nullptr;
}

const std::vector<double>& vtkPrefilteredScatteringPass::GetRowTexelDistanceForms() const
{
  static const std::vector<double> none;
  const LightStages* light = this->FirstLight();
  return light ? light->RowForms : none;
}

void vtkPrefilteredScatteringPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "QualityMode: " << (this->QualityMode == QUALITY_ADAPTIVE ? "Adaptive" : "Fixed");
  if (this->QualityMode == QUALITY_ADAPTIVE)
  {
    os << " (last frame: " << pss::QualityLevelName(pss::QualityLevel(this->GetLastFrameQualityLevel()))
       << ", M " << this->GetLastFrameCoefficients() << ", shadow edges per row "
       << this->GetLastFrameShadowEdges() << "; the parameters below apply in Fixed mode)";
  }
  os << "\n";
  os << indent << "NumberOfCoefficients: " << this->NumberOfCoefficients << "\n";
  os << indent << "ShadowMapSize: " << this->ShadowMapSize[0] << " x " << this->ShadowMapSize[1]
     << (this->ShadowMapSize[0] <= 0 || this->ShadowMapSize[1] <= 0 ? " (0: from the screen)" : "")
     << "\n";
  os << indent << "StoragePrecision: " << this->StoragePrecision << " bit\n";
  os << indent << "NumberOfRegions: " << this->NumberOfRegions << "\n";
  os << indent << "RingingSuppression: " << (this->RingingSuppression ? "On" : "Off") << "\n";
  os << indent << "Rectification: "
     << (this->Rectification == RECTIFICATION_AUTO ? "Auto"
                                                     : this->Rectification == RECTIFICATION_LINEAR ? "Linear"
                                                                                                  : "Reprojection")
     << (this->GetLastFrameParallel() ? " (last frame: parallel camera)"
          : this->GetLastFrameLinear() ? " (last frame: linear)"
                                  : " (last frame: reprojection)")
     << "\n";
  os << indent << "DepthOffset: " << this->DepthOffset << " / M\n";
  os << indent << "LanczosSigma: " << (this->LanczosSigma ? "On" : "Off") << "\n";
  os << indent << "MaximumPieces: " << this->MaximumPieces << "\n";
  os << indent << "EpipoleDiscRadius: " << this->EpipoleDiscRadius << " deg ("
     << this->EpipoleDiscSteps << " steps; last frame: "
     << (this->GetLastFrameEpipoleDisc() ? "on screen" : "not used") << ")\n";
  os << indent << "LastFrameRayMarched: " << (this->GetLastFrameRayMarched() ? "yes" : "no")
     << "\n";
  os << indent << "LastShadowMapSize: " << this->GetLastShadowMapSize()[0] << " x "
     << this->GetLastShadowMapSize()[1] << "\n";
}
