// A light's projected pattern (Sec. 6.2; LightPattern.h, SceneLight PatternAt) for every stage
// that weights light rays: the prefilter, the composites. Compiled in only where the light has
// one (PSS_PATTERNED), so that a light without a pattern pays nothing. pssValue is what a
// view ray's visibility is: one value, or one per colour channel with a coloured pattern; a
// grey one (PSS_PATTERN_GREY, every texel with r = g = b) needs one channel only.
#ifdef PSS_PATTERNED
#ifdef PSS_PATTERN_GREY
#define pssValue float
const int pssPatternChannels = 1;
#else
#define pssValue vec3
const int pssPatternChannels = 3;
#endif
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

pssValue pssPatternAt(vec3 x)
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
  vec3 rgb = textureLod(pssLightPattern, clamp(uv, vec2(-1e6), vec2(1e6)) + 0.5, 0.0).rgb;
#ifdef PSS_PATTERN_GREY
  return rgb.r;
#else
  return rgb;
#endif
}

// Channel c of a pattern's value (a grey pattern has one).
float pssPatternChannel(pssValue v, int c)
{
#ifdef PSS_PATTERN_GREY
  return v;
#else
  return v[c];
#endif
}
#else
#define pssValue float
#endif
