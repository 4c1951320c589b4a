// Volumes the core's tests share: a smooth density on a coarse grid.
#ifndef pssTestVolumes_h
#define pssTestVolumes_h

#include "VolumeTransmittance.h"

#include <cmath>

namespace pss
{
namespace test
{
/// A Gaussian blob of peak extinction 3 on a 17^3 grid of spacing 0.25 over [-2, 2]^3.
inline ExtinctionGrid GaussianBlob()
{
  ExtinctionGrid grid;
  grid.Dimensions = glm::ivec3(17);
  grid.Spacing = glm::dvec3(0.25);
  grid.Origin = glm::dvec3(-2.0);
  grid.Sigma.resize(17 * 17 * 17);
  for (int z = 0; z < 17; ++z)
    for (int y = 0; y < 17; ++y)
      for (int x = 0; x < 17; ++x)
      {
        const glm::dvec3 p = grid.Origin + glm::dvec3(x, y, z) * 0.25;
        grid.Sigma[(size_t(z) * 17 + y) * 17 + x] = 3.0 * std::exp(-glm::dot(p, p));
      }
  return grid;
}
} // namespace test
} // namespace pss

#endif
