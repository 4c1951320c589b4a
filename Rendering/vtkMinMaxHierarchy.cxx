// Stage 2 of the min-max method (Chen et al. 2011): each row's min-max tree over the rectified
// shadow map, which the composite's march skips lit and shadowed intervals with.
#include "vtkMinMaxStages.h"

#include "vtkScatteringShaderSource.h"
#include "vtkScatteringStageHost.h"

#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtk_glew.h"

bool vtkMinMaxScatteringPass::MinMaxStages::BuildTrees(
  pss::gl::StageHost& host, pss::gl::ShadowMaps& maps)
{
  MinMaxStages& gl = *this;
  const int columns = gl.ShadowMapSize[0], rows = gl.ShadowMapSize[1];
  const int width = pss::MinMaxRowWidth(columns);
  if (!gl.Tree)
  {
    gl.Tree = vtkSmartPointer<vtkTextureObject>::New();
    gl.Tree->SetContext(host.Context());
    gl.Tree->SetFormat(GL_RG);
    gl.Tree->SetInternalFormat(GL_RG32F);
    gl.Tree->SetDataType(GL_FLOAT);
    gl.Tree->Allocate2D(width, rows, 2, VTK_FLOAT);
  }
  gl.Tree->Resize(width, rows);
  gl.Columns = columns;
  gl.Rows = rows;
  std::string log;
  const std::string source = pss::gl::ComputeSource("pssBuildMinMax.comp.glsl");
  if (!gl.BuildProgram.Ready(source, log))
  {
    host.Error("could not build the min-max mipmap compute shader:\n" + log);
    return false;
  }
  pss::gl::ComputeProgram& p = gl.BuildProgram;
  p.Use(host.Context());
  p.SetInt("pssColumns", columns);
  p.SetInt("pssRows", rows);
  p.SetInt("pssLevels", pss::MinMaxLevelCount(columns));
  vtkTextureObject* map = this->Map(maps);
  map->Activate();
  p.SetInt("pssRectifiedShadowMap", map->GetTextureUnit());
  glBindImageTexture(0, gl.Tree->GetHandle(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RG32F);
  p.Dispatch1D(rows, 64);
  // The composite fetches the trees; tests read them back with glGetTexImage.
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  map->Deactivate();
  vtkOpenGLStaticCheckErrorMacro("failed after building the min-max mipmap");
  return true;
}
