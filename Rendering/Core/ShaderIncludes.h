/**
 * @file ShaderIncludes.h
 * @brief The shaders' `#include "file.glsl"` lines, expanded: each shader file states what it
 * needs, and a program is assembled from its top file.
 */
#ifndef pss_ShaderIncludes_h
#define pss_ShaderIncludes_h

#include <functional>
#include <string>

namespace pss
{

/**
 * @p source with each line `#include "name"` replaced by the text @p find returns for name
 * (null: none), expanded in turn; a file comes in once, where it is first included (so one
 * included inside an #ifdef comes in under that condition only: a file includes what it always
 * needs first). A name @p find does not know becomes an `#error` line naming it, which the
 * shader compiler reports.
 */
std::string ExpandIncludes(
  const std::string& source, const std::function<const char*(const std::string& name)>& find);

} // namespace pss

#endif
