// The frame's input (pss::gl::MakeFrameInput): the medium's sigma_t from the scene's bounds
// (reduced over MPI ranks), the camera and light in the core's types, the cache key of the
// light-space stages, the light's pattern, and the diagnostics of the medium.
#include "Frame/FrameInput.h"

#include "vtkScatteringGeometry.h"
#include "Stages/DensityTexture.h"
#include "Stages/LightPatternTexture.h"
#include "Stages/vtkScatteringVolumeShadow.h"
#include "Frame/Parallel.h"
#include "vtkScatteringPass.h"
#include "Frame/StageHost.h"

#include "MediumScale.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkTextureObject.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pss
{
namespace gl
{
namespace
{
glm::dmat4 ToGlm(vtkMatrix4x4* m)
{
  glm::dmat4 g;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      g[c][r] = m->GetElement(r, c);
    }
  }
  return g;
}

bool IsFinite(const glm::dmat4& m)
{
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      if (!std::isfinite(m[c][r]))
      {
        return false;
      }
    }
  }
  return true;
}

/// Gives frame.Light the request's pattern, placed for the frame; reports an image it cannot
/// use.
void AttachLightPattern(StageHost& host, const FrameRequest& request, FrameInput& frame)
{
  vtkImageData* image = request.PatternImage;
  if (!image)
  {
    return;
  }
  if (frame.Light.Type == pss::LightType::Point)
  {
    host.WarnOnce("a point light (cone angle above 90) cannot project a light texture: it "
                  "scatters without one (make it a spot, or use a directional light)",
      "point pattern");
    return;
  }
  std::string error, warning;
  frame.Light.Pattern = request.Pattern->FromImage(image, error, warning);
  if (!frame.Light.Pattern)
  {
    host.ErrorOnce(error + ": the light scatters without it", "pattern error " + error);
    return;
  }
  if (!warning.empty())
  {
    host.WarnOnce(warning);
  }
  if (frame.Light.Type == pss::LightType::Directional)
  {
    pss::PlaceDirectionalPattern(frame.Light, frame.Camera,
      frame.HasSceneBounds ? frame.SceneBounds : nullptr, request.PatternWidth);
  }
}

/// The density's image, its array and its placement: the request's image, or else the first
/// visible volume over image data (its mapper's point scalars, placed by its matrix). False,
/// with @p why, where there is none.
bool FindDensity(const FrameRequest& request, vtkImageData*& image, vtkDataArray*& values,
  glm::dmat4& propToWorld, std::string& why)
{
  propToWorld = glm::dmat4(1.0);
  if ((image = request.DensityImage))
  {
    const std::string name = request.DensityArray ? request.DensityArray : "";
    values = name.empty() ? image->GetPointData()->GetScalars()
                          : image->GetPointData()->GetArray(name.c_str());
    why = values ? ""
      : name.empty() ? std::string("the density volume has no point scalars")
                     : "the density volume has no point array \"" + name + "\"";
    return values != nullptr;
  }
  vtkRenderer* renderer = request.State->GetRenderer();
  vtkCollectionSimpleIterator it;
  renderer->GetViewProps()->InitTraversal(it);
  while (vtkProp* p = renderer->GetViewProps()->GetNextProp(it))
  {
    auto* volume = vtkVolume::SafeDownCast(p);
    if (volume && volume->GetVisibility() &&
      (values = vtkScatteringVolumeShadow::GetPointScalars(volume, image)) != nullptr)
    {
      for (int r = 0; r < 4; ++r)
      {
        for (int c = 0; c < 4; ++c)
        {
          propToWorld[c][r] = volume->GetMatrix()->GetElement(r, c);
        }
      }
      return true;
    }
  }
  why = "DensityMode is VOLUME but the medium has no DensityVolume and no visible volume shows "
        "image data with point scalars";
  return false;
}

