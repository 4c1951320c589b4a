#include "vtkPrefilterSettings.h"

#include "PrefilterSettings.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkPrefilterSettings);

vtkPrefilterSettings::vtkPrefilterSettings()
  : Basis(new pss::FilteredBasisSettings)
{
}

vtkPrefilterSettings::~vtkPrefilterSettings() = default;

pss::PrefilterSettings vtkPrefilterSettings::Get() const
{
  pss::PrefilterSettings s;
  static_cast<pss::RectifiedMapSettings&>(s) = this->vtkRectifiedMapSettings::Get();
  static_cast<pss::FilteredBasisSettings&>(s) = *this->Basis;
  return s;
}

void vtkPrefilterSettings::Set(const pss::PrefilterSettings& settings)
{
  this->vtkRectifiedMapSettings::Set(settings);
  this->SetBasis(settings);
}

void vtkPrefilterSettings::SetBasis(const pss::FilteredBasisSettings& basis)
{
  if (CheckInto(this, basis, *this->Basis))
  {
    this->Modified();
  }
}

void vtkPrefilterSettings::Reset()
{
  this->Set(pss::PrefilterSettings());
}

// Each setter changes one field of a copy and sets it as a whole, so that it is checked once.
#define pssBasisField(Name, Type, Field)                                                      \
  void vtkPrefilterSettings::Set##Name(Type value)                                          \
  {                                                                                         \
    pss::FilteredBasisSettings s = *this->Basis;                                            \
    s.Field = value;                                                                        \
    this->SetBasis(s);                                                                      \
  }                                                                                         \
  Type vtkPrefilterSettings::Get##Name() { return this->Basis->Field; }
pssBasisField(NumberOfCoefficients, int, Coefficients);
pssBasisField(StoragePrecision, int, StoragePrecision);
pssBasisField(NumberOfRegions, int, Regions);
pssBasisField(RingingSuppression, bool, RingingSuppression);
pssBasisField(DepthOffset, double, DepthOffset);
pssBasisField(LanczosSigma, bool, LanczosSigma);
pssBasisField(MaximumPieces, int, MaximumPieces);
#undef pssBasisField

void vtkPrefilterSettings::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  PrintBasis(os, indent, *this->Basis);
}

void vtkPrefilterSettings::PrintBasis(
  ostream& os, vtkIndent indent, const pss::FilteredBasisSettings& s)
{
  os << indent << "NumberOfCoefficients: " << s.Coefficients << "\n";
  os << indent << "StoragePrecision: " << s.StoragePrecision << " bits\n";
  os << indent << "NumberOfRegions: " << s.Regions << "\n";
  os << indent << "RingingSuppression: " << (s.RingingSuppression ? "on" : "off") << "\n";
  os << indent << "DepthOffset: " << s.DepthOffset << " / M\n";
  os << indent << "LanczosSigma: " << (s.LanczosSigma ? "on" : "off") << "\n";
  os << indent << "MaximumPieces: " << s.MaximumPieces << "\n";
}
