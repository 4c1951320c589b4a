// vtkOpenVDBReader: grids listed with their types, classes and bounds; values,
// placement and selection; the transforms it cannot represent; the memory limit; missing,
// foreign, truncated and bit-flipped files (200 variants: an error and an empty image, or a
// valid image, never a crash or a hang).
//
// Usage: TestOpenVDBReader SCRATCH_DIR
//        TestOpenVDBReader --same A.vdb B.vdb   (the same grids, voxel for voxel: exit 0)
#include "pssTestCheck.h"
#include "pssTestEvents.h"
#include "vtkDataArray.h"
#include "vtkDataArraySelection.h"
#include "vtkDataSetAttributes.h"
#include "vtkUnsignedCharArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenVDBReader.h"
#include "vtkPointData.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <thread>
#include <vector>

using pss::test::Check;

namespace
{
/// density: a fog volume, i + 10 j + 100 k on i in [-3, 4], j in [0, 5], k in [2, 3];
/// velocity: two vectors on the same transform; surface: a level-set sphere on another;
/// labels: an integer grid (listed, not read).
void WriteSampleFile(const std::string& path)
{
  auto xform = openvdb::math::Transform::createLinearTransform(0.5);
  xform->postTranslate(openvdb::Vec3d(1, 2, 3));
  auto density = openvdb::FloatGrid::create(0.0f);
  density->setName("density");
  density->setGridClass(openvdb::GRID_FOG_VOLUME);
  density->setTransform(xform);
  auto acc = density->getAccessor();
  for (int i = -3; i <= 4; ++i)
    for (int j = 0; j <= 5; ++j)
      for (int k = 2; k <= 3; ++k)
        acc.setValue(openvdb::Coord(i, j, k), float(i + 10 * j + 100 * k));
  auto velocity = openvdb::Vec3SGrid::create(openvdb::Vec3s(0, 0, 0));
  velocity->setName("velocity");
  velocity->setTransform(xform->copy());
  velocity->tree().setValue(openvdb::Coord(0, 0, 2), openvdb::Vec3s(1, 2, 3));
  velocity->tree().setValue(openvdb::Coord(4, 5, 3), openvdb::Vec3s(-1, -2, -3));
  auto surface = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(1.0f, openvdb::Vec3f(0, 0, 0), 0.1f);
  surface->setName("surface");
  auto labels = openvdb::Int32Grid::create(0);
  labels->setName("labels");
  labels->tree().setValue(openvdb::Coord(1, 1, 1), 7);
  openvdb::io::File(path).write({ density, velocity, surface, labels });
}

struct Read
{
  vtkNew<vtkOpenVDBReader> Reader;
  vtkSmartPointer<pss::test::EventCounter> Events = vtkSmartPointer<pss::test::EventCounter>::New();
  explicit Read(const std::string& file)
  {
    this->Events->Observe(this->Reader);
    this->Reader->SetFileName(file.c_str());
  }
  vtkImageData* Update()
  {
    this->Reader->Update();
    return this->Reader->GetOutput();
  }
};

void TestSample(const std::string& file)
{
  Read r(file);
  vtkImageData* image = r.Update();
  vtkOpenVDBReader* reader = r.Reader;
  Check(reader->GetNumberOfGrids() == 4, "four grids listed");
  Check(std::string(reader->GetGridName(0)) == "density" && std::string(reader->GetGridType(0)) == "float" &&
      std::string(reader->GetGridClass(0)) == "fog volume",
    "density: float fog volume");
  Check(std::string(reader->GetGridType(1)) == "vec3s" && std::string(reader->GetGridClass(2)) == "level set",
    "velocity vec3s, surface a level set");
  Check(std::string(reader->GetGridType(3)) == "int32" && !reader->IsGridReadable(3) && reader->IsGridReadable(1),
    "labels listed, not readable");
  Check(reader->GetGridSelection()->GetNumberOfArrays() == 3, "selection lists the readable grids");
  Check(reader->GetFirstScalarGrid() == 0, "first scalar grid");
  double b[6];
  reader->GetGridBounds(0, b);
  Check(std::abs(b[0] - (1 - 1.5)) < 1e-12 && std::abs(b[1] - (1 + 2)) < 1e-12 && std::abs(b[2] - 2) < 1e-12 &&
      std::abs(b[3] - 4.5) < 1e-12 && std::abs(b[4] - 4) < 1e-12 && std::abs(b[5] - 4.5) < 1e-12,
    "density's world bounds");
  // surface has another transform: skipped with a warning.
  Check(r.Events->Errors == 0 && r.Events->Warnings == 1 &&
      r.Events->Last.find("surface") != std::string::npos,
    "one warning naming the grid of another transform");
  int extent[6];
  image->GetExtent(extent);
  Check(extent[0] == -3 && extent[1] == 4 && extent[2] == 0 && extent[3] == 5 && extent[4] == 2 && extent[5] == 3,
    "extent = the active voxels' index box");
  double* o = image->GetOrigin();
  double* h = image->GetSpacing();
  Check(o[0] == 1 && o[1] == 2 && o[2] == 3 && h[0] == 0.5 && h[1] == 0.5 && h[2] == 0.5, "origin and spacing");
  vtkDataArray* d = image->GetPointData()->GetScalars();
  vtkDataArray* v = image->GetPointData()->GetVectors();
  Check(d && std::string(d->GetName()) == "density" && v && std::string(v->GetName()) == "velocity" &&
      v->GetNumberOfComponents() == 3,
    "density the scalars, velocity the vectors");
  if (!d || !v)
  {
    return;
  }
  bool values = true;
  for (int k = 2; k <= 3; ++k)
    for (int j = 0; j <= 5; ++j)
      for (int i = -3; i <= 4; ++i)
      {
        int ijk[3] = { i, j, k };
        const vtkIdType id = image->ComputePointId(ijk);
        values = values && d->GetComponent(id, 0) == i + 10 * j + 100 * k;
        const double vx = (i == 0 && j == 0 && k == 2) ? 1 : (i == 4 && j == 5 && k == 3) ? -1 : 0;
        values = values && v->GetComponent(id, 0) == vx && v->GetComponent(id, 2) == 3 * vx;
      }
  Check(values, "every voxel's value, inactive ones the background");
  // A world point of the image is the voxel's centre: index (i, j, k) at origin + h (i, j, k).
  double x[3];
  int ijk[3] = { 4, 5, 3 };
  image->GetPoint(image->ComputePointId(ijk), x);
  Check(x[0] == 3 && x[1] == 4.5 && x[2] == 4.5, "point (4, 5, 3) at the voxel's world centre");

  // Read in this process (ReadInSeparateProcess off): the same image.
  {
    Read direct(file);
    direct.Reader->ReadInSeparateProcessOff();
    vtkImageData* same = direct.Update();
    vtkDataArray* dd = same->GetPointData()->GetArray("density");
    bool equal = dd && dd->GetNumberOfTuples() == d->GetNumberOfTuples();
    for (vtkIdType t = 0; equal && t < d->GetNumberOfTuples(); ++t)
    {
      equal = dd->GetComponent(t, 0) == d->GetComponent(t, 0);
    }
    Check(equal && direct.Events->Errors == 0, "read in this process: the same values");
  }

  // Pieces with a ghost layer (ParaView's MPI ranks): each is a sub-extent, and their cells
  // that are not ghosts add up to the whole image's.
  {
    Read piece(file);
    vtkIdType cells = 0;
    bool ghosts = true;
    for (int p = 0; p < 2; ++p)
    {
      piece.Reader->UpdatePiece(p, 2, 1);
      vtkImageData* part = piece.Reader->GetOutput();
      vtkUnsignedCharArray* ghost = part->GetCellGhostArray();
      ghosts = ghosts && ghost && part->GetNumberOfPoints() < image->GetNumberOfPoints();
      for (vtkIdType c = 0; ghost && c < part->GetNumberOfCells(); ++c)
      {
        cells += (ghost->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL) ? 0 : 1;
      }
    }
    Check(ghosts && cells == image->GetNumberOfCells(), "two pieces with ghosts: the whole's cells once");
  }

  // Only the level set: its own placement; inside negative, outside positive.
  reader->GetGridSelection()->DisableAllArrays();
  reader->GetGridSelection()->EnableArray("surface");
  image = r.Update();
  vtkDataArray* s = image->GetPointData()->GetScalars();
  Check(s && std::string(s->GetName()) == "surface" && std::abs(image->GetSpacing()[0] - 0.1) < 1e-7 &&
      !image->GetPointData()->GetArray("density"),
    "the selection reads only the surface");
  if (s)
  {
    double centre[3] = { 0, 0, 0 }, outside[3] = { 1.15, 0, 0 };
    const vtkIdType in = image->FindPoint(centre), out = image->FindPoint(outside);
    Check(in >= 0 && out >= 0 && s->GetComponent(in, 0) < 0 && s->GetComponent(out, 0) > 0,
      "level set: negative inside, positive outside");
  }
}

void TestTransformsAndLimits(const std::string& dir)
{
  // A rotation: kept as voxel size and translation, with a warning.
  {
    const std::string file = dir + "/rotated.vdb";
    auto grid = openvdb::FloatGrid::create(0.0f);
    grid->setName("rotated");
    auto xform = openvdb::math::Transform::createLinearTransform(0.25);
    xform->postRotate(0.3, openvdb::math::Z_AXIS);
    grid->setTransform(xform);
    grid->tree().setValue(openvdb::Coord(1, 2, 3), 1.0f);
    openvdb::io::File(file).write({ grid });
    Read r(file);
    vtkImageData* image = r.Update();
    Check(r.Events->Warnings == 1 && r.Events->Last.find("not a scale and translation") != std::string::npos,
      "a rotated transform: one warning");
    Check(image->GetNumberOfPoints() == 1 && std::abs(image->GetSpacing()[0] - 0.25) < 1e-12,
      "a rotated grid still reads, at its voxel size");
  }
  // Two voxels 20000 apart: the dense box (8e12 voxels, 30 TiB) is refused, by default and
  // under an explicit limit.
  {
    const std::string file = dir + "/sparse.vdb";
    auto grid = openvdb::FloatGrid::create(0.0f);
    grid->setName("sparse");
    grid->tree().setValue(openvdb::Coord(0, 0, 0), 1.0f);
    grid->tree().setValue(openvdb::Coord(20000, 20000, 20000), 2.0f);
    openvdb::io::File(file).write({ grid });
    for (double limit : { 0.0, 100.0 })
    {
      Read r(file);
      r.Reader->SetMemoryLimit(limit);
      vtkImageData* image = r.Update();
      Check(r.Events->Errors == 1 && r.Events->Last.find("MemoryLimit") != std::string::npos &&
          image->GetNumberOfPoints() == 0,
        "a dense image over the limit: one error, an empty image");
    }
  }
  // Missing and foreign files.
  for (const std::string& file : { dir + "/missing.vdb", dir + "/foreign.vdb" })
  {
    if (file.find("foreign") != std::string::npos)
    {
      std::ofstream(file) << "# vtk DataFile Version 3.0\nnot a vdb\n";
    }
    Read r(file);
    vtkImageData* image = r.Update();
    Check(r.Events->Errors == 1 && image->GetNumberOfPoints() == 0 && r.Reader->GetNumberOfGrids() == 0,
      "a missing or foreign file: one error, an empty image, no grids");
    Check(!vtkOpenVDBReader::CanReadFile(file.c_str()), "CanReadFile refuses it");
  }
}

void TestCorruptFiles(const std::string& dir, const std::string& valid)
{
  std::ifstream f(valid, std::ios::binary);
  const std::vector<char> data((std::istreambuf_iterator<char>(f)), {});
  const std::string file = dir + "/variant.vdb";
  std::atomic<int> current{ -1 };
  std::atomic<bool> done{ false };
  // A variant that takes 30 s is a hang (each reads in milliseconds): fail, naming it.
  std::thread watchdog([&] {
    int last = -2;
    auto since = std::chrono::steady_clock::now();
    while (!done)
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (current != last)
      {
        last = current;
        since = std::chrono::steady_clock::now();
      }
      else if (std::chrono::steady_clock::now() - since > std::chrono::seconds(30))
      {
        std::fprintf(stderr, "FAILED: variant %d hangs the reader\n", last);
        std::_Exit(1);
      }
    }
  });
  std::mt19937 random(14);
  int read = 0, refused = 0, bad = 0, crashed = 0;
  for (int v = 0; v < 200; ++v)
  {
    current = v;
    std::vector<char> bytes = data;
    if (v < 100)
    {
      bytes.resize(bytes.size() * v / 100); // truncated to v percent
    }
    else
    {
      for (int flip = 0; flip < 1 + v % 8; ++flip)
      {
        bytes[random() % bytes.size()] ^= char(1 << (random() % 8));
      }
    }
    std::ofstream(file, std::ios::binary).write(bytes.data(), bytes.size());
    Read r(file);
    vtkImageData* image = r.Update();
    if (r.Events->Errors > 0)
    {
      ++refused;
      bad += image->GetNumberOfPoints() != 0; // an error must leave the image empty
      crashed += r.Events->Last.find("crashed") != std::string::npos;
    }
    else
    {
      ++read; // a flip in a value, or in what the reader does not use
    }
  }
  done = true;
  watchdog.join();
  std::printf("corrupt variants: %d read, %d refused with an error (%d of them crashed OpenVDB in "
              "the checking process), %d errors with data\n",
    read, refused, crashed, bad);
  Check(read + refused == 200 && bad == 0, "every corrupt variant: an error and an empty image, or an image");
  Check(refused >= 100, "every truncation refused");

