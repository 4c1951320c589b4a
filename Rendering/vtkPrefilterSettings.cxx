#include "vtkPrefilterSettings.h"

#include "PrefilterSettings.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkPrefilterSettings);

vtkPrefilterSettings::vtkPrefilterSettings()
  : Settings(new pss::PrefilterSettings)
{
  static_assert(int(pss::RectificationMode::Auto) == RECTIFICATION_AUTO &&
      int(pss::RectificationMode::Linear) == RECTIFICATION_LINEAR &&
      int(pss::RectificationMode::Reprojection) == RECTIFICATION_REPROJECTION,
    "RectificationModes and pss::RectificationMode must agree");
}

vtkPrefilterSettings::~vtkPrefilterSettings() = default;

pss::PrefilterSettings vtkPrefilterSettings::Checked(vtkObject* reporter,
  const pss::PrefilterSettings& requested, const pss::PrefilterSettings& current)
{
  std::vector<pss::SettingsProblem> problems;
  const pss::PrefilterSettings checked = pss::CheckSettings(requested, current, problems);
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
  return checked;
}

void vtkPrefilterSettings::Set(const pss::PrefilterSettings& settings)
{
  const pss::PrefilterSettings checked = Checked(this, settings, *this->Settings);
  if (checked != *this->Settings)
  {
    *this->Settings = checked;
    this->Modified();
  }
}

void vtkPrefilterSettings::Reset()
{
  this->Set(pss::PrefilterSettings());
}

// Each setter changes one field of a copy and sets it as a whole, so that it is checked once.
#define pssSettingsField(Name, Type, Field)                                                   \
  void vtkPrefilterSettings::Set##Name(Type value)                                          \
  {                                                                                         \
    pss::PrefilterSettings s = *this->Settings;                                             \
    s.Field = value;                                                                        \
    this->Set(s);                                                                           \
  }                                                                                         \
  Type vtkPrefilterSettings::Get##Name() { return this->Settings->Field; }
pssSettingsField(EpipoleDiscRadius, double, EpipoleDiscRadius);
pssSettingsField(EpipoleDiscSteps, int, EpipoleDiscSteps);
pssSettingsField(NumberOfCoefficients, int, Coefficients);
pssSettingsField(StoragePrecision, int, StoragePrecision);
pssSettingsField(NumberOfRegions, int, Regions);
pssSettingsField(RingingSuppression, bool, RingingSuppression);
pssSettingsField(DepthOffset, double, DepthOffset);
pssSettingsField(LanczosSigma, bool, LanczosSigma);
pssSettingsField(MaximumPieces, int, MaximumPieces);
#undef pssSettingsField

void vtkPrefilterSettings::SetShadowMapSize(int columns, int rows)
{
  pss::PrefilterSettings s = *this->Settings;
  s.ShadowMapSize[0] = columns;
  s.ShadowMapSize[1] = rows;
  this->Set(s);
}

int* vtkPrefilterSettings::GetShadowMapSize()
{
  return this->Settings->ShadowMapSize;
}

void vtkPrefilterSettings::SetRectification(int mode)
{
  pss::PrefilterSettings s = *this->Settings;
  s.Rectification = pss::RectificationMode(mode);
  this->Set(s);
}

int vtkPrefilterSettings::GetRectification()
{
  return int(this->Settings->Rectification);
}

void vtkPrefilterSettings::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  PrintMap(os, indent, *this->Settings);
  PrintBasis(os, indent, *this->Settings);
}

void vtkPrefilterSettings::PrintMap(ostream& os, vtkIndent indent, const pss::PrefilterSettings& s)
{
  static const char* const modes[] = { "Auto", "Linear", "Reprojection" };
  os << indent << "ShadowMapSize: " << s.ShadowMapSize[0] << " x " << s.ShadowMapSize[1]
     << (s.ShadowMapSize[0] == 0 || s.ShadowMapSize[1] == 0 ? " (0: from the screen)" : "") << "\n";
  os << indent << "Rectification: " << modes[int(s.Rectification)] << "\n";
  os << indent << "EpipoleDiscRadius: " << s.EpipoleDiscRadius << " deg, " << s.EpipoleDiscSteps
     << " steps\n";
}

void vtkPrefilterSettings::PrintBasis(ostream& os, vtkIndent indent, const pss::PrefilterSettings& s)
{
  os << indent << "NumberOfCoefficients: " << s.Coefficients << "\n";
  os << indent << "StoragePrecision: " << s.StoragePrecision << " bits\n";
  os << indent << "NumberOfRegions: " << s.Regions << "\n";
  os << indent << "RingingSuppression: " << (s.RingingSuppression ? "on" : "off") << "\n";
  os << indent << "DepthOffset: " << s.DepthOffset << " / M\n";
  os << indent << "LanczosSigma: " << (s.LanczosSigma ? "on" : "off") << "\n";
  os << indent << "MaximumPieces: " << s.MaximumPieces << "\n";
}