/// Gives the frame the request's density volume; where it has none it can read (said once),
/// the medium is its outside density everywhere. Says once where the grid lies outside the
/// view (its shadow still counts).
void AttachDensity(StageHost& host, const FrameRequest& request, FrameInput& frame)
{
  vtkImageData* image = nullptr;
  vtkDataArray* values = nullptr;
  glm::dmat4 propToWorld;
  std::string why;
  if (FindDensity(request, image, values, propToWorld, why))
  {
    frame.Density = request.Density->Update(
      host, image, values, propToWorld, request.DensityScale, request.OutsideDensity);
  }
  else
  {
    host.WarnOnce(why + ": the medium is OutsideDensity everywhere", why.c_str());
    frame.Density = nullptr;
  }
  if (!frame.Density)
  {
    frame.SigmaT *= request.DensityScale * request.OutsideDensity;
    return;
  }
  frame.DensityVersion = request.Density->Version();
  // The grid's corners in the camera's clip space: outside the view where all of them lie
  // beyond one of its planes.
  const pss::DensityVolume& v = *frame.Density;
  const glm::dmat4 gridToClip = glm::inverse(frame.ClipToEye) *
    glm::translate(glm::dmat4(1.0), -frame.Camera.Eye) * glm::inverse(v.WorldToGrid);
  int outside[6] = { 0, 0, 0, 0, 0, 0 };
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::dvec3 pick(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    const glm::dvec4 c =
      gridToClip * glm::dvec4(v.Grid.Lower() + pick * (v.Grid.Upper() - v.Grid.Lower()), 1.0);
    for (int axis = 0; axis < 3; ++axis)
    {
      outside[2 * axis] += c[axis] < -c.w ? 1 : 0;
      outside[2 * axis + 1] += c[axis] > c.w ? 1 : 0;
    }
  }
  if (std::any_of(outside, outside + 6, [](int n) { return n == 8; }))
  {
    host.WarnOnce("the density volume lies outside the view: only its shadow on the medium "
                  "beyond it shows (OutsideDensity fills the view)",
      "density outside view");
  }
}

/// The opaque and invisible warnings, from bounds of the frame's look.
void DiagnoseMedium(StageHost& host, const FrameRequest& request, const FrameInput& frame)
{
  // Say once why an image looks as it does. Bounds from the box and the camera only
  // (MediumScale.h): they are sure when they speak, and cost no read-back.
  const char* remedy = request.AbsoluteExtinction
    ? "Extinction (per world unit; or use the relative mode, OpticalDepth)"
    : "OpticalDepth";
  const double nearest =
    frame.HasSceneBounds ? pss::NearestRayDistance(frame.Camera, frame.SceneBounds) : 0.0;
  if (pss::IsMediumOpaque(frame.SigmaT, nearest))
  {
    host.WarnOnce(std::string("the medium is effectively opaque: the transmittance to every "
                              "visible prop is under 1e-3 (sigma_t ") +
        std::to_string(frame.SigmaT) + " per world unit, the nearest prop " +
        std::to_string(nearest) + " units away); lower " + remedy,
      "opaque");
    return;
  }
  if (!frame.InScattering || frame.Light.IsPositional())
  {
    // An absorbing medium: invisible in-scattering is what was asked for. A positional light:
    // its falloff can make it brighter or dimmer than the bound says, which is then not sure.
    return;
  }
  // The frame's far plane is already at MaxDistance where that is nearer.
  const double longest = frame.Camera.LongestRay();
  const glm::dvec3& scale = frame.RadianceScale;
  const double brightest = pss::MaxInScatteredRadiance(
    std::max({ scale.x, scale.y, scale.z }), frame.SigmaT, request.Anisotropy, longest);
  if (brightest < pss::InvisibleRadiance)
  {
    host.WarnOnce(std::string("the in-scattered light is under 1/255 everywhere (at most ") +
        std::to_string(brightest) + "): raise " + remedy + " or ScatteringScale",
      "invisible");
  }
}

} // namespace

