#include "vtkScatteringGeometry.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkRenderer.h"

#include <cmath>

vtkStandardNewMacro(vtkScatteringGeometry);

void vtkScatteringGeometry::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

vtkLight* vtkScatteringGeometry::FindScatteringLight(vtkRenderer* renderer)
{
  const std::vector<vtkLight*> lights = FindScatteringLights(renderer);
  return lights.empty() ? nullptr : lights[0];
}

std::vector<vtkLight*> vtkScatteringGeometry::FindScatteringLights(vtkRenderer* renderer)
{
  std::vector<vtkLight*> found;
  if (!renderer)
  {
    return found;
  }
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch() && !light->LightTypeIsHeadlight() && !light->LightTypeIsCameraLight())
    {
      found.push_back(light);
    }
  }
  return found;
}

std::string vtkScatteringGeometry::DescribeMissingLight(vtkRenderer* renderer)
{
  int on = 0, off = 0;
  vtkLightCollection* lights = renderer ? renderer->GetLights() : nullptr;
  vtkCollectionSimpleIterator it;
  if (lights)
  {
    lights->InitTraversal(it);
    while (vtkLight* light = lights->GetNextLight(it))
    {
      ++(light->GetSwitch() ? on : off);
    }
  }
  if (on == 0 && off == 0)
  {
    return "the renderer has no light: add a vtkLight (a scene light) to see shafts";
  }
  if (on == 0)
  {
    return "every light of the renderer is switched off: switch one on to see shafts";
  }
  return "the renderer's lights that are on are headlights or camera lights, which move with "
         "the camera and cast no visible shafts: add a scene light (vtkLight::"
         "SetLightTypeToSceneLight) to see shafts";
}

bool vtkScatteringGeometry::GetLightTravelDirection(vtkLight* light, double direction[3])
{
  if (!light)
  {
    return false;
  }
  double position[3], focal[3];
  light->GetTransformedPosition(position);
  light->GetTransformedFocalPoint(focal);
  double d[3] = { focal[0] - position[0], focal[1] - position[1], focal[2] - position[2] };
  const double length = vtkMath::Norm(d);
  if (!(length > 0.0))
  {
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    direction[i] = d[i] / length;
  }
  return true;
}

pss::SceneLight vtkScatteringGeometry::GetSceneLight(vtkLight* light)
{
  pss::SceneLight l;
  double position[3], direction[3];
  light->GetTransformedPosition(position);
  l.Position = glm::dvec3(position[0], position[1], position[2]);
  if (GetLightTravelDirection(light, direction))
  {
    l.Direction = glm::dvec3(direction[0], direction[1], direction[2]);
  }
  l.Type = !light->GetPositional() ? pss::LightType::Directional
    : light->GetConeAngle() <= 90.0 ? pss::LightType::Spot
                                    : pss::LightType::Point;
  l.ConeAngle = light->GetConeAngle();
  l.Exponent = light->GetExponent();
  const double* a = light->GetAttenuationValues();
  l.Attenuation = glm::dvec3(a[0], a[1], a[2]);
  const double* color = light->GetDiffuseColor();
  l.Irradiance = light->GetIntensity() * glm::dvec3(color[0], color[1], color[2]);
  return l;
}

pss::CameraFrustum vtkScatteringGeometry::GetCameraFrustum(vtkCamera* camera, double aspect)
{
  double eye[3], focal[3], up[3], range[2];
  camera->GetPosition(eye);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  camera->GetClippingRange(range);
  double viewAngle = camera->GetViewAngle();
  if (camera->GetUseHorizontalViewAngle() && aspect > 0.0)
  {
    const double halfWidth = std::tan(vtkMath::RadiansFromDegrees(0.5 * viewAngle));
    viewAngle = 2.0 * vtkMath::DegreesFromRadians(std::atan(halfWidth / aspect));
  }
  pss::CameraFrustum frustum = pss::CameraFrustum::LookAt(glm::dvec3(eye[0], eye[1], eye[2]),
    glm::dvec3(focal[0], focal[1], focal[2]), glm::dvec3(up[0], up[1], up[2]),
    viewAngle, aspect, range[0], range[1]);
  const double* center = camera->GetWindowCenter();
  frustum.WindowCenter = glm::dvec2(center[0], center[1]);
  frustum.Parallel = camera->GetParallelProjection() != 0;
  frustum.ParallelScale = camera->GetParallelScale();
  return frustum;
}

