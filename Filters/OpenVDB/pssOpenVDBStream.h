// Reading a .vdb file's grids through OpenVDB, shared by vtkOpenVDBReader and its helper
// program (pss-openvdb-sanitize). No VTK here: the helper links OpenVDB only.
#ifndef pssOpenVDBStream_h
#define pssOpenVDBStream_h

#include <openvdb/openvdb.h>

#include <string>

namespace pss
{
namespace openvdbio
{
/**
 * Reads every grid of @p fileName into @p grids. Returns an error message, empty on success.
 * Reads through io::Stream on a stream that throws on every short read (io::File's stream does
 * not, and loops without end on some truncated files), and catches every exception.
 * Not safe against every corrupt file: OpenVDB 10 writes past its buffers on some (a corrupt
 * block length in io::bloscFromStream, measured), which is why the reader runs this in a
 * separate process first (vtkOpenVDBReader::ReadInSeparateProcess).
 */
std::string ReadGrids(const std::string& fileName, openvdb::GridPtrVecPtr& grids);
}
}

#endif
