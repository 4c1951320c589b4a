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