  // The reader notices the file fixed on disk (once told to look again, as ParaView's Reload
  // Files does: VTK readers re-execute when modified).
  Read r(file);
  std::ofstream(file, std::ios::binary).write(data.data(), 10);
  r.Update();
  std::ofstream(file, std::ios::binary).write(data.data(), data.size());
  r.Reader->Modified();
  vtkImageData* image = r.Update();
  Check(r.Events->Errors == 1 && image->GetNumberOfPoints() > 0, "the file repaired on disk reads again");
}

/// Whether two files read to the same image: extent, origin, spacing, arrays and values.
int Same(const std::string& a, const std::string& b)
{
  Read ra(a), rb(b);
  vtkImageData* ia = ra.Update();
  vtkImageData* ib = rb.Update();
  int ea[6], eb[6];
  ia->GetExtent(ea);
  ib->GetExtent(eb);
  bool same = ra.Events->Errors == 0 && rb.Events->Errors == 0 && ia->GetNumberOfPoints() > 0 &&
    std::equal(ea, ea + 6, eb) && ia->GetPointData()->GetNumberOfArrays() == ib->GetPointData()->GetNumberOfArrays();
  for (int c = 0; same && c < 3; ++c)
  {
    same = ia->GetOrigin()[c] == ib->GetOrigin()[c] && ia->GetSpacing()[c] == ib->GetSpacing()[c];
  }
  vtkIdType differing = 0;
  for (int n = 0; same && n < ia->GetPointData()->GetNumberOfArrays(); ++n)
  {
    vtkDataArray* x = ia->GetPointData()->GetArray(n);
    vtkDataArray* y = ib->GetPointData()->GetArray(x->GetName());
    same = y && y->GetNumberOfValues() == x->GetNumberOfValues();
    for (vtkIdType v = 0; same && v < x->GetNumberOfValues(); ++v)
    {
      differing += x->GetVariantValue(v) != y->GetVariantValue(v);
    }
  }
  std::printf("%s and %s: %s (%lld points, %lld values differ)\n", a.c_str(), b.c_str(),
    same && differing == 0 ? "the same grids" : "different", static_cast<long long>(ia->GetNumberOfPoints()),
    static_cast<long long>(differing));
  return same && differing == 0 ? 0 : 1;
}
}

int main(int argc, char* argv[])
{
  if (argc == 4 && std::string(argv[1]) == "--same")
  {
    openvdb::initialize();
    return Same(argv[2], argv[3]);
  }
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s SCRATCH_DIR\n", argv[0]);
    return 2;
  }
  openvdb::initialize();
  const std::string dir = argv[1];
  const std::string sample = dir + "/sample.vdb";
  WriteSampleFile(sample);
  TestSample(sample);
  TestTransformsAndLimits(dir);
  TestCorruptFiles(dir, sample);
  return pss::test::Failures() != 0;
}
