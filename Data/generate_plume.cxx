// pss-generate-plume OUT.vdb: writes the project's sample volume, Data/plume.vdb, through
// OpenVDB's API. A procedural smoke plume: a column that rises from the ground, drifts with the
// wind and widens, its edge roughened by fractal value noise that grows with height until the
// top breaks into separate puffs, with gaps that let light through. One fog-volume grid,
// "density" (0 outside, at most 1), on 0.02-unit voxels over at most 2.2 x 2.5 x 2 units,
// stored as half floats. Deterministic: the same file on every machine (integer hashing, no
// library random numbers), checked by the test Data.PlumeGenerator.
#include <openvdb/openvdb.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace
{
double Hash(int x, int y, int z)
{
  // A 32-bit integer hash (a multiply-xorshift mix) to [0, 1).
  std::uint32_t h = std::uint32_t(x) * 0x8da6b343u ^ std::uint32_t(y) * 0xd8163841u ^ std::uint32_t(z) * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h / 4294967296.0;
}

double Smooth(double t)
{
  return t * t * (3 - 2 * t);
}

/// Value noise in [0, 1): hashed lattice values, interpolated with smoothstep weights.
double Noise(double x, double y, double z)
{
  const int ix = int(std::floor(x)), iy = int(std::floor(y)), iz = int(std::floor(z));
  const double fx = Smooth(x - ix), fy = Smooth(y - iy), fz = Smooth(z - iz);
  double v = 0;
  for (int c = 0; c < 8; ++c)
  {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    v += Hash(ix + dx, iy + dy, iz + dz) * (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz);
  }
  return v;
}

/// Four octaves of value noise, in [-1, 1].
double Fractal(double x, double y, double z)
{
  double sum = 0, amplitude = 1, norm = 0;
  for (int octave = 0; octave < 4; ++octave)
  {
    sum += amplitude * (2 * Noise(x, y, z) - 1);
    norm += amplitude;
    amplitude *= 0.5;
    x = 2.03 * x + 17.1;
    y = 2.03 * y + 5.7;
    z = 2.03 * z + 11.3;
  }
  return sum / norm;
}

double SmoothStep(double a, double b, double x)
{
  return Smooth(std::clamp((x - a) / (b - a), 0.0, 1.0));
}

/// The plume's density at world point (x, y, z); y is up, the ground at y = 0.
double Density(double x, double y, double z)
{
  const double height = 2.4, t = std::clamp(y / height, 0.0, 1.0);
  // The column's centre drifts downwind (+x) as it rises; its radius grows.
  const double cx = 0.12 * std::sin(2.1 * y) + 0.35 * t * t, cz = 0.1 * std::cos(1.7 * y);
  const double radius = 0.1 + 0.45 * std::pow(t, 0.9);
  // Up to t = 0.7 a column; above it the column rounds off into a cap that ends at t = 1.
  const double r = std::hypot(x - cx, z - cz) / radius;
  const double above = std::max(0.0, t - 0.7) / 0.3;
  const double d = std::sqrt(r * r + above * above);
  // Turbulence displaces the edge, more with height, and opens gaps in the cap: puffs.
  const double n = Fractal(4.0 * x, 4.0 * y - 1.3, 4.0 * z);
  const double gaps = Fractal(1.8 * x + 7.0, 1.8 * y, 1.8 * z - 3.0);
  const double core = 1 - d + (0.35 + 0.6 * t) * n;
  const double open = SmoothStep(-0.15, 0.15, gaps + 1.25 - 1.15 * t);
  const double fadeGround = SmoothStep(0.0, 0.04, t);
  return SmoothStep(0.0, 0.3, core) * open * fadeGround * (0.55 + 0.45 * (1 - t));
}
}

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: %s OUT.vdb\n", argv[0]);
    return 2;
  }
  openvdb::initialize();
  const double voxel = 0.02;
  auto grid = openvdb::FloatGrid::create(0.0f);
  grid->setName("density");
  grid->setGridClass(openvdb::GRID_FOG_VOLUME);
  grid->setTransform(openvdb::math::Transform::createLinearTransform(voxel));
  grid->setSaveFloatAsHalf(true);
  grid->insertMeta("description", openvdb::StringMetadata("procedural smoke plume (pss-generate-plume)"));
  auto accessor = grid->getAccessor();
  std::size_t active = 0;
  for (int i = -45; i <= 65; ++i)
  {
    for (int j = 0; j <= 125; ++j)
    {
      for (int k = -50; k <= 50; ++k)
      {
        const double value = Density(i * voxel, j * voxel, k * voxel);
        if (value > 0.005)
        {
          accessor.setValue(openvdb::Coord(i, j, k), float(value));
          ++active;
        }
      }
    }
  }
  grid->pruneGrid();
  openvdb::io::File file(argv[1]);
  file.write({ grid });
  file.close();
  std::printf("%s: grid 'density', %zu active voxels\n", argv[1], active);
  return 0;
}
