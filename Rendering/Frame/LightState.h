// What one scattering light keeps between frames (vtkScatteringPass::LightState). Internal to
// the passes; C++ only.
#ifndef pssFrameLightState_h
#define pssFrameLightState_h

#include "vtkScatteringPass.h"

#include "Frame/Composite.h"
#include "Frame/MethodState.h"
#include "Stages/LightPatternTexture.h"
#include "Stages/RayMarch.h"
#include "Stages/ShadowMaps.h"

#include <memory>

/**
 * One light's maps and programs: the pass loops over its lights, each with its own state, so
 * that a light's caches (keyed by the frame) survive the other lights' stages.
 */
struct vtkScatteringPass::LightState
{
  /// The method's shadow maps, and the ray march's own: a method that ray-marches a light by
  /// choice renders both each frame, each at its size (one set at two sizes would be
  /// reallocated every time).
  pss::gl::ShadowMaps Maps;
  pss::gl::ShadowMaps MarchMaps;
  pss::gl::RayMarch March{ this->MarchMaps };
  pss::gl::LightPatternTexture Pattern;
  pss::gl::Composite Composite;
  /// The method's own stages (NewMethodState).
  std::unique_ptr<MethodState> Method;

  LightState() = default;
  LightState(const LightState&) = delete;
  LightState& operator=(const LightState&) = delete;
  /// Releases every GL object it holds (raw ones only when @p contextCurrent).
  void Release(vtkWindow* w, bool contextCurrent);
  long long Bytes() const;
};

#endif
