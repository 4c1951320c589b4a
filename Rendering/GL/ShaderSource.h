// The passes' programs from their shader files (shaders/*.glsl, embedded at build time): a
// program's text names its top files by `#include`, and each file the files it needs.
#ifndef pssGLShaderSource_h
#define pssGLShaderSource_h

#include <string>

namespace pss
{
enum class RectificationKind;
namespace gl
{

/**
 * The defines that compile a program for one rectification kind: PSS_RECTIFICATION_KIND and
 * the kinds' names (PSS_RECTIFICATION_REPROJECTION, _LINEAR, _PARALLEL, _POSITIONAL), their
 * values the core's pss::RectificationKind, so that the shaders compare names, not numbers.
 */
std::string RectificationKindDefines(RectificationKind kind);

/// @p text with its includes of the shader files expanded (pss::ExpandIncludes).
std::string ShaderSource(const std::string& text);

/// A compute program's source: the version line, @p defines, then the shader file @p file.
std::string ComputeSource(const char* file, const std::string& defines = std::string());

} // namespace gl
} // namespace pss

#endif
