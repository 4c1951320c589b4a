// What one scattering light keeps between frames (vtkScatteringPass::LightState). Internal to
// the passes; C++ only.
#ifndef vtkScatteringLightState_h
#define vtkScatteringLightState_h

#include "vtkScatteringPass.h"

#include "vtkLightDepthMap.h"
#include "vtkScatteringLightPattern.h"
#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

class vtkOpenGLQuadHelper;

/**
 * One light's maps and programs: the pass loops over its lights, each with its own state, so
 * that a light's caches (keyed by the frame) survive the other lights' stages.
 */
struct vtkScatteringPass::LightState
{
  /// The directional light's depth map (standard, or rendered rectified).
  vtkSmartPointer<vtkLightDepthMap> DepthMap = vtkSmartPointer<vtkLightDepthMap>::New();
  /// A positional light's cube faces (FrameInput::Faces, in order).
  std::vector<vtkSmartPointer<vtkLightDepthMap>> ShadowFaces;
  pss::gl::LightPatternTexture Pattern;
  struct CompositeProgram
  {
    vtkOpenGLQuadHelper* Quad = nullptr;
    std::string Source;       ///< the declarations it was built with (the defines, the fraction)
    std::string FragmentCode; ///< its fragment shader (the points' program shares the full one's)
  };
  CompositeProgram Programs[COMPOSITE_KINDS];
  /// The method's own stages (NewMethodState).
  std::unique_ptr<MethodState> Method;
  /// The ray march's: the frame key its maps were rendered for, the maps it bound.
  std::vector<double> RayMarchKey;
  int RayMarchBoundFaces = 0;
  bool RayMarchBoundDepth = false;

  LightState() = default;
  LightState(const LightState&) = delete;
  LightState& operator=(const LightState&) = delete;
  ~LightState();
  /// Releases every GL object it holds (raw ones only when @p contextCurrent).
  void Release(vtkWindow* w, bool contextCurrent);
  long long Bytes() const;
};

#endif
