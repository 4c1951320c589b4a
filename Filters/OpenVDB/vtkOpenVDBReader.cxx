#include "vtkOpenVDBReader.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArraySelection.h"
#include "vtkDoubleArray.h"
#include "vtkExtentTranslator.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "pssOpenVDBStream.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

vtkStandardNewMacro(vtkOpenVDBReader);

namespace
{
// OpenVDB's magic number, the file's first 8 bytes (openvdb/io/io.h: OPENVDB_MAGIC).
constexpr std::int64_t VdbMagic = 0x56444220;

struct GridInfo
{
  openvdb::GridBase::Ptr Grid;
  std::string Name, Type, Class;
  openvdb::CoordBBox ActiveBox; ///< index space, inclusive
  double Bounds[6] = { 1, -1, 1, -1, 1, -1 };
  int Components = 0; ///< 1 or 3; 0 for types the reader does not convert
  bool Double = false; ///< double or Vec3d values (a vtkDoubleArray), else float
};

const char* ClassName(openvdb::GridClass c)
{
  switch (c)
  {
    case openvdb::GRID_LEVEL_SET:
      return "level set";
    case openvdb::GRID_FOG_VOLUME:
      return "fog volume";
    case openvdb::GRID_STAGGERED:
      return "staggered";
    default:
      return "unknown";
  }
}

int ComponentsOf(const openvdb::GridBase& grid)
{
  if (grid.isType<openvdb::FloatGrid>() || grid.isType<openvdb::DoubleGrid>())
  {
    return 1;
  }
  if (grid.isType<openvdb::Vec3SGrid>() || grid.isType<openvdb::Vec3DGrid>())
  {
    return 3;
  }
  return 0;
}

/// World bounds of the centres of an index box's corner voxels (any linear map); an empty box
/// gives an inverted one.
void WorldBounds(const openvdb::math::Transform& xform, const openvdb::CoordBBox& box, double b[6])
{
  for (int a = 0; a < 3; ++a)
  {
    b[2 * a] = box.empty() ? 1 : 1e300;
    b[2 * a + 1] = box.empty() ? -1 : -1e300;
  }
  for (int corner = 0; !box.empty() && corner < 8; ++corner)
  {
    const openvdb::Vec3d ijk((corner & 1 ? box.max() : box.min()).x(),
      (corner & 2 ? box.max() : box.min()).y(), (corner & 4 ? box.max() : box.min()).z());
    const openvdb::Vec3d p = xform.indexToWorld(ijk);
    for (int a = 0; a < 3; ++a)
    {
      b[2 * a] = std::min(b[2 * a], p[a]);
      b[2 * a + 1] = std::max(b[2 * a + 1], p[a]);
    }
  }
}

/// Copies @p grid's values over @p box into @p data (x fastest, as vtkImageData stores them).
template <typename GridT>
void CopyToImage(const openvdb::GridBase& base, const openvdb::CoordBBox& box, void* data)
{
  using ValueT = typename GridT::ValueType;
  const GridT& grid = static_cast<const GridT&>(base);
  openvdb::tools::Dense<ValueT, openvdb::tools::LayoutXYZ> dense(box, static_cast<ValueT*>(data));
  dense.fill(grid.background());
  openvdb::tools::copyToDense(grid, dense);
}

double PhysicalMemoryMiB()
{
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  return pages > 0 && size > 0 ? double(pages) * double(size) / (1024.0 * 1024.0) : 4096.0;
}
}

struct vtkOpenVDBReader::Internals
{
  vtkNew<vtkDataArraySelection> Selection;
  vtkNew<vtkCallbackCommand> SelectionObserver;

  // The file as last read, and what was read from it.
  std::string LoadedName;
  off_t LoadedSize = -1;
  time_t LoadedTime = 0;
  long LoadedTimeNs = 0;
  std::string LoadError; ///< non-empty: the last read failed with this message
  std::vector<GridInfo> Grids;

  // What RequestInformation decided to produce.
  std::vector<int> Chosen;
  openvdb::CoordBBox Box;
};

vtkOpenVDBReader::vtkOpenVDBReader()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
  openvdb::initialize(); // idempotent and thread-safe: registers the grid types
  this->Internal->SelectionObserver->SetClientData(this);
  this->Internal->SelectionObserver->SetCallback(
    [](vtkObject*, unsigned long, void* self, void*) { static_cast<vtkOpenVDBReader*>(self)->Modified(); });
  this->Internal->Selection->AddObserver(vtkCommand::ModifiedEvent, this->Internal->SelectionObserver);
}

