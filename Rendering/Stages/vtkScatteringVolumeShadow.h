/**
 * @class   vtkScatteringVolumeShadow
 * @brief   Shadow casters for volumes: the surface where a vtkVolume's opacity crosses a
 *          threshold, drawn into the light depth maps in the volume's place.
 *
 * Volumes have no opaque geometry, so the light depth maps (vtkLightDepthMap) would let light
 * through them. For each visible vtkVolume whose input is vtkImageData, this class builds the
 * isosurfaces of its scalars at every value where the scalar opacity transfer function
 * crosses Threshold times its largest value over the data's range, with the image padded by a
 * transparent voxel so that the surfaces close at its faces. Drawn into a depth map, the
 * region at or above the threshold is an opaque blocker: a binary shadow, the isosurface's
 * where the transfer function steps at one value. Rebuilt when the volume's data, property or
 * transfer function changes, never per frame; its actor follows the volume's matrix.
 *
 * Not modelled (docs/decisions.md): partial transmittance (a volume is opaque to the light or
 * not), gradient opacity, components after the first, cell-data and non-image volumes (they
 * cast no shadow, with one warning). Internal to the scattering passes, shared by all the depth
 * maps of a pass.
 */
#ifndef vtkScatteringVolumeShadow_h
#define vtkScatteringVolumeShadow_h

#include "vtkObject.h"

#include <memory> // for std::unique_ptr

class vtkActor;
class vtkDataArray;
class vtkImageData;
class vtkVolume;
class vtkWindow;

class vtkScatteringVolumeShadow : public vtkObject
{
public:
  static vtkScatteringVolumeShadow* New();
  vtkTypeMacro(vtkScatteringVolumeShadow, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Fraction of the transfer function's largest opacity at which a voxel blocks the light;
  /// 0 turns volume shadows off. Set by the pass (its VolumeShadowThreshold, 0 when its
  /// VolumeShadowMode is OFF).
  void SetThreshold(double threshold);
  double GetThreshold() const { return this->Threshold; }

  /**
   * The actor to draw into a depth map for @p volume, built or refreshed as needed; nullptr
   * when the volume casts no shadow (threshold 0, no image input, nothing above threshold).
   */
  vtkActor* GetCaster(vtkVolume* volume);

  /**
   * The point scalars of @p volume's vtkImageData input, brought up to date as the volume's
   * own render does, and that image in @p image; nullptr for a volume without them (no image
   * input, cell scalars). Shared by the casters and the graded shadows' extinction.
   */
  static vtkDataArray* GetPointScalars(vtkVolume* volume, vtkImageData*& image);

  /// Triangles of the casters built so far, and the seconds the last rebuild took.
  long long GetNumberOfTriangles() const;
  double GetLastBuildSeconds() const { return this->LastBuildSeconds; }

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkScatteringVolumeShadow();
  ~vtkScatteringVolumeShadow() override;

private:
  vtkScatteringVolumeShadow(const vtkScatteringVolumeShadow&) = delete;
  void operator=(const vtkScatteringVolumeShadow&) = delete;

  double Threshold = 0.5;
  double LastBuildSeconds = 0.0;
  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
