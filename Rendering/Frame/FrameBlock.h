/**
 * @file Frame/FrameBlock.h
 * @brief The per-frame values of the composite programs and the silhouettes' pass as one
 * std140 uniform block, declared once (PSS_FRAME_BLOCK) for both sides: FrameBlock is its C++
 * mirror, FrameBlockSource its GLSL (the shader file pssFrameBlock.glsl), and a static_assert
 * checks the mirror's offsets and size against std140's rules (IsStd140, which the methods'
 * blocks use too: Rectified/RectifiedRayBlock.h).
 */
#ifndef pssFrameBlock_h
#define pssFrameBlock_h

#include <glm/glm.hpp>

#include <cstddef>

// Each member: its GLSL type and its name (pss<name> in GLSL). std140 aligns a vec3 and a mat4
// to 16 bytes: a vec3 is followed by a 4-byte member, which fills its last 4.
#define PSS_FRAME_BLOCK(X)                                                                    \
  X(mat4, ClipToEye)            /* camera clip space to world, eye-relative (no far offset) */ \
  X(vec3, ViewDirection)        /* the camera's forward direction */                           \
  X(float, SigmaT)              /* the medium's extinction, per world unit */                  \
  X(vec3, Light)                /* unit direction the light travels */                         \
  X(float, MaxDistance)         /* 0: the far plane */                                         \
  X(vec3, RadianceScale)        /* E * albedo * scattering scale (* the pattern's scale) */    \
  X(float, Anisotropy)          /* Henyey-Greenstein g */                                      \
  X(ivec2, ViewportOrigin)      /* the viewport's first pixel in the window */                 \
  X(ivec2, ViewportSize)                                                                       \
  X(ivec2, LowResolutionSize)   /* ImageSampleDistance's texture */                            \
  X(int, SampleDistance)        /* ImageSampleDistance */                                      \
  X(int, Parallel)              /* 1: parallel projection, every ray along ViewDirection */    \
  X(int, ScatteringOnly)                                                                       \
  X(int, Additive)              /* 1: a further light's in-scattering, added onto the frame */ \
  X(float, UpsamplingTolerance) /* pss::UpsamplingOpticalDepthTolerance */                     \
  X(float, FogInverseScale)     /* height fog: 1 / scale height */                             \
  X(vec3, FogUp)                /* height fog: the unit direction of increasing height */      \
  X(float, FogBase)             /* height fog: the base's height above the eye's */

namespace pss
{
namespace gl
{
namespace std140
{
using mat4 = glm::mat4;
using vec3 = glm::vec3;
using ivec2 = glm::ivec2;

/// A block's member in its C++ mirror, and its GLSL declaration (pss<name>).
#define PSS_STD140_MEMBER(type, name) type name;
#define PSS_STD140_GLSL(type, name) "  " #type " pss" #name ";\n"

/// The block's C++ mirror: filled per light, uploaded once, read by every program of its
/// composite.
struct alignas(16) FrameBlock
{
  PSS_FRAME_BLOCK(PSS_STD140_MEMBER)
};

constexpr size_t Alignment(const float*) { return 4; }
constexpr size_t Alignment(const int*) { return 4; }
constexpr size_t Alignment(const ivec2*) { return 8; }
constexpr size_t Alignment(const vec3*) { return 16; }
constexpr size_t Alignment(const mat4*) { return 16; }
constexpr size_t AlignUp(size_t at, size_t alignment) { return (at + alignment - 1) / alignment * alignment; }

/// Where a mirror's member is, and where std140 wants it.
struct Member
{
  size_t Offset;
  size_t Alignment;
  size_t Size;
};
#define PSS_STD140_LAYOUT(Block, type, name)                                                 \
  Member{ offsetof(Block, name), Alignment(static_cast<const type*>(nullptr)), sizeof(type) },

/// True if every member sits where std140 puts it, and @p size is the block's.
template <size_t N>
constexpr bool IsStd140(const Member (&members)[N], size_t size)
{
  size_t at = 0;
  for (const Member& m : members)
  {
    at = AlignUp(at, m.Alignment);
    if (m.Offset != at)
    {
      return false;
    }
    at += m.Size;
  }
  return size == AlignUp(at, 16);
}

#define PSS_FRAME_BLOCK_LAYOUT(type, name) PSS_STD140_LAYOUT(FrameBlock, type, name)
constexpr Member FrameBlockLayout[] = { PSS_FRAME_BLOCK(PSS_FRAME_BLOCK_LAYOUT) };
#undef PSS_FRAME_BLOCK_LAYOUT
static_assert(IsStd140(FrameBlockLayout, sizeof(FrameBlock)), "FrameBlock must be laid out as its std140 block");
} // namespace std140

using std140::FrameBlock;

/// The block's declaration in GLSL (the shader file pssFrameBlock.glsl).
const char* FrameBlockSource();

/// The uniform buffer binding point the block is read from while a composite draws.
constexpr unsigned int FrameBlockBinding = 3;

} // namespace gl
} // namespace pss

#endif
