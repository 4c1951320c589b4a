#include "pssRenderScene.h"

#include "pssRenderFlags.h"
#include "vtkScatteringImageIO.h"
#include "vtkScatteringPass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataSetReader.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOutputWindow.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

namespace pss
{
namespace render
{

namespace
{

/**
 * False, with a message, when a PLY file holds less data than its header declares. VTK 9.1's
 * vtkPLYReader reads past the end of such a file and crashes (a truncated ASCII file with a
 * large vertex count does it), and OpenImageIO and GLM have no mesh readers: this
 * check of the header against the file's size is ours. ASCII: one line per element; binary: at
 * least the fixed-size properties and each list's count.
 */
bool PlyIsComplete(const std::string& file, std::string& error)
{
  std::ifstream in(file, std::ios::binary);
  std::string line, format;
  long long needLines = 0, needBytes = 0, count = 0;
  const std::map<std::string, int> sizes = { { "char", 1 }, { "uchar", 1 }, { "int8", 1 },
    { "uint8", 1 }, { "short", 2 }, { "ushort", 2 }, { "int16", 2 }, { "uint16", 2 },
    { "int", 4 }, { "uint", 4 }, { "int32", 4 }, { "uint32", 4 }, { "float", 4 },
    { "float32", 4 }, { "double", 8 }, { "float64", 8 } };
  const auto size = [&](const std::string& type) {
    auto it = sizes.find(type);
    return it == sizes.end() ? 0 : it->second;
  };
  while (std::getline(in, line))
  {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format")
    {
      words >> format;
    }
    else if (key == "element")
    {
      std::string name;
      words >> name >> count;
      if (count < 0 || count > (1LL << 40))
      {
        error = "its header declares " + std::to_string(count) + " " + name + " elements";
        return false;
      }
      needLines += count;
    }
    else if (key == "property")
    {
      std::string type, countType;
      words >> type;
      needBytes += count * (type == "list" ? (words >> countType, size(countType)) : size(type));
    }
    else if (key == "end_header")
    {
      break;
    }
  }
  if (format.empty())
  {
    error = "no PLY header with a format line";
    return false;
  }
  if (format == "ascii")
  {
    long long lines = 0;
    while (std::getline(in, line))
    {
      lines += line.find_first_not_of(" \t\r") != std::string::npos ? 1 : 0;
    }
    if (lines < needLines)
    {
      error = "truncated: its header declares " + std::to_string(needLines) +
        " elements and it holds " + std::to_string(lines) + " lines of data";
      return false;
    }
    return true;
  }
  const std::streamoff dataStart = in.tellg();
  in.seekg(0, std::ios::end);
  const long long bytes = static_cast<long long>(in.tellg() - dataStart);
  if (dataStart < 0 || bytes < needBytes)
  {
    error = "truncated: its header declares at least " + std::to_string(needBytes) +
      " bytes of data and it holds " + std::to_string(std::max(0LL, bytes));
    return false;
  }
  return true;
}

/// Collects the error and warning messages of the objects it observes (a reader's).
class MessageLog : public vtkCommand
{
public:
  static MessageLog* New() { return new MessageLog; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    if (this->First.empty() && data)
    {
      this->First = static_cast<const char*>(data);
    }
    ++this->Count;
  }
  int Count = 0;
  std::string First;
};

} // namespace

bool BuildMeshScene(const std::string& file, const pss::scenes::Staging& staging,
  vtkRenderer* renderer, pss::scenes::SceneDefaults& d, std::string& error)
{
  if (!std::ifstream(file).good())
  {
    error = "--scene " + file + ": not a built-in scene and not a readable file";
    return false;
  }
  std::string lower = file;
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
  const auto open = [&file](auto r) {
    r->SetFileName(file.c_str());
    return vtkSmartPointer<vtkAlgorithm>(r);
  };
  vtkSmartPointer<vtkAlgorithm> reader;
  if (EndsWith(lower, ".vtp"))
    reader = open(vtkSmartPointer<vtkXMLPolyDataReader>::New());
  else if (EndsWith(lower, ".vtk"))
    reader = open(vtkSmartPointer<vtkDataSetReader>::New());
  else if (EndsWith(lower, ".ply"))
  {
    std::string why;
    if (!PlyIsComplete(file, why))
    {
      error = "--scene " + file + ": not a valid PLY file (" + why + ")";
      return false;
    }
    reader = open(vtkSmartPointer<vtkPLYReader>::New());
  }
  else if (EndsWith(lower, ".obj"))
    reader = open(vtkSmartPointer<vtkOBJReader>::New());
  else if (EndsWith(lower, ".stl"))
    reader = open(vtkSmartPointer<vtkSTLReader>::New());
  else
  {
    error = "--scene " + file + ": unknown mesh format (use .vtp .vtk .ply .obj .stl)";
    return false;
  }
  // A corrupt or truncated file makes VTK's readers report errors or warnings and return
  // what they could read: the scene would be part of the file, silently.
  // vtkDataSetReader reads through an inner reader, whose messages reach only the output
  // window: both are observed.
  vtkNew<MessageLog> messages;
  reader->AddObserver(vtkCommand::ErrorEvent, messages);
  reader->AddObserver(vtkCommand::WarningEvent, messages);
  vtkOutputWindow* output = vtkOutputWindow::GetInstance();
  const unsigned long errorTag = output->AddObserver(vtkCommand::ErrorEvent, messages);
  const unsigned long warningTag = output->AddObserver(vtkCommand::WarningEvent, messages);
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputConnection(reader->GetOutputPort());
  surface->Update();
  output->RemoveObserver(errorTag);
  output->RemoveObserver(warningTag);
  if (messages->Count > 0)
  {
    // "ERROR: In FILE, line N\nvtkReader (0x...): the message\n": the message.
    std::string first = messages->First;
    // ("Generic Warning: In FILE, line N\nthe message" where no object is named.)
    const size_t at = first.find("): ");
    const size_t newline = first.find('\n');
    first = at != std::string::npos ? first.substr(at + 3)
      : newline != std::string::npos ? first.substr(newline + 1)
                                      : first;
    first.erase(first.find_last_not_of(" \n") + 1);
    error = "--scene " + file + ": the file is corrupt or truncated (the reader reported " +
      std::to_string(messages->Count) + " problem(s); the first: " + first + ")";
    return false;
  }
  if (surface->GetOutput()->GetNumberOfCells() == 0)
  {
    error = "--scene " + file + ": no surface cells could be read";
    return false;
  }
  vtkPoints* points = surface->GetOutput()->GetPoints();
  for (vtkIdType i = 0; points && i < points->GetNumberOfPoints(); ++i)
  {
    const double* p = points->GetPoint(i);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      error = "--scene " + file + ": point " + std::to_string(i) +
        " has non-finite coordinates (the file is corrupt)";
      return false;
    }
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(surface->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.2);
  renderer->AddActor(actor);
  // A mesh gets what a .vdb's grid gets: a floor to catch its shadow and a light that casts
  // it across the view, along the up the user gave.
  double b[6];
  surface->GetOutput()->GetBounds(b);
  d = pss::scenes::SceneDefaults();
  pss::scenes::StageOverFloor(b, renderer, d, staging);
  return true;
}

void ConfigureLight(vtkLight* light, const std::string& type, const std::map<std::string, std::string>& keys,
  const std::string& prefix)
{
  const std::string where = prefix == "--light-" ? "--light-type " : "--add-light ";
  if (type != "directional" && type != "spot" && type != "point")
  {
    throw BadFlag(where + type + ": expected directional, spot or point");
  }
  const std::vector<std::string> known = { "position", "focal-point", "cone-angle", "exponent",
    "attenuation", "texture", "direction", "intensity", "color" };
  for (const auto& k : keys)
  {
    if (std::find(known.begin(), known.end(), k.first) == known.end() ||
      (prefix == "--light-" && (k.first == "direction" || k.first == "intensity" || k.first == "color")))
    {
      throw BadFlag(prefix + k.first + ": unknown light setting (see --help)");
    }
  }
  const auto value = [&](const char* key, size_t n) {
    return Numbers(prefix + key, keys.at(key), n);
  };
  if (keys.count("intensity"))
  {
    light->SetIntensity(value("intensity", 1)[0]);
  }
  if (keys.count("color"))
  {
    const std::vector<double> c = value("color", 3);
    light->SetColor(c[0], c[1], c[2]);
  }
  if (keys.count("texture"))
  {
    const double cone = keys.count("cone-angle") ? std::atof(keys.at("cone-angle").c_str()) : 0.0;
    if (type == "point" || cone > 90.0)
    {
      throw BadFlag(prefix + "texture: a point light cannot project one (make it a spot)");
    }
    vtkNew<vtkImageData> image;
    vtkNew<vtkScatteringImageIO> io;
    if (!io->Read(keys.at("texture").c_str(), image))
    {
      throw BadFlag(prefix + "texture " + keys.at("texture") + ": cannot read the image");
    }
    light->GetInformation()->Set(vtkScatteringPass::LIGHT_TEXTURE(), image);
  }
  if (type == "directional")
  {
    for (const char* key : { "position", "focal-point", "cone-angle", "exponent", "attenuation" })
    {
      if (keys.count(key))
      {
        throw BadFlag(prefix + key + ": only for a spot or point light");
      }
    }
    if (keys.count("direction"))
    {
      const std::vector<double> d = value("direction", 3);
      if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= 0.0)
      {
        throw BadFlag(prefix + "direction: must not be the zero vector");
      }
      light->SetPositional(false);
      light->SetPosition(-d[0], -d[1], -d[2]);
      light->SetFocalPoint(0.0, 0.0, 0.0);
    }
    return;
  }
  // VTK's positional light: a spot for a cone angle of 90 or less, a point light above.
  if (!keys.count("position"))
  {
    throw BadFlag(where + type + ": needs " + prefix + "position X,Y,Z");
  }
  if (keys.count("direction"))
  {
    throw BadFlag(prefix + "direction: only for a directional light (a spot points at its focal-point)");
  }
  const std::vector<double> position = value("position", 3);
  const std::vector<double> focal =
    keys.count("focal-point") ? value("focal-point", 3) : std::vector<double>{ 0.0, 0.0, 0.0 };
  light->PositionalOn();
  light->SetPosition(position[0], position[1], position[2]);
  light->SetFocalPoint(focal[0], focal[1], focal[2]);
  const double cone = keys.count("cone-angle") ? value("cone-angle", 1)[0] : (type == "spot" ? 30.0 : 180.0);
  if (type == "spot" ? !(cone > 0.0 && cone <= 90.0) : !(cone > 90.0 && cone <= 180.0))
  {
    throw BadFlag(prefix + "cone-angle: a spot's is in (0, 90], a point light's in (90, 180]");
  }
  light->SetConeAngle(cone);
  if (keys.count("exponent"))
  {
    const double e = value("exponent", 1)[0];
    if (!(e >= 0.0 && e <= 128.0))
    {
      throw BadFlag(prefix + "exponent: must be in [0, 128]");
    }
    light->SetExponent(e);
  }
  if (keys.count("attenuation"))
  {
    const std::vector<double> c = value("attenuation", 3);
    if (!(c[0] >= 0.0 && c[1] >= 0.0 && c[2] >= 0.0 && c[0] + c[1] + c[2] > 0.0))
    {
      throw BadFlag(prefix + "attenuation: C0,C1,C2 must be non-negative, not all 0");
    }
    light->SetAttenuationValues(c[0], c[1], c[2]);
  }
}

pss::scenes::Staging StagingOf(const Flags& flags, bool builtInScene)
{
  pss::scenes::Staging staging;
  if (builtInScene && (flags.Has("--up") || flags.Has("--floor")))
  {
    throw BadFlag("--up and --floor stage a file's data: they need --scene FILE");
  }
  if (flags.Has("--up"))
  {
    const std::string axis = flags.Get("--up");
    if (axis != "x" && axis != "y" && axis != "z")
    {
      throw BadFlag("--up " + axis + ": expected x, y or z");
    }
    std::fill(staging.Up, staging.Up + 3, 0.0);
    staging.Up[axis[0] - 'x'] = 1.0;
  }
  else if (flags.Has("--camera-view-up"))
  {
    const std::vector<double> up = flags.Numbers("--camera-view-up", 3);
    if (!(up[0] * up[0] + up[1] * up[1] + up[2] * up[2] > 0.0))
    {
      throw BadFlag("--camera-view-up: must not be the zero vector");
    }
    std::copy(up.begin(), up.end(), staging.Up);
  }
  const std::string floor = flags.Get("--floor", "under");
  if (floor != "under" && floor != "none")
  {
    throw BadFlag("--floor " + floor + ": expected under or none");
  }
  staging.Floor = floor == "under";
  return staging;
}


void LeaveOutBlockingFloor(pss::scenes::SceneDefaults& view, vtkRenderer* renderer, bool resetClipping)
{
  vtkCollectionSimpleIterator it;
  renderer->GetLights()->InitTraversal(it);
  int index = 0;
  while (vtkLight* l = renderer->GetLights()->GetNextLight(it))
  {
    ++index;
    if (view.StagedFloor && pss::scenes::FloorBlocksLight(view, l))
    {
      renderer->RemoveActor(view.StagedFloor);
      view.StagedFloor = nullptr;
      std::fprintf(stderr, "pss-render: no staged floor: light %d reaches the data from below it "
        "(--up names the data's up axis)\n", index);
      if (resetClipping)
      {
        renderer->ResetCameraClippingRange(); // as if the floor had never been laid
      }
    }
  }
}

} // namespace render
} // namespace pss
