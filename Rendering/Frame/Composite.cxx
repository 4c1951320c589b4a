// The composite (pss::gl::Composite): the programs built for the frame, their uniforms, and at
// ImageSampleDistance N > 1 the low-resolution evaluation, the silhouettes' list and the blend.
#include "Frame/Composite.h"

#include "Frame/DelegateTarget.h"
#include "Frame/FrameInput.h"
#include "GL/GLObjects.h"
#include "Stages/DensityTexture.h"
#include "Stages/LightPatternTexture.h"
#include "GL/ShaderSource.h"
#include "Frame/StageHost.h"
#include "Frame/Upsampling.h"

#include "DepthAwareUpsampling.h"

#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

namespace pss
{
namespace gl
{

void Composite::Release()
{
  for (Program& program : this->Programs)
  {
    delete program.Quad;
    program = Program();
  }
}

vtkOpenGLQuadHelper* Composite::Ready(
  StageHost& host, Kind kind, const FrameInput& frame, ScatteredFraction& fraction)
{
  static const char* const main[KINDS] = { "  pssComposite(texCoord);\n",
    "  pssEvaluateLowResolution(texCoord);\n", "  pssCompositeUpsampled(texCoord);\n" };
  // A medium that only absorbs needs no fraction, and the blend of the low-resolution
  // texture none either: none of the method's textures (whose samplers would otherwise
  // share unit 0 with the scene's, an error at draw time).
  const bool scatters = frame.InScattering && kind != UPSAMPLED;
  const std::string defines = LightPatternTexture::Define(frame.Light) +
    (frame.HeightFog ? "#define PSS_HEIGHT_FOG\n" : "") +
    (frame.Density ? "#define PSS_DENSITY_VOLUME\n" : "") +
    (scatters ? fraction.Defines() : std::string());
  const std::string fractionSource = scatters ? fraction.Source()
    : "vec3 pssInScattered(vec3 origin, vec3 omega, float s) { return vec3(0.0); }\n";
  // Rebuilt only when the method's part (its defines, M, the method) or the light pattern's
  // define changes; the common parts are fixed.
  Program& composite = this->Programs[kind];
  if (composite.Quad && defines + fractionSource != composite.Source)
  {
    delete composite.Quad;
    composite.Quad = nullptr;
  }
  vtkOpenGLRenderWindow* context = host.Context();
  if (!composite.Quad)
  {
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Decl",
      ShaderSource(defines + "#include \"pssCompositeCommon.glsl\"\n" + fractionSource));
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl", main[kind]);
    composite.Source = defines + fractionSource;
    composite.FragmentCode = fs;
    composite.Quad = new vtkOpenGLQuadHelper(
      context, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), "");
  }
  else
  {
    context->GetShaderCache()->ReadyShaderProgram(composite.Quad->Program);
  }
  if (!composite.Quad->Program || !composite.Quad->Program->GetCompiled())
  {
    host.Error("could not build the composite shader program");
    return nullptr;
  }
  return composite.Quad;
}

FrameBlock Composite::MakeFrameBlock(const FrameInput& frame, const Parameters& parameters,
  const int viewport[4], const int lowSize[2])
{
  FrameBlock block;
  block.ClipToEye = glm::mat4(frame.ClipToEye);
  block.ViewDirection = glm::vec3(frame.Camera.Forward);
  block.SigmaT = float(frame.SigmaT);
  block.Light = glm::vec3(frame.Light.Direction);
  block.MaxDistance = float(parameters.MaxDistance);
  glm::dvec3 scale = frame.RadianceScale;
  if (frame.InScattering && frame.Light.HasPattern())
  {
    scale *= LightPatternTexture::TextureScale(*frame.Light.Pattern);
  }
  block.RadianceScale = glm::vec3(scale);
  block.Anisotropy = float(parameters.Anisotropy);
  block.ViewportOrigin = glm::ivec2(viewport[0], viewport[1]);
  block.ViewportSize = glm::ivec2(viewport[2], viewport[3]);
  block.LowResolutionSize = glm::ivec2(lowSize[0], lowSize[1]);
  block.SampleDistance = parameters.ImageSampleDistance;
  block.Parallel = frame.Camera.Parallel ? 1 : 0;
  block.ScatteringOnly = parameters.ScatteringOnly ? 1 : 0;
  block.Additive = parameters.Additive ? 1 : 0;
  block.UpsamplingTolerance = float(pss::UpsamplingOpticalDepthTolerance);
  // Height fog (read under PSS_HEIGHT_FOG only): heights relative to the eye's, as the
  // shaders' positions are.
  block.FogUp = glm::vec3(frame.Fog.Up);
  block.FogInverseScale = float(1.0 / frame.Fog.ScaleHeight);
  block.FogBase = float(frame.Fog.Height0 - glm::dot(frame.Camera.Eye, frame.Fog.Up));
  return block;
}

