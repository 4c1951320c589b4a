// Stage 3 of the prefiltered method (Sec. 4.1, 5): the composite's part that finds the pixel's
// ray in the rectified map (pssRectifiedRay.glsl, shared with the min-max method) and reads
// the filtered basis (pssCompositePrefiltered.glsl), as preprocessor variants of the frame.
#include "vtkPrefilteredScatteringPass.h"

#include "vtkLightDepthMap.h"
#include "vtkPrefilteredLightStages.h"
#include "vtkScatteringFrameInput.h"
#include "vtkScatteringGL.h"
#include "vtkScatteringLightPattern.h"

#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "EpipoleDisc.h"
#include "FourierBasis.h"
#include "LinearRectification.h"
#include "ParallelRectification.h"
#include "PositionalRectification.h"
#include "ReprojectionRectification.h"
#include "ScatteringOracle.h"

#include "vtkTextureUnitManager.h"

#include "pssCompositePrefiltered.h"
#include "pssRectifiedRay.h"
#include "pssLightDepth.h"
#include "pssShadowMarch.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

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
  return (this->L().EpipoleDisc ? std::string("#define PSS_EPIPOLE_DISC\n") + pssLightDepth + pssShadowMarch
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
    program->SetUniform3f("pssSliceAxis", glm::value_ptr(glm::vec3(rect.LightDirection())));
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
  program->SetUniform3f("pssFrameE1", glm::value_ptr(glm::vec3(frame.E1)));
  program->SetUniform3f("pssFrameE2", glm::value_ptr(glm::vec3(frame.E2)));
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

