#include "pssOpenVDBStream.h"

#include <openvdb/io/Stream.h>

#include <fstream>

std::string pss::openvdbio::ReadGrids(const std::string& fileName, openvdb::GridPtrVecPtr& grids)
{
  grids.reset();
  try
  {
    openvdb::initialize(); // idempotent: registers the grid types
    std::ifstream in(fileName, std::ios::binary);
    if (!in)
    {
      return "cannot open the file (missing or unreadable)";
    }
    in.exceptions(std::ios::failbit | std::ios::badbit);
    openvdb::io::Stream stream(in, /*delayLoad=*/false);
    grids = stream.getGrids();
  }
  catch (const std::ios_base::failure&)
  {
    return "the file ends early or cannot be read (truncated or corrupt)";
  }
  catch (const std::bad_alloc&)
  {
    return "out of memory while reading the grids (a corrupt size, or a file too large)";
  }
  catch (const std::exception& e)
  {
    return std::string("OpenVDB reported: ") + e.what() + " (corrupt file?)";
  }
  return grids ? "" : "OpenVDB returned no grids";
}
