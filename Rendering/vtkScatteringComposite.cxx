// The composite (vtkScatteringPass::Composite): the programs built for the frame, their
// uniforms, and at ImageSampleDistance N > 1 the low-resolution evaluation, the silhouettes'
// list and the blend.
#include "vtkScatteringPass.h"

#include "vtkScatteringDelegateTarget.h"
#include "vtkScatteringFrameBlock.h"
#include "vtkScatteringFrameInput.h"
#include "vtkScatteringGL.h"
#include "vtkScatteringShaderSource.h"
#include "vtkScatteringLightState.h"
#include "vtkScatteringUpsampling.h"

#include "DepthAwareUpsampling.h"

#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

vtkOpenGLQuadHelper* vtkScatteringPass::ReadyComposite(CompositeKind kind, const FrameInput& frame)
{
  static const char* const main[COMPOSITE_KINDS] = { "  pssComposite(texCoord);\n",
    "  pssEvaluateLowResolution(texCoord);\n", "  pssCompositeUpsampled(texCoord);\n" };
  // A medium that only absorbs needs no fraction, and the blend of the low-resolution
  // texture none either: none of the subclass's textures (whose samplers would otherwise
  // share unit 0 with the scene's, an error at draw time).
  const bool fraction = frame.InScattering && kind != COMPOSITE_UPSAMPLED;
  const std::string defines = pss::gl::LightPatternTexture::Define(frame.Light) +
    (fraction ? this->GetCompositeDefines() : std::string());
  const std::string fractionSource = fraction ? this->GetScatteredFractionSource()
    : "vec3 pssInScattered(vec3 origin, vec3 omega, float s) { return vec3(0.0); }\n";
  // Rebuilt only when the subclass's part (its defines, M, the method) or the light pattern's
  // define changes; the common parts are fixed.
  LightState::CompositeProgram& composite = this->Current().Programs[kind];
  if (composite.Quad && defines + fractionSource != composite.Source)
  {
    delete composite.Quad;
    composite.Quad = nullptr;
  }
  if (!composite.Quad)
  {
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Decl",
      pss::gl::ShaderSource(defines + "#include \"pssCompositeCommon.glsl\"\n" + fractionSource));
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl", main[kind]);
    composite.Source = defines + fractionSource;
    composite.FragmentCode = fs;
    composite.Quad = new vtkOpenGLQuadHelper(this->Context,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), "");
  }
  else
  {
    this->Context->GetShaderCache()->ReadyShaderProgram(composite.Quad->Program);
  }
  if (!composite.Quad->Program || !composite.Quad->Program->GetCompiled())
  {
    vtkErrorMacro("could not build the composite shader program");
    return nullptr;
  }
  return composite.Quad;
}

pss::gl::FrameBlock vtkScatteringPass::MakeFrameBlock(
  const FrameInput& frame, const int viewport[4], const int lowSize[2]) const
{
  pss::gl::FrameBlock block;
  block.ClipToEye = glm::mat4(frame.ClipToEye);
  block.ViewDirection = glm::vec3(frame.Camera.Forward);
  block.SigmaT = float(frame.SigmaT);
  block.Light = glm::vec3(frame.Light.Direction);
  block.MaxDistance = float(this->MaxDistance);
  glm::dvec3 scale = frame.RadianceScale;
  if (frame.InScattering && frame.Light.HasPattern())
  {
    scale *= pss::gl::LightPatternTexture::TextureScale(*frame.Light.Pattern);
  }
  block.RadianceScale = glm::vec3(scale);
  block.Anisotropy = float(this->Anisotropy);
  block.ViewportOrigin = glm::ivec2(viewport[0], viewport[1]);
  block.ViewportSize = glm::ivec2(viewport[2], viewport[3]);
  block.LowResolutionSize = glm::ivec2(lowSize[0], lowSize[1]);
  block.SampleDistance = this->ImageSampleDistance;
  block.Parallel = frame.Camera.Parallel ? 1 : 0;
  block.ScatteringOnly = this->ScatteringOnly ? 1 : 0;
  block.Additive = this->CurrentLight > 0 ? 1 : 0;
  block.UpsamplingTolerance = float(pss::UpsamplingOpticalDepthTolerance);
  return block;
}

void vtkScatteringPass::SetCompositeUniforms(vtkShaderProgram* program)
{
  pss::gl::BindUniformBlock(program->GetHandle(), "pssFrameBlock", pss::gl::FrameBlockBinding);
  const int depthUnit = this->Scene->Depth()->GetTextureUnit();
  vtkTextureObject* low = this->Upsampling->LowResolution();
  program->SetUniformi("pssSceneDepth", depthUnit);
  program->SetUniformi("pssLowResolution",
    low && low->GetTextureUnit() >= 0 ? low->GetTextureUnit() : depthUnit);
  program->SetUniformi("pssSceneColor", this->Scene->Color()->GetTextureUnit());
}

void vtkScatteringPass::DrawWithScatteredFraction(
  vtkShaderProgram* program, const FrameInput& frame, const std::function<void()>& draw)
{
  const bool patterned = frame.InScattering && frame.Light.HasPattern();
  if (patterned)
  {
    const int unit = this->Current().Pattern.Activate(this->Context, frame.Light);
    pss::gl::LightPatternTexture::Set(
      program, pss::gl::LightPatternTexture::MakeUniforms(frame.Light, frame.Camera.Eye), unit);
  }
  if (frame.InScattering)
  {
    this->SetScatteredFractionUniforms(program, frame);
  }
  draw();
  if (frame.InScattering)
  {
    this->FinishComposite();
  }
  if (patterned)
  {
    this->Current().Pattern.Deactivate();
  }
}

