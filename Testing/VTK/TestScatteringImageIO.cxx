// vtkScatteringImageIO: files store the top row first, vtkImageData the bottom row first;
// EXR keeps float values beyond [0, 1], PNG clamps and rounds them to 8 bits, Radiance HDR
// keeps them to its 8-bit mantissa (about 1/128 of the pixel's largest channel).
#include "pssTestCheck.h"
#include "vtkScatteringImageIO.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using pss::test::Check;

int main(int argc, char* argv[])
{
  const std::string dir = argc > 1 ? argv[1] : ".";
  const int w = 4, h = 3;
  vtkNew<vtkImageData> image;
  image->SetDimensions(w, h, 1);
  vtkNew<vtkFloatArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(w * h);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      // Row y (bottom first) holds 0.25 y; one value beyond 1 for the EXR.
      const float v = 0.25f * y;
      rgb->SetTuple3(y * w + x, v, x == 3 && y == 2 ? 3.5f : v, 0.125f);
    }
  }
  image->GetPointData()->SetScalars(rgb);
  vtkNew<vtkScatteringImageIO> io;
  for (const char* ext : { "exr", "png", "hdr" })
  {
    const std::string file = dir + "/image-io-test." + ext;
    Check(io->Write(image, file.c_str()), "Write");
    auto in = OIIO::ImageInput::open(file);
    Check(in != nullptr, "OIIO opens the file");
    if (!in)
    {
      continue;
    }
    std::vector<float> raw(size_t(w) * h * 3);
    in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, raw.data());
    const bool exr = std::string(ext) == "exr", hdr = std::string(ext) == "hdr";
    // File row 0 is the top row: 0.25 * (h - 1).
    Check(std::abs(raw[0] - 0.5f) < 3e-3, "top row first in the file");
    Check(std::abs(raw[size_t(w) * (h - 1) * 3]) < 3e-3, "bottom row last in the file");
    const float beyond = raw[(0 * w + 3) * 3 + 1];
    Check(exr ? beyond == 3.5f : hdr ? std::abs(beyond - 3.5f) <= 3.5f / 128 : beyond == 1.0f,
      exr ? "EXR keeps 3.5" : hdr ? "HDR keeps 3.5 to its mantissa" : "PNG clamps to 1");
    vtkNew<vtkImageData> back;
    Check(io->Read(file.c_str(), back), "Read");
    const double v = back->GetPointData()->GetScalars()->GetComponent(2 * w + 0, 0);
    Check(std::abs(v - 0.5) < 3e-3, "Read returns the bottom row first again");
  }
  // A grey image as HDR (RGB only): the grey in every channel.
  {
    vtkNew<vtkImageData> grey;
    grey->SetDimensions(w, h, 1);
    vtkNew<vtkFloatArray> g;
    g->SetNumberOfTuples(w * h);
    g->FillValue(0.75f);
    grey->GetPointData()->SetScalars(g);
    const std::string file = dir + "/image-io-grey.hdr";
    vtkNew<vtkImageData> back;
    Check(io->Write(grey, file.c_str()) && io->Read(file.c_str(), back), "grey HDR written and read");
    vtkDataArray* b = back->GetPointData()->GetScalars();
    Check(b && b->GetNumberOfComponents() == 3 && std::abs(b->GetComponent(0, 2) - 0.75) < 0.75 / 128,
      "grey HDR: three channels of the grey");
  }
  Check(!io->Write(image, (dir + "/image-io-test.jpg").c_str()), "refuses an unknown extension");
  return pss::test::Failures() != 0;
}
