#include "pssScenes.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkStructuredPointsReader.h"

#include <cstdlib>
#include <fstream>

namespace pss
{
namespace scenes
{
namespace
{
void AddGround(vtkRenderer* renderer, double halfSize, double height)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-halfSize, height, -halfSize);
  plane->SetPoint1(halfSize, height, -halfSize);
  plane->SetPoint2(-halfSize, height, halfSize);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.55, 0.52, 0.48);
  renderer->AddActor(actor);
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
  vtkNew<vtkFlyingEdges3D> surface;
  surface->SetInputConnection(reader->GetOutputPort());
  surface->SetValue(0, 0.0);
  surface->ComputeNormalsOn();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(surface->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.93, 0.87, 0.74);
  actor->GetProperty()->SetSpecular(0.2);
  actor->GetProperty()->SetAmbient(0.25); // faces turned from the light stay readable
  renderer->AddActor(actor);
  AddGround(renderer, 12.0, 0.0);

  const double eye[3] = { 7.5, 3.0, 8.5 }, focal[3] = { 0.0, 1.6, 0.0 };
  const double light[3] = { 0.35, -0.80, -0.49 };
  std::copy(eye, eye + 3, d.CameraPosition);
  std::copy(focal, focal + 3, d.CameraFocalPoint);
  std::copy(light, light + 3, d.LightDirection);
  d.CameraViewAngle = 40.0;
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
  const double eye[3] = { 0.0, 4.0, 11.0 }, focal[3] = { 0.0, 1.0, 0.0 };
  const double light[3] = { -0.3, -0.85, -0.43 };
  std::copy(eye, eye + 3, d.CameraPosition);
  std::copy(focal, focal + 3, d.CameraFocalPoint);
  std::copy(light, light + 3, d.LightDirection);
  d.CameraViewAngle = 40.0;
  AddSceneLight(renderer, d);
  return true;
}
}

std::vector<std::string> SceneNames()
{
  return { "scaffold", "spheres" };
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