bool vtkScatteringPass::PrepareUpsampling(const FrameInput& frame, const int viewport[4],
  const int lowSize[2], vtkOpenGLQuadHelper* lowResolution)
{
  // 1. The in-scattering of one ray per block (DepthAwareUpsampling.h SamplePixel).
  this->Upsampling->RenderLowResolution(this->Context, lowSize[0], lowSize[1], [&] {
    vtkShaderProgram* program = lowResolution->Program;
    this->Context->GetShaderCache()->ReadyShaderProgram(program);
    this->SetCompositeUniforms(program);
    this->DrawWithScatteredFraction(program, frame, [lowResolution] { lowResolution->Render(); });
  });
  // 2. The pixels none of whose taps is near their ray.
  vtkTextureObject* low = this->Upsampling->LowResolution();
  low->Activate();
  std::string error;
  const bool listed = this->Upsampling->FindSilhouettes(this->Context,
    pss::gl::ComputeSource("pssFindSilhouettes.comp.glsl"), viewport[2], viewport[3],
    [&](pss::gl::ComputeProgram& program) {
      program.BindUniformBlock("pssFrameBlock", pss::gl::FrameBlockBinding);
      program.SetInt("pssSceneDepth", this->Scene->Depth()->GetTextureUnit());
      program.SetInt("pssLowResolution", low->GetTextureUnit());
    },
    error);
  low->Deactivate();
  if (!listed)
  {
    vtkErrorMacro("could not build the silhouettes' compute program: " << error);
  }
  return listed;
}

void vtkScatteringPass::Composite(const FrameInput& frame)
{
  vtkOpenGLState* state = this->Context->GetState();
  vtkTextureObject* color = this->Scene->Color();
  vtkTextureObject* depth = this->Scene->Depth();
  int viewport[4];
  state->vtkglGetIntegerv(GL_VIEWPORT, viewport); // vtkOpenGLState's cache: no GL round trip
  // Fewer rays (ImageSampleDistance) only where there is in-scattering to evaluate; the list
  // of silhouettes needs compute shaders.
  int f = frame.InScattering ? this->ImageSampleDistance : 1;
  if (f > 1 && !pss::gl::QueryCapabilities().HasComputeShaders())
  {
    this->WarnOnce("ImageSampleDistance " + std::to_string(f) + " needs OpenGL 4.3 (compute "
      "shaders): every pixel evaluates its own ray", "sample distance");
    f = 1;
  }
  this->LastFrameUpsampled = false;
  vtkOpenGLQuadHelper* full = this->ReadyComposite(COMPOSITE_FULL, frame);
  vtkOpenGLQuadHelper* lowResolution = f > 1 ? this->ReadyComposite(COMPOSITE_LOW_RESOLUTION, frame) : nullptr;
  vtkOpenGLQuadHelper* upsampled = f > 1 ? this->ReadyComposite(COMPOSITE_UPSAMPLED, frame) : nullptr;
  vtkShaderProgram* points = f > 1 && full
    ? this->Context->GetShaderCache()->ReadyShaderProgram(pss::gl::Upsampling::PointsVertexShader(),
        this->Current().Programs[COMPOSITE_FULL].FragmentCode.c_str(), "")
    : nullptr;
  if (!full)
  {
    return;
  }
  if (f > 1 && (!lowResolution || !upsampled || !points || !points->GetCompiled()))
  {
    vtkErrorMacro("could not build the upsampling's shader programs: every pixel evaluates its own ray");
    f = 1;
  }
  color->Activate();
  depth->Activate();
  const int lowSize[2] = { pss::LowResolutionSize(viewport[2], f), pss::LowResolutionSize(viewport[3], f) };
  const pss::gl::FrameBlock block = this->MakeFrameBlock(frame, viewport, lowSize);
  const pss::gl::ScopedUniformBuffer frameBlock(&block, sizeof(block), pss::gl::FrameBlockBinding);
  const bool upsampling = f > 1 && this->PrepareUpsampling(frame, viewport, lowSize, lowResolution);

  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  if (this->CurrentLight > 0)
  {
    // A further light: its in-scattering added onto the frame, colour only.
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDepthMask(GL_FALSE);
    state->vtkglEnable(GL_BLEND);
    state->vtkglBlendFunc(GL_ONE, GL_ONE);
  }
  else
  {
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglDisable(GL_BLEND);
    state->vtkglClear(GL_DEPTH_BUFFER_BIT);
  }
  if (!upsampling)
  {
    this->Context->GetShaderCache()->ReadyShaderProgram(full->Program);
    this->SetCompositeUniforms(full->Program);
    this->DrawWithScatteredFraction(full->Program, frame, [full] { full->Render(); });
  }
  else
  {
    // 3. Each pixel the blend, but the listed ones, which the full program draws as points:
    // every pixel written once.
    vtkTextureObject* low = this->Upsampling->LowResolution();
    vtkTextureObject* flags = this->Upsampling->SilhouetteFlags();
    low->Activate();
    flags->Activate();
    this->Context->GetShaderCache()->ReadyShaderProgram(upsampled->Program);
    this->SetCompositeUniforms(upsampled->Program);
    upsampled->Program->SetUniformi("pssSilhouetteFlags", flags->GetTextureUnit());
    upsampled->Render();
    flags->Deactivate();
    low->Deactivate();
    this->Context->GetShaderCache()->ReadyShaderProgram(points);
    this->SetCompositeUniforms(points);
    this->DrawWithScatteredFraction(
      points, frame, [this, points] { this->Upsampling->DrawSilhouettes(this->Context, points); });
    this->LastFrameUpsampled = true;
  }
  depth->Deactivate();
  color->Deactivate();
}

int vtkScatteringPass::ReadSilhouettePixelCount()
{
  return this->LastFrameUpsampled ? this->Upsampling->ReadSilhouetteCount() : -1;
}

