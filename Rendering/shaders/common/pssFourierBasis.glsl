// FourierBasis (Appendix A): filtered-basis layer l holds the frequencies c_k = pi (2k - 1) for
// k = 2l + 1 and 2l + 2. The prefilter's basis of a depth and the composite's ray coefficients
// step through the angles c_k z layer by layer by the angle-addition recurrence from pi z and
// 2 pi z: two sin/cos pairs instead of 2M, each step one complex product (its rounding, about
// k 1e-7, is below fp32 sin's own at arguments up to 127 pi).
#include "pssScatteringCommon.glsl"

struct pssFourierAngles
{
  vec2 e;    // (cos, sin) of the layer's first angle
  vec2 step; // (cos, sin) of 2 pi z, from one frequency to the next
};

pssFourierAngles pssFourierStart(float z)
{
  return pssFourierAngles(vec2(cos(pssPi * z), sin(pssPi * z)),
    vec2(cos(2.0 * pssPi * z), sin(2.0 * pssPi * z)));
}

// The layer's (cos c1 z, sin c1 z, cos c2 z, sin c2 z); @p a steps on to the next layer.
vec4 pssFourierLayer(inout pssFourierAngles a)
{
  vec2 next = vec2(a.e.x * a.step.x - a.e.y * a.step.y, a.e.x * a.step.y + a.e.y * a.step.x);
  vec4 layer = vec4(a.e, next);
  a.e = vec2(next.x * a.step.x - next.y * a.step.y, next.x * a.step.y + next.y * a.step.x);
  return layer;
}
