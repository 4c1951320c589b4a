// vtkScatteringGeometry: which light scatters, where it travels, and the camera frustum as the
// core sees it, checked against vtkCamera's own frustum planes.
#include "vtkScatteringGeometry.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkRenderer.h"

#include "pssTestCheck.h"

#include <cmath>
#include <cstdio>

using pss::test::Check;

int main()
{
  // Light selection: the first switched-on light that is no headlight or camera light.
  vtkNew<vtkRenderer> renderer;
  Check(vtkScatteringGeometry::FindScatteringLight(renderer) == nullptr, "no lights: nullptr");
  vtkNew<vtkLight> head, camera, off, scene, second;
  head->SetLightTypeToHeadlight();
  camera->SetLightTypeToCameraLight();
  off->SetLightTypeToSceneLight();
  off->SwitchOff();
  scene->SetLightTypeToSceneLight();
  second->SetLightTypeToSceneLight();
  for (vtkLight* l : { head.Get(), camera.Get(), off.Get(), scene.Get(), second.Get() })
  {
    renderer->AddLight(l);
  }
  Check(vtkScatteringGeometry::FindScatteringLight(renderer) == scene, "first scene light on");

  // Travel direction: Position -> FocalPoint, normalised.
  scene->SetPosition(0, 10, 0);
  scene->SetFocalPoint(0, 0, 0);
  double d[3] = { 7, 7, 7 };
  Check(vtkScatteringGeometry::GetLightTravelDirection(scene, d), "direction defined");
  Check(std::abs(d[0]) < 1e-12 && std::abs(d[1] + 1) < 1e-12 && std::abs(d[2]) < 1e-12,
    "direction is (0, -1, 0)");
  scene->SetFocalPoint(0, 10, 0);
  double untouched[3] = { 7, 7, 7 };
  Check(!vtkScatteringGeometry::GetLightTravelDirection(scene, untouched) && untouched[0] == 7,
    "coincident position and focal point: false, output untouched");

  // The frustum's corners lie on vtkCamera's frustum planes.
  vtkNew<vtkCamera> cam;
  cam->SetPosition(3, 4, 12);
  cam->SetFocalPoint(0, 1, 0);
  cam->SetViewUp(0.1, 1, 0);
  cam->SetViewAngle(35);
  cam->SetClippingRange(0.7, 40);
  // Perspective (vertical and horizontal view angle), an off-axis tile, and parallel.
  for (int kind = 0; kind < 4; ++kind)
  {
    cam->SetUseHorizontalViewAngle(kind == 1);
    cam->SetWindowCenter(kind == 2 ? 0.6 : 0.0, kind == 2 ? -0.4 : 0.0);
    cam->SetParallelProjection(kind == 3);
    cam->SetParallelScale(4.5);
    const double aspect = 1.6;
    const pss::CameraFrustum f = vtkScatteringGeometry::GetCameraFrustum(cam, aspect);
    Check(f.Parallel == (kind == 3), "the projection is the camera's");
    double planes[24];
    cam->GetFrustumPlanes(aspect, planes);
    double worst = 0.0;
    for (const glm::dvec3& p : f.CornerPoints(f.Near, f.Far))
    {
      const double dist = glm::length(p - f.Eye);
      // Each corner lies on three of the six planes (left/right, bottom/top, near/far).
      int onPlanes = 0;
      for (int i = 0; i < 6; ++i)
      {
        const double* q = planes + 4 * i;
        const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
        const double distance = (q[0] * p.x + q[1] * p.y + q[2] * p.z + q[3]) / n;
        worst = std::max(worst, -distance); // never outside
        onPlanes += std::abs(distance) < 1e-6 * dist;
      }
      Check(onPlanes == 3, "corner on three frustum planes");
    }
    Check(worst < 1e-6 * f.Far, "corners inside all frustum planes");
  }

  std::printf("%s\n", pss::test::Failures() ? "TestScatteringGeometry failed" : "TestScatteringGeometry passed");
  return pss::test::Failures() ? 1 : 0;
}
