// A positional light's shadow maps as the shaders read them: the cube faces around the light
// (LightShadowProjection MakePositionalShadowFaces), each a perspective depth map, one sampler
// per face its light reaches. Shared by the ray-marched composite and the positional
// rectification.
uniform mat4 pssFaceEyeToClip[6];
uniform int pssFaceSlot[6];    // a face's depth map, -1 where the cone does not reach it
uniform sampler2D pssFaceDepth0;
uniform sampler2D pssFaceDepth1;
uniform sampler2D pssFaceDepth2;
uniform sampler2D pssFaceDepth3;
uniform sampler2D pssFaceDepth4;
uniform sampler2D pssFaceDepth5;

// LightShadowProjection CubeFaceOf.
int pssCubeFace(vec3 q)
{
  vec3 a = abs(q);
  if (a.x >= a.y && a.x >= a.z)
  {
    return q.x >= 0.0 ? 0 : 1;
  }
  if (a.y >= a.z)
  {
    return q.y >= 0.0 ? 2 : 3;
  }
  return q.z >= 0.0 ? 4 : 5;
}

float pssFaceDepthAt(int slot, vec2 p)
{
  // Samplers cannot be indexed by a value that varies per pixel in GLSL 1.50: one branch each.
  if (slot == 0) return texelFetch(pssFaceDepth0, ivec2(p * vec2(textureSize(pssFaceDepth0, 0))), 0).r;
  if (slot == 1) return texelFetch(pssFaceDepth1, ivec2(p * vec2(textureSize(pssFaceDepth1, 0))), 0).r;
  if (slot == 2) return texelFetch(pssFaceDepth2, ivec2(p * vec2(textureSize(pssFaceDepth2, 0))), 0).r;
  if (slot == 3) return texelFetch(pssFaceDepth3, ivec2(p * vec2(textureSize(pssFaceDepth3, 0))), 0).r;
  if (slot == 4) return texelFetch(pssFaceDepth4, ivec2(p * vec2(textureSize(pssFaceDepth4, 0))), 0).r;
  return texelFetch(pssFaceDepth5, ivec2(p * vec2(textureSize(pssFaceDepth5, 0))), 0).r;
}

