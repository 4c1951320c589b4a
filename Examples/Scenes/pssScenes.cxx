#include "pssScenes.h"

#include "vtkActor.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkCylinderSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkCamera.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProp3D.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkStructuredPoints.h"
#include "vtkStructuredPointsReader.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArraySelection.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#ifdef PSS_WITH_OPENVDB
#include "vtkOpenVDBReader.h"
#endif
#include "vtkFloatArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkXMLImageDataReader.h"
#include "vtkPointData.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#define GLM_ENABLE_EXPERIMENTAL // glm::rotation (gtx/quaternion.hpp)
#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>

namespace pss
{
namespace scenes
{
namespace
{
// A floor quad through three corners (the fourth is point1 + point2 - origin).
vtkActor* AddFloor(vtkRenderer* renderer, const glm::dvec3& origin, const glm::dvec3& point1,
  const glm::dvec3& point2)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(origin.x, origin.y, origin.z);
  plane->SetPoint1(point1.x, point1.y, point1.z);
  plane->SetPoint2(point2.x, point2.y, point2.z);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.55, 0.52, 0.48);
  renderer->AddActor(actor);
  return actor;
}

void AddGround(vtkRenderer* renderer, double halfSize, double height, double cx = 0, double cz = 0)
{
  AddFloor(renderer, { cx - halfSize, height, cz - halfSize }, { cx + halfSize, height, cz - halfSize },
    { cx - halfSize, height, cz + halfSize });
}

// A scene's default camera and the direction its light travels.
void SetView(SceneDefaults& d, const std::array<double, 3>& eye, const std::array<double, 3>& focal,
  const std::array<double, 3>& light, double viewAngle)
{
  std::copy(eye.begin(), eye.end(), d.CameraPosition);
  std::copy(focal.begin(), focal.end(), d.CameraFocalPoint);
  std::copy(light.begin(), light.end(), d.LightDirection);
  d.CameraViewAngle = viewAngle;
}

/// The isosurface of @p image's scalars at @p iso, in one colour; faces turned from the light
/// stay readable (ambient 0.35).
vtkActor* AddIsosurface(vtkRenderer* renderer, vtkImageData* image, double iso, const std::array<double, 3>& color)
{
  vtkNew<vtkFlyingEdges3D> surface;
  surface->SetInputData(image);
  surface->SetValue(0, iso);
  surface->ComputeNormalsOn();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(surface->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  actor->GetProperty()->SetAmbient(0.35);
  renderer->AddActor(actor);
  return actor;
}

void AddSceneLight(vtkRenderer* renderer, const SceneDefaults& d)
{
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  light->SetPosition(-d.LightDirection[0], -d.LightDirection[1], -d.LightDirection[2]);
  light->SetFocalPoint(0, 0, 0);
  light->SetIntensity(d.LightIntensity);
  light->SetColor(d.LightColor[0], d.LightColor[1], d.LightColor[2]);
  renderer->AddLight(light);
}

bool BuildScaffold(vtkRenderer* renderer, SceneDefaults& d, std::string& error)
{
  const std::string file = DataDirectory() + "/porous_scaffold.vtk";
  if (!std::ifstream(file).good())
  {
    error = "cannot read " + file + " (set PSS_DATA_DIR to the project's Data directory)";
    return false;
  }
  vtkNew<vtkStructuredPointsReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkActor* actor = AddIsosurface(renderer, reader->GetOutput(), 0.0, { 0.93, 0.87, 0.74 });
  actor->GetProperty()->SetSpecular(0.2);
  AddGround(renderer, 12.0, -2.5); // the sample floats above the floor: shafts below it

  // Looking towards the light, which falls through the channels: shafts below the sample.
  SetView(d, { 10.0, 3.5, 9.0 }, { 0.0, 0.2, 0.0 }, { 0.55, -0.55, 0.62 }, 40.0);
  AddSceneLight(renderer, d);
  return true;
}

bool BuildSpheres(vtkRenderer* renderer, SceneDefaults& d)
{
  const double spheres[][4] = { { 0.0, 1.0, 0.0, 1.0 }, { -2.6, 0.7, 1.2, 0.7 },
    { 2.4, 0.8, -1.0, 0.8 }, { 0.8, 2.6, -2.4, 0.6 } };
  for (const auto& s : spheres)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(s[0], s[1], s[2]);
    sphere->SetRadius(s[3]);
    sphere->SetThetaResolution(48);
    sphere->SetPhiResolution(24);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.8, 0.3, 0.25);
    actor->GetProperty()->SetAmbient(0.2);
    renderer->AddActor(actor);
  }
  AddGround(renderer, 15.0, 0.0);
  SetView(d, { 0.0, 4.0, 11.0 }, { 0.0, 1.0, 0.0 }, { -0.3, -0.85, -0.43 }, 40.0);
  AddSceneLight(renderer, d);
  return true;
}
vtkActor* AddPolyData(vtkRenderer* renderer, vtkAlgorithmOutput* port, double r, double g, double b)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(port);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetAmbient(0.2);
  renderer->AddActor(actor);
  return actor;
}