vtkOpenVDBReader::~vtkOpenVDBReader()
{
  this->SetFileName(nullptr);
}

vtkDataArraySelection* vtkOpenVDBReader::GetGridSelection()
{
  return this->Internal->Selection;
}

int vtkOpenVDBReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return 0;
  }
  std::ifstream in(fileName, std::ios::binary);
  std::int64_t magic = 0;
  in.read(reinterpret_cast<char*>(&magic), sizeof(magic));
  return in && magic == VdbMagic ? 1 : 0;
}

namespace
{
std::string HelperPath()
{
  if (const char* env = std::getenv("PSS_OPENVDB_SANITIZE"))
  {
    return env;
  }
  // Installed beside this library (the build and the install put it there).
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&HelperPath), &info) && info.dli_fname)
  {
    std::string dir = info.dli_fname;
    dir = dir.find('/') == std::string::npos ? "." : dir.substr(0, dir.find_last_of('/'));
    const std::string path = dir + "/pss-openvdb-sanitize";
    if (access(path.c_str(), X_OK) == 0)
    {
      return path;
    }
  }
  return "";
}

/// A template for mkstemp in $TMPDIR (else /tmp).
std::vector<char> TempName(const char* stem)
{
  const char* dir = std::getenv("TMPDIR");
  const std::string name = std::string(dir && *dir ? dir : "/tmp") + "/" + stem + "-XXXXXX";
  return std::vector<char>(name.c_str(), name.c_str() + name.size() + 1);
}

const char* SignalName(int signal)
{
  switch (signal)
  {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGABRT:
      return "SIGABRT";
    case SIGBUS:
      return "SIGBUS";
    case SIGKILL:
      return "SIGKILL (out of memory?)";
    default:
      return "a signal";
  }
}

/**
 * Runs pss-openvdb-sanitize on @p in, writing OpenVDB's own copy of its grids to @p out,
 * within @p timeout seconds. Returns an error message, empty on success.
 */
