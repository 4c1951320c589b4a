// pss-render: renders one frame of a scene with god rays offscreen and writes it. It is how
// users, the benchmark and external checks drive the passes; `pss-render --help` lists the
// flags. Each medium flag sets the pass's own parameter; the quality flags build its settings
// (pss::PrefilterSettings), checked as the pass checks them.
#include "pssRenderDisplay.h"
#include "pssRenderFlags.h"
#include "pssRenderScene.h"
#include "pssRenderTiming.h"
#include "pssScenes.h"
#include "vtkMinMaxScatteringPass.h"
#include "vtkPrefilteredScatteringPass.h"
#include "vtkRayMarchedScatteringPass.h"
#include "vtkScatteringCapturePass.h"
#include "vtkScatteringImageIO.h"
#include "vtkScatteringReadBack.h"

#include "PrefilterSettings.h"
#include "ScatteringOracle.h"

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkPointData.h"
#include "vtkRenderStepsPass.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace pss::render;

namespace
{
const char* Usage = R"(usage: pss-render [flags]
  --scene NAME|FILE          built-in scene (scaffold spheres colonnade forest forest:N plume),
                             a mesh file (.vtp .vtk .ply .obj .stl), or an OpenVDB file (.vdb:
                             a scalar grid's isosurface); default scaffold. A file is staged
                             where the flags say nothing: over a floor just under it along its
                             up (--up), under a sun from behind and above that casts its shadow
                             towards the camera, the camera framing it. A given camera, light or
                             --floor none replaces that part; the floor is left out (with a
                             note) where a given light would reach the data from below it
  --up x|y|z                 with a file: the data's up axis for the staging (default: the
                             --camera-view-up given, else y)
  --floor under|none         with a file: lay the staged floor under the data (default under)
  --grid NAME                with a .vdb: the grid to draw (default: the first float grid)
  --iso VALUE                with a .vdb: the isosurface's value (default: a level set's 0,
                             else a quarter of the way from the grid's smallest value to its
                             largest, e.g. a quarter of a fog volume's densest voxel)
  --volume                   with a .vdb or plume: the grid as a GPU ray-cast volume, opaque
                             across the iso, instead of the isosurface (it casts shadows too)
  --volume-opacity A         with --volume: its opacity per unit distance (the voxel size)
                             above the iso, in (0, 1] (default 1): 0.05 gives a thin plume
  --volume-shadows graded|threshold|off   graded (default): the light attenuated by the
                             volumes' transmittance from their opacity (min-max: threshold);
                             threshold: the binary shadow of --volume-shadow-threshold;
                             off: volumes cast no shadow into the medium
  --volume-shadow-threshold T   threshold shadows: volumes block the light where their opacity
                             reaches T times their transfer function's largest, in
                             [0.001, 1] (default 0.5)
  --size WxH                 default 1280x720
  --camera-position X,Y,Z  --camera-focal-point X,Y,Z  --camera-view-up X,Y,Z
  --camera-view-angle DEG    vertical, as vtkCamera   --clipping-range NEAR,FAR
  --parallel-projection      a parallel camera, its window as high as the perspective view's
                             at the focal point
  --light-direction X,Y,Z    direction the light travels   --light-intensity I  --light-color R,G,B
  --light-type directional|spot|point   default directional; spot and point are VTK's
                             positional lights (vtkLight::PositionalOn), with:
  --light-position X,Y,Z  --light-focal-point X,Y,Z (the spot's axis; default the origin)
  --light-cone-angle DEG     half-angle: a spot's in (0, 90], default 30; a point light's in
                             (90, 180], default 180 (VTK: above 90 there is no cone)
  --light-exponent E         the spot's angular falloff cos^E, VTK's default 1
  --light-attenuation C0,C1,C2   1 / (C0 + C1 d + C2 d^2), VTK's default 1,0,0 (none);
                             0,0,1 is inverse-square
  --light-texture FILE       a pattern the light projects into the medium (a gobo: any image
                             OpenImageIO reads, one factor per colour channel), for a spot (its
                             cone across the image's shorter side) or a directional light
                             (tiled, --light-texture-width wide); not for a point light
  --light-texture-width W    a directional light's pattern width in world units (default: the
                             diagonal of the scene's bounds)
  --add-light "TYPE key=value ..."   one more light (repeatable; up to 4 scatter): TYPE is
                             directional, spot or point; keys as the flags above without
                             --light- (position focal-point cone-angle exponent attenuation
                             texture), and direction, intensity, color, e.g.
                             --add-light "spot position=2.5,3.5,6 focal-point=0,0,0 cone-angle=30 intensity=50"
  --optical-depth T          the medium relative to the scene: optical depth T from the eye to
                             the farthest corner of the visible bounds (the pass's default
                             mode, T = 1)
  --extinction S             the medium in world units: sigma_t S per unit (absolute mode)
  --height-fog H[,h0]        the medium as height fog: sigma_t(y) = sigma_0 exp(-(y - h0) / H)
                             along +y (h0 default 0; H 0: a quarter of the visible props'
                             height), sigma_0 the --extinction (or the
                             relative mode's); the min-max method ray-marches it
  --medium FILE              the medium as a density volume: a .vti's point scalars or a .vdb's
                             float grid (plume: Data/plume.vdb; smoke[:N]: a procedural smoke
                             of N^3 points over the scene's bounds): sigma_t = density times
                             the relative medium's sigma_t (--optical-depth, default 1) inside
                             the grid's bounds and 0 outside, or with --medium-scale S, S per
                             world unit times density inside and the --extinction outside
                             (default 0); the min-max method ray-marches it
  --medium-array NAME        with --medium: the .vti's point array or the .vdb's grid (default:
                             the active scalars, the first float grid)
  --medium-scale S           with --medium: sigma_t per world unit of density 1 (S > 0; not with
                             --optical-depth)
  --scene-scale K            the scene in another unit: props, camera and clipping range
                             scaled by K about the origin, in [1e-12, 1e12]
  --albedo A  --anisotropy G  --max-distance D  --scattering-scale K
  --image-sample-distance N  one ray per N x N pixels evaluates the in-scattering, upsampled
                             with the depth buffer (silhouettes evaluate their own; default 1:
                             every pixel, but the prefiltered method's adaptive quality keeps
                             the rays under about a million at its balanced level and a
                             quarter million at accurate, for the sun: 2 and 3 at
                             1920x1080; 1 to 8)
  --method prefiltered|minmax|raymarch   minmax: Chen et al. 2011's min-max mipmap march over
                             the prefiltered method's rectified map (directional lights)
  --hierarchy-steps          (minmax, with --scattering-only) the image holds each pixel's
                             hierarchy steps; prints their mean and maximum
  --coefficients M  --shadow-map WxH  --precision 8|16|32
  --regions N  --steps N (raymarch)  --no-shadows (raymarch: every point lit, the
                             unshadowed closed form)
  --ringing-suppression  --no-ringing-suppression   (prefiltered) Sec. 4.2's, default off
  --depth-offset X           (prefiltered) the ray's depth offset in 1/M, default 0.375
  --no-lanczos               (prefiltered) without Lanczos' sigma factors (default with)
  --max-pieces N             (prefiltered) pieces per view ray at most, default 8 (1: one lookup)
  --rectification auto|linear|reprojection   (prefiltered; default auto)
  --epipole-disc DEG  --epipole-steps N   (prefiltered) ray-march within DEG of the light's
                             axis, where the reprojection collapses, in N steps (default 4
                             and 64; 0 degrees: never)
  --preset fast|balanced|accurate (prefiltered; applied before the flags above)
  --quality adaptive|fixed   (prefiltered) adaptive (the default) chooses M, the precision,
                             the map and the rectification per frame from the scene (one of
                             the presets' settings); --coefficients, --precision,
                             --shadow-map, --rectification and --preset imply fixed; for
                             a spot or point light it ray-marches instead, and at Accurate
                             a sun composites with the min-max march over its map, where
                             one timed frame shows that (at or below the level's error)
                             faster
  --no-timed-choice          (prefiltered, adaptive) the prefiltered method for every light
  --rectified-map FILE.png|exr    also write the rectified shadow map (prefiltered; a row per
                                  epipolar slice, columns along the rays, depth as grey)
  --output FILE.png|.exr|.hdr     default pss-render.png; PNG 8 bit (clamped to [0, 1]),
                                  OpenEXR 32-bit float, Radiance HDR (RGBE), through OpenImageIO
  --scattering-only               the in-scattered term alone (linear float; use .exr or .hdr)
  --timing                        milliseconds per stage of a full frame, after a warm-up
  --frames N                      with --timing: median over N frames (default 1)
Unset camera and light flags take the scene's defaults.
)";

// The scene, its camera and lights (--scene, --camera-*, --light-*, --add-light).
void BuildView(const Flags& flags, vtkRenderer* renderer)
{
  renderer->SetBackground(0.02, 0.02, 0.03);
  pss::scenes::SceneDefaults view;
  std::string error;
  const std::string scene = flags.Get("--scene", "scaffold");
  const std::vector<std::string> names = pss::scenes::SceneNames();
  const bool builtIn = std::find(names.begin(), names.end(), scene) != names.end() ||
    scene.rfind("forest:", 0) == 0;
  const bool vdb = EndsWith(scene, ".vdb") || scene == "plume";
  if ((flags.Has("--grid") || flags.Has("--iso") || flags.Has("--volume")) && !vdb)
  {
    throw BadFlag("--grid, --iso and --volume need --scene FILE.vdb (or plume)");
  }
  if (flags.Has("--volume-opacity") && !flags.Has("--volume"))
  {
    throw BadFlag("--volume-opacity needs --volume");
  }
  const pss::scenes::Staging staging = StagingOf(flags, builtIn);
  if (vdb)
  {
    pss::scenes::VdbSceneOptions options;
    options.File = scene == "plume" ? pss::scenes::DataDirectory() + "/plume.vdb" : scene;
    options.Grid = flags.Get("--grid");
    options.Iso = flags.Has("--iso") ? flags.Number("--iso") : options.Iso;
    options.Volume = flags.Has("--volume");
    options.Stage = staging;
    if (flags.Has("--volume-opacity"))
    {
      options.Opacity = flags.Number("--volume-opacity");
      if (!(options.Opacity > 0.0 && options.Opacity <= 1.0))
      {
        throw BadFlag("--volume-opacity must be in (0, 1]");
      }
    }
    if (!pss::scenes::BuildVdbScene(options, renderer, view, error))
    {
      throw BadFlag("--scene " + error);
    }
    std::fprintf(stderr, "pss-render: %s\n", view.Description.c_str());
  }
  else if (!(builtIn ? pss::scenes::BuildScene(scene, renderer, view, error)
                     : BuildMeshScene(scene, staging, renderer, view, error)))
  {
    throw BadFlag(builtIn ? "--scene " + error : error);
  }
  const auto vec3 = [&](const char* f, double* out) {
    if (flags.Has(f))
    {
      const std::vector<double> v = flags.Numbers(f, 3);
      std::copy(v.begin(), v.end(), out);
    }
  };
  vec3("--camera-position", view.CameraPosition);
  vec3("--camera-focal-point", view.CameraFocalPoint);
  vec3("--camera-view-up", view.CameraViewUp);
  vec3("--light-direction", view.LightDirection);
  vec3("--light-color", view.LightColor);
  if (flags.Has("--camera-view-angle"))
  {
    view.CameraViewAngle = flags.Number("--camera-view-angle");
    if (view.CameraViewAngle <= 0.0 || view.CameraViewAngle >= 180.0)
    {
      throw BadFlag("--camera-view-angle: must be in (0, 180) degrees");
    }
  }
  if (flags.Has("--light-intensity"))
  {
    view.LightIntensity = flags.Number("--light-intensity");
  }
  const double* ld = view.LightDirection;
  if (ld[0] * ld[0] + ld[1] * ld[1] + ld[2] * ld[2] <= 0.0)
  {
    throw BadFlag("--light-direction: must not be the zero vector");
  }
  pss::scenes::ApplyCamera(view, renderer);
  if (flags.Has("--parallel-projection"))
  {
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetParallelScale(camera->GetDistance() *
      std::tan(vtkMath::RadiansFromDegrees(0.5 * camera->GetViewAngle())));
    camera->ParallelProjectionOn();
  }
  if (flags.Has("--clipping-range"))
  {
    const std::vector<double> r = flags.Numbers("--clipping-range", 2);
    if (!(r[0] > 0.0 && r[1] > r[0]))
    {
      throw BadFlag("--clipping-range: needs 0 < NEAR < FAR");
    }
    renderer->GetActiveCamera()->SetClippingRange(r[0], r[1]);
  }
  if (flags.Has("--scene-scale"))
  {
    // The whole scene in another unit: props, camera and clipping range scaled about the
    // origin; the light's direction is a direction and stays.
    const double k = flags.Number("--scene-scale");
    if (!(k >= 1e-12 && k <= 1e12))
    {
      throw BadFlag("--scene-scale " + flags.Get("--scene-scale") + ": must be in [1e-12, 1e12]");
    }
    pss::scenes::ScaleScene(renderer, k);
  }
  vtkLight* light = vtkLight::SafeDownCast(renderer->GetLights()->GetItemAsObject(0));
  light->SetPosition(-ld[0], -ld[1], -ld[2]);
  light->SetFocalPoint(0, 0, 0);
  light->SetIntensity(view.LightIntensity);
  light->SetColor(view.LightColor);
  // The light's type and positional settings (--light-*), then any further lights
  // (--add-light "TYPE key=value ...", the same keys), through one function.
  std::map<std::string, std::string> mainKeys;
  for (const char* key : { "position", "focal-point", "cone-angle", "exponent", "attenuation", "texture" })
  {
    if (flags.Has("--light-" + std::string(key)))
    {
      mainKeys[key] = flags.Get("--light-" + std::string(key));
    }
  }
  ConfigureLight(light, flags.Get("--light-type", "directional"), mainKeys, "--light-");
  for (const std::string& spec : flags.AddedLights())
  {
    std::istringstream words(spec);
    std::string type, word;
    words >> type;
    std::map<std::string, std::string> keys;
    while (words >> word)
    {
      const size_t eq = word.find('=');
      if (eq == std::string::npos)
      {
        throw BadFlag("--add-light \"" + spec + "\": expected TYPE key=value ...");
      }
      keys[word.substr(0, eq)] = word.substr(eq + 1);
    }
    vtkNew<vtkLight> added;
    added->SetLightTypeToSceneLight();
    ConfigureLight(added, type, keys, "--add-light ");
    renderer->AddLight(added);
  }
  // The staged floor is an aid for bare data: it never stands between a given light and the
  // data it lights.
  LeaveOutBlockingFloor(view, renderer, !flags.Has("--clipping-range"));
}

// The three methods' passes and the one --method chose.
struct Passes
{
  vtkNew<vtkPrefilteredScatteringPass> Prefiltered;
  vtkNew<vtkMinMaxScatteringPass> MinMax;
  vtkNew<vtkRayMarchedScatteringPass> RayMarched;
  std::string Method;
  vtkScatteringPass* Scattering = nullptr;
  /// The chosen method over the rectified map (prefiltered or min-max), else null.
  vtkRectifiedScatteringPass* Rectified = nullptr;

  explicit Passes(const std::string& method)
    : Method(method)
  {
    if (method == "prefiltered" || method == "minmax")
    {
      this->Rectified = method == "minmax"
        ? static_cast<vtkRectifiedScatteringPass*>(this->MinMax)
        : this->Prefiltered.GetPointer();
      this->Scattering = this->Rectified;
    }
    else if (method == "raymarch")
    {
      this->Scattering = this->RayMarched;
    }
    else
    {
      throw BadFlag("--method " + method + ": expected prefiltered, minmax or raymarch");
    }
  }
};

// Sets a pass parameter from @p flag and checks the pass kept it (it clamps or refuses bad
// values).
template <typename Set, typename Get>
void SetChecked(const Flags& flags, const char* flag, double value, Set set, Get getBack)
{
  set(value);
  if (!(std::abs(getBack() - value) <= 1e-12 * std::max(1.0, std::abs(value)))) // NaN too
  {
    throw BadFlag(std::string(flag) + " " + flags.Get(flag) + ": out of range (the pass kept " +
      std::to_string(getBack()) + ")");
  }
}

// The medium and the parameters every method has (the pass's own parameters).
void SetMedium(const Flags& flags, vtkScatteringPass* p, vtkRenderer* renderer)
{
  if (flags.Has("--extinction") && flags.Has("--optical-depth"))
  {
    throw BadFlag("--extinction and --optical-depth: give one (absolute or relative medium)");
  }
  if (flags.Has("--extinction"))
  {
    p->GetMedium()->SetExtinctionModeToAbsolute();
  }
  vtkScatteringMedium* m = p->GetMedium();
  const struct
  {
    const char* Flag;
    std::function<void(double)> Set;
    std::function<double()> Get;
  } numbers[] = {
    { "--extinction", [m](double v) { m->SetExtinction(v); }, [m] { return m->GetExtinction(); } },
    { "--optical-depth", [m](double v) { m->SetOpticalDepth(v); },
      [m] { return m->GetOpticalDepth(); } },
    { "--volume-shadow-threshold", [m](double v) { m->SetVolumeShadowThreshold(v); },
      [m] { return m->GetVolumeShadowThreshold(); } },
    { "--albedo", [m](double v) { m->SetAlbedo(v); }, [m] { return m->GetAlbedo(); } },
    { "--anisotropy", [m](double v) { m->SetAnisotropy(v); }, [m] { return m->GetAnisotropy(); } },
    { "--max-distance", [p](double v) { p->SetMaxDistance(v); },
      [p] { return p->GetMaxDistance(); } },
    { "--scattering-scale", [p](double v) { p->SetScatteringScale(v); },
      [p] { return p->GetScatteringScale(); } },
    { "--light-texture-width", [p](double v) { p->SetLightTextureWidth(v); },
      [p] { return p->GetLightTextureWidth(); } },
  };
  for (const auto& n : numbers)
  {
    if (flags.Has(n.Flag))
    {
      SetChecked(flags, n.Flag, flags.Number(n.Flag), n.Set, n.Get);
    }
  }
  if (flags.Has("--image-sample-distance"))
  {
    SetChecked(flags, "--image-sample-distance", flags.Int("--image-sample-distance"),
      [&](double v) { p->SetImageSampleDistance(int(v)); },
      [&] { return p->GetImageSampleDistance(); });
  }
  if (flags.Has("--height-fog"))
  {
    // H[,h0]: sigma_t(y) = sigma_0 exp(-(y - h0) / H), sigma_0 the medium's extinction.
    const bool based = flags.Get("--height-fog").find(',') != std::string::npos;
    const std::vector<double> fog = flags.Numbers("--height-fog", based ? 2 : 1);
    if (!(fog[0] >= 0.0))
    {
      throw BadFlag("--height-fog " + flags.Get("--height-fog") + ": the scale height H must be >= 0");
    }
    m->SetDensityModeToHeightFog();
    SetChecked(flags, "--height-fog", fog[0], [m](double v) { m->SetScaleHeight(v); },
      [m] { return m->GetScaleHeight(); });
    SetChecked(flags, "--height-fog", based ? fog[1] : 0.0, [m](double v) { m->SetHeightFogBase(v); },
      [m] { return m->GetHeightFogBase(); });
  }
  flags.OnlyFor({ "--medium-array", "--medium-scale" }, flags.Has("--medium"), "--medium FILE");
  if (flags.Has("--medium"))
  {
    if (flags.Has("--height-fog"))
    {
      throw BadFlag("--medium and --height-fog: give one (the medium is a density volume or a height fog)");
    }
    const bool scaled = flags.Has("--medium-scale");
    if (scaled && flags.Has("--optical-depth"))
    {
      throw BadFlag("--medium-scale and --optical-depth: give one (density 1 is S per world unit, "
                    "or the relative medium's sigma_t)");
    }
    if (!scaled && flags.Has("--extinction"))
    {
      throw BadFlag("--extinction with --medium is the medium outside the grid, per world unit: it "
                    "needs --medium-scale (the grid's, per world unit) too");
    }
    const double scale = scaled ? flags.Number("--medium-scale") : 1.0;
    if (!(scale > 0.0 && scale <= 1e30))
    {
      throw BadFlag("--medium-scale " + flags.Get("--medium-scale") + ": must be in (0, 1e30]");
    }
    std::string error;
    double bounds[6];
    renderer->ComputeVisiblePropBounds(bounds);
    const vtkSmartPointer<vtkImageData> density = pss::scenes::MakeDensityVolume(flags.Get("--medium"),
      flags.Has("--medium-array") ? flags.Get("--medium-array") : "", bounds, error);
    if (!density)
    {
      throw BadFlag("--medium: " + error);
    }
    m->SetDensityModeToVolume();
    m->SetDensityVolume(density);
    if (scaled)
    {
      // sigma_t = S rho inside, and the --extinction E outside: sigma_0 S, E / S the density there.
      const double outside = flags.Has("--extinction") ? m->GetExtinction() : 0.0;
      m->SetExtinctionModeToAbsolute();
      m->SetExtinction(scale);
      m->SetOutsideDensity(outside / scale);
    }
    // Otherwise density 1 is the relative medium's sigma_t (--optical-depth, default 1), with
    // vacuum outside the grid.
  }
  if (flags.Has("--volume-shadows"))
  {
    // The choices in the order of vtkScatteringMedium's VOLUME_SHADOWS_ values.
    m->SetVolumeShadowMode(flags.Choice("--volume-shadows", { "threshold", "graded", "off" }));
  }
  p->SetOutputMode(flags.Has("--scattering-only") ? vtkScatteringPass::OUTPUT_IN_SCATTERING
                                                  : vtkScatteringPass::OUTPUT_IMAGE);
}

// The methods' own flags: the prefiltered method's quality and tuning knobs
// (pss::PrefilterSettings, each flag checked as the pass checks it, a value it would change
// refused), the map's of min-max, the ray march's steps.
void SetMethod(const Flags& flags, Passes& passes)
{
  const bool isPrefiltered = passes.Method == "prefiltered";
  const bool isMinMax = passes.Method == "minmax";
  flags.OnlyFor({ "--coefficients", "--precision", "--regions", "--no-ringing-suppression",
                  "--preset", "--depth-offset", "--ringing-suppression", "--no-lanczos",
                  "--max-pieces", "--quality", "--no-timed-choice" },
    isPrefiltered, "--method prefiltered");
  flags.OnlyFor({ "--rectification", "--rectified-map", "--epipole-disc", "--epipole-steps" },
    isPrefiltered || isMinMax, "--method prefiltered or minmax");
  flags.OnlyFor({ "--hierarchy-steps" }, isMinMax, "--method minmax");
  if (flags.Has("--hierarchy-steps") && !flags.Has("--scattering-only"))
  {
    throw BadFlag("--hierarchy-steps: needs --scattering-only (the image holds the steps)");
  }
  if (flags.Has("--hierarchy-steps"))
  {
    passes.MinMax->SetOutputModeToHierarchySteps();
  }
  flags.OnlyFor({ "--steps", "--no-shadows" }, passes.Method == "raymarch", "--method raymarch");
  passes.RayMarched->SetShadows(!flags.Has("--no-shadows"));

  pss::PrefilterSettings tune;
  if (flags.Has("--preset"))
  {
    tune = pss::PresetSettings(
      pss::QualityLevel(flags.Choice("--preset", { "fast", "balanced", "accurate" })));
  }
  const auto setTuned = [&](const char* f, auto change) {
    if (!flags.Has(f))
    {
      return;
    }
    pss::PrefilterSettings asked = tune;
    change(asked);
    std::vector<pss::SettingsProblem> problems;
    tune = pss::CheckSettings(asked, tune, problems);
    if (!problems.empty())
    {
      throw BadFlag(std::string(f) + " " + flags.Get(f) + ": " + problems.front().Message);
    }
  };
  using S = pss::PrefilterSettings;
  setTuned("--coefficients", [&](S& s) { s.Coefficients = flags.Int("--coefficients"); });
  setTuned("--precision", [&](S& s) { s.StoragePrecision = flags.Int("--precision"); });
  setTuned("--regions", [&](S& s) { s.Regions = flags.Int("--regions"); });
  if (flags.Has("--no-ringing-suppression") && flags.Has("--ringing-suppression"))
  {
    throw BadFlag("--ringing-suppression and --no-ringing-suppression: give one");
  }
  if (flags.Has("--no-ringing-suppression") || flags.Has("--ringing-suppression"))
  {
    tune.RingingSuppression = flags.Has("--ringing-suppression");
  }
  tune.LanczosSigma = tune.LanczosSigma && !flags.Has("--no-lanczos");
  setTuned("--max-pieces", [&](S& s) { s.MaximumPieces = flags.Int("--max-pieces"); });
  setTuned("--depth-offset", [&](S& s) { s.DepthOffset = flags.Number("--depth-offset"); });
  setTuned("--epipole-disc", [&](S& s) { s.EpipoleDiscRadius = flags.Number("--epipole-disc"); });
  setTuned("--epipole-steps", [&](S& s) { s.EpipoleDiscSteps = flags.Int("--epipole-steps"); });
  if (flags.Has("--rectification"))
  {
    tune.Rectification =
      pss::RectificationMode(flags.Choice("--rectification", { "auto", "linear", "reprojection" }));
  }
  if (flags.Has("--shadow-map"))
  {
    const std::vector<double> m = flags.Numbers("--shadow-map", 2, 'x');
    if (m[0] != std::floor(m[0]) || m[1] != std::floor(m[1]) || std::abs(m[0]) > 1e9 ||
      std::abs(m[1]) > 1e9)
    {
      throw BadFlag("--shadow-map " + flags.Get("--shadow-map") +
        ": expected WxH, integers (0: the pass's default)");
    }
    setTuned("--shadow-map", [&](S& s) {
      s.ShadowMapSize[0] = int(m[0]);
      s.ShadowMapSize[1] = int(m[1]);
    });
    passes.RayMarched->SetShadowMapSize(int(m[0]), int(m[1]));
  }
  // The flags of M, the precision and the map choose the quality: they imply the fixed
  // quality (the adaptive one would ignore them), and contradict an explicit --quality adaptive.
  const char* fixedBy = nullptr;
  for (const char* f : { "--coefficients", "--precision", "--shadow-map", "--rectification", "--preset" })
  {
    fixedBy = fixedBy ? fixedBy : flags.Has(f) ? f : nullptr;
  }
  const std::string quality = flags.Get("--quality", fixedBy ? "fixed" : "adaptive");
  if (quality != "adaptive" && quality != "fixed")
  {
    throw BadFlag("--quality " + quality + ": expected adaptive or fixed");
  }
  if (quality == "adaptive" && fixedBy)
  {
    throw BadFlag(std::string("--quality adaptive and ") + fixedBy +
      ": the adaptive mode chooses M, the precision, the map and the rectification itself");
  }
  // The settings select the Custom quality; the adaptive one keeps their disc and
  // reconstruction.
  isMinMax ? passes.MinMax->SetSettings(tune) : passes.Prefiltered->SetSettings(tune);
  if (isPrefiltered && quality == "adaptive")
  {
    passes.Prefiltered->SetQualityToAdaptive();
  }
  if (isPrefiltered)
  {
    passes.Prefiltered->SetTimedMethodChoice(!flags.Has("--no-timed-choice"));
  }
  if (flags.Has("--steps"))
  {
    vtkRayMarchedScatteringPass* r = passes.RayMarched;
    SetChecked(flags, "--steps", flags.Int("--steps"), [&](double v) { r->SetStepCount(int(v)); },
      [&] { return double(r->GetStepCount()); });
  }
}

// --rectified-map: the rectified shadow map stage 1 rendered, as an image of its depths.
bool WriteRectifiedMap(vtkRenderWindow* window, vtkRectifiedScatteringPass* rectified,
  vtkScatteringImageIO* io, const std::string& file)
{
  window->MakeCurrent();
  pss::RectifiedShadowMap map;
  if (!rectified->GetLastFrame()->GetScattered() ||
    !vtkScatteringReadBack::RectifiedShadowMap(rectified, map))
  {
    std::fprintf(stderr, "pss-render: no rectified shadow map to write\n");
    return false;
  }
  vtkNew<vtkFloatArray> depth;
  depth->SetNumberOfTuples(vtkIdType(map.Depth.size()));
  std::copy(map.Depth.begin(), map.Depth.end(), depth->GetPointer(0));
  vtkNew<vtkImageData> mapImage;
  mapImage->SetDimensions(map.Columns, map.Rows, 1);
  mapImage->GetPointData()->SetScalars(depth);
  return io->Write(mapImage, file.c_str());
}

// The log line's method: the method and what the last frame ran.
std::string FrameDescription(const Passes& passes)
{
  vtkRectifiedScatteringPass* r = passes.Rectified;
  if (!r)
  {
    return passes.Method;
  }
  vtkPrefilteredScatteringPass* p = passes.Prefiltered;
  const bool timed = r == p && p->GetLastFrame()->GetMarchSpeedup() > 0.0;
  const bool minMax = r == p && p->GetLastFrame()->GetMinMax();
  std::string text = passes.Method + (timed && r->GetLastFrame()->GetRayMarched() ? ", ray marched"
      : r->GetLastFrame()->GetRayMarched()                                     ? ", ray marched (see the warnings)"
      : r->GetLastFrame()->GetParallel()                               ? ", parallel camera"
      : r->GetLastFrame()->GetLinear()                                 ? ", linear rectification"
      : r->GetLastFrame()->GetEpipoleDisc()                            ? ", reprojection, epipole disc"
                                                                : ", reprojection");
  if (minMax)
  {
    text += ", min-max march";
  }
  if (r == p && p->GetLastFrame()->GetQualityLevel() >= 0)
  {
    const char* levels[] = { "fast", "balanced", "accurate" };
    char adaptive[160];
    std::snprintf(adaptive, sizeof(adaptive),
      ", adaptive: %s (M %d; %.2f shadow edges per row; one ray per %dx%d pixels)",
      levels[p->GetLastFrame()->GetQualityLevel()], p->GetLastFrame()->GetCoefficients(),
      p->GetLastFrame()->GetShadowEdges(), p->GetLastFrame()->GetImageSampleDistance(),
      p->GetLastFrame()->GetImageSampleDistance());
    text += adaptive;
  }
  if (timed)
  {
    const int steps = p->GetLastFrame()->GetTimedMarchSteps();
    const std::string alternative =
      steps > 0 ? "the ray march (" + std::to_string(steps) + " steps)" : "the min-max march";
    char choice[200];
    std::snprintf(choice, sizeof(choice), ", timed: %s ran %.2fx the speed of the prefiltered level, so %s",
      alternative.c_str(), p->GetLastFrame()->GetMarchSpeedup(),
      r->GetLastFrame()->GetRayMarched() || minMax ? "it marches" : "it prefilters");
    text += choice;
  }
  return text;
}
} // namespace

int main(int argc, char* argv[])
{
  try
  {
    const Flags flags(argc, argv);
    if (flags.Has("--help"))
    {
      std::printf("%s", Usage);
      return 0;
    }
    std::string display;
    if (!pss::render::CheckDisplay(display))
    {
      std::fprintf(stderr, "pss-render: error: %s\n", display.c_str());
      return 4;
    }
    vtkNew<vtkOpenGLRenderer> renderer;
    BuildView(flags, renderer);
    const std::vector<double> size = Numbers("--size", flags.Get("--size", "1280x720"), 2, 'x');
    if (size[0] < 1 || size[1] < 1 || size[0] > 16384 || size[1] > 16384)
    {
      throw BadFlag("--size " + flags.Get("--size") + ": width and height must be in [1, 16384]");
    }
    Passes passes(flags.Get("--method", "prefiltered"));
    vtkScatteringPass* scattering = passes.Scattering;
    SetMedium(flags, scattering, renderer);
    SetMethod(flags, passes);
    const int frames = flags.Has("--frames") ? flags.Int("--frames") : 1;
    if (frames < 1 || frames > 10000)
    {
      throw BadFlag("--frames: must be in [1, 10000]");
    }
    const std::string output = flags.Get("--output", "pss-render.png");
    if (!EndsWith(output, ".png") && !EndsWith(output, ".exr") && !EndsWith(output, ".hdr"))
    {
      throw BadFlag("--output " + output + ": the name must end in .png, .exr or .hdr");
    }

    // The passes: capture (float) -> scattering -> the scene.
    vtkNew<vtkRenderStepsPass> sceneSteps;
    scattering->SetDelegatePass(sceneSteps);
    vtkNew<vtkScatteringCapturePass> capture;
    capture->SetDelegatePass(scattering);
    renderer->SetPass(capture);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(int(size[0]), int(size[1]));
    window->AddRenderer(renderer);
    window->Render(); // also the warm-up of --timing (shader compiles)
    if (flags.Has("--timing"))
    {
      PrintStageTimes(window, scattering, frames, size[0] * size[1]);
    }
    if (!scattering->GetLastFrame()->GetScattered())
    {
      std::fprintf(stderr, "pss-render: warning: the frame has no scattering (see the warnings)\n");
    }

    vtkNew<vtkImageData> image;
    vtkNew<vtkScatteringImageIO> io;
    if (flags.Has("--rectified-map") &&
      !WriteRectifiedMap(window, passes.Rectified, io, flags.Get("--rectified-map")))
    {
      return 1;
    }
    if (!capture->GetColorImage(image, 3) || !io->Write(image, output.c_str()))
    {
      std::fprintf(stderr, "pss-render: could not write %s\n", output.c_str());
      return 1;
    }
    // The pass promises finite pixels at every extreme: hold it to that.
    vtkDataArray* pixels = image->GetPointData()->GetScalars();
    vtkIdType nonFinite = 0;
    for (vtkIdType i = 0; i < pixels->GetNumberOfValues(); ++i)
    {
      nonFinite += std::isfinite(pixels->GetVariantValue(i).ToDouble()) ? 0 : 1;
    }
    if (nonFinite > 0)
    {
      std::fprintf(stderr, "pss-render: error: %lld values of %s are not finite\n",
        static_cast<long long>(nonFinite), output.c_str());
      return 3;
    }
    if (flags.Has("--hierarchy-steps"))
    {
      double sum = 0.0, most = 0.0;
      for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i)
      {
        sum += pixels->GetComponent(i, 0);
        most = std::max(most, pixels->GetComponent(i, 0));
      }
      std::printf("hierarchy steps per pixel: mean %.2f, max %.0f\n",
        sum / std::max<vtkIdType>(pixels->GetNumberOfTuples(), 1), most);
    }
    vtkScatteringFrameReport* frame = scattering->GetLastFrame();
    char fog[128] = "";
    if (frame->GetScaleHeight() > 0.0)
    {
      std::snprintf(fog, sizeof(fog), " at y = %g, falling by e per %g up (height fog)",
        scattering->GetMedium()->GetHeightFogBase(), frame->GetScaleHeight());
    }
    vtkScatteringMedium* medium = scattering->GetMedium();
    if (medium->GetDensityMode() == vtkScatteringMedium::DENSITY_VOLUME && medium->GetDensityVolume())
    {
      const int* n = medium->GetDensityVolume()->GetDimensions();
      std::snprintf(fog, sizeof(fog), " times the density of %d x %d x %d points (density volume)",
        n[0], n[1], n[2]);
    }
    std::printf("wrote %s (%dx%d, %s, %s, sigma_t %g per world unit%s)\n", output.c_str(),
      int(size[0]), int(size[1]), FrameDescription(passes).c_str(),
      flags.Has("--scattering-only") ? "scattering only" : "composited",
      frame->GetEffectiveExtinction(), fog);
    return 0;
  }
  catch (const BadFlag& e)
  {
    std::fprintf(stderr, "pss-render: error: %s\n", e.what());
    return 2;
  }
}
