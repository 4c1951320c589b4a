// A minimal check for the VTK test programs: prints what failed and counts it; main returns
// pss::test::Failures() != 0. (GoogleTest is for the core; these programs are VTK's style.)
#ifndef pssTestCheck_h
#define pssTestCheck_h

#include <cstdio>

namespace pss
{
namespace test
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline void Check(bool ok, const char* what)
{
  if (!ok)
  {
    std::fprintf(stderr, "FAILED: %s\n", what);
    ++Failures();
  }
}
} // namespace test
} // namespace pss

#endif
