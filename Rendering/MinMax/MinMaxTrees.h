// Stage 2 and the composite's march of the min-max method (Chen et al. 2011) as one component
// (pss::gl::MinMaxTrees): the min-max pass runs it for every light, the prefiltered pass where
// its timed choice keeps it. Internal to the passes; C++ only.
#ifndef pssMinMaxTrees_h
#define pssMinMaxTrees_h

#include "GL/GLObjects.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include <string>

class vtkShaderProgram;

namespace pss
{
struct MinMaxHierarchy;
namespace gl
{
class StageHost;

/**
 * Each rectified row's binary tree of the minimum and maximum blocker depth
 * (pss::BuildMinMaxHierarchy), built over the rectified shadow map by a compute pass, and the
 * composite that marches a view ray through its row's tree (pssCompositeMinMax.glsl, after
 * pssRectifiedRay.glsl; pss::MarchRayMinMax is its twin).
 */
class MinMaxTrees
{
public:
  /// Builds the trees of the @p columns x @p rows rectified shadow map @p map.
  bool Build(StageHost& host, vtkTextureObject* map, int columns, int rows);
  /// The composite's source; @p stepsImage: each pixel's loop iterations instead of its light.
  static std::string Source(bool stepsImage);
  /// Binds the trees and sets the composite's uniforms, until Finish.
  void SetUniforms(vtkShaderProgram* program);
  void Finish();
  /// The trees as built (glGetTexImage); false before the first Build.
  bool Read(pss::MinMaxHierarchy& out) const;
  long long Bytes() const;
  void Release(bool contextCurrent);

private:
  vtkSmartPointer<vtkTextureObject> Tree; ///< RG32F, MinMaxRowWidth(columns) x rows
  ComputeProgram BuildProgram;
  int Columns = 0;
  int Rows = 0;
};

} // namespace gl
} // namespace pss

#endif
