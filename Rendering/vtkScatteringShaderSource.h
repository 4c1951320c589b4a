// The passes' programs from their shader files (shaders/*.glsl, embedded at build time): a
// program's text names its top files by `#include`, and each file the files it needs.
#ifndef vtkScatteringShaderSource_h
#define vtkScatteringShaderSource_h

#include <string>

namespace pss
{
namespace gl
{

/// @p text with its includes of the shader files expanded (pss::ExpandIncludes).
std::string ShaderSource(const std::string& text);

/// A compute program's source: the version line, @p defines, then the shader file @p file.
std::string ComputeSource(const char* file, const std::string& defines = std::string());

} // namespace gl
} // namespace pss

#endif