void AddBox(vtkRenderer* renderer, const double bounds[6], double r, double g, double b)
{
  vtkNew<vtkCubeSource> box;
  box->SetBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  AddPolyData(renderer, box->GetOutputPort(), r, g, b);
}

// Shafts through openings: two rows of columns under a roof of beams with gaps between them.
bool BuildColonnade(vtkRenderer* renderer, SceneDefaults& d)
{
  AddGround(renderer, 30.0, 0.0);
  for (int side = -1; side <= 1; side += 2)
  {
    for (int i = 0; i < 9; ++i)
    {
      vtkNew<vtkCylinderSource> column;
      column->SetCenter(3.2 * side, 3.0, -12.0 + 3.0 * i);
      column->SetRadius(0.45);
      column->SetHeight(6.0);
      column->SetResolution(24);
      AddPolyData(renderer, column->GetOutputPort(), 0.85, 0.82, 0.76);
    }
    const double architrave[6] = { 3.2 * side - 0.6, 3.2 * side + 0.6, 6.0, 6.6, -13.0, 13.0 };
    AddBox(renderer, architrave, 0.8, 0.77, 0.7);
  }
  for (int i = 0; i < 13; ++i)
  {
    const double z = -12.5 + 2.0 * i;
    const double beam[6] = { -4.2, 4.2, 6.6, 7.0, z, z + 1.1 };
    AddBox(renderer, beam, 0.75, 0.72, 0.66);
  }
  SetView(d, { 0.0, 2.0, 16.0 }, { 0.0, 3.2, -4.0 }, { -0.45, -0.85, 0.27 }, 50.0);
  AddSceneLight(renderer, d);
  return true;
}

// Thin prisms (six-sided) from a to b: trunks and branches of the forest.
void AddStick(vtkPoints* points, vtkCellArray* polys, const double a[3], const double b[3], double radius)
{
  double axis[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double length = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  for (double& v : axis)
  {
    v /= length;
  }
  // Two unit vectors perpendicular to the axis.
  double u[3] = { std::abs(axis[0]) < 0.9 ? 1.0 : 0.0, std::abs(axis[0]) < 0.9 ? 0.0 : 1.0, 0.0 };
  double dotUA = u[0] * axis[0] + u[1] * axis[1] + u[2] * axis[2];
  for (int i = 0; i < 3; ++i)
  {
    u[i] -= dotUA * axis[i];
  }
  const double nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& v : u)
  {
    v /= nu;
  }
  const double w[3] = { axis[1] * u[2] - axis[2] * u[1], axis[2] * u[0] - axis[0] * u[2],
    axis[0] * u[1] - axis[1] * u[0] };
  const vtkIdType base = points->GetNumberOfPoints();
  for (int end = 0; end < 2; ++end)
  {
    const double* c = end ? b : a;
    const double rr = end ? 0.6 * radius : radius; // tapering
    for (int k = 0; k < 6; ++k)
    {
      const double phi = k * 3.14159265358979 / 3.0;
      points->InsertNextPoint(c[0] + rr * (std::cos(phi) * u[0] + std::sin(phi) * w[0]),
        c[1] + rr * (std::cos(phi) * u[1] + std::sin(phi) * w[1]),
        c[2] + rr * (std::cos(phi) * u[2] + std::sin(phi) * w[2]));
    }
  }
  for (int k = 0; k < 6; ++k)
  {
    const vtkIdType quad[4] = { base + k, base + (k + 1) % 6, base + 6 + (k + 1) % 6, base + 6 + k };
    polys->InsertNextCell(4, quad);
  }
  const vtkIdType cap[6] = { base + 6, base + 7, base + 8, base + 9, base + 10, base + 11 };
  polys->InsertNextCell(6, cap);
}