void Composite::SetSamplers(vtkShaderProgram* program, const Targets& targets)
{
  BindUniformBlock(program->GetHandle(), "pssFrameBlock", FrameBlockBinding);
  const int depthUnit = targets.Scene.Depth()->GetTextureUnit();
  vtkTextureObject* low = targets.Upsampler.LowResolution();
  program->SetUniformi("pssSceneDepth", depthUnit);
  program->SetUniformi(
    "pssLowResolution", low && low->GetTextureUnit() >= 0 ? low->GetTextureUnit() : depthUnit);
  program->SetUniformi("pssSceneColor", targets.Scene.Color()->GetTextureUnit());
}

Composite::BoundFraction::BoundFraction(StageHost& host, vtkShaderProgram* program,
  const FrameInput& frame, const Targets& targets, ScatteredFraction& fraction)
  : Frame(frame)
  , Bound(targets)
  , Fraction(fraction)
  , Patterned(frame.InScattering && frame.Light.HasPattern())
{
  if (this->Patterned)
  {
    const int unit = targets.Pattern.Activate(host.Context(), frame.Light);
    LightPatternTexture::Set(
      program, LightPatternTexture::MakeUniforms(frame.Light, frame.Camera.Eye), unit);
  }
  if (frame.Density)
  {
    // Every kind reads it: the view's transmittance to each pixel's surface too.
    targets.Density.SetUniforms(host.Context(), program, frame.Camera.Eye);
  }
  if (frame.InScattering)
  {
    fraction.SetUniforms(program, frame);
  }
}

Composite::BoundFraction::~BoundFraction()
{
  if (this->Frame.InScattering)
  {
    this->Fraction.Finish();
  }
  if (this->Patterned)
  {
    this->Bound.Pattern.Deactivate();
  }
  if (this->Frame.Density)
  {
    this->Bound.Density.Finish();
  }
}

bool Composite::PrepareUpsampling(StageHost& host, const FrameInput& frame,
  const int viewport[4], const int lowSize[2], vtkOpenGLQuadHelper* lowResolution,
  const Targets& targets, ScatteredFraction& fraction)
{
  vtkOpenGLRenderWindow* context = host.Context();
  // 1. The in-scattering of one ray per block (DepthAwareUpsampling.h SamplePixel).
  targets.Upsampler.RenderLowResolution(context, lowSize[0], lowSize[1], [&] {
    vtkShaderProgram* program = lowResolution->Program;
    context->GetShaderCache()->ReadyShaderProgram(program);
    SetSamplers(program, targets);
    const BoundFraction bound(host, program, frame, targets, fraction);
    lowResolution->Render();
  });
  // 2. The pixels none of whose taps is near their ray.
  vtkTextureObject* low = targets.Upsampler.LowResolution();
  low->Activate();
  std::string error;
  const bool listed = targets.Upsampler.FindSilhouettes(context,
    ComputeSource("pssFindSilhouettes.comp.glsl"), viewport[2], viewport[3],
    [&](ComputeProgram& program) {
      program.BindUniformBlock("pssFrameBlock", FrameBlockBinding);
      program.SetInt("pssSceneDepth", targets.Scene.Depth()->GetTextureUnit());
      program.SetInt("pssLowResolution", low->GetTextureUnit());
    },
    error);
  low->Deactivate();
  if (!listed)
  {
    host.Error("could not build the silhouettes' compute program: " + error);
  }
  return listed;
}