std::string Sanitize(const std::string& helper, const std::string& in, const std::string& out, double timeout)
{
  std::vector<char> errName = TempName("pss-openvdb-err");
  const int errFd = mkstemp(errName.data());
  if (errFd < 0)
  {
    return std::string("cannot create a temporary file ") + errName.data() + " for the checking process";
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, errFd, 2);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  std::vector<char*> argv = { const_cast<char*>(helper.c_str()), const_cast<char*>(in.c_str()),
    const_cast<char*>(out.c_str()), nullptr };
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, helper.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  std::string error;
  if (spawned != 0)
  {
    error = "cannot run " + helper + " (" + std::strerror(spawned) + ")";
  }
  else
  {
    int status = 0;
    const auto start = std::chrono::steady_clock::now();
    while (waitpid(pid, &status, WNOHANG) == 0)
    {
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout)
      {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        error = "OpenVDB did not finish reading the file in " + std::to_string(int(timeout)) +
          " s (some corrupt files loop it)";
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (error.empty() && WIFSIGNALED(status))
    {
      error = std::string("OpenVDB crashed reading the file (") + SignalName(WTERMSIG(status)) +
        " in the checking process): the file is corrupt";
    }
    else if (error.empty() && WIFEXITED(status) && WEXITSTATUS(status) != 0)
    {
      std::ifstream messages(errName.data());
      std::getline(messages, error);
      if (error.empty())
      {
        error = "the checking process failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
      }
    }
  }
  close(errFd);
  unlink(errName.data());
  return error;
}

/// Reads every grid of @p fileName into @p grids; returns an error message, empty on success.
std::string ReadGrids(const std::string& fileName, double memoryLimitMiB, bool separateProcess,
  std::vector<GridInfo>& grids, vtkOpenVDBReader* self)
{
  grids.clear();
  if (!vtkOpenVDBReader::CanReadFile(fileName.c_str()))
  {
    std::ifstream probe(fileName, std::ios::binary);
    return probe ? "not an OpenVDB file (no VDB magic number at its start)"
                 : "cannot open the file (missing or unreadable)";
  }
  struct stat st;
  if (stat(fileName.c_str(), &st) == 0 && double(st.st_size) / (1024.0 * 1024.0) > memoryLimitMiB)
  {
    return "the file (" + std::to_string(st.st_size / (1024 * 1024)) +
      " MiB) is larger than MemoryLimit (" + std::to_string(int64_t(memoryLimitMiB)) +
      " MiB): its sparse grids alone would not fit";
  }
  std::string source = fileName, copy;
  if (separateProcess)
  {
    const std::string helper = HelperPath();
    if (helper.empty())
    {
      vtkWarningWithObjectMacro(self, "pss-openvdb-sanitize not found beside the reader's "
                                      "library (set PSS_OPENVDB_SANITIZE): reading in this "
                                      "process, where a corrupt file can crash it");
    }
    else
    {
      std::vector<char> name = TempName("pss-openvdb-copy");
      const int fd = mkstemp(name.data());
      if (fd < 0)
      {
        return std::string("cannot create a temporary file ") + name.data() + " for the checked copy";
      }
      close(fd);
      copy = name.data();
      // A minute, and ten seconds more per 100 MiB of file.
      const double timeout = 60.0 + 10.0 * double(st.st_size) / (100.0 * 1024 * 1024);
      const std::string error = Sanitize(helper, fileName, copy, timeout);
      if (!error.empty())
      {
        unlink(copy.c_str());
        return error;
      }
      source = copy;
    }
  }
  openvdb::GridPtrVecPtr read;
  const std::string error = pss::openvdbio::ReadGrids(source, read);
  if (!copy.empty())
  {
    unlink(copy.c_str());
  }
  if (!error.empty())
  {
    return error;
  }
  std::set<std::string> names;
  for (const openvdb::GridBase::Ptr& grid : *read)
  {
    if (!grid)
    {
      continue;
    }
    GridInfo info;
    info.Grid = grid;
    // Selection is by name: give nameless and repeated grids names of their own.
    std::string name = grid->getName().empty() ? "grid" + std::to_string(grids.size()) : grid->getName();
    for (int k = 1; names.count(name); ++k)
    {
      name = grid->getName() + "[" + std::to_string(k) + "]";
    }
    names.insert(name);
    info.Name = name;
    info.Type = grid->valueType();
    info.Class = ClassName(grid->getGridClass());
    info.Components = ComponentsOf(*grid);
    info.Double = grid->isType<openvdb::DoubleGrid>() || grid->isType<openvdb::Vec3DGrid>();
    info.ActiveBox = grid->evalActiveVoxelBoundingBox();
    WorldBounds(grid->transform(), info.ActiveBox, info.Bounds);
    grids.push_back(std::move(info));
  }
  return "";
}

/// Whether @p xform maps index to world by a positive scale and translation per axis.
bool IsAxisAligned(const openvdb::math::Transform& xform)
{
  if (!xform.isLinear())
  {
    return false;
  }
  const openvdb::Mat4d m = xform.baseMap()->getAffineMap()->getMat4();
  double largest = 0;
  for (int i = 0; i < 3; ++i)
  {
    largest = std::max(largest, std::abs(m(i, i)));
  }
  for (int i = 0; i < 3; ++i)
  {
    if (!(m(i, i) > 0))
    {
      return false;
    }
    for (int j = 0; j < 3; ++j)
    {
      if (i != j && std::abs(m(i, j)) > 1e-9 * largest)
      {
        return false;
      }
    }
  }
  return true;
}
}

int vtkOpenVDBReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int empty[6] = { 0, -1, 0, -1, 0, -1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), empty, 6);
  in.Chosen.clear();
  in.Box = openvdb::CoordBBox();

  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no FileName set");
    return 1;
  }
  const double limit = this->GetEffectiveMemoryLimit();

  // Read the file when it is new or changed on disk (a failed read is not retried until then,
  // but reported on every update).
  struct stat st;
  const bool exists = stat(this->FileName, &st) == 0;
  const bool same = exists && in.LoadedName == this->FileName && in.LoadedSize == st.st_size &&
    in.LoadedTime == st.st_mtim.tv_sec && in.LoadedTimeNs == st.st_mtim.tv_nsec;
  if (!same)
  {
    in.LoadedName = this->FileName;
    in.LoadedSize = exists ? st.st_size : -1;
    in.LoadedTime = exists ? st.st_mtim.tv_sec : 0;
    in.LoadedTimeNs = exists ? st.st_mtim.tv_nsec : 0;
    in.LoadError = ReadGrids(this->FileName, limit, this->ReadInSeparateProcess != 0, in.Grids, this);
    if (in.LoadError.empty())
    {
      // The selection lists this file's convertible grids; known names keep their status.
      std::set<std::string> present;
      for (const GridInfo& g : in.Grids)
      {
        if (g.Components)
        {
          present.insert(g.Name);
          if (!in.Selection->ArrayExists(g.Name.c_str()))
          {
            in.Selection->AddArray(g.Name.c_str());
          }
        }
      }
      for (int i = in.Selection->GetNumberOfArrays() - 1; i >= 0; --i)
      {
        if (!present.count(in.Selection->GetArrayName(i)))
        {
          in.Selection->RemoveArrayByIndex(i);
        }
      }
    }
  }
  if (!in.LoadError.empty())
  {
    vtkErrorMacro("cannot read '" << this->FileName << "': " << in.LoadError);
    return 1;
  }

  // The selected grids that share the first one's transform.
  const openvdb::math::Transform* reference = nullptr;
  for (int i = 0; i < static_cast<int>(in.Grids.size()); ++i)
  {
    const GridInfo& g = in.Grids[i];
    if (!g.Components || !in.Selection->ArrayIsEnabled(g.Name.c_str()))
    {
      continue;
    }
    if (g.ActiveBox.empty())
    {
      vtkWarningMacro("grid '" << g.Name << "' of '" << this->FileName
                               << "' has no active voxels: skipped");
      continue;
    }
    if (reference && !(g.Grid->transform() == *reference))
    {
      vtkWarningMacro("grid '" << g.Name << "' has another transform than grid '"
                               << in.Grids[in.Chosen.front()].Name
                               << "' (voxel size or placement): skipped; read it alone by "
                                  "selecting only it");
      continue;
    }
    if (!reference)
    {
      reference = &g.Grid->transform();
    }
    in.Box.expand(g.ActiveBox); // CoordBBox() is empty: the first expand is the first box
    in.Chosen.push_back(i);
  }
  if (in.Chosen.empty())
  {
    vtkWarningMacro("'" << this->FileName << "': no selected float or vector grid with active "
                        << "voxels (" << in.Grids.size() << " grids in the file)");
    return 1;
  }

  double origin[3], spacing[3];
  const openvdb::Vec3d o = reference->indexToWorld(openvdb::Vec3d(0, 0, 0));
  const openvdb::Vec3d h = reference->voxelSize();
  for (int a = 0; a < 3; ++a)
  {
    origin[a] = o[a];
    spacing[a] = h[a];
  }
  if (!IsAxisAligned(*reference))
  {
    vtkWarningMacro("grid '" << in.Grids[in.Chosen.front()].Name << "' has a "
                             << reference->mapType()
                             << " transform, not a scale and translation along the axes: "
                                "vtkImageData keeps its voxel size and translation only");
  }
  int extent[6];
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = in.Box.min()[a];
    extent[2 * a + 1] = in.Box.max()[a];
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  const GridInfo& first = in.Grids[in.Chosen.front()];
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, first.Double ? VTK_DOUBLE : VTK_FLOAT, first.Components);
  return 1;
}

int vtkOpenVDBReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  output->Initialize();
  if (in.Chosen.empty())
  {
    return 1; // RequestInformation reported why
  }
  // The requested piece of the whole extent (a streaming consumer asks for less).
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  const openvdb::CoordBBox box(openvdb::Coord(extent[0], extent[2], extent[4]),
    openvdb::Coord(extent[1], extent[3], extent[5]));
  if (box.empty())
  {
    return 1;
  }
  const openvdb::Coord dim = box.dim();
  const double voxels = double(dim.x()) * dim.y() * dim.z(); // CoordBBox::volume can overflow
  double bytes = 0;
  for (int i : in.Chosen)
  {
    const GridInfo& g = in.Grids[i];
    bytes += voxels * g.Components * (g.Double ? 8 : 4);
  }
  const double limit = this->GetEffectiveMemoryLimit();
  if (bytes / (1024.0 * 1024.0) > limit)
  {
    vtkErrorMacro("'" << this->FileName << "': the selected grids need " << dim.x() << " x "
                      << dim.y() << " x " << dim.z() << " voxels, "
                      << int64_t(bytes / (1024.0 * 1024.0)) << " MiB as a dense image, above "
                      << "MemoryLimit (" << int64_t(limit) << " MiB). Select fewer grids, "
                      << "raise MemoryLimit, or request a smaller extent (vtkImageDataStreamer)");
    return 1;
  }

  output->SetExtent(extent);
  // Under MPI (ParaView's ranks) a piece comes with ghost layers: mark them, so that cells two
  // pieces share are drawn and counted once.
  if (outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS()) > 0)
  {
    vtkNew<vtkExtentTranslator> split;
    split->SetWholeExtent(outInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()));
    split->SetPiece(outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()));
    split->SetNumberOfPieces(outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
    split->SetGhostLevel(0);
    split->PieceToExtent();
    output->GenerateGhostArray(split->GetExtent());
  }
  try
  {
    bool haveScalars = false, haveVectors = false;
    for (size_t n = 0; n < in.Chosen.size(); ++n)
    {
      const GridInfo& g = in.Grids[in.Chosen[n]];
      const openvdb::GridBase& grid = *g.Grid;
      vtkSmartPointer<vtkDataArray> array;
      if (g.Double)
      {
        array = vtkSmartPointer<vtkDoubleArray>::New();
      }
      else
      {
        array = vtkSmartPointer<vtkFloatArray>::New();
      }
      array->SetName(g.Name.c_str());
      array->SetNumberOfComponents(g.Components);
      array->SetNumberOfTuples(box.volume());
      void* data = array->GetVoidPointer(0);
      if (grid.isType<openvdb::FloatGrid>())
      {
        CopyToImage<openvdb::FloatGrid>(grid, box, data);
      }
      else if (grid.isType<openvdb::DoubleGrid>())
      {
        CopyToImage<openvdb::DoubleGrid>(grid, box, data);
      }
      else if (grid.isType<openvdb::Vec3SGrid>())
      {
        CopyToImage<openvdb::Vec3SGrid>(grid, box, data);
      }
      else
      {
        CopyToImage<openvdb::Vec3DGrid>(grid, box, data);
      }
      if (g.Components == 1 && !haveScalars)
      {
        output->GetPointData()->SetScalars(array);
        haveScalars = true;
      }
      else if (g.Components == 3 && !haveVectors)
      {
        output->GetPointData()->SetVectors(array);
        haveVectors = true;
      }
      else
      {
        output->GetPointData()->AddArray(array);
      }
      this->UpdateProgress(double(n + 1) / in.Chosen.size());
    }
  }
  catch (const std::bad_alloc&)
  {
    output->Initialize();
    vtkErrorMacro("'" << this->FileName << "': out of memory converting the grids to an image");
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro("'" << this->FileName << "': OpenVDB reported: " << e.what());
  }
  return 1;
}

