// Stage 2 of the prefiltered method (Sec. 4, 5): the filtered-basis textures, each row's
// Fourier prefix sums over the rectified shadow map; and the adaptive quality's measurement of
// that map (the shadow edges per row).
#include "vtkPrefilteredScatteringPass.h"

#include "Stages/vtkLightDepthMap.h"
#include "Prefiltered/PrefilteredLightStages.h"
#include "Rectified/RectifiedRayBlock.h"
#include "Frame/FrameInput.h"
#include "GL/GLObjects.h"
#include "GL/ShaderSource.h"
#include "Stages/LightPatternTexture.h"
#include "Stages/ShadowMaps.h"
#include "Frame/StageHost.h"

#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "AdaptiveQuality.h"
#include "FourierBasis.h"
#include "Rectification.h"
#include "ScatteringOracle.h"
#include "VolumeVisibility.h"


#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <memory>

pss::SceneComplexity vtkPrefilteredScatteringPass::LightStages::MeasureScene(
  pss::gl::StageHost& host, pss::gl::ShadowMaps& maps, const FrameInput& frame)
{
  pss::SceneComplexity scene;
  const double angle = this->Rectification->RayForm(this->ShadowMapSize[0]).AngleToLightAxis;
  if (std::isfinite(angle))
  {
    scene.AngleToLightAxis = angle;
  }

  // The shadow edges per row, counted on the GPU (pssMeasureEdges.comp.glsl).
  LightStages& gl = *this;
  const int columns = this->ShadowMapSize[0], rows = this->ShadowMapSize[1];
  std::string error;
  const std::string source = pss::gl::ComputeSource("pssMeasureEdges.comp.glsl");
  if (!gl.MeasureEdgesProgram.Ready(source, error))
  {
    host.Error("could not build the adaptive quality's measuring shader:\n" + error);
    return scene;
  }
  std::vector<float> edges(size_t(rows), 0.0f);
  gl.RowEdges.Upload(edges);
  pss::gl::ComputeProgram& p = gl.MeasureEdgesProgram;
  p.Use(host.Context());
  p.SetInt("pssColumns", columns);
  p.SetInt("pssRows", rows);
  p.SetFloat("pssSigmaT", float(frame.SigmaT));
  p.SetFloat("pssEdgeDepthStep", float(pss::ShadowEdgeDepthStep));
  p.SetInt("pssAngularForms", this->Is(pss::RectificationKind::Positional) ? 1 : 0);
  vtkTextureObject* map = this->Map(maps);
  map->Activate();
  p.SetInt("pssRectifiedShadowMap", map->GetTextureUnit());
  gl.RowRays.Bind(2);
  gl.RowEdges.Bind(4);
  p.Dispatch1D(rows, 64);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  map->Deactivate();
  gl.RowEdges.Read(edges);
  vtkOpenGLStaticCheckErrorMacro("failed after measuring the shadow edges");
  double sum = 0.0;
  for (float e : edges)
  {
    sum += std::isfinite(e) ? e : 0.0;
  }
  scene.ShadowEdges = rows > 0 ? sum / rows : 0.0;
  return scene;
}

