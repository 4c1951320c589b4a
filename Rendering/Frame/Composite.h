// The composite (pss::gl::Composite), stage 3 of every method: one light's in-scattering
// added to the scene, by programs built for the frame. Internal to the passes; C++ only.
#ifndef pssFrameComposite_h
#define pssFrameComposite_h

#include "Frame/FrameBlock.h"

#include <string>

class vtkOpenGLQuadHelper;
class vtkShaderProgram;

namespace pss
{
namespace gl
{
class DelegateTarget;
struct FrameInput;
class DensityTexture;
class LightPatternTexture;
class StageHost;
class Upsampling;

/// What the composite asks of the method for the current light: its part of the program
/// (which defines vec3 pssInScattered(vec3 origin, vec3 omega, float s)) and its uniforms.
class ScatteredFraction
{
public:
  virtual ~ScatteredFraction() = default;
  /// Preprocessor definitions of what the frame holds, ahead of the program.
  virtual std::string Defines() = 0;
  virtual std::string Source() = 0;
  /// Sets its uniforms on @p program and binds its textures, until Finish.
  virtual void SetUniforms(vtkShaderProgram* program, const FrameInput& frame) = 0;
  virtual void Finish() = 0;
};

/**
 * One light's composite: every pixel its own ray (ImageSampleDistance 1, and, drawn as
 * points, the pixels that evaluate their own ray at N > 1); at N > 1 the low-resolution
 * evaluation and the depth-aware blend (Frame/Upsampling.h). The first light writes
 * colour and depth; a further one adds its in-scattering (Additive).
 */
class Composite
{
public:
  /// The pass's parameters the composite reads.
  struct Parameters
  {
    double MaxDistance = 0.0;
    double Anisotropy = 0.0;
    int ImageSampleDistance = 1;
    bool ScatteringOnly = false;
    bool Additive = false;
  };
  /// The scene's colour and depth and the upsampling's textures are the pass's, shared by
  /// its lights; the pattern is the light's.
  struct Targets
  {
    DelegateTarget& Scene;
    Upsampling& Upsampler;
    LightPatternTexture& Pattern;
    DensityTexture& Density;
  };

  Composite() = default;
  Composite(const Composite&) = delete;
  Composite& operator=(const Composite&) = delete;
  ~Composite() { this->Release(); }

  /// Draws it into the current framebuffer; returns true if it upsampled (N > 1).
  bool Draw(StageHost& host, const FrameInput& frame, const Parameters& parameters,
    const Targets& targets, ScatteredFraction& fraction);
  /// Deletes the programs (built again on the next Draw).
  void Release();

private:
  enum Kind
  {
    FULL = 0,
    LOW_RESOLUTION,
    UPSAMPLED,
    KINDS
  };
  struct Program
  {
    vtkOpenGLQuadHelper* Quad = nullptr;
    std::string Source;       ///< the declarations it was built with (the defines, the fraction)
    std::string FragmentCode; ///< its fragment shader (the points' program shares the full one's)
  };
  /// The program of @p kind for @p frame, built when its source changed; null after an error.
  vtkOpenGLQuadHelper* Ready(
    StageHost& host, Kind kind, const FrameInput& frame, ScatteredFraction& fraction);
  static FrameBlock MakeFrameBlock(const FrameInput& frame, const Parameters& parameters,
    const int viewport[4], const int lowSize[2]);
  /// Points @p program at the frame block and sets its samplers of the scene and the
  /// low-resolution texture.
  static void SetSamplers(vtkShaderProgram* program, const Targets& targets);
  /// The method's fraction (its uniforms and textures) and the light's pattern bound to the
  /// current @p program for as long as it lives: the draw call is the caller's.
  class BoundFraction
  {
  public:
    BoundFraction(StageHost& host, vtkShaderProgram* program, const FrameInput& frame,
      const Targets& targets, ScatteredFraction& fraction);
    ~BoundFraction();
    BoundFraction(const BoundFraction&) = delete;
    BoundFraction& operator=(const BoundFraction&) = delete;

  private:
    const FrameInput& Frame;
    const Targets& Bound;
    ScatteredFraction& Fraction;
    bool Patterned;
  };
  /// The low-resolution evaluation and the list of the pixels that evaluate their own ray;
  /// false (after an error) to composite every pixel.
  static bool PrepareUpsampling(StageHost& host, const FrameInput& frame, const int viewport[4],
    const int lowSize[2], vtkOpenGLQuadHelper* lowResolution, const Targets& targets,
    ScatteredFraction& fraction);

  Program Programs[KINDS];
};

} // namespace gl
} // namespace pss

#endif
