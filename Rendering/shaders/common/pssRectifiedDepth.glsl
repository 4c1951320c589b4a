// Rectification ToRectified's depth of an eye-relative point, clamped to [0, 1] as the map's
// blockers are (Rectification ClampBlockerDepth): the prefilter's depths of the volumes along
// a texel's light ray (pssPrefilter.comp.glsl with PSS_VOLUME_TRANSMITTANCE). @p lightAxis:
// the reprojection's axis, the direction the light travels. The kind is compiled in
// (PSS_RECTIFICATION_KIND), its values are pssRectifiedRayBlock's.
#include "pssScatteringCommon.glsl"
#include "pssRectifiedRayBlock.glsl"

float pssRectifiedDepthAt(vec3 p, vec3 lightAxis)
{
#if PSS_RECTIFICATION_KIND == PSS_RECTIFICATION_LINEAR || PSS_RECTIFICATION_KIND == PSS_RECTIFICATION_PARALLEL
  // Rendered rectified (LinearRectification, ParallelRectification): the map's clip depth.
  vec4 c = pssRectification * vec4(p, 1.0);
  float z = 0.5 * ((PSS_RECTIFICATION_KIND == PSS_RECTIFICATION_LINEAR ? c.z / c.w : c.z) + 1.0);
#else
  // Around the light's axis (ReprojectionRectification, PositionalRectification): the angle of
  // the view ray through the point.
  vec3 axis = PSS_RECTIFICATION_KIND == PSS_RECTIFICATION_POSITIONAL ? pssSliceAxis : lightAxis;
  float theta = acos(clamp(dot(normalize(p), axis), -1.0, 1.0));
  float z = pssDepthOfTheta(theta, pssThetaMax, pssThetaSpan, pssMargin);
#endif
  return clamp(z, 0.0, 1.0);
}