// Thousands of thin occluders: the high-depth-complexity case (Sec. 7, San Miguel).
bool BuildForest(vtkRenderer* renderer, SceneDefaults& d, int trees)
{
  AddGround(renderer, 40.0, 0.0);
  std::mt19937 rng(2014);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  const double half = 6.0 + 0.3 * std::sqrt(double(trees)); // constant density
  for (int t = 0; t < trees; ++t)
  {
    const double x = -half + 2 * half * unit(rng), z = -half + 2 * half * unit(rng);
    const double height = 4.0 + 4.0 * unit(rng);
    const double foot[3] = { x, -0.1, z }, top[3] = { x + 0.3 * (unit(rng) - 0.5), height, z };
    AddStick(points, polys, foot, top, 0.06 + 0.06 * unit(rng));
    for (int b = 0; b < 3; ++b) // a few branches reaching out from the upper trunk
    {
      const double y = height * (0.5 + 0.45 * unit(rng)), angle = 6.2831853 * unit(rng);
      const double reach = 0.6 + 0.9 * unit(rng);
      const double from[3] = { x, y, z };
      const double to[3] = { x + reach * std::cos(angle), y + 0.5 * reach, z + reach * std::sin(angle) };
      AddStick(points, polys, from, to, 0.03);
    }
  }
  vtkNew<vtkPolyData> sticks;
  sticks->SetPoints(points);
  sticks->SetPolys(polys);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(sticks);
  normals->SetFeatureAngle(70.0);
  AddPolyData(renderer, normals->GetOutputPort(), 0.45, 0.34, 0.24);

  SetView(d, { 2.0, 1.7, half + 9.0 }, { 0.0, 4.5, 0.0 }, { 0.35, -0.5, 0.79 }, 45.0);
  AddSceneLight(renderer, d);
  return true;
}
}

