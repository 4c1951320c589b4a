#include "vtkRectifiedMapSettings.h"

#include "PrefilterSettings.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkRectifiedMapSettings);

vtkRectifiedMapSettings::vtkRectifiedMapSettings()
  : Map(new pss::RectifiedMapSettings)
{
  static_assert(int(pss::RectificationMode::Auto) == RECTIFICATION_AUTO &&
      int(pss::RectificationMode::Linear) == RECTIFICATION_LINEAR &&
      int(pss::RectificationMode::Reprojection) == RECTIFICATION_REPROJECTION,
    "RectificationModes and pss::RectificationMode must agree");
}

vtkRectifiedMapSettings::~vtkRectifiedMapSettings() = default;

template <typename Settings>
bool vtkRectifiedMapSettings::CheckInto(
  vtkObject* reporter, const Settings& requested, Settings& settings)
{
  std::vector<pss::SettingsProblem> problems;
  const Settings checked = pss::CheckSettings(requested, settings, problems);
  for (const pss::SettingsProblem& p : problems)
  {
    if (p.Refused)
    {
      vtkErrorWithObjectMacro(reporter, << p.Message);
    }
    else
    {
      vtkWarningWithObjectMacro(reporter, << p.Message);
    }
  }
  const bool changed = checked != settings;
  settings = checked;
  return changed;
}
template bool vtkRectifiedMapSettings::CheckInto(
  vtkObject*, const pss::RectifiedMapSettings&, pss::RectifiedMapSettings&);
template bool vtkRectifiedMapSettings::CheckInto(
  vtkObject*, const pss::FilteredBasisSettings&, pss::FilteredBasisSettings&);
template bool vtkRectifiedMapSettings::CheckInto(
  vtkObject*, const pss::PrefilterSettings&, pss::PrefilterSettings&);

void vtkRectifiedMapSettings::Set(const pss::RectifiedMapSettings& settings)
{
  if (CheckInto(this, settings, *this->Map))
  {
    this->Modified();
  }
}

void vtkRectifiedMapSettings::Reset()
{
  this->Set(pss::RectifiedMapSettings());
}

// Each setter changes one field of a copy and sets it as a whole, so that it is checked once.
void vtkRectifiedMapSettings::SetShadowMapSize(int columns, int rows)
{
  pss::RectifiedMapSettings s = *this->Map;
  s.ShadowMapSize[0] = columns;
  s.ShadowMapSize[1] = rows;
  this->Set(s);
}

int* vtkRectifiedMapSettings::GetShadowMapSize()
{
  return this->Map->ShadowMapSize;
}

void vtkRectifiedMapSettings::SetRectification(int mode)
{
  pss::RectifiedMapSettings s = *this->Map;
  s.Rectification = pss::RectificationMode(mode);
  this->Set(s);
}

int vtkRectifiedMapSettings::GetRectification()
{
  return int(this->Map->Rectification);
}

void vtkRectifiedMapSettings::SetEpipoleDiscRadius(double degrees)
{
  pss::RectifiedMapSettings s = *this->Map;
  s.EpipoleDiscRadius = degrees;
  this->Set(s);
}

double vtkRectifiedMapSettings::GetEpipoleDiscRadius()
{
  return this->Map->EpipoleDiscRadius;
}

void vtkRectifiedMapSettings::SetEpipoleDiscSteps(int steps)
{
  pss::RectifiedMapSettings s = *this->Map;
  s.EpipoleDiscSteps = steps;
  this->Set(s);
}

int vtkRectifiedMapSettings::GetEpipoleDiscSteps()
{
  return this->Map->EpipoleDiscSteps;
}

void vtkRectifiedMapSettings::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  PrintMap(os, indent, *this->Map);
}

void vtkRectifiedMapSettings::PrintMap(
  ostream& os, vtkIndent indent, const pss::RectifiedMapSettings& s)
{
  static const char* const modes[] = { "Auto", "Linear", "Reprojection" };
  os << indent << "ShadowMapSize: " << s.ShadowMapSize[0] << " x " << s.ShadowMapSize[1]
     << (s.ShadowMapSize[0] == 0 || s.ShadowMapSize[1] == 0 ? " (0: from the screen)" : "") << "\n";
  os << indent << "Rectification: " << modes[int(s.Rectification)] << "\n";
  os << indent << "EpipoleDiscRadius: " << s.EpipoleDiscRadius << " deg, " << s.EpipoleDiscSteps
     << " steps\n";
}
