#include "vtkScatteringMedium.h"

#include "Frame/Parameter.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkScatteringMedium);

void vtkScatteringMedium::SetExtinctionMode(int mode)
{
  pss::SetParameter(this, "ExtinctionMode", mode, int(EXTINCTION_RELATIVE),
    int(EXTINCTION_ABSOLUTE), this->ExtinctionMode);
}
void vtkScatteringMedium::SetOpticalDepth(double depth)
{
  pss::SetParameter(this, "OpticalDepth", depth, 0.0, 1e4, this->OpticalDepth);
}
void vtkScatteringMedium::SetExtinction(double sigmaT)
{
  pss::SetParameter(this, "Extinction", sigmaT, 0.0, 1e6, this->Extinction);
}
void vtkScatteringMedium::SetAlbedo(double albedo)
{
  pss::SetParameter(this, "Albedo", albedo, 0.0, 1.0, this->Albedo);
}
void vtkScatteringMedium::SetAnisotropy(double g)
{
  pss::SetParameter(this, "Anisotropy", g, -0.99, 0.99, this->Anisotropy);
}

void vtkScatteringMedium::SetVolumeShadowMode(int mode)
{
  pss::SetParameter(this, "VolumeShadowMode", mode, int(VOLUME_SHADOWS_THRESHOLD),
    int(VOLUME_SHADOWS_OFF), this->VolumeShadowMode);
}
void vtkScatteringMedium::SetVolumeShadowThreshold(double threshold)
{
  pss::SetParameter(this, "VolumeShadowThreshold", threshold, 0.001, 1.0, this->VolumeShadowThreshold);
}

void vtkScatteringMedium::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ExtinctionMode: "
     << (this->ExtinctionMode == EXTINCTION_ABSOLUTE ? "Absolute" : "Relative") << "\n";
  os << indent << "OpticalDepth: " << this->OpticalDepth << "\n";
  os << indent << "Extinction: " << this->Extinction << "\n";
  os << indent << "Albedo: " << this->Albedo << "\n";
  os << indent << "Anisotropy: " << this->Anisotropy << "\n";
  static const char* const volumeShadows[] = { "threshold", "graded", "off" };
  os << indent << "VolumeShadowMode: " << volumeShadows[this->VolumeShadowMode] << "\n";
  os << indent << "VolumeShadowThreshold: " << this->VolumeShadowThreshold << "\n";
}
