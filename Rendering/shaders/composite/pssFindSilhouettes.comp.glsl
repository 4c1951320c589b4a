// ImageSampleDistance f > 1 (DepthAwareUpsampling.h): one invocation per viewport pixel finds
// whether any tap of the low-resolution texture ends near its ray (DepthAwareWeights). Those
// with none (silhouettes thinner than the block) get their flag and join a list that is a
// glDrawArraysIndirect command: the composite draws them as points, each evaluating its own
// ray, so that the cost of the march or the filtered-basis fetches is paid for them alone.
// (A branch in the full-screen pass would not do: Mesa llvmpipe runs both sides of it for
// every block of fragments, and a GPU a whole warp for one such pixel.)
#include "pssViewRay.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(r8, binding = 0) writeonly uniform image2D pssSilhouetteFlagImage;
layout(std430, binding = 5) buffer pssSilhouetteList
{
  uint pssDrawCount; // DrawArraysIndirectCommand: count, instances, first, base instance
  uint pssDrawInstances;
  uint pssDrawFirst;
  uint pssDrawBaseInstance;
  uint pssSilhouettePixel[]; // x | y << 16
};

void main()
{
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, pssViewportSize)))
  {
    return;
  }
  vec3 origin;
  vec3 omega;
  float s;
  float depth;
  pssPixelRay(pixel, origin, omega, s, depth);
  vec3 blend;
  bool own = !pssUpsampledInScattering(pixel, s, blend);
  imageStore(pssSilhouetteFlagImage, pixel, vec4(own ? 1.0 : 0.0));
  if (own)
  {
    pssSilhouettePixel[atomicAdd(pssDrawCount, 1u)] = uint(pixel.x) | (uint(pixel.y) << 16);
  }
}
