#include "vtkMinMaxScatteringPass.h"

#include "vtkMinMaxStages.h"
#include "vtkScatteringFrameInput.h"
#include "vtkScatteringGL.h"
#include "vtkScatteringShaderSource.h"

#include "vtkObjectFactory.h"
#include "vtkRectifiedMapSettings.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "MinMaxHierarchy.h"

#include <algorithm>

vtkStandardNewMacro(vtkMinMaxScatteringPass);

std::unique_ptr<vtkScatteringPass::MethodState> vtkMinMaxScatteringPass::NewMethodState() const
{
  return std::make_unique<MinMaxStages>();
}

vtkMinMaxScatteringPass::MinMaxStages& vtkMinMaxScatteringPass::Tree()
{
  return static_cast<MinMaxStages&>(this->MapState());
}

vtkMinMaxScatteringPass::vtkMinMaxScatteringPass() = default;

vtkMinMaxScatteringPass::~vtkMinMaxScatteringPass() = default;

void vtkMinMaxScatteringPass::SetSettings(const pss::RectifiedMapSettings& settings)
{
  if (vtkRectifiedMapSettings::CheckInto(this, settings, this->Settings))
  {
    this->Modified();
  }
}

void vtkMinMaxScatteringPass::SetSettings(vtkRectifiedMapSettings* settings)
{
  if (!settings)
  {
    vtkErrorMacro("SetSettings: no settings given");
    return;
  }
  this->SetSettings(settings->Get());
}

void vtkMinMaxScatteringPass::GetSettings(vtkRectifiedMapSettings* settings)
{
  if (!settings)
  {
    vtkErrorMacro("GetSettings: no settings given");
    return;
  }
  settings->Set(this->Settings);
}

std::string vtkMinMaxScatteringPass::RayMarchedBecause(const FrameInput& frame) const
{
  if (frame.Light.IsPositional())
  {
    return "the min-max pass handles directional lights only (a spot's or point light's "
           "falloff varies along each interval it sums)";
  }
  if (frame.Light.HasPattern())
  {
    return "the min-max pass does not project light textures (the pattern varies along each "
           "interval it sums)";
  }
  return "";
}

bool vtkMinMaxScatteringPass::ProcessRows(const FrameInput&)
{
  return this->Tree().BuildTrees(this->GetStageHost(), this->GetShadowMaps());
}

std::string vtkMinMaxScatteringPass::GetRowCompositeDefines()
{
  // The march reads the rectified map directly: no Fourier settings enter its program.
  return "#define PSS_RECTIFICATION_KIND " + std::to_string(int(this->MapState().Kind())) + "\n";
}

std::string vtkMinMaxScatteringPass::GetRowCompositeSource()
{
  return std::string(this->HierarchyStepsImage ? "#define PSS_HIERARCHY_STEPS\n" : "") +
    this->GetRectifiedRayDefines() + "#include \"pssCompositeMinMax.glsl\"\n";
}

void vtkMinMaxScatteringPass::SetRowCompositeUniforms(
  vtkShaderProgram* program, const FrameInput& frame)
{
  this->SetRectifiedRayUniforms(program, frame);
  MinMaxStages& gl = this->Tree();
  gl.Tree->Activate();
  program->SetUniformi("pssMinMax", gl.Tree->GetTextureUnit());
  const int levels = pss::MinMaxLevelCount(gl.Columns);
  int offsets[16] = {};
  for (int l = 0; l < std::min(levels, 16); ++l)
  {
    offsets[l] = pss::MinMaxLevelOffset(gl.Columns, l);
  }
  // 16 levels hold 32768 columns; the map's are at most 8192 (pss::SettingsRanges).
  program->SetUniformi("pssLevels", std::min(levels, 16));
  program->SetUniform1iv("pssLevelOffset", 16, offsets);
}

void vtkMinMaxScatteringPass::FinishRowComposite()
{
  if (this->Tree().Tree)
  {
    this->Tree().Tree->Deactivate();
  }
  this->FinishRectifiedRay();
}

bool vtkMinMaxScatteringPass::ReadMinMaxHierarchy(pss::MinMaxHierarchy& out)
{
  const auto* first = static_cast<const MinMaxStages*>(this->FirstMapState());
  if (!first || !first->Tree || first->Columns <= 0)
  {
    vtkErrorMacro("no min-max mipmap: render a frame with scattering first");
    return false;
  }
  const MinMaxStages& gl = *first;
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

void vtkMinMaxScatteringPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HierarchyStepsImage: " << (this->HierarchyStepsImage ? "On" : "Off") << "\n";
}
