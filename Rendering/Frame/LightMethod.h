// How one light is scattered in a frame (pss::gl::LightMethod). Internal to the passes; C++ only.
#ifndef pssFrameLightMethod_h
#define pssFrameLightMethod_h

#include "Stages/RayMarch.h"

namespace pss
{
namespace gl
{

/**
 * How one light is scattered in a frame, one value: the technique its composite draws, the
 * alternative this frame times against the pass's own (vtkScatteringPass::CompositePlan), and
 * what the timing that chose it measured. The rectified passes choose it after stage 1
 * (vtkRectifiedScatteringPass::ChooseMethod); stage 2 and the composite read it.
 */
struct LightMethod
{
  enum class Technique
  {
    Own,     ///< the pass's own over the rectified map (the filtered basis, or min-max trees)
    MinMax,  ///< the prefiltered pass's min-max march over its map (its timed choice at Accurate)
    RayMarch ///< the ray march over the light's own shadow maps, in MarchSteps
  };

  /// A ray march the light needs (the method cannot scatter it): no plan, not by choice.
  static LightMethod NeededMarch()
  {
    LightMethod m;
    m.Drawn = Technique::RayMarch;
    return m;
  }
  /// A plan of this frame: the pass's own against @p alternative, each made ready.
  static LightMethod Plan(Technique alternative, int marchSteps)
  {
    LightMethod m;
    m.Timed = alternative;
    m.MarchSteps = marchSteps;
    return m;
  }
  /// A technique an earlier frame's plan chose (@p technique Own: the plan kept the pass's).
  static LightMethod Chosen(Technique technique, int marchSteps)
  {
    LightMethod m;
    m.Drawn = technique;
    m.ByChoice = technique == Technique::RayMarch;
    m.MarchSteps = marchSteps;
    return m;
  }

  bool Draws(Technique technique) const { return this->Drawn == technique; }
  bool Times(Technique alternative) const { return this->Timed == alternative; }
  bool Planning() const { return this->Timed != Technique::Own; }

  Technique Drawn = Technique::Own;
  /// The alternative this frame's plan times against Own (Own: no plan).
  Technique Timed = Technique::Own;
  /// Drawn is the ray march because a plan chose it, not for want of the method.
  bool ByChoice = false;
  int MarchSteps = RayMarch::Settings().Steps;
  /// The timing's measure: the pass's own time over the alternative's (0: none); the steps of
  /// the march it weighed (0: it weighed none).
  double Speedup = 0.0;
  int TimedMarchSteps = 0;
};

} // namespace gl
} // namespace pss

#endif
