#include "Stages/vtkScatteringVolumeShadow.h"

#include "vtkAbstractMapper.h"
#include "vtkAbstractVolumeMapper.h"
#include "vtkActor.h"
#include "vtkAlgorithm.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageConstantPad.h"
#include "vtkImageData.h"
#include "vtkLogger.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkScatteringVolumeShadow);

namespace
{
struct Caster
{
  vtkWeakPointer<vtkVolume> Volume;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkMatrix4x4> Matrix;
  vtkMTimeType BuiltAt = 0;
  double BuiltThreshold = -1;
  bool Empty = true;
  bool Warned = false;
  long long Triangles = 0;
};

// Samples of the transfer function across the data's range: its crossings of the threshold
// are found to 1/1024 of the range, below a voxel's change of value in most data.
constexpr int TableSize = 1024;
}

struct vtkScatteringVolumeShadow::Internals
{
  std::map<vtkVolume*, Caster> Casters;
};

vtkScatteringVolumeShadow::vtkScatteringVolumeShadow()
  : Internal(new Internals)
{
}

vtkScatteringVolumeShadow::~vtkScatteringVolumeShadow() = default;

void vtkScatteringVolumeShadow::SetThreshold(double threshold)
{
  this->Threshold = std::clamp(std::isfinite(threshold) ? threshold : 0.5, 0.0, 1.0);
}

long long vtkScatteringVolumeShadow::GetNumberOfTriangles() const
{
  long long n = 0;
  for (const auto& entry : this->Internal->Casters)
  {
    n += entry.second.Empty ? 0 : entry.second.Triangles;
  }
  return n;
}

vtkDataArray* vtkScatteringVolumeShadow::GetPointScalars(vtkVolume* volume, vtkImageData*& image)
{
  auto* mapper = vtkAbstractVolumeMapper::SafeDownCast(volume ? volume->GetMapper() : nullptr);
  if (vtkAlgorithm* source = mapper ? mapper->GetInputAlgorithm() : nullptr)
  {
    source->Update();
  }
  image = mapper ? vtkImageData::SafeDownCast(mapper->GetDataSetInput()) : nullptr;
  int cellFlag = 0;
  vtkDataArray* scalars = image ? vtkAbstractMapper::GetScalars(image, mapper->GetScalarMode(),
                                    mapper->GetArrayAccessMode(), mapper->GetArrayId(),
                                    mapper->GetArrayName(), cellFlag)
                                : nullptr;
  return cellFlag == 0 ? scalars : nullptr;
}

