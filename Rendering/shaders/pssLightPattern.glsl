// A light's projected pattern (Sec. 6.2; LightPattern.h, SceneLight PatternAt) for every stage
// that weights light rays: the prefilter, the composites. Compiled in only where the light has
// one (PSS_PATTERNED), so that a light without a pattern pays nothing. pssValue is what a
// view ray's visibility is: one value, or one per colour channel with a pattern.
#ifdef PSS_PATTERNED
#define pssValue vec3
uniform sampler2D pssLightPattern; // GL_LINEAR; GL_REPEAT (directional) or GL_CLAMP_TO_EDGE
uniform vec3 pssPatternOrigin;     // eye-relative: a spot's position, a directional one's centre
uniform vec3 pssPatternAxis;       // the light's unit axis
// The image's right and up axes, scaled: by 1 / width (directional), by 1 / (2 tan(cone))
// (a spot); up also by 1 / aspect.
uniform vec3 pssPatternRight;
uniform vec3 pssPatternUp;
uniform int pssPatternSpot;

vec3 pssPatternAt(vec3 x)
{
  vec3 q = x - pssPatternOrigin;
  vec2 uv = vec2(dot(q, pssPatternRight), dot(q, pssPatternUp));
  if (pssPatternSpot != 0)
  {
    float depth = dot(q, pssPatternAxis);
    uv = depth > 0.0 ? uv / depth : vec2(1e30);
    if (any(greaterThan(abs(uv), vec2(0.5))))
    {
      return vec3(0.0); // outside a spot's slide
    }
  }
  return textureLod(pssLightPattern, uv + 0.5, 0.0).rgb;
}
#else
#define pssValue float
#endif