bool MakeFrameInput(StageHost& host, const FrameRequest& request, FrameInput& frame)
{
  vtkLight* light = request.Light;
  const int width = request.Width, height = request.Height;
  frame.MaxTextureSize = request.MaxTextureSize;
  const bool vacuum =
    request.AbsoluteExtinction ? request.Extinction <= 0.0 : request.OpticalDepth <= 0.0;
  if (vacuum)
  {
    return false; // no medium: copying the scene is the whole frame
  }
  // A medium that scatters nothing (albedo 0, a pure absorber, or ScatteringScale 0) still
  // attenuates: the composite runs without the subclass's stages.
  frame.InScattering = request.Albedo > 0.0 && request.ScatteringScale > 0.0;
  vtkRenderer* renderer = request.State->GetRenderer();
  if (!frame.InScattering)
  {
    light = nullptr;
  }
  if (!light && frame.InScattering)
  {
    host.WarnOnce(vtkScatteringGeometry::DescribeMissingLight(renderer) +
        "; rendering without scattering", "no light");
    return false;
  }
  if (light && light->GetPositional() && !request.SupportsPositionalLights)
  {
    host.WarnOnce(std::string(request.PassName) +
      " does not scatter positional (point and spot) lights: rendering without scattering");
    return false;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  double direction[3] = { 0.0, 0.0, -1.0 }; // for an absorbing medium, any
  if (light && !vtkScatteringGeometry::GetLightTravelDirection(light, direction))
  {
    host.WarnOnce("the light's position and focal point coincide: it has no direction");
    return false;
  }
  frame.Renderer = renderer;
  frame.Width = width;
  frame.Height = height;
  frame.FirstLight = request.FirstLight;
  const double aspect = renderer->GetTiledAspectRatio();
  frame.Camera = vtkScatteringGeometry::GetCameraFrustum(camera, aspect);
  if (request.MaxDistance > 0.0)
  {
    frame.Camera.Far =
      std::max(std::min(frame.Camera.Far, request.MaxDistance), 1.001 * frame.Camera.Near);
  }
  if (light)
  {
    frame.Light = vtkScatteringGeometry::GetSceneLight(light);
  }

  const glm::dmat4 worldToClip = ToGlm(camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  frame.ClipToEye = glm::translate(glm::dmat4(1.0), -frame.Camera.Eye) * glm::inverse(worldToClip);

  renderer->ComputeVisiblePropBounds(frame.SceneBounds);
  frame.HasSceneBounds = vtkMath::AreBoundsInitialized(frame.SceneBounds);
  if (frame.HasSceneBounds &&
    !std::all_of(frame.SceneBounds, frame.SceneBounds + 6, [](double b) { return std::isfinite(b); }))
  {
    // A prop with NaN or infinite points: its bounds would make the medium and the light's
    // frustum NaN. The camera's clipping range stands in for them.
    host.WarnOnce("the visible props' bounds are not finite (a prop has NaN or infinite "
                  "coordinates): the medium and the light's frustum follow the clipping range",
      "bounds");
    frame.HasSceneBounds = false;
  }
  // Under MPI: every rank's pieces (collective, Frame/Parallel.h).
  pss::parallel::ReduceBounds(request.Controller, frame.SceneBounds, frame.HasSceneBounds);
  frame.SigmaT = request.AbsoluteExtinction
    ? request.Extinction
    : pss::ExtinctionFromOpticalDepth(request.OpticalDepth,
        frame.HasSceneBounds ? pss::DistanceToFarthestCorner(frame.Camera.Eye, frame.SceneBounds) : 0.0,
        frame.Camera.Far - frame.Camera.Near);
  if (request.DensityVolume)
  {
    AttachDensity(host, request, frame);
  }
  if (!(frame.SigmaT > 0.0 && std::isfinite(frame.SigmaT)))
  {
    return false; // a scene without extent and a degenerate camera: vacuum
  }
  const double* bounds = frame.HasSceneBounds ? frame.SceneBounds : nullptr;
  frame.HeightFog = request.HeightFog;
  if (frame.HeightFog)
  {
    frame.Fog.Up = request.FogUp;
    frame.Fog.Sigma0 = frame.SigmaT;
    frame.Fog.Height0 = request.FogBase;
    frame.Fog.ScaleHeight = request.ScaleHeight > 0.0
      ? request.ScaleHeight
      : pss::DefaultScaleHeight(bounds, request.FogUp, frame.Camera.Far - frame.Camera.Near);
  }
  if (frame.Light.IsPositional())
  {
    frame.Faces = pss::MakePositionalShadowFaces(frame.Light, frame.Camera, bounds);
  }
  else
  {
    frame.Shadow = pss::MakeDirectionalShadowProjection(frame.Camera, frame.Light.Direction, bounds);
    frame.LightEyeToClip =
      frame.Shadow.WorldToClip * glm::translate(glm::dmat4(1.0), frame.Camera.Eye);
  }
  const bool facesFinite = std::all_of(frame.Faces.begin(), frame.Faces.end(),
    [](const pss::PositionalShadowFace& f) { return IsFinite(f.WorldToClip); });
  if (!IsFinite(frame.ClipToEye) || !IsFinite(frame.LightEyeToClip) || !facesFinite)
  {
    host.WarnOnce("the camera or light matrices are not finite (degenerate camera or scene "
                  "bounds): rendering without scattering");
    return false;
  }

  vtkMTimeType geometryTime = renderer->GetViewProps()->GetMTime();
  vtkCollectionSimpleIterator it;
  renderer->GetViewProps()->InitTraversal(it);
  while (vtkProp* p = renderer->GetViewProps()->GetNextProp(it))
  {
    geometryTime = std::max(geometryTime, p->GetRedrawMTime());
  }
  // Under MPI the ranks' time stamps differ: their sum changes when any rank's geometry does,
  // and is the same on every rank, which must all decide alike whether to re-render the maps.
  const double geometryChange = pss::parallel::Sum(request.Controller, double(geometryTime));
  if (light)
  {
    AttachLightPattern(host, request, frame);
  }
  const pss::CameraFrustum& c = frame.Camera;
  frame.Key = { geometryChange, request.ParametersTime, double(width), double(height),
    c.ViewAngle, c.Aspect, c.Near, c.Far, c.WindowCenter.x, c.WindowCenter.y, double(c.Parallel),
    c.ParallelScale, frame.SigmaT };
  const pss::SceneLight& l = frame.Light;
  for (const glm::dvec3& v : { c.Eye, c.Forward, c.Up, l.Direction, l.Position, l.Attenuation })
  {
    frame.Key.insert(frame.Key.end(), { v.x, v.y, v.z });
  }
  frame.Key.insert(frame.Key.end(), { double(l.Type), l.ConeAngle, l.Exponent });
  if (l.HasPattern())
  {
    // The pattern's identity (its storage, remade when its image changes) and its placement.
    frame.Key.insert(frame.Key.end(), { double(reinterpret_cast<std::uintptr_t>(l.Pattern.get())),
      l.PatternWidth, l.PatternCenter.x, l.PatternCenter.y, l.PatternCenter.z });
  }
  // The factor on E sigma_s f F per channel: ScatteringScale, albedo, E, and pi unless
  // ScatteringOnly (GetSurfaceShadingFactor).
  const double shading = request.ScatteringOnly ? 1.0 : vtkScatteringPass::GetSurfaceShadingFactor();
  frame.RadianceScale = shading * request.ScatteringScale * request.Albedo * frame.Light.Irradiance;
  if (request.FirstLight && !frame.HeightFog && !frame.Density)
  {
    // The first light speaks for the medium: a further light would repeat its warnings.
    // Their bounds are the homogeneous medium's; a height fog's density is not one number.
    DiagnoseMedium(host, request, frame);
  }
  return true;
}

} // namespace gl
} // namespace pss
