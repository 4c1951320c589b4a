// Stage 1 of the methods over the rectified shadow map (Sec. 3.2, 6.1, 6.2), each light's
// RectifiedStages: the rectification chosen for the frame, each row's reference ray, and the
// rectified shadow map, rendered through the linear or parallel matrix or resampled from the
// light's standard map or cube faces.
#include "vtkRectifiedScatteringPass.h"

#include "Stages/vtkLightDepthMap.h"
#include "Rectified/RectifiedRayBlock.h"
#include "Rectified/RectifiedStages.h"
#include "Frame/FrameInput.h"
#include "Stages/ShadowMaps.h"
#include "Frame/StageHost.h"
#include "GL/GLObjects.h"
#include "GL/ShaderSource.h"
#include "Stages/LightPatternTexture.h"

#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "LightShadowProjection.h"
#include "LinearRectification.h"
#include "ParallelRectification.h"
#include "PositionalRectification.h"
#include "RectificationSelection.h"
#include "ReprojectionRectification.h"
#include "ScatteringOracle.h"


#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

bool vtkRectifiedScatteringPass::RectifiedStages::RenderMap(pss::gl::StageHost& host, pss::gl::ShadowMaps& maps, 
  const FrameInput& frame, const MapQuality& quality, std::vector<float>& rowRays)
{
  if (this->VolumeCastersSkipped)
  {
    maps.SkipVolumeCasters();
  }
  if (frame.Light.IsPositional())
  {
    return this->RenderPositionalMap(host, maps, frame, quality, rowRays);
  }
  // A light pattern: Auto takes the reprojection. The linear map's first column holds the
  // whole stretch from the eye to its near plane (fitted to the scene), where the pattern
  // varies; TestLightPatterns' directional light measured relative RMSE 0.081 against the core
  // through the linear map, 0.011 through the reprojection.
  const pss::RectificationMode asked = pss::RectificationMode(quality.Rectification);
  const pss::RectificationMode mode = asked == pss::RectificationMode::Auto && frame.Light.HasPattern()
    ? pss::RectificationMode::Reprojection
    : asked;
  pss::RectificationChoice choice = pss::SelectRectification(frame.Camera, frame.Light.Direction,
    mode, frame.HasSceneBounds ? frame.SceneBounds : nullptr);
  if (choice.FellBack)
  {
    host.WarnOnce("the linear rectification cannot be built for this view (the light axis is "
                   "in the view cone): using the reprojection");
  }
  if (!choice.Chosen->IsValid() && frame.Camera.Parallel)
  {
    host.WarnOnce("the parallel camera looks within 1 degree of the light's axis, where the "
                   "epipolar slices are undefined: rendering without scattering (the ray-marched "
                   "pass renders this view)");
    return false;
  }
  if (!choice.Chosen->IsValid())
  {
    host.WarnOnce("the rectification is degenerate for this camera and light: rendering "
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
  columns = host.ClampTextureSize("the rectified shadow map's columns", std::max(columns, 4), frame);
  rows = host.ClampTextureSize("the rectified shadow map's rows", std::max(rows, 2), frame);
  this->ShadowMapSize[0] = columns;
  this->ShadowMapSize[1] = rows;

  rowRays = this->MakeRowForms(rect, columns, rows);
  this->Rectification = std::move(choice.Chosen);

  if (const glm::dmat4* matrix = this->Rectification->RenderMatrix())
  {
    // Stage 1 (Sec. 6.1): the shadow map is born rectified (the linear matrix, or the parallel
    // camera's affine one); no resampling stage.
    host.BeginStage("shadow map");
    maps.Directional()->Render(frame.Renderer, *matrix, columns, rows);
    host.EndStage();
  }
  else
  {
    // Stage 1: the light's standard shadow map, as fine as the rectified map needs it.
    const int lightMapSize =
      std::min(pss::StandardShadowMapSize(std::max(columns, rows), false), frame.MaxTextureSize);
    host.BeginStage("shadow map");
    maps.Directional()->Render(frame.Renderer, frame.Shadow.WorldToClip,
      lightMapSize, lightMapSize, frame.Shadow.HasBlockers);
    host.EndStage();
    host.BeginStage("rectification");
    const bool rectified = this->Rectify(host, maps, frame);
    host.EndStage();
    if (!rectified)
    {
      return false;
    }
  }
  return true;
}

bool vtkRectifiedScatteringPass::RectifiedStages::RenderPositionalMap(pss::gl::StageHost& host, pss::gl::ShadowMaps& maps, 
  const FrameInput& frame, const MapQuality& quality, std::vector<float>& rowRays)
{
  // Sec. 6.2: the rectification around the light's position (PositionalRectification), the
  // light's cube-face shadow maps resampled into it, then the prefilter as for any light.
  auto rect = std::make_unique<pss::PositionalRectification>(frame.Camera, frame.Light.Position);
  if (!rect->IsValid())
  {
    host.WarnOnce("the rectification around the light is degenerate (the light at the eye?): "
                   "rendering without scattering");
    return false;
  }
  int columns = quality.Columns, rows = quality.Rows;
  columns = columns > 0 ? columns
                      : pss::DefaultRectifiedColumns(frame.Width, frame.Height, quality.Coefficients);
  rows = rows > 0 ? rows : std::min(rect->SliceCount(frame.Width, frame.Height), 1024);
  columns = host.ClampTextureSize("the rectified shadow map's columns", std::max(columns, 4), frame);
  rows = host.ClampTextureSize("the rectified shadow map's rows", std::max(rows, 2), frame);
  this->ShadowMapSize[0] = columns;
  this->ShadowMapSize[1] = rows;
  rowRays = this->MakeRowForms(*rect, columns, rows);
  this->Rectification = std::move(rect);

  host.BeginStage("shadow map");
  maps.RenderFaces(frame, host.ClampTextureSize("a shadow face's size",
    pss::StandardShadowMapSize(std::max(columns, rows), true), frame));
  host.EndStage();
  host.BeginStage("rectification");
  const bool rectified = this->RectifyPositional(host, maps, frame);
  host.EndStage();
  if (!rectified)
  {
    return false;
  }
  return true;
}

std::vector<float> vtkRectifiedScatteringPass::RectifiedStages::MakeRowForms(
  const pss::Rectification& rect, int columns, int rows)
{
  // Sec. 4.1: one reference ray per slice, the bisectrix of its limit rays; its texel
  // distances (uniform steps Delta_opt, the linear map's harmonic ones, the law of sines
  // around a positional light) weight the row.
  this->RowForms.resize(size_t(4) * rows);
  std::vector<float> rowRays(size_t(4) * rows);
  for (int row = 0; row < rows; ++row)
  {
    const glm::dvec4 form = rect.TexelDistanceForm(rect.ReferenceRay((row + 0.5) / rows), columns);
    for (int k = 0; k < 4; ++k)
    {
      const double value = std::isfinite(form[k]) ? std::clamp(form[k], -1e30, 1e30) : 1e30;
      this->RowForms[4 * row + k] = value;
      rowRays[4 * row + k] = float(value);
    }
  }
  this->RowRays.Upload(rowRays); // read by the measurement and the prefilter
  return rowRays;
}

bool vtkRectifiedScatteringPass::RectifiedStages::Rectify(pss::gl::StageHost& host, pss::gl::ShadowMaps& maps, const FrameInput& frame)
{
  vtkOpenGLRenderWindow* window = host.Context();
  const int columns = this->ShadowMapSize[0], rows = this->ShadowMapSize[1];
  RectifiedStages& gl = *this;
  this->AllocateRectifiedShadowMap(host.Context(), columns, rows);

  std::string log;
  const std::string source = pss::gl::ComputeSource("pssRectifyReprojection.comp.glsl");
  if (!gl.RectifyProgram.Ready(source, log))
  {
    host.Error("could not build the rectification compute shader:\n" + log);
    return false;
  }
  pss::gl::ComputeProgram& p = gl.RectifyProgram;
  p.Use(window);
  p.SetInt("pssLightDepth", maps.BindDirectional());
  const glm::mat4 lightEyeToClip(frame.LightEyeToClip);
  p.SetMat4("pssLightEyeToClip", glm::value_ptr(lightEyeToClip));
  const auto rayBlock = this->BindRayBlock(p);
  p.SetFloat("pssVNear", float(frame.Shadow.VNear));
  p.SetFloat("pssVFar", float(frame.Shadow.VFar));
  p.SetInt("pssHasBlockers", frame.Shadow.HasBlockers ? 1 : 0);
  glBindImageTexture(0, gl.RectifiedShadowMap->GetHandle(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  p.Dispatch2D(columns, rows, 8);
  // The prefilter reads the map with texelFetch. (llvmpipe dispatches synchronously, so no
  // test here can catch a missing barrier: docs/environment.md.)
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  maps.Unbind();
  vtkOpenGLCheckErrorMacro("failed after the rectification");
  return true;
}

bool vtkRectifiedScatteringPass::RectifiedStages::RectifyPositional(pss::gl::StageHost& host, pss::gl::ShadowMaps& maps, const FrameInput& frame)
{
  vtkOpenGLRenderWindow* window = host.Context();
  const int columns = this->ShadowMapSize[0], rows = this->ShadowMapSize[1];
  RectifiedStages& gl = *this;
  this->AllocateRectifiedShadowMap(host.Context(), columns, rows);
  std::string log;
  const std::string source = pss::gl::ComputeSource("pssRectifyPositional.comp.glsl");
  if (!gl.RectifyPositionalProgram.Ready(source, log))
  {
    host.Error("could not build the positional rectification compute shader:\n" + log);
    return false;
  }
  const pss::gl::PositionalLightUniforms u = pss::gl::MakePositionalLightUniforms(frame);
  pss::gl::ComputeProgram& p = gl.RectifyPositionalProgram;
  p.Use(window);
  const auto rayBlock = this->BindRayBlock(p);
  p.SetVec3("pssLightPosition", u.Position);
  p.SetInts("pssFaceSlot", 6, u.FaceSlot);
  p.SetMat4s("pssFaceEyeToClip", 6, u.FaceEyeToClip);
  const std::vector<int> faceUnits = maps.BindFaces();
  for (size_t i = 0; i < faceUnits.size(); ++i)
  {
    p.SetInt(("pssFaceDepth" + std::to_string(i)).c_str(), faceUnits[i]);
  }
  glBindImageTexture(0, gl.RectifiedShadowMap->GetHandle(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  p.Dispatch2D(columns, rows, 8);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  maps.Unbind();
  vtkOpenGLCheckErrorMacro("failed after the positional rectification");
  return true;
}

std::unique_ptr<pss::gl::ScopedUniformBuffer> vtkRectifiedScatteringPass::RectifiedStages::BindRayBlock(
  pss::gl::ComputeProgram& program) const
{
  const int columns = this->ShadowMapSize[0];
  const pss::gl::RectifiedRayBlock block = pss::gl::MakeRectifiedRayBlock(
    this->Rectification->RayForm(columns), columns, this->ShadowMapSize[1], 0.0, 0);
  auto buffer = std::make_unique<pss::gl::ScopedUniformBuffer>(
    &block, sizeof(block), pss::gl::RectifiedRayBlockBinding);
  program.BindUniformBlock("pssRectifiedRayBlock", pss::gl::RectifiedRayBlockBinding);
  return buffer;
}

void vtkRectifiedScatteringPass::RectifiedStages::AllocateRectifiedShadowMap(vtkOpenGLRenderWindow* context, int columns, int rows)
{
  RectifiedStages& gl = *this;
  if (!gl.RectifiedShadowMap)
  {
    gl.RectifiedShadowMap = vtkSmartPointer<vtkTextureObject>::New();
    gl.RectifiedShadowMap->SetContext(context);
    gl.RectifiedShadowMap->SetFormat(GL_RED);
    gl.RectifiedShadowMap->SetInternalFormat(GL_R32F);
    gl.RectifiedShadowMap->SetDataType(GL_FLOAT);
    gl.RectifiedShadowMap->Allocate2D(columns, rows, 1, VTK_FLOAT);
  }
  gl.RectifiedShadowMap->Resize(columns, rows);
}

vtkTextureObject* vtkRectifiedScatteringPass::RectifiedStages::Map(pss::gl::ShadowMaps& maps)
{
  return this->RenderedDirectly() ? maps.Directional()->GetDepthTexture()
                                  : this->RectifiedShadowMap.GetPointer();
}

bool vtkRectifiedScatteringPass::RenderRectifiedMap(
  const FrameInput& frame, const MapQuality& quality, std::vector<float>& rowRays)
{
  return this->MapState().RenderMap(this->GetStageHost(), this->GetShadowMaps(), frame, quality, rowRays);
}

vtkTextureObject* vtkRectifiedScatteringPass::GetRectifiedShadowMap()
{
  return this->MapState().Map(this->GetShadowMaps());
}

bool vtkRectifiedScatteringPass::ReadRectifiedShadowMap(pss::RectifiedShadowMap& out)
{
  if (!this->GetRectifiedShadowMap() || this->MapState().ShadowMapSize[0] <= 0)
  {
    vtkErrorMacro("no rectified shadow map: render a frame with scattering first");
    return false;
  }
  out = pss::RectifiedShadowMap(this->MapState().ShadowMapSize[0], this->MapState().ShadowMapSize[1]);
  glBindTexture(GL_TEXTURE_2D, this->GetRectifiedShadowMap()->GetHandle());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTexImage(GL_TEXTURE_2D, 0, this->MapState().RenderedDirectly() ? GL_DEPTH_COMPONENT : GL_RED, GL_FLOAT,
    out.Depth.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return true;
}

