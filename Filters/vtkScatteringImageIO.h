/**
 * @class   vtkScatteringImageIO
 * @brief   Writes and reads images through OpenImageIO: PNG (8 bit, values clamped to
 *          [0, 1]), OpenEXR (32-bit float, the scattering-only image's own values) or
 *          Radiance HDR (RGBE: 8-bit mantissas with a shared exponent, RGB only).
 *
 * vtkImageData rows run bottom to top (as OpenGL's); image files store the top row first, and
 * both functions flip accordingly. The format follows the file name's extension. Built
 * without OpenImageIO (PSS_WITH_OPENIMAGEIO off, the GPU bundle's build): PNG only, through
 * VTK's vtkPNGWriter and vtkPNGReader.
 */
#ifndef vtkScatteringImageIO_h
#define vtkScatteringImageIO_h

#include "pssFiltersScatteringModule.h" // for export macro
#include "vtkObject.h"

class vtkImageData;

class PSSFILTERSSCATTERING_EXPORT vtkScatteringImageIO : public vtkObject
{
public:
  static vtkScatteringImageIO* New();
  vtkTypeMacro(vtkScatteringImageIO, vtkObject);

  /**
   * Writes the scalars of a 2D @p image (1 to 4 components) to @p fileName (.png, .exr or
   * .hdr; HDR repeats a grey channel and leaves alpha out).
   * Returns false, with an error through vtkErrorMacro, on failure.
   */
  bool Write(vtkImageData* image, const char* fileName);

  /// Reads @p fileName (any format OpenImageIO reads: PNG, EXR, HDR, ...) into @p image as
  /// float scalars (bottom row first); false on failure.
  bool Read(const char* fileName, vtkImageData* image);

protected:
  vtkScatteringImageIO() = default;
  ~vtkScatteringImageIO() override = default;

private:
  vtkScatteringImageIO(const vtkScatteringImageIO&) = delete;
  void operator=(const vtkScatteringImageIO&) = delete;
};

#endif