bool BuildVdbScene(const VdbSceneOptions& options, vtkRenderer* renderer, SceneDefaults& d, std::string& error)
{
  d = SceneDefaults();
#ifndef PSS_WITH_OPENVDB
  (void)renderer;
  error = "cannot read " + options.File + ": built without OpenVDB (PSS_WITH_OPENVDB off)";
  return false;
#else
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkOpenVDBReader> reader;
  reader->SetFileName(options.File.c_str());
  reader->UpdateInformation();
  if (reader->GetNumberOfGrids() == 0)
  {
    error = "cannot read " + options.File + " as an OpenVDB file (the reader's error says why)";
    return false;
  }
  std::string grids; // for messages: name (type, class) of each
  int chosen = -1;
  for (int i = 0; i < reader->GetNumberOfGrids(); ++i)
  {
    grids += std::string(grids.empty() ? "" : ", ") + reader->GetGridName(i) + " (" +
      reader->GetGridType(i) + ", " + reader->GetGridClass(i) + ")";
    if (options.Grid == reader->GetGridName(i))
    {
      chosen = i;
    }
  }
  if (options.Grid.empty())
  {
    chosen = reader->GetFirstScalarGrid();
    if (chosen < 0)
    {
      error = options.File + " has no float or double grid to draw; its grids: " + grids;
      return false;
    }
  }
  else if (chosen < 0 || !reader->IsGridReadable(chosen) || std::string(reader->GetGridType(chosen)).rfind("vec3", 0) == 0)
  {
    error = "--grid " + options.Grid + ": not a float or double grid of " + options.File + "; its grids: " + grids;
    return false;
  }
  const std::string name = reader->GetGridName(chosen);
  reader->GetGridSelection()->DisableAllArrays();
  reader->GetGridSelection()->EnableArray(name.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars || image->GetNumberOfPoints() == 0)
  {
    error = "cannot read grid '" + name + "' of " + options.File + " (the reader's error says why)";
    return false;
  }
  double range[2];
  scalars->GetRange(range);
  // The default iso: a level set's zero crossing, else a quarter of the way from the grid's
  // smallest to its largest value (a fog volume's 0 to its densest voxel).
  const bool levelSet = std::string(reader->GetGridClass(chosen)) == "level set";
  const double iso = std::isnan(options.Iso) ? (levelSet ? 0.0 : range[0] + 0.25 * (range[1] - range[0])) : options.Iso;
  if (!(iso > range[0] && iso < range[1]))
  {
    error = "--iso " + std::to_string(iso) + ": outside grid '" + name + "''s values [" +
      std::to_string(range[0]) + ", " + std::to_string(range[1]) + "]: nothing to draw";
    return false;
  }
  d.Description = "grid '" + name + "' of " + options.File + " at iso " + std::to_string(iso) +
    (options.Volume ? " (volume)" : " (isosurface)");

  // The grid drawn as its isosurface, or as a volume whose opacity ramps from 0 to Opacity
  // across the iso, reaching half of it there (over 10% of the range for a fog volume, two
  // voxels for a level set): its threshold caster at the pass's default is the isosurface.
  const double halfWidth = levelSet ? image->GetSpacing()[0] : 0.05 * (range[1] - range[0]);
  if (options.Volume)
  {
    vtkNew<vtkOpenGLGPUVolumeRayCastMapper> mapper;
    mapper->SetInputData(image);
    vtkNew<vtkPiecewiseFunction> opacity;
    // A level set is inside below its iso, a fog volume above.
    const double inside = levelSet ? -1 : 1;
    opacity->AddPoint(iso - inside * halfWidth, 0.0);
    opacity->AddPoint(iso + inside * halfWidth, options.Opacity);
    vtkNew<vtkColorTransferFunction> colour;
    colour->AddRGBPoint(range[0], 0.92, 0.92, 0.95);
    colour->AddRGBPoint(range[1], 0.92, 0.92, 0.95);
    vtkNew<vtkVolumeProperty> property;
    property->SetScalarOpacity(opacity);
    property->SetColor(colour);
    property->SetInterpolationTypeToLinear();
    property->ShadeOn();
    property->SetAmbient(0.35);
    property->SetScalarOpacityUnitDistance(image->GetSpacing()[0]);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    renderer->AddVolume(volume);
  }
  else
  {
    AddIsosurface(renderer, image, iso, { 0.92, 0.92, 0.95 });
  }

  double b[6];
  image->GetBounds(b);
  StageOverFloor(b, renderer, d, options.Stage);
  return true;
#endif
}

vtkSmartPointer<vtkImageData> SmokeField(const double b[6], int n)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetOrigin(b[0], b[2], b[4]);
  image->SetSpacing((b[1] - b[0]) / (n - 1), (b[3] - b[2]) / (n - 1), (b[5] - b[4]) / (n - 1));
  vtkNew<vtkFloatArray> values;
  values->SetName("smoke");
  values->SetNumberOfTuples(vtkIdType(n) * n * n);
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    const double w = 0.5 + 0.5 * std::sin(0.9 * p[0] + 0.4 * p[2]) * std::cos(0.7 * p[1] - 0.3 * p[2]);
    values->SetValue(i, float(w * w));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

