// pss-openvdb-sanitize IN.vdb OUT.vdb: reads IN's grids through OpenVDB and writes them to OUT.
//
// vtkOpenVDBReader runs it before it reads a file itself: OpenVDB 10 is not memory-safe on
// corrupt files (it writes past a buffer on a corrupt block length), and a crash or a hang here
// ends this process, not the user's ParaView. OUT is written by OpenVDB from the grids it
// built, so the reader then parses only what OpenVDB wrote. Exit status 0 on success; 1 with
// the reason on stderr on a read error; 2 on bad arguments.
#include "pssOpenVDBStream.h"

#include <cstdio>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::fprintf(stderr, "usage: %s IN.vdb OUT.vdb\n", argv[0]);
    return 2;
  }
  openvdb::GridPtrVecPtr grids;
  const std::string error = pss::openvdbio::ReadGrids(argv[1], grids);
  if (!error.empty())
  {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  try
  {
    openvdb::io::File out(argv[2]);
    out.write(*grids);
    out.close();
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "cannot write the checked copy %s: %s\n", argv[2], e.what());
    return 1;
  }
  return 0;
}
