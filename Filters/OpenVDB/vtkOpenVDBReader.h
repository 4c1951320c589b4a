/**
 * @class   vtkOpenVDBReader
 * @brief   Reads the float and vector grids of an OpenVDB (.vdb) file as vtkImageData.
 *
 * Each selected grid becomes one point-data array of the output, sampled at its voxels'
 * centres over its active voxels' bounding box: float and double grids as one component,
 * Vec3s and Vec3d grids as three. Voxels that are not active hold the grid's background (a
 * level set's outside distance, a fog volume's 0). The first scalar grid is the active scalars.
 *
 * Geometry. The output's origin is the world position of index (0, 0, 0) and its spacing the
 * grid's voxel size, so that point (i, j, k) of the extent is voxel (i, j, k) of the grid. A
 * transform that is not a scale and translation along the axes (a rotation, a shear, a
 * frustum) cannot be represented this way: the reader warns and keeps the voxel size and the
 * translation. Selected grids must share the first one's transform; others are skipped with a
 * warning (read them with a second reader).
 *
 * Grids. After UpdateInformation, GetNumberOfGrids, GetGridName, GetGridType, GetGridClass
 * and GetGridBounds describe every grid of the file, also those of types the reader cannot
 * convert (bool masks, integer grids, point data: listed, never read). GetGridSelection
 * chooses which to read (by default every grid the reader can convert).
 *
 * Safety. A missing, truncated or corrupt file gives one error and an empty output, never a
 * crash or a hang: OpenVDB first reads the file in a separate process, killed after a minute
 * (and 10 s per 100 MiB), that writes OpenVDB's own copy of the grids for this process to read
 * (ReadInSeparateProcess); the file is read through a stream that throws on every short read
 * (OpenVDB's own file reader loops on some truncations), and every exception of OpenVDB's is
 * caught. A selection whose dense image would exceed MemoryLimit is refused with an error
 * naming its size, before any allocation; a consumer that asks for a sub-extent
 * (vtkImageDataStreamer, ParaView's MPI ranks) gets only that part, and the limit applies to it.
 *
 * The file is read once per change of FileName or of the file's size or time; the grids stay
 * in memory between updates (about the file's size, more when it is compressed).
 *
 * @sa vtkImageData, vtkDataArraySelection
 */
#ifndef vtkOpenVDBReader_h
#define vtkOpenVDBReader_h

#include "pssIOOpenVDBModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkDataArraySelection;

class PSSIOOPENVDB_EXPORT vtkOpenVDBReader : public vtkImageAlgorithm
{
public:
  static vtkOpenVDBReader* New();
  vtkTypeMacro(vtkOpenVDBReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .vdb file to read. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /// 1 if @p fileName starts with OpenVDB's magic number (ParaView's reader factory asks).
  static int CanReadFile(const char* fileName);

  /**
   * Which grids to read, by name (filled by UpdateInformation; a grid's status persists
   * across files of the same grid names). Every convertible grid is enabled by default.
   */
  vtkDataArraySelection* GetGridSelection();

  ///@{
  /**
   * The largest dense image the reader allocates, in MiB: a selection whose bounding box
   * needs more is refused with an error. 0, the default, means half the machine's physical
   * memory.
   */
  vtkSetClampMacro(MemoryLimit, double, 0.0, 1.0e12);
  vtkGetMacro(MemoryLimit, double);
  /// The limit in force, in MiB: MemoryLimit, or half the physical memory where it is 0.
  double GetEffectiveMemoryLimit();
  ///@}

  ///@{
  /**
   * Whether OpenVDB first reads the file in a separate process (pss-openvdb-sanitize, beside
   * this library), and this process then reads that process's copy of the grids. Default on.
   * OpenVDB 10 is not memory-safe on corrupt files: one of 100 bit-flipped copies of a file
   * made it write past a buffer. Off reads the file directly, once: for large files of a
   * source you trust, where the copy's time and disk space count.
   */
  vtkSetMacro(ReadInSeparateProcess, vtkTypeBool);
  vtkGetMacro(ReadInSeparateProcess, vtkTypeBool);
  vtkBooleanMacro(ReadInSeparateProcess, vtkTypeBool);
  ///@}

  ///@{
  /**
   * The file's grids (valid after UpdateInformation): name, value type as OpenVDB names it
   * ("float", "vec3s", "bool", ...), class ("level set", "fog volume", "staggered" or
   * "unknown"), and world bounds of the active voxels' centres (xmin, xmax, ymin, ...; empty
   * grids give an inverted box).
   */
  int GetNumberOfGrids();
  const char* GetGridName(int index);
  const char* GetGridType(int index);
  const char* GetGridClass(int index);
  void GetGridBounds(int index, double bounds[6]);
  /// True if the reader converts grids of this grid's type (float, double, vec3s, vec3d).
  bool IsGridReadable(int index);
  ///@}

  /// Index of the first float or double grid, -1 if there is none (the default iso's grid).
  int GetFirstScalarGrid();

protected:
  vtkOpenVDBReader();
  ~vtkOpenVDBReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  double MemoryLimit = 0.0;
  vtkTypeBool ReadInSeparateProcess = 1;

private:
  vtkOpenVDBReader(const vtkOpenVDBReader&) = delete;
  void operator=(const vtkOpenVDBReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