vtkActor* vtkScatteringVolumeShadow::GetCaster(vtkVolume* volume)
{
  auto* mapper = vtkAbstractVolumeMapper::SafeDownCast(volume ? volume->GetMapper() : nullptr);
  vtkVolumeProperty* property = volume ? volume->GetProperty() : nullptr;
  if (this->Threshold <= 0 || !mapper || !property)
  {
    return nullptr;
  }
  // Forget the volumes that are gone (a new one may reuse the address).
  for (auto it = this->Internal->Casters.begin(); it != this->Internal->Casters.end();)
  {
    it = it->second.Volume ? std::next(it) : this->Internal->Casters.erase(it);
  }
  Caster& c = this->Internal->Casters[volume];
  if (!c.Volume)
  {
    c.Volume = volume;
    c.Actor->SetMapper(c.Mapper);
    c.Actor->SetUserMatrix(c.Matrix);
  }
  vtkImageData* image = nullptr;
  vtkDataArray* scalars = GetPointScalars(volume, image);
  const vtkMTimeType key = std::max(volume->GetRedrawMTime(), image ? image->GetMTime() : 0);
  c.Matrix->DeepCopy(volume->GetMatrix());
  if (c.BuiltAt == key && c.BuiltThreshold == this->Threshold)
  {
    return c.Empty ? nullptr : c.Actor.GetPointer();
  }
  c.BuiltAt = key;
  c.BuiltThreshold = this->Threshold;
  c.Empty = true;
  c.Triangles = 0;

  if (!scalars)
  {
    if (!c.Warned)
    {
      vtkWarningMacro("a volume whose input is not vtkImageData with point scalars casts no "
                      "shadow into the medium");
      c.Warned = true;
    }
    return nullptr;
  }
  const auto start = std::chrono::steady_clock::now();
  double range[2];
  scalars->GetRange(range, 0);
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  if (!opacity || !std::isfinite(range[0]) || !std::isfinite(range[1]))
  {
    return nullptr;
  }
  // A constant field is its value's opacity everywhere: the whole box, or nothing.
  std::vector<double> table(TableSize, opacity->GetValue(range[0]));
  if (range[1] > range[0])
  {
    opacity->GetTable(range[0], range[1], TableSize, table.data());
  }
  const double largest = *std::max_element(table.begin(), table.end());
  if (largest <= 0)
  {
    return nullptr; // fully transparent: casts nothing
  }
  const double threshold = this->Threshold * largest;
  const auto value = [&](int i) { return range[0] + (range[1] - range[0]) * i / (TableSize - 1); };

  vtkSmartPointer<vtkPolyData> surface;
  const auto transparent = std::find_if(table.begin(), table.end(), [&](double o) { return o < threshold; });
  if (transparent == table.end())
  {
    // Opaque at every value: the whole box blocks the light.
    vtkNew<vtkCubeSource> box;
    box->SetBounds(image->GetBounds());
    box->Update();
    surface = box->GetOutput();
  }
  else
  {
    // Every value where the opacity crosses the threshold, linearly between samples.
    std::vector<double> crossings;
    for (int i = 0; i + 1 < TableSize; ++i)
    {
      const double a = table[i] - threshold, b = table[i + 1] - threshold;
      if ((a < 0) != (b < 0))
      {
        crossings.push_back(value(i) + (value(i + 1) - value(i)) * a / (a - b));
      }
    }
    // One component, padded by a voxel of a transparent value: surfaces close at the faces.
    vtkNew<vtkImageData> single;
    single->CopyStructure(image);
    vtkSmartPointer<vtkDataArray> component = scalars;
    if (scalars->GetNumberOfComponents() > 1)
    {
      component = vtkSmartPointer<vtkDataArray>::Take(scalars->NewInstance());
      component->SetNumberOfTuples(scalars->GetNumberOfTuples());
      component->CopyComponent(0, scalars, 0);
    }
    single->GetPointData()->SetScalars(component);
    int extent[6];
    image->GetExtent(extent);
    vtkNew<vtkImageConstantPad> pad;
    pad->SetInputData(single);
    pad->SetOutputWholeExtent(extent[0] - 1, extent[1] + 1, extent[2] - 1, extent[3] + 1,
      extent[4] - 1, extent[5] + 1);
    pad->SetConstant(value(int(transparent - table.begin())));
    vtkNew<vtkFlyingEdges3D> contour;
    contour->SetInputConnection(pad->GetOutputPort());
    contour->SetNumberOfContours(static_cast<int>(crossings.size()));
    for (size_t k = 0; k < crossings.size(); ++k)
    {
      contour->SetValue(static_cast<int>(k), crossings[k]);
    }
    contour->ComputeNormalsOff();
    contour->ComputeGradientsOff();
    contour->ComputeScalarsOff();
    contour->Update();
    surface = contour->GetOutput();
  }
  c.Mapper->SetInputData(surface);
  c.Triangles = surface->GetNumberOfPolys();
  c.Empty = c.Triangles == 0;
  this->LastBuildSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkLogF(TRACE, "volume shadow caster: %lld triangles in %.1f ms", c.Triangles,
    1e3 * this->LastBuildSeconds);
  return c.Empty ? nullptr : c.Actor.GetPointer();
}

void vtkScatteringVolumeShadow::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& entry : this->Internal->Casters)
  {
    entry.second.Actor->ReleaseGraphicsResources(window);
  }
}

void vtkScatteringVolumeShadow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "Casters: " << this->Internal->Casters.size() << " (" << this->GetNumberOfTriangles()
     << " triangles)\n";
}
