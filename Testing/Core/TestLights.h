// Lights for the core tests.
#ifndef pss_TestLights_h
#define pss_TestLights_h

#include "SceneLight.h"

/// A point light at @p position with VTK's attenuation values (c0, c1, c2).
inline pss::SceneLight PointLight(const glm::dvec3& position, const glm::dvec3& attenuation)
{
  pss::SceneLight light;
  light.Type = pss::LightType::Point;
  light.Position = position;
  light.Attenuation = attenuation;
  return light;
}

#endif