bool vtkPrefilteredScatteringPass::LightStages::Prefilter(pss::gl::StageHost& host, pss::gl::ShadowMaps& maps,
  pss::gl::LightPatternTexture& pattern, const FrameInput& frame, int regionCount,
  double depthOffset)
{
  vtkOpenGLRenderWindow* window = host.Context();
  LightStages& gl = *this;
  const int columns = this->ShadowMapSize[0], rows = this->ShadowMapSize[1];
  const int layers = this->Coefficients / 2;
  // A light pattern: a set of layers per colour channel (one for a grey pattern) and the
  // pattern's own average.
  const bool patterned = frame.Light.HasPattern();
  // Graded volume shadows: each texel's basis is its visibility's through the volumes. In a
  // density volume medium the map (the grid's and the volumes' transmittance) is smooth along
  // the view rays, which the basis resolves to 1/M only (4% off a constant box of smoke): the
  // composite reads it in each segment's weight instead.
  this->TransmittanceInWeights = this->Volumes.Active() && frame.Density;
  const bool graded = this->Volumes.Active() && !frame.Density;
  if (patterned || graded)
  {
    // Each texel's light ray through its reference ray's point (pssPrefilter.comp.glsl).
    const pss::Rectification& rect = *this->Rectification;
    std::vector<float> lines(size_t(8) * rows, 0.0f);
    for (int row = 0; row < rows; ++row)
    {
      const glm::vec3 origin(rect.RowOrigin((row + 0.5) / rows) - frame.Camera.Eye);
      const glm::vec3 direction(rect.ReferenceRay((row + 0.5) / rows));
      std::copy(glm::value_ptr(origin), glm::value_ptr(origin) + 3, &lines[8 * row]);
      std::copy(glm::value_ptr(direction), glm::value_ptr(direction) + 3, &lines[8 * row + 4]);
    }
    gl.RowLines.Upload(lines);
  }
  const int channels = patterned ? pss::gl::LightPatternTexture::Channels(*frame.Light.Pattern) : 1;
  this->PatternChannels = patterned ? channels : 0;
  std::string error;
  if (!gl.FilteredBasis.Allocate(columns, rows, patterned ? channels * layers + 1 : layers,
        pss::gl::FilteredBasisInternalFormat(this->StoragePrecision), error))
  {
    host.Error("cannot allocate the filtered-basis textures: " + error +
      "; use a smaller ShadowMapSize or NumberOfCoefficients");
    return false;
  }
  const std::string source = pss::gl::ComputeSource("pssPrefilter.comp.glsl",
    "#define PSS_LAYERS " + std::to_string(layers) + "\n#define PSS_IMAGE_FORMAT " +
      pss::gl::FilteredBasisImageFormat(this->StoragePrecision) + "\n" +
      pss::gl::LightPatternTexture::Define(frame.Light) +
      (graded ? this->Volumes.Defines() + pss::gl::RectificationKindDefines(this->Kind()) +
            "#define PSS_VOLUME_STEPS " + std::to_string(pss::VolumeStepsPerFrequency) + "\n"
              : std::string()));
  if (!gl.PrefilterProgram.Ready(source, error))
  {
    host.Error("could not build the prefilter compute shader:\n" + error);
    return false;
  }
  int regionStart[4];
  const int regions = RegionStartUniform(columns, regionCount, regionStart);
  pss::gl::ComputeProgram& p = gl.PrefilterProgram;
  p.Use(window);
  p.SetInt("pssColumns", columns);
  p.SetInt("pssRows", rows);
  p.SetInt("pssRegions", regions);
  p.SetInts("pssRegionStart", 4, regionStart);
  p.SetFloat("pssSigmaT", float(frame.SigmaT));
  p.SetFloat("pssEmptyDepth", float(pss::EmptyTexelDepth(this->Coefficients, depthOffset)));
  p.SetInt("pssAngularForms", this->Is(pss::RectificationKind::Positional) ? 1 : 0);
  vtkTextureObject* map = this->Map(maps);
  map->Activate();
  p.SetInt("pssRectifiedShadowMap", map->GetTextureUnit());
  gl.FilteredBasis.BindImage(1, GL_WRITE_ONLY);
  gl.RowRays.Bind(2);
  if (patterned || graded)
  {
    gl.RowLines.Bind(3);
  }
  // The texels' depths along their light rays are the rectification's (pssRectifiedDepth.glsl).
  std::unique_ptr<pss::gl::ScopedUniformBuffer> rayBlock;
  if (graded)
  {
    rayBlock = this->BindRayBlock(p);
    const glm::vec3 travel(frame.Light.Direction);
    p.SetVec3("pssLightAxis", glm::value_ptr(travel));
    this->Volumes.SetUniforms(p, frame);
  }
  if (patterned)
  {
    const int unit = pattern.Activate(window, frame.Light);
    pss::gl::LightPatternTexture::Set(
      p, pss::gl::LightPatternTexture::MakeUniforms(frame.Light, frame.Camera.Eye), unit);
  }
  p.Dispatch1D(rows * regions, 64);
  if (patterned)
  {
    pattern.Deactivate();
  }
  this->Volumes.Finish();
  map->Deactivate();
  // The composite samples the textures; tests read them back with glGetTexImage.
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  vtkOpenGLStaticCheckErrorMacro("failed after the prefilter");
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
  out.Regions = pss::RegionStarts(out.Columns, this->Settings.Regions);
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

pss::SceneComplexity vtkPrefilteredScatteringPass::MeasureScene(const FrameInput& frame)
{
  return this->L().MeasureScene(this->GetStageHost(), this->GetShadowMaps(), frame);
}

bool vtkPrefilteredScatteringPass::Prefilter(const FrameInput& frame)
{
  return this->L().Prefilter(this->GetStageHost(), this->GetShadowMaps(), this->GetLightPattern(),
    frame, this->Settings.Regions,
    this->ReconstructionFor(this->L().Is(pss::RectificationKind::Parallel)).DepthOffset);
}
