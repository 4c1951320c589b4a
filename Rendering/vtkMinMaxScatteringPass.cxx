#include "vtkMinMaxScatteringPass.h"

#include "vtkScatteringGL.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "MinMaxHierarchy.h"

#include "pssBuildMinMax.h"
#include "pssCompositeMinMax.h"
#include "pssScatteringCommon.h"

#include <algorithm>

vtkStandardNewMacro(vtkMinMaxScatteringPass);

/// The pass's own GL objects: the rows' min-max trees and the program that builds them.
struct vtkMinMaxScatteringPass::Resources
{
  vtkSmartPointer<vtkTextureObject> Tree; // RG32F, MinMaxRowWidth(columns) x rows
  pss::gl::ComputeProgram BuildProgram;
  int Columns = 0;
  int Rows = 0;
};

vtkMinMaxScatteringPass::vtkMinMaxScatteringPass()
  : MinMax(new Resources)
{
  // The Fourier series' quality does not apply: nothing to choose, nothing to measure.
  this->QualityMode = QUALITY_FIXED;
}

vtkMinMaxScatteringPass::~vtkMinMaxScatteringPass() = default;

std::string vtkMinMaxScatteringPass::RayMarchedLight(vtkLight* light, vtkCamera*) const
{
  if (light->GetPositional())
  {
    return "the min-max pass handles directional lights only (a spot's or point light's "
           "falloff varies along each interval it sums)";
  }
  if (this->LightTextureOf(light))
  {
    return "the min-max pass does not project light textures (the pattern varies along each "
           "interval it sums)";
  }
  return "";
}

bool vtkMinMaxScatteringPass::ProcessRows(const FrameInput&)
{
  Resources& gl = *this->MinMax;
  const int columns = this->GetLastShadowMapSize()[0], rows = this->GetLastShadowMapSize()[1];
  const int width = pss::MinMaxRowWidth(columns);
  if (!gl.Tree)
  {
    gl.Tree = vtkSmartPointer<vtkTextureObject>::New();
    gl.Tree->SetContext(this->GetContext());
    gl.Tree->SetFormat(GL_RG);
    gl.Tree->SetInternalFormat(GL_RG32F);
    gl.Tree->SetDataType(GL_FLOAT);
    gl.Tree->Allocate2D(width, rows, 2, VTK_FLOAT);
  }
  gl.Tree->Resize(width, rows);
  gl.Columns = columns;
  gl.Rows = rows;
  std::string log;
  const std::string source = std::string("#version 430\n") + pssBuildMinMax;
  if (!gl.BuildProgram.Ready(source, log))
  {
    vtkErrorMacro("could not build the min-max mipmap compute shader:\n" << log);
    return false;
  }
  pss::gl::ComputeProgram& p = gl.BuildProgram;
  p.Use(this->GetContext());
  p.SetInt("pssColumns", columns);
  p.SetInt("pssRows", rows);
  p.SetInt("pssLevels", pss::MinMaxLevelCount(columns));
  vtkTextureObject* map = this->GetRectifiedShadowMap();
  map->Activate();
  p.SetInt("pssRectifiedShadowMap", map->GetTextureUnit());
  glBindImageTexture(0, gl.Tree->GetHandle(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RG32F);
  p.Dispatch1D(rows, 64);
  // The composite fetches the trees; tests read them back with glGetTexImage.
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  map->Deactivate();
  vtkOpenGLCheckErrorMacro("failed after building the min-max mipmap");
  return true;
}

std::string vtkMinMaxScatteringPass::GetCompositeDefines()
{
  // The march reads the rectified map directly: no Fourier settings enter its program.
  return "#define PSS_RECTIFICATION_KIND " + std::to_string(this->GetRectificationKind()) + "\n";
}

std::string vtkMinMaxScatteringPass::GetScatteredFractionSource()
{
  return std::string(this->HierarchyStepsImage ? "#define PSS_HIERARCHY_STEPS\n" : "") +
    this->GetRectifiedRaySource() + pssCompositeMinMax;
}

void vtkMinMaxScatteringPass::SetScatteredFractionUniforms(
  vtkShaderProgram* program, const FrameInput& frame)
{
  this->SetRectifiedRayUniforms(program, frame);
  Resources& gl = *this->MinMax;
  gl.Tree->Activate();
  program->SetUniformi("pssMinMax", gl.Tree->GetTextureUnit());
  const int levels = pss::MinMaxLevelCount(gl.Columns);
  int offsets[16] = {};
  for (int l = 0; l < std::min(levels, 16); ++l)
  {
    offsets[l] = pss::MinMaxLevelOffset(gl.Columns, l);
  }
  // 16 levels hold 32768 columns; the map's are at most 8192 (SetShadowMapSize).
  program->SetUniformi("pssLevels", std::min(levels, 16));
  program->SetUniform1iv("pssLevelOffset", 16, offsets);
}

void vtkMinMaxScatteringPass::FinishComposite()
{
  if (this->MinMax->Tree)
  {
    this->MinMax->Tree->Deactivate();
  }
  this->Superclass::FinishComposite();
}

bool vtkMinMaxScatteringPass::ReadMinMaxHierarchy(pss::MinMaxHierarchy& out)
{
  const Resources& gl = *this->MinMax;
  if (!gl.Tree || gl.Columns <= 0)
  {
    vtkErrorMacro("no min-max mipmap: render a frame with scattering first");
    return false;
  }
  out.Columns = gl.Columns;
  out.Rows = gl.Rows;
  out.Width = pss::MinMaxRowWidth(gl.Columns);
  out.Nodes.assign(size_t(out.Width) * out.Rows, glm::vec2(0.0f));
  glBindTexture(GL_TEXTURE_2D, gl.Tree->GetHandle());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RG, GL_FLOAT, out.Nodes.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return true;
}

long long vtkMinMaxScatteringPass::GetTextureMemoryBytes()
{
  const Resources& gl = *this->MinMax;
  return this->Superclass::GetTextureMemoryBytes() +
    (gl.Tree ? 8LL * pss::MinMaxRowWidth(gl.Columns) * gl.Rows : 0LL);
}

void vtkMinMaxScatteringPass::ReleaseScatteringResources(vtkWindow* w, bool contextCurrent)
{
  Resources& gl = *this->MinMax;
  gl.Tree = nullptr; // frees itself through its resource callback
  gl.Columns = gl.Rows = 0;
  if (contextCurrent)
  {
    gl.BuildProgram.Release();
  }
  else
  {
    gl.BuildProgram.Abandon();
  }
  this->Superclass::ReleaseScatteringResources(w, contextCurrent);
}

void vtkMinMaxScatteringPass::CopyParametersTo(vtkScatteringPass* other) const
{
  this->Superclass::CopyParametersTo(other);
  if (auto* to = vtkMinMaxScatteringPass::SafeDownCast(other))
  {
    to->SetHierarchyStepsImage(this->HierarchyStepsImage);
  }
}

void vtkMinMaxScatteringPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HierarchyStepsImage: " << (this->HierarchyStepsImage ? "On" : "Off") << "\n";
}
