// The volumes' transmittance towards a directional light (pss::LightTransmittanceMap::At, its
// twin): the light-space map read at an eye-relative point through its texture matrix. The
// sampler's clamp-to-edge keeps the map's ends, as At's clamp does: T 1 in front of and beside
// the volumes, the whole column's behind them.
uniform sampler3D pssVolumeTransmittance;
uniform mat4 pssEyeToTransmittance;
float pssVolumeTransmittanceAt(vec3 x)
{
  return texture(pssVolumeTransmittance, (pssEyeToTransmittance * vec4(x, 1.0)).xyz).r;
}
