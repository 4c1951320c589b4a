// The composite's ray in the rectified shadow map (pssRectifiedRay.glsl): where the pixel's
// view ray lies in the map (its row, its depth, its hit's column and its reference form) for
// each rectification kind, and the epipole disc where the light's axis is on screen.
#include "vtkRectifiedScatteringPass.h"

#include "vtkLightDepthMap.h"
#include "vtkRectifiedStages.h"
#include "vtkScatteringFrameInput.h"
#include "vtkScatteringShadowMaps.h"

#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "EpipoleDisc.h"
#include "LinearRectification.h"
#include "ParallelRectification.h"
#include "PositionalRectification.h"
#include "ReprojectionRectification.h"


#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

std::string vtkRectifiedScatteringPass::GetRectifiedRayDefines()
{
  // The epipole disc (EpipoleDisc.h) where the reprojection's light axis comes within its
  // radius of the view; compiled out otherwise, so that it costs nothing off screen.
  this->MapState().EpipoleDisc = false;
  if (this->MapState().Is(pss::RectificationKind::Reprojection) &&
    this->MapState().Rectification)
  {
    const auto& rect = static_cast<const pss::ReprojectionRectification&>(*this->MapState().Rectification);
    this->MapState().EpipoleDisc = pss::EpipoleDiscOnScreen(
      rect.Bounds().MinAngleToLightAxis(), glm::radians(this->GetMapSettings().EpipoleDiscRadius));
  }
  return this->MapState().EpipoleDisc ? "#define PSS_EPIPOLE_DISC\n" : "";
}

void vtkRectifiedScatteringPass::SetRectifiedRayUniforms(vtkShaderProgram* program, const FrameInput& frame)
{
  const int columns = this->MapState().ShadowMapSize[0];
  program->SetUniformi("pssColumns", columns);
  // The rows' reference-ray distances (pssRowForms) and the weights they were made with.
  this->MapState().RowFormsTexture->Activate();
  program->SetUniformi("pssRowForms", this->MapState().RowFormsTexture->GetTextureUnit());
  this->MapState().RowFormsBound = true;
  if (this->MapState().Is(pss::RectificationKind::Positional))
  {
    const auto& rect = static_cast<const pss::PositionalRectification&>(*this->MapState().Rectification);
    pss::gl::SetPositionalLightUniforms(program, pss::gl::MakePositionalLightUniforms(frame));
    program->SetUniform3f("pssSliceAxis", glm::value_ptr(glm::vec3(rect.LightDirection())));
    program->SetUniformf("pssBetaStep", float(rect.BetaMax() / columns));
    program->SetUniformf("pssLightDistance", float(rect.LightDistance()));
    this->SetSliceUniforms(program, rect.Frame(), rect.Bounds(), rect.DepthMargin());
    return;
  }
  if (const glm::dmat4* matrix = this->MapState().Rectification->RenderMatrix())
  {
    glm::mat4 eyeToClip(*matrix * glm::translate(glm::dmat4(1.0), this->MapState().Rectification->Camera().Eye));
    program->SetUniformMatrix4x4("pssRectification", glm::value_ptr(eyeToClip));
  }
  if (this->MapState().Is(pss::RectificationKind::Parallel))
  {
    const auto& parallel = static_cast<const pss::ParallelRectification&>(*this->MapState().Rectification);
    program->SetUniformf("pssTexelLength", float(parallel.ColumnLength() / columns));
    return;
  }
  if (this->MapState().Is(pss::RectificationKind::Linear))
  {
    const auto& linear = static_cast<const pss::LinearRectification&>(*this->MapState().Rectification);
    program->SetUniformf("pssNear", float(linear.NearDistance()));
    program->SetUniformf("pssFar", float(linear.FarDistance()));
    return;
  }
  const auto& rect = static_cast<const pss::ReprojectionRectification&>(*this->MapState().Rectification);
  this->SetSliceUniforms(program, rect.Frame(), rect.Bounds(), rect.DepthMargin());
  if (this->MapState().EpipoleDisc)
  {
    // The standard shadow map the reprojection resampled, marched inside the disc.
    program->SetUniformi("pssLightDepth", this->GetShadowMaps().BindDirectional());
    const glm::mat4 lightEyeToClip(frame.LightEyeToClip);
    program->SetUniformMatrix4x4("pssLightEyeToClip", const_cast<float*>(glm::value_ptr(lightEyeToClip)));
    const double radius = glm::radians(this->GetMapSettings().EpipoleDiscRadius);
    program->SetUniformf("pssEpipoleRadius", float(radius));
    program->SetUniformf("pssEpipoleInner", float(pss::EpipoleDiscInnerFraction * radius));
    program->SetUniformi("pssEpipoleSteps", this->GetMapSettings().EpipoleDiscSteps);
  }
}

void vtkRectifiedScatteringPass::SetSliceUniforms(vtkShaderProgram* program,
  const pss::EpipolarFrame& frame, const pss::ReprojectionBounds& b, double margin)
{
  program->SetUniform3f("pssFrameE1", glm::value_ptr(glm::vec3(frame.E1)));
  program->SetUniform3f("pssFrameE2", glm::value_ptr(glm::vec3(frame.E2)));
  program->SetUniformf("pssPhiMid", float(0.5 * (b.PhiMin + b.PhiMax)));
  program->SetUniformf("pssPhiRange", float(b.PhiMax - b.PhiMin));
  program->SetUniformf("pssRMax", float(b.RMax));
  program->SetUniformf("pssThetaMax", float(b.ThetaMax));
  program->SetUniformf("pssThetaSpan", float(b.ThetaMax - b.ThetaMin));
  program->SetUniformf("pssMargin", float(margin));
}

void vtkRectifiedScatteringPass::FinishRectifiedRay()
{
  RectifiedStages& light = this->MapState();
  this->GetShadowMaps().Unbind();
  if (light.RowFormsBound)
  {
    light.RowFormsTexture->Deactivate();
    light.RowFormsBound = false;
  }
}
