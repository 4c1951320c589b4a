// The composite's ray in the rectified shadow map (pssRectifiedRay.glsl): where the pixel's
// view ray lies in the map (its row, its depth, its hit's column and its reference form) for
// each rectification kind, and the epipole disc where the light's axis is on screen.
#include "vtkRectifiedScatteringPass.h"

#include "Stages/vtkLightDepthMap.h"
#include "Rectified/RectifiedRayBlock.h"
#include "Rectified/RectifiedStages.h"
#include "Frame/FrameInput.h"
#include "GL/ShaderSource.h"
#include "Stages/ShadowMaps.h"

#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "EpipoleDisc.h"
#include "Rectification.h"

#include <glm/gtc/type_ptr.hpp>

pss::gl::RectifiedRayBlock pss::gl::MakeRectifiedRayBlock(
  const pss::RectifiedRayForm& form, int columns, int rows, double radius, int steps)
{
  RectifiedRayBlock block;
  block.Rectification = glm::mat4(form.EyeToClip);
  block.FrameE1 = glm::vec3(form.FrameE1);
  block.PhiMid = float(form.PhiMid);
  block.FrameE2 = glm::vec3(form.FrameE2);
  block.PhiRange = float(form.PhiRange);
  block.SliceAxis = glm::vec3(form.SliceAxis);
  block.RMax = float(form.RMax);
  block.ThetaMax = float(form.ThetaMax);
  block.ThetaSpan = float(form.ThetaSpan);
  block.Margin = float(form.Margin);
  block.Near = float(form.Near);
  block.Far = float(form.Far);
  block.TexelLength = float(form.TexelLength);
  block.BetaStep = float(form.BetaStep);
  block.LightDistance = float(form.LightDistance);
  block.Columns = columns;
  block.EpipoleRadius = float(radius);
  block.EpipoleInner = float(pss::EpipoleDiscInnerFraction * radius);
  block.EpipoleSteps = steps;
  block.PhiMin = float(form.PhiMin);
  block.BetaMax = float(form.BetaMax);
  block.Rows = rows;
  return block;
}

std::string vtkRectifiedScatteringPass::GetRectifiedRayDefines()
{
  // The epipole disc is compiled out where it is off screen, so that it costs nothing there.
  return this->MapState().EpipoleDisc ? "#define PSS_EPIPOLE_DISC\n" : "";
}

std::string vtkRectifiedScatteringPass::GetRectificationKindDefine()
{
  return pss::gl::RectificationKindDefines(this->MapState().Kind());
}

void vtkRectifiedScatteringPass::SetRectifiedRayUniforms(vtkShaderProgram* program, const FrameInput& frame)
{
  RectifiedStages& light = this->MapState();
  const int columns = light.ShadowMapSize[0];
  const pss::RectifiedMapSettings& settings = this->GetMapSettings();
  const pss::gl::RectifiedRayBlock block =
    pss::gl::MakeRectifiedRayBlock(light.Rectification->RayForm(columns), columns,
      light.ShadowMapSize[1], light.EpipoleDisc ? glm::radians(settings.EpipoleDiscRadius) : 0.0, settings.EpipoleDiscSteps);
  light.RayBlock = std::make_unique<pss::gl::ScopedUniformBuffer>(
    &block, sizeof(block), pss::gl::RectifiedRayBlockBinding);
  pss::gl::BindUniformBlock(
    program->GetHandle(), "pssRectifiedRayBlock", pss::gl::RectifiedRayBlockBinding);
  // The rows' reference-ray distances (pssRowForms) and the weights they were made with.
  light.RowFormsTexture->Activate();
  program->SetUniformi("pssRowForms", light.RowFormsTexture->GetTextureUnit());
  light.RowFormsBound = true;
  if (light.Is(pss::RectificationKind::Positional))
  {
    pss::gl::SetPositionalLightUniforms(program, pss::gl::MakePositionalLightUniforms(frame));
  }
  if (light.EpipoleDisc)
  {
    // The standard shadow map the reprojection resampled, marched inside the disc.
    program->SetUniformi("pssLightDepth", this->GetShadowMaps().BindDirectional());
    const glm::mat4 lightEyeToClip(frame.LightEyeToClip);
    program->SetUniformMatrix4x4("pssLightEyeToClip", const_cast<float*>(glm::value_ptr(lightEyeToClip)));
  }
}

void vtkRectifiedScatteringPass::FinishRectifiedRay()
{
  RectifiedStages& light = this->MapState();
  this->GetShadowMaps().Unbind();
  light.RayBlock.reset();
  if (light.RowFormsBound)
  {
    light.RowFormsTexture->Deactivate();
    light.RowFormsBound = false;
  }
}
