// Stage 3, shared by both passes: each pixel's view ray, and the composite of DESIGN.md
// section 2, L = L_surface exp(-sigma_t s) + E sigma_s f Integral_0^s exp(-sigma_t t) V dt.
// The pass provides vec3 pssInScattered(vec3 origin, vec3 omega, float s), the in-scattered
// radiance along the ray from origin (eye-relative: 0 for a perspective camera, the pixel's
// point on the camera plane for a parallel one); for a directional light, through
// pssDirectionalInScattered from the scattered fraction of the oracle (ScatteringOracle
// EvaluateRay).
uniform sampler2D pssSceneColor;
uniform sampler2D pssSceneDepth;
uniform mat4 pssClipToEye;    // camera clip space to world, relative to the eye (no far offset)
uniform vec3 pssLight;        // unit direction the light travels
uniform vec3 pssRadianceScale; // E * albedo * scattering scale
uniform float pssSigmaT;
uniform float pssAnisotropy;
uniform float pssMaxDistance; // 0: the far plane
uniform int pssScatteringOnly;
uniform int pssAdditive;         // 1: a further light's in-scattering, added onto the frame
uniform int pssParallel;         // 1: parallel projection, every ray along pssViewDirection
uniform vec3 pssViewDirection;

// ScatteringPhysics HenyeyGreensteinPhase (isotropic for g = 0).
float pssPhase(float g, float cosTheta)
{
  float denom = 1.0 + g * g - 2.0 * g * clamp(cosTheta, -1.0, 1.0);
  return (1.0 - g * g) / (4.0 * pssPi * denom * sqrt(denom));
}

// The pixel's view ray (CameraFrustum PixelOrigin, PixelDirection): its origin relative to the
// eye, its unit direction and the distance s from the origin to its first surface, or to the
// far plane, or MaxDistance where that is shorter.
void pssPixelRay(vec2 tc, out vec3 origin, out vec3 omega, out float s, out float depth)
{
  depth = texelFetch(pssSceneDepth, ivec2(gl_FragCoord.xy), 0).r;
  vec4 p = pssClipToEye * vec4(2.0 * tc - 1.0, 2.0 * depth - 1.0, 1.0);
  vec3 ray = p.xyz / p.w;
  if (pssParallel != 0)
  {
    omega = pssViewDirection;
    s = dot(ray, omega);
    origin = ray - s * omega; // on the camera plane through the eye
  }
  else
  {
    origin = vec3(0.0);
    s = length(ray);
    omega = ray / s;
  }
  if (pssMaxDistance > 0.0)
  {
    s = min(s, pssMaxDistance);
  }
}

// The pass's in-scattered radiance along the ray (the composite's second term).
vec3 pssInScattered(vec3 origin, vec3 omega, float s);

// A directional light's in-scattering from the pass's scattered fraction: E, albedo and the
// scale times the phase, which is the same all along the ray (the fraction per channel with a
// light pattern, pssLightPattern.glsl).
vec3 pssDirectionalInScattered(vec3 omega, pssValue fraction)
{
  // cos of the angle between the light's travel and the direction towards the camera.
  return pssRadianceScale * pssPhase(pssAnisotropy, dot(pssLight, -omega)) * fraction;
}

void pssComposite(vec2 tc)
{
  vec3 origin;
  vec3 omega;
  float s;
  float depth;
  pssPixelRay(tc, origin, omega, s, depth);
  vec3 inscatter = pssInScattered(origin, omega, s);
  // The scene's textures cover the window: the pixel addresses them (the viewport need not
  // start at 0); tc spans the viewport and gives the clip coordinates.
  vec4 surface = texelFetch(pssSceneColor, ivec2(gl_FragCoord.xy), 0);
  if (pssAdditive != 0)
  {
    gl_FragData[0] = vec4(inscatter, 0.0); // blended with GL_ONE, GL_ONE
    gl_FragDepth = depth;
    return;
  }
  // The medium over the scene, as premultiplied "over": colour T rgb + L_in, and coverage
  // 1 - T (1 - a), so that what is composited behind it later shows through by T. In one
  // process VTK's background is in the colour already; under IceT (ParaView in parallel) the
  // composited image has a transparent background that ParaView adds after this pass, and
  // with alpha a alone it came through undimmed (issue 13).
  float transmittance = exp(-pssSigmaT * s);
  gl_FragData[0] = pssScatteringOnly != 0
    ? vec4(inscatter, 1.0)
    : vec4(surface.rgb * transmittance + inscatter, 1.0 - transmittance * (1.0 - surface.a));
  gl_FragDepth = depth;
}
