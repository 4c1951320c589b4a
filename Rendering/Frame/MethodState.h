// What a method keeps for each light between frames, and the plan by which it times its
// composite's candidates: the two nested types of vtkScatteringPass that only the methods use.
#ifndef pssFrameMethodState_h
#define pssFrameMethodState_h

#include "vtkScatteringPass.h"

#include <functional>
#include <vector>

/**
 * A choice the method makes by timing the first light's composite once, as FFTW plans:
 * each candidate's set-up (drawn in turn, every one at full size after a warm-up draw of
 * one pixel that builds its program), and what to keep given their seconds. The last
 * candidate should be the likelier one: the kept one is drawn again unless it was last.
 */
struct vtkScatteringPass::CompositePlan
{
  std::vector<std::function<void()>> Candidates;
  std::function<int(const std::vector<double>& seconds)> Keep; ///< returns the kept index
};

/**
 * What a method keeps for one light between frames (its maps, textures, caches, the last
 * frame's results): every light that scatters has its own, made by NewMethodState, and the
 * stages of a frame work on the current light's (GetMethodState).
 */
struct vtkScatteringPass::MethodState
{
  virtual ~MethodState() = default;
  /// Releases its GL objects; raw ones are deleted only when @p contextCurrent (else their
  /// context is gone, and they with it).
  virtual void Release(bool contextCurrent) { (void)contextCurrent; }
  /// Texture memory it holds, in bytes.
  virtual long long Bytes() const { return 0; }
};

#endif
