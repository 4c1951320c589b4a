// What the min-max method keeps for one light between frames
// (vtkMinMaxScatteringPass::MinMaxStages). Internal to the passes; C++ only.
#ifndef vtkMinMaxStages_h
#define vtkMinMaxStages_h

#include "vtkMinMaxScatteringPass.h"
#include "vtkRectifiedStages.h"

#include "vtkScatteringGL.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include "MinMaxHierarchy.h"

/**
 * One light's stages (vtkMinMaxHierarchy.cxx): the rectified map of stage 1, and the rows'
 * min-max trees (Chen et al. 2011) with the program that builds them.
 */
struct vtkMinMaxScatteringPass::MinMaxStages : vtkRectifiedScatteringPass::RectifiedStages
{
  vtkSmartPointer<vtkTextureObject> Tree; ///< RG32F, MinMaxRowWidth(columns) x rows
  pss::gl::ComputeProgram BuildProgram;
  int Columns = 0;
  int Rows = 0;

  /// Stage 2: each row's min-max tree over the rectified map.
  bool BuildTrees(pss::gl::StageHost& host, pss::gl::ShadowMaps& maps);

  long long Bytes() const override
  {
    return RectifiedStages::Bytes() +
      (this->Tree ? 8LL * pss::MinMaxRowWidth(this->Columns) * this->Rows : 0LL);
  }
  void Release(bool contextCurrent) override
  {
    this->Tree = nullptr; // frees itself through its resource callback
    this->Columns = this->Rows = 0;
    contextCurrent ? this->BuildProgram.Release() : this->BuildProgram.Abandon();
    RectifiedStages::Release(contextCurrent);
  }
};

#endif
