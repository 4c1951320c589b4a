// The min-max method's stage 2 (Chen et al. 2011): each row's min-max tree over the rectified
// shadow map, which the composite's march skips lit and shadowed intervals with.
#include "MinMax/MinMaxTrees.h"

#include "GL/ShaderSource.h"
#include "Frame/StageHost.h"

#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtk_glew.h"

#include "MinMaxHierarchy.h"

#include <algorithm>

namespace pss
{
namespace gl
{

bool MinMaxTrees::Build(StageHost& host, vtkTextureObject* map, int columns, int rows)
{
  const int width = pss::MinMaxRowWidth(columns);
  if (!this->Tree)
  {
    this->Tree = vtkSmartPointer<vtkTextureObject>::New();
    this->Tree->SetContext(host.Context());
    this->Tree->SetFormat(GL_RG);
    this->Tree->SetInternalFormat(GL_RG32F);
    this->Tree->SetDataType(GL_FLOAT);
    this->Tree->Allocate2D(width, rows, 2, VTK_FLOAT);
  }
  this->Tree->Resize(width, rows);
  this->Columns = columns;
  this->Rows = rows;
  std::string log;
  if (!this->BuildProgram.Ready(ComputeSource("pssBuildMinMax.comp.glsl"), log))
  {
    host.Error("could not build the min-max mipmap compute shader:\n" + log);
    return false;
  }
  ComputeProgram& p = this->BuildProgram;
  p.Use(host.Context());
  p.SetInt("pssColumns", columns);
  p.SetInt("pssRows", rows);
  p.SetInt("pssLevels", pss::MinMaxLevelCount(columns));
  map->Activate();
  p.SetInt("pssRectifiedShadowMap", map->GetTextureUnit());
  glBindImageTexture(0, this->Tree->GetHandle(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RG32F);
  p.Dispatch1D(rows, 64);
  // The composite fetches the trees; tests read them back with glGetTexImage.
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  map->Deactivate();
  vtkOpenGLStaticCheckErrorMacro("failed after building the min-max mipmap");
  return true;
}

std::string MinMaxTrees::Source(bool stepsImage)
{
  return std::string(stepsImage ? "#define PSS_HIERARCHY_STEPS\n" : "") +
    "#include \"pssCompositeMinMax.glsl\"\n";
}

void MinMaxTrees::SetUniforms(vtkShaderProgram* program)
{
  this->Tree->Activate();
  program->SetUniformi("pssMinMax", this->Tree->GetTextureUnit());
  const int levels = pss::MinMaxLevelCount(this->Columns);
  int offsets[16] = {};
  for (int l = 0; l < std::min(levels, 16); ++l)
  {
    offsets[l] = pss::MinMaxLevelOffset(this->Columns, l);
  }
  // 16 levels hold 32768 columns; the map's are at most 8192 (pss::SettingsRanges).
  program->SetUniformi("pssLevels", std::min(levels, 16));
  program->SetUniform1iv("pssLevelOffset", 16, offsets);
  program->SetUniformf("pssRowSilhouetteStep", pss::RowSilhouetteStep);
  program->SetUniformf("pssReceiverDepthStep", pss::ReceiverDepthStep);
}

void MinMaxTrees::Finish()
{
  if (this->Tree)
  {
    this->Tree->Deactivate();
  }
}

bool MinMaxTrees::Read(pss::MinMaxHierarchy& out) const
{
  if (!this->Tree || this->Columns <= 0)
  {
    return false;
  }
  out.Columns = this->Columns;
  out.Rows = this->Rows;
  out.Width = pss::MinMaxRowWidth(this->Columns);
  out.Nodes.assign(size_t(out.Width) * out.Rows, glm::vec2(0.0f));
  glBindTexture(GL_TEXTURE_2D, this->Tree->GetHandle());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RG, GL_FLOAT, out.Nodes.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return true;
}

long long MinMaxTrees::Bytes() const
{
  return this->Tree ? 8LL * pss::MinMaxRowWidth(this->Columns) * this->Rows : 0LL;
}

void MinMaxTrees::Release(bool contextCurrent)
{
  this->Tree = nullptr; // frees itself through its resource callback
  this->Columns = this->Rows = 0;
  contextCurrent ? this->BuildProgram.Release() : this->BuildProgram.Abandon();
}

} // namespace gl
} // namespace pss