vtkSmartPointer<vtkImageData> MakeDensityVolume(
  const std::string& name, const std::string& array, const double bounds[6], std::string& error)
{
  if (name == "smoke" || name.rfind("smoke:", 0) == 0)
  {
    const int n = name == "smoke" ? 64 : std::atoi(name.c_str() + 6);
    if (n < 2 || n > 512)
    {
      error = "smoke:N needs 2 <= N <= 512 points along each axis, got '" + name + "'";
      return nullptr;
    }
    return SmokeField(bounds, n);
  }
  const std::string file = name == "plume" ? DataDirectory() + "/plume.vdb" : name;
  const auto endsWith = [&](const char* tail) {
    const std::string t = tail;
    return file.size() >= t.size() && file.compare(file.size() - t.size(), t.size(), t) == 0;
  };
  vtkSmartPointer<vtkImageData> image;
  if (endsWith(".vti"))
  {
    vtkNew<vtkXMLImageDataReader> reader;
    if (!reader->CanReadFile(file.c_str()))
    {
      error = "cannot read " + file + " as a VTK image (.vti)";
      return nullptr;
    }
    reader->SetFileName(file.c_str());
    reader->Update();
    image = reader->GetOutput();
  }
  else if (endsWith(".vdb"))
  {
#ifndef PSS_WITH_OPENVDB
    error = file + ": this build reads no OpenVDB files (built without OpenVDB)";
    return nullptr;
#else
    vtkNew<vtkOpenVDBReader> reader;
    reader->SetFileName(file.c_str());
    reader->UpdateInformation();
    if (reader->GetNumberOfGrids() == 0)
    {
      error = "cannot read " + file + " as an OpenVDB file (the reader's error says why)";
      return nullptr;
    }
    int chosen = array.empty() ? reader->GetFirstScalarGrid() : -1;
    std::string grids;
    for (int i = 0; i < reader->GetNumberOfGrids(); ++i)
    {
      grids += std::string(grids.empty() ? "" : ", ") + reader->GetGridName(i);
      chosen = array == reader->GetGridName(i) ? i : chosen;
    }
    if (chosen < 0 || !reader->IsGridReadable(chosen) ||
      std::string(reader->GetGridType(chosen)).rfind("vec3", 0) == 0)
    {
      error = (array.empty() ? file + " has no float or double grid" : "'" + array + "' is not a float or double grid of " + file) +
        "; its grids: " + grids;
      return nullptr;
    }
    reader->GetGridSelection()->DisableAllArrays();
    reader->GetGridSelection()->EnableArray(reader->GetGridName(chosen));
    reader->Update();
    image = reader->GetOutput();
    if (image->GetNumberOfPoints() == 0)
    {
      error = "cannot read grid '" + std::string(reader->GetGridName(chosen)) + "' of " + file;
      return nullptr;
    }
    return image;
#endif
  }
  else
  {
    error = file + ": a density volume is a .vti or .vdb file, plume or smoke[:N]";
    return nullptr;
  }
  vtkPointData* points = image->GetPointData();
  vtkDataArray* values = array.empty() ? points->GetScalars() : points->GetArray(array.c_str());
  if (!values)
  {
    std::string arrays;
    for (int i = 0; i < points->GetNumberOfArrays(); ++i)
    {
      arrays += std::string(arrays.empty() ? "" : ", ") + (points->GetArrayName(i) ? points->GetArrayName(i) : "(unnamed)");
    }
    error = file + (array.empty() ? " has no active point scalars" : " has no point array '" + array + "'") +
      "; its point arrays: " + (arrays.empty() ? "none" : arrays);
    return nullptr;
  }
  points->SetActiveScalars(values->GetName());
  return image;
}

void StageOverFloor(const double b[6], vtkRenderer* renderer, SceneDefaults& d, const Staging& staging)
{
  // The staging is written for +y up and turned onto the data's up: the rotation taking +y to
  // it (the identity for +y, so the built-in convention is unchanged).
  const glm::dvec3 up = glm::normalize(glm::dvec3(staging.Up[0], staging.Up[1], staging.Up[2]));
  const glm::dmat3 turn = glm::mat3_cast(glm::rotation(glm::dvec3(0, 1, 0), up));
  const glm::dvec3 c(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
  const double size = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
    (b[5] - b[4]) * (b[5] - b[4]));
  // The data's lowest point along up: the smallest projection of the box's corners.
  double lowest = std::numeric_limits<double>::infinity();
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::dvec3 p(b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + ((corner >> 2) & 1)]);
    lowest = std::min(lowest, glm::dot(p, up));
  }
  // In the turned frame: the light comes from behind and above, so the shafts through the
  // data's gaps fan out towards the camera; the floor ends before the horizon, so they stand
  // against the dark background.
  const auto at = [&](double x, double y, double z) { return c + turn * (size * glm::dvec3(x, y, z)); };
  const glm::dvec3 eye = at(0.3, 0.08, 1.5), focal = at(0.0, -0.02, 0.0);
  const glm::dvec3 light = turn * glm::dvec3(-0.25, -0.35, 0.9);
  SetView(d, { eye.x, eye.y, eye.z }, { focal.x, focal.y, focal.z }, { light.x, light.y, light.z }, 40.0);
  std::copy(glm::value_ptr(up), glm::value_ptr(up) + 3, d.CameraViewUp);
  std::copy(glm::value_ptr(up), glm::value_ptr(up) + 3, d.StagedUp);
  d.StagedFloorHeight = lowest - 0.02 * size;
  d.StagedFloor = nullptr;
  if (staging.Floor)
  {
    // A square of half-size `size` under the box's centre, its sides along the turned x and z.
    const glm::dvec3 centre = c + (d.StagedFloorHeight - glm::dot(c, up)) * up;
    const glm::dvec3 ex = turn * glm::dvec3(size, 0, 0), ez = turn * glm::dvec3(0, 0, size);
    d.StagedFloor = AddFloor(renderer, centre - ex - ez, centre + ex - ez, centre - ex + ez);
  }
  renderer->AutomaticLightCreationOff();
  AddSceneLight(renderer, d);
}

