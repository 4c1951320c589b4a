#include "vtkScatteringImageIO.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkUnsignedCharArray.h"

#ifdef PSS_WITH_OPENIMAGEIO
#include <OpenImageIO/imageio.h>
#endif

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkScatteringImageIO);

namespace
{
std::string Extension(const std::string& name)
{
  const size_t dot = name.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : name.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}
}

bool vtkScatteringImageIO::Write(vtkImageData* image, const char* fileName)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || !fileName)
  {
    vtkErrorMacro("Write needs an image with scalars and a file name");
    return false;
  }
  const std::string ext = Extension(fileName);
  if (ext != "png" && ext != "exr" && ext != "hdr")
  {
    vtkErrorMacro("cannot write '" << fileName << "': the name must end in .png, .exr or .hdr");
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  const int width = dims[0], height = dims[1], components = scalars->GetNumberOfComponents();
  if (components < 1 || components > 4 || dims[2] != 1)
  {
    vtkErrorMacro("Write needs a 2D image with 1 to 4 components");
    return false;
  }
  // Radiance HDR holds RGB only (RGBE): grey is repeated, alpha left out.
  const bool rgbe = ext == "hdr";
  const int channels = rgbe ? 3 : components;
  // Top row first in the file.
  std::vector<float> pixels(size_t(width) * height * channels);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      for (int c = 0; c < channels; ++c)
      {
        const int source = rgbe && components < 3 ? 0 : c;
        pixels[(size_t(height - 1 - y) * width + x) * channels + c] =
          float(scalars->GetComponent(vtkIdType(y) * width + x, source));
      }
    }
  }
#ifdef PSS_WITH_OPENIMAGEIO
  auto out = OIIO::ImageOutput::create(fileName);
  if (!out)
  {
    vtkErrorMacro("cannot write '" << fileName << "': " << OIIO::geterror());
    return false;
  }
  const OIIO::TypeDesc type = ext == "png" ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
  const OIIO::ImageSpec spec(width, height, channels, type);
  // OIIO converts float to 8 bit by clamping to [0, 1] and rounding.
  if (!out->open(fileName, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) ||
    !out->close())
  {
    vtkErrorMacro("cannot write '" << fileName << "': " << out->geterror());
    return false;
  }
  return true;
#else
  if (ext != "png")
  {
    vtkErrorMacro("cannot write '" << fileName << "': built without OpenImageIO, PNG only");
    return false;
  }
  // As OpenImageIO does: clamped to [0, 1] and rounded to 8 bits (VTK's rows, bottom first).
  vtkNew<vtkImageData> bytes;
  bytes->SetDimensions(width, height, 1);
  vtkNew<vtkUnsignedCharArray> values;
  values->SetNumberOfComponents(channels);
  values->SetNumberOfTuples(vtkIdType(width) * height);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width * channels; ++x)
    {
      const float v = pixels[size_t(height - 1 - y) * width * channels + x];
      values->SetValue(vtkIdType(y) * width * channels + x,
        static_cast<unsigned char>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f));
    }
  }
  bytes->GetPointData()->SetScalars(values);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(fileName);
  writer->SetInputData(bytes);
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    vtkErrorMacro("cannot write '" << fileName << "'");
    return false;
  }
  return true;
#endif
}

bool vtkScatteringImageIO::Read(const char* fileName, vtkImageData* image)
{
  if (!fileName || !image)
  {
    vtkErrorMacro("Read needs a file name and an image");
    return false;
  }
#ifdef PSS_WITH_OPENIMAGEIO
  auto in = OIIO::ImageInput::open(fileName);
  if (!in)
  {
    vtkErrorMacro("cannot read '" << fileName << "': " << OIIO::geterror());
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> pixels(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
  {
    vtkErrorMacro("cannot read '" << fileName << "': " << in->geterror());
    return false;
  }
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfComponents(spec.nchannels);
  scalars->SetNumberOfTuples(vtkIdType(spec.width) * spec.height);
  for (int y = 0; y < spec.height; ++y)
  {
    std::copy_n(&pixels[size_t(spec.height - 1 - y) * spec.width * spec.nchannels],
      size_t(spec.width) * spec.nchannels, scalars->GetPointer(vtkIdType(y) * spec.width * spec.nchannels));
  }
  image->SetDimensions(spec.width, spec.height, 1);
  image->GetPointData()->SetScalars(scalars);
  return true;
#else
  vtkNew<vtkPNGReader> reader;
  if (Extension(fileName) != "png" || !reader->CanReadFile(fileName))
  {
    vtkErrorMacro("cannot read '" << fileName << "': built without OpenImageIO, PNG only");
    return false;
  }
  reader->SetFileName(fileName);
  reader->Update();
  vtkDataArray* bytes = reader->GetOutput()->GetPointData()->GetScalars();
  if (!bytes)
  {
    vtkErrorMacro("cannot read '" << fileName << "'");
    return false;
  }
  // 8- or 16-bit PNG to [0, 1], as OpenImageIO reads them.
  const double top = bytes->GetDataType() == VTK_UNSIGNED_SHORT ? 65535.0 : 255.0;
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfComponents(bytes->GetNumberOfComponents());
  scalars->SetNumberOfTuples(bytes->GetNumberOfTuples());
  for (vtkIdType i = 0; i < bytes->GetNumberOfValues(); ++i)
  {
    scalars->SetValue(i, float(bytes->GetVariantValue(i).ToDouble() / top));
  }
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  image->SetDimensions(dims[0], dims[1], 1);
  image->GetPointData()->SetScalars(scalars);
  return true;
#endif
}
