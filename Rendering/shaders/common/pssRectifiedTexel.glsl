// The light ray that a texel (column, row) of the rectified shadow map stands for, as the
// rectify programs (stage 1b) resample the light's shadow maps into it: its row's epipolar
// slice, at the angle phi about the axis of the row's centre, and that slice's direction in the
// frame (E1, E2) (ReprojectionRectification PhiOfRow, EpipolarFrame SliceDirection); its
// column's centre as a fraction of the row; and the rectified depth of the angle at which the
// eye sees the light ray's first blocker, clamped as the map's blockers are (Rectification
// ClampBlockerDepth). The values are pssRectifiedRayBlock's.
#include "pssScatteringCommon.glsl"
#include "pssRectifiedRayBlock.glsl"

vec3 pssSliceDirection(int row)
{
  float phi = pssPhiMin + (float(row) + 0.5) / float(pssRows) * pssPhiRange;
  return cos(phi) * pssFrameE1 + sin(phi) * pssFrameE2;
}

float pssColumnCentre(int column)
{
  return (float(column) + 0.5) / float(pssColumns);
}

float pssBlockerDepth(float thetaBlocker)
{
  return clamp(pssDepthOfTheta(thetaBlocker, pssThetaMax, pssThetaSpan, pssMargin), 0.0, 1.0);
}
