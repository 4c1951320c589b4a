// A light's projected pattern (Sec. 6.2; LightPattern.h, SceneLight PatternAt) for every stage
// that weights light rays: the prefilter, the composites. Compiled in only where the light has
// one (PSS_PATTERNED), so that a light without a pattern pays nothing. pssValue is what a
// view ray's visibility is: one value, or one per colour channel with a pattern.
#ifdef PSS_PATTERNED
#define pssValue vec3
// GL_LINEAR; GL_REPEAT (directional) or GL_CLAMP_TO_EDGE; its values divided by their largest
// where that is above 1 (the filtered basis is stored in [-1, 1]), which the radiance
// scale multiplies back.
uniform sampler2D pssLightPattern;
uniform vec3 pssPatternOrigin;     // eye-relative: a spot's position, a directional one's centre
uniform vec3 pssPatternAxis;       // the light's unit axis
// The image's right and up axes, scaled: by 1 / width (directional), by 1 / (2 tan(cone))
// times the shorter side's share (a spot); up also by 1 / aspect.
uniform vec3 pssPatternRight;
uniform vec3 pssPatternUp;
uniform int pssPatternSpot;

vec3 pssPatternAt(vec3 x)
{
  vec3 q = x - pssPatternOrigin;
  vec2 uv = vec2(dot(q, pssPatternRight), dot(q, pssPatternUp));
  if (pssPatternSpot != 0)
  {
    // Behind the spot, far out towards the side x lies on: the edge continues (SceneLight
    // PatternCoordinates).
    float depth = dot(q, pssPatternAxis);
    uv /= depth > 0.0 ? depth : 1e-6 * length(q);
  }
  return textureLod(pssLightPattern, clamp(uv, vec2(-1e6), vec2(1e6)) + 0.5, 0.0).rgb;
}
#else
#define pssValue float
#endif
