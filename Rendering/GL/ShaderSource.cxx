#include "GL/ShaderSource.h"

#include "Rectification.h"
#include "ShaderIncludes.h"
#include "Rectified/RectifiedRayBlock.h"
#include "Frame/FrameBlock.h"

#include "pssBuildMinMax.h"
#include "pssCompositeCommon.h"
#include "pssCompositeMinMax.h"
#include "pssCompositePrefiltered.h"
#include "pssCompositeRayMarched.h"
#include "pssFindSilhouettes.h"
#include "pssFourierBasis.h"
#include "pssLargestColor.h"
#include "pssLightDepth.h"
#include "pssLightPattern.h"
#include "pssMeasureEdges.h"
#include "pssMedium.h"
#include "pssRectifiedDepth.h"
#include "pssRectifiedRay.h"
#include "pssRectifiedTexel.h"
#include "pssPrefilter.h"
#include "pssRectifyReprojection.h"
#include "pssRectifyPositional.h"
#include "pssScatteringCommon.h"
#include "pssSceneLight.h"
#include "pssShadowMarch.h"
#include "pssShadowFaces.h"
#include "pssViewRay.h"
#include "pssVolumeTransmittance.h"

namespace pss
{
namespace gl
{

namespace
{
/// The shader files by name, and the frame block's declaration. A file added to shaders/ is
/// added here, or an include of it is a compile error naming it.
const char* ShaderFile(const std::string& name)
{
  static const struct
  {
    const char* Name;
    const char* Text;
  } files[] = {
    { "pssBuildMinMax.comp.glsl", pssBuildMinMax },
    { "pssCompositeCommon.glsl", pssCompositeCommon },
    { "pssCompositeMinMax.glsl", pssCompositeMinMax },
    { "pssCompositePrefiltered.glsl", pssCompositePrefiltered },
    { "pssCompositeRayMarched.glsl", pssCompositeRayMarched },
    { "pssFindSilhouettes.comp.glsl", pssFindSilhouettes },
    { "pssFourierBasis.glsl", pssFourierBasis },
    { "pssLargestColor.comp.glsl", pssLargestColor },
    { "pssLightDepth.glsl", pssLightDepth },
    { "pssLightPattern.glsl", pssLightPattern },
    { "pssMeasureEdges.comp.glsl", pssMeasureEdges },
    { "pssMedium.glsl", pssMedium },
    { "pssRectifiedDepth.glsl", pssRectifiedDepth },
    { "pssRectifiedRay.glsl", pssRectifiedRay },
    { "pssRectifiedTexel.glsl", pssRectifiedTexel },
    { "pssPrefilter.comp.glsl", pssPrefilter },
    { "pssRectifyReprojection.comp.glsl", pssRectifyReprojection },
    { "pssRectifyPositional.comp.glsl", pssRectifyPositional },
    { "pssScatteringCommon.glsl", pssScatteringCommon },
    { "pssSceneLight.glsl", pssSceneLight },
    { "pssShadowMarch.glsl", pssShadowMarch },
    { "pssShadowFaces.glsl", pssShadowFaces },
    { "pssViewRay.glsl", pssViewRay },
    { "pssVolumeTransmittance.glsl", pssVolumeTransmittance },
  };
  for (const auto& file : files)
  {
    if (name == file.Name)
    {
      return file.Text;
    }
  }
  return name == "pssFrameBlock.glsl" ? FrameBlockSource()
    : name == "pssRectifiedRayBlock.glsl" ? RectifiedRayBlockSource()
                                          : nullptr;
}
} // namespace

const char* FrameBlockSource()
{
  return "layout(std140) uniform pssFrameBlock\n{\n" PSS_FRAME_BLOCK(PSS_STD140_GLSL) "};\n";
}

const char* RectifiedRayBlockSource()
{
  return "layout(std140) uniform pssRectifiedRayBlock\n{\n" PSS_RECTIFIED_RAY_BLOCK(
    PSS_STD140_GLSL) "};\n";
}

std::string RectificationKindDefines(RectificationKind kind)
{
  const auto define = [](const char* name, RectificationKind value) {
    return std::string("#define ") + name + " " + std::to_string(int(value)) + "\n";
  };
  return define("PSS_RECTIFICATION_REPROJECTION", RectificationKind::Reprojection) +
    define("PSS_RECTIFICATION_LINEAR", RectificationKind::Linear) +
    define("PSS_RECTIFICATION_PARALLEL", RectificationKind::Parallel) +
    define("PSS_RECTIFICATION_POSITIONAL", RectificationKind::Positional) +
    define("PSS_RECTIFICATION_KIND", kind);
}

std::string ShaderSource(const std::string& text)
{
  return pss::ExpandIncludes(text, ShaderFile);
}

std::string ComputeSource(const char* file, const std::string& defines)
{
  return "#version 430\n" + ShaderSource(defines + "#include \"" + file + "\"\n");
}

} // namespace gl
} // namespace pss
