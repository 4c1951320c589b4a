/**
 * @class   vtkScatteringReadBack
 * @brief   What tests and diagnostics read back from a pass after a frame, with its context
 *          current: the GPU's textures in the core's types, and the last frame's
 *          rectification and reconstruction (its first light's).
 *
 * Not the passes' interface (they grant it access): the tests compare these with the core,
 * texel by texel, and pss-render's diagnostics print them.
 */
#ifndef vtkScatteringReadBack_h
#define vtkScatteringReadBack_h

#include "pssRenderingScatteringModule.h" // for export macro

#include <vector> // for the row forms

class vtkMinMaxScatteringPass;
class vtkPrefilteredScatteringPass;
class vtkRectifiedScatteringPass;
class vtkScatteringPass;
namespace pss
{
class Rectification;
struct LightTransmittanceMap;
struct FilteredBasis;
struct MinMaxHierarchy;
struct Reconstruction;
struct RectifiedShadowMap;
}

class PSSRENDERINGSCATTERING_EXPORT vtkScatteringReadBack
{
public:
  /// The pixels that evaluated their own ray at ImageSampleDistance > 1, or -1 where every
  /// pixel evaluated its own.
  static int SilhouettePixelCount(vtkScatteringPass* pass);
  /// The rectification (null before a frame).
  static const pss::Rectification* LastRectification(vtkRectifiedScatteringPass* pass);
  /// Each row's reference-ray texel distances (pss::Rectification::TexelDistanceForm, 4
  /// numbers per row).
  static const std::vector<double>& RowTexelDistanceForms(vtkRectifiedScatteringPass* pass);
  static bool RectifiedShadowMap(vtkRectifiedScatteringPass* pass, pss::RectifiedShadowMap& out);
  /// The first light's volume transmittance map with graded volume shadows (else null).
  static const pss::LightTransmittanceMap* VolumeTransmittance(vtkRectifiedScatteringPass* pass);
  /**
   * The reconstruction as the core's oracle takes it: the settings' for a perspective camera;
   * a parallel camera's is the paper's (ringing suppression where ringing suppression or
   * Lanczos' factors are on, neither Lanczos' factors nor the depth offset, one lookup).
   */
  static pss::Reconstruction Reconstruction(vtkPrefilteredScatteringPass* pass);
  static bool FilteredBasis(vtkPrefilteredScatteringPass* pass, pss::FilteredBasis& out);
  static bool MinMaxHierarchy(vtkMinMaxScatteringPass* pass, pss::MinMaxHierarchy& out);
};

#endif
