// The volumes' transmittance towards the light (pss::LightTransmittanceMap::At, its twin): the
// light-space map read at an eye-relative point through its texture matrix; for a spot or
// point light u and v after the projection's division and w from the distance to the light.
// The sampler's clamp-to-edge keeps the map's ends, as At's clamp does: T 1 in front of and
// beside the volumes, the whole column's behind them.
uniform sampler3D pssVolumeTransmittance;
uniform mat4 pssEyeToTransmittance;
#ifdef PSS_VOLUME_TRANSMITTANCE_POSITIONAL
uniform vec3 pssTransmittanceLight; // eye-relative
uniform vec3 pssTransmittanceDistance; // texture w = x (distance - y) + z
#else
uniform mat4 pssTransmittanceToEye; // the inverse of pssEyeToTransmittance
#endif
float pssVolumeTransmittanceAt(vec3 x)
{
  vec4 c = pssEyeToTransmittance * vec4(x, 1.0);
#ifdef PSS_VOLUME_TRANSMITTANCE_POSITIONAL
  if (c.w <= 0.0)
  {
    return 1.0; // behind the light's plane: no volume there
  }
  float w = pssTransmittanceDistance.x * (length(x - pssTransmittanceLight) - pssTransmittanceDistance.y) +
    pssTransmittanceDistance.z;
  return texture(pssVolumeTransmittance, vec3(c.xy / c.w, w)).r;
#else
  return texture(pssVolumeTransmittance, c.xyz).r;
#endif
}

// VolumeVisibility ColumnThrough: the map's column along the light ray through eye-relative
// point x, its texture (u, v) and the points of its first and last slice; false beside the map
// (T 1 there) or behind the light's plane.
bool pssTransmittanceColumn(vec3 x, out vec2 uv, out vec3 near, out vec3 far)
{
  vec4 c = pssEyeToTransmittance * vec4(x, 1.0);
  vec3 n = vec3(textureSize(pssVolumeTransmittance, 0));
  vec3 h = 0.5 / n; // the first texel's centre: map coordinate 0
#ifdef PSS_VOLUME_TRANSMITTANCE_POSITIONAL
  if (c.w <= 0.0)
  {
    return false;
  }
  uv = c.xy / c.w;
  // Scaled first: a texel no light ray reaches lies ~1e30 away, whose square overflows a float.
  vec3 d = x - pssTransmittanceLight;
  vec3 direction = normalize(d / max(max(abs(d.x), abs(d.y)), max(abs(d.z), 1e-30)));
  float first = pssTransmittanceDistance.y;
  float span = (1.0 - 2.0 * h.z) / pssTransmittanceDistance.x;
  near = pssTransmittanceLight + first * direction;
  far = pssTransmittanceLight + (first + span) * direction;
#else
  uv = c.xy;
  near = (pssTransmittanceToEye * vec4(uv, h.z, 1.0)).xyz;
  far = (pssTransmittanceToEye * vec4(uv, 1.0 - h.z, 1.0)).xyz;
#endif
  return all(greaterThan(uv, h.xy)) && all(lessThan(uv, 1.0 - h.xy));
}
