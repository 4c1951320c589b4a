/**
 * @file Rectified/RectifiedRayBlock.h
 * @brief The composite's ray in the rectified shadow map (pssRectifiedRay.glsl) as one std140
 * uniform block, declared once (PSS_RECTIFIED_RAY_BLOCK) for both sides as the frame block is
 * (Frame/FrameBlock.h): the rectification's pss::RectifiedRayForm in single precision,
 * the map's size and the epipole disc. The rectify programs read it too.
 */
#ifndef pssRectifiedRayBlock_h
#define pssRectifiedRayBlock_h

#include "Frame/FrameBlock.h"

// Each member: its GLSL type and its name (pss<name> in GLSL), in std140's order (a vec3
// followed by a 4-byte member).
#define PSS_RECTIFIED_RAY_BLOCK(X)                                                            \
  X(mat4, Rectification) /* eye-relative world to the rendered map's clip space */            \
  X(vec3, FrameE1)       /* the epipolar slices' frame (reprojection, positional) */          \
  X(float, PhiMid)       /* the slices' angle about the axis: middle and span */              \
  X(vec3, FrameE2)                                                                            \
  X(float, PhiRange)                                                                          \
  X(vec3, SliceAxis)     /* around a positional light: (E - P) / D */                         \
  X(float, RMax)         /* the largest distance from the axis */                             \
  X(float, ThetaMax)     /* the view rays' angle to the axis: the largest and the span */     \
  X(float, ThetaSpan)                                                                         \
  X(float, Margin)       /* the depth margin (pssDepthOfTheta) */                             \
  X(float, Near)         /* the linear rectification's near and far distances */              \
  X(float, Far)                                                                               \
  X(float, TexelLength)  /* the parallel camera's world length of one column */               \
  X(float, BetaStep)     /* around a positional light: one column's angle at the light, D */  \
  X(float, LightDistance)                                                                     \
  X(int, Columns)        /* the map's */                                                      \
  X(float, EpipoleRadius) /* the epipole disc: its radius (radians), where its blend */       \
  X(float, EpipoleInner)  /* starts, and its march's steps */                                 \
  X(int, EpipoleSteps)                                                                        \
  X(float, PhiMin)       /* the rectify programs': the first slice's angle, */                \
  X(float, BetaMax)      /* the last column's angle at a positional light, */                 \
  X(int, Rows)           /* and the map's rows */

namespace pss
{
struct RectifiedRayForm;

namespace gl
{
namespace std140
{
/// The block's C++ mirror: filled per light and frame for the method's composite, the rectify
/// programs and the graded prefilter.
struct alignas(16) RectifiedRayBlock
{
  PSS_RECTIFIED_RAY_BLOCK(PSS_STD140_MEMBER)
};

#define PSS_RECTIFIED_RAY_LAYOUT(type, name) PSS_STD140_LAYOUT(RectifiedRayBlock, type, name)
constexpr Member RectifiedRayBlockLayout[] = { PSS_RECTIFIED_RAY_BLOCK(PSS_RECTIFIED_RAY_LAYOUT) };
#undef PSS_RECTIFIED_RAY_LAYOUT
static_assert(IsStd140(RectifiedRayBlockLayout, sizeof(RectifiedRayBlock)),
  "RectifiedRayBlock must be laid out as its std140 block");
} // namespace std140

using std140::RectifiedRayBlock;

/// The block for @p form over a map of @p columns x @p rows; the epipole disc's @p radius
/// (radians, 0: none on screen) and its @p steps.
RectifiedRayBlock MakeRectifiedRayBlock(
  const RectifiedRayForm& form, int columns, int rows, double radius, int steps);

/// The block's declaration in GLSL (the shader file pssRectifiedRayBlock.glsl).
const char* RectifiedRayBlockSource();

/// The uniform buffer binding point the block is read from while a composite draws.
constexpr unsigned int RectifiedRayBlockBinding = 4;

} // namespace gl
} // namespace pss

#endif
