#ifndef pssFrameParameter_h
#define pssFrameParameter_h

#include "vtkObject.h"
#include "vtkSetGet.h"

namespace pss
{
/**
 * Sets @p member of @p owner, calling its Modified on a change: a NaN is refused with an
 * error naming @p name, a value outside [@p min, @p max] clamped with a warning. Every
 * setter of the passes and of the medium uses it.
 */
template <typename T>
void SetParameter(vtkObject* owner, const char* name, T value, T min, T max, T& member)
{
  // vtkSetClampMacro lets a NaN through (every comparison with it is false) and clamps
  // silently: here a bad value gets one clear message, and never reaches a frame.
  if (value != value)
  {
    vtkErrorWithObjectMacro(owner, << name << " cannot be NaN: kept " << member);
    return;
  }
  if (value < min || value > max)
  {
    const T clamped = value < min ? min : max;
    vtkWarningWithObjectMacro(owner, << name << " " << value << " is outside [" << min << ", "
                                     << max << "]: clamped to " << clamped);
    value = clamped;
  }
  if (member != value)
  {
    member = value;
    owner->Modified();
  }
}
}

#endif
