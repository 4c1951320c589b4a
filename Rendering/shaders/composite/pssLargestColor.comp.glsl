// The largest colour channel over a viewport of a float colour texture (vtkScatteringColorRange
// Pass). Non-negative floats order as their bit patterns do as unsigned integers, so an
// atomicMax on the bits is a maximum of the values: one per work group into shared memory, one
// per group into the buffer. NaN and values <= 0 do not count; infinity counts as half float's
// largest value.
layout(local_size_x = 16, local_size_y = 16) in;
uniform sampler2D pssColor;
uniform ivec2 pssOrigin;
uniform ivec2 pssSize;
layout(std430, binding = 5) buffer pssLargestColor
{
  uint pssLargest;
};
shared uint pssGroupLargest;

void main()
{
  if (gl_LocalInvocationIndex == 0u)
  {
    pssGroupLargest = 0u;
  }
  barrier();
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (all(lessThan(pixel, pssSize)))
  {
    vec3 c = texelFetch(pssColor, pssOrigin + pixel, 0).rgb;
    float largest = max(c.r, max(c.g, c.b));
    if (largest > 0.0)
    {
      atomicMax(pssGroupLargest, floatBitsToUint(min(largest, 65504.0)));
    }
  }
  barrier();
  if (gl_LocalInvocationIndex == 0u)
  {
    atomicMax(pssLargest, pssGroupLargest);
  }
}