double vtkOpenVDBReader::GetEffectiveMemoryLimit()
{
  return this->MemoryLimit > 0 ? this->MemoryLimit : PhysicalMemoryMiB() / 2;
}

int vtkOpenVDBReader::GetNumberOfGrids()
{
  return static_cast<int>(this->Internal->Grids.size());
}

namespace
{
const GridInfo* Find(const std::vector<GridInfo>& grids, int index)
{
  return index >= 0 && index < static_cast<int>(grids.size()) ? &grids[index] : nullptr;
}
}

const char* vtkOpenVDBReader::GetGridName(int index)
{
  const GridInfo* g = Find(this->Internal->Grids, index);
  return g ? g->Name.c_str() : nullptr;
}

const char* vtkOpenVDBReader::GetGridType(int index)
{
  const GridInfo* g = Find(this->Internal->Grids, index);
  return g ? g->Type.c_str() : nullptr;
}

const char* vtkOpenVDBReader::GetGridClass(int index)
{
  const GridInfo* g = Find(this->Internal->Grids, index);
  return g ? g->Class.c_str() : nullptr;
}

void vtkOpenVDBReader::GetGridBounds(int index, double bounds[6])
{
  const GridInfo* g = Find(this->Internal->Grids, index);
  for (int a = 0; a < 6; ++a)
  {
    bounds[a] = g ? g->Bounds[a] : (a % 2 ? -1 : 1);
  }
}

bool vtkOpenVDBReader::IsGridReadable(int index)
{
  const GridInfo* g = Find(this->Internal->Grids, index);
  return g && g->Components > 0;
}

int vtkOpenVDBReader::GetFirstScalarGrid()
{
  for (int i = 0; i < this->GetNumberOfGrids(); ++i)
  {
    if (this->Internal->Grids[i].Components == 1)
    {
      return i;
    }
  }
  return -1;
}

void vtkOpenVDBReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "MemoryLimit: " << this->MemoryLimit << " MiB"
     << (this->MemoryLimit > 0 ? "" : " (half the physical memory)") << "\n";
  os << indent << "ReadInSeparateProcess: " << this->ReadInSeparateProcess << "\n";
  os << indent << "Grids: " << this->Internal->Grids.size() << "\n";
  for (const GridInfo& g : this->Internal->Grids)
  {
    os << indent.GetNextIndent() << g.Name << ": " << g.Type << ", " << g.Class << ", bounds ("
       << g.Bounds[0] << ", " << g.Bounds[1] << ", " << g.Bounds[2] << ", " << g.Bounds[3]
       << ", " << g.Bounds[4] << ", " << g.Bounds[5] << ")"
       << (g.Components ? "" : " (not read: type not converted)") << "\n";
  }
}