bool FloorBlocksLight(const SceneDefaults& d, vtkLight* light)
{
  if (!d.StagedFloor || !light)
  {
    return false;
  }
  const glm::dvec3 up(d.StagedUp[0], d.StagedUp[1], d.StagedUp[2]);
  const double* p = light->GetPosition();
  const double* f = light->GetFocalPoint();
  if (light->GetPositional())
  {
    return glm::dot(glm::dvec3(p[0], p[1], p[2]), up) <= d.StagedFloorHeight;
  }
  // A directional light travels from its position towards its focal point.
  return glm::dot(glm::dvec3(f[0] - p[0], f[1] - p[1], f[2] - p[2]), up) >= 0.0;
}

std::vector<std::string> SceneNames()
{
  return { "scaffold", "spheres", "colonnade", "forest", "plume" };
}

std::string DataDirectory()
{
  const char* env = std::getenv("PSS_DATA_DIR");
  return env && *env ? std::string(env) : std::string(PSS_DATA_DIR);
}

void ApplyCamera(const SceneDefaults& d, vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(d.CameraPosition);
  camera->SetFocalPoint(d.CameraFocalPoint);
  camera->SetViewUp(d.CameraViewUp);
  camera->SetViewAngle(d.CameraViewAngle);
  renderer->ResetCameraClippingRange();
}

void ScaleScene(vtkRenderer* renderer, double k)
{
  vtkCollectionSimpleIterator it;
  renderer->GetViewProps()->InitTraversal(it);
  while (vtkProp* p = renderer->GetViewProps()->GetNextProp(it))
  {
    if (auto* p3 = vtkProp3D::SafeDownCast(p))
    {
      const double* at = p3->GetPosition();
      p3->SetPosition(k * at[0], k * at[1], k * at[2]);
      const double* scale = p3->GetScale();
      p3->SetScale(k * scale[0], k * scale[1], k * scale[2]);
    }
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  const double* position = camera->GetPosition();
  camera->SetPosition(k * position[0], k * position[1], k * position[2]);
  const double* focal = camera->GetFocalPoint();
  camera->SetFocalPoint(k * focal[0], k * focal[1], k * focal[2]);
  camera->SetParallelScale(k * camera->GetParallelScale());
  const double* range = camera->GetClippingRange();
  camera->SetClippingRange(k * range[0], k * range[1]);
}

bool BuildScene(const std::string& name, vtkRenderer* renderer, SceneDefaults& defaults,
  std::string& error)
{
  defaults = SceneDefaults();
  // Each scene brings its own light; VTK's automatic headlight would add a second one.
  renderer->AutomaticLightCreationOff();
  if (name == "scaffold")
  {
    return BuildScaffold(renderer, defaults, error);
  }
  if (name == "spheres")
  {
    return BuildSpheres(renderer, defaults);
  }
  if (name == "colonnade")
  {
    return BuildColonnade(renderer, defaults);
  }
  if (name == "forest" || name.rfind("forest:", 0) == 0)
  {
    const int trees = name == "forest" ? 2000 : std::atoi(name.c_str() + 7);
    if (trees < 1 || trees > 200000)
    {
      error = "forest:N needs 1 <= N <= 200000 trees, got '" + name + "'";
      return false;
    }
    return BuildForest(renderer, defaults, trees);
  }
  if (name == "plume")
  {
    VdbSceneOptions plume;
    plume.File = DataDirectory() + "/plume.vdb";
    return BuildVdbScene(plume, renderer, defaults, error);
  }
  error = "unknown scene '" + name + "' (built-in scenes:";
  for (const auto& n : SceneNames())
  {
    error += " " + n;
  }
  error += ")";
  return false;
}

} // namespace scenes
} // namespace pss