bool Composite::Draw(StageHost& host, const FrameInput& frame, const Parameters& parameters,
  const Targets& targets, ScatteredFraction& fraction)
{
  vtkOpenGLRenderWindow* context = host.Context();
  vtkOpenGLState* state = context->GetState();
  vtkTextureObject* color = targets.Scene.Color();
  vtkTextureObject* depth = targets.Scene.Depth();
  int viewport[4];
  state->vtkglGetIntegerv(GL_VIEWPORT, viewport); // vtkOpenGLState's cache: no GL round trip
  // Fewer rays (ImageSampleDistance) only where there is in-scattering to evaluate; the list
  // of silhouettes needs compute shaders.
  int f = frame.InScattering ? parameters.ImageSampleDistance : 1;
  if (f > 1 && !QueryCapabilities().HasComputeShaders())
  {
    host.WarnOnce("ImageSampleDistance " + std::to_string(f) + " needs OpenGL 4.3 (compute "
      "shaders): every pixel evaluates its own ray", "sample distance");
    f = 1;
  }
  vtkOpenGLQuadHelper* full = this->Ready(host, FULL, frame, fraction);
  vtkOpenGLQuadHelper* lowResolution =
    f > 1 ? this->Ready(host, LOW_RESOLUTION, frame, fraction) : nullptr;
  vtkOpenGLQuadHelper* upsampled = f > 1 ? this->Ready(host, UPSAMPLED, frame, fraction) : nullptr;
  vtkShaderProgram* points = f > 1 && full
    ? context->GetShaderCache()->ReadyShaderProgram(
        Upsampling::PointsVertexShader(), this->Programs[FULL].FragmentCode.c_str(), "")
    : nullptr;
  if (!full)
  {
    return false;
  }
  if (f > 1 && (!lowResolution || !upsampled || !points || !points->GetCompiled()))
  {
    host.Error("could not build the upsampling's shader programs: every pixel evaluates its own ray");
    f = 1;
  }
  color->Activate();
  depth->Activate();
  const int lowSize[2] = { pss::LowResolutionSize(viewport[2], f),
    pss::LowResolutionSize(viewport[3], f) };
  const FrameBlock block = MakeFrameBlock(frame, parameters, viewport, lowSize);
  const ScopedUniformBuffer frameBlock(&block, sizeof(block), FrameBlockBinding);
  const bool upsampling = f > 1 &&
    PrepareUpsampling(host, frame, viewport, lowSize, lowResolution, targets, fraction);

  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  if (parameters.Additive)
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
    context->GetShaderCache()->ReadyShaderProgram(full->Program);
    SetSamplers(full->Program, targets);
    const BoundFraction bound(host, full->Program, frame, targets, fraction);
    full->Render();
  }
  else
  {
    // 3. Each pixel the blend, but the listed ones, which the full program draws as points:
    // every pixel written once.
    vtkTextureObject* low = targets.Upsampler.LowResolution();
    vtkTextureObject* flags = targets.Upsampler.SilhouetteFlags();
    low->Activate();
    flags->Activate();
    context->GetShaderCache()->ReadyShaderProgram(upsampled->Program);
    SetSamplers(upsampled->Program, targets);
    upsampled->Program->SetUniformi("pssSilhouetteFlags", flags->GetTextureUnit());
    if (frame.Density)
    {
      // The blend needs no fraction, but the surfaces' transmittance through the grid.
      targets.Density.SetUniforms(context, upsampled->Program, frame.Camera.Eye);
    }
    upsampled->Render();
    if (frame.Density)
    {
      targets.Density.Finish();
    }
    flags->Deactivate();
    low->Deactivate();
    context->GetShaderCache()->ReadyShaderProgram(points);
    SetSamplers(points, targets);
    const BoundFraction bound(host, points, frame, targets, fraction);
    targets.Upsampler.DrawSilhouettes(context, points);
  }
  depth->Deactivate();
  color->Deactivate();
  return upsampling;
}

} // namespace gl
} // namespace pss
