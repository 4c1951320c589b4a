// Stage 3 of the prefiltered method (Sec. 4.2, 5): the composite's part that reads the
// filtered basis at the pixel's ray in the rectified map (pssCompositePrefiltered.glsl after
// pssRectifiedRay.glsl), as preprocessor variants of the frame; or, where the timed choice
// keeps it, the min-max march over the same map (pss::gl::MinMaxTrees).
#include "vtkPrefilteredScatteringPass.h"

#include "Prefiltered/PrefilteredLightStages.h"
#include "Frame/FrameInput.h"
#include "Frame/StageHost.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureUnitManager.h"
#include "vtk_glew.h"

#include "FourierBasis.h"


std::string vtkPrefilteredScatteringPass::GetRowCompositeDefines()
{
  // What is fixed for the frame is compiled in, so that a frame runs none of the branches of
  // the others: the rectification kind, M, regions, pieces, ringing suppression.
  if (this->L().Method.Draws(pss::gl::LightMethod::Technique::MinMax))
  {
    return this->GetRectificationKindDefine();
  }
  int regionStart[4];
  const int regions =
    RegionStartUniform(this->L().ShadowMapSize[0], this->Settings.Regions, regionStart);
  const pss::Reconstruction how = this->ReconstructionFor(this->L().Is(pss::RectificationKind::Parallel));
  return this->GetRectificationKindDefine() + "#define PSS_LAYERS " + std::to_string(this->L().Coefficients / 2) + "\n" +
    "#define PSS_REGIONS " + std::to_string(regions) + "\n" +
    "#define PSS_MAX_PIECES " + std::to_string(how.MaximumPieces) + "\n" +
    "#define PSS_RINGING_SUPPRESSION " + (how.RingingSuppression ? "1" : "0") + "\n";
}

std::string vtkPrefilteredScatteringPass::GetRowCompositeSource()
{
  const std::string disc = this->GetRectifiedRayDefines();
  if (this->L().Method.Draws(pss::gl::LightMethod::Technique::MinMax))
  {
    return disc + pss::gl::MinMaxTrees::Source(false);
  }
  // The epipole disc's march reads the volumes' transmittance as the ray march does, and a
  // density volume's segments in their weights.
  const bool transmittance = this->L().EpipoleDisc || this->L().TransmittanceInWeights;
  return disc + (transmittance ? this->L().Volumes.Defines() : std::string()) +
    "#include \"pssCompositePrefiltered.glsl\"\n";
}

void vtkPrefilteredScatteringPass::SetRowCompositeUniforms(
  vtkShaderProgram* program, const FrameInput& frame)
{
  if (this->L().Method.Draws(pss::gl::LightMethod::Technique::MinMax))
  {
    this->SetRectifiedRayUniforms(program, frame);
    this->L().Trees.SetUniforms(program);
    return;
  }
  const int columns = this->L().ShadowMapSize[0];
  this->L().BasisTextureUnit = this->GetStageHost().Context()->GetTextureUnitManager()->Allocate();
  this->L().FilteredBasis.BindSampler(this->GetStageHost().Context()->GetState(), this->L().BasisTextureUnit);
  program->SetUniformi("pssFilteredBasis", this->L().BasisTextureUnit);
  int regionStart[4];
  RegionStartUniform(columns, this->Settings.Regions, regionStart);
  program->SetUniform1iv("pssRegionStart", 4, regionStart);
  const pss::Reconstruction how = this->ReconstructionFor(this->L().Is(pss::RectificationKind::Parallel));
  // The ray coefficients' factors f_k = 2 / c_k, times Lanczos' sigma (pssRayCoefficients).
  std::vector<float> scale(size_t(this->L().Coefficients));
  for (int k = 1; k <= this->L().Coefficients; ++k)
  {
    scale[k - 1] = float(2.0 / pss::FourierFrequency(k) *
      (how.Lanczos ? pss::LanczosSigma(k, this->L().Coefficients) : 1.0));
  }
  program->SetUniform1fv("pssCoefficientScale", this->L().Coefficients, scale.data());
  program->SetUniformf("pssDepthOffset", float(how.DepthOffset / this->L().Coefficients));
  program->SetUniformf("pssPieceDepth", float(how.PieceDepth));
  this->SetRectifiedRayUniforms(program, frame);
  if (this->L().EpipoleDisc || this->L().TransmittanceInWeights)
  {
    this->L().Volumes.SetUniforms(program, frame);
  }
}

void vtkPrefilteredScatteringPass::FinishRowComposite()
{
  this->FinishRectifiedRay();
  LightStages& light = this->L();
  light.Trees.Finish();
  light.Volumes.Finish();
  if (light.BasisTextureUnit >= 0)
  {
    vtkOpenGLState* state = this->GetStageHost().Context()->GetState();
    state->vtkglActiveTexture(GL_TEXTURE0 + light.BasisTextureUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    this->GetStageHost().Context()->GetTextureUnitManager()->Free(light.BasisTextureUnit);
    light.BasisTextureUnit = -1;
  }
}

